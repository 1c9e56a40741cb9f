//SLIM::MathMacros::Dec
// vtkSLIMSharpMath: a sharp node's function along a ray (docs/sharp-features.md), shared by
// the nearest-hit and blend fragment shaders (through vtkSLIMSharp.glsl) and by C++
// (vtkSLIMShaderMath.h). Mirrors vtkSLIMSharpFunction.h: up to three quadrics f0, f1, f2
// (each as vtkSLIMRayQuadricMath's A, B, C, local to the node centre) combined by min/max
// as the kind code says (bits 0-1: count - 1; bit 2: max(f0, f1) else min; bit 3: max with
// f2 else min). The value is the chosen function's (the one the min/max selects), the
// gradient that function's gradient.
//
// A root of the combination is a root of some fk where fk is the chosen function: with fk
// set to exactly 0, the others leave the combination at 0 (vtkSLIMSharp::IntersectRay, the
// tested model). Written as vtkSLIMRayQuadricMath is: no loops, branches only select.
// Needs vtkSLIMRayQuadricMath before it. (`active` is reserved in GLSL: "chosen" here.)

// f(x) of one quadric.
SLIM_INLINE float slimQuadricValue(vec3 x, vec4 A, vec4 B, vec2 C)
{
  return dot(x, slimQuadraticTimes(x, A, B)) + dot(vec3(B.z, B.w, C.x), x) + C.y;
}

// The kind's min/max of v0, v1, v2 (v2 unused for an edge, v1 and v2 for kind 0); `chosen`
// is the index of the function selected (ties: the lower index), as vtkSLIMSharp::Combine.
SLIM_INLINE float slimSharpCombine(int kind, float v0, float v1, float v2, SLIM_OUT(int) chosen)
{
  int count = (kind & 3) + 1;
  bool take1 = count >= 2 && ((kind & 4) != 0 ? v1 > v0 : v1 < v0);
  float v01 = take1 ? v1 : v0;
  bool take2 = count == 3 && ((kind & 8) != 0 ? v2 > v01 : v2 < v01);
  chosen = take2 ? 2 : (take1 ? 1 : 0);
  return take2 ? v2 : v01;
}

// Whether function k (0 to 2) is the chosen one at x, its own value taken as exactly 0.
SLIM_INLINE bool slimSharpActiveAt(int kind, int k, vec3 x, vec4 A0, vec4 B0, vec2 C0, vec4 A1,
  vec4 B1, vec2 C1, vec4 A2, vec4 B2, vec2 C2)
{
  float v0 = k == 0 ? 0.0f : slimQuadricValue(x, A0, B0, C0);
  float v1 = k == 1 ? 0.0f : slimQuadricValue(x, A1, B1, C1);
  float v2 = k == 2 ? 0.0f : slimQuadricValue(x, A2, B2, C2);
  int chosen;
  return slimSharpCombine(kind, v0, v1, v2, chosen) == 0.0f;
}

// The coefficients of the function chosen at x (f0 for kind 0) and its index.
SLIM_INLINE int slimSharpActiveQuadric(int kind, vec3 x, vec4 A1, vec4 B1, vec2 C1, vec4 A2,
  vec4 B2, vec2 C2, SLIM_INOUT(vec4) A, SLIM_INOUT(vec4) B, SLIM_INOUT(vec2) C)
{
  int chosen;
  slimSharpCombine(kind, slimQuadricValue(x, A, B, C), slimQuadricValue(x, A1, B1, C1),
    slimQuadricValue(x, A2, B2, C2), chosen);
  A = chosen == 2 ? A2 : (chosen == 1 ? A1 : A);
  B = chosen == 2 ? B2 : (chosen == 1 ? B1 : B);
  C = chosen == 2 ? C2 : (chosen == 1 ? C1 : C);
  return chosen;
}

// Keeps the candidate root r (ray parameter from the same origin) when `ok` and nearer
// than the best so far (by |r| when `absolute`, else by r).
SLIM_INLINE void slimSharpKeep(bool ok, float r, bool absolute, int k, SLIM_INOUT(bool) found,
  SLIM_INOUT(float) best, SLIM_INOUT(int) bestK)
{
  bool better = ok && (!found || (absolute ? abs(r) < abs(best) : r < best));
  best = better ? r : best;
  bestK = better ? k : bestK;
  found = found || better;
}

// The roots r in [lo, hi] of function k's polynomial qa r^2 + qb r + qc along x + r d
// (`span` bounds them for slimRoots), facing the viewer when oriented, that are roots of the
// combination: offered to slimSharpKeep (nearest to 0 when `absolute`, else the smallest).
SLIM_INLINE void slimSharpOfferRoots(int kind, int k, vec3 x, vec3 d, float qa, float qb,
  float qc, float span, float lo, float hi, bool absolute, bool oriented, vec4 A0, vec4 B0,
  vec2 C0, vec4 A1, vec4 B1, vec2 C1, vec4 A2, vec4 B2, vec2 C2, SLIM_INOUT(bool) found,
  SLIM_INOUT(float) best, SLIM_INOUT(int) bestK)
{
  float ra;
  float rb;
  bool real = slimRoots(qa, qb, qc, span, ra, rb) && k <= (kind & 3);
  bool okA = real && ra >= lo && ra <= hi && (!oriented || qb + 2.0f * qa * ra <= 0.0f) &&
    slimSharpActiveAt(kind, k, x + ra * d, A0, B0, C0, A1, B1, C1, A2, B2, C2);
  bool okB = real && rb >= lo && rb <= hi && (!oriented || qb + 2.0f * qa * rb <= 0.0f) &&
    slimSharpActiveAt(kind, k, x + rb * d, A0, B0, C0, A1, B1, C1, A2, B2, C2);
  slimSharpKeep(okA, ra, absolute, k, found, best, bestK);
  slimSharpKeep(okB, rb, absolute, k, found, best, bestK);
}

