// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkSLIMFitterMath.h
 * @brief   The local least-squares kernels of vtkSLIMFitter (private to SLIM::Core):
 *          frames, the gradient Gram matrix, the constrained solve, Taubin errors, the
 *          second-sheet test and the frame change of a quadric. Shared by the smooth
 *          fits (vtkSLIMFitterCells) and the sharp ones (vtkSLIMFitterSharp).
 */
#ifndef vtkSLIMFitterMath_h
#define vtkSLIMFitterMath_h

#include "vtkSLIMQuadric.h"

#include <Eigen/Dense> // for the 10x10 and 4x4 normal equations

#include <algorithm>
#include <cmath>

namespace slimfit
{
using Matrix10 = Eigen::Matrix<double, 10, 10>;
using Vector10 = Eigen::Matrix<double, 10, 1>;
using Matrix4 = Eigen::Matrix<double, 4, 4>;
using Vector4 = Eigen::Matrix<double, 4, 1>;

/// The monomials of u in the authors' order (x^2 y^2 z^2 xy yz zx x y z 1).
inline void Monomials(const double u[3], double mono[10])
{
  mono[0] = u[0] * u[0];
  mono[1] = u[1] * u[1];
  mono[2] = u[2] * u[2];
  mono[3] = u[0] * u[1];
  mono[4] = u[1] * u[2];
  mono[5] = u[2] * u[0];
  mono[6] = u[0];
  mono[7] = u[1];
  mono[8] = u[2];
  mono[9] = 1.0;
}

/// t = n^T G(u), the derivatives of the monomials along n, with the gradient rows G:
/// d/dx = (2x, 0, 0, y, 0, z, 1, 0, 0, 0), etc.
inline void NormalDerivatives(const double u[3], const double n[3], double t[10])
{
  t[0] = 2 * u[0] * n[0];
  t[1] = 2 * u[1] * n[1];
  t[2] = 2 * u[2] * n[2];
  t[3] = u[1] * n[0] + u[0] * n[1];
  t[4] = u[2] * n[1] + u[1] * n[2];
  t[5] = u[2] * n[0] + u[0] * n[2];
  t[6] = n[0];
  t[7] = n[1];
  t[8] = n[2];
  t[9] = 0.0;
}

/// m += lambda sum_k w_k G(u_k)^T G(u_k), G the 3 x 10 gradient matrix of the
/// monomials, from the moments `moments` = sum_k w_k m(u_k): every entry of G^T G is a
/// monomial of degree <= 2. Rows of G: (column, coefficient, linear factor 1/x/y/z).
template<typename Moments>
inline void AddGradientGram(const Moments& moments, double lambda, Matrix10& m)
{
  struct Entry
  {
    int Column;
    double Coefficient;
    int Factor; ///< 0: 1, 1: x, 2: y, 3: z
  };
  static const Entry rows[3][4] = { { { 0, 2, 1 }, { 3, 1, 2 }, { 5, 1, 3 }, { 6, 1, 0 } },
    { { 1, 2, 2 }, { 3, 1, 1 }, { 4, 1, 3 }, { 7, 1, 0 } },
    { { 2, 2, 3 }, { 4, 1, 2 }, { 5, 1, 1 }, { 8, 1, 0 } } };
  // Index in the monomial order of the product of two linear factors.
  static const int product[4][4] = {
    { 9, 6, 7, 8 }, { 6, 0, 3, 5 }, { 7, 3, 1, 4 }, { 8, 5, 4, 2 }
  };
  Matrix10 gram = Matrix10::Zero();
  for (const auto& row : rows)
  {
    for (const Entry& a : row)
    {
      for (const Entry& b : row)
      {
        gram(a.Column, b.Column) +=
          a.Coefficient * b.Coefficient * moments(product[a.Factor][b.Factor]);
      }
    }
  }
  m.noalias() += lambda * gram;
}

/// The largest Taubin distance |g| / |grad g| of frame-unit values (one division per
/// new maximum, not per point); a gradient that opposes the normal (or vanishes) counts
/// as the cap, the blend radius.
struct MaxTaubin
{
  double Ratio2 = 0.0; ///< largest value^2 / |grad|^2 so far
  bool Capped = false;

  /// Returns false once capped (the caller may stop).
  bool Add(double value, const double g[3], const double n[3])
  {
    const double gg = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
    const double gn = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
    if (!(gn > 0.0) || !(gg > 1e-24))
    {
      this->Capped = true;
      return false;
    }
    const double v2 = value * value;
    if (v2 > this->Ratio2 * gg)
    {
      this->Ratio2 = v2 / gg;
    }
    return true;
  }

