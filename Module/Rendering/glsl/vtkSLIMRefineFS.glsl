//VTK::System::Dec
// vtkSLIMRefineFS (function blend, between two blend passes): moves each pixel's hit to
// the root of its summed ray polynomial (as the resolve does), so that the second blend
// takes the weights and polynomials there rather than at the nearest node's hit.
// Output (RG32F): (t + s, node id + 1), or (t, 0) where the ray passes the blend by.
in vec2 texCoord;
uniform sampler2D slimNearestHit;
uniform sampler2D slimAccumGradient;
uniform sampler2D slimAccumOffset;
uniform sampler2D slimAccumCurvature; // (sum w M D, sum w R)
uniform mat3 slimRayDirection;
uniform float slimReachFactor; // x the weighted support radius: how far the blend may move P
//SLIM::BlendMath::Dec
//VTK::Output::Dec
void main()
{
  ivec2 texel = ivec2(texCoord * vec2(textureSize(slimNearestHit, 0)));
  vec4 hit = texelFetch(slimNearestHit, texel, 0);
  vec4 sums = texelFetch(slimAccumGradient, texel, 0);
  vec4 p = texelFetch(slimAccumOffset, texel, 0);
  float weightedRadius = texelFetch(slimAccumCurvature, texel, 0).w;
  vec3 D = slimRayDirection * vec3(1.0, gl_FragCoord.xy);
  float shift;
  bool root = slimSummedRoot(p.xyz, sums.w, weightedRadius, slimReachFactor, D, shift);
  bool covered = hit.y > 0.0 && sums.w > 0.0 && root;
  gl_FragData[0] = vec4(covered ? hit.x + shift : hit.x, covered ? hit.y : 0.0, 0.0, 0.0);
}
