// vtkSLIMRayQuadric: shared by the nearest-hit and blend fragment shaders (inserted at
// //SLIM::RayQuadric::Dec). Mirrors vtkSLIMQuadric.h: the quadric
//   f = a0 x^2 + a1 y^2 + a2 z^2 + a3 xy + a4 yz + a5 zx + a6 x + a7 y + a8 z + a9
// in coordinates local to the node centre, A = (a0..a3), B = (a4..a7), C = (a8, a9).
//
// The eye ray comes from vtkSLIMBillboardGS, interpolated, in node-local model
// coordinates. Uniform: slimOriented (1: only hits where the ray enters the surface,
// dot(d, grad f) < 0).

uniform int slimOriented;

float slimValue(vec3 x, vec4 A, vec4 B, vec2 C)
{
  return A.x * x.x * x.x + A.y * x.y * x.y + A.z * x.z * x.z + A.w * x.x * x.y +
    B.x * x.y * x.z + B.y * x.z * x.x + B.z * x.x + B.w * x.y + C.x * x.z + C.y;
}

vec3 slimGradient(vec3 x, vec4 A, vec4 B, vec2 C)
{
  return vec3(2.0 * A.x * x.x + A.w * x.y + B.y * x.z + B.z,
    2.0 * A.y * x.y + A.w * x.x + B.x * x.z + B.w,
    2.0 * A.z * x.z + B.x * x.y + B.y * x.x + C.x);
}

// Parameter interval [t0, t1] (t0 >= 0) of the ray o + t d inside the sphere |x| <= R.
bool slimSphereInterval(vec3 o, vec3 d, float R, out float t0, out float t1)
{
  float a = dot(d, d);
  float b = dot(o, d);
  float c = dot(o, o) - R * R;
  float disc = b * b - a * c;
  if (disc < 0.0)
  {
    return false;
  }
  float s = sqrt(disc);
  // Cancellation-free pair of roots.
  float q = -(b + (b >= 0.0 ? s : -s));
  float r0 = q / a;
  float r1 = (q != 0.0) ? c / q : r0;
  t0 = min(r0, r1);
  t1 = max(r0, r1);
  if (t1 < 0.0)
  {
    return false;
  }
  t0 = max(t0, 0.0);
  return true;
}

// Real roots of qa s^2 + qb s + qc = 0 (ascending), stable; linear when qa is negligible
// over the span. Returns the count.
int slimSolve(float qa, float qb, float qc, float span, out vec2 roots)
{
  roots = vec2(0.0);
  if (abs(qa) * span * span <= 1e-6 * (abs(qb) * span + abs(qc)))
  {
    if (qb == 0.0)
    {
      return 0;
    }
    roots.x = -qc / qb;
    return 1;
  }
  float disc = qb * qb - 4.0 * qa * qc;
  if (disc < 0.0)
  {
    return 0;
  }
  float s = sqrt(disc);
  float q = -0.5 * (qb + (qb >= 0.0 ? s : -s));
  float r0 = q / qa;
  float r1 = (q != 0.0) ? qc / q : r0;
  roots = vec2(min(r0, r1), max(r0, r1));
  return 2;
}

// Roots of the node's quadric along o + t d for t in [t0, t1], facing the viewer when
// oriented. Finds the one nearest to tTarget (tTarget = -1e30: the first).
bool slimIntersectInterval(vec3 o, vec3 d, float t0, float t1, vec4 A, vec4 B, vec2 C,
  float tTarget, out float tHit, out vec3 xHit)
{
  // Solve from the entry point for precision.
  vec3 e = o + t0 * d;
  float span = t1 - t0;
  float qa = A.x * d.x * d.x + A.y * d.y * d.y + A.z * d.z * d.z + A.w * d.x * d.y +
    B.x * d.y * d.z + B.y * d.z * d.x;
  float qb = dot(slimGradient(e, A, B, C), d);
  float qc = slimValue(e, A, B, C);
  vec2 roots;
  int n = slimSolve(qa, qb, qc, span, roots);
  bool found = false;
  float best = 1e30;
  for (int i = 0; i < n; ++i)
  {
    float s = (i == 0) ? roots.x : roots.y;
    if (s < -1e-6 * span || s > span * (1.0 + 1e-6))
    {
      continue;
    }
    vec3 x = e + s * d;
    if (slimOriented != 0 && dot(slimGradient(x, A, B, C), d) > 0.0)
    {
      continue;
    }
    float t = t0 + s;
    float score = abs(t - tTarget);
    if (!found || score < best)
    {
      found = true;
      best = score;
      tHit = t;
      xHit = x;
    }
  }
  return found;
}

// The same inside the sphere |x| <= R.
bool slimIntersect(vec3 o, vec3 d, float R, vec4 A, vec4 B, vec2 C, float tTarget,
  out float tHit, out vec3 xHit)
{
  float t0;
  float t1;
  if (!slimSphereInterval(o, d, R, t0, t1))
  {
    return false;
  }
  return slimIntersectInterval(o, d, t0, t1, A, B, C, tTarget, tHit, xHit);
}
