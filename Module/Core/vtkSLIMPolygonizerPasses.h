// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to SLIM::Core (not installed, not wrapped): the passes of vtkSLIMPolygonizer
// (see its class description) on the implicit function's support index: the block list
// and the dense route's marching cubes per block (vtkSLIMPolygonizerPasses.cxx), the
// traced route (vtkSLIMPolygonizerTrace.cxx), and the sparse edge-vertex table with the
// vertices, their normals and the proximity gate (vtkSLIMPolygonizerVertices.cxx). The
// filter keeps the checks, the memory estimate and the assembly of the output.
#ifndef vtkSLIMPolygonizerPasses_h
#define vtkSLIMPolygonizerPasses_h

#include "vtkSMPTools.h" // for vtkSMPTools::For, vtkSMPTools::Sort
#include "vtkType.h"     // for vtkIdType

#include <algorithm>  // for std::sort, std::max
#include <cstdint>    // for std::int64_t, std::uint64_t
#include <functional> // for std::function
#include <vector>     // for std::vector

class vtkSLIMSupportIndex;
struct vtkSLIMBlendNode;

namespace vtkSLIMPolygonizerPasses
{
/// Whether the passes called from this thread run on it alone (see SerialScope).
bool IsSerial();

/**
 * While alive, with `serial` true, the passes called from this thread run on it alone
 * (For() in one chunk, Sort() by std::sort). For a lazy build from inside a vtkSMPTools
 * loop (vtkSLIMImplicitFunction's OUTSIDE_CLASSIFIED under vtkSampleFunction): the
 * build holds a lock, and a thread waiting on nested tasks could steal an outer task
 * that waits for that lock.
 */
class SerialScope
{
public:
  explicit SerialScope(bool serial);
  ~SerialScope();
  SerialScope(const SerialScope&) = delete;
  SerialScope& operator=(const SerialScope&) = delete;

private:
  bool Previous;
};

/// vtkSMPTools::For, in one chunk on this thread inside a SerialScope.
template<typename Functor>
void For(vtkIdType first, vtkIdType last, Functor&& f)
{
  vtkSMPTools::For(first, last, IsSerial() ? std::max<vtkIdType>(1, last - first) : 0, f);
}

/// vtkSMPTools::Sort, or std::sort inside a SerialScope.
template<typename Iterator, typename... Compare>
void Sort(Iterator begin, Iterator end, Compare... comp)
{
  if (IsSerial())
  {
    std::sort(begin, end, comp...);
  }
  else
  {
    vtkSMPTools::Sort(begin, end, comp...);
  }
}

/// Cells along a block's edge; a block samples (BlockCells + 1)^3 grid points.
constexpr int BlockCells = 8;
/// Cells along an axis: grid points must fit in 20 bits (an edge key packs three).
constexpr std::int64_t MaxAxisCells = (std::int64_t(1) << 20) - 2;

/// Hexahedron corner offsets in the order of vtkMarchingCubes' case table.
constexpr int CornerOffset[8][3] = { { 0, 0, 0 },
  { 1, 0, 0 },
  { 1, 1, 0 },
  { 0, 1, 0 },
  { 0, 0, 1 },
  { 1, 0, 1 },
  { 1, 1, 1 },
  { 0, 1, 1 } };

/** The sampled grid: origin, voxel size, cells and blocks per axis. */
struct Grid
{
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double H = 1.0;
  std::int64_t Cells[3] = { 1, 1, 1 };
  std::int64_t Blocks[3] = { 1, 1, 1 };

