// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The shaders' sharp-node math (glsl/vtkSLIMSharpMath.glsl) run on the CPU through GLM
// (vtkSLIMShaderMath.h), no GL, against the double-precision model of
// vtkSLIMSharpFunction.h on random edge and corner nodes (two or three curved planes by
// min/max, every kind) and random rays: the combination and its active function
// (vtkSLIMSharp::Combine, Evaluate), pass 1's first hit (vtkSLIMSharp::IntersectRay over
// the support sphere; oriented: the same roots facing the viewer), pass 2's root nearest
// a point (IntersectRay both ways along the ray) with the active gradient, and smooth
// nodes (kind 0) through the sharp code giving today's slimFirstHit / slimRootNear bit
// for bit. Cases within float's reach of a decision (a root at the sphere, at the
// crease, a double root) are left out, and counted.
#include "vtkSLIMShaderMath.h"

#include "vtkSLIMQuadric.h"
#include "vtkSLIMSharpFunction.h"

#include "slimTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <string>

namespace
{
using slimglsl::vec2;
using slimglsl::vec3;
using slimglsl::vec4;

using slimtest::Expect;

const int Kinds[] = { 1, 5, 2, 6, 10, 14 };

/// A sharp node: kind, f0 in a, f1 and f2 in extra (vtkSLIMSharpFunction.h's layout).
struct SharpNode
{
  int Kind = 0;
  double a[10];
  double extra[20];
  const double* F(int k) const { return vtkSLIMSharp::Function(a, extra, k); }
  vec4 A(int k) const { return vec4(F(k)[0], F(k)[1], F(k)[2], F(k)[3]); }
  vec4 B(int k) const { return vec4(F(k)[4], F(k)[5], F(k)[6], F(k)[7]); }
  vec2 C(int k) const { return vec2(F(k)[8], F(k)[9]); }
};

/// slimSharpFirstHit of `node` (its kind and three functions as the shaders take them).
bool SharpFirstHit(const SharpNode& node,
  vec3 o,
  vec3 d,
  float R,
  bool oriented,
  float& t,
  int& active)
{
  return slimglsl::slimSharpFirstHit(o,
    d,
    R,
    oriented,
    node.Kind,
    node.A(0),
    node.B(0),
    node.C(0),
    node.A(1),
    node.B(1),
    node.C(1),
    node.A(2),
    node.B(2),
    node.C(2),
    t,
    active);
}

/// slimSharpRootNear of `node`.
bool SharpRootNear(const SharpNode& node,
  vec3 P,
  vec3 d,
  float gate,
  bool oriented,
  float& s,
  vec3& gradient)
{
  return slimglsl::slimSharpRootNear(P,
    d,
    gate,
    oriented,
    node.Kind,
    node.A(0),
    node.B(0),
    node.C(0),
    node.A(1),
    node.B(1),
    node.C(1),
    node.A(2),
    node.B(2),
    node.C(2),
    s,
    gradient);
}

/// A curved plane n.x - offset + curvature terms, unit normal n at random.
void RandomFunction(std::mt19937& rng, double curvature, double f[10])
{
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double n[3] = { g(rng), g(rng), g(rng) };
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) + 1e-30;
  for (int k = 0; k < 6; ++k)
  {
    f[k] = curvature * u(rng);
  }
  for (int k = 0; k < 3; ++k)
  {
    f[6 + k] = n[k] / len;
  }
  f[9] = 0.3 * u(rng);
}

