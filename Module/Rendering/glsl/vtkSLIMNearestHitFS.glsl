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
// SLIM_PEEL (the function blend's peel, vtkSLIMMapper::RenderPeelPass): the ray starts at
// the pixel's t of slimHitStart (R of an RG32F target), which the mapper's peel
// (vtkSLIMRefineFS with slimPeel) sets behind the hits that the function blend rejected,
// so that the surface behind a node's spurious hit (its quadric beyond a crease or rim,
// inside its support) is found rather than left a hole. Only those pixels are to be drawn
// again, so this variant writes no depth: the early depth test against the peel's mask
// (depth 0 where a pixel is done) rejects the rest before the shader runs. The nearest
// hit is taken in two draws instead (slimPeelStage): 1 writes (t, 0, 0, 0), or 3e38 for
// a miss, for GL_MIN blending into slimPeelNearest's target; 2 writes (t, node id + 1, 0,
// 1) where t is that nearest, alpha 0 elsewhere (blended SRC_ALPHA, ONE_MINUS_SRC_ALPHA).
// A start marked 2 (a rejected hit inside the blended surface, moved in front of it) is
// the new hit itself: stage 2 writes (its t, node id + 1, 0, 1) from every node drawn there.

//SLIM::RayQuadric::Dec

uniform mat4 MCDCMatrix;
uniform mat4 DCVCMatrix;
uniform mat4 VCMCMatrix;
uniform vec2 slimViewportSize;
#if SLIM_PEEL
uniform sampler2D slimHitStart;
uniform sampler2D slimPeelNearest;
uniform int slimPeelStage;
#endif

flat in vec4 centerMCGSOutput;
flat in vec4 coefAGSOutput;
flat in vec4 coefBGSOutput;
flat in vec2 coefCGSOutput;
flat in vec2 nodeGSOutput;

//VTK::Output::Dec

#if defined(GL_ARB_conservative_depth) && !SLIM_PEEL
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
#if SLIM_PEEL
  vec2 start = texelFetch(slimHitStart, ivec2(px), 0).xy;
  float tStart = start.x;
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
#if SLIM_PEEL
  // The same t in both stages (the same code on the same inputs); the tolerance only
  // guards against a compiler that evaluates it differently.
  if (slimPeelStage == 1)
  {
    gl_FragData[0] = vec4(hit ? t : 3.0e38, 0.0, 0.0, 0.0);
  }
  else
  {
    float nearestT = texelFetch(slimPeelNearest, ivec2(px), 0).x;
    bool nearest = hit && t <= nearestT + 1e-6 * abs(nearestT);
    bool moved = start.y > 1.5;
    gl_FragData[0] = moved ? vec4(tStart, nodeGSOutput.x + 1.0, 0.0, 1.0)
                           : (nearest ? vec4(t, nodeGSOutput.x + 1.0, 0.0, 1.0) : vec4(0.0));
  }
#else
  gl_FragDepth = hit ? 0.5 * z + 0.5 : 1.0;
  gl_FragData[0] = vec4(t, nodeGSOutput.x + 1.0, 0.0, 0.0);
#endif
#endif
}