  /// Block index range [lo, hi] along d covering [a, b], clamped to the grid.
  void BlockRange(int d, double a, double b, std::int64_t& lo, std::int64_t& hi) const;
};

/** What the passes give: vertices (with their gate flag) and triangle corners. */
struct Mesh
{
  std::vector<float> Points;       ///< xyz per vertex
  std::vector<float> Normals;      ///< unit blended gradient per vertex
  std::vector<unsigned char> Keep; ///< 1 where the vertex is drawn (blend defined, gate)
  std::vector<vtkIdType> Corners;  ///< three vertex ids per triangle, facing +grad F
  vtkIdType NumberOfSamples = 0;   ///< grid points evaluated
  vtkIdType NumberOfBlocks = 0;    ///< blocks sampled (listed, or touched by the trace)
};

/** A crossing grid edge: its key (lower point and axis) and F at its lower and upper end. */
struct EdgeVertex
{
  std::uint64_t Key;
  double F0;
  double F1;
};

/** What a group of cells gives: triangle corners as edge keys, and its crossing edges. */
struct CellsResult
{
  std::vector<std::uint64_t> Corners;
  std::vector<EdgeVertex> Edges;
};

/** A grid cell the surface crosses (found by the trace): packed (i, j, k), F at its corners. */
struct CrossedCell
{
  std::uint64_t Key;
  double S[8]; ///< in the corner order of vtkMarchingCubes' case table
};

/// Packed cell or point index (20 bits per axis).
inline std::uint64_t PackIndex(std::int64_t i, std::int64_t j, std::int64_t k)
{
  return static_cast<std::uint64_t>(i) | (static_cast<std::uint64_t>(j) << 20) |
    (static_cast<std::uint64_t>(k) << 40);
}
inline void UnpackIndex(std::uint64_t key, std::int64_t ijk[3])
{
  const std::uint64_t mask = (std::uint64_t(1) << 20) - 1;
  ijk[0] = static_cast<std::int64_t>(key & mask);
  ijk[1] = static_cast<std::int64_t>((key >> 20) & mask);
  ijk[2] = static_cast<std::int64_t>(key >> 40);
}

/// A global grid edge: lower point (i, j, k) and axis, packed in 62 bits.
inline std::uint64_t EdgeKey(std::int64_t i, std::int64_t j, std::int64_t k, int axis)
{
  return ((((static_cast<std::uint64_t>(k) << 20) | static_cast<std::uint64_t>(j)) << 20 |
            static_cast<std::uint64_t>(i))
           << 2) |
    static_cast<std::uint64_t>(axis);
}

inline void DecodeEdgeKey(std::uint64_t key, std::int64_t ijk[3], int& axis)
{
  axis = static_cast<int>(key & 3u);
  key >>= 2;
  const std::uint64_t mask = (std::uint64_t(1) << 20) - 1;
  ijk[0] = static_cast<std::int64_t>(key & mask);
  ijk[1] = static_cast<std::int64_t>((key >> 20) & mask);
  ijk[2] = static_cast<std::int64_t>(key >> 40);
}

/**
 * The nodes whose blend sphere meets a box of the grid (vtkSLIMSupportIndex::GatherInBox),
 * with their centres and squared blend radii stored per coordinate. A point of the box
 * finds the nodes that hold it by a branch-free scan of this short, contiguous list
 * (about the nodes of one index cell, without the hash look-ups and the scattered loads of
 * an index query): the traced route's samples and vertices, whose points crowd the blocks
 * that the surface crosses.
 */
class NodeList
{
public:
  /// The nodes whose sphere meets [lo, hi]; `scratch` and `marks` are reused storage
  /// (vtkSLIMSupportIndex::GatherInBox).
  void Gather(const vtkSLIMSupportIndex& index,
    const double lo[3],
    const double hi[3],
    std::vector<std::uint32_t>& scratch,
    std::vector<unsigned char>& marks);

  size_t Size() const { return this->Nodes.size(); }
  double Bytes() const
  {
    return static_cast<double>(this->Nodes.size()) * (5 * sizeof(double) + sizeof(void*));
  }

  /// visit(node, k) for every listed node whose blend sphere holds x (the test of
  /// vtkSLIMBlendAccumulator::Add, so the same nodes as an index query at x in the box),
  /// k = 1.5 / its blend radius (as vtkSLIMQuadric::BSplineWeight scales the distance).
  template<typename Visit>
  void ForEachContaining(const double x[3], Visit&& visit) const
  {
    const size_t n = this->Nodes.size();
    const double* cx = this->Data.data();
    const double* cy = cx + n;
    const double* cz = cy + n;
    const double* s2 = cz + n;
    const double* k = s2 + n;
    for (size_t k0 = 0; k0 < n; k0 += 64)
    {
      // A mask of the chunk's hits first (no branch, no dependence between entries).
      const size_t count = std::min<size_t>(64, n - k0);
      std::uint64_t mask = 0;
      for (size_t i = 0; i < count; ++i)
      {
        const double y0 = x[0] - cx[k0 + i];
        const double y1 = x[1] - cy[k0 + i];
        const double y2 = x[2] - cz[k0 + i];
        mask |= static_cast<std::uint64_t>(y0 * y0 + y1 * y1 + y2 * y2 < s2[k0 + i]) << i;
      }
      while (mask)
      {
        const size_t i = k0 + LowestBit(mask);
        mask &= mask - 1;
        visit(*this->Nodes[i], k[i]);
      }
    }
  }

private:
  static int LowestBit(std::uint64_t mask)
  {
#if defined(__GNUC__) || defined(__clang__)
    return __builtin_ctzll(mask);
#else
    int i = 0;
    for (; !(mask & 1); mask >>= 1)
    {
      ++i;
    }
    return i;
#endif
  }

