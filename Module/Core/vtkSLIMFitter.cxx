// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMFitter.h"

#include "vtkSLIMFitterCells.h"
#include "vtkSLIMFitterFaces.h"
#include "vtkSLIMNode.h"
#include "vtkSLIMQuadric.h"
#include "vtkSLIMSharpFunction.h"
#include "vtkSLIMTree.h"

#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <Eigen/Dense> // for the 10x10 and 4x4 normal equations

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkSLIMFitter);

// The octree cells and their local fits (vtkSLIMFitterCells.h).
using namespace slimfit;

namespace
{
/// Why the blend misses the tolerance at x: from the leaf of largest weight there.
std::string WorstPointCause(const std::vector<vtkSLIMNode>& nodes,
  const std::vector<vtkIdType>& leaves,
  const double x[3],
  double tolerance)
{
  const vtkSLIMNode* best = nullptr;
  double bestWeight = 0;
  int covering = 0;
  for (vtkIdType id : leaves)
  {
    const vtkSLIMNode& node = nodes[id];
    const double d = std::sqrt(vtkMath::Distance2BetweenPoints(x, node.Center));
    const double w = vtkSLIMQuadric::BSplineWeight(d, 1.5 * node.Radius);
    covering += w > 0 ? 1 : 0;
    if (w > bestWeight)
    {
      bestWeight = w;
      best = &node;
    }
  }
  std::ostringstream s;
  if (!best)
  {
    return "no leaf covers it";
  }
  s << "under " << covering << " leaves; the heaviest is "
    << (best->Kind ? (vtkSLIMSharp::Count(best->Kind) == 2 ? "an edge node" : "a corner node")
                   : "a smooth node");
  if (best->Error > tolerance)
  {
    s << " that misses the tolerance itself (error " << best->Error / tolerance
      << " x tolerance: data resolution, noise, or more features than a corner)";
  }
  else
  {
    s << " within the tolerance: the blend with overlapping leaves (their functions "
         "extended across a crease or a thin part) pulls it off";
  }
  return s.str();
}

// A bounding-box diagonal above this many diagonals of the percentile box is dominated by
// far points; a far point is farther than FarDistance such diagonals from that box.
constexpr double OutlierRatio = 1e6;
constexpr double FarDistance = 1e3;

// Per axis, the 1st and 99th percentile (nearest rank) of the n points' coordinates; below
// 101 points, the 2nd smallest and 2nd largest (else one far point among 50 would be its
// own percentile).
void PercentileBounds(const std::vector<double>& points, vtkIdType n, double box[6])
{
  std::vector<double> values(static_cast<size_t>(n));
  const std::ptrdiff_t inner = n >= 3 ? 1 : 0;
  const auto lo =
    std::max(inner, static_cast<std::ptrdiff_t>(std::floor(0.01 * static_cast<double>(n - 1))));
  const auto hi = std::min(static_cast<std::ptrdiff_t>(n - 1 - inner),
    static_cast<std::ptrdiff_t>(std::ceil(0.99 * static_cast<double>(n - 1))));
  for (int k = 0; k < 3; ++k)
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      values[i] = points[3 * i + k];
    }
    std::nth_element(values.begin(), values.begin() + lo, values.end());
    box[2 * k] = values[lo];
    std::nth_element(values.begin() + lo, values.begin() + hi, values.end());
    box[2 * k + 1] = values[hi];
  }
}

// "" or the problem of an input whose bounding box (diagonal `diagonal`) far points
// dominate (see the class doc).
std::string FarPointsProblem(const std::vector<double>& points, vtkIdType n, double diagonal)
{
  double box[6];
  PercentileBounds(points, n, box);
  double robust2 = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    robust2 += (box[2 * k + 1] - box[2 * k]) * (box[2 * k + 1] - box[2 * k]);
  }
  const double robust = std::sqrt(robust2);
  if (!(diagonal > OutlierRatio * robust))
  {
    return std::string();
  }
  const double far2 = (FarDistance * robust) * (FarDistance * robust);
  vtkIdType far = 0, first = -1;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const double p = points[3 * i + k];
      const double out = std::max(box[2 * k] - p, std::max(0.0, p - box[2 * k + 1]));
      d2 += out * out;
    }
    if (d2 > far2)
    {
      first = far++ == 0 ? i : first;
    }
  }
  std::ostringstream s;
  s << far << " far point(s) (first: point " << first << ") make the bounding-box diagonal "
    << diagonal << ", more than " << OutlierRatio << " times the diagonal " << robust
    << " of the box of the 1st to 99th percentiles of the coordinates: damaged "
    << "coordinates? Remove them; nothing is fitted.";
  return s.str();
}
} // namespace

