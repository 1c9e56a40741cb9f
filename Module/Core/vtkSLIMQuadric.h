// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkSLIMQuadric.h
 * @brief Plain C++ kernels for one SLIM node polynomial (no VTK objects, header only).
 *
 * A node polynomial is a quadric in coordinates local to the node centre c: with
 * (x, y, z) = p - c,
 *
 *   f = a0 x^2 + a1 y^2 + a2 z^2 + a3 xy + a4 yz + a5 zx + a6 x + a7 y + a8 z + a9
 *
 * (the authors' order, no factor 1/2 on the mixed terms). f < 0 inside, f > 0 outside,
 * grad f points outward and |grad f| ~ 1 near the surface. Linear nodes have a0..a5 = 0,
 * constant nodes a0..a8 = 0. The GLSL in SLIM::Rendering mirrors these functions.
 */
#ifndef vtkSLIMQuadric_h
#define vtkSLIMQuadric_h

#include <cmath> // for std::sqrt

namespace vtkSLIMQuadric
{
/// Number of coefficients of a quadric node.
constexpr int NumberOfCoefficients = 10;

/// f(x) for local coordinates x.
template<typename T, typename C>
inline T Evaluate(const C* a, const T x[3])
{
  return a[0] * x[0] * x[0] + a[1] * x[1] * x[1] + a[2] * x[2] * x[2] + a[3] * x[0] * x[1] +
    a[4] * x[1] * x[2] + a[5] * x[2] * x[0] + a[6] * x[0] + a[7] * x[1] + a[8] * x[2] + a[9];
}

/// grad f(x) for local coordinates x.
template<typename T, typename C>
inline void Gradient(const C* a, const T x[3], T g[3])
{
  g[0] = 2 * a[0] * x[0] + a[3] * x[1] + a[5] * x[2] + a[6];
  g[1] = 2 * a[1] * x[1] + a[3] * x[0] + a[4] * x[2] + a[7];
  g[2] = 2 * a[2] * x[2] + a[4] * x[1] + a[5] * x[0] + a[8];
}

/// Polynomial degree actually used by the coefficients (0, 1 or 2).
template<typename C>
inline int Degree(const C* a)
{
  for (int i = 0; i < 6; ++i)
  {
    if (a[i] != 0)
    {
      return 2;
    }
  }
  return (a[6] != 0 || a[7] != 0 || a[8] != 0) ? 1 : 0;
}

/**
 * Coefficients of f(o + t d) = A t^2 + B t + C along a ray with local origin o and
 * direction d.
 */
template<typename T, typename C>
inline void RayPolynomial(const C* a, const T o[3], const T d[3], T& A, T& B, T& Cc)
{
  A = a[0] * d[0] * d[0] + a[1] * d[1] * d[1] + a[2] * d[2] * d[2] + a[3] * d[0] * d[1] +
    a[4] * d[1] * d[2] + a[5] * d[2] * d[0];
  T g[3];
  Gradient(a, o, g);
  B = g[0] * d[0] + g[1] * d[1] + g[2] * d[2];
  Cc = Evaluate(a, o);
}

/**
 * Real roots of A t^2 + B t + C = 0 in increasing order, computed without
 * cancellation (the q = -(B + sign(B) sqrt(disc))/2 form); the linear case when A is
 * negligible against the other terms over the ray span `scale`. Returns the count.
 */
template<typename T>
inline int SolveQuadratic(T A, T B, T C, T scale, T roots[2])
{
  const T tiny = T(1e-12);
  if (std::abs(A) * scale * scale <= tiny * (std::abs(B) * scale + std::abs(C)) || A == T(0))
  {
    if (B == T(0))
    {
      return 0;
    }
    roots[0] = -C / B;
    return 1;
  }
  const T disc = B * B - 4 * A * C;
  if (disc < 0)
  {
    return 0;
  }
  const T s = std::sqrt(disc);
  const T q = T(-0.5) * (B + (B >= 0 ? s : -s));
  T r0 = q / A;
  T r1 = (q != T(0)) ? C / q : r0;
  if (r0 > r1)
  {
    const T tmp = r0;
    r0 = r1;
    r1 = tmp;
  }
  roots[0] = r0;
  roots[1] = r1;
  return 2;
}

/** The quadratic B-spline of the blend at u = 1.5 d / s (0.75 at 0, 0 from 1.5 on, C1). */
template<typename T>
inline T BSpline(T u)
{
  if (u < T(0.5))
  {
    return T(0.75) - u * u;
  }
  if (u < T(1.5))
  {
    const T v = T(1.5) - u;
    return T(0.5) * v * v;
  }
  return T(0);
}

/**
 * Blending weight of a node at distance d from its centre, support radius s (the blend
 * radius, e.g. 1.5 R): the quadratic B-spline of u = 1.5 d / s, which is C1 and
 * reaches 0 continuously at d = s. Value 0.75 at the centre.
 */
template<typename T>
inline T BSplineWeight(T d, T s)
{
  return BSpline(T(1.5) * d / s);
}

/**
 * BSplineWeight with the scale k = 1.5 / s given rather than s (u = k d), for callers
 * that keep k per node (vtkSLIMPolygonizer's block node lists: no division per point).
 */
template<typename T>
inline T BSplineWeightWithScale(T d, T k)
{
  return BSpline(k * d);
}

/** BSplineWeightDerivativeOverD with the scale k = 1.5 / s given (u = k d). */
template<typename T>
inline T BSplineWeightDerivativeOverDWithScale(T d, T k)
{
  const T u = k * d;
  if (u < T(0.5))
  {
    return T(-2) * k * k; // d(0.75 - k^2 d^2)/dd / d
  }
  if (u < T(1.5))
  {
    return -(T(1.5) - u) * k / d; // d(0.5 (1.5 - k d)^2)/dd / d
  }
  return T(0);
}

/**
 * d/dd of BSplineWeight(d, s) (for exact gradients of the blend), divided by d so that
 * grad w = BSplineWeightDerivativeOverD(d, s) * (x - c) stays finite at the centre.
 */
template<typename T>
inline T BSplineWeightDerivativeOverD(T d, T s)
{
  return BSplineWeightDerivativeOverDWithScale(d, T(1.5) / s);
}
} // namespace vtkSLIMQuadric

#endif
// VTK-HeaderTest-Exclude: vtkSLIMQuadric.h
