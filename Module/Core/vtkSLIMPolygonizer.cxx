// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMPolygonizer.h"

#include "vtkSLIMBlendAccumulator.h"
#include "vtkSLIMImplicitFunction.h"
#include "vtkSLIMQuadric.h"
#include "vtkSLIMSupportIndex.h"
#include "vtkSLIMTree.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMarchingCubesTriangleCases.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkSLIMPolygonizer);

namespace
{
using Terms = vtkSLIMBlendAccumulator::Terms;

/// Cells along a block's edge; a block samples (BlockCells + 1)^3 grid points.
constexpr int BlockCells = 16;
constexpr int BlockPoints = BlockCells + 1;
/// Grid points along an axis must fit in 20 bits (the edge key packs three of them).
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

/// A crossing edge: its key and F at its lower and upper end.
struct EdgeVertex
{
  std::uint64_t Key;
  double F0;
  double F1;
};

/// What one block gives: triangle corners as edge keys, and its crossing edges.
struct BlockResult
{
  std::vector<std::uint64_t> Corners;
  std::vector<EdgeVertex> Edges;
};

/// The sampled grid: origin, voxel size, cells per axis.
struct Grid
{
  double Origin[3];
  double H;
  std::int64_t Cells[3];
  std::int64_t Blocks[3];

  std::uint64_t BlockKey(std::int64_t b[3]) const
  {
    return static_cast<std::uint64_t>(b[0]) | (static_cast<std::uint64_t>(b[1]) << 20) |
      (static_cast<std::uint64_t>(b[2]) << 40);
  }
  void DecodeBlock(std::uint64_t key, std::int64_t b[3]) const
  {
    const std::uint64_t mask = (std::uint64_t(1) << 20) - 1;
    b[0] = static_cast<std::int64_t>(key & mask);
    b[1] = static_cast<std::int64_t>((key >> 20) & mask);
    b[2] = static_cast<std::int64_t>(key >> 40);
  }
  /// Block index range [lo, hi] along d covering [a, b].
  void BlockRange(int d, double a, double b, std::int64_t& lo, std::int64_t& hi) const
  {
    const double size = this->H * BlockCells;
    lo = static_cast<std::int64_t>(std::floor((a - this->Origin[d]) / size));
    hi = static_cast<std::int64_t>(std::floor((b - this->Origin[d]) / size));
    lo = std::max<std::int64_t>(0, lo);
    hi = std::min<std::int64_t>(this->Blocks[d] - 1, hi);
  }
};

/// Value of F at x; NaN where no blend sphere holds x.
inline double SampleF(const vtkSLIMSupportIndex& index, const double x[3])
{
  vtkSLIMBlendAccumulator acc;
  index.Accumulate<Terms::Value>(x, acc);
  return acc.Inside() ? acc.Value() : std::numeric_limits<double>::quiet_NaN();
}

/// F at x; outside every blend sphere, the polynomial of the nearest node (as
/// vtkSLIMImplicitFunction's OUTSIDE_NEAREST_NODE), so that cells reaching out of the
/// supports still get the sign of the surface near them.
inline double SampleOrExtrapolate(const vtkSLIMSupportIndex& index,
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
  const vtkSLIMSupportIndex::Index j = index.FindNearest(x);
  const vtkSLIMBlendNode& node = index.GetNodes()[j];
  const double y[3] = { x[0] - node.C[0], x[1] - node.C[1], x[2] - node.C[2] };
  return vtkSLIMQuadric::Evaluate(node.A, y);
}

/// PASS 1: the blocks met by the blend spheres, sorted and unique.
struct ListBlocks
{
  const std::vector<vtkSLIMBlendNode>& Nodes;
  const Grid& G;
  vtkSMPThreadLocal<std::vector<std::uint64_t>> Local;

  ListBlocks(const std::vector<vtkSLIMBlendNode>& nodes, const Grid& g)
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
              out.push_back(this->G.BlockKey(b));
            }
          }
        }
      }
    }
  }
  void Reduce() {}
};

