// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMNormalEstimationPasses.h"

#include "vtkSLIMDisjointSets.h"

#include "vtkObject.h"
#include "vtkSMPTools.h"
#include "vtkSetGet.h"

#include <Eigen/Eigenvalues> // for SelfAdjointEigenSolver (PCA)
#include <nanoflann.hpp>     // for the k-d tree

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numeric>
#include <queue>
#include <tuple>

namespace vtkSLIMNormalEstimationPasses
{
//------------------------------------------------------------------------------
double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

//------------------------------------------------------------------------------
bool Normalized(const double v[3], double out[3])
{
  const double len = std::sqrt(Dot(v, v));
  if (!(len > 0.0) || !std::isfinite(len))
  {
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    out[c] = v[c] / len;
  }
  return true;
}

namespace
{
// nanoflann's view of an interleaved xyz array.
struct CloudAdaptor
{
  const std::vector<double>& X;
  size_t kdtree_get_point_count() const { return this->X.size() / 3; }
  double kdtree_get_pt(size_t i, size_t d) const { return this->X[3 * i + d]; }
  template<class BBox>
  bool kdtree_get_bbox(BBox&) const
  {
    return false;
  }
};
using KdTree =
  nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, CloudAdaptor>,
    CloudAdaptor,
    3,
    uint32_t>;

// The k nearest neighbours of every point (the point itself excluded), nearest first,
// and the squared distance to the farthest of them.
struct Neighbourhoods
{
  int K = 0;
  std::vector<uint32_t> Ids; // N * K
  std::vector<double> Radius2;

  const uint32_t* Of(vtkIdType i) const { return this->Ids.data() + i * this->K; }
};

Neighbourhoods FindNeighbours(const std::vector<double>& x, int k)
{
  const vtkIdType n = static_cast<vtkIdType>(x.size() / 3);
  CloudAdaptor cloud{ x };
  KdTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)); // builds the index
  Neighbourhoods nb;
  nb.K = k;
  nb.Ids.resize(static_cast<size_t>(n) * k);
  nb.Radius2.resize(n);
  // Queries are const on the tree, hence safe from several threads.
  vtkSMPTools::For(0,
    n,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<uint32_t> ids(k + 1);
      std::vector<double> d2(k + 1);
      for (vtkIdType i = begin; i < end; ++i)
      {
        const size_t found = tree.knnSearch(&x[3 * i], k + 1, ids.data(), d2.data());
        // Drop the point itself; among more than k coincident points it may not be
        // returned, then the farthest hit goes.
        size_t self = found - 1;
        for (size_t m = 0; m < found; ++m)
        {
          if (ids[m] == static_cast<uint32_t>(i))
          {
            self = m;
            break;
          }
        }
        uint32_t* out = nb.Ids.data() + i * k;
        int c = 0;
        for (size_t m = 0; m < found && c < k; ++m)
        {
          if (m != self)
          {
            out[c++] = ids[m];
          }
        }
        for (; c < k; ++c) // fewer hits than asked (cannot happen for n > k)
        {
          out[c] = static_cast<uint32_t>(i);
        }
        nb.Radius2[i] = d2[found - 1];
      }
    });
  return nb;
}

// Tangent-plane normals by PCA; planar[i] = 0 where the neighbourhood spans no plane.
void EstimatePlaneNormals(const std::vector<double>& x,
  const Neighbourhoods& nb,
  std::vector<double>& normals,
  std::vector<char>& planar)
{
  const vtkIdType n = static_cast<vtkIdType>(x.size() / 3);
  normals.assign(3 * n, 0.0);
  planar.assign(n, 0);
  vtkSMPTools::For(0,
    n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        // Coordinates relative to the point itself, to keep precision far from the origin.
        const Eigen::Vector3d origin(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
        const uint32_t* ids = nb.Of(i);
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (int m = 0; m < nb.K; ++m)
        {
          mean += Eigen::Vector3d(x[3 * ids[m]], x[3 * ids[m] + 1], x[3 * ids[m] + 2]) - origin;
        }
        mean /= (nb.K + 1); // the point itself contributes 0
        Eigen::Matrix3d cov = mean * mean.transpose();
        for (int m = 0; m < nb.K; ++m)
        {
          const Eigen::Vector3d d =
            Eigen::Vector3d(x[3 * ids[m]], x[3 * ids[m] + 1], x[3 * ids[m] + 2]) - origin - mean;
          cov += d * d.transpose();
        }
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
        const Eigen::Vector3d lambda = solver.eigenvalues(); // ascending
        if (solver.info() != Eigen::Success || !(lambda(2) > 0.0) ||
          !(lambda(1) > 1e-10 * lambda(2)))
        {
          continue; // coincident or collinear neighbours: no tangent plane
        }
        const Eigen::Vector3d v = solver.eigenvectors().col(0).normalized();
        normals[3 * i] = v(0);
        normals[3 * i + 1] = v(1);
        normals[3 * i + 2] = v(2);
        planar[i] = 1;
      }
    });
}

