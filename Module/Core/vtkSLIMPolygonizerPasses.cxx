// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMPolygonizerPasses.h"

#include "vtkSLIMBlendAccumulator.h"
#include "vtkSLIMQuadric.h"
#include "vtkSLIMSupportIndex.h"

#include "vtkMarchingCubesTriangleCases.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace
{
using namespace vtkSLIMPolygonizerPasses;
using Terms = vtkSLIMBlendAccumulator::Terms;

constexpr int BlockPoints = BlockCells + 1;

/// The table's edges as (lower corner, upper corner) along one axis.
constexpr int EdgeCorners[12][2] = { { 0, 1 },
  { 1, 2 },
  { 3, 2 },
  { 0, 3 },
  { 4, 5 },
  { 5, 6 },
  { 7, 6 },
  { 4, 7 },
  { 0, 4 },
  { 1, 5 },
  { 3, 7 },
  { 2, 6 } };

/// Packed block keys (20 bits per block index).
inline std::uint64_t BlockKey(const std::int64_t b[3])
{
  return static_cast<std::uint64_t>(b[0]) | (static_cast<std::uint64_t>(b[1]) << 20) |
    (static_cast<std::uint64_t>(b[2]) << 40);
}

inline void DecodeBlock(std::uint64_t key, std::int64_t b[3])
{
  const std::uint64_t mask = (std::uint64_t(1) << 20) - 1;
  b[0] = static_cast<std::int64_t>(key & mask);
  b[1] = static_cast<std::int64_t>((key >> 20) & mask);
  b[2] = static_cast<std::int64_t>(key >> 40);
}

/// PASS 1: the blocks met by the blend spheres, sorted and unique.
struct BlockLister
{
  const std::vector<vtkSLIMBlendNode>& Nodes;
  const Grid& G;
  vtkSMPThreadLocal<std::vector<std::uint64_t>> Local;

  BlockLister(const std::vector<vtkSLIMBlendNode>& nodes, const Grid& g)
    : Nodes(nodes)
    , G(g)
  {
  }
  void Initialize() {}
  void operator()(vtkIdType begin, vtkIdType end)
  {
    std::vector<std::uint64_t>& out = this->Local.Local();
    const double size = this->G.H * BlockCells;
    for (vtkIdType n = begin; n < end; ++n)
    {
      const vtkSLIMBlendNode& node = this->Nodes[n];
      std::int64_t lo[3], hi[3];
      for (int d = 0; d < 3; ++d)
      {
        this->G.BlockRange(d, node.C[d] - node.S, node.C[d] + node.S, lo[d], hi[d]);
      }
      std::int64_t b[3];
      for (b[2] = lo[2]; b[2] <= hi[2]; ++b[2])
      {
        for (b[1] = lo[1]; b[1] <= hi[1]; ++b[1])
        {
          for (b[0] = lo[0]; b[0] <= hi[0]; ++b[0])
          {
            // Squared distance of the centre to the block's box.
            double d2 = 0.0;
            for (int d = 0; d < 3; ++d)
            {
              const double a = this->G.Origin[d] + b[d] * size;
              const double e = std::max({ a - node.C[d], 0.0, node.C[d] - (a + size) });
              d2 += e * e;
            }
            if (d2 < node.S2)
            {
              out.push_back(BlockKey(b));
            }
          }
        }
      }
    }
  }
  void Reduce() {}
};

/// Marching cubes on one cell whose lower corner is the grid point base, F at its corners
/// s (case table order): its triangles' corners as edge keys, and its crossing edges.
void EmitCell(const vtkMarchingCubesTriangleCases* cases,
  const std::int64_t base[3],
  const double s[8],
  CellsResult& out)
{
  int index = 0;
  for (int c = 0; c < 8; ++c)
  {
    index |= (s[c] >= 0.0) ? (1 << c) : 0;
  }
  if (index == 0 || index == 255)
  {
    return;
  }
  const int* edges = cases[index].edges;
  for (; edges[0] > -1; edges += 3)
  {
    // The table winds its triangles clockwise seen from F > 0: reversed, so that they
    // face the outside (+grad F), as the normals do.
    for (int t = 2; t >= 0; --t)
    {
      const int e = edges[t];
      const int a = EdgeCorners[e][0], c = EdgeCorners[e][1];
      int axis = 0;
      while (CornerOffset[a][axis] == CornerOffset[c][axis])
      {
        ++axis;
      }
      const std::uint64_t key = EdgeKey(base[0] + CornerOffset[a][0],
        base[1] + CornerOffset[a][1],
        base[2] + CornerOffset[a][2],
        axis);
      out.Corners.push_back(key);
      out.Edges.push_back(EdgeVertex{ key, s[a], s[c] });
    }
  }
}

/// One record per crossing edge of a result.
void UniqueEdges(CellsResult& out)
{
  std::sort(out.Edges.begin(),
    out.Edges.end(),
    [](const EdgeVertex& l, const EdgeVertex& r) { return l.Key < r.Key; });
  out.Edges.erase(std::unique(out.Edges.begin(),
                    out.Edges.end(),
                    [](const EdgeVertex& l, const EdgeVertex& r) { return l.Key == r.Key; }),
    out.Edges.end());
  out.Edges.shrink_to_fit();
}

/// The dense route: sample F over each block and run marching cubes on its cells.
struct BlockMarcher
{
  const vtkSLIMSupportIndex& Index;
  const Grid& G;
  const std::vector<std::uint64_t>& Keys;
  std::vector<CellsResult>& Results;
  /// Per thread: F at the block's grid points, and whether the blend is defined there.
  struct Scratch
  {
    std::vector<double> V;
    std::vector<unsigned char> In;
  };
  vtkSMPThreadLocal<Scratch> Samples;
  const vtkMarchingCubesTriangleCases* Cases;

  BlockMarcher(const vtkSLIMSupportIndex& index,
    const Grid& g,
    const std::vector<std::uint64_t>& keys,
    std::vector<CellsResult>& results)
    : Index(index)
    , G(g)
    , Keys(keys)
    , Results(results)
    , Cases(vtkMarchingCubesTriangleCases::GetCases())
  {
  }
  void Initialize() {}
  void operator()(vtkIdType begin, vtkIdType end)
  {
    Scratch& scratch = this->Samples.Local();
    scratch.V.resize(static_cast<size_t>(BlockPoints) * BlockPoints * BlockPoints);
    scratch.In.resize(scratch.V.size());
    for (vtkIdType b = begin; b < end; ++b)
    {
      this->March(b, scratch.V, scratch.In);
    }
  }
  void Reduce() {}

  void March(vtkIdType block, std::vector<double>& v, std::vector<unsigned char>& in)
  {
    std::int64_t bijk[3], base[3], n[3];
    DecodeBlock(this->Keys[block], bijk);
    for (int d = 0; d < 3; ++d)
    {
      base[d] = bijk[d] * BlockCells;
      n[d] = std::min<std::int64_t>(BlockCells, this->G.Cells[d] - base[d]); // cells
    }
    bool negative = false, positive = false;
    for (std::int64_t k = 0; k <= n[2]; ++k)
    {
      for (std::int64_t j = 0; j <= n[1]; ++j)
      {
        for (std::int64_t i = 0; i <= n[0]; ++i)
        {
          const double x[3] = { this->G.Origin[0] + (base[0] + i) * this->G.H,
            this->G.Origin[1] + (base[1] + j) * this->G.H,
            this->G.Origin[2] + (base[2] + k) * this->G.H };
          bool defined;
          const double f = SampleOrExtrapolate(this->Index, x, defined);
          v[i + BlockPoints * (j + BlockPoints * k)] = f;
          in[i + BlockPoints * (j + BlockPoints * k)] = defined ? 1 : 0;
          negative |= f < 0.0;
          positive |= f >= 0.0;
        }
      }
    }
    if (!negative || !positive)
    {
      return;
    }
    CellsResult& out = this->Results[block];
    double s[8];
    for (std::int64_t k = 0; k < n[2]; ++k)
    {
      for (std::int64_t j = 0; j < n[1]; ++j)
      {
        for (std::int64_t i = 0; i < n[0]; ++i)
        {
          bool defined = false;
          for (int c = 0; c < 8; ++c)
          {
            const size_t at = static_cast<size_t>((i + CornerOffset[c][0]) +
              BlockPoints * ((j + CornerOffset[c][1]) + BlockPoints * (k + CornerOffset[c][2])));
            s[c] = v[at];
            defined = defined || in[at];
          }
          // A cell wholly outside the blend spheres has nothing to draw.
          if (defined)
          {
            const std::int64_t cell[3] = { base[0] + i, base[1] + j, base[2] + k };
            EmitCell(this->Cases, cell, s, out);
          }
        }
      }
    }
    UniqueEdges(out);
  }
};

} // namespace