/// PASS 2: sample F over each block and run marching cubes on its cells.
struct MarchBlocks
{
  const vtkSLIMSupportIndex& Index;
  const Grid& G;
  const std::vector<std::uint64_t>& Keys;
  std::vector<BlockResult>& Results;
  /// Per thread: F at the block's grid points, and whether the blend is defined there.
  struct Scratch
  {
    std::vector<double> V;
    std::vector<unsigned char> In;
  };
  vtkSMPThreadLocal<Scratch> Samples;
  vtkMarchingCubesTriangleCases* Cases;

  MarchBlocks(const vtkSLIMSupportIndex& index,
    const Grid& g,
    const std::vector<std::uint64_t>& keys,
    std::vector<BlockResult>& results)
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
    this->G.DecodeBlock(this->Keys[block], bijk);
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
    BlockResult& out = this->Results[block];
    double s[8];
    for (std::int64_t k = 0; k < n[2]; ++k)
    {
      for (std::int64_t j = 0; j < n[1]; ++j)
      {
        for (std::int64_t i = 0; i < n[0]; ++i)
        {
          int index = 0;
          bool defined = false;
          for (int c = 0; c < 8; ++c)
          {
            const size_t at = static_cast<size_t>((i + CornerOffset[c][0]) +
              BlockPoints * ((j + CornerOffset[c][1]) + BlockPoints * (k + CornerOffset[c][2])));
            s[c] = v[at];
            defined = defined || in[at];
            index |= (s[c] >= 0.0) ? (1 << c) : 0;
          }
          // A cell wholly outside the blend spheres has nothing to draw.
          if (!defined || index == 0 || index == 255)
          {
            continue;
          }
          const EDGE_LIST* edges = this->Cases[index].edges;
          for (; edges[0] > -1; edges += 3)
          {
            // The table winds its triangles clockwise seen from F > 0: reversed, so that
            // they face the outside (+grad F), as the normals do.
            for (int t = 2; t >= 0; --t)
            {
              const int e = edges[t];
              const int a = EdgeCorners[e][0], c = EdgeCorners[e][1];
              int axis = 0;
              while (CornerOffset[a][axis] == CornerOffset[c][axis])
              {
                ++axis;
              }
              const std::uint64_t key = EdgeKey(base[0] + i + CornerOffset[a][0],
                base[1] + j + CornerOffset[a][1],
                base[2] + k + CornerOffset[a][2],
                axis);
              out.Corners.push_back(key);
              out.Edges.push_back(EdgeVertex{ key, s[a], s[c] });
            }
          }
        }
      }
    }
    // One record per crossing edge of the block.
    std::sort(out.Edges.begin(),
      out.Edges.end(),
      [](const EdgeVertex& l, const EdgeVertex& r) { return l.Key < r.Key; });
    out.Edges.erase(std::unique(out.Edges.begin(),
                      out.Edges.end(),
                      [](const EdgeVertex& l, const EdgeVertex& r) { return l.Key == r.Key; }),
      out.Edges.end());
    out.Edges.shrink_to_fit();
  }
};

/// The root t of node's f(y + t n) nearest to 0 with |t| <= reach, facing +n when
/// oriented (the mapper's slimRootNear with the ray direction -n); false if none.
bool RootNear(const vtkSLIMBlendNode& node,
  const double y[3],
  const double n[3],
  double reach,
  bool oriented,
  double& t)
{
  double qa, qb, qc, roots[2];
  vtkSLIMQuadric::RayPolynomial(node.A, y, n, qa, qb, qc);
  const int count = vtkSLIMQuadric::SolveQuadratic(qa, qb, qc, reach, roots);
  bool found = false;
  for (int r = 0; r < count; ++r)
  {
    const double s = roots[r];
    if (std::abs(s) <= reach * (1.0 + 1e-9) && (!oriented || qb + 2.0 * qa * s >= 0.0) &&
      (!found || std::abs(s) < std::abs(t)))
    {
      t = s;
      found = true;
    }
  }
  return found;
}

/**
 * The mapper's surface along the line x + t n, seen from +n (vtkSLIMMapper's passes 1
 * and 2 for that ray): pass 1 takes the node hit nearest the viewer among the nodes' own
 * zero sets inside their support spheres (within factor x R of x, facing the viewer when
 * oriented); pass 2 blends, with the weights at that hit P, the hits of the nodes whose
 * blend sphere holds P within factor x R of P. x passes when the blended point lies
 * within half the first node's reach of x: the mapper draws the surface there. On a
 * phantom sheet of F (where two quadrics extrapolated beyond their data blend to 0), the
 * nodes' own surfaces are far from x and the mapper draws them, not x.
 */
