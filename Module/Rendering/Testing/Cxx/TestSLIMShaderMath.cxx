// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The shaders' own math (glsl/vtkSLIM*Math.glsl) run on the CPU through GLM
// (vtkSLIMShaderMath.h), no GL: the ray-quadric roots against the double-precision
// kernels of vtkSLIMQuadric.h (random, linear, tangent, no root, oriented), the blend's
// B-spline weight against vtkSLIMQuadric::BSplineWeight, the billboard bound against the
// projections of random spheres (perspective and parallel: it holds them, and it is
// tight), the back-facing test against sampled rays, and the function blend's summed root
// with its reach gate.
#include "vtkSLIMShaderMath.h"

#include "vtkSLIMQuadric.h"

#include "slimTestUtilities.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <string>

namespace
{
using slimglsl::mat4;
using slimglsl::vec2;
using slimglsl::vec3;
using slimglsl::vec4;

using slimtest::Expect;

/// The ten coefficients of a node as the shaders take them (A = a0..a3, B = a4..a7,
/// C = a8, a9).
struct Quadric
{
  double a[10];
  vec4 A() const { return vec4(a[0], a[1], a[2], a[3]); }
  vec4 B() const { return vec4(a[4], a[5], a[6], a[7]); }
  vec2 C() const { return vec2(a[8], a[9]); }
};

/// Double-precision reference of slimFirstHit: the smallest root of the quadric along
/// o + t d (o node-local) with t >= 0 inside the sphere |x| <= R, entering the surface
/// when oriented. Also how safe the case is: the root's relative distance to the ends of
/// the interval and to a double root (0 when near either: float may decide either way).
bool ReferenceFirstHit(const Quadric& q,
  const double o[3],
  const double d[3],
  double R,
  bool oriented,
  double& t,
  double& margin)
{
  margin = 1.0;
  const double a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
  const double disc = b * b - a * (o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - R * R);
  if (disc <= 0.0)
  {
    margin = std::abs(disc) / (b * b + 1e-30);
    return false;
  }
  const double t0 = std::max(0.0, (-b - std::sqrt(disc)) / a);
  const double t1 = (-b + std::sqrt(disc)) / a;
  if (t1 < 0.0)
  {
    return false;
  }
  double A, B, C;
  vtkSLIMQuadric::RayPolynomial(q.a, o, d, A, B, C);
  double roots[2];
  const int n = vtkSLIMQuadric::SolveQuadratic(A, B, C, t1, roots);
  const double span = t1 - t0;
  const double polyDisc = B * B - 4 * A * C;
  if (n == 2)
  {
    margin = std::min(margin, std::abs(polyDisc) / (B * B + std::abs(4 * A * C) + 1e-30));
  }
  bool found = false;
  for (int k = 0; k < n; ++k)
  {
    const double r = roots[k];
    margin = std::min(margin, std::min(std::abs(r - t0), std::abs(r - t1)) / (span + 1e-30));
    const bool facing = !oriented || B + 2 * A * r <= 0.0;
    if (!found && r >= t0 && r <= t1 && facing)
    {
      t = r;
      found = true;
    }
  }
  return found;
}

void TestRoots()
{
  // (s - 2)(s + 3) = s^2 + s - 6: ra = q / qa is the larger in magnitude.
  float ra = 0.0f, rb = 0.0f;
  Expect(slimglsl::slimRoots(1.0f, 1.0f, -6.0f, 10.0f, ra, rb), "roots of s^2 + s - 6");
  Expect(std::abs(ra + 3.0f) < 1e-6f && std::abs(rb - 2.0f) < 1e-6f, "roots -3 and 2");
  // Without cancellation: s^2 - 1e4 s + 1 has the small root 1e-4 accurate in float.
  Expect(slimglsl::slimRoots(1.0f, -1e4f, 1.0f, 1e4f, ra, rb) && std::abs(rb - 1e-4f) < 1e-10f,
    "small root without cancellation");
  // Linear (qa negligible over the span): the one root of 2 s - 4, twice.
  Expect(slimglsl::slimRoots(1e-12f, 2.0f, -4.0f, 1.0f, ra, rb) && ra == rb &&
      std::abs(ra - 2.0f) < 1e-6f,
    "linear root");
  Expect(!slimglsl::slimRoots(0.0f, 0.0f, 1.0f, 1.0f, ra, rb), "constant: no root");
  Expect(!slimglsl::slimRoots(1.0f, 0.0f, 1.0f, 1.0f, ra, rb), "s^2 + 1: no root");
}

void TestFirstHitRandom(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0, hits = 0;
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i)
  {
    Quadric q;
    for (double& c : q.a)
    {
      c = u(rng);
    }
    const double R = 0.5 + 0.5 * (u(rng) + 1.0);
    // Rays from outside and from inside the sphere, through a point near the centre.
    const double scale = i % 4 == 0 ? 0.5 : 4.0;
    const double o[3] = { scale * u(rng), scale * u(rng), scale * u(rng) };
    const double through[3] = { 0.7 * u(rng), 0.7 * u(rng), 0.7 * u(rng) };
    const double d[3] = { through[0] - o[0], through[1] - o[1], through[2] - o[2] };
    const bool oriented = i % 2 == 1;
    double t = 0.0, margin = 0.0;
    const bool ref = ReferenceFirstHit(q, o, d, R, oriented, t, margin);
    if (margin < 1e-3)
    {
      continue; // float may decide either way
    }
    float tf = 0.0f;
    const bool hit = slimglsl::slimFirstHit(
      vec3(o[0], o[1], o[2]), vec3(d[0], d[1], d[2]), float(R), oriented, q.A(), q.B(), q.C(), tf);
    ++compared;
    Expect(hit == ref, "first hit agrees with the double reference, case " + std::to_string(i));
    if (hit && ref)
    {
      ++hits;
      worst = std::max(worst, std::abs(tf - t) / (1.0 + t));
    }
  }
  std::cout << "first hit: " << compared << " cases compared, " << hits
            << " hits, worst relative t error " << worst << "\n";
  Expect(compared > 10000 && hits > 2000, "enough random first-hit cases");
  Expect(worst < 1e-4, "first hit t within 1e-4 (1 + t) of the double reference");
}

