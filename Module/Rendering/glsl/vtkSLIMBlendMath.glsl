//SLIM::MathMacros::Dec
// vtkSLIMBlendMath: the blend's weight and the function blend's root, shared by the blend,
// refine and resolve shaders and by C++ (vtkSLIMShaderMath.h).

// The blending weight of a node at distance `dist` from its centre, support radius
// `support` (the blend radius): the quadratic B-spline of u = 1.5 dist / support, C1 and
// zero continuously at the rim; 0.75 at the centre (vtkSLIMQuadric::BSplineWeight).
SLIM_INLINE float slimWeight(float dist, float support)
{
  float u = 1.5f * dist / support;
  float v = 1.5f - u;
  return u < 0.5f ? 0.75f - u * u : (u < 1.5f ? 0.5f * v * v : 0.0f);
}

// The function blend on a pixel's ray P + s D (P the pass-1 hit): `shift`, the root s
// nearest P of the summed ray polynomial poly.x s^2 + poly.y s + poly.z (sum w (qa, qb,
// qc)), taken without cancellation. True when it is the blended surface: the root is real
// and no farther from P than reachFactor times the weighted support radius sumWR / sumW
// (sum w R / sum w) of the nodes around P, since a root beyond is not theirs. False
// otherwise (`shift` is then no surface point): with no real root the ray passes the
// blended surface by near P.
SLIM_INLINE bool slimSummedRoot(vec3 poly, float sumW, float sumWR, float reachFactor, vec3 D,
  SLIM_OUT(float) shift)
{
  float disc = poly.y * poly.y - 4.0f * poly.x * poly.z;
  float q = -0.5f * (poly.y + (poly.y >= 0.0f ? 1.0f : -1.0f) * sqrt(max(disc, 0.0f)));
  shift = q != 0.0f ? poly.z / q : 0.0f;
  float reach = reachFactor * sumWR / max(sumW, 1e-30f);
  return disc >= 0.0f && abs(shift) * length(D) <= reach;
}
