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
//VTK::Output::Dec
void main()
{
  ivec2 texel = ivec2(texCoord * vec2(textureSize(slimNearestHit, 0)));
  vec4 hit = texelFetch(slimNearestHit, texel, 0);
  vec4 sums = texelFetch(slimAccumGradient, texel, 0);
  vec4 p = texelFetch(slimAccumOffset, texel, 0);
  float disc = p.y * p.y - 4.0 * p.x * p.z;
  float q = -0.5 * (p.y + (p.y >= 0.0 ? 1.0 : -1.0) * sqrt(max(disc, 0.0)));
  float shift = q != 0.0 ? p.z / q : 0.0;
  // A root farther from P than the blend radius of the nodes around P is not theirs.
  float reach = slimReachFactor * texelFetch(slimAccumCurvature, texel, 0).w / max(sums.w, 1e-30);
  float along = abs(shift) * length(slimRayDirection * vec3(1.0, gl_FragCoord.xy));
  bool covered = hit.y > 0.0 && sums.w > 0.0 && disc >= 0.0 && along <= reach;
  gl_FragData[0] = vec4(covered ? hit.x + shift : hit.x, covered ? hit.y : 0.0, 0.0, 0.0);
}