void TestFirstHitDegenerate()
{
  const vec3 d(0.0f, 0.0f, 1.0f);
  float t = 0.0f;
  // Linear node (the plane z = 0.25): qa = 0.
  Quadric plane = { { 0, 0, 0, 0, 0, 0, 0, 0, 1, -0.25 } };
  Expect(slimglsl::slimFirstHit(
           vec3(0.1f, 0.2f, -3.0f), d, 1.0f, false, plane.A(), plane.B(), plane.C(), t) &&
      std::abs(t - 3.25f) < 1e-5f,
    "linear node: the plane's hit");
  // Oriented: f < 0 below the plane, so the ray going up leaves the inside
  // (d . grad f > 0): oriented trees discard that hit.
  Expect(!slimglsl::slimFirstHit(
           vec3(0.1f, 0.2f, -3.0f), d, 1.0f, true, plane.A(), plane.B(), plane.C(), t),
    "oriented: a ray leaving the surface has no hit");
  Expect(slimglsl::slimFirstHit(
           vec3(0.1f, 0.2f, 3.0f), -d, 1.0f, true, plane.A(), plane.B(), plane.C(), t) &&
      std::abs(t - 2.75f) < 1e-5f,
    "oriented: a ray entering the surface hits");
  // The sphere |x| = 0.5 inside the support R = 1.
  Quadric sphere = { { 1, 1, 1, 0, 0, 0, 0, 0, 0, -0.25 } };
  Expect(slimglsl::slimFirstHit(
           vec3(0.0f, 0.0f, -5.0f), d, 1.0f, true, sphere.A(), sphere.B(), sphere.C(), t) &&
      std::abs(t - 4.5f) < 1e-5f,
    "sphere: the front hit");
  // From inside the quadric sphere: only the exit, which faces away.
  Expect(slimglsl::slimFirstHit(
           vec3(0.0f, 0.0f, 0.0f), d, 1.0f, false, sphere.A(), sphere.B(), sphere.C(), t) &&
      std::abs(t - 0.5f) < 1e-6f,
    "inside: the exit when not oriented");
  Expect(!slimglsl::slimFirstHit(
           vec3(0.0f, 0.0f, 0.0f), d, 1.0f, true, sphere.A(), sphere.B(), sphere.C(), t),
    "inside: no hit when oriented");
  // Tangent to the quadric sphere (a double root at t = 5): hit or not, never elsewhere.
  if (slimglsl::slimFirstHit(
        vec3(0.5f, 0.0f, -5.0f), d, 1.0f, false, sphere.A(), sphere.B(), sphere.C(), t))
  {
    Expect(std::abs(t - 5.0f) < 1e-2f, "tangent: the double root");
  }
  Expect(slimglsl::slimFirstHit(
           vec3(0.499f, 0.0f, -5.0f), d, 1.0f, false, sphere.A(), sphere.B(), sphere.C(), t),
    "just inside the tangent: a hit");
  Expect(!slimglsl::slimFirstHit(
           vec3(0.501f, 0.0f, -5.0f), d, 1.0f, false, sphere.A(), sphere.B(), sphere.C(), t),
    "just outside the tangent: no hit");
  // No root: the ray misses the quadric; misses the support; the node is behind the eye.
  Expect(!slimglsl::slimFirstHit(
           vec3(0.7f, 0.0f, -5.0f), d, 1.0f, false, sphere.A(), sphere.B(), sphere.C(), t),
    "the ray misses the quadric");
  Expect(!slimglsl::slimFirstHit(
           vec3(1.5f, 0.0f, -5.0f), d, 1.0f, false, plane.A(), plane.B(), plane.C(), t),
    "the ray misses the support sphere");
  Expect(!slimglsl::slimFirstHit(
           vec3(0.0f, 0.0f, 5.0f), d, 1.0f, false, sphere.A(), sphere.B(), sphere.C(), t),
    "the node is behind the ray's origin");
  // A root outside the support: the plane z = 2 seen through a support of radius 1.
  Quadric far = { { 0, 0, 0, 0, 0, 0, 0, 0, 1, -2 } };
  Expect(
    !slimglsl::slimFirstHit(vec3(0.0f, 0.0f, -5.0f), d, 1.0f, false, far.A(), far.B(), far.C(), t),
    "a root outside the support does not count");
}