SharpNode RandomNode(std::mt19937& rng, int kind, double curvature)
{
  SharpNode node;
  node.Kind = kind;
  std::fill(node.extra, node.extra + 20, 0.0);
  RandomFunction(rng, curvature, node.a);
  for (int k = 1; k < vtkSLIMSharp::Count(kind); ++k)
  {
    RandomFunction(rng, curvature, node.extra + 10 * (k - 1));
  }
  return node;
}

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// How near float's reach of a decision a ray is: over every root r of every function in
/// [lo, hi] (widened), the relative distance of r to the ends, to a double root, and of
/// the point there to the other functions' zero sets (their value over their gradient).
double Margin(const SharpNode& node, const double o[3], const double d[3], double lo, double hi)
{
  const double span = hi - lo;
  const double dl = std::sqrt(Dot(d, d));
  double margin = 1.0;
  const int count = vtkSLIMSharp::Count(node.Kind);
  for (int k = 0; k < count; ++k)
  {
    double A, B, C;
    vtkSLIMQuadric::RayPolynomial(node.F(k), o, d, A, B, C);
    double roots[2];
    const int n = vtkSLIMQuadric::SolveQuadratic(A, B, C, span, roots);
    if (n == 2)
    {
      margin =
        std::min(margin, std::abs(B * B - 4 * A * C) / (B * B + std::abs(4 * A * C) + 1e-30));
    }
    for (int r = 0; r < n; ++r)
    {
      const double t = roots[r];
      if (t < lo - 0.01 * span || t > hi + 0.01 * span)
      {
        continue;
      }
      margin = std::min(margin, std::min(std::abs(t - lo), std::abs(t - hi)) / span);
      const double x[3] = { o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2] };
      for (int j = 0; j < count; ++j)
      {
        if (j != k)
        {
          double g[3];
          vtkSLIMQuadric::Gradient(node.F(j), x, g);
          const double v = vtkSLIMQuadric::Evaluate(node.F(j), x);
          margin = std::min(margin, std::abs(v) / (std::sqrt(Dot(g, g)) + 1e-30) / (span * dl));
        }
      }
      // The facing decision of the oriented case.
      double g[3];
      vtkSLIMQuadric::Gradient(node.F(k), x, g);
      margin = std::min(margin, std::abs(Dot(g, d)) / (std::sqrt(Dot(g, g) * Dot(d, d)) + 1e-30));
    }
  }
  return margin;
}

/// Oriented reference: IntersectRay's roots (each function's, where it is active) that
/// face the viewer (d . grad of that function <= 0), the nearest in (lo, hi).
bool OrientedReference(const SharpNode& node,
  const double o[3],
  const double d[3],
  double lo,
  double hi,
  double& tHit)
{
  bool found = false;
  const int count = vtkSLIMSharp::Count(node.Kind);
  for (int k = 0; k < count; ++k)
  {
    double A, B, C;
    vtkSLIMQuadric::RayPolynomial(node.F(k), o, d, A, B, C);
    double roots[2];
    const int n = vtkSLIMQuadric::SolveQuadratic(A, B, C, hi - lo, roots);
    for (int r = 0; r < n; ++r)
    {
      const double t = roots[r];
      const double x[3] = { o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2] };
      double v[3];
      for (int j = 0; j < count; ++j)
      {
        v[j] = j == k ? 0.0 : vtkSLIMQuadric::Evaluate(node.F(j), x);
      }
      int active = 0;
      double g[3];
      vtkSLIMQuadric::Gradient(node.F(k), x, g);
      if (t > lo && t < hi && vtkSLIMSharp::Combine(node.Kind, v, active) == 0.0 &&
        Dot(g, d) <= 0.0 && (!found || t < tHit))
      {
        found = true;
        tHit = t;
      }
    }
  }
  return found;
}

void TestCombine(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int mismatches = 0;
  for (int i = 0; i < 6000; ++i)
  {
    const int kind = i % 7 == 6 ? 0 : Kinds[i % 6];
    // Ties half the time: the lower index wins in both.
    const float v[3] = { float(u(rng)), i % 2 ? float(u(rng)) : 0.25f, float(u(rng)) };
    int activeGlsl = -1;
    const float value = slimglsl::slimSharpCombine(kind, v[0], v[1], v[2], activeGlsl);
    int active = -1;
    const float ref = vtkSLIMSharp::Combine(kind, v, active);
    mismatches += (value != ref || active != activeGlsl) ? 1 : 0;
  }
  Expect(mismatches == 0, "slimSharpCombine is vtkSLIMSharp::Combine on every kind");
}

