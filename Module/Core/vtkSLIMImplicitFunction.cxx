// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMImplicitFunction.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkIdList.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSLIMQuadric.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMTreeCut.h"
#include "vtkSMPTools.h"
#include "vtkTimeStamp.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>

vtkStandardNewMacro(vtkSLIMImplicitFunction);
vtkCxxSetObjectMacro(vtkSLIMImplicitFunction, Tree, vtkPolyData);
vtkCxxSetObjectMacro(vtkSLIMImplicitFunction, NodeIds, vtkIdList);

namespace
{
using Index = std::uint32_t;
constexpr std::uint64_t EmptyKey = ~std::uint64_t(0);
constexpr double Infinity = std::numeric_limits<double>::infinity();
// Grid cells per axis, at most: 1600^3 < 2^32, so a cell key and a node index pack into
// one 64-bit sort key.
constexpr int MaxCellsPerAxis = 1600;
// Cells of the nearest-node map: about this many per selected node, within bounds.
constexpr std::int64_t NearestCellsPerNode = 8;
constexpr std::int64_t MinNearestCells = 1 << 15;
constexpr std::int64_t MaxNearestCells = 1 << 21;
constexpr Index NoNode = ~Index(0);
// Spheres per BVH leaf.
constexpr int BVHLeafSize = 4;

/// A selected node: support sphere (the hot data of a query, first), blend radius and
/// polynomial; two cache lines.
struct alignas(64) Node
{
  double C[3]; ///< centre
  double S2;   ///< squared blend radius
  double S;    ///< blend radius
  double A[10];
  double R; ///< support radius
};

inline void Prefetch(const void* p)
{
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
  __builtin_prefetch(static_cast<const char*>(p) + 64);
#else
  (void)p;
#endif
}

/// Interleaved bits of a cell's coordinates (Z order), for a cache-friendly node order.
inline std::uint64_t Morton(const std::int64_t ijk[3])
{
  std::uint64_t key = 0;
  for (int b = 0; b < 21; ++b)
  {
    for (int d = 0; d < 3; ++d)
    {
      key |= ((static_cast<std::uint64_t>(ijk[d]) >> b) & 1ULL) << (3 * b + d);
    }
  }
  return key;
}

/// One occupied cell of a hashed grid: the node indices Entries[Begin, Begin + Count).
struct Slot
{
  std::uint64_t Key;
  Index Begin;
  Index Count;
};

inline std::uint64_t HashKey(std::uint64_t k)
{
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdULL;
  k ^= k >> 33;
  return k;
}

/// A hashed uniform grid over the nodes of one radius class.
struct GridClass
{
  double Origin[3] = { 0, 0, 0 };
  double H = 1.0;
  double InvH = 1.0;
  std::int64_t Dims[3] = { 1, 1, 1 };
  std::uint64_t Mask = 0;
  std::vector<Slot> Slots;
  std::vector<Index> Entries;

  bool CellOf(const double x[3], std::int64_t ijk[3]) const
  {
    for (int d = 0; d < 3; ++d)
    {
      const double f = (x[d] - this->Origin[d]) * this->InvH;
      if (!(f >= 0.0) || f >= static_cast<double>(this->Dims[d]))
      {
        return false;
      }
      ijk[d] = static_cast<std::int64_t>(f);
    }
    return true;
  }

  std::uint64_t Key(const std::int64_t ijk[3]) const
  {
    return static_cast<std::uint64_t>(ijk[0] + this->Dims[0] * (ijk[1] + this->Dims[1] * ijk[2]));
  }

  const Slot* Find(const double x[3]) const
  {
    std::int64_t ijk[3];
    if (this->Slots.empty() || !this->CellOf(x, ijk))
    {
      return nullptr;
    }
    const std::uint64_t key = this->Key(ijk);
    std::uint64_t h = HashKey(key) & this->Mask;
    while (true)
    {
      const Slot& s = this->Slots[h];
      if (s.Key == key)
      {
        return &s;
      }
      if (s.Key == EmptyKey)
      {
        return nullptr;
      }
      h = (h + 1) & this->Mask;
    }
  }
};

/// BVH node: a box; a leaf (Count > 0) holds items [First, First + Count), an inner node
/// has children First and First + 1.
struct BVHNode
{
  double Min[3];
  double Max[3];
  int First;
  int Count;
};

/**
 * For points outside every support: a grid over the support bounds whose cells name the
 * node with the centre nearest to the cell centre (seeded by the centres, then two
 * forward and backward raster passes of vector propagation over the 26 neighbours).
 * Exact nearest-neighbour searches degenerate deep inside a closed surface, where many
 * centres are almost equidistant; this lookup costs one memory access.
 */
struct NearestMap
{
  double Origin[3] = { 0, 0, 0 };
  double H = 1.0;
  double InvH = 1.0;
  std::int64_t Dims[3] = { 0, 0, 0 };
  std::vector<Index> Cells;

  Index Find(const double x[3]) const
  {
    if (this->Cells.empty())
    {
      return NoNode;
    }
    std::int64_t ijk[3];
    for (int d = 0; d < 3; ++d)
    {
      const double f = std::floor((x[d] - this->Origin[d]) * this->InvH);
      // Clamped: points beyond the bounds take the nearest boundary cell (NaN -> 0).
      ijk[d] = f >= 0.0 ? std::min<std::int64_t>(this->Dims[d] - 1, static_cast<std::int64_t>(
                                                                  std::min(f, 1e15)))
                        : 0;
    }
    return this->Cells[ijk[0] + this->Dims[0] * (ijk[1] + this->Dims[1] * ijk[2])];
  }

