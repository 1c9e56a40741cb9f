// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMFitter.h"

#include "vtkSLIMBlendAccumulator.h"
#include "vtkSLIMNode.h"
#include "vtkSLIMQuadric.h"
#include "vtkSLIMTree.h"

#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <Eigen/Dense> // for the 10x10 and 4x4 normal equations

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkSLIMFitter);

namespace
{
/// Blend radius of a node over its support radius (renderer and implicit function).
constexpr double BlendFactor = 1.5;
/// Largest growth of a support ball that holds too few points.
constexpr double MaximumGrowth = 25.0;
/// Cells fitted between two progress reports / abort checks.
constexpr vtkIdType CellsPerChunk = 2048;

using Matrix10 = Eigen::Matrix<double, 10, 10>;
using Vector10 = Eigen::Matrix<double, 10, 1>;
using Matrix4 = Eigen::Matrix<double, 4, 4>;
using Vector4 = Eigen::Matrix<double, 4, 1>;

/// One octree cell waiting to be fitted.
struct Cell
{
  uint32_t Index[3]; ///< integer position at its level
  int Level;
  vtkIdType ParentNode; ///< index of the parent's node, -1 for the root
};

/// What fitting one cell produced.
struct CellResult
{
  vtkSLIMNode Node;
  bool Subdivide = false;
  bool Linear = false;
  uint8_t ChildMask = 0;      ///< octants (bit x | y<<1 | z<<2) holding points
  vtkIdType PointsInCell = 0; ///< counted only when subdivided (progress estimate)
};

/// Per-thread scratch of the fit.
struct Scratch
{
  std::vector<vtkIdType> Ball;
  std::vector<vtkIdType> Near;    ///< ball of the nearest-points search
  std::vector<double> Distances2; ///< and its squared distances
  std::vector<double> Local;      ///< per point: u (3), rotated normal (3), weight
  std::vector<double> X;          ///< design rows of the values (column major, 10 columns)
  std::vector<double> T;          ///< design rows of the normal derivatives
};

/// The points sorted along the Morton curve of their finest octree cells, so that every
/// octree cell is a contiguous range of them. A ball query scans the cells of the level
/// whose side is at least the radius (at most 3 x 3 x 3 of them), each located by two
/// binary searches: no per-point virtual calls, contiguous memory, and ids in Morton
/// order whatever the thread count.
struct MortonIndex
{
  const double* Points = nullptr;  ///< 3 per point, in Morton order
  const uint64_t* Codes = nullptr; ///< sorted Morton codes at KeyLevel
  vtkIdType NumberOfPoints = 0;
  int KeyLevel = 0;
  double Origin[3] = { 0, 0, 0 };
  double Side = 1.0;

  static uint64_t Interleave(const uint32_t index[3], int level)
  {
    uint64_t code = 0;
    for (int bit = level - 1; bit >= 0; --bit)
    {
      for (int k = 2; k >= 0; --k)
      {
        code = (code << 1) | ((index[k] >> bit) & 1u);
      }
    }
    return code;
  }

  /**
   * Squared distance from c to its n-th nearest point (to the farthest point when there
   * are fewer than n), or +infinity when that is beyond rMax. `ball` holds the points
   * within rBall of c (FindPointsWithinRadius); the search widens it by factors of 2 up to
   * rMax. Exact, so the result does not depend on how ties are broken; `ids` and `d2` are
   * scratch storage.
   */
  double FindNthNearestDistance2(int n,
    const double c[3],
    double rBall,
    const std::vector<vtkIdType>& ball,
    double rMax,
    std::vector<vtkIdType>& ids,
    std::vector<double>& d2) const
  {
    const std::vector<vtkIdType>* found = &ball;
    double r = rBall;
    while (true)
    {
      const vtkIdType count = static_cast<vtkIdType>(found->size());
      if (count >= n || count == this->NumberOfPoints)
      {
        d2.resize(found->size());
        for (size_t k = 0; k < found->size(); ++k)
        {
          const double* p = this->Points + 3 * (*found)[k];
          const double dx = p[0] - c[0], dy = p[1] - c[1], dz = p[2] - c[2];
          d2[k] = dx * dx + dy * dy + dz * dz;
        }
        if (d2.empty())
        {
          return 0.0;
        }
        const size_t nth = static_cast<size_t>(std::min<vtkIdType>(n, count)) - 1;
        std::nth_element(d2.begin(), d2.begin() + nth, d2.end());
        return d2[nth];
      }
      if (!(r < rMax))
      {
        return std::numeric_limits<double>::infinity();
      }
      r = std::min(2.0 * r, rMax);
      this->FindPointsWithinRadius(r, c, ids);
      found = &ids;
    }
  }

