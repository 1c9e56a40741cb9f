//VTK::System::Dec
// vtkSLIMBlendFS (pass 2, blend): each node whose blend sphere (slimBlendFactor * R)
// contains the pixel's pass-1 hit P contributes its own hit p = P + s D nearest to P
// along the ray (none farther than slimProximity * R from P) and its gradient there,
// weighted by the quadratic B-spline of |P - c| over the blend radius (zero continuously
// at the rim; slimWeight in vtkSLIMBlendMath), raised to slimWeightExponent. Taking the
// weight at P, where the blend is evaluated, rather than at each p matched the CPU
// reference best (Utilities/Benchmarks figures in the README). Additive blending
// (GL_ONE, GL_ONE), in model coordinates:
//   output 0 (RGBA32F): (sum w grad f, sum w)      output 1 (R32F): sum w s
// Since every p lies on the pixel's ray, the blended point is P + (sum w s / sum w) D.
// With SLIM_BLEND_FUNCTIONS (vtkSLIMMapper::BLEND_FUNCTIONS) every node whose blend
// sphere holds P adds instead its ray polynomial f(P + s D) = qa s^2 + qb s + qc:
//   output 0: (sum w grad f(P), sum w)             output 1 (RGBA32F): sum w (qa, qb, qc)
//   output 2 (RGBA32F): (sum w M D, sum w R)  (grad f(P + s D) = grad f(P) + 2 s M D)
// and the resolve takes the root s of the summed polynomial nearest P and the summed
// gradient there. SLIM_SCALAR_COLORS: each node's colouring value v is blended too, as
// sum w v in output 1's y (blend of hits; the target is then RG32F) or w (functions).
// Nodes that do not contribute add zeros (no discard: see vtkSLIMRayQuadric).
// SLIM_GEOMETRY as in vtkSLIMNearestHitFS. Uniforms: slimNearestHit (pass-1 target),
// slimBlendFactor, slimProximity, slimWeightExponent, MCVCMatrix and those of vtkSLIMRayQuadric.

//SLIM::RayQuadric::Dec
//SLIM::BlendMath::Dec

uniform sampler2D slimNearestHit;
uniform float slimBlendFactor;
uniform float slimProximity;
uniform int slimWeightExponent;
uniform mat4 MCVCMatrix;

flat in vec4 centerMCGSOutput;
flat in vec4 coefAGSOutput;
flat in vec4 coefBGSOutput;
flat in vec2 coefCGSOutput;
flat in vec2 nodeGSOutput; // node id, colouring value

//VTK::Output::Dec

void main()
{
  vec2 px = gl_FragCoord.xy;
  vec2 nearest = texelFetch(slimNearestHit, ivec2(px), 0).xy;
  vec3 D = slimRayDirectionAt(px);
#if SLIM_GEOMETRY == 2
  // Billboards: the pass-1 picture as it is, facing the viewer (a gradient whose VC
  // normal is +z: the third row of MCVC).
  vec4 sums = vec4(MCVCMatrix[0][2], MCVCMatrix[1][2], MCVCMatrix[2][2], 1.0);
  vec4 polynomial = vec4(0.0, SLIM_SCALAR_COLORS != 0 ? nodeGSOutput.y : 0.0, 0.0, 0.0);
  bool contributes = nearest.y > 0.0;
#else
  float R = centerMCGSOutput.w;
  vec4 A;
  vec4 B;
  vec2 C;
  slimDisplayedQuadric(R, coefAGSOutput, coefBGSOutput, coefCGSOutput, A, B, C);
  vec3 P = slimRayOriginAt(px) - centerMCGSOutput.xyz + nearest.x * D;
  // The weight is taken at P, where the blend is evaluated: nodes whose blend sphere does
  // not contain P do not count.
  float w = slimWeight(length(P), slimBlendFactor * R);
  w = slimWeightExponent == 2 ? w * w : w;
#if SLIM_BLEND_FUNCTIONS
  // The node's ray polynomial f(P + s D) = qa s^2 + qb s + qc and its gradient at P (a
  // sharp node's: those of its quadric active at P).
  slimNodeActiveQuadric(nodeGSOutput.x, P, A, B, C);
  vec3 g = vec3(B.z, B.w, C.x);
  vec3 gradientP = 2.0 * slimQuadraticTimes(P, A, B) + g;
  float qa = dot(D, slimQuadraticTimes(D, A, B));
  float qb = dot(gradientP, D);
  float qc = 0.5 * dot(P, gradientP + g) + C.y;
  bool contributes = nearest.y > 0.0 && w > 0.0;
  vec4 sums = vec4(w * gradientP, w);
  vec4 polynomial = w * vec4(qa, qb, qc, SLIM_SCALAR_COLORS != 0 ? nodeGSOutput.y : 0.0);
  // w: the weighted support radius: the root of the summed polynomial counts only within
  // ProximityFactor times it of P (as the blend of hits gates each node's own hit).
  vec4 curvature = w * vec4(slimQuadraticTimes(D, A, B), R);
#else
  float s;
  vec3 gradient;
  bool root = slimNodeRootNear(nodeGSOutput.x, P, D, slimProximity * R * inversesqrt(dot(D, D)),
    slimOriented != 0, A, B, C, s, gradient);
  bool contributes = nearest.y > 0.0 && w > 0.0 && root;
  vec4 sums = vec4(w * gradient, w);
  vec4 polynomial = w * vec4(s, SLIM_SCALAR_COLORS != 0 ? nodeGSOutput.y : 0.0, 0.0, 0.0);
#endif
#endif
  // Selected, not multiplied: a non-contributing node's values may be infinite.
  gl_FragData[0] = contributes ? sums : vec4(0.0);
  gl_FragData[1] = contributes ? polynomial : vec4(0.0);
#if SLIM_BLEND_FUNCTIONS && SLIM_GEOMETRY == 0
  gl_FragData[2] = contributes ? curvature : vec4(0.0);
#endif
}