void TestEvaluate(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0, skipped = 0;
  double worst = 0.0;
  bool agree = true;
  for (int i = 0; i < 20000; ++i)
  {
    const SharpNode node = RandomNode(rng, Kinds[i % 6], 0.5);
    const double x[3] = { u(rng), u(rng), u(rng) };
    // Near-ties of the active function: float may pick either.
    double v[3] = { 0.0, 0.0, 0.0 };
    for (int k = 0; k < vtkSLIMSharp::Count(node.Kind); ++k)
    {
      v[k] = vtkSLIMQuadric::Evaluate(node.F(k), x);
    }
    const double gap =
      std::min(std::abs(v[0] - v[1]), std::min(std::abs(v[1] - v[2]), std::abs(v[0] - v[2])));
    if (gap < 1e-4)
    {
      ++skipped;
      continue;
    }
    int active = -1;
    const double value = vtkSLIMSharp::Evaluate(node.Kind, node.a, node.extra, x, active);
    double g[3];
    vtkSLIMSharp::EvaluateWithGradient(node.Kind, node.a, node.extra, x, g);
    vec4 A = node.A(0);
    vec4 B = node.B(0);
    vec2 C = node.C(0);
    const vec3 xf(x[0], x[1], x[2]);
    const int activeGlsl = slimglsl::slimSharpActiveQuadric(
      node.Kind, xf, node.A(1), node.B(1), node.C(1), node.A(2), node.B(2), node.C(2), A, B, C);
    const float valueGlsl = slimglsl::slimQuadricValue(xf, A, B, C);
    const vec3 gradGlsl = 2.0f * slimglsl::slimQuadraticTimes(xf, A, B) + vec3(B.z, B.w, C.x);
    agree = agree && activeGlsl == active;
    worst = std::max(worst, std::abs(valueGlsl - value));
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, std::abs(double(gradGlsl[k]) - g[k]));
    }
    ++compared;
  }
  std::cout << "evaluate: " << compared << " points compared (" << skipped
            << " near-ties left out), worst value/gradient error " << worst << "\n";
  Expect(agree, "the active quadric is vtkSLIMSharp::Evaluate's active function");
  Expect(worst < 1e-5, "value and gradient of the active quadric within 1e-5");
  Expect(compared > 15000, "enough evaluation points");
}

void TestFirstHit(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0, hits = 0, skipped = 0, mismatches = 0, activeMismatches = 0;
  double worst = 0.0;
  for (int i = 0; i < 40000; ++i)
  {
    const SharpNode node = RandomNode(rng, Kinds[i % 6], i % 3 == 0 ? 0.0 : 0.4);
    const double R = 0.5 + 0.5 * (u(rng) + 1.0);
    // Rays from outside and from inside the sphere, through a point near the centre.
    const double scale = i % 4 == 0 ? 0.5 : 4.0;
    const double o[3] = { scale * u(rng), scale * u(rng), scale * u(rng) };
    const double through[3] = { 0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng) };
    const double d[3] = { through[0] - o[0], through[1] - o[1], through[2] - o[2] };
    const bool oriented = i % 2 == 1;
    // The support sphere's interval of the ray (t >= 0), in double.
    const double a = Dot(d, d);
    const double b = Dot(o, d);
    const double disc = b * b - a * (Dot(o, o) - R * R);
    if (disc <= 1e-3 * b * b)
    {
      continue; // a miss or a graze of the sphere
    }
    const double t0 = std::max(0.0, (-b - std::sqrt(disc)) / a);
    const double t1 = (-b + std::sqrt(disc)) / a;
    if (t1 <= 0.0 || Margin(node, o, d, t0, t1) < 1e-3)
    {
      ++skipped;
      continue;
    }
    double t = 0.0;
    int active = -1;
    const bool ref = oriented
      ? OrientedReference(node, o, d, t0, t1, t)
      : vtkSLIMSharp::IntersectRay(node.Kind, node.a, node.extra, o, d, t0, t1, t1, t, active);
    float tf = 0.0f;
    int activeGlsl = -1;
    const bool hit = SharpFirstHit(
      node, vec3(o[0], o[1], o[2]), vec3(d[0], d[1], d[2]), float(R), oriented, tf, activeGlsl);
    ++compared;
    mismatches += hit != ref ? 1 : 0;
    if (hit && ref)
    {
      ++hits;
      worst = std::max(worst, std::abs(tf - t) / (1.0 + t));
      activeMismatches += (!oriented && activeGlsl != active) ? 1 : 0;
    }
  }
  std::cout << "sharp first hit: " << compared << " rays compared (" << skipped
            << " within float's reach of a decision left out), " << hits << " hits, " << mismatches
            << " hit/miss mismatches, worst relative t error " << worst << "\n";
  Expect(mismatches == 0, "sharp first hit: hit or miss as vtkSLIMSharp::IntersectRay");
  Expect(activeMismatches == 0, "sharp first hit: the active function of IntersectRay");
  Expect(worst < 1e-4, "sharp first hit: t within 1e-4 (1 + t) of IntersectRay");
  Expect(compared > 15000 && hits > 5000, "enough random sharp rays");
}