// Pass 1's roots of function k (A, B, C) along e + r d with r in [lo, hi].
SLIM_INLINE void slimSharpFirstRoots(int kind, int k, vec3 e, vec3 d, float span, float lo,
  float hi, bool oriented, vec4 A, vec4 B, vec2 C, vec4 A0, vec4 B0, vec2 C0, vec4 A1, vec4 B1,
  vec2 C1, vec4 A2, vec4 B2, vec2 C2, SLIM_INOUT(bool) found, SLIM_INOUT(float) best,
  SLIM_INOUT(int) bestK)
{
  float qa;
  float qb;
  float qc;
  slimRayPolynomialFrom(e, d, A, B, C, qa, qb, qc);
  slimSharpOfferRoots(kind, k, e, d, qa, qb, qc, span, lo, hi, false, oriented, A0, B0, C0, A1,
    B1, C1, A2, B2, C2, found, best, bestK);
}

// Pass 1 for a sharp node: slimFirstHit for the combination of f0 (A0, B0, C0), f1, f2 by
// `kind`: the first root inside the sphere |x| <= R whose function is chosen there, facing
// the viewer when oriented (d . grad of the chosen function <= 0). Solved from the sphere
// entry point, as slimFirstHit. `activeHit`: the function hit.
SLIM_INLINE bool slimSharpFirstHit(vec3 o, vec3 d, float R, bool oriented, int kind, vec4 A0,
  vec4 B0, vec2 C0, vec4 A1, vec4 B1, vec2 C1, vec4 A2, vec4 B2, vec2 C2, SLIM_OUT(float) tHit,
  SLIM_OUT(int) activeHit)
{
  float t0;
  float t1;
  float disc = slimSphereInterval(o, d, R, t0, t1);
  vec3 e = o + t0 * d;
  float span = t1 - t0;
  float lo = -1e-6f * span;
  float hi = span * (1.0f + 1e-6f);
  bool found = false;
  float best = 0.0f;
  activeHit = 0;
  slimSharpFirstRoots(kind, 0, e, d, span, lo, hi, oriented, A0, B0, C0, A0, B0, C0, A1, B1, C1,
    A2, B2, C2, found, best, activeHit);
  slimSharpFirstRoots(kind, 1, e, d, span, lo, hi, oriented, A1, B1, C1, A0, B0, C0, A1, B1, C1,
    A2, B2, C2, found, best, activeHit);
  slimSharpFirstRoots(kind, 2, e, d, span, lo, hi, oriented, A2, B2, C2, A0, B0, C0, A1, B1, C1,
    A2, B2, C2, found, best, activeHit);
  tHit = t0 + best;
  return disc >= 0.0f && t1 >= 0.0f && found;
}

// Pass 2's roots of function k (A, B, C) along P + s d with |s| <= gate (slimRootNear's).
SLIM_INLINE void slimSharpNearRoots(int kind, int k, vec3 P, vec3 d, float gate, bool oriented,
  vec4 A, vec4 B, vec2 C, vec4 A0, vec4 B0, vec2 C0, vec4 A1, vec4 B1, vec2 C1, vec4 A2,
  vec4 B2, vec2 C2, SLIM_INOUT(bool) found, SLIM_INOUT(float) best, SLIM_INOUT(int) bestK)
{
  vec3 Md;
  vec3 gradP;
  float qa;
  float qb;
  float qc;
  slimRayPolynomialNear(P, d, A, B, C, Md, gradP, qa, qb, qc);
  float lim = gate * (1.0f + 1e-6f);
  slimSharpOfferRoots(kind, k, P, d, qa, qb, qc, gate, -lim, lim, true, oriented, A0, B0, C0,
    A1, B1, C1, A2, B2, C2, found, best, bestK);
}

// Pass 2 (blend of hits) for a sharp node: slimRootNear for the combination: the root
// nearest P with |s| <= gate whose function is chosen there, facing the viewer when
// oriented; its s and the chosen function's gradient there.
SLIM_INLINE bool slimSharpRootNear(vec3 P, vec3 d, float gate, bool oriented, int kind, vec4 A0,
  vec4 B0, vec2 C0, vec4 A1, vec4 B1, vec2 C1, vec4 A2, vec4 B2, vec2 C2, SLIM_OUT(float) sHit,
  SLIM_OUT(vec3) gradHit)
{
  bool found = false;
  float best = 0.0f;
  int k = 0;
  slimSharpNearRoots(kind, 0, P, d, gate, oriented, A0, B0, C0, A0, B0, C0, A1, B1, C1, A2, B2,
    C2, found, best, k);
  slimSharpNearRoots(kind, 1, P, d, gate, oriented, A1, B1, C1, A0, B0, C0, A1, B1, C1, A2, B2,
    C2, found, best, k);
  slimSharpNearRoots(kind, 2, P, d, gate, oriented, A2, B2, C2, A0, B0, C0, A1, B1, C1, A2, B2,
    C2, found, best, k);
  vec4 A = k == 2 ? A2 : (k == 1 ? A1 : A0);
  vec4 B = k == 2 ? B2 : (k == 1 ? B1 : B0);
  vec2 C = k == 2 ? C2 : (k == 1 ? C1 : C0);
  vec3 x = P + best * d;
  sHit = best;
  gradHit = 2.0f * slimQuadraticTimes(x, A, B) + vec3(B.z, B.w, C.x);
  return found;
}