  /// Replaces `out` by the ids of the points p with |p - c| <= r.
  void FindPointsWithinRadius(double r, const double c[3], std::vector<vtkIdType>& out) const
  {
    out.clear();
    int level = this->KeyLevel;
    if (r > 0)
    {
      level = static_cast<int>(std::floor(std::log2(this->Side / r)));
      level = std::max(0, std::min(this->KeyLevel, level));
    }
    const double side = std::ldexp(this->Side, -level);
    const int64_t last = (int64_t(1) << level) - 1;
    int64_t lo[3], hi[3];
    for (int k = 0; k < 3; ++k)
    {
      lo[k] =
        std::max<int64_t>(0, static_cast<int64_t>(std::floor((c[k] - r - this->Origin[k]) / side)));
      hi[k] = std::min<int64_t>(
        last, static_cast<int64_t>(std::floor((c[k] + r - this->Origin[k]) / side)));
    }
    const double r2 = r * r;
    const int shift = 3 * (this->KeyLevel - level);
    const uint64_t* begin = this->Codes;
    const uint64_t* end = this->Codes + this->NumberOfPoints;
    for (int64_t z = lo[2]; z <= hi[2]; ++z)
    {
      for (int64_t y = lo[1]; y <= hi[1]; ++y)
      {
        for (int64_t x = lo[0]; x <= hi[0]; ++x)
        {
          // Skip cells the ball misses.
          const int64_t cellIndex[3] = { x, y, z };
          double gap2 = 0;
          for (int k = 0; k < 3; ++k)
          {
            const double a = this->Origin[k] + static_cast<double>(cellIndex[k]) * side;
            const double g = c[k] < a ? a - c[k] : (c[k] > a + side ? c[k] - a - side : 0.0);
            gap2 += g * g;
          }
          if (gap2 > r2)
          {
            continue;
          }
          const uint32_t index[3] = {
            static_cast<uint32_t>(x), static_cast<uint32_t>(y), static_cast<uint32_t>(z)
          };
          const uint64_t prefix = Interleave(index, level);
          const uint64_t* first = std::lower_bound(begin, end, prefix << shift);
          const uint64_t* stop = std::lower_bound(first, end, (prefix + 1) << shift);
          for (const uint64_t* it = first; it != stop; ++it)
          {
            const vtkIdType id = it - begin;
            const double* p = this->Points + 3 * id;
            const double dx = p[0] - c[0], dy = p[1] - c[1], dz = p[2] - c[2];
            if (dx * dx + dy * dy + dz * dz <= r2)
            {
              out.push_back(id);
            }
          }
        }
      }
    }
  }
};

/// Read-only state shared by all cell fits.
struct FitContext
{
  const double* Points = nullptr;  ///< 3 per point
  const double* Normals = nullptr; ///< 3 per point, unit
  const uint32_t* Keys = nullptr;  ///< 3 per point: cell index at KeyLevel
  int KeyLevel = 0;
  const MortonIndex* Index = nullptr; ///< for ball and nearest-points queries
  double Origin[3] = { 0, 0, 0 };
  double Side = 1.0; ///< side of the root cube
  double SupportFactor = 0.75;
  int MinimumPoints = 15;
  vtkIdType MaximumFitPoints = 4096;
  int MaximumDepth = 12;
  int DegreePolicy = vtkSLIMFitter::ADAPTIVE;
  double NormalWeight = 0.1;
  double Regularization = 1e-6;
  double Tolerance = 1e-3; ///< absolute (input units)
  bool StopAtDataResolution = true;