bool PassesGate(const vtkSLIMSupportIndex& index,
  const double x[3],
  const double n[3],
  double factor,
  bool oriented)
{
  // Pass 1: the hit nearest the viewer (largest t).
  bool hit = false;
  bool inSupport = false;
  double tP = 0.0, reachP = 0.0;
  index.ForEachCandidate(x,
    [&](const vtkSLIMBlendNode& node)
    {
      const double y[3] = { x[0] - node.C[0], x[1] - node.C[1], x[2] - node.C[2] };
      const double d2 = y[0] * y[0] + y[1] * y[1] + y[2] * y[2];
      if (!(d2 < node.S2))
      {
        return;
      }
      inSupport = inSupport || d2 <= node.R * node.R;
      double t;
      if (!RootNear(node, y, n, factor * node.R, oriented, t))
      {
        return;
      }
      const double p[3] = { y[0] + t * n[0], y[1] + t * n[1], y[2] + t * n[2] };
      if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] <= node.R * node.R &&
        (!hit || std::abs(t) < std::abs(tP)))
      {
        hit = true;
        tP = t;
        reachP = factor * node.R;
      }
    });
  if (!hit || !inSupport)
  {
    return false;
  }
  // Pass 2: the blend of hits around P.
  const double P[3] = { x[0] + tP * n[0], x[1] + tP * n[1], x[2] + tP * n[2] };
  double sumW = 0.0, sumWS = 0.0;
  index.ForEachCandidate(P,
    [&](const vtkSLIMBlendNode& node)
    {
      const double y[3] = { P[0] - node.C[0], P[1] - node.C[1], P[2] - node.C[2] };
      const double d2 = y[0] * y[0] + y[1] * y[1] + y[2] * y[2];
      if (!(d2 < node.S2))
      {
        return;
      }
      const double w = vtkSLIMQuadric::BSplineWeight(std::sqrt(d2), node.S);
      double s;
      if (w > 0.0 && RootNear(node, y, n, factor * node.R, oriented, s))
      {
        sumW += w;
        sumWS += w * s;
      }
    });
  // P itself contributes (its node's root is 0 at P), so sumW > 0.
  const double offset = sumW > 0.0 ? tP + sumWS / sumW : tP;
  return std::abs(offset) <= 0.5 * reachP;
}

/// PASS 4: vertex positions (zero of F on the edge), normals and the gate.
struct PlaceVertices
{
  const vtkSLIMSupportIndex& Index;
  const Grid& G;
  const std::vector<EdgeVertex>& Edges;
  bool Gate;
  double Factor;
  bool Oriented;
  float* Points;
  float* Normals;
  std::vector<unsigned char>& Keep;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType v = begin; v < end; ++v)
    {
      const EdgeVertex& e = this->Edges[v];
      std::int64_t ijk[3];
      int axis;
      DecodeEdgeKey(e.Key, ijk, axis);
      double p0[3];
      for (int d = 0; d < 3; ++d)
      {
        p0[d] = this->G.Origin[d] + ijk[d] * this->G.H;
      }
      // Regula falsi on [t0, t1] along the edge, from linear interpolation.
      double t0 = 0.0, t1 = 1.0, f0 = e.F0, f1 = e.F1;
      double t = f0 / (f0 - f1);
      double x[3] = { p0[0], p0[1], p0[2] };
      for (int it = 0; it < 2; ++it)
      {
        x[axis] = p0[axis] + t * this->G.H;
        const double f = SampleF(this->Index, x);
        if (std::isnan(f) || f == 0.0)
        {
          break;
        }
        if ((f < 0.0) == (f0 < 0.0))
        {
          t0 = t;
          f0 = f;
        }
        else
        {
          t1 = t;
          f1 = f;
        }
        t = t0 + (t1 - t0) * f0 / (f0 - f1);
      }
      x[axis] = p0[axis] + t * this->G.H;
      vtkSLIMBlendAccumulator acc;
      this->Index.Accumulate<Terms::Blended>(x, acc);
      double g[3] = { 0.0, 0.0, 0.0 };
      if (acc.Inside())
      {
        acc.BlendedGradient(g);
      }
      double len = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      if (!(len > 0.0))
      {
        // A degenerate gradient: the edge direction, towards the positive end.
        g[0] = g[1] = g[2] = 0.0;
        g[axis] = e.F1 > e.F0 ? 1.0 : -1.0;
        len = 1.0;
      }
      for (int d = 0; d < 3; ++d)
      {
        g[d] /= len;
        this->Points[3 * v + d] = static_cast<float>(x[d]);
        this->Normals[3 * v + d] = static_cast<float>(g[d]);
      }
      // Only where the blend is defined, and (with the gate) where the mapper draws.
      this->Keep[v] =
        acc.Inside() && (!this->Gate || PassesGate(this->Index, x, g, this->Factor, this->Oriented))
        ? 1
        : 0;
    }
  }
};

