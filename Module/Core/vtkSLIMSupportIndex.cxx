// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMSupportIndex.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSLIMTree.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace
{
using Node = vtkSLIMBlendNode;
constexpr double Infinity = std::numeric_limits<double>::infinity();
// Grid cells per axis, at most: 1600^3 < 2^32, so a cell key and a node index pack into
// one 64-bit sort key.
constexpr int MaxCellsPerAxis = 1600;
// Cells of the nearest-node map: about this many per selected node, within bounds.
constexpr std::int64_t NearestCellsPerNode = 8;
constexpr std::int64_t MinNearestCells = 1 << 15;
constexpr std::int64_t MaxNearestCells = 1 << 21;
// Spheres per BVH leaf.
constexpr int BVHLeafSize = 4;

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
} // namespace

//------------------------------------------------------------------------------
void vtkSLIMSupportIndex::Clear()
{
  this->TreeIds.clear();
  this->Nodes.clear();
  this->Radii.clear();
  this->SharpData.clear();
  this->Classes.clear();
  this->BVH.clear();
  this->BVHItems.clear();
  this->NearestCells = NearestMap();
  for (int i = 0; i < 6; ++i)
  {
    this->Bounds[i] = (i % 2) ? -1.0 : 1.0;
  }
}

//------------------------------------------------------------------------------
void vtkSLIMSupportIndex::Build(const std::vector<vtkIdType>& ids, vtkPolyData* tree, double factor)
{
  this->Clear();
  if (ids.empty())
  {
    return;
  }
  vtkDataArray* radius = tree->GetPointData()->GetArray(vtkSLIMTree::RadiusArrayName());
  vtkDataArray* coeffs = tree->GetPointData()->GetArray(vtkSLIMTree::CoefficientsArrayName());
  vtkDataArray* kinds = tree->GetPointData()->GetArray(vtkSLIMTree::SharpKindArrayName());
  vtkDataArray* extras = vtkSLIMTree::GetSharpCoefficients(tree);
  const std::vector<vtkIdType> sharpRows = vtkSLIMTree::GetSharpRows(tree);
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
  this->Radii.resize(m);
  std::vector<size_t> sharpNodes;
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
    this->Radii[k] = radius->GetComponent(id, 0);
    p.Sharp = nullptr;
    if (!sharpRows.empty() && sharpRows[id] >= 0)
    {
      sharpNodes.push_back(k);
      this->SharpData.push_back(kinds->GetComponent(id, 0));
      for (int c = 0; c < vtkSLIMSharp::NumberOfExtraCoefficients; ++c)
      {
        this->SharpData.push_back(extras->GetComponent(sharpRows[id], c));
      }
    }
    for (int d = 0; d < 3; ++d)
    {
      lo[d] = std::min(lo[d], c[d] - p.S);
      hi[d] = std::max(hi[d], c[d] + p.S);
    }
  }
  // The vector is complete: point the sharp nodes at their data.
  for (size_t j = 0; j < sharpNodes.size(); ++j)
  {
    this->Nodes[sharpNodes[j]].Sharp = this->SharpData.data() + 21 * j;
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
void vtkSLIMSupportIndex::GatherInBox(const double lo[3],
  const double hi[3],
  std::vector<Index>& out,
  std::vector<unsigned char>& marks) const
{
  out.clear();
  marks.resize(this->Nodes.size(), 0);
  for (const GridClass& g : this->Classes)
  {
    // The class's cells that meet the box; each lists the nodes whose sphere meets it.
    std::int64_t a[3], b[3];
    bool empty = g.Slots.empty();
    for (int d = 0; d < 3 && !empty; ++d)
    {
      const double fa = std::floor((lo[d] - g.Origin[d]) * g.InvH);
      const double fb = std::floor((hi[d] - g.Origin[d]) * g.InvH);
      const double last = static_cast<double>(g.Dims[d] - 1);
      empty = !(fb >= 0.0) || !(fa <= last);
      a[d] = static_cast<std::int64_t>(std::max(0.0, std::min(fa, last)));
      b[d] = static_cast<std::int64_t>(std::max(0.0, std::min(fb, last)));
    }
    if (empty)
    {
      continue;
    }
    std::int64_t ijk[3];
    for (ijk[2] = a[2]; ijk[2] <= b[2]; ++ijk[2])
    {
      for (ijk[1] = a[1]; ijk[1] <= b[1]; ++ijk[1])
      {
        for (ijk[0] = a[0]; ijk[0] <= b[0]; ++ijk[0])
        {
          const std::uint64_t key = g.Key(ijk);
          for (std::uint64_t h = HashKey(key) & g.Mask;; h = (h + 1) & g.Mask)
          {
            const Slot& s = g.Slots[h];
            if (s.Key == key)
            {
              // Each node once (a sphere meets several cells).
              for (Index e = s.Begin; e < s.Begin + s.Count; ++e)
              {
                const Index k = g.Entries[e];
                if (!marks[k])
                {
                  marks[k] = 1;
                  out.push_back(k);
                }
              }
              break;
            }
            if (s.Key == EmptyKey)
            {
              break;
            }
          }
        }
      }
    }
  }
  for (Index k : out)
  {
    marks[k] = 0;
  }
  // Only the spheres that meet the box itself (with a relative margin for rounding).
  out.erase(std::remove_if(out.begin(),
              out.end(),
              [this, lo, hi](Index k)
              {
                const Node& n = this->Nodes[k];
                double d2 = 0.0;
                for (int d = 0; d < 3; ++d)
                {
                  const double e = std::max({ lo[d] - n.C[d], 0.0, n.C[d] - hi[d] });
                  d2 += e * e;
                }
                return !(d2 <= n.S2 * (1.0 + 1e-9));
              }),
    out.end());
  std::sort(out.begin(), out.end());
}

//------------------------------------------------------------------------------
void vtkSLIMSupportIndex::NearestMap::Build(const std::vector<Node>& nodes,
  const double lo[3],
  const double hi[3])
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
    this->Dims[d] =
      std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(extent[d] * this->InvH)));
    total *= this->Dims[d];
  }
  const std::int64_t nx = this->Dims[0], ny = this->Dims[1], nz = this->Dims[2];
  this->Cells.assign(static_cast<size_t>(total), NoNode);
  std::vector<double> best(static_cast<size_t>(total), Infinity);
  auto centre = [this](std::int64_t i, std::int64_t j, std::int64_t k, double c[3])
  {
    c[0] = this->Origin[0] + (i + 0.5) * this->H;
    c[1] = this->Origin[1] + (j + 0.5) * this->H;
    c[2] = this->Origin[2] + (k + 0.5) * this->H;
  };
  auto dist2 = [&nodes](Index n, const double c[3])
  {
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
        std::max<std::int64_t>(
          0, static_cast<std::int64_t>((nodes[n].C[d] - this->Origin[d]) * this->InvH)));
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
void vtkSLIMSupportIndex::BuildGrid(GridClass& g, Index begin, Index end)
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
      b[d] = std::min<std::int64_t>(g.Dims[d] - 1,
        static_cast<std::int64_t>(std::floor((sp.C[d] + sk - g.Origin[d]) * g.InvH)));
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
void vtkSLIMSupportIndex::BuildBVH()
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
void vtkSLIMSupportIndex::SubdivideBVH(int node, int begin, int end)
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
  std::nth_element(this->BVHItems.begin() + begin,
    this->BVHItems.begin() + mid,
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