void TestRootNear(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0, hits = 0, skipped = 0, mismatches = 0;
  double worst = 0.0, worstGradient = 0.0;
  for (int i = 0; i < 30000; ++i)
  {
    const SharpNode node = RandomNode(rng, Kinds[i % 6], i % 3 == 0 ? 0.0 : 0.4);
    const double P[3] = { 0.6 * u(rng), 0.6 * u(rng), 0.6 * u(rng) };
    const double d[3] = { u(rng), u(rng), u(rng) };
    const double gate = 0.5 * std::sqrt(1.0 / Dot(d, d));
    if (Margin(node, P, d, -gate, gate) < 1e-3)
    {
      ++skipped;
      continue;
    }
    // The nearest root of the combination ahead (IntersectRay along d) and behind (along -d).
    const double back[3] = { -d[0], -d[1], -d[2] };
    double tf = 0.0, tb = 0.0;
    int af = -1, ab = -1;
    const bool ahead =
      vtkSLIMSharp::IntersectRay(node.Kind, node.a, node.extra, P, d, 0.0, gate, gate, tf, af);
    const bool behind =
      vtkSLIMSharp::IntersectRay(node.Kind, node.a, node.extra, P, back, 0.0, gate, gate, tb, ab);
    const bool ref = ahead || behind;
    const bool takeAhead = ahead && (!behind || tf < tb);
    const double s = takeAhead ? tf : -tb;
    const int active = takeAhead ? af : ab;
    float sf = 0.0f;
    vec3 grad(0.0f);
    const bool root = SharpRootNear(
      node, vec3(P[0], P[1], P[2]), vec3(d[0], d[1], d[2]), float(gate), false, sf, grad);
    ++compared;
    mismatches += root != ref ? 1 : 0;
    if (root && ref)
    {
      ++hits;
      worst = std::max(worst, std::abs(sf - s));
      const double x[3] = { P[0] + s * d[0], P[1] + s * d[1], P[2] + s * d[2] };
      double g[3];
      vtkSLIMQuadric::Gradient(node.F(active), x, g);
      for (int k = 0; k < 3; ++k)
      {
        worstGradient = std::max(worstGradient, std::abs(double(grad[k]) - g[k]));
      }
    }
  }
  std::cout << "sharp root near: " << compared << " points compared (" << skipped << " left out), "
            << hits << " roots, " << mismatches << " mismatches, worst s error " << worst
            << ", gradient " << worstGradient << "\n";
  Expect(mismatches == 0, "sharp root near: found as IntersectRay both ways");
  Expect(worst < 1e-5 && worstGradient < 1e-4, "sharp root near: s and the active gradient");
  Expect(compared > 10000 && hits > 3000, "enough random sharp root-near cases");
}

