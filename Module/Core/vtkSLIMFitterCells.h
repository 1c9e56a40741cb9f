// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkSLIMFitterCells.h
 * @brief   vtkSLIMFitter's octree cells and their local fits (private to SLIM::Core).
 *
 * The fitter (Ohtake, Belyaev, Alexa, SGP 2005) subdivides an octree level by level; each
 * cell of a level is fitted independently (FitCells, a vtkSMPTools functor over
 * FitContext::Fit): a quadric (or a plane) over the points of the cell's support ball,
 * Taubin's error, and whether to subdivide. The points are searched through their Morton
 * order (MortonIndex). BlendedDistances measures the finished tree's blend at the points.
 * Not installed, not wrapped.
 */
#ifndef vtkSLIMFitterCells_h
#define vtkSLIMFitterCells_h

#include "vtkSLIMFitter.h"
#include "vtkSLIMFitterMath.h"
#include "vtkSLIMFitterSharp.h"
#include "vtkSLIMNode.h"
#include "vtkSMPThreadLocal.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace slimfit
{
/// Blend radius of a node over its support radius (renderer and implicit function).
constexpr double BlendFactor = 1.5;
/// Largest growth of a support ball that holds too few points.
constexpr double MaximumGrowth = 25.0;
/// Cells fitted between two progress reports / abort checks.
constexpr vtkIdType CellsPerChunk = 2048;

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
  bool Sharp = false;         ///< an edge or corner node (vtkSLIMFitterSharp.h)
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
  SharpScratch Sharp;
  SharpFit SharpResult;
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
  bool SharpFeatures = true;
  double SharpCosAngle = 0.9; ///< cosine of the crease angle
  bool SharpPreview = true;   ///< vtkSLIMFitter::SharpPreview

  void Fit(const Cell& cell, CellResult& out, Scratch& scratch) const;
};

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
  std::vector<double>& distance);
} // namespace slimfit

#endif