void TestRootNear(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  double worstS = 0.0, worstGrad = 0.0;
  for (int i = 0; i < 20000; ++i)
  {
    Quadric q;
    for (double& c : q.a)
    {
      c = u(rng);
    }
    const double P[3] = { u(rng), u(rng), u(rng) };
    const double d[3] = { u(rng), u(rng), u(rng) };
    const double gate = 0.5 + 0.5 * (u(rng) + 1.0);
    double A, B, C;
    vtkSLIMQuadric::RayPolynomial(q.a, P, d, A, B, C);
    double roots[2];
    const int n = vtkSLIMQuadric::SolveQuadratic(A, B, C, gate, roots);
    // The reference: the root of smallest |s| within the gate (not oriented).
    bool ref = false;
    double s = 0.0;
    double margin = n == 2 ? std::abs(B * B - 4 * A * C) / (B * B + std::abs(4 * A * C)) : 1.0;
    for (int k = 0; k < n; ++k)
    {
      margin = std::min(margin, std::abs(std::abs(roots[k]) - gate) / gate);
      if (std::abs(roots[k]) <= gate && (!ref || std::abs(roots[k]) < std::abs(s)))
      {
        s = roots[k];
        ref = true;
      }
    }
    if (n == 2)
    {
      margin = std::min(margin, std::abs(std::abs(roots[0]) - std::abs(roots[1])));
    }
    if (margin < 1e-3)
    {
      continue;
    }
    float sf = 0.0f;
    vec3 grad(0.0f);
    const bool hit = slimglsl::slimRootNear(vec3(P[0], P[1], P[2]),
      vec3(d[0], d[1], d[2]),
      float(gate),
      false,
      q.A(),
      q.B(),
      q.C(),
      sf,
      grad);
    ++compared;
    Expect(hit == ref, "root near P agrees with the double reference, case " + std::to_string(i));
    if (hit && ref)
    {
      worstS = std::max(worstS, std::abs(sf - s));
      const double x[3] = { P[0] + s * d[0], P[1] + s * d[1], P[2] + s * d[2] };
      double g[3];
      vtkSLIMQuadric::Gradient(q.a, x, g);
      for (int k = 0; k < 3; ++k)
      {
        worstGrad = std::max(worstGrad, std::abs(grad[k] - g[k]) / (1.0 + std::abs(g[k])));
      }
    }
  }
  std::cout << "root near P: " << compared << " cases, worst |s| error " << worstS
            << ", worst gradient error " << worstGrad << "\n";
  Expect(compared > 10000, "enough random root-near cases");
  Expect(worstS < 1e-4 && worstGrad < 1e-3, "root near P and its gradient match the reference");
}

