// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMFitterSharp.h"

#include "vtkSLIMFitterMath.h"
#include "vtkSLIMSharpFunction.h"

#include <algorithm>
#include <cmath>

namespace slimfit
{
namespace
{
constexpr int MaximumClusters = 3;
constexpr int LloydIterations = 6;
constexpr vtkIdType ClusterSample = 1024;
constexpr vtkIdType SeedSample = 256;
// The selection: a cell gets a sharp function only where its data hold a real crease,
// corner or thin wall, and the attempt stops early where they cannot:
// - SeedBand: before the k-means, at most this share of the normals (SeedSample of them)
//   lies in the middle half of the arcs between the extreme normals (Band); a scan's
//   noisy normals fill that band, a crease's leave it empty but for the crease vertices;
// - OffArcShare: after it, each cluster tight: at most this share of its normals lies
//   off the arcs to the other centres (Band::OffArc);
// - InterleavedFraction: the clusters lie apart, a crease between them: at most this
//   share of the support's points sits where another cluster's function is the active
//   one beyond the tolerance;
// - Gain: the combination beats the smooth fit's error by this factor.
// Measured on the shared scans and CAD parts (docs/sharp-features.md, "Selection" and
// "Sharp fitting by default"): SeedBand 0.7 and InterleavedFraction 0.2, rather than 0.5
// and 0.1, take the default blend's q99 on casting from 0.60% to 0.42% of the diagonal,
// featuretype 0.91% to 0.76% (the bunny: 751 sharp leaves instead of 503, within twice
// the smooth fit's time); no early out (SeedBand 1) gains little more and gives the noisy
// torus of TestSLIMFitterSharp a sharp node.
constexpr double SeedBand = 0.7;
constexpr double OffArcShare = 0.5;
constexpr double InterleavedFraction = 0.2;
constexpr double Gain = 1.2;
// A cell that subdivides anyway keeps a sharp fit only where it meets the tolerance, which
// the large cells of the coarse levels almost never do (featuretype.stl: 2,556 of 3,572
// such attempts fail, holding 93% of the points the attempts see, the largest part of the
// fit time). In such a cell of more than 2 PreviewPoints points the attempt first runs on
// an even subset of PreviewPoints of them (every stride-th in Morton order, spread over
// the ball) and stops there when that fails; when it passes, the attempt on every point
// decides, so an accepted sharp fit is what it was (docs/sharp-features.md, "Fit time").
constexpr vtkIdType PreviewPoints = 256;

inline double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline bool Normalize(double v[3])
{
  const double len = std::sqrt(Dot(v, v));
  if (!(len > 1e-300))
  {
    return false;
  }
  v[0] /= len;
  v[1] /= len;
  v[2] /= len;
  return true;
}

/// Index of the row whose normal has the smallest largest cosine to the centres.
vtkIdType Farthest(const double* local,
  vtkIdType used,
  const double (*centres)[3],
  int count,
  double& bestCosine)
{
  vtkIdType best = -1;
  bestCosine = 2.0;
  const vtkIdType stride = std::max<vtkIdType>(1, (used + ClusterSample - 1) / ClusterSample);
  for (vtkIdType k = 0; k < used; k += stride)
  {
    const double* n = local + 7 * k + 3;
    double cosine = -2.0;
    for (int j = 0; j < count; ++j)
    {
      cosine = std::max(cosine, Dot(n, centres[j]));
    }
    if (cosine < bestCosine)
    {
      bestCosine = cosine;
      best = k;
    }
  }
  return best;
}

/// The middle half of the arcs between cluster centres: a normal lies in it when its
/// angles to its two nearest centres differ by less than half the angle between them.
/// A crease's normals leave it empty but for the averaged normals of the crease
/// vertices (which lie on both sheets); a scan's noisy normals, or a rounded ridge's,
/// fill it.
struct Band
{
  const double (*Centres)[3];
  int Count;
  double Between[MaximumClusters][MaximumClusters];
  double HalfCos[MaximumClusters][MaximumClusters];
  double HalfSin[MaximumClusters][MaximumClusters];

  Band(const double (*centres)[3], int count)
    : Centres(centres)
    , Count(count)
  {
    for (int i = 0; i < count; ++i)
    {
      for (int j = 0; j < count; ++j)
      {
        this->Between[i][j] = Angle(centres[i], centres[j]);
        this->HalfCos[i][j] = std::cos(0.5 * this->Between[i][j]);
        this->HalfSin[i][j] = std::sin(0.5 * this->Between[i][j]);
      }
    }
  }