// Signs (+1/-1) making the PCA normals of planar points consistent: passes 4 and 5.
// Returns the component label of every planar point (-1 elsewhere) in `component` and
// the number of components.
vtkIdType OrientByPropagation(const std::vector<double>& x,
  const Neighbourhoods& nb,
  const std::vector<double>& normals,
  const std::vector<char>& planar,
  std::vector<signed char>& sign,
  std::vector<vtkIdType>& component,
  bool reflect)
{
  const vtkIdType n = static_cast<vtkIdType>(planar.size());

  // PASS 4a: the symmetric kNN graph over planar points, as adjacency lists (CSR). The
  // serial count / prefix sum / fill is a small part of the cost.
  std::vector<vtkIdType> offsets(n + 1, 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!planar[i])
    {
      continue;
    }
    const uint32_t* ids = nb.Of(i);
    for (int m = 0; m < nb.K; ++m)
    {
      if (planar[ids[m]] && ids[m] != static_cast<uint32_t>(i))
      {
        ++offsets[i + 1];
        ++offsets[ids[m] + 1];
      }
    }
  }
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  std::vector<uint32_t> adjacent(offsets[n]);
  std::vector<vtkIdType> fill(offsets.begin(), offsets.end() - 1);
  vtkSLIMDisjointSets sets(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!planar[i])
    {
      continue;
    }
    const uint32_t* ids = nb.Of(i);
    for (int m = 0; m < nb.K; ++m)
    {
      const uint32_t j = ids[m];
      if (planar[j] && j != static_cast<uint32_t>(i))
      {
        adjacent[fill[i]++] = j;
        adjacent[fill[j]++] = static_cast<uint32_t>(i);
        sets.Union(i, j);
      }
    }
  }

  // PASS 4b: component labels in order of their smallest point id, and their seeds
  // (largest z, smallest id on ties).
  component.assign(n, -1);
  std::vector<vtkIdType> label(n, -1);
  std::vector<vtkIdType> seeds;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!planar[i])
    {
      continue;
    }
    const vtkIdType root = sets.Find(i);
    if (label[root] < 0)
    {
      label[root] = static_cast<vtkIdType>(seeds.size());
      seeds.push_back(i);
    }
    const vtkIdType c = label[root];
    component[i] = c;
    if (x[3 * i + 2] > x[3 * seeds[c] + 2])
    {
      seeds[c] = i;
    }
  }

  // PASS 5: Prim's algorithm from each seed; a point takes the sign that agrees with the
  // tree neighbour it is reached from. Ties in the heap resolve by ids (deterministic).
  sign.assign(n, 0);
  using Edge = std::tuple<double, uint32_t, uint32_t>; // weight, to, from
  std::priority_queue<Edge, std::vector<Edge>, std::greater<Edge>> heap;
  auto agreement = [&](vtkIdType a, vtkIdType b)
  {
    const double* na = &normals[3 * a];
    const double* nb = &normals[3 * b];
    if (!reflect)
    {
      return Dot(na, nb);
    }
    // Mirror n_a in the plane bisecting the segment a-b: on a circular arc, and across a
    // symmetric crease, the mirror image of a normal is the other normal.
    double e[3] = { x[3 * b] - x[3 * a], x[3 * b + 1] - x[3 * a + 1], x[3 * b + 2] - x[3 * a + 2] };
    const double len2 = Dot(e, e);
    if (!(len2 > 0.0))
    {
      return Dot(na, nb);
    }
    const double k = 2.0 * Dot(na, e) / len2;
    const double r[3] = { na[0] - k * e[0], na[1] - k * e[1], na[2] - k * e[2] };
    return Dot(r, nb);
  };
  auto pushEdges = [&](vtkIdType from)
  {
    for (vtkIdType e = offsets[from]; e < offsets[from + 1]; ++e)
    {
      const uint32_t to = adjacent[e];
      if (!sign[to])
      {
        heap.emplace(1.0 - std::fabs(agreement(from, to)), to, static_cast<uint32_t>(from));
      }
    }
  };
  for (const vtkIdType seed : seeds)
  {
    sign[seed] = normals[3 * seed + 2] >= 0.0 ? 1 : -1;
    pushEdges(seed);
    while (!heap.empty())
    {
      const uint32_t to = std::get<1>(heap.top());
      const uint32_t from = std::get<2>(heap.top());
      heap.pop();
      if (sign[to])
      {
        continue;
      }
      const double d = agreement(from, to);
      sign[to] = static_cast<signed char>(d >= 0.0 ? sign[from] : -sign[from]);
      pushEdges(to);
    }
  }
  return static_cast<vtkIdType>(seeds.size());
}
} // namespace