void TestWeight()
{
  double worst = 0.0;
  for (int i = 0; i <= 2400; ++i)
  {
    const double s = 1.5 * (1 + i % 7);
    const double d = s * 1.2 * i / 2400.0;
    const double ref = vtkSLIMQuadric::BSplineWeight(d, s);
    worst = std::max(worst, std::abs(slimglsl::slimWeight(float(d), float(s)) - ref));
  }
  Expect(worst < 1e-6, "B-spline weight matches vtkSLIMQuadric::BSplineWeight");
  Expect(slimglsl::slimWeight(0.0f, 1.0f) == 0.75f && slimglsl::slimWeight(1.0f, 1.0f) == 0.0f,
    "weight 0.75 at the centre, 0 at the rim");
}

void TestSummedRoot()
{
  float shift = 0.0f;
  const vec3 D(0.0f, 2.0f, 0.0f); // |D| = 2
  // w (s - 0.3)(s + 5) with w = 2: the root nearest P is 0.3, 0.6 along the ray.
  const vec3 poly(2.0f, 2.0f * 4.7f, 2.0f * -1.5f);
  Expect(
    slimglsl::slimSummedRoot(poly, 2.0f, 2.0f, 1.0f, D, shift) && std::abs(shift - 0.3f) < 1e-6f,
    "summed root: the root nearest P");
  // Reach: reachFactor sum w R / sum w against |shift| |D| = 0.6.
  Expect(
    slimglsl::slimSummedRoot(poly, 2.0f, 2.0f * 0.61f, 1.0f, D, shift), "summed root within reach");
  Expect(!slimglsl::slimSummedRoot(poly, 2.0f, 2.0f * 0.59f, 1.0f, D, shift),
    "summed root beyond reach");
  Expect(slimglsl::slimSummedRoot(poly, 2.0f, 2.0f * 0.59f, 1.1f, D, shift),
    "the reach factor scales the reach");
  // The other sign: the root nearest P is -0.3 (|s| counts).
  Expect(slimglsl::slimSummedRoot(vec3(2.0f, -2.0f * 4.7f, -3.0f), 2.0f, 1.22f, 1.0f, D, shift) &&
      std::abs(shift + 0.3f) < 1e-6f,
    "summed root on the other side of P");
  // Linear sum: 2 s - 1.
  Expect(slimglsl::slimSummedRoot(vec3(0.0f, 2.0f, -1.0f), 1.0f, 10.0f, 1.0f, D, shift) &&
      std::abs(shift - 0.5f) < 1e-6f,
    "linear summed polynomial");
  // No real root (s^2 + 1): not covered, whatever the reach.
  Expect(!slimglsl::slimSummedRoot(vec3(1.0f, 0.0f, 1.0f), 1.0f, 1e6f, 1.0f, D, shift),
    "no real root: not covered");
  Expect(!slimglsl::slimSummedRoot(vec3(1.0f, 0.1f, 1.0f), 1.0f, 1e6f, 1.0f, D, shift),
    "no real root (b != 0): not covered");
  // Against the double-precision root nearest 0 of random polynomials.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 10000; ++i)
  {
    const double p[3] = { u(rng), u(rng), u(rng) };
    double roots[2];
    const int n = vtkSLIMQuadric::SolveQuadratic(p[0], p[1], p[2], 1.0, roots);
    const double disc = p[1] * p[1] - 4 * p[0] * p[2];
    if (n == 0 || std::abs(disc) < 1e-3)
    {
      continue;
    }
    const double ref = n == 1 || std::abs(roots[0]) < std::abs(roots[1]) ? roots[0] : roots[1];
    const bool covered = slimglsl::slimSummedRoot(
      vec3(p[0], p[1], p[2]), 1.0f, 1e30f, 1.0f, vec3(1.0f, 0.0f, 0.0f), shift);
    Expect(covered, "random summed polynomial with a real root is covered");
    worst = std::max(worst, std::abs(shift - ref) / (1.0 + std::abs(ref)));
  }
  Expect(worst < 1e-4, "summed root matches the double-precision root nearest 0");
}

/// A camera's view (model = world) and projection for a viewport, as the mapper uploads.
struct View
{
  mat4 MCVC;
  mat4 VCDC;
  double Composite[16];
  double Eye[3];
  double ViewDir[3];
  bool Parallel;
  vec2 Viewport;
};

