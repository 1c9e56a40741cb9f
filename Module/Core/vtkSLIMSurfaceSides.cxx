// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMSurfaceSides.h"

#include "vtkSLIMSupportIndex.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <limits>
#include <sstream>

namespace
{
using namespace vtkSLIMPolygonizerPasses;

/// Cell codes while classifying (the final codes are vtkSLIMSurfaceSides::Code).
constexpr signed char FreeCell = 100; ///< not in the band, not reached yet
constexpr signed char RingCell = 50;  ///< in the ring, side not known yet
/// Block code of a block without band cells before the flood reaches it.
constexpr std::int32_t UnknownBlock = std::numeric_limits<std::int32_t>::min();
/// Queue items: a cell (packed index) or, with this bit, a block (linear index).
constexpr std::uint64_t BlockItem = std::uint64_t(1) << 63;

double Diagonal(const double* b)
{
  const double dx = b[1] - b[0], dy = b[3] - b[2], dz = b[5] - b[4];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

std::string MiB(double bytes)
{
  std::ostringstream os;
  os.precision(4);
  os << bytes / (1024.0 * 1024.0) << " MiB";
  return os.str();
}
} // namespace

//------------------------------------------------------------------------------
double vtkSLIMSurfaceSides::ChooseVoxelSize(const vtkSLIMSupportIndex& index, double budget)
{
  const size_t n = index.GetNodes().size();
  const double diagonal = Diagonal(index.GetBounds());
  if (n == 0 || !(diagonal > 0.0))
  {
    return 1.0;
  }
  std::vector<double> radii(n);
  for (size_t i = 0; i < n; ++i)
  {
    radii[i] = index.GetRadius(i);
  }
  const size_t q = n / 20;
  std::nth_element(radii.begin(), radii.begin() + q, radii.end());
  double h = std::min(std::max(0.5 * radii[q], diagonal / 1024.0), diagonal / 64.0);
  // The dense part is 4 bytes per block of the box: keep it within a tenth of the budget.
  const double* b = index.GetBounds();
  const double volume =
    std::max(b[1] - b[0], 0.0) * std::max(b[3] - b[2], 0.0) * std::max(b[5] - b[4], 0.0);
  const double blockBytes = 4.0 * volume / std::pow(h * B, 3.0);
  if (blockBytes > 0.1 * budget)
  {
    h *= std::cbrt(blockBytes / (0.1 * budget));
  }
  return h;
}

//------------------------------------------------------------------------------
void vtkSLIMSurfaceSides::Clear()
{
  this->Built = false;
  std::vector<std::int32_t>().swap(this->BlockCodes);
  std::vector<signed char>().swap(this->CellCodes);
  this->NumberOfCrossedCells = 0;
  this->NumberOfTriangles = 0;
  this->NumberOfSamples = 0;
}

//------------------------------------------------------------------------------
bool vtkSLIMSurfaceSides::Build(const vtkSLIMSupportIndex& index,
  bool oriented,
  double h,
  double budget,
  std::string& error)
{
  this->Clear();
  error.clear();
  if (index.GetNodes().empty())
  {
    return false;
  }
  const double* bounds = index.GetBounds();
  Grid& g = this->G;
  g.H = h;
  this->InvH = 1.0 / h;
  double blocks = 1.0;
  for (int d = 0; d < 3; ++d)
  {
    g.Origin[d] = bounds[2 * d];
    const double cells = std::ceil((bounds[2 * d + 1] - bounds[2 * d]) / h);
    if (!(h > 0.0) || !(cells <= static_cast<double>(MaxAxisCells)))
    {
      error = "the side classification's voxel size gives too many cells along an axis";
      return false;
    }
    g.Cells[d] = std::max<std::int64_t>(1, static_cast<std::int64_t>(cells));
    g.Blocks[d] = (g.Cells[d] + B - 1) / B;
    blocks *= static_cast<double>(g.Blocks[d]);
  }
  if (blocks * sizeof(std::int32_t) > budget ||
    blocks >= static_cast<double>(std::numeric_limits<std::int32_t>::max()))
  {
    error = "the side classification needs about " + MiB(blocks * sizeof(std::int32_t)) +
      " for its blocks, more than the memory limit";
    return false;
  }

  // The traced, gated surface (the polygonizer's route, without its output assembly).
  const Progress none = [](double) { return true; };
  Mesh mesh;
  {
    std::vector<CrossedCell> cells;
    double needed = 0.0;
    BlockNodeLists lists;
    if (!TraceSurface(index, g, budget, none, 0.5, cells, mesh, needed, &lists))
    {
      error = "the side classification's trace needs about " + MiB(needed) +
        ", more than the memory limit";
      return false;
    }
    std::vector<CellsResult> results;
    MarchCells(g, cells, results);
    std::vector<CrossedCell>().swap(cells);
    BuildMesh(index, g, results, true, 1.0, oriented, none, 0.5, mesh, &lists);
  }
  this->NumberOfSamples = mesh.NumberOfSamples;

  // The cell of each kept triangle: its vertices lie on the cell's edges, so their
  // centroid lies in the cell (a neighbour at worst, which the ring covers).
  const vtkIdType numTriangles = static_cast<vtkIdType>(mesh.Corners.size() / 3);
  std::vector<std::uint64_t> crossed(static_cast<size_t>(numTriangles));
  const std::uint64_t none64 = std::numeric_limits<std::uint64_t>::max();
  vtkSLIMPolygonizerPasses::For(0,
    numTriangles,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        const vtkIdType* v = mesh.Corners.data() + 3 * t;
        if (!mesh.Keep[v[0]] || !mesh.Keep[v[1]] || !mesh.Keep[v[2]])
        {
          crossed[t] = none64; // dropped by the gate
          continue;
        }
        std::int64_t c[3];
        for (int d = 0; d < 3; ++d)
        {
          const double x =
            (mesh.Points[3 * v[0] + d] + mesh.Points[3 * v[1] + d] + mesh.Points[3 * v[2] + d]) /
            3.0;
          const double f = std::floor((x - g.Origin[d]) * this->InvH);
          c[d] = std::min<std::int64_t>(
            g.Cells[d] - 1, std::max<std::int64_t>(0, static_cast<std::int64_t>(f)));
        }
        crossed[t] = PackIndex(c[0], c[1], c[2]);
      }
    });
  this->NumberOfTriangles =
    static_cast<std::int64_t>(numTriangles - std::count(crossed.begin(), crossed.end(), none64));
  mesh = Mesh(); // the mesh itself is not kept
  vtkSLIMPolygonizerPasses::Sort(crossed.begin(), crossed.end());
  crossed.erase(std::unique(crossed.begin(), crossed.end()), crossed.end());
  if (!crossed.empty() && crossed.back() == none64)
  {
    crossed.pop_back();
  }
  this->NumberOfCrossedCells = static_cast<std::int64_t>(crossed.size());
  const double bandBytes = 27.0 * 8.0 * crossed.size() + blocks * sizeof(std::int32_t);
  if (bandBytes > budget)
  {
    error =
      "the side classification needs about " + MiB(bandBytes) + ", more than the memory limit";
    return false;
  }
  this->Classify(crossed);
  this->Built = true;
  return true;
}

