// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The traced route of vtkSLIMPolygonizer (vtkSLIMPolygonizerPasses.h, TraceSurface): seeds
// on the nodes' own zero sets, grown through the cells the surface crosses, so that only
// the corners of those cells are sampled.
#include "vtkSLIMPolygonizerPasses.h"

#include "vtkSLIMBlendAccumulator.h"
#include "vtkSLIMQuadric.h"
#include "vtkSLIMSharpFunction.h"
#include "vtkSLIMSupportIndex.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace
{
using namespace vtkSLIMPolygonizerPasses;
using Terms = vtkSLIMBlendAccumulator::Terms;

constexpr int BlockSize = BlockCells * BlockCells * BlockCells;

/// The samples and visited cells of one block of the grid (the points and cells whose
/// index divided by BlockCells is the block's), allocated when the trace first reaches it.
struct TraceBlock
{
  double F[BlockSize];
  /// 0: not sampled; 1: sampled (or requested), outside every blend sphere; 2: inside one.
  unsigned char State[BlockSize];
  std::uint64_t Visited[BlockSize / 64];
  std::uint64_t Key;
  /// Its node list in Tracer::Lists once sampled, else -1.
  std::int64_t List;
};

/// Blocks by packed block index: open addressing, grown at half load.
class BlockTable
{
public:
  TraceBlock* Find(std::uint64_t key) const
  {
    if (this->Keys.empty())
    {
      return nullptr;
    }
    for (std::uint64_t h = Hash(key) & this->Mask;; h = (h + 1) & this->Mask)
    {
      if (this->Keys[h] == key)
      {
        return this->Blocks[this->Slots[h]].get();
      }
      if (this->Keys[h] == Empty)
      {
        return nullptr;
      }
    }
  }

  TraceBlock* Get(std::uint64_t key)
  {
    if (2 * (this->Blocks.size() + 1) > this->Keys.size())
    {
      this->Grow();
    }
    std::uint64_t h = Hash(key) & this->Mask;
    for (; this->Keys[h] != Empty; h = (h + 1) & this->Mask)
    {
      if (this->Keys[h] == key)
      {
        return this->Blocks[this->Slots[h]].get();
      }
    }
    this->Keys[h] = key;
    this->Slots[h] = static_cast<std::uint32_t>(this->Blocks.size());
    this->Blocks.emplace_back(new TraceBlock());
    TraceBlock* b = this->Blocks.back().get();
    std::fill_n(b->State, BlockSize, static_cast<unsigned char>(0));
    std::fill_n(b->Visited, BlockSize / 64, std::uint64_t(0));
    b->Key = key;
    b->List = -1;
    return b;
  }

  size_t Size() const { return this->Blocks.size(); }
  const TraceBlock* At(size_t i) const { return this->Blocks[i].get(); }

private:
  static constexpr std::uint64_t Empty = ~std::uint64_t(0);
  static std::uint64_t Hash(std::uint64_t k)
  {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return k;
  }
  void Grow()
  {
    const size_t size = std::max<size_t>(1024, 2 * this->Keys.size());
    std::vector<std::uint64_t> keys(size, Empty);
    std::vector<std::uint32_t> slots(size, 0);
    const std::uint64_t mask = size - 1;
    for (size_t i = 0; i < this->Keys.size(); ++i)
    {
      if (this->Keys[i] != Empty)
      {
        std::uint64_t h = Hash(this->Keys[i]) & mask;
        while (keys[h] != Empty)
        {
          h = (h + 1) & mask;
        }
        keys[h] = this->Keys[i];
        slots[h] = this->Slots[i];
      }
    }
    this->Keys.swap(keys);
    this->Slots.swap(slots);
    this->Mask = mask;
  }

  std::vector<std::uint64_t> Keys;
  std::vector<std::uint32_t> Slots;
  std::vector<std::unique_ptr<TraceBlock>> Blocks;
  std::uint64_t Mask = 0;
};

/// Block of a point or cell index, and its place in the block.
inline std::uint64_t BlockOf(const std::int64_t ijk[3], int& local)
{
  constexpr std::int64_t m = BlockCells - 1;
  local = static_cast<int>((ijk[0] & m) + BlockCells * ((ijk[1] & m) + BlockCells * (ijk[2] & m)));
  return PackIndex(ijk[0] / BlockCells, ijk[1] / BlockCells, ijk[2] / BlockCells);
}

/// The own zero set of a node near its centre: Newton steps on its function from the
/// centre (local coordinates y); false when they leave the support or do not converge.
bool OwnSurfacePoint(const vtkSLIMBlendNode& node, double radius, double tolerance, double y[3])
{
  y[0] = y[1] = y[2] = 0.0;
  for (int it = 0; it < 8; ++it)
  {
    double g[3];
    const double f = node.Sharp ? vtkSLIMSharp::EvaluateWithGradient(
                                    static_cast<int>(node.Sharp[0]), node.A, node.Sharp + 1, y, g)
                                : vtkSLIMQuadric::Evaluate(node.A, y);
    if (!node.Sharp)
    {
      vtkSLIMQuadric::Gradient(node.A, y, g);
    }
    const double g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
    if (!(g2 > 0.0))
    {
      return false;
    }
    if (std::abs(f) <= tolerance * std::sqrt(g2))
    {
      return y[0] * y[0] + y[1] * y[1] + y[2] * y[2] <= radius * radius;
    }
    for (int d = 0; d < 3; ++d)
    {
      y[d] -= f * g[d] / g2;
    }
  }
  return false;
}

/// The trace: the blocks it touched, the cells still to visit, the cells it found crossed.
class Tracer
{
public:
  Tracer(const vtkSLIMSupportIndex& index, const Grid& grid)
    : Index(index)
    , G(grid)
  {
  }

  /// Marks the cell visited; true when it is in the grid and was not visited before.
  bool Visit(const std::int64_t c[3])
  {
    for (int d = 0; d < 3; ++d)
    {
      if (c[d] < 0 || c[d] >= this->G.Cells[d])
      {
        return false;
      }
    }
    int local;
    TraceBlock* b = this->Table.Get(BlockOf(c, local));
    const std::uint64_t bit = std::uint64_t(1) << (local & 63);
    if (b->Visited[local >> 6] & bit)
    {
      return false;
    }
    b->Visited[local >> 6] |= bit;
    this->Frontier.push_back(PackIndex(c[0], c[1], c[2]));
    return true;
  }

  bool Visited(const std::int64_t c[3]) const
  {
    for (int d = 0; d < 3; ++d)
    {
      if (c[d] < 0 || c[d] >= this->G.Cells[d])
      {
        return false;
      }
    }
    int local;
    const TraceBlock* b = this->Table.Find(BlockOf(c, local));
    return b && (b->Visited[local >> 6] & (std::uint64_t(1) << (local & 63)));
  }

  /// Grows the frontier wave by wave until no crossed cell is left to visit.
  bool Grow(double budget, double& needed, const std::function<bool()>& keepGoing)
  {
    while (!this->Frontier.empty())
    {
      // The corners not sampled yet, evaluated in parallel.
      this->Requests.clear();
      for (std::uint64_t key : this->Frontier)
      {
        std::int64_t c[3];
        UnpackIndex(key, c);
        for (int k = 0; k < 8; ++k)
        {
          const std::int64_t p[3] = {
            c[0] + CornerOffset[k][0], c[1] + CornerOffset[k][1], c[2] + CornerOffset[k][2]
          };
          int local;
          TraceBlock* b = this->Table.Get(BlockOf(p, local));
          if (b->State[local] == 0)
          {
            b->State[local] = 1;
            this->Requests.push_back(Request{ b, local, PackIndex(p[0], p[1], p[2]) });
            if (b->List < 0)
            {
              b->List = static_cast<std::int64_t>(this->Lists.size());
              this->Lists.emplace_back();
              this->NewLists.push_back(b);
            }
          }
        }
      }
      this->Samples += static_cast<vtkIdType>(this->Requests.size());
      // The node lists of the blocks sampled for the first time: the box of the block's
      // cells (its points and the far faces, where its vertices' edges end).
      vtkSLIMPolygonizerPasses::For(0,
        static_cast<vtkIdType>(this->NewLists.size()),
        [this](vtkIdType begin, vtkIdType end)
        {
          std::vector<std::uint32_t> scratch;
          std::vector<unsigned char> marks;
          for (vtkIdType l = begin; l < end; ++l)
          {
            const TraceBlock* b = this->NewLists[l];
            std::int64_t ijk[3];
            UnpackIndex(b->Key, ijk);
            double lo[3], hi[3];
            for (int d = 0; d < 3; ++d)
            {
              const double size = BlockCells * this->G.H;
              lo[d] = this->G.Origin[d] + ijk[d] * size - 1e-6 * this->G.H;
              hi[d] = this->G.Origin[d] + (ijk[d] + 1) * size + 1e-6 * this->G.H;
            }
            this->Lists[b->List].Gather(this->Index, lo, hi, scratch, marks);
          }
        });
      for (const TraceBlock* b : this->NewLists)
      {
        this->ListBytes += this->Lists[b->List].Bytes();
      }
      this->NewLists.clear();
      vtkSLIMPolygonizerPasses::For(0,
        static_cast<vtkIdType>(this->Requests.size()),
        [this](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType r = begin; r < end; ++r)
          {
            const Request& q = this->Requests[r];
            std::int64_t p[3];
            UnpackIndex(q.Point, p);
            const double x[3] = { this->G.Origin[0] + p[0] * this->G.H,
              this->G.Origin[1] + p[1] * this->G.H,
              this->G.Origin[2] + p[2] * this->G.H };
            bool defined;
            q.Block->F[q.Local] =
              SampleOrExtrapolate(this->Index, this->Lists[q.Block->List], x, defined);
            q.Block->State[q.Local] = defined ? 2 : 1;
          }
        });
      // The crossed cells, and their neighbours across faces where the sign changes.
      this->Next.clear();
      this->Next.swap(this->Frontier);
      for (std::uint64_t key : this->Next)
      {
        std::int64_t c[3];
        UnpackIndex(key, c);
        CrossedCell cell;
        cell.Key = key;
        bool defined = false;
        int index = 0;
        for (int k = 0; k < 8; ++k)
        {
          const std::int64_t p[3] = {
            c[0] + CornerOffset[k][0], c[1] + CornerOffset[k][1], c[2] + CornerOffset[k][2]
          };
          int local;
          const TraceBlock* b = this->Table.Find(BlockOf(p, local));
          cell.S[k] = b->F[local];
          defined = defined || b->State[local] == 2;
          index |= cell.S[k] >= 0.0 ? (1 << k) : 0;
        }
        // As the dense route: a cell wholly outside the blend spheres has nothing to draw.
        if (!defined || index == 0 || index == 255)
        {
          continue;
        }
        this->Cells.push_back(cell);
        for (int axis = 0; axis < 3; ++axis)
        {
          for (int side = 0; side < 2; ++side)
          {
            int positive = 0;
            for (int k = 0; k < 8; ++k)
            {
              positive += (CornerOffset[k][axis] == side && (index & (1 << k))) ? 1 : 0;
            }
            if (positive != 0 && positive != 4)
            {
              std::int64_t n[3] = { c[0], c[1], c[2] };
              n[axis] += side == 0 ? -1 : 1;
              this->Visit(n);
            }
          }
        }
      }
      needed = static_cast<double>(this->Table.Size()) * sizeof(TraceBlock) + this->ListBytes +
        static_cast<double>(this->Cells.size()) * (sizeof(CrossedCell) + 3.0 * 2 * 96.0);
      if (needed > budget || !keepGoing())
      {
        return false;
      }
    }
    return true;
  }

  const vtkSLIMSupportIndex& Index;
  const Grid& G;
  BlockTable Table;
  std::vector<std::uint64_t> Frontier;
  std::vector<std::uint64_t> Next;
  struct Request
  {
    TraceBlock* Block;
    int Local;
    std::uint64_t Point;
  };
  std::vector<Request> Requests;
  std::vector<NodeList> Lists;
  std::vector<const TraceBlock*> NewLists;
  double ListBytes = 0.0;
  std::vector<CrossedCell> Cells;
  vtkIdType Samples = 0;
};
} // namespace

