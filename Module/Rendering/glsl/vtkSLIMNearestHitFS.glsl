//VTK::System::Dec
// vtkSLIMNearestHitFS (pass 1, intersect): the node's quadric along the eye ray, inside its
// support sphere R; the nearest hit wins through the depth test on gl_FragDepth (computed
// from the hit, not the billboard).
// Output 0 (RGBA32F): hit position in VC, w = node id + 1 (0: no hit).
// Uniforms: VCDCMatrix and those of vtkSLIMRayQuadric.

//SLIM::RayQuadric::Dec

uniform mat4 VCDCMatrix;

flat in vec4 centerMCGSOutput;
flat in vec4 coefAGSOutput;
flat in vec4 coefBGSOutput;
flat in vec2 coefCGSOutput;
flat in vec2 nodeGSOutput;

//VTK::Output::Dec

void main()
{
  vec3 originVC;
  vec3 dirVC;
  slimEyeRay(originVC, dirVC);
  vec3 o = (VCMCMatrix * vec4(originVC, 1.0)).xyz - centerMCGSOutput.xyz;
  vec3 d = (VCMCMatrix * vec4(dirVC, 0.0)).xyz;
  float t;
  vec3 x;
  if (!slimIntersect(o, d, centerMCGSOutput.w, coefAGSOutput, coefBGSOutput, coefCGSOutput,
        -1e30, t, x))
  {
    discard;
  }
  vec3 hitVC = originVC + t * dirVC;
  vec4 clip = VCDCMatrix * vec4(hitVC, 1.0);
  float z = clip.z / clip.w;
  if (z < -1.0 || z > 1.0)
  {
    discard;
  }
  gl_FragDepth = 0.5 * z + 0.5;
  gl_FragData[0] = vec4(hitVC, nodeGSOutput.x + 1.0);
}