//------------------------------------------------------------------------------
void vtkSLIMPolygonizerPasses::Grid::BlockRange(int d,
  double a,
  double b,
  std::int64_t& lo,
  std::int64_t& hi) const
{
  const double size = this->H * BlockCells;
  lo = static_cast<std::int64_t>(std::floor((a - this->Origin[d]) / size));
  hi = static_cast<std::int64_t>(std::floor((b - this->Origin[d]) / size));
  lo = std::max<std::int64_t>(0, lo);
  hi = std::min<std::int64_t>(this->Blocks[d] - 1, hi);
}

//------------------------------------------------------------------------------
double vtkSLIMPolygonizerPasses::BlockListBound(const vtkSLIMSupportIndex& index, const Grid& grid)
{
  double bound = 0.0;
  for (const vtkSLIMBlendNode& n : index.GetNodes())
  {
    double count = 1.0;
    for (int d = 0; d < 3; ++d)
    {
      std::int64_t lo, hi;
      grid.BlockRange(d, n.C[d] - n.S, n.C[d] + n.S, lo, hi);
      count *= static_cast<double>(std::max<std::int64_t>(0, hi - lo + 1));
    }
    bound += count;
  }
  return bound;
}

namespace
{
thread_local bool SerialPasses = false;
} // namespace

