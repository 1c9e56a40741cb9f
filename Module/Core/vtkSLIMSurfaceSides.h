// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMSurfaceSides
 * @brief   Which side of the gated SLIM surface a point lies on, from the cells the
 *          polygonizer's traced, gated surface crosses.
 *
 * Private to SLIM::Core (not installed, not wrapped): the classification behind
 * vtkSLIMImplicitFunction's OUTSIDE_CLASSIFIED.
 *
 * Build() runs vtkSLIMPolygonizer's traced route with its proximity gate
 * (vtkSLIMPolygonizerPasses.h) on a cubic grid of voxel size h anchored at the box of the
 * blend spheres, and keeps the cells that hold a triangle the gate keeps (the "crossed"
 * cells). Their neighbours (26-neighbourhood) form the ring; crossed cells and ring make
 * the band. The cells outside the band are flooded through their faces from the border
 * of the grid: those reached are outside, the others are enclosed by the band (inside).
 * Each ring cell then takes the side of the nearest classified cell (a breadth-first
 * flood through the ring); a ring cell no flood reaches counts as crossed.
 *
 * Storage is sparse: the grid is cut into blocks of 8^3 cells; a block with no band cell
 * is one side code, and only the blocks that hold band cells keep a code per cell. Memory
 * follows the surface (512 bytes per band block), plus 4 bytes per block of the box.
 *
 * Find() is one or two memory accesses, const and thread safe after Build().
 *
 * @sa vtkSLIMImplicitFunction vtkSLIMPolygonizer
 */
#ifndef vtkSLIMSurfaceSides_h
#define vtkSLIMSurfaceSides_h

#include "vtkSLIMCoreModule.h" // for VTKSLIMCORE_NO_EXPORT
#include "vtkSLIMPolygonizerPasses.h"

#include <cmath>   // for std::floor
#include <cstdint> // for std::int32_t, std::int64_t
#include <string>  // for std::string
#include <vector>  // for std::vector

class vtkSLIMSupportIndex;

class VTKSLIMCORE_NO_EXPORT vtkSLIMSurfaceSides
{
public:
  /// What Find() tells about a point.
  enum Code : signed char
  {
    Inside = -1,     ///< enclosed by the band: F is -|OutsideValue|
    Crossed = 0,     ///< in a cell the gated surface crosses: F is the blend
    Outside = 1,     ///< reached from the border: F is +|OutsideValue|
    RingInside = -2, ///< next to a crossed cell, on the inside
    RingOutside = 2  ///< next to a crossed cell, on the outside
  };

  /**
   * The voxel size the classification uses for these nodes: half the 5th percentile of
   * the support radii, within [diagonal / 1024, diagonal / 64] of the box of the blend
   * spheres, and larger where the band would pass `budget` bytes.
   */
  static double ChooseVoxelSize(const vtkSLIMSupportIndex& index, double budget);

  /**
   * Classify the space around the nodes of `index` (built) at voxel size h; `oriented`
   * as vtkSLIMTree::IsOriented (the gate's facing hits). Returns false with `error` set
   * (and an empty classification) when the grid or the trace passes `budget` bytes;
   * true otherwise, also when the gate keeps no triangle (then every point is outside).
   * Call from one thread; the traced route is threaded with vtkSMPTools.
   */
  bool Build(const vtkSLIMSupportIndex& index,
    bool oriented,
    double h,
    double budget,
    std::string& error);
  void Clear();

  /// Whether Build() classified anything (false before Build(), after Clear() or a failure).
  bool IsBuilt() const { return this->Built; }

  /// The code of x; Outside beyond the grid (or for NaN) and before Build().
  Code Find(const double x[3]) const
  {
    if (!this->Built)
    {
      return Outside;
    }
    std::int64_t c[3];
    for (int d = 0; d < 3; ++d)
    {
      const double f = std::floor((x[d] - this->G.Origin[d]) * this->InvH);
      if (!(f >= 0.0) || !(f < static_cast<double>(this->G.Cells[d])))
      {
        return Outside;
      }
      c[d] = static_cast<std::int64_t>(f);
    }
    const std::int32_t b = this->BlockCodes[this->BlockOf(c)];
    if (b < 0)
    {
      return static_cast<Code>(b + BlockCodeShift);
    }
    return static_cast<Code>(this->CellCodes[static_cast<size_t>(b) * BlockVolume + CellOf(c)]);
  }

  ///@{
  /// Figures of the last Build().
  double GetVoxelSize() const { return this->G.H; }
  std::int64_t GetNumberOfCrossedCells() const { return this->NumberOfCrossedCells; }
  std::int64_t GetNumberOfBandBlocks() const
  {
    return static_cast<std::int64_t>(this->CellCodes.size() / BlockVolume);
  }
  std::int64_t GetNumberOfTriangles() const { return this->NumberOfTriangles; }
  std::int64_t GetNumberOfSamples() const { return this->NumberOfSamples; }
  /// Bytes held by the classification.
  double GetMemorySize() const
  {
    return static_cast<double>(
      this->BlockCodes.size() * sizeof(std::int32_t) + this->CellCodes.size());
  }
  ///@}

private:
  static constexpr int B = vtkSLIMPolygonizerPasses::BlockCells;
  static constexpr int BlockVolume = B * B * B;
  /// A block without band cells stores its side as side - BlockCodeShift (< 0).
  static constexpr std::int32_t BlockCodeShift = 3;

  std::int64_t BlockOf(const std::int64_t c[3]) const
  {
    return c[0] / B + this->G.Blocks[0] * (c[1] / B + this->G.Blocks[1] * (c[2] / B));
  }
  static int CellOf(const std::int64_t c[3])
  {
    return static_cast<int>(c[0] % B + B * (c[1] % B + B * (c[2] % B)));
  }
  void Classify(const std::vector<std::uint64_t>& crossed);

  bool Built = false;
  vtkSLIMPolygonizerPasses::Grid G;
  double InvH = 1.0;
  /// Per block: >= 0, the band block's index into CellCodes; < 0, a side (see above).
  std::vector<std::int32_t> BlockCodes;
  /// BlockVolume codes per band block.
  std::vector<signed char> CellCodes;
  std::int64_t NumberOfCrossedCells = 0;
  std::int64_t NumberOfTriangles = 0;
  std::int64_t NumberOfSamples = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkSLIMSurfaceSides.h