  /// centre x, y, z, squared blend radius and 1.5 / blend radius, Size() of each
  std::vector<double> Data;
  std::vector<const vtkSLIMBlendNode*> Nodes;
};

/** The node lists of the blocks a trace sampled, by block key (sorted). */
struct BlockNodeLists
{
  std::vector<std::uint64_t> Keys;
  std::vector<NodeList> Lists;

  /// The list of the block `key`, or nullptr.
  const NodeList* Find(std::uint64_t key) const
  {
    const auto it = std::lower_bound(this->Keys.begin(), this->Keys.end(), key);
    return it != this->Keys.end() && *it == key ? &this->Lists[it - this->Keys.begin()] : nullptr;
  }
};

/**
 * F at x; outside every blend sphere (`defined` false), the polynomial of the nearest
 * node (as vtkSLIMImplicitFunction's OUTSIDE_NEAREST_NODE), so that cells reaching out of
 * the supports still get the sign of the surface near them.
 */
double SampleOrExtrapolate(const vtkSLIMSupportIndex& index, const double x[3], bool& defined);
/// The polynomial of the node nearest to x (the value outside every blend sphere).
double NearestNodeValue(const vtkSLIMSupportIndex& index, const double x[3]);
/// The same, the nodes holding x taken from `list` (x in its box).
double SampleOrExtrapolate(const vtkSLIMSupportIndex& index,
  const NodeList& list,
  const double x[3],
  bool& defined);

/** Upper bound of the block list: the blocks each blend sphere's box covers, summed. */
double BlockListBound(const vtkSLIMSupportIndex& index, const Grid& grid);

/** The blocks met by some blend sphere, sorted and unique (packed keys). */
std::vector<std::uint64_t> ListBlocks(const vtkSLIMSupportIndex& index, const Grid& grid);

/** The memory estimate of the mesh per listed block, in bytes. */
double EstimatedBytesPerBlock();

/// `progress(fraction)`, called between batches from the calling thread, returns false
/// to abort.
using Progress = std::function<bool(double)>;

/**
 * Dense route (no gate): sampling and marching cubes of every listed block, one result
 * per block. Progress goes from 0 to `upTo`.
 */
bool MarchBlocks(const vtkSLIMSupportIndex& index,
  const Grid& grid,
  const std::vector<std::uint64_t>& blocks,
  const Progress& progress,
  double upTo,
  std::vector<CellsResult>& results,
  Mesh& mesh);

/**
 * Traced route (vtkSLIMPolygonizerTrace.cxx): seeds on the nodes' own zero sets, grown
 * through the cells the surface crosses; only their corners are sampled. The crossed
 * cells come sorted by key. False on abort, or when the memory used passes `budget`
 * bytes (then `needed` holds the bytes reached). Each sampled block's samples scan the
 * block's NodeList, returned in `lists` when given (for BuildMesh).
 */
bool TraceSurface(const vtkSLIMSupportIndex& index,
  const Grid& grid,
  double budget,
  const Progress& progress,
  double upTo,
  std::vector<CrossedCell>& cells,
  Mesh& mesh,
  double& needed,
  BlockNodeLists* lists = nullptr);

/** Marching cubes on traced cells, in groups of cells (threaded). */
void MarchCells(const Grid& grid,
  const std::vector<CrossedCell>& cells,
  std::vector<CellsResult>& results);

/**
 * The sparse edge-vertex table of the results (every crossing edge once, sorted by
 * key), then the vertices, normals and the gate. Progress from `from` to 1. With
 * `lists` (a trace's), a vertex takes its nodes from the list of its edge's block.
 */
bool BuildMesh(const vtkSLIMSupportIndex& index,
  const Grid& grid,
  std::vector<CellsResult>& results,
  bool gate,
  double proximityFactor,
  bool oriented,
  const Progress& progress,
  double from,
  Mesh& mesh,
  const BlockNodeLists* lists = nullptr);
} // namespace vtkSLIMPolygonizerPasses

#endif
// VTK-HeaderTest-Exclude: vtkSLIMPolygonizerPasses.h