  void Build(const std::vector<Node>& nodes, const double lo[3], const double hi[3]);
};

/// What a blend accumulates.
enum class Want
{
  Value,
  Blended, ///< value and sum w grad f
  Exact    ///< value, sum w grad f and the grad w terms
};

struct Accumulator
{
  double W = 0.0;
  double FW = 0.0;
  double G[3] = { 0.0, 0.0, 0.0 };
  double DW[3] = { 0.0, 0.0, 0.0 };
  double DFW[3] = { 0.0, 0.0, 0.0 };
};

template <Want want>
inline void AddNode(const Node& p, const double x[3], Accumulator& acc)
{
  const Node& sp = p;
  const double y[3] = { x[0] - sp.C[0], x[1] - sp.C[1], x[2] - sp.C[2] };
  const double d2 = y[0] * y[0] + y[1] * y[1] + y[2] * y[2];
  if (!(d2 < sp.S2))
  {
    return;
  }
  const double d = std::sqrt(d2);
  const double w = vtkSLIMQuadric::BSplineWeight(d, p.S);
  if (!(w > 0.0))
  {
    return;
  }
  const double f = vtkSLIMQuadric::Evaluate(p.A, y);
  acc.W += w;
  acc.FW += w * f;
  if (want != Want::Value)
  {
    double g[3];
    vtkSLIMQuadric::Gradient(p.A, y, g);
    acc.G[0] += w * g[0];
    acc.G[1] += w * g[1];
    acc.G[2] += w * g[2];
  }
  if (want == Want::Exact)
  {
    const double dw = vtkSLIMQuadric::BSplineWeightDerivativeOverD(d, p.S);
    for (int k = 0; k < 3; ++k)
    {
      acc.DW[k] += dw * y[k];
      acc.DFW[k] += dw * f * y[k];
    }
  }
}

/// Ray-box slab test on [tMin, tMax]; a zero direction component needs the origin in slab.
inline bool RayBox(const BVHNode& n, const double o[3], const double inv[3], const bool zero[3],
  double tMin, double tMax)
{
  for (int d = 0; d < 3; ++d)
  {
    if (zero[d])
    {
      if (o[d] < n.Min[d] || o[d] > n.Max[d])
      {
        return false;
      }
      continue;
    }
    double t0 = (n.Min[d] - o[d]) * inv[d];
    double t1 = (n.Max[d] - o[d]) * inv[d];
    if (t0 > t1)
    {
      std::swap(t0, t1);
    }
    tMin = std::max(tMin, t0);
    tMax = std::min(tMax, t1);
    if (tMin > tMax)
    {
      return false;
    }
  }
  return true;
}

/// Sort, in parallel unless already inside a parallel section: the index may be built
/// lazily from a vtkSMPTools thread, under a lock that a stolen nested task could not take.
void SortKeys(std::vector<std::uint64_t>& keys)
{
  if (vtkSMPTools::IsParallelScope())
  {
    std::sort(keys.begin(), keys.end());
  }
  else
  {
    vtkSMPTools::Sort(keys.begin(), keys.end());
  }
}

/// Sorted unique ids, dropping those outside [0, n); returns the number dropped and the
/// first of them.
vtkIdType CleanIds(std::vector<vtkIdType>& ids, vtkIdType n, vtkIdType& firstBad)
{
  vtkIdType bad = 0;
  firstBad = -1;
  std::vector<vtkIdType> kept;
  kept.reserve(ids.size());
  for (vtkIdType id : ids)
  {
    if (id < 0 || id >= n)
    {
      if (bad++ == 0)
      {
        firstBad = id;
      }
      continue;
    }
    kept.push_back(id);
  }
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  ids.swap(kept);
  return bad;
}
} // namespace

//------------------------------------------------------------------------------
struct vtkSLIMImplicitFunction::vtkInternals
{
  std::mutex BuildMutex;
  std::atomic<vtkMTimeType> BuildTime{ 0 };
  vtkTimeStamp BuildStamp;

  // Selected nodes in internal order (grouped by radius class, spatially sorted).
  std::vector<vtkIdType> TreeIds;
  std::vector<Node> Nodes;
  std::vector<GridClass> Classes;
  std::vector<BVHNode> BVH;
  std::vector<Index> BVHItems;
  NearestMap NearestCells;
  double Bounds[6] = { 1, -1, 1, -1, 1, -1 };

  void Clear()
  {
    this->TreeIds.clear();
    this->Nodes.clear();
    this->Classes.clear();
    this->BVH.clear();
    this->BVHItems.clear();
    this->NearestCells = NearestMap();
    for (int i = 0; i < 6; ++i)
    {
      this->Bounds[i] = (i % 2) ? -1.0 : 1.0;
    }
  }

  void Build(const std::vector<vtkIdType>& ids, vtkPolyData* tree, double factor);
  void BuildGrid(GridClass& grid, Index begin, Index end);
  void BuildBVH();
  void SubdivideBVH(int node, int begin, int end);

  template <Want want>
  void Accumulate(const double x[3], Accumulator& acc) const
  {
    for (const GridClass& g : this->Classes)
    {
      const Slot* s = g.Find(x);
      if (!s)
      {
        continue;
      }
      const Index* e = g.Entries.data() + s->Begin;
      // Random queries are bound by memory latency: request every candidate first, so
      // that the loads overlap instead of following one another.
      for (Index k = 0; k < s->Count; ++k)
      {
        Prefetch(&this->Nodes[e[k]]);
      }
      for (Index k = 0; k < s->Count; ++k)
      {
        AddNode<want>(this->Nodes[e[k]], x, acc);
      }
    }
  }