  void Fit(const Cell& cell, CellResult& out, Scratch& scratch) const;
};

/// Orthonormal frame whose third axis is `n` (unit); deterministic.
void FrameFromNormal(const double n[3], double e[3][3])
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

/// m += lambda sum_k w_k G(u_k)^T G(u_k), G the 3 x 10 gradient matrix of the
/// monomials, from the moments `moments` = sum_k w_k m(u_k): every entry of G^T G is a
/// monomial of degree <= 2. Rows of G: (column, coefficient, linear factor 1/x/y/z).
template<typename Moments>
void AddGradientGram(const Moments& moments, double lambda, Matrix10& m)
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

/// Whether the frame-unit quadric q (the local frame's z is the mean normal) has a second
/// sheet inside the ball |u| <= rho: along the normal through a grid of tangent-plane
/// points, two roots both inside the ball. Such a node renders a spurious surface where it
/// has no data ("dust" around thin parts of scans), so the fit refines instead; it is
/// only asked where the data are one sheet.
bool HasSecondSheet(const double q[10], double rho)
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

//------------------------------------------------------------------------------
void FitContext::Fit(const Cell& cell, CellResult& out, Scratch& scratch) const
{
  const double side = std::ldexp(this->Side, -cell.Level);
  double c[3];
  for (int i = 0; i < 3; ++i)
  {
    c[i] = this->Origin[i] + (cell.Index[i] + 0.5) * side;
  }

  // Support ball: alpha x diagonal; if it holds fewer than N_min points, grown to the
  // distance of the N_min-th nearest point (at most MaximumGrowth times). Growing to
  // exactly that radius (rather than in 1.5x steps) keeps the data-resolution leaves as
  // small, hence as accurate, as N_min allows.
  double radius = this->SupportFactor * std::sqrt(3.0) * side;
  bool grown = false;
  std::vector<vtkIdType>& ball = scratch.Ball;
  this->Index->FindPointsWithinRadius(BlendFactor * radius, c, ball);
  {
    const double r2 = radius * radius;
    vtkIdType inside = 0;
    for (vtkIdType id : ball)
    {
      const double* p = this->Points + 3 * id;
      const double dx = p[0] - c[0], dy = p[1] - c[1], dz = p[2] - c[2];
      inside += (dx * dx + dy * dy + dz * dz <= r2) ? 1 : 0;
    }
    if (inside < this->MinimumPoints)
    {
      grown = true;
      const double farthest2 = this->Index->FindNthNearestDistance2(this->MinimumPoints,
        c,
        BlendFactor * radius,
        ball,
        MaximumGrowth * radius,
        scratch.Near,
        scratch.Distances2);
      radius =
        std::min(MaximumGrowth * radius, std::max(radius, std::sqrt(farthest2) * (1 + 1e-12)));
      this->Index->FindPointsWithinRadius(BlendFactor * radius, c, ball);
    }
  }
  const double s = BlendFactor * radius; // blend radius
  const vtkIdType nIds = static_cast<vtkIdType>(ball.size());
  const vtkIdType* id = ball.data();

  // PASS 1: weights (the renderer's B-spline over the blend radius) and the mean normal.
  std::vector<double>& local = scratch.Local;
  local.resize(static_cast<size_t>(7 * nIds));
  double mean[3] = { 0, 0, 0 };
  double weightSum = 0;
  double spread = 0;
  vtkIdType used = 0;
  for (vtkIdType k = 0; k < nIds; ++k)
  {
    const double* p = this->Points + 3 * id[k];
    const double* n = this->Normals + 3 * id[k];
    const double x[3] = { p[0] - c[0], p[1] - c[1], p[2] - c[2] };
    const double d = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    const double w = vtkSLIMQuadric::BSplineWeight(d, s);
    if (!(w > 0.0))
    {
      continue;
    }
    double* l = local.data() + 7 * used++;
    l[0] = x[0];
    l[1] = x[1];
    l[2] = x[2];
    l[3] = n[0];
    l[4] = n[1];
    l[5] = n[2];
    l[6] = w;
    mean[0] += w * n[0];
    mean[1] += w * n[1];
    mean[2] += w * n[2];
    weightSum += w;
    spread += w * d * d;
  }

  // Local frame: centred, scaled by the weighted RMS distance of the points (so that
  // values and gradients weigh the same whether the data fill the ball or not), z along
  // the mean normal (the identity when the normals cancel, e.g. over two sheets).
  const double h = std::max(1e-6 * s, std::sqrt(spread / std::max(weightSum, 1e-300)));
  double e[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  const double meanLength = std::sqrt(mean[0] * mean[0] + mean[1] * mean[1] + mean[2] * mean[2]);
  if (meanLength > 1e-3 * weightSum)
  {
    const double n[3] = { mean[0] / meanLength, mean[1] / meanLength, mean[2] / meanLength };
    FrameFromNormal(n, e);
  }

  // PASS 2: the quadratic form of sum w (f(u)^2 + lambda |P grad f(u)|^2), P = I - n n^T
  // the projection onto the tangent plane, and the vector v of the constraint
  // sum w grad f(u) . n = sum w (the mean normal derivative is 1). The form is
  // homogeneous, so an exact quadric (sphere, ellipsoid, cylinder) has zero cost
  // whatever its gradient magnitudes: the fit trades no position for |grad f| = 1.
  // Monomials in the authors' order (x^2 y^2 z^2 xy yz zx x y z 1).
  // Accumulated as M = X^T X - T^T T + lambda sum w G^T G with the rows
  // X_k = sqrt(w) m(u_k), T_k = sqrt(w lambda) n_k^T G(u_k) (matrix products), and the
  // sparse G^T G from the moments sum w m(u) (= column 9 of X^T X).
  // Balls holding more than MaximumFitPoints points (coarse levels) are fitted to every
  // stride-th of them, weights scaled by the stride; the ids come in Morton order, so
  // the sample is spread over the ball. Errors use every point.
  for (vtkIdType k = 0; k < used; ++k)
  {
    double* l = local.data() + 7 * k;
    const double u[3] = { (e[0][0] * l[0] + e[0][1] * l[1] + e[0][2] * l[2]) / h,
      (e[1][0] * l[0] + e[1][1] * l[1] + e[1][2] * l[2]) / h,
      (e[2][0] * l[0] + e[2][1] * l[1] + e[2][2] * l[2]) / h };
    const double nl[3] = { e[0][0] * l[3] + e[0][1] * l[4] + e[0][2] * l[5],
      e[1][0] * l[3] + e[1][1] * l[4] + e[1][2] * l[5],
      e[2][0] * l[3] + e[2][1] * l[4] + e[2][2] * l[5] };
    l[0] = u[0];
    l[1] = u[1];
    l[2] = u[2];
    l[3] = nl[0];
    l[4] = nl[1];
    l[5] = nl[2];
  }
  const vtkIdType stride =
    std::max<vtkIdType>(1, (used + this->MaximumFitPoints - 1) / this->MaximumFitPoints);
  const vtkIdType rows = (used + stride - 1) / stride;
  scratch.X.resize(static_cast<size_t>(10 * rows));
  scratch.T.resize(static_cast<size_t>(10 * rows));
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 10>> xs(scratch.X.data(), rows, 10);
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 10>> ts(scratch.T.data(), rows, 10);
  Vector10 v = Vector10::Zero();
  const double lambda = this->NormalWeight;
  for (vtkIdType row = 0; row < rows; ++row)
  {
    const double* l = local.data() + 7 * row * stride;
    const double* u = l;
    const double* nl = l + 3;
    const double w = l[6] * static_cast<double>(stride);
    const double mono[10] = { u[0] * u[0],
      u[1] * u[1],
      u[2] * u[2],
      u[0] * u[1],
      u[1] * u[2],
      u[2] * u[0],
      u[0],
      u[1],
      u[2],
      1.0 };
    // t = n^T G with the gradient rows G: d/dx = (2x, 0, 0, y, 0, z, 1, 0, 0, 0), etc.
    const double t[10] = { 2 * u[0] * nl[0],
      2 * u[1] * nl[1],
      2 * u[2] * nl[2],
      u[1] * nl[0] + u[0] * nl[1],
      u[2] * nl[1] + u[1] * nl[2],
      u[2] * nl[0] + u[0] * nl[2],
      nl[0],
      nl[1],
      nl[2],
      0.0 };
    const double sw = std::sqrt(w);
    const double swl = std::sqrt(w * lambda);
    for (int i = 0; i < 10; ++i)
    {
      xs(row, i) = sw * mono[i];
      ts(row, i) = swl * t[i];
      v(i) += w * t[i];
    }
  }
  Matrix10 m;
  m.noalias() = xs.transpose() * xs;
  m.noalias() -= ts.transpose() * ts;
  AddGradientGram(m.col(9), lambda, m);

  // Minimise c^T M c subject to v . c = W: c = W M^-1 v / (v . M^-1 v). Data that a
  // polynomial fits exactly (a plane through coplanar points with their normals) make M
  // singular, the exact fit spanning its null space: a relative 1e-10 ridge keeps the
  // solve regular, and the normalisation then picks that null vector.
  auto solve = [weightSum](const auto& mat, const auto& vec, auto& solution)
  {
    using Vec = typename std::decay<decltype(vec)>::type;
    using Mat = typename std::decay<decltype(mat)>::type;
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
  };

  // The node error: the largest Taubin distance over the points of the support ball
  // (|p - c| <= R, i.e. blend weight >= its value at R; the B-spline decreases).
  const double errorWeight = vtkSLIMQuadric::BSplineWeight(radius, s);

  // Linear fit: the same objective restricted to (x, y, z, 1) is the trailing block.
  double linear[10] = { 0 };
  double linearError = s;
  {
    const Matrix4 ml = m.block<4, 4>(6, 6);
    const Vector4 vl = v.segment<4>(6);
    Vector4 q;
    if (solve(ml, vl, q))
    {
      for (int i = 0; i < 4; ++i)
      {
        linear[6 + i] = q(i);
      }
      MaxTaubin worst;
      const double g[3] = { q(0), q(1), q(2) };
      for (vtkIdType k = 0; k < used; ++k)
      {
        const double* l = local.data() + 7 * k;
        if (l[6] >= errorWeight &&
          !worst.Add(q(0) * l[0] + q(1) * l[1] + q(2) * l[2] + q(3), g, l + 3))
        {
          break;
        }
      }
      linearError = worst.Get(h, s);
    }
  }

  double quadric[10] = { 0 };
  double quadricError = s;
  const bool needQuadric = this->DegreePolicy == vtkSLIMFitter::QUADRATIC ||
    (this->DegreePolicy == vtkSLIMFitter::ADAPTIVE && linearError > this->Tolerance);
  if (needQuadric)
  {
    // Rotation-invariant ridge on the second-order part: |A|_F^2 with A the symmetric
    // matrix of the quadric, = a0^2 + a1^2 + a2^2 + (a3^2 + a4^2 + a5^2) / 2. It picks
    // the flattest quadric where the data leave directions free (planar patches).
    const double ridge = this->Regularization * weightSum;
    for (int i = 0; i < 6; ++i)
    {
      m(i, i) += (i < 3 ? 1.0 : 0.5) * ridge;
    }
    Vector10 q;
    if (solve(m, v, q))
    {
      for (int i = 0; i < 10; ++i)
      {
        quadric[i] = q(i);
      }
      MaxTaubin worst;
      for (vtkIdType k = 0; k < used; ++k)
      {
        const double* l = local.data() + 7 * k;
        if (l[6] < errorWeight)
        {
          continue;
        }
        double g[3];
        vtkSLIMQuadric::Gradient(quadric, l, g);
        if (!worst.Add(vtkSLIMQuadric::Evaluate(quadric, l), g, l + 3))
        {
          break;
        }
      }
      quadricError = worst.Get(h, s);
      // Only where the data are one oriented sheet (strong mean normal): closed or
      // two-sided data (a whole small sphere, both sides of a thin wall) have two sheets
      // for real.
      if (used >= this->MinimumPoints && meanLength > 0.5 * weightSum &&
        HasSecondSheet(quadric, radius / h))
      {
        quadricError = std::max(quadricError, linearError + 4.0 * this->Tolerance);
      }
    }
  }

  const bool useLinear = this->DegreePolicy == vtkSLIMFitter::LINEAR ||
    (this->DegreePolicy == vtkSLIMFitter::ADAPTIVE &&
      (linearError <= this->Tolerance || linearError < quadricError));
  const double* q = useLinear ? linear : quadric;
  const double error = useLinear ? linearError : quadricError;

  // Back to the schema's frame: x = p - c, u = E x / h (E's rows are the axes), so
  // f(x) = h g(E x / h) = x^T (E^T A E / h) x + (E^T b) . x + h g0.
  vtkSLIMNode& node = out.Node;
  node.Center[0] = c[0];
  node.Center[1] = c[1];
  node.Center[2] = c[2];
  node.Radius = radius;
  node.Parent = cell.ParentNode;
  node.Error = error;
  std::fill(node.Coefficients, node.Coefficients + 10, 0.0);
  if (!useLinear)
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
    node.Coefficients[0] = world[0][0];
    node.Coefficients[1] = world[1][1];
    node.Coefficients[2] = world[2][2];
    node.Coefficients[3] = world[0][1] + world[1][0];
    node.Coefficients[4] = world[1][2] + world[2][1];
    node.Coefficients[5] = world[0][2] + world[2][0];
  }
  for (int i = 0; i < 3; ++i)
  {
    node.Coefficients[6 + i] = e[0][i] * q[6] + e[1][i] * q[7] + e[2][i] * q[8];
  }
  node.Coefficients[9] = h * q[9];
  out.Linear = useLinear;

  // Subdivide? Then find the octants that hold points (all points of the cell lie in
  // the gathered ball: 1.5 alpha diag > diag / 2).
  out.Subdivide = error > this->Tolerance && cell.Level < this->MaximumDepth &&
    !(grown && this->StopAtDataResolution);
  out.ChildMask = 0;
  out.PointsInCell = 0;
  if (out.Subdivide)
  {
    const int shift = this->KeyLevel - cell.Level;
    for (vtkIdType k = 0; k < nIds; ++k)
    {
      const uint32_t* key = this->Keys + 3 * id[k];
      if ((key[0] >> shift) == cell.Index[0] && (key[1] >> shift) == cell.Index[1] &&
        (key[2] >> shift) == cell.Index[2])
      {
        const int octant = static_cast<int>(((key[0] >> (shift - 1)) & 1u) |
          (((key[1] >> (shift - 1)) & 1u) << 1) | (((key[2] >> (shift - 1)) & 1u) << 2));
        out.ChildMask = static_cast<uint8_t>(out.ChildMask | (1u << octant));
        ++out.PointsInCell;
      }
    }
    out.Subdivide = out.ChildMask != 0;
  }
}

/// Fits a range of the cells of one level (vtkSMPTools functor).
struct FitCells
{
  const FitContext& Context;
  const std::vector<Cell>& Cells;
  std::vector<CellResult>& Results;
  vtkSMPThreadLocal<Scratch> Local;

