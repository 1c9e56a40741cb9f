//VTK::System::Dec
#ifdef GL_ARB_conservative_depth
#extension GL_ARB_conservative_depth : enable
#endif
// vtkSLIMNearestHitFS (pass 1, intersect): the node's quadric along the pixel's eye ray,
// inside its support sphere R; the nearest hit wins through the depth test on
// gl_FragDepth (computed from the hit, not the billboard). A miss writes the far depth,
// which fails the GL_LESS test against the cleared buffer: no discard, so that SIMD
// rasterizers need not mask the rest of the shader.
// Output 0 (RG32F): (t, node id + 1) where the hit is O + t D (vtkSLIMRayQuadric); 0: no hit.
// SLIM_GEOMETRY (defined by the mapper): 0 the node's quadric, 1 its support sphere,
// 2 its billboard. Uniforms: MCDCMatrix, DCVCMatrix, VCMCMatrix, slimViewportSize and
// those of vtkSLIMRayQuadric.
// SLIM_BLEND_FUNCTIONS: the ray starts at the pixel's t of slimHitStart (R of an RG32F
// target; 0 in the first pass): the mapper's peel pass (vtkSLIMRefineFS with
// slimPeel) sets it behind the hits that the function blend rejected, so that the
// surface behind a node's spurious hit (its quadric beyond a crease or rim, inside its
// support) is found rather than left a hole.

//SLIM::RayQuadric::Dec

uniform mat4 MCDCMatrix;
uniform mat4 DCVCMatrix;
uniform mat4 VCMCMatrix;
uniform vec2 slimViewportSize;
#if SLIM_BLEND_FUNCTIONS
uniform sampler2D slimHitStart;
#endif

flat in vec4 centerMCGSOutput;
flat in vec4 coefAGSOutput;
flat in vec4 coefBGSOutput;
flat in vec2 coefCGSOutput;
flat in vec2 nodeGSOutput;

//VTK::Output::Dec

#ifdef GL_ARB_conservative_depth
// The hit lies behind the billboard (the sphere's front point).
layout(depth_greater) out float gl_FragDepth;
#endif

void main()
{
  vec2 px = gl_FragCoord.xy;
  vec3 O = slimRayOriginAt(px);
  vec3 D = slimRayDirectionAt(px);
#if SLIM_GEOMETRY == 2
  // The billboard itself, at its own depth (the sphere's front).
  vec4 vc = DCVCMatrix * vec4(2.0 * px / slimViewportSize - 1.0, 2.0 * gl_FragCoord.z - 1.0, 1.0);
  vec3 P = (VCMCMatrix * vec4(vc.xyz / vc.w, 1.0)).xyz;
  gl_FragDepth = gl_FragCoord.z;
  gl_FragData[0] = vec4(dot(P - O, D) / dot(D, D), nodeGSOutput.x + 1.0, 0.0, 0.0);
#else
  float R = centerMCGSOutput.w;
  vec4 A;
  vec4 B;
  vec2 C;
  slimDisplayedQuadric(R, coefAGSOutput, coefBGSOutput, coefCGSOutput, A, B, C);
#if SLIM_BLEND_FUNCTIONS
  float tStart = texelFetch(slimHitStart, ivec2(px), 0).x;
#else
  float tStart = 0.0;
#endif
  float t;
  bool hit = slimNodeFirstHit(nodeGSOutput.x, O + tStart * D - centerMCGSOutput.xyz, D, R,
    slimOriented != 0, A, B, C, t);
  t += tStart;
  vec4 clip = MCDCMatrix * vec4(O + t * D, 1.0);
  float z = clip.z / clip.w;
  hit = hit && z >= -1.0 && z <= 1.0;
  gl_FragDepth = hit ? 0.5 * z + 0.5 : 1.0;
  gl_FragData[0] = vec4(t, nodeGSOutput.x + 1.0, 0.0, 0.0);
#endif
}