View MakeView(bool parallel, int width, int height)
{
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.3, -0.2, 6.0);
  camera->SetFocalPoint(0.0, 0.1, 0.0);
  camera->SetViewUp(0.1, 1.0, 0.0);
  camera->SetViewAngle(40.0);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(2.0);
  camera->SetClippingRange(0.1, 50.0);
  const double aspect = double(width) / height;
  View v;
  v.MCVC = slimglsl::FromRowMajor(&camera->GetViewTransformMatrix()->Element[0][0]);
  v.VCDC =
    slimglsl::FromRowMajor(&camera->GetProjectionTransformMatrix(aspect, -1, 1)->Element[0][0]);
  vtkMatrix4x4::DeepCopy(v.Composite, camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  camera->GetPosition(v.Eye);
  camera->GetDirectionOfProjection(v.ViewDir);
  v.Parallel = parallel;
  v.Viewport = vec2(width, height);
  return v;
}

/// NDC of a world point (double); false behind the eye.
bool Project(const View& v, const double p[3], double ndc[3])
{
  double h[4];
  for (int r = 0; r < 4; ++r)
  {
    h[r] = v.Composite[4 * r] * p[0] + v.Composite[4 * r + 1] * p[1] +
      v.Composite[4 * r + 2] * p[2] + v.Composite[4 * r + 3];
  }
  if (h[3] <= 0.0)
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    ndc[k] = h[k] / h[3];
  }
  return true;
}

void TestBillboardBound(bool parallel, std::mt19937& rng)
{
  const std::string kind = parallel ? "parallel" : "perspective";
  const View v = MakeView(parallel, 300, 200);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const float margin = 0.25f;
  int inside = 0, culled = 0;
  double worstExcess = 0.0;
  for (int i = 0; i < 2000; ++i)
  {
    // Spheres around the view, some reaching the eye, some behind it.
    const double c[3] = { 4 * u(rng), 4 * u(rng), 4 * u(rng) + (i % 10 == 0 ? 5.0 : 0.0) };
    const double R = 0.02 + 0.6 * (u(rng) + 1.0);
    const float radiusScale = i % 3 == 0 ? 1.5f : 1.0f;
    const double r = R * radiusScale;
    vec2 lo, hi;
    float depth = 0.0f, side = 0.0f;
    const bool kept = slimglsl::slimBillboardBound(vec4(c[0], c[1], c[2], R),
      v.MCVC,
      v.VCDC,
      parallel,
      radiusScale,
      radiusScale,
      v.Viewport,
      margin,
      lo,
      hi,
      depth,
      side);
    // The silhouette, sampled densely on the sphere: clamped to the viewport, it must lie
    // in [lo, hi]; in front of the depth bound.
    double box[2][2] = { { 1e30, 1e30 }, { -1e30, -1e30 } };
    bool seen = false, behind = false;
    const int n = 48;
    for (int a = 0; a <= n; ++a)
    {
      const double theta = M_PI * a / n;
      for (int b = 0; b < 2 * n; ++b)
      {
        const double phi = M_PI * b / n;
        const double p[3] = { c[0] + r * std::sin(theta) * std::cos(phi),
          c[1] + r * std::sin(theta) * std::sin(phi),
          c[2] + r * std::cos(theta) };
        double ndc[3];
        if (!Project(v, p, ndc))
        {
          behind = true;
          continue;
        }
        for (int k = 0; k < 2; ++k)
        {
          box[0][k] = std::min(box[0][k], ndc[k]);
          box[1][k] = std::max(box[1][k], ndc[k]);
        }
        const bool visible = std::abs(ndc[0]) < 1 && std::abs(ndc[1]) < 1;
        seen = seen || visible;
        if (visible && kept)
        {
          const double e = 1e-5;
          Expect(
            ndc[0] >= lo.x - e && ndc[0] <= hi.x + e && ndc[1] >= lo.y - e && ndc[1] <= hi.y + e,
            kind + " bound holds the projected sphere, case " + std::to_string(i));
          // (The depth bound is clamped to the near plane, NDC -1.)
          Expect(ndc[2] < -1 || ndc[2] >= depth - 1e-5,
            kind + " depth bound in front, case " + std::to_string(i));
        }
      }
    }
    if (!kept)
    {
      ++culled;
      Expect(!seen, kind + " culled sphere is outside the view, case " + std::to_string(i));
      continue;
    }
    const vec2 sides = 0.5f * (hi - lo) * v.Viewport + margin;
    Expect(std::abs(side - std::max(sides.x, sides.y)) < 1e-4f, kind + " side in pixels");
    // Tightness: a bound inside the viewport of a sphere wholly in front of the eye is at
    // most 1% (plus 1e-4 NDC) wider than the sampled projection on either axis.
    if (!behind && lo.x > -1 && lo.y > -1 && hi.x < 1 && hi.y < 1)
    {
      ++inside;
      for (int k = 0; k < 2; ++k)
      {
        const double extent = box[1][k] - box[0][k];
        const double bound = (k == 0 ? hi.x - lo.x : hi.y - lo.y);
        worstExcess = std::max(worstExcess, (bound - extent) / extent);
        Expect(bound <= 1.01 * extent + 1e-4, kind + " bound is tight, case " + std::to_string(i));
      }
    }
  }
  std::cout << kind << " billboard bound: " << inside << " spheres inside the view, " << culled
            << " culled, worst excess width " << worstExcess << "\n";
  Expect(inside > 200 && culled > 50, kind + ": enough kept and culled spheres");
  // A sphere around the eye covers the viewport.
  vec2 lo, hi;
  float depth = 0.0f, side = 0.0f;
  if (!parallel)
  {
    Expect(slimglsl::slimBillboardBound(vec4(v.Eye[0], v.Eye[1], v.Eye[2], 1.0f),
             v.MCVC,
             v.VCDC,
             false,
             1.0f,
             1.0f,
             v.Viewport,
             margin,
             lo,
             hi,
             depth,
             side) &&
        lo == vec2(-1.0f) && hi == vec2(1.0f) && depth == -1.0f,
      "a sphere around the eye covers the viewport at the near plane");
    Expect(
      slimglsl::slimSphereCoversView(1.0f, 1.0f) && !slimglsl::slimSphereCoversView(2.0f, 1.0f),
      "slimSphereCoversView");
  }
}