double Diagonal(const double b[6])
{
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}
} // namespace

//------------------------------------------------------------------------------
vtkSLIMPolygonizer::vtkSLIMPolygonizer()
{
  this->ImplicitFunction = vtkSLIMImplicitFunction::New();
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkSLIMPolygonizer::~vtkSLIMPolygonizer()
{
  if (this->ImplicitFunction)
  {
    this->ImplicitFunction->Delete();
  }
}

//------------------------------------------------------------------------------
void vtkSLIMPolygonizer::SetNumberOfCellsAcrossDiagonal(double cells)
{
  if (this->NumberOfCellsAcrossDiagonal != cells || this->ResolutionMode != CELLS_ACROSS_DIAGONAL)
  {
    this->NumberOfCellsAcrossDiagonal = cells;
    this->ResolutionMode = CELLS_ACROSS_DIAGONAL;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkSLIMPolygonizer::SetVoxelSize(double size)
{
  if (this->VoxelSize != size || this->ResolutionMode != VOXEL_SIZE)
  {
    this->VoxelSize = size;
    this->ResolutionMode = VOXEL_SIZE;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkSLIMPolygonizer::SetRelativeVoxelSize(double fraction)
{
  if (this->RelativeVoxelSize != fraction || this->ResolutionMode != RELATIVE_VOXEL_SIZE)
  {
    this->RelativeVoxelSize = fraction;
    this->ResolutionMode = RELATIVE_VOXEL_SIZE;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkSLIMPolygonizer::SetImplicitFunction(vtkSLIMImplicitFunction* f)
{
  if (!f)
  {
    vtkErrorMacro(
      "SetImplicitFunction: the implicit function cannot be null; kept the current one");
    return;
  }
  if (f == this->ImplicitFunction)
  {
    return;
  }
  f->Register(this);
  this->ImplicitFunction->UnRegister(this);
  this->ImplicitFunction = f;
  this->Modified();
}

//------------------------------------------------------------------------------
vtkMTimeType vtkSLIMPolygonizer::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->ImplicitFunction->GetMTime());
}

//------------------------------------------------------------------------------
int vtkSLIMPolygonizer::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
void vtkSLIMPolygonizer::Fail(const std::string& message)
{
  this->ErrorMessage = message;
  vtkErrorMacro(<< message);
}

//------------------------------------------------------------------------------
int vtkSLIMPolygonizer::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* tree = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->ErrorMessage.clear();
  this->LastVoxelSize = 0.0;
  this->LastGridCells[0] = this->LastGridCells[1] = this->LastGridCells[2] = 0;
  this->LastNumberOfBlocks = 0;
  this->LastNumberOfSamples = 0;
  this->LastNumberOfGatedTriangles = 0;
  this->LastMemoryEstimate = 0.0;

  // Input and resolution checks.
  if (!tree || tree->GetNumberOfPoints() == 0)
  {
    this->Fail("the input SLIM tree is empty: nothing to polygonize");
    return 1;
  }
  const std::string problem = vtkSLIMTree::Check(tree);
  if (!problem.empty())
  {
    this->Fail("the input is not a valid SLIM tree: " + problem);
    return 1;
  }
  vtkSLIMImplicitFunction* f = this->ImplicitFunction;
  f->SetTree(tree);
  f->BuildIndex();
  const vtkSLIMSupportIndex& index = f->GetSupportIndex();
  const std::vector<vtkSLIMBlendNode>& nodes = index.GetNodes();
  double blendBounds[6];
  if (nodes.empty() || !f->GetSupportBounds(blendBounds))
  {
    this->Fail("no node of the SLIM tree is selected: nothing to polygonize");
    return 1;
  }
  double support[6] = { VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX };
  for (const vtkSLIMBlendNode& n : nodes)
  {
    for (int d = 0; d < 3; ++d)
    {
      support[2 * d] = std::min(support[2 * d], n.C[d] - n.R);
      support[2 * d + 1] = std::max(support[2 * d + 1], n.C[d] + n.R);
    }
  }
  const double diagonal = Diagonal(support);
  double h = 0.0;
  std::ostringstream bad;
  switch (this->ResolutionMode)
  {
    case VOXEL_SIZE:
      h = this->VoxelSize;
      bad << "the voxel size must be positive and finite (got " << this->VoxelSize << ")";
      break;
    case RELATIVE_VOXEL_SIZE:
      h = this->RelativeVoxelSize * diagonal;
      bad << "the relative voxel size must be positive and finite (got " << this->RelativeVoxelSize
          << ")";
      break;
    default:
      h = this->NumberOfCellsAcrossDiagonal >= 1.0 ? diagonal / this->NumberOfCellsAcrossDiagonal
                                                   : 0.0;
      bad << "the number of cells across the diagonal must be at least 1 and finite (got "
          << this->NumberOfCellsAcrossDiagonal << ")";
      break;
  }
  if (!(h > 0.0) || !std::isfinite(h))
  {
    this->Fail(bad.str());
    return 1;
  }
  Grid grid;
  grid.H = h;
  for (int d = 0; d < 3; ++d)
  {
    grid.Origin[d] = blendBounds[2 * d];
    const double cells = std::ceil((blendBounds[2 * d + 1] - blendBounds[2 * d]) / h);
    if (!(cells <= static_cast<double>(MaxAxisCells)))
    {
      std::ostringstream os;
      os << "the voxel size " << h << " gives " << cells << " cells along an axis, more than the "
         << MaxAxisCells << " the polygonizer supports: use a larger voxel size";
      this->Fail(os.str());
      return 1;
    }
    grid.Cells[d] = std::max<std::int64_t>(1, static_cast<std::int64_t>(cells));
    grid.Blocks[d] = (grid.Cells[d] + BlockCells - 1) / BlockCells;
    this->LastGridCells[d] = static_cast<vtkIdType>(grid.Cells[d]);
  }
  this->LastVoxelSize = h;

  // Memory check 1: an upper bound of the block list, before it is made.
  const double budget = this->MaximumMemory * 1024.0 * 1024.0;
  double listBound = 0.0;
  for (const vtkSLIMBlendNode& n : nodes)
  {
    double count = 1.0;
    for (int d = 0; d < 3; ++d)
    {
      std::int64_t lo, hi;
      grid.BlockRange(d, n.C[d] - n.S, n.C[d] + n.S, lo, hi);
      count *= static_cast<double>(std::max<std::int64_t>(0, hi - lo + 1));
    }
    listBound += count;
  }
  const auto refuse = [this, h](double bytes)
  {
    std::ostringstream os;
    os.precision(3);
    os << "the voxel size " << h << " needs about " << bytes / (1024.0 * 1024.0)
       << " MiB, more than the limit of " << this->MaximumMemory
       << " MiB (MaximumMemory): use a larger voxel size";
    this->Fail(os.str());
  };
  this->LastMemoryEstimate = listBound * sizeof(std::uint64_t);
  if (this->LastMemoryEstimate > budget)
  {
    refuse(this->LastMemoryEstimate);
    return 1;
  }

  // PASS 1: the blocks met by the blend spheres.
  std::vector<std::uint64_t> keys;
  {
    ListBlocks list(nodes, grid);
    vtkSMPTools::For(0, static_cast<vtkIdType>(nodes.size()), list);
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
  vtkSMPTools::Sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  const vtkIdType numBlocks = static_cast<vtkIdType>(keys.size());
  this->LastNumberOfBlocks = numBlocks;

  // Memory check 2: the mesh of the listed blocks, at most about 3 x 16^2 triangles
  // (corner keys and cells, 56 bytes) and half as many vertices (records, merged copy,
  // points and normals, 80 bytes) each.
  const double perBlock = 3.0 * BlockCells * BlockCells * (56.0 + 0.5 * 80.0);
  this->LastMemoryEstimate = numBlocks * (perBlock + sizeof(BlockResult) + 8.0);
  if (this->LastMemoryEstimate > budget)
  {
    refuse(this->LastMemoryEstimate);
    return 1;
  }
  this->UpdateProgress(0.05);

  // PASS 2: sampling and marching cubes, in batches for progress and abort.
  std::vector<BlockResult> results(static_cast<size_t>(numBlocks));
  {
    MarchBlocks march(index, grid, keys, results);
    const vtkIdType batch = std::max<vtkIdType>(64, numBlocks / 40);
    for (vtkIdType b = 0; b < numBlocks; b += batch)
    {
      vtkSMPTools::For(b, std::min(numBlocks, b + batch), march);
      this->UpdateProgress(0.05 +
        0.8 * static_cast<double>(std::min(numBlocks, b + batch)) / static_cast<double>(numBlocks));
      if (this->GetAbortExecute())
      {
        output->Initialize();
        return 1;
      }
    }
  }
  this->LastNumberOfSamples = 0;
  for (vtkIdType b = 0; b < numBlocks; ++b)
  {
    std::int64_t bijk[3];
    grid.DecodeBlock(keys[b], bijk);
    vtkIdType count = 1;
    for (int d = 0; d < 3; ++d)
    {
      count *= static_cast<vtkIdType>(
        std::min<std::int64_t>(BlockCells, grid.Cells[d] - bijk[d] * BlockCells) + 1);
    }
    this->LastNumberOfSamples += count;
  }

  // PASS 3: the sparse edge-vertex table: every crossing edge once, sorted by key.
  std::vector<vtkIdType> edgeOffsets(results.size() + 1, 0);
  std::vector<vtkIdType> cornerOffsets(results.size() + 1, 0);
  for (size_t b = 0; b < results.size(); ++b)
  {
    edgeOffsets[b + 1] = edgeOffsets[b] + static_cast<vtkIdType>(results[b].Edges.size());
    cornerOffsets[b + 1] = cornerOffsets[b] + static_cast<vtkIdType>(results[b].Corners.size());
  }
  std::vector<EdgeVertex> edges(static_cast<size_t>(edgeOffsets.back()));
  vtkSMPTools::For(0,
    numBlocks,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType b = begin; b < end; ++b)
      {
        std::copy(results[b].Edges.begin(), results[b].Edges.end(), edges.begin() + edgeOffsets[b]);
        std::vector<EdgeVertex>().swap(results[b].Edges);
      }
    });
  const auto byKey = [](const EdgeVertex& l, const EdgeVertex& r) { return l.Key < r.Key; };
  vtkSMPTools::Sort(edges.begin(), edges.end(), byKey);
  edges.erase(std::unique(edges.begin(),
                edges.end(),
                [](const EdgeVertex& l, const EdgeVertex& r) { return l.Key == r.Key; }),
    edges.end());
  const vtkIdType numEdges = static_cast<vtkIdType>(edges.size());
  std::vector<vtkIdType> corners(static_cast<size_t>(cornerOffsets.back()));
  vtkSMPTools::For(0,
    numBlocks,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType b = begin; b < end; ++b)
      {
        vtkIdType* out = corners.data() + cornerOffsets[b];
        for (std::uint64_t key : results[b].Corners)
        {
          const auto it =
            std::lower_bound(edges.begin(), edges.end(), EdgeVertex{ key, 0.0, 0.0 }, byKey);
          *out++ = static_cast<vtkIdType>(it - edges.begin());
        }
        std::vector<std::uint64_t>().swap(results[b].Corners);
      }
    });
  std::vector<BlockResult>().swap(results);
  this->UpdateProgress(0.9);

  // PASS 4: vertices, normals and the gate.
  std::vector<float> points(3 * static_cast<size_t>(numEdges));
  std::vector<float> normals(3 * static_cast<size_t>(numEdges));
  std::vector<unsigned char> keep(static_cast<size_t>(numEdges), 0);
  PlaceVertices place{ index,
    grid,
    edges,
    this->ProximityGate,
    this->ProximityFactor,
    f->GetTreeOriented(),
    points.data(),
    normals.data(),
    keep };
  vtkSMPTools::For(0, numEdges, place);
  std::vector<EdgeVertex>().swap(edges);

  // PASS 5: the triangles whose vertices all pass the gate, and the vertices they use.
  const vtkIdType numCorners = static_cast<vtkIdType>(corners.size());
  std::vector<vtkIdType> newId(static_cast<size_t>(numEdges), -1);
  vtkIdType kept = 0;
  for (vtkIdType c = 0; c < numCorners; c += 3)
  {
    if (keep[corners[c]] && keep[corners[c + 1]] && keep[corners[c + 2]])
    {
      for (int t = 0; t < 3; ++t)
      {
        newId[corners[c + t]] = 0;
      }
      corners[kept++] = corners[c];
      corners[kept++] = corners[c + 1];
      corners[kept++] = corners[c + 2];
    }
  }
  this->LastNumberOfGatedTriangles = (numCorners - kept) / 3;
  vtkIdType numPoints = 0;
  for (vtkIdType v = 0; v < numEdges; ++v)
  {
    if (newId[v] == 0)
    {
      newId[v] = numPoints++;
    }
  }
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataTypeToFloat();
  outPoints->SetNumberOfPoints(numPoints);
  vtkNew<vtkFloatArray> outNormals;
  outNormals->SetName("Normals");
  outNormals->SetNumberOfComponents(3);
  outNormals->SetNumberOfTuples(numPoints);
  float* pOut = static_cast<vtkFloatArray*>(outPoints->GetData())->GetPointer(0);
  float* nOut = outNormals->GetPointer(0);
  for (vtkIdType v = 0; v < numEdges; ++v)
  {
    if (newId[v] >= 0)
    {
      std::copy_n(&points[3 * v], 3, pOut + 3 * newId[v]);
      std::copy_n(&normals[3 * v], 3, nOut + 3 * newId[v]);
    }
  }
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(kept / 3 + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(kept);
  vtkIdType* off = offsets->GetPointer(0);
  vtkIdType* conn = connectivity->GetPointer(0);
  for (vtkIdType t = 0; t <= kept / 3; ++t)
  {
    off[t] = 3 * t;
  }
  for (vtkIdType c = 0; c < kept; ++c)
  {
    conn[c] = newId[corners[c]];
  }
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  output->SetPoints(outPoints);
  output->SetPolys(polys);
  output->GetPointData()->SetNormals(outNormals);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSLIMPolygonizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ResolutionMode: " << this->ResolutionMode << "\n";
  os << indent << "NumberOfCellsAcrossDiagonal: " << this->NumberOfCellsAcrossDiagonal << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "RelativeVoxelSize: " << this->RelativeVoxelSize << "\n";
  os << indent << "ProximityGate: " << (this->ProximityGate ? "On" : "Off") << "\n";
  os << indent << "ProximityFactor: " << this->ProximityFactor << "\n";
  os << indent << "MaximumMemory: " << this->MaximumMemory << " MiB\n";
  os << indent << "ImplicitFunction: " << this->ImplicitFunction << "\n";
  os << indent << "LastVoxelSize: " << this->LastVoxelSize << "\n";
  os << indent << "LastGridCells: " << this->LastGridCells[0] << " " << this->LastGridCells[1]
     << " " << this->LastGridCells[2] << "\n";
  os << indent << "LastNumberOfBlocks: " << this->LastNumberOfBlocks << "\n";
  os << indent << "LastNumberOfSamples: " << this->LastNumberOfSamples << "\n";
  os << indent << "LastNumberOfGatedTriangles: " << this->LastNumberOfGatedTriangles << "\n";
  os << indent << "LastMemoryEstimate: " << this->LastMemoryEstimate << "\n";
}