//------------------------------------------------------------------------------
vtkSLIMFitter::vtkSLIMFitter() = default;

//------------------------------------------------------------------------------
const char* vtkSLIMFitter::GetDegreePolicyAsString()
{
  switch (this->DegreePolicy)
  {
    case LINEAR:
      return "Linear";
    case QUADRATIC:
      return "Quadratic";
    default:
      return "Adaptive";
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkSLIMFitter::GetMinimumNumberOfInputPoints() const
{
  return std::max<vtkIdType>(this->MinimumPoints, 10);
}

//------------------------------------------------------------------------------
void vtkSLIMFitter::ResetResults()
{
  this->BlendedRMSError = 0.0;
  this->BlendedMaximumError = 0.0;
  this->BlendedUncoveredPoints = 0;
  this->BoundingBoxDiagonal = 0.0;
  this->NumberOfFaceSamples = 0;
  this->UsedFaceSampleSpacing = 0.0;
  this->NumberOfCreaseFaces = 0;
  this->NumberOfFittedPoints = 0;
  this->UsedMinimumPoints = 0;
  this->NumberOfNodes = 0;
  this->NumberOfLeaves = 0;
  this->NumberOfLinearLeaves = 0;
  this->NumberOfSharpNodes = 0;
  this->NumberOfSharpLeaves = 0;
  this->BlendedPointsAboveTolerance = 0;
  this->BlendedWorstPoint[0] = this->BlendedWorstPoint[1] = this->BlendedWorstPoint[2] = 0.0;
  this->BlendedWorstPointCause.clear();
  this->Depth = 0;
}

//------------------------------------------------------------------------------
int vtkSLIMFitter::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  this->ResetResults();
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output vtkPolyData.");
    return 0;
  }
  output->Initialize();

  vtkIdType numPoints = input->GetNumberOfPoints();
  if (numPoints < 1 || !input->GetPoints())
  {
    vtkErrorMacro("The input has no points: nothing to fit.");
    return 1;
  }
  if (numPoints < this->GetMinimumNumberOfInputPoints())
  {
    vtkErrorMacro("The input has " << numPoints << " point(s); fitting needs at least "
                                   << this->GetMinimumNumberOfInputPoints()
                                   << " (max(MinimumPoints, 10)).");
    return 1;
  }
  if (numPoints >= std::numeric_limits<int32_t>::max())
  {
    vtkErrorMacro("Too many input points (" << numPoints << ").");
    return 1;
  }
  vtkDataArray* normals = input->GetPointData()->GetArray("Normals");
  if (!normals)
  {
    normals = input->GetPointData()->GetNormals();
  }
  if (!normals)
  {
    vtkErrorMacro("The input has no point array 'Normals' (3 components, unit, outward).");
    return 1;
  }
  if (normals->GetNumberOfComponents() != 3 || normals->GetNumberOfTuples() != numPoints)
  {
    vtkErrorMacro("The point array '" << (normals->GetName() ? normals->GetName() : "") << "' has "
                                      << normals->GetNumberOfComponents() << " components and "
                                      << normals->GetNumberOfTuples() << " tuples; expected 3 and "
                                      << numPoints << ".");
    return 1;
  }

  // Copy to contiguous doubles, check finiteness, normalize the normals.
  std::vector<double> points(static_cast<size_t>(3 * numPoints));
  std::vector<double> unitNormals(static_cast<size_t>(3 * numPoints));
  double bounds[6] = { VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX };
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    double* p = points.data() + 3 * i;
    double* n = unitNormals.data() + 3 * i;
    input->GetPoint(i, p);
    normals->GetTuple(i, n);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      vtkErrorMacro("Point " << i << " has a non-finite coordinate.");
      return 1;
    }
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!std::isfinite(len) || !(len > 1e-12))
    {
      vtkErrorMacro("The normal of point " << i << " is zero or not finite.");
      return 1;
    }
    for (int k = 0; k < 3; ++k)
    {
      n[k] /= len;
      bounds[2 * k] = std::min(bounds[2 * k], p[k]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], p[k]);
    }
  }
  const double extent[3] = { bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] };
  const double diagonal =
    std::sqrt(extent[0] * extent[0] + extent[1] * extent[1] + extent[2] * extent[2]);
  const double maxExtent = std::max(extent[0], std::max(extent[1], extent[2]));
  if (!(diagonal > 0) || !std::isfinite(diagonal))
  {
    vtkErrorMacro("The points' bounding box is degenerate (all points coincide).");
    return 1;
  }
  const std::string farPoints = FarPointsProblem(points, numPoints, diagonal);
  if (!farPoints.empty())
  {
    vtkErrorMacro(<< farPoints);
    return 1;
  }
  this->BoundingBoxDiagonal = diagonal;

  // Step 0: a mesh's faces, sampled between its vertices (inside their bounding box).
  if (this->SampleFaces && input->GetNumberOfPolys() + input->GetNumberOfStrips() > 0)
  {
    const double relative =
      this->FaceSampleSpacing > 0 ? this->FaceSampleSpacing : 0.5 * std::sqrt(this->Tolerance);
    const slimfit::FaceSamples samples = slimfit::SampleFaces(input,
      relative * diagonal,
      std::cos(vtkMath::RadiansFromDegrees(this->SharpAngle)),
      this->MaximumFaceSamples,
      points,
      unitNormals);
    this->NumberOfFaceSamples = samples.Count;
    this->UsedFaceSampleSpacing = samples.Spacing;
    this->NumberOfCreaseFaces = samples.CreaseFaces;
    numPoints += samples.Count;
    if (numPoints >= std::numeric_limits<int32_t>::max())
    {
      vtkErrorMacro("Too many points with the face samples (" << numPoints << ").");
      return 1;
    }
  }
  this->NumberOfFittedPoints = numPoints;
  // A coarse mesh (its faces hold many samples each, exact points on the faces): smaller
  // balls hold. The sampler gives every crease face one sample whatever its size, which is
  // all a dense scan's small triangles get: those are not counted.
  const vtkIdType areaSamples =
    std::max<vtkIdType>(0, this->NumberOfFaceSamples - this->NumberOfCreaseFaces);
  this->UsedMinimumPoints = 4 * areaSamples >= numPoints
    ? static_cast<int>(std::min<vtkIdType>(this->FaceSampledMinimumPoints, numPoints))
    : this->MinimumPoints;

  // The root cube and every point's cell index at the finest level.
  FitContext ctx;
  ctx.Side = maxExtent * (1.0 + 2.0 * this->BoundingBoxPadding);
  for (int k = 0; k < 3; ++k)
  {
    ctx.Origin[k] = 0.5 * (bounds[2 * k] + bounds[2 * k + 1]) - 0.5 * ctx.Side;
  }
  ctx.KeyLevel = std::max(1, this->MaximumDepth);
  std::vector<uint32_t> keys(static_cast<size_t>(3 * numPoints));
  {
    const double divisions = std::ldexp(1.0, ctx.KeyLevel);
    const uint32_t last = (1u << ctx.KeyLevel) - 1u;
    vtkSMPTools::For(0,
      numPoints,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          for (int k = 0; k < 3; ++k)
          {
            const double t = std::floor((points[3 * i + k] - ctx.Origin[k]) / ctx.Side * divisions);
            keys[3 * i + k] = t <= 0 ? 0u : std::min(last, static_cast<uint32_t>(t));
          }
        }
      });
  }
  // Reorder the points along the Morton curve of their finest cells (ties by id, a
  // total order: deterministic), so that the points of a ball sit close in memory.
  std::vector<uint64_t> codes;
  {
    std::vector<std::pair<uint64_t, vtkIdType>> order(static_cast<size_t>(numPoints));
    vtkSMPTools::For(0,
      numPoints,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          order[i] = std::make_pair(MortonIndex::Interleave(&keys[3 * i], ctx.KeyLevel), i);
        }
      });
    vtkSMPTools::Sort(order.begin(), order.end());
    std::vector<double> sortedPoints(points.size());
    std::vector<double> sortedNormals(unitNormals.size());
    std::vector<uint32_t> sortedKeys(keys.size());
    vtkSMPTools::For(0,
      numPoints,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          const vtkIdType from = order[i].second;
          for (int k = 0; k < 3; ++k)
          {
            sortedPoints[3 * i + k] = points[3 * from + k];
            sortedNormals[3 * i + k] = unitNormals[3 * from + k];
            sortedKeys[3 * i + k] = keys[3 * from + k];
          }
        }
      });
    points.swap(sortedPoints);
    unitNormals.swap(sortedNormals);
    keys.swap(sortedKeys);
    codes.resize(static_cast<size_t>(numPoints));
    for (vtkIdType i = 0; i < numPoints; ++i)
    {
      codes[i] = order[i].first;
    }
  }
  MortonIndex index;
  index.Points = points.data();
  index.Codes = codes.data();
  index.NumberOfPoints = numPoints;
  index.KeyLevel = ctx.KeyLevel;
  index.Side = ctx.Side;
  std::copy(ctx.Origin, ctx.Origin + 3, index.Origin);

  ctx.Points = points.data();
  ctx.Normals = unitNormals.data();
  ctx.Keys = keys.data();
  ctx.Index = &index;
  ctx.SupportFactor = this->SupportFactor;
  ctx.MinimumPoints = this->UsedMinimumPoints;
  ctx.MaximumFitPoints = this->MaximumFitPoints;
  ctx.MaximumDepth = this->MaximumDepth;
  ctx.DegreePolicy = this->DegreePolicy;
  ctx.NormalWeight = this->NormalWeight;
  ctx.Regularization = this->Regularization;
  ctx.Tolerance = this->Tolerance * diagonal;
  ctx.StopAtDataResolution = this->StopAtDataResolution;
  ctx.SharpFeatures = this->SharpFeatures && this->DegreePolicy == ADAPTIVE;
  ctx.SharpCosAngle = std::cos(vtkMath::RadiansFromDegrees(this->SharpAngle));
  ctx.SharpPreview = this->SharpPreview;

  // Level by level: fit the cells of a level in parallel, then number the nodes and
  // create the next level's cells serially, in cell order (deterministic ids).
  const double fitShare = this->ComputeBlendedError ? 0.85 : 1.0;
  std::vector<vtkSLIMNode> nodes;
  std::vector<char> isLeaf;
  std::vector<char> isLinear;
  std::vector<char> isSharp;
  std::vector<Cell> cells(1, Cell{ { 0, 0, 0 }, 0, -1 });
  double remaining = 1.0; // share of the points still in active cells
  this->UpdateProgress(0.0);
  for (int level = 0; !cells.empty(); ++level)
  {
    std::vector<CellResult> results(cells.size());
    FitCells functor(ctx, cells, results);
    const vtkIdType numCells = static_cast<vtkIdType>(cells.size());
    for (vtkIdType begin = 0; begin < numCells; begin += CellsPerChunk)
    {
      const vtkIdType end = std::min(numCells, begin + CellsPerChunk);
      vtkSMPTools::For(begin, end, functor);
      // Progress: half by level, half by the share of points finished.
      const double levelDone = (level + static_cast<double>(end) / static_cast<double>(numCells)) /
        (this->MaximumDepth + 1);
      this->UpdateProgress(fitShare * std::min(1.0, 0.5 * levelDone + 0.5 * (1.0 - remaining)));
      if (this->GetAbortExecute())
      {
        vtkWarningMacro("Fit aborted; the output is empty.");
        return 1;
      }
    }
    std::vector<Cell> next;
    vtkIdType stillActive = 0;
    for (size_t i = 0; i < cells.size(); ++i)
    {
      const vtkIdType nodeId = static_cast<vtkIdType>(nodes.size());
      nodes.push_back(results[i].Node);
      isLeaf.push_back(results[i].Subdivide ? 0 : 1);
      isLinear.push_back(results[i].Linear ? 1 : 0);
      isSharp.push_back(results[i].Sharp ? 1 : 0);
      if (!results[i].Subdivide)
      {
        continue;
      }
      stillActive += results[i].PointsInCell;
      for (int octant = 0; octant < 8; ++octant)
      {
        if (results[i].ChildMask & (1u << octant))
        {
          Cell child;
          for (int k = 0; k < 3; ++k)
          {
            child.Index[k] = 2 * cells[i].Index[k] + ((octant >> k) & 1u);
          }
          child.Level = level + 1;
          child.ParentNode = nodeId;
          next.push_back(child);
        }
      }
    }
    this->Depth = level;
    remaining = static_cast<double>(stillActive) / static_cast<double>(numPoints);
    cells.swap(next);
  }

  std::string why;
  vtkSmartPointer<vtkPolyData> tree = vtkSLIMTree::FromNodes(nodes, true, &why);
  if (!tree)
  {
    vtkErrorMacro("Could not build the tree: " << why);
    return 1;
  }
  std::vector<vtkIdType> leaves;
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    if (isLeaf[i])
    {
      leaves.push_back(static_cast<vtkIdType>(i));
      this->NumberOfLinearLeaves += isLinear[i] ? 1 : 0;
      this->NumberOfSharpLeaves += isSharp[i] ? 1 : 0;
    }
    this->NumberOfSharpNodes += isSharp[i] ? 1 : 0;
  }
  this->NumberOfNodes = static_cast<vtkIdType>(nodes.size());
  this->NumberOfLeaves = static_cast<vtkIdType>(leaves.size());

  if (this->ComputeBlendedError)
  {
    std::vector<double> distance;
    BlendedDistances(nodes, leaves, points.data(), numPoints, index, distance);
    double sum2 = 0, maximum = 0;
    vtkIdType counted = 0;
    vtkIdType worst = -1;
    for (vtkIdType p = 0; p < numPoints; ++p)
    {
      const double d = distance[p];
      if (d < 0)
      {
        ++this->BlendedUncoveredPoints;
        continue;
      }
      sum2 += d * d;
      if (worst < 0 || d > maximum)
      {
        maximum = d;
        worst = p;
      }
      this->BlendedPointsAboveTolerance += d > ctx.Tolerance ? 1 : 0;
      ++counted;
    }
    if (worst >= 0)
    {
      std::copy(&points[3 * worst], &points[3 * worst] + 3, this->BlendedWorstPoint);
      this->BlendedWorstPointCause =
        WorstPointCause(nodes, leaves, &points[3 * worst], ctx.Tolerance);
    }
    this->BlendedRMSError = counted > 0 ? std::sqrt(sum2 / static_cast<double>(counted)) : 0.0;
    this->BlendedMaximumError = maximum;
  }
  output->ShallowCopy(tree);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSLIMFitter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaximumDepth: " << this->MaximumDepth << "\n";
  os << indent << "MinimumPoints: " << this->MinimumPoints << "\n";
  os << indent << "FaceSampledMinimumPoints: " << this->FaceSampledMinimumPoints << "\n";
  os << indent << "UsedMinimumPoints: " << this->UsedMinimumPoints << "\n";
  os << indent << "MaximumFitPoints: " << this->MaximumFitPoints << "\n";
  os << indent << "SupportFactor: " << this->SupportFactor << "\n";
  os << indent << "DegreePolicy: " << this->GetDegreePolicyAsString() << "\n";
  os << indent << "NormalWeight: " << this->NormalWeight << "\n";
  os << indent << "Regularization: " << this->Regularization << "\n";
  os << indent << "BoundingBoxPadding: " << this->BoundingBoxPadding << "\n";
  os << indent << "StopAtDataResolution: " << (this->StopAtDataResolution ? "On" : "Off") << "\n";
  os << indent << "SharpFeatures: " << (this->SharpFeatures ? "On" : "Off") << "\n";
  os << indent << "SharpAngle: " << this->SharpAngle << "\n";
  os << indent << "SharpPreview: " << (this->SharpPreview ? "On" : "Off") << "\n";
  os << indent << "NumberOfSharpNodes: " << this->NumberOfSharpNodes << "\n";
  os << indent << "NumberOfSharpLeaves: " << this->NumberOfSharpLeaves << "\n";
  os << indent << "SampleFaces: " << (this->SampleFaces ? "On" : "Off") << "\n";
  os << indent << "FaceSampleSpacing: " << this->FaceSampleSpacing << "\n";
  os << indent << "MaximumFaceSamples: " << this->MaximumFaceSamples << "\n";
  os << indent << "NumberOfFaceSamples: " << this->NumberOfFaceSamples << "\n";
  os << indent << "UsedFaceSampleSpacing: " << this->UsedFaceSampleSpacing << "\n";
  os << indent << "NumberOfCreaseFaces: " << this->NumberOfCreaseFaces << "\n";
  os << indent << "NumberOfFittedPoints: " << this->NumberOfFittedPoints << "\n";
  os << indent << "ComputeBlendedError: " << (this->ComputeBlendedError ? "On" : "Off") << "\n";
  os << indent << "BlendedRMSError: " << this->BlendedRMSError << "\n";
  os << indent << "BlendedMaximumError: " << this->BlendedMaximumError << "\n";
  os << indent << "BlendedUncoveredPoints: " << this->BlendedUncoveredPoints << "\n";
  os << indent << "BoundingBoxDiagonal: " << this->BoundingBoxDiagonal << "\n";
  os << indent << "NumberOfNodes: " << this->NumberOfNodes << "\n";
  os << indent << "NumberOfLeaves: " << this->NumberOfLeaves << "\n";
  os << indent << "NumberOfLinearLeaves: " << this->NumberOfLinearLeaves << "\n";
  os << indent << "Depth: " << this->Depth << "\n";
}