  /// Index of the node for the outside value (see NearestMap), or -1 when there is none.
  long long Nearest(const double x[3]) const
  {
    const Index j = this->NearestCells.Find(x);
    return j == NoNode ? -1 : static_cast<long long>(j);
  }
};

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::vtkInternals::Build(
  const std::vector<vtkIdType>& ids, vtkPolyData* tree, double factor)
{
  this->Clear();
  if (ids.empty())
  {
    return;
  }
  vtkDataArray* radius = tree->GetPointData()->GetArray(vtkSLIMTree::RadiusArrayName());
  vtkDataArray* coeffs = tree->GetPointData()->GetArray(vtkSLIMTree::CoefficientsArrayName());
  const size_t m = ids.size();

  // Radius classes: blend radii within a factor 2 of each other.
  std::vector<double> s(m);
  double sMin = Infinity;
  for (size_t k = 0; k < m; ++k)
  {
    s[k] = factor * radius->GetComponent(ids[k], 0);
    sMin = std::min(sMin, s[k]);
  }
  std::vector<int> cls(m);
  for (size_t k = 0; k < m; ++k)
  {
    cls[k] = std::max(0, std::min(62, static_cast<int>(std::floor(std::log2(s[k] / sMin)))));
  }
  // Order: by class (only non-empty classes get a grid).
  std::vector<size_t> order(m);
  for (size_t k = 0; k < m; ++k)
  {
    order[k] = k;
  }
  std::stable_sort(
    order.begin(), order.end(), [&cls](size_t a, size_t b) { return cls[a] < cls[b]; });

  double lo[3] = { Infinity, Infinity, Infinity };
  double hi[3] = { -Infinity, -Infinity, -Infinity };
  this->TreeIds.resize(m);
  this->Nodes.resize(m);
  for (size_t k = 0; k < m; ++k)
  {
    const size_t src = order[k];
    const vtkIdType id = ids[src];
    this->TreeIds[k] = id;
    double c[3];
    tree->GetPoint(id, c);
    Node& p = this->Nodes[k];
    p.C[0] = c[0];
    p.C[1] = c[1];
    p.C[2] = c[2];
    p.S2 = s[src] * s[src];
    coeffs->GetTuple(id, p.A);
    p.S = s[src];
    p.R = radius->GetComponent(id, 0);
    for (int d = 0; d < 3; ++d)
    {
      lo[d] = std::min(lo[d], c[d] - p.S);
      hi[d] = std::max(hi[d], c[d] + p.S);
    }
  }
  for (int d = 0; d < 3; ++d)
  {
    this->Bounds[2 * d] = lo[d];
    this->Bounds[2 * d + 1] = hi[d];
  }
  // One grid per non-empty class.
  Index begin = 0;
  while (begin < m)
  {
    Index end = begin;
    while (end < m && cls[order[end]] == cls[order[begin]])
    {
      ++end;
    }
    this->Classes.emplace_back();
    this->BuildGrid(this->Classes.back(), begin, end);
    begin = end;
  }
  this->BuildBVH();
  this->NearestCells.Build(this->Nodes, lo, hi);
}