//------------------------------------------------------------------------------
Result Estimate(const std::vector<double>& x,
  const std::vector<double>* givenUnitArray,
  const std::vector<char>* givenValidArray,
  const Options& options)
{
  Result result;
  const vtkIdType n = static_cast<vtkIdType>(x.size() / 3);
  if (n < 3)
  {
    result.Normals.assign(x.size(), 0.0);
    result.Keep.assign(n, 0);
    return result;
  }
  const bool given = givenUnitArray && givenValidArray;
  static const std::vector<double> none;
  static const std::vector<char> noneValid;
  const std::vector<double>& givenUnit = given ? *givenUnitArray : none;
  const std::vector<char>& givenValid = given ? *givenValidArray : noneValid;

  // PASS 2 and 3: neighbourhoods and tangent planes.
  const int k = static_cast<int>(std::min<vtkIdType>(options.NumberOfNeighbors, n - 1));
  const Neighbourhoods nb = FindNeighbours(x, k);
  std::vector<double> pca;
  std::vector<char> planar;
  EstimatePlaneNormals(x, nb, pca, planar);

  // PASS 4 and 5: consistent signs of the PCA normals.
  std::vector<signed char> sign(n, 1);
  std::vector<vtkIdType> component;
  if (options.ConsistentOrientation)
  {
    result.Components =
      OrientByPropagation(x, nb, pca, planar, sign, component, options.MirroredDot);

    // PASS 6: outward check (closed components) or the given normals' majority vote.
    const vtkIdType nc = result.Components;
    std::vector<double> area(nc, 0.0), normalSum(3 * nc, 0.0), centroid(3 * nc, 0.0);
    std::vector<vtkIdType> agree(nc, 0), disagree(nc, 0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const vtkIdType c = component[i];
      if (c < 0)
      {
        continue;
      }
      const double a = nb.Radius2[i];
      area[c] += a;
      for (int d = 0; d < 3; ++d)
      {
        normalSum[3 * c + d] += a * sign[i] * pca[3 * i + d];
        centroid[3 * c + d] += a * x[3 * i + d];
      }
      if (given && givenValid[i])
      {
        const double d = sign[i] * Dot(&pca[3 * i], &givenUnit[3 * i]);
        agree[c] += d > 0.0 ? 1 : 0;
        disagree[c] += d < 0.0 ? 1 : 0;
      }
    }
    std::vector<double> flux(nc, 0.0);
    for (vtkIdType c = 0; c < nc; ++c)
    {
      for (int d = 0; d < 3; ++d)
      {
        centroid[3 * c + d] = area[c] > 0.0 ? centroid[3 * c + d] / area[c] : 0.0;
      }
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      const vtkIdType c = component[i];
      if (c >= 0)
      {
        const double r[3] = { x[3 * i] - centroid[3 * c],
          x[3 * i + 1] - centroid[3 * c + 1],
          x[3 * i + 2] - centroid[3 * c + 2] };
        flux[c] += nb.Radius2[i] * sign[i] * Dot(r, &pca[3 * i]);
      }
    }
    std::vector<char> flip(nc, 0);
    for (vtkIdType c = 0; c < nc; ++c)
    {
      const double closure =
        area[c] > 0.0 ? std::sqrt(Dot(&normalSum[3 * c], &normalSum[3 * c])) / area[c] : 1.0;
      if (options.OutwardCheck && closure <= options.ClosureTolerance)
      {
        ++result.ClosedComponents;
        flip[c] = flux[c] < 0.0 ? 1 : 0;
        result.ComponentsFlippedOutward += flip[c];
      }
      else if (given)
      {
        flip[c] = disagree[c] > agree[c] ? 1 : 0;
      }
      vtkDebugWithObjectMacro(options.Owner,
        "component " << c << ": closure " << closure << ", flux " << flux[c]
                     << (flip[c] ? ", flipped" : ""));
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (component[i] >= 0 && flip[component[i]])
      {
        sign[i] = static_cast<signed char>(-sign[i]);
      }
    }
  }

  // PASS 7: output normals. A point without a tangent plane takes the oriented normal of
  // its nearest neighbour that has one.
  std::vector<double>& out = result.Normals;
  std::vector<char>& keep = result.Keep;
  out.assign(3 * n, 0.0);
  keep.assign(n, 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    vtkIdType ref = planar[i] ? i : -1;
    for (int m = 0; ref < 0 && m < k; ++m)
    {
      if (planar[nb.Of(i)[m]])
      {
        ref = nb.Of(i)[m];
      }
    }
    double o[3] = { 0.0, 0.0, 0.0 };
    if (ref >= 0)
    {
      for (int d = 0; d < 3; ++d)
      {
        o[d] = sign[ref] * pca[3 * ref + d];
      }
    }
    double* normal = &out[3 * i];
    if (given && givenValid[i])
    {
      const double* g = &givenUnit[3 * i];
      const double s = (options.ConsistentOrientation && Dot(g, o) < 0.0) ? -1.0 : 1.0;
      for (int d = 0; d < 3; ++d)
      {
        normal[d] = s * g[d];
      }
      result.FlippedNormals += s < 0.0 ? 1 : 0;
      keep[i] = 1;
    }
    else if (ref >= 0)
    {
      std::copy(o, o + 3, normal);
      result.FlippedNormals += (!given && sign[ref] < 0) ? 1 : 0;
      keep[i] = 1;
    }
  }
  return result;
}
} // namespace vtkSLIMNormalEstimationPasses