//------------------------------------------------------------------------------
void vtkSLIMSurfaceSides::Classify(const std::vector<std::uint64_t>& crossed)
{
  const Grid& g = this->G;
  const std::int64_t nb[3] = { g.Blocks[0], g.Blocks[1], g.Blocks[2] };
  const std::int64_t numBlocks = nb[0] * nb[1] * nb[2];

  // The band blocks: those holding a crossed cell or one of its 26 neighbours.
  std::vector<std::int64_t> band;
  band.reserve(crossed.size() * 2);
  for (std::uint64_t key : crossed)
  {
    std::int64_t c[3], lo[3], hi[3];
    UnpackIndex(key, c);
    for (int d = 0; d < 3; ++d)
    {
      lo[d] = std::max<std::int64_t>(0, c[d] - 1) / B;
      hi[d] = std::min<std::int64_t>(g.Cells[d] - 1, c[d] + 1) / B;
    }
    for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
        for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
          band.push_back(i + nb[0] * (j + nb[1] * k));
  }
  vtkSLIMPolygonizerPasses::Sort(band.begin(), band.end());
  band.erase(std::unique(band.begin(), band.end()), band.end());
  this->BlockCodes.assign(static_cast<size_t>(numBlocks), UnknownBlock);
  for (size_t i = 0; i < band.size(); ++i)
  {
    this->BlockCodes[band[i]] = static_cast<std::int32_t>(i);
  }
  this->CellCodes.assign(band.size() * BlockVolume, FreeCell);

  const auto exists = [&g](const std::int64_t c[3])
  {
    return c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[0] < g.Cells[0] && c[1] < g.Cells[1] &&
      c[2] < g.Cells[2];
  };
  // The code slot of an existing cell in a band block, or null.
  const auto cellSlot = [this](const std::int64_t c[3]) -> signed char*
  {
    const std::int32_t b = this->BlockCodes[this->BlockOf(c)];
    return b >= 0 ? &this->CellCodes[static_cast<size_t>(b) * BlockVolume + CellOf(c)] : nullptr;
  };

  // Crossed cells, then the ring around them.
  for (std::uint64_t key : crossed)
  {
    std::int64_t c[3];
    UnpackIndex(key, c);
    *cellSlot(c) = Crossed;
  }
  for (std::uint64_t key : crossed)
  {
    std::int64_t c[3];
    UnpackIndex(key, c);
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
        {
          const std::int64_t n[3] = { c[0] + di, c[1] + dj, c[2] + dk };
          if (exists(n))
          {
            signed char* s = cellSlot(n);
            *s = *s == FreeCell ? RingCell : *s;
          }
        }
  }

  // The flood from the border through the faces of the cells outside the band, whole
  // blocks at a time where a block holds no band cell.
  std::vector<std::uint64_t> queue;
  const std::int32_t outsideBlock = Outside - BlockCodeShift;
  const auto reachCell = [&](const std::int64_t c[3])
  {
    const std::int64_t b = this->BlockOf(c);
    std::int32_t& code = this->BlockCodes[b];
    if (code == UnknownBlock)
    {
      code = outsideBlock;
      queue.push_back(BlockItem | static_cast<std::uint64_t>(b));
    }
    else if (code >= 0)
    {
      signed char& s = this->CellCodes[static_cast<size_t>(code) * BlockVolume + CellOf(c)];
      if (s == FreeCell)
      {
        s = Outside;
        queue.push_back(PackIndex(c[0], c[1], c[2]));
      }
    }
  };
  for (std::int64_t k = 0; k < g.Cells[2]; ++k)
    for (std::int64_t j = 0; j < g.Cells[1]; ++j)
    {
      const bool face = k == 0 || j == 0 || k == g.Cells[2] - 1 || j == g.Cells[1] - 1;
      for (std::int64_t i = 0; i < g.Cells[0];
           i += face ? 1 : std::max<std::int64_t>(1, g.Cells[0] - 1))
      {
        const std::int64_t c[3] = { i, j, k };
        reachCell(c);
      }
    }
  for (size_t q = 0; q < queue.size(); ++q)
  {
    const std::uint64_t item = queue[q];
    if (item & BlockItem)
    {
      // A block without band cells: every cell on its faces reaches its neighbours.
      const std::int64_t b = static_cast<std::int64_t>(item & ~BlockItem);
      const std::int64_t bb[3] = { b % nb[0], (b / nb[0]) % nb[1], b / (nb[0] * nb[1]) };
      for (int d = 0; d < 3; ++d)
      {
        const int u = (d + 1) % 3, v = (d + 2) % 3;
        for (int side = -1; side <= 1; side += 2)
        {
          const std::int64_t nbd = bb[d] + side;
          if (nbd < 0 || nbd >= nb[d])
          {
            continue;
          }
          std::int64_t other[3] = { bb[0], bb[1], bb[2] };
          other[d] = nbd;
          const std::int64_t ob = other[0] + nb[0] * (other[1] + nb[1] * other[2]);
          if (this->BlockCodes[ob] < 0)
          {
            const std::int64_t c[3] = { other[0] * B, other[1] * B, other[2] * B };
            reachCell(c);
            continue;
          }
          for (int a = 0; a < B; ++a)
            for (int e = 0; e < B; ++e)
            {
              std::int64_t c[3];
              c[d] = side > 0 ? nbd * B : nbd * B + B - 1;
              c[u] = bb[u] * B + a;
              c[v] = bb[v] * B + e;
              if (exists(c))
              {
                reachCell(c);
              }
            }
        }
      }
      continue;
    }
    std::int64_t c[3];
    UnpackIndex(item, c);
    for (int d = 0; d < 3; ++d)
    {
      for (int side = -1; side <= 1; side += 2)
      {
        std::int64_t n[3] = { c[0], c[1], c[2] };
        n[d] += side;
        if (exists(n))
        {
          reachCell(n);
        }
      }
    }
  }
  queue.clear();

  // What the flood did not reach is enclosed.
  const std::int32_t insideBlock = Inside - BlockCodeShift;
  std::replace(this->BlockCodes.begin(), this->BlockCodes.end(), UnknownBlock, insideBlock);
  std::replace(
    this->CellCodes.begin(), this->CellCodes.end(), FreeCell, static_cast<signed char>(Inside));

  // The ring: breadth first from the classified cells, so each ring cell takes the side
  // of a nearest one (outside where both touch it).
  const auto sideAt = [&](const std::int64_t c[3]) -> signed char
  {
    const std::int32_t b = this->BlockCodes[this->BlockOf(c)];
    return b < 0 ? static_cast<signed char>(b + BlockCodeShift)
                 : this->CellCodes[static_cast<size_t>(b) * BlockVolume + CellOf(c)];
  };
  for (size_t b = 0; b < band.size(); ++b)
  {
    const std::int64_t blk = band[b];
    const std::int64_t bb[3] = { blk % nb[0], (blk / nb[0]) % nb[1], blk / (nb[0] * nb[1]) };
    for (int l = 0; l < BlockVolume; ++l)
    {
      if (this->CellCodes[b * BlockVolume + l] != RingCell)
      {
        continue;
      }
      const std::int64_t c[3] = {
        bb[0] * B + l % B, bb[1] * B + (l / B) % B, bb[2] * B + l / (B * B)
      };
      bool outside = false, inside = false;
      for (int d = 0; d < 3; ++d)
      {
        for (int side = -1; side <= 1; side += 2)
        {
          std::int64_t n[3] = { c[0], c[1], c[2] };
          n[d] += side;
          const signed char s = exists(n) ? sideAt(n) : static_cast<signed char>(Outside);
          outside = outside || s == Outside;
          inside = inside || s == Inside;
        }
      }
      if (outside || inside)
      {
        this->CellCodes[b * BlockVolume + l] = outside ? RingOutside : RingInside;
        queue.push_back(PackIndex(c[0], c[1], c[2]));
      }
    }
  }
  for (size_t q = 0; q < queue.size(); ++q)
  {
    std::int64_t c[3];
    UnpackIndex(queue[q], c);
    const signed char ring = *cellSlot(c);
    for (int d = 0; d < 3; ++d)
    {
      for (int side = -1; side <= 1; side += 2)
      {
        std::int64_t n[3] = { c[0], c[1], c[2] };
        n[d] += side;
        if (exists(n))
        {
          signed char* s = cellSlot(n);
          if (s && *s == RingCell)
          {
            *s = ring;
            queue.push_back(PackIndex(n[0], n[1], n[2]));
          }
        }
      }
    }
  }
  // Ring cells enclosed by crossed cells: the blend holds there.
  std::replace(
    this->CellCodes.begin(), this->CellCodes.end(), RingCell, static_cast<signed char>(Crossed));
}