//------------------------------------------------------------------------------
bool vtkSLIMPolygonizerPasses::TraceSurface(const vtkSLIMSupportIndex& index,
  const Grid& grid,
  double budget,
  const Progress& progress,
  double upTo,
  std::vector<CrossedCell>& cells,
  Mesh& mesh,
  double& needed,
  BlockNodeLists* lists)
{
  const std::vector<vtkSLIMBlendNode>& nodes = index.GetNodes();
  const vtkIdType numNodes = static_cast<vtkIdType>(nodes.size());
  // Seeds: a point of each node's own zero set inside its support sphere.
  std::vector<double> seeds(3 * nodes.size());
  std::vector<unsigned char> hasSeed(nodes.size(), 0);
  vtkSLIMPolygonizerPasses::For(0,
    numNodes,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType n = begin; n < end; ++n)
      {
        const vtkSLIMBlendNode& node = nodes[n];
        double y[3];
        if (OwnSurfacePoint(node, index.GetRadius(n), 1e-3 * grid.H, y))
        {
          hasSeed[n] = 1;
          for (int d = 0; d < 3; ++d)
          {
            seeds[3 * n + d] = node.C[d] + y[d];
          }
        }
      }
    });
  const auto cellOf = [&grid](const double* x, std::int64_t c[3])
  {
    for (int d = 0; d < 3; ++d)
    {
      // Off the grid (or not finite): -1, which Visit and Visited refuse.
      const double v = std::floor((x[d] - grid.Origin[d]) / grid.H);
      c[d] = v >= 0.0 && v < static_cast<double>(grid.Cells[d]) ? static_cast<std::int64_t>(v) : -1;
    }
  };

  // In batches of nodes (spatially sorted): the seeds of a batch that lie off the cells
  // traced so far are moved onto F = 0 (two steps along the blended gradient) and start
  // the cells to visit; the trace then grows them through the crossed cells.
  Tracer tracer(index, grid);
  std::vector<vtkIdType> batchSeeds;
  const vtkIdType batch = std::max<vtkIdType>(256, numNodes / 16);
  const std::function<bool()> keepGoing = [&]() { return progress(-1.0); };
  for (vtkIdType first = 0; first < numNodes; first += batch)
  {
    batchSeeds.clear();
    for (vtkIdType n = first; n < std::min(numNodes, first + batch); ++n)
    {
      if (!hasSeed[n])
      {
        continue;
      }
      std::int64_t c[3];
      cellOf(&seeds[3 * n], c);
      bool near = tracer.Visited(c);
      for (int axis = 0; axis < 3 && !near; ++axis)
      {
        for (int side = -1; side <= 1 && !near; side += 2)
        {
          std::int64_t m[3] = { c[0], c[1], c[2] };
          m[axis] += side;
          near = tracer.Visited(m);
        }
      }
      if (!near)
      {
        batchSeeds.push_back(n);
      }
    }
    vtkSLIMPolygonizerPasses::For(0,
      static_cast<vtkIdType>(batchSeeds.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType s = begin; s < end; ++s)
        {
          double* x = &seeds[3 * batchSeeds[s]];
          for (int it = 0; it < 2; ++it)
          {
            vtkSLIMBlendAccumulator acc;
            index.Accumulate<Terms::Blended>(x, acc);
            if (!acc.Inside())
            {
              break;
            }
            double g[3];
            acc.BlendedGradient(g);
            const double g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
            const double f = acc.Value();
            if (!(g2 > 0.0) || !(std::abs(f) < grid.H * std::sqrt(g2)))
            {
              break;
            }
            for (int d = 0; d < 3; ++d)
            {
              x[d] -= f * g[d] / g2;
            }
          }
        }
      });
    for (vtkIdType n : batchSeeds)
    {
      std::int64_t c[3];
      cellOf(&seeds[3 * n], c);
      tracer.Visit(c);
    }
    if (!tracer.Grow(budget, needed, keepGoing))
    {
      return false;
    }
    const double done = static_cast<double>(std::min(numNodes, first + batch)) / numNodes;
    if (!progress(upTo * done))
    {
      return false;
    }
  }
  cells.swap(tracer.Cells);
  vtkSLIMPolygonizerPasses::Sort(cells.begin(),
    cells.end(),
    [](const CrossedCell& l, const CrossedCell& r) { return l.Key < r.Key; });
  if (lists)
  {
    // By block key, for the vertices.
    std::vector<std::pair<std::uint64_t, std::int64_t>> order;
    order.reserve(tracer.Lists.size());
    for (size_t t = 0; t < tracer.Table.Size(); ++t)
    {
      const TraceBlock* b = tracer.Table.At(t);
      if (b->List >= 0)
      {
        order.emplace_back(b->Key, b->List);
      }
    }
    std::sort(order.begin(), order.end());
    lists->Keys.resize(order.size());
    lists->Lists.resize(order.size());
    for (size_t k = 0; k < order.size(); ++k)
    {
      lists->Keys[k] = order[k].first;
      lists->Lists[k] = std::move(tracer.Lists[order[k].second]);
    }
  }
  mesh.NumberOfSamples = tracer.Samples;
  mesh.NumberOfBlocks = static_cast<vtkIdType>(tracer.Table.Size());
  return true;
}