//------------------------------------------------------------------------------
bool vtkSLIMPolygonizerPasses::IsSerial()
{
  return SerialPasses;
}

//------------------------------------------------------------------------------
vtkSLIMPolygonizerPasses::SerialScope::SerialScope(bool serial)
  : Previous(SerialPasses)
{
  SerialPasses = SerialPasses || serial;
}

//------------------------------------------------------------------------------
vtkSLIMPolygonizerPasses::SerialScope::~SerialScope()
{
  SerialPasses = this->Previous;
}

//------------------------------------------------------------------------------
std::vector<std::uint64_t> vtkSLIMPolygonizerPasses::ListBlocks(const vtkSLIMSupportIndex& index,
  const Grid& grid)
{
  const std::vector<vtkSLIMBlendNode>& nodes = index.GetNodes();
  std::vector<std::uint64_t> keys;
  {
    BlockLister list(nodes, grid);
    vtkSLIMPolygonizerPasses::For(0, static_cast<vtkIdType>(nodes.size()), list);
    size_t total = 0;
    for (const auto& v : list.Local)
    {
      total += v.size();
    }
    keys.reserve(total);
    for (const auto& v : list.Local)
    {
      keys.insert(keys.end(), v.begin(), v.end());
    }
  }
  vtkSLIMPolygonizerPasses::Sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());

  return keys;
}

//------------------------------------------------------------------------------
double vtkSLIMPolygonizerPasses::EstimatedBytesPerBlock()
{
  // At most about 3 x BlockCells^2 triangles (corner keys and cells, 56 bytes) and half as many
  // vertices (records, merged copy, points and normals, 80 bytes) per block.
  return 3.0 * BlockCells * BlockCells * (56.0 + 0.5 * 80.0) + sizeof(CellsResult) + 8.0;
}

//------------------------------------------------------------------------------
double vtkSLIMPolygonizerPasses::SampleOrExtrapolate(const vtkSLIMSupportIndex& index,
  const double x[3],
  bool& defined)
{
  vtkSLIMBlendAccumulator acc;
  index.Accumulate<Terms::Value>(x, acc);
  defined = acc.Inside();
  if (defined)
  {
    return acc.Value();
  }
  return NearestNodeValue(index, x);
}

//------------------------------------------------------------------------------
double vtkSLIMPolygonizerPasses::NearestNodeValue(const vtkSLIMSupportIndex& index,
  const double x[3])
{
  const vtkSLIMSupportIndex::Index j = index.FindNearest(x);
  const vtkSLIMBlendNode& node = index.GetNodes()[j];
  const double y[3] = { x[0] - node.C[0], x[1] - node.C[1], x[2] - node.C[2] };
  if (node.Sharp)
  {
    int active = 0;
    return vtkSLIMSharp::Evaluate(
      static_cast<int>(node.Sharp[0]), node.A, node.Sharp + 1, y, active);
  }
  return vtkSLIMQuadric::Evaluate(node.A, y);
}

