//VTK::System::Dec
// vtkSLIMBlendFS (pass 2, blend): each node whose blend sphere (slimBlendFactor * R) the
// ray crosses contributes its own hit nearest to the pixel's pass-1 hit P, weighted by
// the quadratic B-spline of the distance to its centre over the blend radius (zero
// continuously at the rim; vtkSLIMQuadric::BSplineWeight), raised to slimWeightExponent.
// Hits farther than slimProximity * R (in VC) from P are rejected. Additive blending
// (GL_ONE, GL_ONE) accumulates, relative to P for precision:
//   output 0: (sum w (p - P), sum w)      output 1: (sum w grad f, sum w), both in VC.
// Uniforms: slimNearestHit (pass-1 texture), slimBlendFactor, slimProximity,
// slimRadiusScaleVC (MC->VC length scale), slimWeightExponent, slimNormalMatrix (MC->VC
// for gradients), and those of vtkSLIMRayQuadric.

//SLIM::RayQuadric::Dec

uniform sampler2D slimNearestHit;
uniform float slimBlendFactor;
uniform float slimProximity;
uniform float slimRadiusScaleVC;
uniform int slimWeightExponent;
uniform mat3 slimNormalMatrix;

flat in vec4 centerMCGSOutput;
flat in vec4 coefAGSOutput;
flat in vec4 coefBGSOutput;
flat in vec2 coefCGSOutput;
flat in vec2 nodeGSOutput;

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
  vec3 originVC;
  vec3 dirVC;
  slimEyeRay(originVC, dirVC);
  float tNearest = dot(nearest.xyz - originVC, dirVC);
  vec3 o = (VCMCMatrix * vec4(originVC, 1.0)).xyz - centerMCGSOutput.xyz;
  vec3 d = (VCMCMatrix * vec4(dirVC, 0.0)).xyz;
  float R = centerMCGSOutput.w;
  float support = slimBlendFactor * R;
  float t;
  vec3 x;
  if (!slimIntersect(o, d, support, coefAGSOutput, coefBGSOutput, coefCGSOutput, tNearest, t, x))
  {
    discard;
  }
  if (abs(t - tNearest) > slimProximity * R * slimRadiusScaleVC)
  {
    discard;
  }
  float w = slimWeight(length(x), support);
  if (slimWeightExponent == 2)
  {
    w *= w;
  }
  if (w <= 0.0)
  {
    discard;
  }
  vec3 gradientVC = slimNormalMatrix * slimGradient(x, coefAGSOutput, coefBGSOutput, coefCGSOutput);
  gl_FragData[0] = vec4(w * (t - tNearest) * dirVC, w);
  gl_FragData[1] = vec4(w * gradientVC, w);
}
