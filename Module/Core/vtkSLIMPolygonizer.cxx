// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMPolygonizer.h"

#include "vtkSLIMImplicitFunction.h"
#include "vtkSLIMPolygonizerPasses.h"
#include "vtkSLIMSupportIndex.h"
#include "vtkSLIMTree.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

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
using namespace vtkSLIMPolygonizerPasses;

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
  if (f)
  {
    vtkSetObjectBodyMacro(ImplicitFunction, vtkSLIMImplicitFunction, f);
  }
  else
  {
    vtkErrorMacro("SetImplicitFunction: null; kept the current implicit function");
  }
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
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    const vtkSLIMBlendNode& n = nodes[i];
    const double r = index.GetRadius(i);
    for (int d = 0; d < 3; ++d)
    {
      support[2 * d] = std::min(support[2 * d], n.C[d] - r);
      support[2 * d + 1] = std::max(support[2 * d + 1], n.C[d] + r);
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
  const double listBound = BlockListBound(index, grid);
  const auto refuse = [this, h](double bytes)
  {
    std::ostringstream os;
    os.precision(4);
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

  // PASS 1: the blocks met by the blend spheres, and the estimate of the mesh they can hold.
  const std::vector<std::uint64_t> keys = ListBlocks(index, grid);
  const vtkIdType numBlocks = static_cast<vtkIdType>(keys.size());
  this->LastNumberOfBlocks = numBlocks;

  // Memory check 2: the mesh of the listed blocks.
  this->LastMemoryEstimate = numBlocks * EstimatedBytesPerBlock();
  if (this->LastMemoryEstimate > budget)
  {
    refuse(this->LastMemoryEstimate);
    return 1;
  }
  this->UpdateProgress(0.05);

  // PASS 2: the crossed cells, traced from the nodes' own zero sets (with the gate), or
  // every cell of the listed blocks (without it: the sheets the gate removes have no
  // seed); then the edge-vertex table, the vertices, normals and the gate.
  const vtkSLIMPolygonizerPasses::Progress progress = [this](double fraction)
  {
    if (fraction >= 0.0)
    {
      this->UpdateProgress(0.05 + 0.9 * fraction);
    }
    return !this->GetAbortExecute();
  };
  Mesh mesh;
  std::vector<CellsResult> results;
  BlockNodeLists lists;
  if (this->ProximityGate)
  {
    std::vector<CrossedCell> cells;
    double needed = 0.0;
    if (!TraceSurface(index, grid, budget, progress, 0.5, cells, mesh, needed, &lists))
    {
      if (needed > budget)
      {
        refuse(needed);
      }
      return 1;
    }
    MarchCells(grid, cells, results);
  }
  else if (!MarchBlocks(index, grid, keys, progress, 0.85, results, mesh))
  {
    return 1;
  }
  if (!BuildMesh(index,
        grid,
        results,
        this->ProximityGate,
        this->ProximityFactor,
        f->GetTreeOriented(),
        progress,
        this->ProximityGate ? 0.5 : 0.85,
        mesh,
        this->ProximityGate ? &lists : nullptr))
  {
    return 1;
  }
  this->LastNumberOfSamples = mesh.NumberOfSamples;
  this->LastNumberOfBlocks = mesh.NumberOfBlocks;
  std::vector<vtkIdType>& corners = mesh.Corners;
  const std::vector<unsigned char>& keep = mesh.Keep;
  const vtkIdType numEdges = static_cast<vtkIdType>(keep.size());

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
      std::copy_n(&mesh.Points[3 * v], 3, pOut + 3 * newId[v]);
      std::copy_n(&mesh.Normals[3 * v], 3, nOut + 3 * newId[v]);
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
