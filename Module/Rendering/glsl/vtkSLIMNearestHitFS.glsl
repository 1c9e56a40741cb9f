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
  float t;
  vec3 x;
  if (!slimIntersect(rayOriginGSOutput, rayDirGSOutput, centerMCGSOutput.w, coefAGSOutput,
        coefBGSOutput, coefCGSOutput, -1e30, t, x))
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