  FitCells(const FitContext& context,
    const std::vector<Cell>& cells,
    std::vector<CellResult>& results)
    : Context(context)
    , Cells(cells)
    , Results(results)
  {
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    Scratch& scratch = this->Local.Local();
    for (vtkIdType i = begin; i < end; ++i)
    {
      this->Context.Fit(this->Cells[i], this->Results[i], scratch);
    }
  }

  void Reduce() {}
};

/// The rendered blend of the leaves at every input point (vtkSLIMImplicitFunction's
/// definition: F = sum w_i f_i / sum w_i, grad = sum w_i grad f_i / sum w_i, with
/// w_i = BSplineWeight(|p - c_i|, 1.5 R_i)); per point the Taubin distance |F|/|grad|.
/// `distance` is -1 where no leaf covers the point.
void BlendedDistances(const std::vector<vtkSLIMNode>& nodes,
  const std::vector<vtkIdType>& leaves,
  const double* points,
  vtkIdType numPoints,
  const MortonIndex& index,
  std::vector<double>& distance)
{
  // PASS 1: the points each leaf covers, in parallel.
  const vtkIdType numLeaves = static_cast<vtkIdType>(leaves.size());
  std::vector<std::vector<vtkIdType>> covered(leaves.size());
  vtkSMPTools::For(0,
    numLeaves,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const vtkSLIMNode& node = nodes[leaves[i]];
        index.FindPointsWithinRadius(BlendFactor * node.Radius, node.Center, covered[i]);
      }
    });
  // PASS 2: invert to per-point leaf lists in leaf order (count, prefix sum, fill). The
  // serial fill keeps the order, hence the sums, independent of the thread count.
  std::vector<vtkIdType> offsets(static_cast<size_t>(numPoints) + 1, 0);
  for (const auto& list : covered)
  {
    for (vtkIdType p : list)
    {
      ++offsets[p + 1];
    }
  }
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  std::vector<int32_t> byPoint(static_cast<size_t>(offsets.back()));
  {
    std::vector<vtkIdType> fill(offsets.begin(), offsets.end() - 1);
    for (vtkIdType i = 0; i < numLeaves; ++i)
    {
      for (vtkIdType p : covered[i])
      {
        byPoint[fill[p]++] = static_cast<int32_t>(i);
      }
      std::vector<vtkIdType>().swap(covered[i]);
    }
  }
  // PASS 3: blend per point, in parallel.
  distance.assign(static_cast<size_t>(numPoints), -1.0);
  vtkSMPTools::For(0,
    numPoints,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = begin; p < end; ++p)
      {
        const double* x = points + 3 * p;
        vtkSLIMBlendAccumulator acc;
        for (vtkIdType k = offsets[p]; k < offsets[p + 1]; ++k)
        {
          const vtkSLIMNode& node = nodes[leaves[byPoint[k]]];
          const double s = BlendFactor * node.Radius;
          acc.Add<vtkSLIMBlendAccumulator::Terms::Blended>(
            node.Center, s, s * s, node.Coefficients, x);
        }
        if (acc.Inside())
        {
          // |F| / |grad| = |sum w f| / |sum w grad f|: the weight sum cancels.
          const double* grad = acc.G;
          const double gl = std::sqrt(grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2]);
          distance[p] = gl > 0 ? std::abs(acc.FW) / gl : std::numeric_limits<double>::infinity();
        }
      }
    });
}
} // namespace