  /// In input units: `scale` is the frame's unit, `cap` the blend radius.
  double Get(double scale, double cap) const
  {
    return this->Capped ? cap : std::min(cap, scale * std::sqrt(this->Ratio2));
  }
};
/// Minimises c^T M c subject to v . c = W: c = W M^-1 v / (v . M^-1 v), with a relative
/// 1e-10 ridge that keeps exactly fitted (singular) data regular. False on failure.
template<typename Mat, typename Vec>
inline bool SolveConstrained(const Mat& mat, const Vec& vec, double weightSum, Vec& solution)
{
  Mat regular = mat;
  regular.diagonal().array() += 1e-10 * mat.trace() / static_cast<double>(mat.rows());
  Eigen::LDLT<Mat> ldlt(regular);
  const Vec y = ldlt.solve(vec);
  const double vy = vec.dot(y);
  if (ldlt.info() != Eigen::Success || !y.allFinite() || !(vy > 0))
  {
    return false;
  }
  solution = (weightSum / vy) * y;
  return solution.allFinite();
}

/// Whether the frame-unit quadric q (the local frame's z is the mean normal) has a second
/// sheet inside the ball |u| <= rho: along the normal through a grid of tangent-plane
/// points, two roots both inside the ball. Such a node renders a spurious surface where it
/// has no data ("dust" around thin parts of scans), so the fit refines instead; it is
/// only asked where the data are one sheet.
inline bool HasSecondSheet(const double q[10], double rho)
{
  constexpr int steps = 4; // (2 steps + 1)^2 lateral samples
  for (int i = -steps; i <= steps; ++i)
  {
    for (int j = -steps; j <= steps; ++j)
    {
      const double x = rho * i / steps;
      const double y = rho * j / steps;
      const double lateral = x * x + y * y;
      if (lateral >= rho * rho)
      {
        continue;
      }
      const double a = q[2];
      const double b = q[4] * y + q[5] * x + q[8];
      const double c = q[0] * x * x + q[1] * y * y + q[3] * x * y + q[6] * x + q[7] * y + q[9];
      double roots[2];
      if (vtkSLIMQuadric::SolveQuadratic(a, b, c, 2.0 * rho, roots) == 2)
      {
        const double limit = rho * rho - lateral;
        if (roots[0] * roots[0] <= limit && roots[1] * roots[1] <= limit)
        {
          return true;
        }
      }
    }
  }
  return false;
}

/// out(x) = h q(E x / h), E's rows the frame axes: a frame-unit polynomial q in the
/// schema's coordinates; the second-order part only when `quadratic` (else zero).
inline void TransformQuadric(const double q[10],
  const double e[3][3],
  double h,
  bool quadratic,
  double out[10])
{
  std::fill(out, out + 10, 0.0);
  if (quadratic)
  {
    const double a[3][3] = { { q[0], 0.5 * q[3], 0.5 * q[5] },
      { 0.5 * q[3], q[1], 0.5 * q[4] },
      { 0.5 * q[5], 0.5 * q[4], q[2] } };
    double world[3][3];
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        double sum = 0;
        for (int k = 0; k < 3; ++k)
        {
          for (int l = 0; l < 3; ++l)
          {
            sum += e[k][i] * a[k][l] * e[l][j];
          }
        }
        world[i][j] = sum / h;
      }
    }
    out[0] = world[0][0];
    out[1] = world[1][1];
    out[2] = world[2][2];
    out[3] = world[0][1] + world[1][0];
    out[4] = world[1][2] + world[2][1];
    out[5] = world[0][2] + world[2][0];
  }
  for (int i = 0; i < 3; ++i)
  {
    out[6 + i] = e[0][i] * q[6] + e[1][i] * q[7] + e[2][i] * q[8];
  }
  out[9] = h * q[9];
}

/// Orthonormal frame whose third axis is `n` (unit); deterministic.
inline void FrameFromNormal(const double n[3], double e[3][3])
{
  e[2][0] = n[0];
  e[2][1] = n[1];
  e[2][2] = n[2];
  // Start from the axis least aligned with n.
  int k = 0;
  for (int i = 1; i < 3; ++i)
  {
    if (std::abs(n[i]) < std::abs(n[k]))
    {
      k = i;
    }
  }
  double a[3] = { 0, 0, 0 };
  a[k] = 1.0;
  // e0 = normalize(a - (a.n) n), e1 = n x e0.
  const double d = n[k];
  double len = 0;
  for (int i = 0; i < 3; ++i)
  {
    e[0][i] = a[i] - d * n[i];
    len += e[0][i] * e[0][i];
  }
  len = std::sqrt(len);
  for (int i = 0; i < 3; ++i)
  {
    e[0][i] /= len;
  }
  e[1][0] = n[1] * e[0][2] - n[2] * e[0][1];
  e[1][1] = n[2] * e[0][0] - n[0] * e[0][2];
  e[1][2] = n[0] * e[0][1] - n[1] * e[0][0];
}

} // namespace slimfit

#endif
