// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to SLIM::Core (not installed, not wrapped): the passes of vtkSLIMPolygonizer
// (see its class description) on the implicit function's support index: the block list,
// then sampling and marching cubes per block, the sparse edge-vertex table, and the
// vertices with their normals and the proximity gate. The filter keeps the checks, the
// memory estimate and the assembly of the output.
#ifndef vtkSLIMPolygonizerPasses_h
#define vtkSLIMPolygonizerPasses_h

#include "vtkType.h" // for vtkIdType

#include <cstdint>    // for std::int64_t, std::uint64_t
#include <functional> // for std::function
#include <vector>     // for std::vector

class vtkSLIMSupportIndex;

namespace vtkSLIMPolygonizerPasses
{
/// Cells along a block's edge; a block samples (BlockCells + 1)^3 grid points.
constexpr int BlockCells = 8;
/// Cells along an axis: grid points must fit in 20 bits (an edge key packs three).
constexpr std::int64_t MaxAxisCells = (std::int64_t(1) << 20) - 2;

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
};

/** Upper bound of the block list: the blocks each blend sphere's box covers, summed. */
double BlockListBound(const vtkSLIMSupportIndex& index, const Grid& grid);

/** PASS 1: the blocks met by some blend sphere, sorted and unique (packed keys). */
std::vector<std::uint64_t> ListBlocks(const vtkSLIMSupportIndex& index, const Grid& grid);

/** The memory estimate of the mesh per listed block, in bytes. */
double EstimatedBytesPerBlock();

/**
 * PASSES 2 to 4 over the listed blocks. `progress(fraction)` is called between batches
 * of blocks from the calling thread and returns false to abort; Polygonize then returns
 * false with an empty mesh.
 */
bool Polygonize(const vtkSLIMSupportIndex& index,
  const Grid& grid,
  const std::vector<std::uint64_t>& blocks,
  bool gate,
  double proximityFactor,
  bool oriented,
  const std::function<bool(double)>& progress,
  Mesh& mesh);
} // namespace vtkSLIMPolygonizerPasses

#endif
// VTK-HeaderTest-Exclude: vtkSLIMPolygonizerPasses.h