// Kind 0 (smooth nodes of a tree that has sharp ones) through the sharp code: today's
// results, bit for bit.
void TestSmoothThroughSharp(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int differ = 0, hits = 0;
  for (int i = 0; i < 20000; ++i)
  {
    SharpNode node; // kind 0
    for (double& c : node.a)
    {
      c = u(rng);
    }
    std::fill(node.extra, node.extra + 20, 0.5); // ignored for kind 0
    const vec3 o(4.0 * u(rng), 4.0 * u(rng), 4.0 * u(rng));
    const vec3 d = vec3(0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)) - o;
    const bool oriented = i % 2 == 1;
    float t = 0.0f, ts = 0.0f;
    int active = -1;
    const bool hit =
      slimglsl::slimFirstHit(o, d, 1.0f, oriented, node.A(0), node.B(0), node.C(0), t);
    const bool hitSharp = SharpFirstHit(node, o, d, 1.0f, oriented, ts, active);
    differ += (hit != hitSharp || (hit && (t != ts || active != 0))) ? 1 : 0;
    hits += hit ? 1 : 0;
    const vec3 P(0.6 * u(rng), 0.6 * u(rng), 0.6 * u(rng));
    float s = 0.0f, ss = 0.0f;
    vec3 g(0.0f), gs(0.0f);
    const bool root =
      slimglsl::slimRootNear(P, d, 0.3f, oriented, node.A(0), node.B(0), node.C(0), s, g);
    const bool rootSharp = SharpRootNear(node, P, d, 0.3f, oriented, ss, gs);
    differ += (root != rootSharp || (root && (s != ss || glm::length(g - gs) > 1e-5f))) ? 1 : 0;
  }
  Expect(hits > 2000 && differ == 0, "kind 0 through the sharp code: slimFirstHit/slimRootNear");
}

// A convex edge by hand: the quarter space max(x, y) (both planes through the centre).
void TestEdgeByHand()
{
  SharpNode node;
  std::fill(node.a, node.a + 10, 0.0);
  std::fill(node.extra, node.extra + 20, 0.0);
  node.Kind = vtkSLIMSharp::MakeKind(2, true, false);
  node.a[6] = 1.0;     // f0 = x
  node.extra[7] = 1.0; // f1 = y
  float t = 0.0f;
  int active = -1;
  // Along -x at y = -0.2 from x = 3: the face x = 0 (f1 = -0.2 < 0 there).
  Expect(
    SharpFirstHit(node, vec3(3.0f, -0.2f, 0.0f), vec3(-1.0f, 0.0f, 0.0f), 1.0f, true, t, active) &&
      std::abs(t - 3.0f) < 1e-5f && active == 0,
    "edge: the face x = 0");
  // At y = +0.2 the ray is outside (f1 > 0) all along: no hit (a plane alone would hit).
  Expect(
    !SharpFirstHit(node, vec3(3.0f, 0.2f, 0.0f), vec3(-1.0f, 0.0f, 0.0f), 1.0f, false, t, active),
    "edge: outside the other face, no hit");
  // Diagonally at the crease from (1, 1): enters through y = 0 or x = 0 at the edge.
  Expect(
    SharpFirstHit(node, vec3(1.0f, 0.5f, 0.0f), vec3(-1.0f, -1.0f, 0.0f), 2.0f, true, t, active) &&
      std::abs(t - 1.0f) < 1e-5f && active == 0,
    "edge: the diagonal ray enters through x = 0 at (0, -0.5)");
}
} // namespace

int TestSLIMSharpShaderMath(int, char*[])
{
  std::mt19937 rng(20261217);
  TestCombine(rng);
  TestEvaluate(rng);
  TestFirstHit(rng);
  TestRootNear(rng);
  TestSmoothThroughSharp(rng);
  TestEdgeByHand();
  if (slimtest::Failures() == 0)
  {
    std::cout << "sharp shader math: all checks passed\n";
  }
  return slimtest::ExitCode();
}
