//VTK::System::Dec
#ifdef GL_ARB_conservative_depth
#extension GL_ARB_conservative_depth : enable
#endif
// vtkSLIMNearestHitFS (pass 1, intersect): the node's quadric along the eye ray, inside its
// support sphere R; the nearest hit wins through the depth test on gl_FragDepth (computed
// from the hit, not the billboard).
// Output 0 (RGBA32F): hit position in VC, w = node id + 1 (0: no hit).
// Uniforms: MCVCMatrix, MCDCMatrix and those of vtkSLIMRayQuadric.

//SLIM::RayQuadric::Dec

uniform mat4 MCVCMatrix;
uniform mat4 MCDCMatrix;
uniform mat4 DCVCMatrix;
uniform vec2 slimViewportSize;
uniform int slimGeometry; // 0: the node's quadric, 1: its support sphere, 2: its billboard

flat in vec4 centerMCGSOutput;
flat in vec4 coefAGSOutput;
flat in vec4 coefBGSOutput;
flat in vec2 coefCGSOutput;
flat in vec2 nodeGSOutput;
flat in vec4 centerVCGSOutput;
flat in vec4 centerDCGSOutput;
noperspective in vec3 rayOriginGSOutput;
noperspective in vec3 rayDirGSOutput;

//VTK::Output::Dec

#ifdef GL_ARB_conservative_depth
// The hit lies behind the billboard (the sphere's front point): early depth tests stay valid.
layout(depth_greater) out float gl_FragDepth;
#endif

void main()
{
  if (slimGeometry == 2)
  {
    // The billboard itself, at its own depth (the sphere's front).
    vec4 ndc = vec4(2.0 * gl_FragCoord.xy / slimViewportSize - 1.0, 2.0 * gl_FragCoord.z - 1.0, 1.0);
    vec4 vc = DCVCMatrix * ndc;
    gl_FragDepth = gl_FragCoord.z;
    gl_FragData[0] = vec4(vc.xyz / vc.w, nodeGSOutput.x + 1.0);
    return;
  }
  vec4 A = coefAGSOutput;
  vec4 B = coefBGSOutput;
  vec2 C = coefCGSOutput;
  float R = centerMCGSOutput.w;
  if (slimGeometry == 1)
  {
    // The support sphere (just inside, so that its roots are inside the support).
    A = vec4(1.0, 1.0, 1.0, 0.0);
    B = vec4(0.0);
    C = vec2(0.0, -0.998 * R * R);
  }
  float t;
  vec3 x;
  if (!slimIntersect(rayOriginGSOutput, rayDirGSOutput, R, A, B, C, -1e30, t, x))
  {
    discard;
  }
  vec4 clip = centerDCGSOutput + MCDCMatrix * vec4(x, 0.0);
  float z = clip.z / clip.w;
  if (z < -1.0 || z > 1.0)
  {
    discard;
  }
  gl_FragDepth = 0.5 * z + 0.5;
  gl_FragData[0] = vec4(centerVCGSOutput.xyz + mat3(MCVCMatrix) * x, nodeGSOutput.x + 1.0);
}
