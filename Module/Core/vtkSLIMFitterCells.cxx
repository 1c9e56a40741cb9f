// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMFitterCells.h"

#include "vtkSLIMBlendAccumulator.h"
#include "vtkSLIMQuadric.h"
#include "vtkSLIMSharpFunction.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <type_traits>
#include <utility>

namespace slimfit
{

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
    double mono[10], t[10];
    Monomials(u, mono);
    NormalDerivatives(u, nl, t); // t = n^T G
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
  { return SolveConstrained(mat, vec, weightSum, solution); };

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
  double error = useLinear ? linearError : quadricError;

  // Sharp features (MPU's edge and corner functions, vtkSLIMFitterSharp.h): where the
  // smooth fit misses the tolerance, two or three clusters of normals may be fitted
  // separately and combined by min/max; kept when that is more accurate.
  bool sharp = false;
  SharpFit& sharpFit = scratch.SharpResult;
  if (this->SharpFeatures && error > this->Tolerance && used >= this->MinimumPoints)
  {
    SharpParameters sp;
    sp.CosAngle = this->SharpCosAngle;
    sp.ErrorWeight = errorWeight;
    sp.Lambda = lambda;
    sp.Ridge = this->Regularization;
    sp.Tolerance = this->Tolerance;
    sp.Scale = h;
    sp.Cap = s;
    sp.Rho = radius / h;
    sp.MaximumFitPoints = this->MaximumFitPoints;
    sp.Reject = error;
    // A cell that subdivides anyway keeps a sharp function only where it meets the
    // tolerance: its children fit the crease otherwise (no coarse sharp nodes where a
    // smooth surface curves, and the attempt stops sooner).
    const bool leaf = cell.Level >= this->MaximumDepth || (grown && this->StopAtDataResolution);
    sp.Limit = leaf ? error : this->Tolerance;
    sp.Preview = this->SharpPreview && !leaf;
    if (FitSharp(local.data(), used, sp, scratch.Sharp, sharpFit))
    {
      sharp = true;
      error = sharpFit.Error;
    }
  }

  // Back to the schema's frame: x = p - c, u = E x / h (E's rows are the axes), so
  // f(x) = h g(E x / h) = x^T (E^T A E / h) x + (E^T b) . x + h g0.
  vtkSLIMNode& node = out.Node;
  node.Center[0] = c[0];
  node.Center[1] = c[1];
  node.Center[2] = c[2];
  node.Radius = radius;
  node.Parent = cell.ParentNode;
  node.Error = error;
  TransformQuadric(sharp ? sharpFit.Q[0] : q, e, h, sharp || !useLinear, node.Coefficients);
  node.Kind = sharp ? sharpFit.Kind : 0;
  std::fill(node.Extra, node.Extra + vtkSLIMSharp::NumberOfExtraCoefficients, 0.0);
  if (sharp)
  {
    for (int k = 1; k < vtkSLIMSharp::Count(sharpFit.Kind); ++k)
    {
      TransformQuadric(sharpFit.Q[k], e, h, true, node.Extra + 10 * (k - 1));
    }
  }
  out.Linear = useLinear && !sharp;
  out.Sharp = sharp;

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
            node.Center, s, s * s, node.Coefficients, x, node.Kind, node.Extra);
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
} // namespace slimfit
