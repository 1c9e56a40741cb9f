//SLIM::MathMacros::Dec
// vtkSLIMRayQuadricMath: the roots of a node's quadric along a ray, shared by the
// nearest-hit and blend fragment shaders (through vtkSLIMRayQuadric) and by C++
// (vtkSLIMShaderMath.h). Mirrors vtkSLIMQuadric.h: the quadric
//   f = a0 x^2 + a1 y^2 + a2 z^2 + a3 xy + a4 yz + a5 zx + a6 x + a7 y + a8 z + a9
// in coordinates local to the node centre, A = (a0..a3), B = (a4..a7), C = (a8, a9);
// f(x) = x.Mx + g.x + a9 with M symmetric (diagonal a0 a1 a2, off-diagonal halves of
// a3 a4 a5) and g = (a6, a7, a8), so grad f = 2Mx + g.
//
// Written for SIMD rasterizers too (Mesa's llvmpipe runs both sides of every branch): no
// loops, and branches only select values. `oriented`: only hits where the ray enters the
// surface count (dot(d, grad f) <= 0).

// M x for the symmetric quadratic part.
SLIM_INLINE vec3 slimQuadraticTimes(vec3 x, vec4 A, vec4 B)
{
  vec3 h = 0.5f * vec3(A.w, B.x, B.y); // xy, yz, zx
  return vec3(A.x * x.x + h.x * x.y + h.z * x.z, h.x * x.x + A.y * x.y + h.y * x.z,
    h.z * x.x + h.y * x.y + A.z * x.z);
}

// Roots ra, rb of qa s^2 + qb s + qc = 0 without cancellation (rb is the one of smaller
// magnitude); linear when qa is negligible over the scale `span` of s (then ra = rb).
// False when there is no real root.
SLIM_INLINE bool slimRoots(float qa, float qb, float qc, float span, SLIM_OUT(float) ra,
  SLIM_OUT(float) rb)
{
  float disc = qb * qb - 4.0f * qa * qc;
  float sq = sqrt(max(disc, 0.0f));
  float q = -0.5f * (qb + (qb >= 0.0f ? sq : -sq));
  bool linear = abs(qa) * span * span <= 1e-6f * (abs(qb) * span + abs(qc));
  float lin = -qc / qb;
  ra = linear ? lin : q / qa;
  rb = linear ? lin : ((q != 0.0f) ? qc / q : ra);
  return linear ? qb != 0.0f : disc >= 0.0f;
}

// The part t0 <= t <= t1 (t0 >= 0) of the ray o + t d (o node-local) inside the sphere
// |x| <= R; returns the discriminant (negative: the ray misses the sphere).
SLIM_INLINE float slimSphereInterval(vec3 o, vec3 d, float R, SLIM_OUT(float) t0,
  SLIM_OUT(float) t1)
{
  // The sphere from the ray's point nearest to the centre: b^2 - a (|o|^2 - R^2) would
  // cancel to noise in float for a node far smaller than its distance to the eye (holes in
  // the leaves of large trees); a (R^2 - |p|^2) is the same discriminant without it.
  float a = dot(d, d);
  float ia = 1.0f / a;
  float tc = -dot(o, d) * ia;
  vec3 p = o + tc * d;
  float disc = R * R - dot(p, p);
  float s = sqrt(max(disc, 0.0f) * ia);
  t0 = max(tc - s, 0.0f);
  t1 = tc + s;
  return disc;
}

// The quadric along e + r d as the polynomial qa r^2 + qb r + qc (pass 1, from the sphere's
// entry point e).
SLIM_INLINE void slimRayPolynomialFrom(vec3 e, vec3 d, vec4 A, vec4 B, vec2 C,
  SLIM_OUT(float) qa, SLIM_OUT(float) qb, SLIM_OUT(float) qc)
{
  vec3 Md = slimQuadraticTimes(d, A, B);
  vec3 Me = slimQuadraticTimes(e, A, B);
  vec3 g = vec3(B.z, B.w, C.x);
  qa = dot(d, Md);
  qb = 2.0f * dot(e, Md) + dot(g, d);
  qc = dot(e, Me) + dot(g, e) + C.y;
}

// The quadric along P + s d as qa s^2 + qb s + qc, from its gradient at P (pass 2, near a
// pass-1 hit); also M d and that gradient, for the gradient at a root: gradP + 2 s Md.
SLIM_INLINE void slimRayPolynomialNear(vec3 P, vec3 d, vec4 A, vec4 B, vec2 C,
  SLIM_OUT(vec3) Md, SLIM_OUT(vec3) gradP, SLIM_OUT(float) qa, SLIM_OUT(float) qb,
  SLIM_OUT(float) qc)
{
  Md = slimQuadraticTimes(d, A, B);
  vec3 g = vec3(B.z, B.w, C.x);
  gradP = 2.0f * slimQuadraticTimes(P, A, B) + g;
  qa = dot(d, Md);
  qb = dot(gradP, d);
  qc = 0.5f * dot(P, gradP + g) + C.y;
}

// Pass 1: the first root of the quadric along o + t d (o node-local) inside the sphere
// |x| <= R, facing the viewer when oriented; returns its t. Solved from the sphere entry
// point for precision.
SLIM_INLINE bool slimFirstHit(vec3 o, vec3 d, float R, bool oriented, vec4 A, vec4 B, vec2 C,
  SLIM_OUT(float) tHit)
{
  float t0;
  float t1;
  float disc = slimSphereInterval(o, d, R, t0, t1);
  vec3 e = o + t0 * d;
  float span = t1 - t0;
  float qa;
  float qb;
  float qc;
  slimRayPolynomialFrom(e, d, A, B, C, qa, qb, qc);
  float ra;
  float rb;
  bool real = slimRoots(qa, qb, qc, span, ra, rb);
  float r0 = min(ra, rb);
  float r1 = max(ra, rb);
  float lo = -1e-6f * span;
  float hi = span * (1.0f + 1e-6f);
  // d . grad f at e + r d is the derivative qb + 2 qa r.
  bool ok0 = r0 >= lo && r0 <= hi && (!oriented || qb + 2.0f * qa * r0 <= 0.0f);
  bool ok1 = r1 >= lo && r1 <= hi && (!oriented || qb + 2.0f * qa * r1 <= 0.0f);
  tHit = t0 + (ok0 ? r0 : r1);
  return disc >= 0.0f && t1 >= 0.0f && real && (ok0 || ok1);
}

// Pass 2: the root of the quadric along P + s d (P node-local, on the pixel's ray) nearest
// to P with |s| <= gate, facing the viewer when oriented; its s and the gradient there.
SLIM_INLINE bool slimRootNear(vec3 P, vec3 d, float gate, bool oriented, vec4 A, vec4 B,
  vec2 C, SLIM_OUT(float) sHit, SLIM_OUT(vec3) gradHit)
{
  vec3 Md;
  vec3 gradP;
  float qa;
  float qb;
  float qc;
  slimRayPolynomialNear(P, d, A, B, C, Md, gradP, qa, qb, qc);
  float ra;
  float rb;
  bool real = slimRoots(qa, qb, qc, gate, ra, rb);
  float lim = gate * (1.0f + 1e-6f);
  bool okA = abs(ra) <= lim && (!oriented || qb + 2.0f * qa * ra <= 0.0f);
  bool okB = abs(rb) <= lim && (!oriented || qb + 2.0f * qa * rb <= 0.0f);
  sHit = (okA && (!okB || abs(ra) < abs(rb))) ? ra : rb;
  gradHit = gradP + 2.0f * sHit * Md;
  return real && (okA || okB);
}
