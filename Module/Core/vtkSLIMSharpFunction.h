// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkSLIMSharpFunction.h
 * @brief Plain C++ kernels for a sharp node: two or three quadrics combined by min/max
 *        (MPU's edge and corner functions), header only.
 *
 * A sharp node (Ohtake et al., "Multi-level Partition of Unity Implicits", SIGGRAPH 2003,
 * edge and corner functions) holds up to three quadrics f0, f1, f2, all in coordinates
 * local to the node centre (vtkSLIMQuadric.h), combined by a kind code:
 *
 * - kind 0: a smooth node, f = f0 (every node of the authors' formats);
 * - bits 0-1: the number of functions minus one (1: an edge, 2: a corner);
 * - bit 2: f01 = max(f0, f1) (a convex edge, or the two sides of a thin wall: the
 *   intersection of the insides, f < 0 inside), else min(f0, f1) (a concave edge: the
 *   union of the insides);
 * - bit 3 (corners): f = max(f01, f2), else min(f01, f2).
 *
 * Any corner of three planes is one of these: of its three edges either all have the
 * same operator, or one differs, and that pair is the inner one (f0, f1).
 *
 * The value and gradient are those of the active function (the one the min/max
 * selects), so f is continuous and its gradient jumps only across the crease. The GLSL
 * of SLIM::Rendering (vtkSLIMSharpMath.glsl) mirrors these functions.
 */
#ifndef vtkSLIMSharpFunction_h
#define vtkSLIMSharpFunction_h

#include "vtkSLIMQuadric.h"

namespace vtkSLIMSharp
{
/// Coefficients of the functions beyond f0 (f1 and f2, 10 each).
constexpr int NumberOfExtraCoefficients = 20;
/// Kind bits.
constexpr int CountMask = 3;
constexpr int MaxFirstPair = 4;
constexpr int MaxWithThird = 8;

/// Number of functions of a kind (1, 2 or 3).
inline int Count(int kind)
{
  return (kind & CountMask) + 1;
}

/// Whether `kind` is a valid kind code (0; 1 or 5; 2, 6, 10 or 14).
inline bool IsValidKind(int kind)
{
  if (kind < 0 || kind > 15 || (kind & CountMask) == 3)
  {
    return false;
  }
  const int count = Count(kind);
  if (count == 1)
  {
    return kind == 0;
  }
  return count == 3 || (kind & MaxWithThird) == 0;
}

/// Kind code for `count` functions (1 to 3) and their operators.
inline int MakeKind(int count, bool maxFirstPair, bool maxWithThird)
{
  if (count <= 1)
  {
    return 0;
  }
  return (count - 1) | (maxFirstPair ? MaxFirstPair : 0) |
    (count == 3 && maxWithThird ? MaxWithThird : 0);
}

/// Coefficients of function k (0 to 2): f0 in `a`, f1 and f2 in `extra`.
template<typename C>
inline const C* Function(const C* a, const C* extra, int k)
{
  return k == 0 ? a : extra + 10 * (k - 1);
}

/**
 * Combines the values v[0..count-1] by the kind's operators; returns the value and, in
 * `active`, the index of the function the min/max selects (ties: the lower index).
 */
template<typename T>
inline T Combine(int kind, const T v[3], int& active)
{
  active = 0;
  T value = v[0];
  const int count = Count(kind);
  if (count >= 2)
  {
    const bool take = (kind & MaxFirstPair) ? (v[1] > value) : (v[1] < value);
    if (take)
    {
      value = v[1];
      active = 1;
    }
  }
  if (count == 3)
  {
    const bool take = (kind & MaxWithThird) ? (v[2] > value) : (v[2] < value);
    if (take)
    {
      value = v[2];
      active = 2;
    }
  }
  return value;
}

/// f(x) for local coordinates x; `active` receives the active function.
template<typename T, typename C>
inline T Evaluate(int kind, const C* a, const C* extra, const T x[3], int& active)
{
  T v[3];
  const int count = Count(kind);
  for (int k = 0; k < count; ++k)
  {
    v[k] = vtkSLIMQuadric::Evaluate(Function(a, extra, k), x);
  }
  return Combine(kind, v, active);
}

/// f(x) and the gradient of its active function.
template<typename T, typename C>
inline T EvaluateWithGradient(int kind, const C* a, const C* extra, const T x[3], T g[3])
{
  int active = 0;
  const T value = Evaluate(kind, a, extra, x, active);
  vtkSLIMQuadric::Gradient(Function(a, extra, active), x, g);
  return value;
}

/**
 * The nearest root t in (tMin, tMax) of f(o + t d) along a ray (local origin o,
 * direction d, `scale` the span for SolveQuadratic), and the function active there:
 * the roots of each function where that function is the one the min/max selects (the
 * others' values, with it set to exactly 0, leave the combination at 0). Returns false
 * when there is none.
 */
template<typename T, typename C>
inline bool IntersectRay(int kind,
  const C* a,
  const C* extra,
  const T o[3],
  const T d[3],
  T tMin,
  T tMax,
  T scale,
  T& tHit,
  int& activeHit)
{
  const int count = Count(kind);
  bool found = false;
  for (int k = 0; k < count; ++k)
  {
    T A, B, Cc;
    vtkSLIMQuadric::RayPolynomial(Function(a, extra, k), o, d, A, B, Cc);
    T roots[2];
    const int n = vtkSLIMQuadric::SolveQuadratic(A, B, Cc, scale, roots);
    for (int r = 0; r < n; ++r)
    {
      const T t = roots[r];
      if (!(t > tMin && t < tMax) || (found && !(t < tHit)))
      {
        continue;
      }
      const T x[3] = { o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2] };
      T v[3];
      for (int j = 0; j < count; ++j)
      {
        v[j] = j == k ? T(0) : vtkSLIMQuadric::Evaluate(Function(a, extra, j), x);
      }
      int active = 0;
      if (Combine(kind, v, active) == T(0))
      {
        found = true;
        tHit = t;
        activeHit = k;
      }
    }
  }
  return found;
}
} // namespace vtkSLIMSharp

#endif
// VTK-HeaderTest-Exclude: vtkSLIMSharpFunction.h