  static double Angle(const double* a, const double* b)
  {
    return std::acos(std::max(-1.0, std::min(1.0, Dot(a, b))));
  }

  /// True when `n` lies in the band; `first`, `second`: its two nearest centres. With
  /// a, b the angles to them and d half the angle between them, b - a < d is
  /// cos b > cos(a + d) (no acos per row).
  bool Inside(const double* n, int& first, int& second) const
  {
    double cosine[MaximumClusters];
    for (int j = 0; j < this->Count; ++j)
    {
      cosine[j] = std::max(-1.0, std::min(1.0, Dot(n, this->Centres[j])));
    }
    first = 0;
    second = 1;
    if (cosine[second] > cosine[first])
    {
      std::swap(first, second);
    }
    if (this->Count == 3 && cosine[2] > cosine[second])
    {
      second = 2;
      if (cosine[second] > cosine[first])
      {
        std::swap(first, second);
      }
    }
    const double c = this->HalfCos[first][second];
    if (cosine[first] <= -c)
    {
      return true; // a + d >= pi
    }
    const double sine = std::sqrt(1.0 - cosine[first] * cosine[first]);
    return cosine[second] > cosine[first] * c - sine * this->HalfSin[first][second];
  }

  /// Weighted share of the (sampled) rows of each cluster whose normal lies off the arcs
  /// from its centre to the others by more than the sine of a quarter of the angle to
  /// the nearest other centre: the averaged normals of crease vertices, and the normals
  /// of a face curved across the crease (a cylinder meeting a plane), lie on those arcs,
  /// a scan's noise spreads off them as much as along them. The largest share.
  double OffArc(const double* local, vtkIdType used, const std::vector<int>& label) const
  {
    double axis[MaximumClusters][MaximumClusters][3];
    double limit[MaximumClusters];
    for (int i = 0; i < this->Count; ++i)
    {
      double nearest = 4.0;
      for (int j = 0; j < this->Count; ++j)
      {
        if (i != j)
        {
          const double* a = this->Centres[i];
          const double* b = this->Centres[j];
          double* m = axis[i][j];
          m[0] = a[1] * b[2] - a[2] * b[1];
          m[1] = a[2] * b[0] - a[0] * b[2];
          m[2] = a[0] * b[1] - a[1] * b[0];
          if (!Normalize(m))
          {
            m[0] = m[1] = m[2] = 0.0; // opposite centres: every normal is on an arc
          }
          nearest = std::min(nearest, this->Between[i][j]);
        }
      }
      limit[i] = std::sin(0.25 * nearest);
    }
    const vtkIdType stride = std::max<vtkIdType>(1, (used + ClusterSample - 1) / ClusterSample);
    double off[MaximumClusters] = { 0, 0, 0 };
    double all[MaximumClusters] = { 0, 0, 0 };
    for (vtkIdType k = 0; k < used; k += stride)
    {
      const double* l = local + 7 * k;
      const int i = label[k];
      double distance = 2.0;
      for (int j = 0; j < this->Count; ++j)
      {
        if (i != j)
        {
          distance = std::min(distance, std::abs(Dot(l + 3, axis[i][j])));
        }
      }
      all[i] += l[6];
      off[i] += distance > limit[i] ? l[6] : 0.0;
    }
    double share = 0;
    for (int i = 0; i < this->Count; ++i)
    {
      share = std::max(share, all[i] > 0 ? off[i] / all[i] : 1.0);
    }
    return share;
  }