//------------------------------------------------------------------------------
double vtkSLIMPolygonizerPasses::SampleOrExtrapolate(const vtkSLIMSupportIndex& index,
  const NodeList& list,
  const double x[3],
  bool& defined)
{
  // vtkSLIMBlendAccumulator::Add<Value>, with the weight's scale 1.5 / s from the list.
  double w = 0.0, fw = 0.0;
  list.ForEachContaining(x,
    [&w, &fw, x](const vtkSLIMBlendNode& node, double k)
    {
      const double y[3] = { x[0] - node.C[0], x[1] - node.C[1], x[2] - node.C[2] };
      const double wi = vtkSLIMQuadric::BSplineWeightWithScale(
        std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]), k);
      if (!(wi > 0.0))
      {
        return;
      }
      int active = 0;
      const double f = node.Sharp
        ? vtkSLIMSharp::Evaluate(static_cast<int>(node.Sharp[0]), node.A, node.Sharp + 1, y, active)
        : vtkSLIMQuadric::Evaluate(node.A, y);
      w += wi;
      fw += wi * f;
    });
  defined = w > 0.0;
  if (defined)
  {
    return fw / w;
  }
  return NearestNodeValue(index, x);
}

//------------------------------------------------------------------------------
void vtkSLIMPolygonizerPasses::NodeList::Gather(const vtkSLIMSupportIndex& index,
  const double lo[3],
  const double hi[3],
  std::vector<std::uint32_t>& scratch,
  std::vector<unsigned char>& marks)
{
  index.GatherInBox(lo, hi, scratch, marks);
  const size_t n = scratch.size();
  const std::vector<vtkSLIMBlendNode>& nodes = index.GetNodes();
  this->Data.resize(5 * n);
  this->Nodes.resize(n);
  for (size_t k = 0; k < n; ++k)
  {
    const vtkSLIMBlendNode& node = nodes[scratch[k]];
    this->Nodes[k] = &node;
    this->Data[k] = node.C[0];
    this->Data[n + k] = node.C[1];
    this->Data[2 * n + k] = node.C[2];
    this->Data[3 * n + k] = node.S2;
    this->Data[4 * n + k] = 1.5 / node.S;
  }
}

//------------------------------------------------------------------------------
bool vtkSLIMPolygonizerPasses::MarchBlocks(const vtkSLIMSupportIndex& index,
  const Grid& grid,
  const std::vector<std::uint64_t>& keys,
  const Progress& progress,
  double upTo,
  std::vector<CellsResult>& results,
  Mesh& mesh)
{
  const vtkIdType numBlocks = static_cast<vtkIdType>(keys.size());
  // In batches for progress and abort.
  results.assign(static_cast<size_t>(numBlocks), CellsResult());
  BlockMarcher march(index, grid, keys, results);
  const vtkIdType batch = std::max<vtkIdType>(64, numBlocks / 40);
  for (vtkIdType b = 0; b < numBlocks; b += batch)
  {
    vtkSLIMPolygonizerPasses::For(b, std::min(numBlocks, b + batch), march);
    if (!progress(upTo * static_cast<double>(std::min(numBlocks, b + batch)) /
          static_cast<double>(numBlocks)))
    {
      return false;
    }
  }
  mesh.NumberOfSamples = 0;
  mesh.NumberOfBlocks = numBlocks;
  for (vtkIdType b = 0; b < numBlocks; ++b)
  {
    std::int64_t bijk[3];
    DecodeBlock(keys[b], bijk);
    vtkIdType count = 1;
    for (int d = 0; d < 3; ++d)
    {
      count *= static_cast<vtkIdType>(
        std::min<std::int64_t>(BlockCells, grid.Cells[d] - bijk[d] * BlockCells) + 1);
    }
    mesh.NumberOfSamples += count;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkSLIMPolygonizerPasses::MarchCells(const Grid&,
  const std::vector<CrossedCell>& cells,
  std::vector<CellsResult>& results)
{
  constexpr vtkIdType group = 256;
  const vtkIdType numCells = static_cast<vtkIdType>(cells.size());
  results.assign(static_cast<size_t>((numCells + group - 1) / group), CellsResult());
  const vtkMarchingCubesTriangleCases* cases = vtkMarchingCubesTriangleCases::GetCases();
  vtkSLIMPolygonizerPasses::For(0,
    static_cast<vtkIdType>(results.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType r = begin; r < end; ++r)
      {
        for (vtkIdType c = r * group; c < std::min(numCells, (r + 1) * group); ++c)
        {
          std::int64_t ijk[3];
          UnpackIndex(cells[c].Key, ijk);
          EmitCell(cases, ijk, cells[c].S, results[r]);
        }
        UniqueEdges(results[r]);
      }
    });
}