//------------------------------------------------------------------------------
vtkSLIMFitter::vtkSLIMFitter() = default;

//------------------------------------------------------------------------------
const char* vtkSLIMFitter::GetDegreePolicyAsString()
{
  switch (this->DegreePolicy)
  {
    case LINEAR:
      return "Linear";
    case QUADRATIC:
      return "Quadratic";
    default:
      return "Adaptive";
  }
}

//------------------------------------------------------------------------------
void vtkSLIMFitter::ResetResults()
{
  this->BlendedRMSError = 0.0;
  this->BlendedMaximumError = 0.0;
  this->BlendedUncoveredPoints = 0;
  this->BoundingBoxDiagonal = 0.0;
  this->NumberOfNodes = 0;
  this->NumberOfLeaves = 0;
  this->NumberOfLinearLeaves = 0;
  this->Depth = 0;
}

//------------------------------------------------------------------------------
int vtkSLIMFitter::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  this->ResetResults();
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output vtkPolyData.");
    return 0;
  }
  output->Initialize();

  const vtkIdType numPoints = input->GetNumberOfPoints();
  if (numPoints < 1 || !input->GetPoints())
  {
    vtkErrorMacro("The input has no points: nothing to fit.");
    return 1;
  }
  if (numPoints >= std::numeric_limits<int32_t>::max())
  {
    vtkErrorMacro("Too many input points (" << numPoints << ").");
    return 1;
  }
  vtkDataArray* normals = input->GetPointData()->GetArray("Normals");
  if (!normals)
  {
    normals = input->GetPointData()->GetNormals();
  }
  if (!normals)
  {
    vtkErrorMacro("The input has no point array 'Normals' (3 components, unit, outward).");
    return 1;
  }
  if (normals->GetNumberOfComponents() != 3 || normals->GetNumberOfTuples() != numPoints)
  {
    vtkErrorMacro("The point array '" << (normals->GetName() ? normals->GetName() : "") << "' has "
                                      << normals->GetNumberOfComponents() << " components and "
                                      << normals->GetNumberOfTuples() << " tuples; expected 3 and "
                                      << numPoints << ".");
    return 1;
  }

  // Copy to contiguous doubles, check finiteness, normalize the normals.
  std::vector<double> points(static_cast<size_t>(3 * numPoints));
  std::vector<double> unitNormals(static_cast<size_t>(3 * numPoints));
  double bounds[6] = { VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX };
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    double* p = points.data() + 3 * i;
    double* n = unitNormals.data() + 3 * i;
    input->GetPoint(i, p);
    normals->GetTuple(i, n);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      vtkErrorMacro("Point " << i << " has a non-finite coordinate.");
      return 1;
    }
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!std::isfinite(len) || !(len > 1e-12))
    {
      vtkErrorMacro("The normal of point " << i << " is zero or not finite.");
      return 1;
    }
    for (int k = 0; k < 3; ++k)
    {
      n[k] /= len;
      bounds[2 * k] = std::min(bounds[2 * k], p[k]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], p[k]);
    }
  }
  const double extent[3] = { bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] };
  const double diagonal =
    std::sqrt(extent[0] * extent[0] + extent[1] * extent[1] + extent[2] * extent[2]);
  const double maxExtent = std::max(extent[0], std::max(extent[1], extent[2]));
  if (!(diagonal > 0) || !std::isfinite(diagonal))
  {
    vtkErrorMacro("The points' bounding box is degenerate (all points coincide).");
    return 1;
  }
  this->BoundingBoxDiagonal = diagonal;

  // The root cube and every point's cell index at the finest level.
  FitContext ctx;
  ctx.Side = maxExtent * (1.0 + 2.0 * this->BoundingBoxPadding);
  for (int k = 0; k < 3; ++k)
  {
    ctx.Origin[k] = 0.5 * (bounds[2 * k] + bounds[2 * k + 1]) - 0.5 * ctx.Side;
  }
  ctx.KeyLevel = std::max(1, this->MaximumDepth);
  std::vector<uint32_t> keys(static_cast<size_t>(3 * numPoints));
  {
    const double divisions = std::ldexp(1.0, ctx.KeyLevel);
    const uint32_t last = (1u << ctx.KeyLevel) - 1u;
    vtkSMPTools::For(0,
      numPoints,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          for (int k = 0; k < 3; ++k)
          {
            const double t = std::floor((points[3 * i + k] - ctx.Origin[k]) / ctx.Side * divisions);
            keys[3 * i + k] = t <= 0 ? 0u : std::min(last, static_cast<uint32_t>(t));
          }
        }
      });
  }
  // Reorder the points along the Morton curve of their finest cells (ties by id, a
  // total order: deterministic), so that the points of a ball sit close in memory.
  std::vector<uint64_t> codes;
  {
    std::vector<std::pair<uint64_t, vtkIdType>> order(static_cast<size_t>(numPoints));
    vtkSMPTools::For(0,
      numPoints,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          order[i] = std::make_pair(MortonIndex::Interleave(&keys[3 * i], ctx.KeyLevel), i);
        }
      });
    vtkSMPTools::Sort(order.begin(), order.end());
    std::vector<double> sortedPoints(points.size());
    std::vector<double> sortedNormals(unitNormals.size());
    std::vector<uint32_t> sortedKeys(keys.size());
    vtkSMPTools::For(0,
      numPoints,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          const vtkIdType from = order[i].second;
          for (int k = 0; k < 3; ++k)
          {
            sortedPoints[3 * i + k] = points[3 * from + k];
            sortedNormals[3 * i + k] = unitNormals[3 * from + k];
            sortedKeys[3 * i + k] = keys[3 * from + k];
          }
        }
      });
    points.swap(sortedPoints);
    unitNormals.swap(sortedNormals);
    keys.swap(sortedKeys);
    codes.resize(static_cast<size_t>(numPoints));
    for (vtkIdType i = 0; i < numPoints; ++i)
    {
      codes[i] = order[i].first;
    }
  }
  MortonIndex index;
  index.Points = points.data();
  index.Codes = codes.data();
  index.NumberOfPoints = numPoints;
  index.KeyLevel = ctx.KeyLevel;
  index.Side = ctx.Side;
  std::copy(ctx.Origin, ctx.Origin + 3, index.Origin);

  ctx.Points = points.data();
  ctx.Normals = unitNormals.data();
  ctx.Keys = keys.data();
  ctx.Index = &index;
  ctx.SupportFactor = this->SupportFactor;
  ctx.MinimumPoints = this->MinimumPoints;
  ctx.MaximumFitPoints = this->MaximumFitPoints;
  ctx.MaximumDepth = this->MaximumDepth;
  ctx.DegreePolicy = this->DegreePolicy;
  ctx.NormalWeight = this->NormalWeight;
  ctx.Regularization = this->Regularization;
  ctx.Tolerance = this->Tolerance * diagonal;
  ctx.StopAtDataResolution = this->StopAtDataResolution;

  // Level by level: fit the cells of a level in parallel, then number the nodes and
  // create the next level's cells serially, in cell order (deterministic ids).
  const double fitShare = this->ComputeBlendedError ? 0.85 : 1.0;
  std::vector<vtkSLIMNode> nodes;
  std::vector<char> isLeaf;
  std::vector<char> isLinear;
  std::vector<Cell> cells(1, Cell{ { 0, 0, 0 }, 0, -1 });
  double remaining = 1.0; // share of the points still in active cells
  this->UpdateProgress(0.0);
  for (int level = 0; !cells.empty(); ++level)
  {
    std::vector<CellResult> results(cells.size());
    FitCells functor(ctx, cells, results);
    const vtkIdType numCells = static_cast<vtkIdType>(cells.size());
    for (vtkIdType begin = 0; begin < numCells; begin += CellsPerChunk)
    {
      const vtkIdType end = std::min(numCells, begin + CellsPerChunk);
      vtkSMPTools::For(begin, end, functor);
      // Progress: half by level, half by the share of points finished.
      const double levelDone = (level + static_cast<double>(end) / static_cast<double>(numCells)) /
        (this->MaximumDepth + 1);
      this->UpdateProgress(fitShare * std::min(1.0, 0.5 * levelDone + 0.5 * (1.0 - remaining)));
      if (this->GetAbortExecute())
      {
        vtkWarningMacro("Fit aborted; the output is empty.");
        return 1;
      }
    }
    std::vector<Cell> next;
    vtkIdType stillActive = 0;
    for (size_t i = 0; i < cells.size(); ++i)
    {
      const vtkIdType nodeId = static_cast<vtkIdType>(nodes.size());
      nodes.push_back(results[i].Node);
      isLeaf.push_back(results[i].Subdivide ? 0 : 1);
      isLinear.push_back(results[i].Linear ? 1 : 0);
      if (!results[i].Subdivide)
      {
        continue;
      }
      stillActive += results[i].PointsInCell;
      for (int octant = 0; octant < 8; ++octant)
      {
        if (results[i].ChildMask & (1u << octant))
        {
          Cell child;
          for (int k = 0; k < 3; ++k)
          {
            child.Index[k] = 2 * cells[i].Index[k] + ((octant >> k) & 1u);
          }
          child.Level = level + 1;
          child.ParentNode = nodeId;
          next.push_back(child);
        }
      }
    }
    this->Depth = level;
    remaining = static_cast<double>(stillActive) / static_cast<double>(numPoints);
    cells.swap(next);
  }

  std::string why;
  vtkSmartPointer<vtkPolyData> tree = vtkSLIMTree::FromNodes(nodes, true, &why);
  if (!tree)
  {
    vtkErrorMacro("Could not build the tree: " << why);
    return 1;
  }
  std::vector<vtkIdType> leaves;
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    if (isLeaf[i])
    {
      leaves.push_back(static_cast<vtkIdType>(i));
      this->NumberOfLinearLeaves += isLinear[i] ? 1 : 0;
    }
  }
  this->NumberOfNodes = static_cast<vtkIdType>(nodes.size());
  this->NumberOfLeaves = static_cast<vtkIdType>(leaves.size());

  if (this->ComputeBlendedError)
  {
    std::vector<double> distance;
    BlendedDistances(nodes, leaves, points.data(), numPoints, index, distance);
    double sum2 = 0, maximum = 0;
    vtkIdType counted = 0;
    for (double d : distance)
    {
      if (d < 0)
      {
        ++this->BlendedUncoveredPoints;
        continue;
      }
      sum2 += d * d;
      maximum = std::max(maximum, d);
      ++counted;
    }
    this->BlendedRMSError = counted > 0 ? std::sqrt(sum2 / static_cast<double>(counted)) : 0.0;
    this->BlendedMaximumError = maximum;
  }
  output->ShallowCopy(tree);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSLIMFitter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaximumDepth: " << this->MaximumDepth << "\n";
  os << indent << "MinimumPoints: " << this->MinimumPoints << "\n";
  os << indent << "MaximumFitPoints: " << this->MaximumFitPoints << "\n";
  os << indent << "SupportFactor: " << this->SupportFactor << "\n";
  os << indent << "DegreePolicy: " << this->GetDegreePolicyAsString() << "\n";
  os << indent << "NormalWeight: " << this->NormalWeight << "\n";
  os << indent << "Regularization: " << this->Regularization << "\n";
  os << indent << "BoundingBoxPadding: " << this->BoundingBoxPadding << "\n";
  os << indent << "StopAtDataResolution: " << (this->StopAtDataResolution ? "On" : "Off") << "\n";
  os << indent << "ComputeBlendedError: " << (this->ComputeBlendedError ? "On" : "Off") << "\n";
  os << indent << "BlendedRMSError: " << this->BlendedRMSError << "\n";
  os << indent << "BlendedMaximumError: " << this->BlendedMaximumError << "\n";
  os << indent << "BlendedUncoveredPoints: " << this->BlendedUncoveredPoints << "\n";
  os << indent << "BoundingBoxDiagonal: " << this->BoundingBoxDiagonal << "\n";
  os << indent << "NumberOfNodes: " << this->NumberOfNodes << "\n";
  os << indent << "NumberOfLeaves: " << this->NumberOfLeaves << "\n";
  os << indent << "NumberOfLinearLeaves: " << this->NumberOfLinearLeaves << "\n";
  os << indent << "Depth: " << this->Depth << "\n";
}
