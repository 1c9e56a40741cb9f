// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMSupportIndex
 * @brief   Static spatial index over the blend spheres of a set of SLIM nodes: point
 *          queries, ray queries and the nearest node outside every support.
 *
 * Private to SLIM::Core (not installed, not wrapped): the index behind
 * vtkSLIMImplicitFunction (point queries) and vtkSLIMRayCaster (ray queries).
 *
 * - Point queries: a hashed uniform grid per radius class (the nodes of one class have
 *   blend radii within a factor 2, and the cell size is that class's largest blend
 *   radius), holding in each cell the nodes whose blend sphere meets the cell; nodes are
 *   stored grouped by class and in Z order within it. A query looks up one cell per class
 *   and tests only the nodes listed there.
 * - Ray queries: a bounding-volume hierarchy (median split on the longest axis of the
 *   centres, 4 spheres per leaf) over the same spheres.
 * - Outside every support: a grid over the support bounds (about 8 cells per node, at
 *   most 2^21) whose cells name the node with the centre nearest to the cell centre, so
 *   the lookup is one memory access (an exact nearest search degenerates deep inside a
 *   closed surface, where many centres are almost equidistant).
 *
 * Nothing is allocated per query; the const methods are thread safe once Build() ran.
 * Why an own index rather than nanoflann or vtkStaticPointLocator: see docs/spatial-search.md.
 *
 * @sa vtkSLIMImplicitFunction vtkSLIMRayCaster vtkSLIMBlendAccumulator
 */
#ifndef vtkSLIMSupportIndex_h
#define vtkSLIMSupportIndex_h

#include "vtkSLIMBlendAccumulator.h"
#include "vtkSLIMCoreModule.h" // for VTKSLIMCORE_NO_EXPORT
#include "vtkSetGet.h"         // for VTK_ALWAYS_INLINE
#include "vtkType.h"           // for vtkIdType

#include <algorithm> // for std::min, std::max
#include <cmath>     // for std::floor, std::sqrt, std::abs
#include <cstdint>   // for std::uint32_t, std::uint64_t
#include <utility>   // for std::swap
#include <vector>    // for std::vector

class vtkPolyData;

class VTKSLIMCORE_NO_EXPORT vtkSLIMSupportIndex
{
public:
  /// Internal node index (position in GetNodes()).
  using Index = std::uint32_t;
  static constexpr Index NoNode = ~Index(0);

  vtkSLIMSupportIndex() = default;
  // The sharp nodes point into SharpData: no copies.
  vtkSLIMSupportIndex(const vtkSLIMSupportIndex&) = delete;
  vtkSLIMSupportIndex& operator=(const vtkSLIMSupportIndex&) = delete;

  /**
   * Index the tree nodes `ids` (valid, at most 2^32 - 2 of them) with blend radius
   * factor * Radius; an empty list clears the index.
   */
  void Build(const std::vector<vtkIdType>& ids, vtkPolyData* tree, double factor);
  void Clear();

  /// The indexed nodes in internal order (grouped by radius class, spatially sorted).
  const std::vector<vtkSLIMBlendNode>& GetNodes() const { return this->Nodes; }
  /// Support radius of each internal node.
  double GetRadius(size_t node) const { return this->Radii[node]; }
  /// Support radius of `node`, which must be one of GetNodes() (as ForEachCandidate gives).
  double GetRadius(const vtkSLIMBlendNode& node) const
  {
    return this->Radii[static_cast<size_t>(&node - this->Nodes.data())];
  }
  /// Number of sharp nodes indexed.
  size_t GetNumberOfSharpNodes() const { return this->SharpData.size() / 21; }
  /// Tree id of each internal node.
  const std::vector<vtkIdType>& GetTreeIds() const { return this->TreeIds; }
  /// Box of the union of the blend spheres; (1, -1, ...) when empty.
  const double* GetBounds() const { return this->Bounds; }
  size_t GetNumberOfRadiusClasses() const { return this->Classes.size(); }
  size_t GetNumberOfBVHNodes() const { return this->BVH.size(); }

