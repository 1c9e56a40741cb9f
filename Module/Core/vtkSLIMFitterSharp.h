// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkSLIMFitterSharp.h
 * @brief   vtkSLIMFitter's sharp fits (private to SLIM::Core): MPU's edge and corner
 *          functions for a cell whose smooth fit fails.
 *
 * Ohtake et al., "Multi-level Partition of Unity Implicits" (SIGGRAPH 2003), sec. 4: a
 * cell whose normals hold two or three clusters gets one low-degree function per
 * cluster, combined by max (a convex edge: the insides intersect) or min (a concave
 * edge: they unite); three clusters make a corner (vtkSLIMSharpFunction.h). Both sides
 * of a thin wall are the same case (two opposite clusters, max), so they stay two sheets
 * instead of one function averaging them.
 *
 * 1. Clusters: k-means on the unit normals (cosine similarity, weighted; iterated on an
 *    even subset of at most 1024 points, then every point assigned), seeded by the
 *    farthest-point rule: the normal farthest from the mean, then the one farthest from
 *    it (two clusters when their angle exceeds the crease angle), then the one farthest
 *    from both (a third when its angle to both exceeds it). Clusters holding fewer than
 *    MinimumClusterPoints points are dropped (a corner falls back to an edge).
 * 2. Per cluster the fitter's own objective (vtkSLIMFitterCells) over the cluster's
 *    points: a plane, or a quadric where the plane misses the tolerance and the quadric
 *    has no second sheet within the ball. Points whose normal lies beyond the crease
 *    angle from their cluster's mean (averaged vertex normals on the crease itself) keep
 *    only their position term.
 * 3. Operators: max for a pair when each cluster's points lie inside the other's
 *    function (mean value < 0), else min; for a corner the pair whose operator differs
 *    from the other two is the inner one.
 * 4. The error: the largest Taubin distance of the combination over every point of the
 *    support ball, as for smooth nodes. The caller keeps the sharp fit when it is
 *    smaller than the smooth one by a clear factor (and within SharpParameters::Limit).
 * 5. Selection: only where the data hold a real crease, corner or thin wall: few normals
 *    between the extreme ones (an early out before the k-means), tight clusters, clusters
 *    apart in space (not interleaved); the tests and their measured thresholds are at
 *    the top of vtkSLIMFitterSharp.cxx (docs/sharp-features.md, "Selection").
 * 6. Preview (SharpParameters::Preview, a cell that subdivides anyway, which keeps the
 *    sharp fit only where it meets the tolerance): in a cell of more than 512 points the
 *    attempt first runs on an even subset of 256 of them and stops when that fails; an
 *    accepted fit is always the attempt on every point (docs/sharp-features.md, "Fit time").
 */
#ifndef vtkSLIMFitterSharp_h
#define vtkSLIMFitterSharp_h

#include "vtkType.h"

#include <vector>

namespace slimfit
{
/// Parameters of one sharp fit; lengths in the cell's frame units unless noted.
struct SharpParameters
{
  double CosAngle = 0.9;    ///< cosine of the crease angle
  double ErrorWeight = 0.0; ///< weight of the support radius (error points: w >= it)
  double Lambda = 0.1;      ///< NormalWeight
  double Ridge = 1e-6;      ///< Regularization (times the cluster's weight sum)
  double Tolerance = 1e-3;  ///< input units
  double Scale = 1.0;       ///< the frame's unit h (input units)
  double Cap = 1.0;         ///< the blend radius, the error cap (input units)
  double Rho = 1.0;         ///< support radius, frame units (second-sheet test)
  double Reject = 1e300;    ///< input units: the smooth fit's error (to beat by a factor)
  double Limit = 1e300;     ///< input units: give up once the error reaches it
  bool Preview = false;     ///< a cell that subdivides anyway: preview a large one
  int MinimumClusterPoints = 4;
  vtkIdType MaximumFitPoints = 4096;
};

/// Result: the kind code and frame-unit polynomials, ordered as the kind reads them.
struct SharpFit
{
  int Kind = 0;
  double Q[3][10];
  double Error = 0.0; ///< input units
  int Quadrics = 0;   ///< how many of the functions are quadrics
};

/// Per-thread scratch.
struct SharpScratch
{
  std::vector<int> Label;
  std::vector<int> EdgeLabel;  ///< the edge's clusters while a corner is tried
  std::vector<double> Preview; ///< rows of the preview of a large cell (FitSharp)
};

/**
 * The sharp fit of the `used` rows of `local` (7 doubles each: frame-unit position,
 * normal in the frame, weight). False when the normals do not form two or three
 * clusters, these are no crease (the selection in vtkSLIMFitterSharp.cxx), a cluster
 * fit fails, or the error does not beat parameters.Reject (the smooth fit's) by a clear
 * factor or reaches parameters.Limit.
 */
bool FitSharp(const double* local,
  vtkIdType used,
  const SharpParameters& parameters,
  SharpScratch& scratch,
  SharpFit& out);
} // namespace slimfit

#endif
// VTK-HeaderTest-Exclude: vtkSLIMFitterSharp.h