  /// Weighted share of the (sampled: at most SeedSample) rows in the band.
  double Share(const double* local, vtkIdType used) const
  {
    const vtkIdType stride = std::max<vtkIdType>(1, (used + SeedSample - 1) / SeedSample);
    double inside = 0, all = 0;
    int first, second;
    for (vtkIdType k = 0; k < used; k += stride)
    {
      const double* l = local + 7 * k;
      all += l[6];
      inside += this->Inside(l + 3, first, second) ? l[6] : 0.0;
    }
    return all > 0 ? inside / all : 1.0;
  }
};

/// Lloyd iterations of spherical k-means; returns the weighted count of each cluster's
/// points in `counts`.
void Lloyd(const double* local,
  vtkIdType used,
  int count,
  double (*centres)[3],
  std::vector<int>& label,
  int counts[MaximumClusters])
{
  label.assign(static_cast<size_t>(used), 0);
  // The iterations on an even subset of at most ClusterSample rows (coarse cells hold
  // many thousands), then one assignment of every row.
  const vtkIdType stride = std::max<vtkIdType>(1, (used + ClusterSample - 1) / ClusterSample);
  for (int iteration = 0; iteration <= LloydIterations; ++iteration)
  {
    const bool last = iteration == LloydIterations;
    const vtkIdType step = last ? 1 : stride;
    bool changed = iteration == 0;
    double sums[MaximumClusters][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
    std::fill(counts, counts + MaximumClusters, 0);
    for (vtkIdType k = 0; k < used; k += step)
    {
      const double* l = local + 7 * k;
      int best = 0;
      double bestCosine = -2.0;
      for (int j = 0; j < count; ++j)
      {
        const double cosine = Dot(l + 3, centres[j]);
        if (cosine > bestCosine)
        {
          bestCosine = cosine;
          best = j;
        }
      }
      changed = changed || label[k] != best;
      label[k] = best;
      ++counts[best];
      if (!last) // the final assignment moves no centre
      {
        for (int i = 0; i < 3; ++i)
        {
          sums[best][i] += l[6] * l[3 + i];
        }
      }
    }
    if (last)
    {
      break;
    }
    for (int j = 0; j < count; ++j)
    {
      if (Normalize(sums[j]))
      {
        std::copy(sums[j], sums[j] + 3, centres[j]);
      }
    }
    if (!changed)
    {
      iteration = LloydIterations - 1; // converged: the final assignment
    }
  }
}

/// The fitter's objective over the rows of cluster `j`, as a plane and, when the plane
/// misses the tolerance, a quadric without a second sheet; the better one in `q`.
bool FitCluster(const double* local,
  vtkIdType used,
  const std::vector<int>& label,
  int j,
  const double centre[3],
  int clusterSize,
  const SharpParameters& p,
  double q[10],
  bool& quadric)
{
  const vtkIdType stride =
    std::max<vtkIdType>(1, (clusterSize + p.MaximumFitPoints - 1) / p.MaximumFitPoints);
  Matrix10 m = Matrix10::Zero();
  Vector10 v = Vector10::Zero();
  Vector10 moments = Vector10::Zero();
  double weightSum = 0;
  vtkIdType seen = 0;
  for (vtkIdType k = 0; k < used; ++k)
  {
    if (label[k] != j || (seen++ % stride) != 0)
    {
      continue;
    }
    const double* l = local + 7 * k;
    const double* u = l;
    const double* nl = l + 3;
    const double w = l[6] * static_cast<double>(stride);
    // A normal beyond the crease angle from its cluster (an averaged vertex normal on
    // the crease) keeps only its position.
    const bool normal = Dot(nl, centre) >= p.CosAngle;
    double mono[10];
    Monomials(u, mono);
    // The lower triangle of the symmetric rank-one terms (mirrored below): half the
    // products of the full outer products.
    if (normal)
    {
      double t[10];
      NormalDerivatives(u, nl, t);
      const double wl = w * p.Lambda;
      for (int a = 0; a < 10; ++a)
      {
        const double wm = w * mono[a];
        const double wt = wl * t[a];
        for (int b = 0; b <= a; ++b)
        {
          m(a, b) += wm * mono[b] - wt * t[b];
        }
        moments(a) += wl * mono[a];
        v(a) += w * t[a];
      }
      weightSum += w;
    }
    else
    {
      for (int a = 0; a < 10; ++a)
      {
        const double wm = w * mono[a];
        for (int b = 0; b <= a; ++b)
        {
          m(a, b) += wm * mono[b];
        }
      }
    }
  }
  if (!(weightSum > 0))
  {
    return false;
  }
  m.triangularView<Eigen::StrictlyUpper>() = m.transpose();
  AddGradientGram(moments, 1.0, m);

  // The cluster's own error (its points in the support ball).
  auto clusterError = [&](const double* poly)
  {
    MaxTaubin worst;
    for (vtkIdType k = 0; k < used; ++k)
    {
      const double* l = local + 7 * k;
      if (label[k] != j || l[6] < p.ErrorWeight)
      {
        continue;
      }
      double g[3];
      vtkSLIMQuadric::Gradient(poly, l, g);
      if (!worst.Add(vtkSLIMQuadric::Evaluate(poly, l), g, l + 3))
      {
        break;
      }
    }
    return worst.Get(p.Scale, p.Cap);
  };

  double linear[10] = { 0 };
  double linearError = p.Cap;
  {
    const Matrix4 ml = m.block<4, 4>(6, 6);
    const Vector4 vl = v.segment<4>(6);
    Vector4 solution;
    if (SolveConstrained(ml, vl, weightSum, solution))
    {
      for (int i = 0; i < 4; ++i)
      {
        linear[6 + i] = solution(i);
      }
      linearError = clusterError(linear);
    }
  }
  quadric = false;
  std::copy(linear, linear + 10, q);
  if (linearError <= p.Tolerance || clusterSize < 10)
  {
    return linearError < p.Cap;
  }
  const double ridge = p.Ridge * weightSum;
  for (int i = 0; i < 6; ++i)
  {
    m(i, i) += (i < 3 ? 1.0 : 0.5) * ridge;
  }
  Vector10 solution;
  if (SolveConstrained(m, v, weightSum, solution))
  {
    double full[10];
    for (int i = 0; i < 10; ++i)
    {
      full[i] = solution(i);
    }
    // The second-sheet test looks along the cluster's normal: its frame.
    double e[3][3];
    FrameFromNormal(centre, e);
    const double transposed[3][3] = {
      { e[0][0], e[1][0], e[2][0] }, { e[0][1], e[1][1], e[2][1] }, { e[0][2], e[1][2], e[2][2] }
    };
    double inFrame[10];
    TransformQuadric(full, transposed, 1.0, true, inFrame);
    if (!HasSecondSheet(inFrame, p.Rho) && clusterError(full) < linearError)
    {
      std::copy(full, full + 10, q);
      quadric = true;
    }
  }
  return linearError < p.Cap || quadric;
}

/// The sharp fit of `used` rows (FitSharp without the preview).
bool FitRows(const double* local,
  vtkIdType used,
  const SharpParameters& p,
  SharpScratch& scratch,
  SharpFit& out)
{
  if (used < 2 * p.MinimumClusterPoints)
  {
    return false;
  }
  // Seeds: the normal farthest from the mean, then the one farthest from it.
  double centres[MaximumClusters][3];
  {
    double mean[3] = { 0, 0, 0 };
    for (vtkIdType k = 0; k < used; ++k)
    {
      const double* l = local + 7 * k;
      for (int i = 0; i < 3; ++i)
      {
        mean[i] += l[6] * l[3 + i];
      }
    }
    if (!Normalize(mean))
    {
      std::copy(local + 3, local + 6, mean);
    }
    double cosine;
    const vtkIdType a = Farthest(local, used, &mean, 1, cosine);
    std::copy(local + 7 * a + 3, local + 7 * a + 6, centres[0]);
    const vtkIdType b = Farthest(local, used, centres, 1, cosine);
    if (!(cosine < p.CosAngle))
    {
      return false; // one smooth sheet of normals
    }
    std::copy(local + 7 * b + 3, local + 7 * b + 6, centres[1]);
    // Early out before the k-means: the normals of a crease or corner gather around the
    // extreme ones (two, or three where some normal lies beyond the crease angle from
    // both); a scan's noisy normals spread between them.
    int seeds = 2;
    const vtkIdType c = Farthest(local, used, centres, 2, cosine);
    if (cosine < p.CosAngle)
    {
      std::copy(local + 7 * c + 3, local + 7 * c + 6, centres[2]);
      seeds = 3;
    }
    if (Band(centres, seeds).Share(local, used) > SeedBand)
    {
      return false;
    }
  }
  std::vector<int>& label = scratch.Label;
  int counts[MaximumClusters] = { 0, 0, 0 };
  int count = 2;
  Lloyd(local, used, count, centres, label, counts);
  {
    double cosine;
    const vtkIdType c = Farthest(local, used, centres, 2, cosine);
    if (cosine < p.CosAngle)
    {
      double saved[2][3];
      std::copy(&centres[0][0], &centres[0][0] + 6, &saved[0][0]);
      const int savedCounts[2] = { counts[0], counts[1] };
      scratch.EdgeLabel.swap(label);
      std::copy(local + 7 * c + 3, local + 7 * c + 6, centres[2]);
      count = 3;
      Lloyd(local, used, count, centres, label, counts);
      if (*std::min_element(counts, counts + 3) < p.MinimumClusterPoints)
      {
        // The third cluster is too small to fit: back to the edge's clusters.
        std::copy(&saved[0][0], &saved[0][0] + 6, &centres[0][0]);
        count = 2;
        label.swap(scratch.EdgeLabel);
        counts[0] = savedCounts[0];
        counts[1] = savedCounts[1];
        counts[2] = 0;
      }
    }
  }
  if (std::min(counts[0], counts[1]) < p.MinimumClusterPoints ||
    !(Dot(centres[0], centres[1]) < p.CosAngle))
  {
    return false;
  }
  if (Band(centres, count).OffArc(local, used, label) > OffArcShare)
  {
    return false;
  }

  // One function per cluster.
  double q[MaximumClusters][10];
  out.Quadrics = 0;
  for (int j = 0; j < count; ++j)
  {
    bool quadric = false;
    if (!FitCluster(local, used, label, j, centres[j], counts[j], p, q[j], quadric))
    {
      return false;
    }
    out.Quadrics += quadric ? 1 : 0;
  }

  // Operators: max where each cluster lies inside the other's function.
  double inside[MaximumClusters][MaximumClusters] = { { 0 } }; // mean f_i over cluster j
  double weights[MaximumClusters] = { 0, 0, 0 };
  for (vtkIdType k = 0; k < used; ++k)
  {
    const double* l = local + 7 * k;
    const int j = label[k];
    weights[j] += l[6];
    for (int i = 0; i < count; ++i)
    {
      inside[i][j] += l[6] * vtkSLIMQuadric::Evaluate(q[i], l);
    }
  }
  auto isMax = [&](int a, int b)
  { return inside[a][b] / weights[b] + inside[b][a] / weights[a] < 0.0; };
  int order[3] = { 0, 1, 2 };
  bool first = isMax(0, 1);
  bool third = first;
  if (count == 3)
  {
    const bool ops[3] = { isMax(0, 1), isMax(0, 2), isMax(1, 2) };
    if (ops[0] == ops[1] && ops[1] == ops[2])
    {
      third = first;
    }
    else
    {
      // The pair whose operator differs is the inner one.
      const int odd = ops[1] == ops[2] ? 0 : (ops[0] == ops[2] ? 1 : 2);
      static const int pairs[3][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 2, 0 } };
      std::copy(pairs[odd], pairs[odd] + 3, order);
      first = ops[odd];
      third = !first;
    }
  }
  out.Kind = vtkSLIMSharp::MakeKind(count, first, third);
  for (int j = 0; j < count; ++j)
  {
    std::copy(q[order[j]], q[order[j]] + 10, out.Q[j]);
  }
  for (int j = count; j < MaximumClusters; ++j)
  {
    std::fill(out.Q[j], out.Q[j] + 10, 0.0);
  }

  // The error of the combination over the support ball, which must beat the smooth fit
  // by Gain; and the clusters must lie apart (a crease line between them), not
  // interleaved: a point's own cluster function is the active one, or within the
  // tolerance of it.
  MaxTaubin worst;
  const double reject = std::min(p.Reject / Gain, p.Limit);
  const double reject2 = (reject / p.Scale) * (reject / p.Scale);
  const double margin = p.Tolerance / p.Scale;
  double interleaved = 0, weight = 0;
  for (vtkIdType k = 0; k < used; ++k)
  {
    const double* l = local + 7 * k;
    if (l[6] < p.ErrorWeight)
    {
      continue;
    }
    double g[3];
    const double value = vtkSLIMSharp::EvaluateWithGradient(out.Kind, out.Q[0], out.Q[1], l, g);
    if (!worst.Add(value, g, l + 3) || worst.Ratio2 >= reject2)
    {
      break;
    }
    weight += l[6];
    interleaved += std::abs(value - vtkSLIMQuadric::Evaluate(q[label[k]], l)) > margin ? l[6] : 0.0;
  }
  out.Error = worst.Get(p.Scale, p.Cap);
  return out.Error < reject && interleaved <= InterleavedFraction * weight;
}
} // namespace

//------------------------------------------------------------------------------
bool FitSharp(const double* local,
  vtkIdType used,
  const SharpParameters& p,
  SharpScratch& scratch,
  SharpFit& out)
{
  // A large cell that subdivides anyway is previewed (PreviewPoints).
  if (p.Preview && used > 2 * PreviewPoints)
  {
    const vtkIdType stride = used / PreviewPoints;
    std::vector<double>& preview = scratch.Preview;
    preview.clear();
    for (vtkIdType k = 0; k < used; k += stride)
    {
      preview.insert(preview.end(), local + 7 * k, local + 7 * k + 7);
    }
    if (!FitRows(preview.data(), static_cast<vtkIdType>(preview.size() / 7), p, scratch, out))
    {
      return false;
    }
  }
  return FitRows(local, used, p, scratch, out);
}
} // namespace slimfit