void TestFacesAway(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (bool parallel : { false, true })
  {
    const View v = MakeView(parallel, 300, 200);
    const vec3 eye(v.Eye[0], v.Eye[1], v.Eye[2]);
    const vec3 dir(v.ViewDir[0], v.ViewDir[1], v.ViewDir[2]);
    int away = 0;
    for (int i = 0; i < 4000; ++i)
    {
      // Nearly linear nodes of random orientation: many face away, many do not.
      Quadric q;
      for (int k = 0; k < 10; ++k)
      {
        q.a[k] = (k < 6 ? 0.05 : 1.0) * u(rng);
      }
      const double c[3] = { 2 * u(rng), 2 * u(rng), 2 * u(rng) };
      const double R = 0.05 + 0.25 * (u(rng) + 1.0);
      const float support = 1.5f;
      if (!slimglsl::slimFacesAway(
            vec4(c[0], c[1], c[2], R), q.A(), q.B(), q.C(), support, parallel, eye, dir))
      {
        continue;
      }
      ++away;
      // Every ray through the sphere sees d . grad f > 0 everywhere inside it.
      for (int s = 0; s < 200; ++s)
      {
        double x[3] = { u(rng), u(rng), u(rng) };
        const double len = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
        const double k = support * R * std::abs(u(rng)) / std::max(len, 1e-9);
        double p[3], d[3], g[3];
        for (int j = 0; j < 3; ++j)
        {
          x[j] *= k;
          p[j] = c[j] + x[j];
          d[j] = parallel ? v.ViewDir[j] : p[j] - v.Eye[j];
        }
        vtkSLIMQuadric::Gradient(q.a, x, g);
        Expect(d[0] * g[0] + d[1] * g[1] + d[2] * g[2] > 0.0,
          std::string(parallel ? "parallel" : "perspective") + " faces away, node " +
            std::to_string(i));
      }
    }
    std::cout << (parallel ? "parallel" : "perspective") << ": " << away
              << " of 4000 nodes face away\n";
    Expect(away > 200 && away < 3800, "the back-facing test decides both ways");
  }
}
} // namespace

int TestSLIMShaderMath(int, char*[])
{
  std::mt19937 rng(20241);
  TestRoots();
  TestFirstHitRandom(rng);
  TestFirstHitDegenerate();
  TestRootNear(rng);
  TestWeight();
  TestSummedRoot();
  TestBillboardBound(false, rng);
  TestBillboardBound(true, rng);
  TestFacesAway(rng);
  if (slimtest::Failures() == 0)
  {
    std::cout << "shader math: all checks passed\n";
  }
  return slimtest::ExitCode();
}
