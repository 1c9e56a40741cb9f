//VTK::System::Dec
// vtkSLIMRefineFS (function blend, between two blend passes): moves each pixel's hit to
// the root of its summed ray polynomial (as the resolve does), so that the second blend
// takes the weights and polynomials there rather than at the nearest node's hit.
// Output (RG32F): (t + s, node id + 1), or (t, 0) where the ray passes the blend by
// (after the first iteration: (t, node id + 1), see slimKeepRejected).
// slimPeel 1 (the peel, after a blend): where the blend rejected the pass-1 hit (no root
// of the summed polynomial within reach: the hit is a node's quadric where the blended
// surface is not), (t', 1) with t' the ray parameter slimPeelStep reaches behind the hit,
// from which pass 1 starts again (vtkSLIMNearestHitFS's slimHitStart under SLIM_PEEL);
// (0, 0) elsewhere: the pixel is done. Where the rejected hit lies inside the blended
// surface (sum w f < 0 there; the function blend needs an oriented tree), the surface is
// in front of it, where no node's quadric is hit (a ray grazing a silhouette, whose
// weights change fast along it: the root with the weights frozen at the hit lies beyond
// reach): (t'', 2) instead, t'' slimInsideStep reaches in front of the hit, which the
// peel takes as the new hit itself (no ray cast) to blend the nodes there (0: never).
// slimPeel 2 (the peel's mask, reading those starts as slimNearestHit): on the pixels to
// peel, (slimMaskValue, 0, 0, 0) into the first colour target bound and zeros into the
// others (the accumulators), and depth 1, so that pass 1 and the blend start afresh there;
// the other pixels are discarded: they keep their sums and the depth (0, cleared by the
// mapper), which the early depth test of every later fragment there fails.
// slimHitsGate > 0 (the blend of hits' gate, vtkSLIMMapper::HitsBlendGate; peel only): the
// sums are the blend of hits', and a hit is rejected where their sum of weights is below
// the gate; the step behind it is slimPeelStep times the reach of the node hit
// (slimReachFactor times its radius, from slimRadii).
in vec2 texCoord;
uniform sampler2D slimNearestHit;
uniform sampler2D slimAccumGradient;
uniform sampler2D slimAccumOffset;
uniform sampler2D slimAccumCurvature; // (sum w M D, sum w R)
uniform mat3 slimRayDirection;
uniform float slimReachFactor; // x the weighted support radius: how far the blend may move P
uniform int slimPeel; // 0 refine, 1 peel start, 2 peel mask
uniform float slimPeelStep; // peel: how far behind the rejected hit, x its reach
uniform float slimInsideStep; // peel: how far in front of a rejected hit inside, x its reach
uniform float slimMaskValue; // peel mask: the first target's first component
uniform int slimKeepRejected; // 1 after the first iteration: the hits are roots already
uniform float slimHitsGate; // > 0: the blend of hits, gated (see above)
uniform samplerBuffer slimRadii; // per node its support radius, indexed by node id
//SLIM::BlendMath::Dec
//VTK::Output::Dec
void main()
{
  ivec2 texel = ivec2(texCoord * vec2(textureSize(slimNearestHit, 0)));
  vec4 hit = texelFetch(slimNearestHit, texel, 0);
  if (slimPeel == 2)
  {
    if (hit.y == 0.0)
    {
      discard;
    }
    gl_FragData[0] = vec4(slimMaskValue, 0.0, 0.0, 0.0);
    gl_FragData[1] = vec4(0.0);
    gl_FragData[2] = vec4(0.0);
    gl_FragDepth = 1.0;
    return;
  }
  vec4 sums = texelFetch(slimAccumGradient, texel, 0);
  vec4 p = texelFetch(slimAccumOffset, texel, 0);
  float weightedRadius = texelFetch(slimAccumCurvature, texel, 0).w;
  vec3 D = slimRayDirection * vec3(1.0, gl_FragCoord.xy);
  float shift;
  bool root = slimSummedRoot(p.xyz, sums.w, weightedRadius, slimReachFactor, D, shift);
  bool covered = hit.y > 0.0 && sums.w > 0.0 && root;
  float reach = slimReachFactor * weightedRadius / max(sums.w, 1e-30) * inversesqrt(dot(D, D));
  bool rejected = hit.y > 0.0 && !covered;
  bool inside = slimInsideStep > 0.0 && p.z < 0.0;
  if (slimHitsGate > 0.0)
  {
    // Uniform: one side runs. (The blend of hits sums no polynomial: slimInsideStep is 0.)
    rejected = hit.y > 0.0 && sums.w < slimHitsGate;
    float radius = texelFetch(slimRadii, int(max(hit.y - 1.0, 0.0))).r;
    reach = slimReachFactor * radius * inversesqrt(dot(D, D));
  }
  float step = inside ? -slimInsideStep * reach : slimPeelStep * reach;
  vec4 peel = rejected
    ? vec4(hit.x + sign(step) * max(abs(step), 1e-6 * abs(hit.x)), inside ? 2.0 : 1.0, 0.0, 0.0)
    : vec4(0.0);
  // A hit that an earlier iteration moved to a root stays where it is when no root lies
  // within reach of it any more (the weights changed under it): it is a point of the
  // previous blend, not a miss (dropping it left pinholes).
  bool keep = covered || (slimKeepRejected != 0 && hit.y > 0.0);
  vec4 refined = vec4(covered ? hit.x + shift : hit.x, keep ? hit.y : 0.0, 0.0, 0.0);
  gl_FragData[0] = slimPeel != 0 ? peel : refined;
  gl_FragDepth = gl_FragCoord.z;
}