  /// Add to `acc` every node whose blend sphere contains x (inlined: the hot path of an
  /// evaluation).
  template<vtkSLIMBlendAccumulator::Terms terms>
  void Accumulate(const double x[3], vtkSLIMBlendAccumulator& acc) const;

  /// Call visit(node) for every candidate node of x: a superset of the nodes whose blend
  /// sphere contains x (the visitor tests containment), as Accumulate() sees them.
  template<typename Visit>
  void ForEachCandidate(const double x[3], Visit&& visit) const;

  /**
   * The nodes whose blend sphere meets the box [lo, hi] (a superset of the nodes that
   * hold some point of it), by internal index, ascending, into `out` (cleared first):
   * for callers that evaluate many points of one small box against one list
   * (vtkSLIMPolygonizer's traced blocks). `marks` is scratch storage, all zero between
   * calls (grown here to one byte per node).
   */
  void GatherInBox(const double lo[3],
    const double hi[3],
    std::vector<Index>& out,
    std::vector<unsigned char>& marks) const;

  /// The node for the value outside every support (see the class description), or NoNode
  /// when the index is empty.
  Index FindNearest(const double x[3]) const { return this->NearestCells.Find(x); }

  /**
   * Call visit(node, t0, t1, oc) for every blend sphere that the ray origin + t direction
   * crosses on an interval [t0, t1] of positive length within [tMin, tMax]; oc is
   * origin - centre. Spheres come in no particular order. `stack` is scratch storage.
   */
  template<typename Visit>
  void ForEachSphereOnRay(const double origin[3],
    const double direction[3],
    double tMin,
    double tMax,
    std::vector<int>& stack,
    Visit&& visit) const;

private:
  /// Key of an empty hash slot.
  static constexpr std::uint64_t EmptyKey = ~std::uint64_t(0);

  /// One occupied cell of a hashed grid: the node indices Entries[Begin, Begin + Count).
  struct Slot
  {
    std::uint64_t Key;
    Index Begin;
    Index Count;
  };

  /// Origin, cell size and cells per axis of a uniform grid.
  struct GridGeometry
  {
    double Origin[3] = { 0, 0, 0 };
    double H = 1.0;
    double InvH = 1.0;
    std::int64_t Dims[3] = { 0, 0, 0 };
  };

  /// A hashed uniform grid over the nodes of one radius class.
  struct GridClass : GridGeometry
  {
    std::uint64_t Mask = 0;
    std::vector<Slot> Slots;
    std::vector<Index> Entries;

    bool CellOf(const double x[3], std::int64_t ijk[3]) const;
    std::uint64_t Key(const std::int64_t ijk[3]) const
    {
      return static_cast<std::uint64_t>(ijk[0] + this->Dims[0] * (ijk[1] + this->Dims[1] * ijk[2]));
    }
    const Slot* Find(const double x[3]) const;
  };

  /// BVH node: a box; a leaf (Count > 0) holds items [First, First + Count), an inner
  /// node has children First and First + 1.
  struct BVHNode
  {
    double Min[3];
    double Max[3];
    int First;
    int Count;
  };

  /**
   * For points outside every support: a grid over the support bounds whose cells name
   * the node with the centre nearest to the cell centre (seeded by the centres, then two
   * forward and backward raster passes of vector propagation over the 26 neighbours).
   */
  struct NearestMap : GridGeometry
  {
    std::vector<Index> Cells;

    Index Find(const double x[3]) const;
    void Build(const std::vector<vtkSLIMBlendNode>& nodes, const double lo[3], const double hi[3]);
  };

  static std::uint64_t HashKey(std::uint64_t k)
  {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return k;
  }

  static bool RayBox(const BVHNode& n,
    const double o[3],
    const double inv[3],
    const bool zero[3],
    double tMin,
    double tMax);

  void BuildGrid(GridClass& grid, Index begin, Index end);
  void BuildBVH();
  void SubdivideBVH(int node, int begin, int end);