//------------------------------------------------------------------------------
void NearestMap::Build(const std::vector<Node>& nodes, const double lo[3], const double hi[3])
{
  const std::int64_t target = std::min(MaxNearestCells,
    std::max(MinNearestCells, NearestCellsPerNode * static_cast<std::int64_t>(nodes.size())));
  double extent[3], volume = 1.0, longest = 0.0;
  for (int d = 0; d < 3; ++d)
  {
    extent[d] = hi[d] - lo[d];
    volume *= extent[d];
    longest = std::max(longest, extent[d]);
  }
  this->H = std::max(std::cbrt(volume / static_cast<double>(target)), longest / 1024.0);
  this->InvH = 1.0 / this->H;
  std::int64_t total = 1;
  for (int d = 0; d < 3; ++d)
  {
    this->Origin[d] = lo[d];
    this->Dims[d] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(extent[d] * this->InvH)));
    total *= this->Dims[d];
  }
  const std::int64_t nx = this->Dims[0], ny = this->Dims[1], nz = this->Dims[2];
  this->Cells.assign(static_cast<size_t>(total), NoNode);
  std::vector<double> best(static_cast<size_t>(total), Infinity);
  auto centre = [this](std::int64_t i, std::int64_t j, std::int64_t k, double c[3]) {
    c[0] = this->Origin[0] + (i + 0.5) * this->H;
    c[1] = this->Origin[1] + (j + 0.5) * this->H;
    c[2] = this->Origin[2] + (k + 0.5) * this->H;
  };
  auto dist2 = [&nodes](Index n, const double c[3]) {
    const double* p = nodes[n].C;
    return (p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) +
      (p[2] - c[2]) * (p[2] - c[2]);
  };
  // PASS 1: seeds.
  for (Index n = 0; n < nodes.size(); ++n)
  {
    std::int64_t ijk[3];
    for (int d = 0; d < 3; ++d)
    {
      ijk[d] = std::min<std::int64_t>(this->Dims[d] - 1,
        std::max<std::int64_t>(0, static_cast<std::int64_t>((nodes[n].C[d] - this->Origin[d]) * this->InvH)));
    }
    double c[3];
    centre(ijk[0], ijk[1], ijk[2], c);
    const std::int64_t cell = ijk[0] + nx * (ijk[1] + ny * ijk[2]);
    const double d2 = dist2(n, c);
    if (d2 < best[cell])
    {
      best[cell] = d2;
      this->Cells[cell] = n;
    }
  }
  // PASS 2: propagation, one forward and one backward raster pass; each cell takes the
  // seed of an already visited neighbour (13 of the 26 per pass) when that seed is
  // nearer to its own centre. Seed centres are copied per cell for locality.
  std::vector<double> seedC(3 * static_cast<size_t>(total), 0.0);
  for (std::int64_t cell = 0; cell < total; ++cell)
  {
    if (this->Cells[cell] != NoNode)
    {
      std::copy(nodes[this->Cells[cell]].C, nodes[this->Cells[cell]].C + 3, &seedC[3 * cell]);
    }
  }
  int offsets[13][3];
  {
    int k = 0;
    for (int dz = -1; dz <= 0; ++dz)
    {
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          if (dz < 0 || dy < 0 || (dy == 0 && dx < 0))
          {
            offsets[k][0] = dx;
            offsets[k][1] = dy;
            offsets[k][2] = dz;
            ++k;
          }
        }
      }
    }
  }
  for (int dir = 1; dir >= -1; dir -= 2)
  {
    for (std::int64_t kk = 0; kk < nz; ++kk)
    {
      const std::int64_t k = dir > 0 ? kk : nz - 1 - kk;
      for (std::int64_t jj = 0; jj < ny; ++jj)
      {
        const std::int64_t j = dir > 0 ? jj : ny - 1 - jj;
        for (std::int64_t ii = 0; ii < nx; ++ii)
        {
          const std::int64_t i = dir > 0 ? ii : nx - 1 - ii;
          const std::int64_t cell = i + nx * (j + ny * k);
          double c[3];
          centre(i, j, k, c);
          for (const auto& off : offsets)
          {
            const std::int64_t ni = i + dir * off[0], nj = j + dir * off[1], nk = k + dir * off[2];
            if (ni < 0 || nj < 0 || nk < 0 || ni >= nx || nj >= ny || nk >= nz)
            {
              continue;
            }
            const std::int64_t nb = ni + nx * (nj + ny * nk);
            const Index seed = this->Cells[nb];
            if (seed == NoNode || seed == this->Cells[cell])
            {
              continue;
            }
            const double* p = &seedC[3 * nb];
            const double d2 = (p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) +
              (p[2] - c[2]) * (p[2] - c[2]);
            if (d2 < best[cell] || (d2 == best[cell] && seed < this->Cells[cell]))
            {
              best[cell] = d2;
              this->Cells[cell] = seed;
              std::copy(p, p + 3, &seedC[3 * cell]);
            }
          }
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::vtkInternals::BuildGrid(GridClass& g, Index begin, Index end)
{
  // PASS 1: the class's box and cell size (its largest blend radius).
  double lo[3] = { Infinity, Infinity, Infinity };
  double hi[3] = { -Infinity, -Infinity, -Infinity };
  double sMax = 0.0;
  for (Index k = begin; k < end; ++k)
  {
    const double sk = this->Nodes[k].S;
    sMax = std::max(sMax, sk);
    for (int d = 0; d < 3; ++d)
    {
      lo[d] = std::min(lo[d], this->Nodes[k].C[d] - sk);
      hi[d] = std::max(hi[d], this->Nodes[k].C[d] + sk);
    }
  }
  double h = sMax;
  for (int d = 0; d < 3; ++d)
  {
    h = std::max(h, (hi[d] - lo[d]) / (MaxCellsPerAxis - 1));
  }
  g.H = h;
  g.InvH = 1.0 / h;
  for (int d = 0; d < 3; ++d)
  {
    g.Origin[d] = lo[d];
    g.Dims[d] = std::min<std::int64_t>(
      MaxCellsPerAxis, static_cast<std::int64_t>(std::floor((hi[d] - lo[d]) * g.InvH)) + 1);
  }

  // PASS 2: spatial (Z) order of the class's nodes by the cell of the centre, so that the
  // nodes a query meets sit close together in memory.
  {
    std::vector<std::pair<std::uint64_t, Index>> keyed(end - begin);
    for (Index k = begin; k < end; ++k)
    {
      std::int64_t ijk[3];
      for (int d = 0; d < 3; ++d)
      {
        ijk[d] = std::min<std::int64_t>(g.Dims[d] - 1,
          std::max<std::int64_t>(
            0, static_cast<std::int64_t>((this->Nodes[k].C[d] - g.Origin[d]) * g.InvH)));
      }
      keyed[k - begin] = { Morton(ijk), k };
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<Node> nodes(end - begin);
    std::vector<vtkIdType> treeIds(end - begin);
    for (Index k = 0; k < end - begin; ++k)
    {
      nodes[k] = this->Nodes[keyed[k].second];
      treeIds[k] = this->TreeIds[keyed[k].second];
    }
    std::copy(nodes.begin(), nodes.end(), this->Nodes.begin() + begin);
    std::copy(treeIds.begin(), treeIds.end(), this->TreeIds.begin() + begin);
  }

  // PASS 3: (cell, node) pairs for every cell a support sphere meets, as packed keys.
  std::vector<std::uint64_t> pairs;
  pairs.reserve(static_cast<size_t>(end - begin) * 8);
  for (Index k = begin; k < end; ++k)
  {
    const Node& sp = this->Nodes[k];
    const double sk = sp.S;
    std::int64_t a[3], b[3];
    for (int d = 0; d < 3; ++d)
    {
      a[d] = std::max<std::int64_t>(
        0, static_cast<std::int64_t>(std::floor((sp.C[d] - sk - g.Origin[d]) * g.InvH)));
      b[d] = std::min<std::int64_t>(
        g.Dims[d] - 1, static_cast<std::int64_t>(std::floor((sp.C[d] + sk - g.Origin[d]) * g.InvH)));
    }
    std::int64_t ijk[3];
    for (ijk[2] = a[2]; ijk[2] <= b[2]; ++ijk[2])
    {
      for (ijk[1] = a[1]; ijk[1] <= b[1]; ++ijk[1])
      {
        for (ijk[0] = a[0]; ijk[0] <= b[0]; ++ijk[0])
        {
          // Squared distance from the centre to the cell box.
          double dist2 = 0.0;
          for (int d = 0; d < 3; ++d)
          {
            const double c0 = g.Origin[d] + ijk[d] * h;
            const double c1 = c0 + h;
            const double v = sp.C[d] < c0 ? c0 - sp.C[d] : (sp.C[d] > c1 ? sp.C[d] - c1 : 0.0);
            dist2 += v * v;
          }
          if (dist2 < sp.S2)
          {
            pairs.push_back((g.Key(ijk) << 32) | k);
          }
        }
      }
    }
  }
  SortKeys(pairs);

  // PASS 4: CSR entries and the open-addressing table of occupied cells.
  size_t cells = 0;
  for (size_t i = 0; i < pairs.size(); ++i)
  {
    if (i == 0 || (pairs[i] >> 32) != (pairs[i - 1] >> 32))
    {
      ++cells;
    }
  }
  size_t tableSize = 16;
  while (tableSize < 2 * cells)
  {
    tableSize *= 2;
  }
  g.Mask = tableSize - 1;
  g.Slots.assign(tableSize, Slot{ EmptyKey, 0, 0 });
  g.Entries.resize(pairs.size());
  size_t i = 0;
  while (i < pairs.size())
  {
    const std::uint64_t key = pairs[i] >> 32;
    size_t j = i;
    while (j < pairs.size() && (pairs[j] >> 32) == key)
    {
      g.Entries[j] = static_cast<Index>(pairs[j] & 0xffffffffULL);
      ++j;
    }
    std::uint64_t slot = HashKey(key) & g.Mask;
    while (g.Slots[slot].Key != EmptyKey)
    {
      slot = (slot + 1) & g.Mask;
    }
    g.Slots[slot] = Slot{ key, static_cast<Index>(i), static_cast<Index>(j - i) };
    i = j;
  }
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::vtkInternals::BuildBVH()
{
  const int m = static_cast<int>(this->Nodes.size());
  this->BVHItems.resize(m);
  for (int k = 0; k < m; ++k)
  {
    this->BVHItems[k] = static_cast<Index>(k);
  }
  this->BVH.clear();
  this->BVH.reserve(2 * static_cast<size_t>(m / BVHLeafSize + 1));
  this->BVH.emplace_back();
  this->SubdivideBVH(0, 0, m);
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::vtkInternals::SubdivideBVH(int node, int begin, int end)
{
  BVHNode n;
  double cLo[3] = { Infinity, Infinity, Infinity };
  double cHi[3] = { -Infinity, -Infinity, -Infinity };
  for (int d = 0; d < 3; ++d)
  {
    n.Min[d] = Infinity;
    n.Max[d] = -Infinity;
  }
  for (int k = begin; k < end; ++k)
  {
    const Node& sp = this->Nodes[this->BVHItems[k]];
    const double sk = sp.S;
    for (int d = 0; d < 3; ++d)
    {
      n.Min[d] = std::min(n.Min[d], sp.C[d] - sk);
      n.Max[d] = std::max(n.Max[d], sp.C[d] + sk);
      cLo[d] = std::min(cLo[d], sp.C[d]);
      cHi[d] = std::max(cHi[d], sp.C[d]);
    }
  }
  if (end - begin <= BVHLeafSize)
  {
    n.First = begin;
    n.Count = end - begin;
    this->BVH[node] = n;
    return;
  }
  int axis = 0;
  for (int d = 1; d < 3; ++d)
  {
    if (cHi[d] - cLo[d] > cHi[axis] - cLo[axis])
    {
      axis = d;
    }
  }
  const int mid = begin + (end - begin) / 2;
  const std::vector<Node>& spheres = this->Nodes;
  std::nth_element(this->BVHItems.begin() + begin, this->BVHItems.begin() + mid,
    this->BVHItems.begin() + end,
    [&spheres, axis](Index a, Index b) { return spheres[a].C[axis] < spheres[b].C[axis]; });
  const int left = static_cast<int>(this->BVH.size());
  this->BVH.emplace_back();
  this->BVH.emplace_back();
  n.First = left;
  n.Count = 0;
  this->BVH[node] = n;
  this->SubdivideBVH(left, begin, mid);
  this->SubdivideBVH(left + 1, mid, end);
}

//------------------------------------------------------------------------------
vtkSLIMImplicitFunction::vtkSLIMImplicitFunction()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkSLIMImplicitFunction::~vtkSLIMImplicitFunction()
{
  this->SetTree(nullptr);
  this->SetNodeIds(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkSLIMImplicitFunction::GetNodeSelectionAsString()
{
  switch (this->NodeSelection)
  {
    case LEVEL:
      return "Level";
    case ERROR_THRESHOLD:
      return "ErrorThreshold";
    case NODE_IDS:
      return "NodeIds";
    default:
      return "Leaves";
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkSLIMImplicitFunction::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Tree)
  {
    t = std::max(t, this->Tree->GetMTime());
  }
  if (this->NodeIds && this->NodeSelection == NODE_IDS)
  {
    t = std::max(t, this->NodeIds->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::SelectNodes(std::vector<vtkIdType>& ids)
{
  ids.clear();
  if (!this->Tree)
  {
    return;
  }
  const std::string problem = vtkSLIMTree::Check(this->Tree);
  if (!problem.empty())
  {
    vtkErrorMacro("Invalid SLIM tree, no node selected: " << problem);
    return;
  }
  const vtkIdType n = this->Tree->GetNumberOfPoints();
  switch (this->NodeSelection)
  {
    case NODE_IDS:
    {
      if (!this->NodeIds || this->NodeIds->GetNumberOfIds() == 0)
      {
        vtkWarningMacro("NodeSelection is NodeIds but no ids are set: no node selected");
        return;
      }
      ids.assign(this->NodeIds->begin(), this->NodeIds->end());
      vtkIdType firstBad = -1;
      const vtkIdType bad = CleanIds(ids, n, firstBad);
      if (bad > 0)
      {
        vtkErrorMacro(<< bad << " node id(s) outside the tree [0, " << n << ") skipped, first "
                      << firstBad);
      }
      break;
    }
    default: // LEAVES, LEVEL, ERROR_THRESHOLD: the same cuts as the renderer's.
    {
      vtkNew<vtkSLIMTreeCut> cut;
      cut->SetTree(this->Tree);
      cut->SetMode(this->NodeSelection == LEVEL ? vtkSLIMTreeCut::LEVEL
          : this->NodeSelection == ERROR_THRESHOLD ? vtkSLIMTreeCut::ERROR_THRESHOLD
                                                   : vtkSLIMTreeCut::LEAVES);
      cut->SetLevel(std::max(this->Level, 0));
      cut->SetErrorThreshold(this->ErrorThreshold);
      cut->Update();
      ids.assign(cut->GetCut().begin(), cut->GetCut().end());
      std::sort(ids.begin(), ids.end());
      break;
    }
  }
  if (ids.size() >= static_cast<size_t>(std::numeric_limits<Index>::max()))
  {
    vtkErrorMacro(<< ids.size() << " selected nodes: more than this index supports");
    ids.clear();
  }
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::EnsureIndex()
{
  vtkInternals& I = *this->Internals;
  if (this->GetMTime() <= I.BuildTime.load(std::memory_order_acquire))
  {
    return;
  }
  std::lock_guard<std::mutex> lock(I.BuildMutex);
  if (this->GetMTime() <= I.BuildTime.load(std::memory_order_acquire))
  {
    return;
  }
  std::vector<vtkIdType> ids;
  this->SelectNodes(ids);
  I.Build(ids, this->Tree, this->BlendRadiusFactor);
  I.BuildStamp.Modified();
  I.BuildTime.store(I.BuildStamp.GetMTime(), std::memory_order_release);
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::BuildIndex()
{
  this->EnsureIndex();
}

//------------------------------------------------------------------------------
vtkIdType vtkSLIMImplicitFunction::GetNumberOfSelectedNodes()
{
  this->EnsureIndex();
  return static_cast<vtkIdType>(this->Internals->TreeIds.size());
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::GetSelectedNodeIds(vtkIdList* ids)
{
  if (!ids)
  {
    return;
  }
  this->EnsureIndex();
  std::vector<vtkIdType> sorted(this->Internals->TreeIds);
  std::sort(sorted.begin(), sorted.end());
  ids->SetNumberOfIds(static_cast<vtkIdType>(sorted.size()));
  std::copy(sorted.begin(), sorted.end(), ids->begin());
}

//------------------------------------------------------------------------------
bool vtkSLIMImplicitFunction::GetSupportBounds(double bounds[6])
{
  this->EnsureIndex();
  std::copy(this->Internals->Bounds, this->Internals->Bounds + 6, bounds);
  return !this->Internals->Nodes.empty();
}

//------------------------------------------------------------------------------
bool vtkSLIMImplicitFunction::GetTreeOriented()
{
  return this->Tree && vtkSLIMTree::IsOriented(this->Tree);
}

//------------------------------------------------------------------------------
bool vtkSLIMImplicitFunction::Evaluate(
  const double x[3], double& value, double blendedGradient[3], double& weightSum) const
{
  const vtkInternals& I = *this->Internals;
  Accumulator acc;
  I.Accumulate<Want::Blended>(x, acc);
  weightSum = acc.W;
  if (acc.W > 0.0)
  {
    value = acc.FW / acc.W;
    for (int k = 0; k < 3; ++k)
    {
      blendedGradient[k] = acc.G[k] / acc.W;
    }
    return true;
  }
  const long long j = this->OutsideMode == OUTSIDE_NEAREST_NODE ? I.Nearest(x) : -1;
  if (j < 0)
  {
    value = this->OutsideValue;
    blendedGradient[0] = blendedGradient[1] = blendedGradient[2] = 0.0;
    return false;
  }
  const Node& sp = I.Nodes[j];
  const double y[3] = { x[0] - sp.C[0], x[1] - sp.C[1], x[2] - sp.C[2] };
  value = vtkSLIMQuadric::Evaluate(sp.A, y);
  vtkSLIMQuadric::Gradient(sp.A, y, blendedGradient);
  return false;
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::EvaluateWithGradient(
  const double x[3], double& value, double gradient[3]) const
{
  const vtkInternals& I = *this->Internals;
  Accumulator acc;
  I.Accumulate<Want::Exact>(x, acc);
  if (acc.W > 0.0)
  {
    value = acc.FW / acc.W;
    for (int k = 0; k < 3; ++k)
    {
      gradient[k] = (acc.G[k] + acc.DFW[k] - value * acc.DW[k]) / acc.W;
    }
    return;
  }
  double w;
  this->Evaluate(x, value, gradient, w);
}

//------------------------------------------------------------------------------
double vtkSLIMImplicitFunction::EvaluateFunction(double x[3])
{
  this->EnsureIndex();
  const vtkInternals& I = *this->Internals;
  Accumulator acc;
  I.Accumulate<Want::Value>(x, acc);
  if (acc.W > 0.0)
  {
    return acc.FW / acc.W;
  }
  double value, g[3], w;
  this->Evaluate(x, value, g, w);
  return value;
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::EvaluateGradient(double x[3], double g[3])
{
  this->EnsureIndex();
  double value;
  this->EvaluateWithGradient(x, value, g);
}

namespace
{
struct BatchWorker
{
  template <typename InArray, typename OutArray>
  void operator()(InArray* input, OutArray* output, const vtkSLIMImplicitFunction* self) const
  {
    const vtkIdType n = input->GetNumberOfTuples();
    vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      const auto in = vtk::DataArrayTupleRange<3>(input, begin, end);
      auto out = vtk::DataArrayValueRange<1>(output, begin, end);
      auto o = out.begin();
      for (const auto tuple : in)
      {
        const double x[3] = { static_cast<double>(tuple[0]), static_cast<double>(tuple[1]),
          static_cast<double>(tuple[2]) };
        double value, g[3], w;
        self->Evaluate(x, value, g, w);
        *o++ = value;
      }
    });
  }
};
} // namespace

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::EvaluateFunction(vtkDataArray* input, vtkDataArray* output)
{
  if (!input || !output)
  {
    vtkErrorMacro("EvaluateFunction: null input or output array");
    return;
  }
  if (input->GetNumberOfComponents() != 3)
  {
    vtkErrorMacro("EvaluateFunction: the input has " << input->GetNumberOfComponents()
                                                     << " components, expected 3");
    return;
  }
  this->EnsureIndex();
  output->SetNumberOfComponents(1);
  output->SetNumberOfTuples(input->GetNumberOfTuples());
  BatchWorker worker;
  using Dispatcher =
    vtkArrayDispatch::Dispatch2ByValueType<vtkArrayDispatch::Reals, vtkArrayDispatch::Reals>;
  if (!Dispatcher::Execute(input, output, worker, this))
  {
    worker(input, output, this);
  }
}

//------------------------------------------------------------------------------
bool vtkSLIMImplicitFunction::IntersectRay(const double origin[3], const double direction[3],
  double tMin, double tMax, double stepFactor, double tolerance, bool plusToMinusOnly,
  RayWorkspace& ws, RayHit& hit) const
{
  const vtkInternals& I = *this->Internals;
  hit.NumberOfEvaluations = 0;
  if (I.BVH.empty() || !(tMax > tMin) || !(stepFactor > 0.0))
  {
    return false;
  }
  const double* o = origin;
  const double* dir = direction;

  // PASS 1: the supports the ray crosses, clipped to [tMin, tMax], in entry order, each
  // with its node polynomial restricted to the ray.
  ws.Supports.clear();
  ws.Stack.clear();
  double inv[3];
  bool zero[3];
  for (int d = 0; d < 3; ++d)
  {
    zero[d] = std::abs(dir[d]) < 1e-300;
    inv[d] = zero[d] ? 0.0 : 1.0 / dir[d];
  }
  ws.Stack.push_back(0);
  while (!ws.Stack.empty())
  {
    const BVHNode& n = I.BVH[ws.Stack.back()];
    ws.Stack.pop_back();
    if (!RayBox(n, o, inv, zero, tMin, tMax))
    {
      continue;
    }
    if (n.Count == 0)
    {
      ws.Stack.push_back(n.First);
      ws.Stack.push_back(n.First + 1);
      continue;
    }
    for (int k = n.First; k < n.First + n.Count; ++k)
    {
      const Index idx = I.BVHItems[k];
      const Node& sp = I.Nodes[idx];
      const double oc[3] = { o[0] - sp.C[0], o[1] - sp.C[1], o[2] - sp.C[2] };
      const double b = oc[0] * dir[0] + oc[1] * dir[1] + oc[2] * dir[2];
      const double c = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - sp.S2;
      const double disc = b * b - c;
      if (!(disc > 0.0))
      {
        continue;
      }
      const double q = std::sqrt(disc);
      const double t0 = std::max(tMin, -b - q);
      const double t1 = std::min(tMax, -b + q);
      if (t1 > t0)
      {
        RaySupport s;
        s.T0 = t0;
        s.T1 = t1;
        s.Node = idx;
        vtkSLIMQuadric::RayPolynomial(sp.A, oc, dir, s.Q[0], s.Q[1], s.Q[2]);
        ws.Supports.push_back(s);
      }
    }
  }
  if (ws.Supports.empty())
  {
    return false;
  }
  std::sort(ws.Supports.begin(), ws.Supports.end(), [](const RaySupport& a, const RaySupport& b) {
    return a.T0 < b.T0 || (a.T0 == b.T0 && a.Node < b.Node);
  });

  const std::vector<RaySupport>& S = ws.Supports;
  std::vector<unsigned int>& active = ws.Active;
  // F on the ray from the active supports, which include every support that meets the
  // current step. NaN where no support contains the point (cannot happen inside an
  // interval of the union, but keeps a rounding corner from faking a crossing).
  auto eval = [&](double t, double& w, double* grad) -> double {
    ++hit.NumberOfEvaluations;
    const double x[3] = { o[0] + t * dir[0], o[1] + t * dir[1], o[2] + t * dir[2] };
    Accumulator acc;
    if (grad)
    {
      for (unsigned int a : active)
      {
        AddNode<Want::Blended>(I.Nodes[S[a].Node], x, acc);
      }
      for (int k = 0; k < 3; ++k)
      {
        grad[k] = acc.W > 0.0 ? acc.G[k] / acc.W : 0.0;
      }
    }
    else
    {
      for (unsigned int a : active)
      {
        AddNode<Want::Value>(I.Nodes[S[a].Node], x, acc);
      }
    }
    w = acc.W;
    return acc.W > 0.0 ? acc.FW / acc.W : std::numeric_limits<double>::quiet_NaN();
  };
  auto value = [&](double t) {
    double w;
    return eval(t, w, nullptr);
  };
  // Range of the node quadratics over [a, b] (each over its part of it): F, their
  // weighted mean, lies in [lo, hi].
  auto bound = [&](double a, double b, double& lo, double& hi) {
    lo = Infinity;
    hi = -Infinity;
    for (unsigned int k : active)
    {
      const RaySupport& s = S[k];
      const double a1 = std::max(a, s.T0), b1 = std::min(b, s.T1);
      if (!(b1 > a1))
      {
        continue;
      }
      auto q = [&s](double t) { return (s.Q[0] * t + s.Q[1]) * t + s.Q[2]; };
      const double qa = q(a1), qb = q(b1);
      lo = std::min(lo, std::min(qa, qb));
      hi = std::max(hi, std::max(qa, qb));
      if (s.Q[0] != 0.0)
      {
        const double tv = -0.5 * s.Q[1] / s.Q[0];
        if (tv > a1 && tv < b1)
        {
          const double qv = q(tv);
          lo = std::min(lo, qv);
          hi = std::max(hi, qv);
        }
      }
    }
  };
  auto crosses = [plusToMinusOnly](double f0, double f1) {
    return (f0 > 0.0 && f1 <= 0.0) || (!plusToMinusOnly && f0 < 0.0 && f1 >= 0.0);
  };
  // Bracket of the first crossing in [a, b] with known end values, or false. A sign
  // change is narrowed toward its first half; without one, both halves are searched
  // where the bounds allow a hidden pair, down to `depth` levels.
  struct Bracket
  {
    double A, FA, B, FB;
  };
  // (a generic lambda that receives itself: recursion without std::function's allocation)
  auto search = [&](auto& self, double a, double fa, double b, double fb, int depth,
                  Bracket& out) -> bool {
    double lo, hi;
    bound(a, b, lo, hi);
    if (lo > 0.0 || hi < 0.0)
    {
      return false;
    }
    const bool change = crosses(fa, fb);
    if (depth == 0 || b - a <= tolerance)
    {
      out = Bracket{ a, fa, b, fb };
      return change;
    }
    const double m = 0.5 * (a + b);
    const double fm = value(m);
    if (change && crosses(fa, fm))
    {
      if (!self(self, a, fa, m, fm, depth - 1, out))
      {
        out = Bracket{ a, fa, m, fm };
      }
      return true;
    }
    if (self(self, a, fa, m, fm, depth - 1, out))
    {
      return true; // a pair of crossings hidden in the first half
    }
    if (self(self, m, fm, b, fb, depth - 1, out))
    {
      return true;
    }
    if (change)
    {
      out = Bracket{ m, fm, b, fb }; // F(m) has the sign of F(a): the change is in [m, b]
      return true;
    }
    return false;
  };
  constexpr int SplitDepth = 4; // steps are split down to 1/16

  const size_t n = S.size();
  size_t next = 0;
  double segEnd = -Infinity;
  auto admit = [&](double t) {
    while (next < n && S[next].T0 <= t)
    {
      active.push_back(static_cast<unsigned int>(next));
      segEnd = std::max(segEnd, S[next].T1);
      ++next;
    }
  };
  // Drop the supports that end at or before t; return the smallest R of the others.
  auto prune = [&](double t) {
    double rMin = Infinity;
    size_t keep = 0;
    for (size_t k = 0; k < active.size(); ++k)
    {
      const RaySupport& s = S[active[k]];
      if (s.T1 > t)
      {
        active[keep++] = active[k];
        rMin = std::min(rMin, I.Nodes[s.Node].R);
      }
    }
    active.resize(keep);
    return rMin;
  };

  while (next < n)
  {
    // A new interval of the union of supports starts at S[next].T0.
    active.clear();
    segEnd = -Infinity;
    double tPrev = S[next].T0 + 1e-6 * (S[next].T1 - S[next].T0);
    admit(tPrev);
    double rPrev = prune(tPrev);
    double fPrev = 0.0;
    bool known = false; // whether fPrev holds F(tPrev)
    while (tPrev < segEnd)
    {
      const double h = stepFactor * (rPrev < Infinity ? rPrev : (segEnd - tPrev));
      double tNext = tPrev + h;
      bool last = false;
      if (next < n && S[next].T0 < std::min(tNext, segEnd))
      {
        tNext = std::max(S[next].T0, tPrev + 1e-9 * h); // do not step over a new support
      }
      else if (tNext >= segEnd)
      {
        tNext = segEnd - 1e-6 * (segEnd - tPrev); // the last sample of this interval
        last = true;
      }
      if (!(tNext > tPrev))
      {
        break;
      }
      admit(tNext);
      double lo, hi;
      bound(tPrev, tNext, lo, hi);
      if (lo > 0.0 || hi < 0.0)
      {
        // F keeps one sign on the step: nothing to find, nothing to evaluate.
        known = false;
        fPrev = lo > 0.0 ? 1.0 : -1.0;
      }
      else
      {
        if (!known)
        {
          fPrev = value(tPrev);
        }
        const double fNext = value(tNext);
        Bracket br;
        if (search(search, tPrev, fPrev, tNext, fNext, SplitDepth, br))
        {
          // Illinois regula falsi on the bracket; F is continuous there (every point lies
          // inside an open support ball, so the weight sum is positive).
          double a = br.A, fa = br.FA, b = br.B, fb = br.FB;
          double t = b;
          double ft = fb;
          int side = 0;
          for (int iter = 0; iter < 200 && ft != 0.0 && (b - a) > tolerance; ++iter)
          {
            double c = (fa * b - fb * a) / (fa - fb);
            if (!(c > a && c < b))
            {
              c = 0.5 * (a + b);
            }
            const double fc = value(c);
            if (std::isnan(fc))
            {
              break;
            }
            t = c;
            ft = fc;
            if (fc == 0.0)
            {
              break;
            }
            if ((fc > 0.0) == (fb > 0.0))
            {
              b = c;
              fb = fc;
              if (side == -1)
              {
                fa *= 0.5;
              }
              side = -1;
            }
            else
            {
              a = c;
              fa = fc;
              if (side == 1)
              {
                fb *= 0.5;
              }
              side = 1;
            }
          }
          if (ft != 0.0 && (b - a) <= tolerance)
          {
            t = 0.5 * (a + b);
          }
          double w;
          eval(t, w, hit.Gradient);
          hit.T = t;
          hit.WeightSum = w;
          for (int k = 0; k < 3; ++k)
          {
            hit.Position[k] = o[k] + t * dir[k];
          }
          return true;
        }
        fPrev = fNext;
        known = true;
      }
      if (last)
      {
        break;
      }
      tPrev = tNext;
      rPrev = prune(tPrev);
    }
    // Continue with the next interval of the union.
    while (next < n && S[next].T0 < segEnd)
    {
      ++next;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tree: " << this->Tree << "\n";
  os << indent << "NodeSelection: " << this->GetNodeSelectionAsString() << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "ErrorThreshold: " << this->ErrorThreshold << "\n";
  os << indent << "NodeIds: " << this->NodeIds;
  if (this->NodeIds)
  {
    os << " (" << this->NodeIds->GetNumberOfIds() << " ids)";
  }
  os << "\n";
  os << indent << "BlendRadiusFactor: " << this->BlendRadiusFactor << "\n";
  os << indent << "OutsideMode: "
     << (this->OutsideMode == OUTSIDE_CONSTANT ? "Constant" : "NearestNode") << "\n";
  os << indent << "OutsideValue: " << this->OutsideValue << "\n";
  const vtkInternals& I = *this->Internals;
  os << indent << "Index: " << I.TreeIds.size() << " selected nodes, " << I.Classes.size()
     << " radius classes, " << I.BVH.size() << " BVH nodes"
     << (I.BuildTime.load() ? "" : " (not built)") << "\n";
}
