//VTK::System::Dec
// vtkSLIMBlendFS (pass 2, blend): each node whose blend sphere (slimBlendFactor * R)
// contains the pixel's pass-1 hit P contributes its own hit p nearest to P along the ray
// (none farther than slimProximity * R from P) and its gradient there, weighted by the
// quadratic B-spline of |P - c| over the blend radius (zero continuously at the rim;
// vtkSLIMQuadric::BSplineWeight), raised to slimWeightExponent. Taking the weight at P,
// where the blend is evaluated, rather than at each p matched the CPU reference best
// (Utilities/Benchmarks figures in the README). Additive blending
// (GL_ONE, GL_ONE) accumulates, relative to P for precision:
//   output 0: (sum w (p - P), sum w)      output 1: (sum w grad f, sum w), both in VC.
// A node whose centre is farther than (slimBlendFactor + slimProximity) R from P cannot
// contribute: that cheap test runs first.
// Uniforms: slimNearestHit (pass-1 texture), slimBlendFactor, slimProximity,
// slimRadiusScaleVC (MC->VC length scale), slimWeightExponent, slimNormalMatrix (MC->VC
// for gradients), MCVCMatrix, VCMCMatrix, and those of vtkSLIMRayQuadric.

//SLIM::RayQuadric::Dec

uniform sampler2D slimNearestHit;
uniform float slimBlendFactor;
uniform float slimProximity;
uniform float slimRadiusScaleVC;
uniform int slimWeightExponent;
uniform mat3 slimNormalMatrix;
uniform mat4 MCVCMatrix;
uniform mat4 VCMCMatrix;
uniform int slimGeometry; // as in vtkSLIMNearestHitFS

flat in vec4 centerMCGSOutput;
flat in vec4 coefAGSOutput;
flat in vec4 coefBGSOutput;
flat in vec2 coefCGSOutput;
flat in vec2 nodeGSOutput;
flat in vec4 centerVCGSOutput;
noperspective in vec3 rayOriginGSOutput;
noperspective in vec3 rayDirGSOutput;

//VTK::Output::Dec

float slimWeight(float dist, float support)
{
  float u = 1.5 * dist / support;
  if (u < 0.5)
  {
    return 0.75 - u * u;
  }
  if (u < 1.5)
  {
    float v = 1.5 - u;
    return 0.5 * v * v;
  }
  return 0.0;
}

void main()
{
  vec4 nearest = texelFetch(slimNearestHit, ivec2(gl_FragCoord.xy), 0);
  if (nearest.w <= 0.0)
  {
    discard;
  }
  if (slimGeometry == 2)
  {
    // Billboards: the pass-1 picture as it is, facing the viewer.
    gl_FragData[0] = vec4(0.0, 0.0, 0.0, 1.0);
    gl_FragData[1] = vec4(0.0, 0.0, 1.0, 1.0);
    return;
  }
  vec4 A = coefAGSOutput;
  vec4 B = coefBGSOutput;
  vec2 C = coefCGSOutput;
  if (slimGeometry == 1)
  {
    A = vec4(1.0, 1.0, 1.0, 0.0);
    B = vec4(0.0);
    C = vec2(0.0, -0.998 * centerMCGSOutput.w * centerMCGSOutput.w);
  }
  float R = centerMCGSOutput.w;
  float radiusVC = R * slimRadiusScaleVC;
  vec3 toCenter = nearest.xyz - centerVCGSOutput.xyz;
  float reach = (slimBlendFactor + slimProximity) * radiusVC;
  if (dot(toCenter, toCenter) > reach * reach)
  {
    discard;
  }
  vec3 o = rayOriginGSOutput;
  vec3 d = rayDirGSOutput;
  vec3 nearestMC = (VCMCMatrix * vec4(nearest.xyz, 1.0)).xyz - centerMCGSOutput.xyz;
  float tNearest = dot(nearestMC - o, d) / dot(d, d);
  float support = slimBlendFactor * R;
  // The weight is taken at P, where the blend is evaluated: nodes whose blend sphere does
  // not contain P do not count.
  float w = slimWeight(length(nearestMC), support);
  if (w <= 0.0)
  {
    discard;
  }
  // This node's own surface along the ray, within the proximity gate around P.
  float gateT = slimProximity * radiusVC / length(mat3(MCVCMatrix) * d);
  float t;
  vec3 x;
  if (!slimIntersectInterval(o, d, tNearest - gateT, tNearest + gateT, A, B, C, tNearest, t, x))
  {
    discard;
  }
  vec3 deltaVC = mat3(MCVCMatrix) * ((t - tNearest) * d);
  if (slimWeightExponent == 2)
  {
    w *= w;
  }
  vec3 gradientVC = slimNormalMatrix * slimGradient(x, A, B, C);
  gl_FragData[0] = vec4(w * deltaVC, w);
  gl_FragData[1] = vec4(w * gradientVC, w);
}