  std::vector<vtkIdType> TreeIds;
  std::vector<vtkSLIMBlendNode> Nodes;
  std::vector<double> Radii;
  std::vector<double> SharpData; ///< per sharp node: kind, 20 coefficients (Nodes point here)
  std::vector<GridClass> Classes;
  std::vector<BVHNode> BVH;
  std::vector<Index> BVHItems;
  NearestMap NearestCells;
  double Bounds[6] = { 1, -1, 1, -1, 1, -1 };
};

//------------------------------------------------------------------------------
inline bool vtkSLIMSupportIndex::GridClass::CellOf(const double x[3], std::int64_t ijk[3]) const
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

//------------------------------------------------------------------------------
inline const vtkSLIMSupportIndex::Slot* vtkSLIMSupportIndex::GridClass::Find(
  const double x[3]) const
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

//------------------------------------------------------------------------------
inline vtkSLIMSupportIndex::Index vtkSLIMSupportIndex::NearestMap::Find(const double x[3]) const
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
    ijk[d] = f >= 0.0
      ? std::min<std::int64_t>(this->Dims[d] - 1, static_cast<std::int64_t>(std::min(f, 1e15)))
      : 0;
  }
  return this->Cells[ijk[0] + this->Dims[0] * (ijk[1] + this->Dims[1] * ijk[2])];
}

//------------------------------------------------------------------------------
template<typename Visit>
VTK_ALWAYS_INLINE void vtkSLIMSupportIndex::ForEachCandidate(const double x[3], Visit&& visit) const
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
#if defined(__GNUC__) || defined(__clang__)
    for (Index k = 0; k < s->Count; ++k)
    {
      const char* p = reinterpret_cast<const char*>(&this->Nodes[e[k]]);
      __builtin_prefetch(p);
      __builtin_prefetch(p + 64);
    }
#endif
    for (Index k = 0; k < s->Count; ++k)
    {
      visit(this->Nodes[e[k]]);
    }
  }
}

//------------------------------------------------------------------------------
template<vtkSLIMBlendAccumulator::Terms terms>
VTK_ALWAYS_INLINE void vtkSLIMSupportIndex::Accumulate(const double x[3],
  vtkSLIMBlendAccumulator& acc) const
{
  this->ForEachCandidate(x, [&acc, x](const vtkSLIMBlendNode& node) { acc.Add<terms>(node, x); });
}

//------------------------------------------------------------------------------
inline bool vtkSLIMSupportIndex::RayBox(const BVHNode& n,
  const double o[3],
  const double inv[3],
  const bool zero[3],
  double tMin,
  double tMax)
{
  // Slab test on [tMin, tMax]; a zero direction component needs the origin in the slab.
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

//------------------------------------------------------------------------------
template<typename Visit>
inline void vtkSLIMSupportIndex::ForEachSphereOnRay(const double o[3],
  const double dir[3],
  double tMin,
  double tMax,
  std::vector<int>& stack,
  Visit&& visit) const
{
  if (this->BVH.empty())
  {
    return;
  }
  double inv[3];
  bool zero[3];
  for (int d = 0; d < 3; ++d)
  {
    zero[d] = std::abs(dir[d]) < 1e-300;
    inv[d] = zero[d] ? 0.0 : 1.0 / dir[d];
  }
  stack.clear();
  stack.push_back(0);
  while (!stack.empty())
  {
    const BVHNode& n = this->BVH[stack.back()];
    stack.pop_back();
    if (!RayBox(n, o, inv, zero, tMin, tMax))
    {
      continue;
    }
    if (n.Count == 0)
    {
      stack.push_back(n.First);
      stack.push_back(n.First + 1);
      continue;
    }
    for (int k = n.First; k < n.First + n.Count; ++k)
    {
      const Index idx = this->BVHItems[k];
      const vtkSLIMBlendNode& sp = this->Nodes[idx];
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
        visit(idx, t0, t1, oc);
      }
    }
  }
}

#endif
