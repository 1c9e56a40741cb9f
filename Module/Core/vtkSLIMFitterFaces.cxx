// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMFitterFaces.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataPointSampler.h"
#include "vtkPolygon.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
/// The mesh to sample: the input's points and unit normals, and its triangles (its
/// polygons and strips through vtkTriangleFilter) of at least `minimumArea`, each crease
/// triangle on copies of its corners that carry its face normal (so that the sampler's
/// interpolation gives that normal everywhere on it).
vtkSmartPointer<vtkPolyData> SamplingMesh(vtkPolyData* mesh,
  double creaseCosine,
  double minimumArea,
  const std::vector<double>& points,
  const std::vector<double>& normals,
  vtkIdType& creaseFaces,
  double& sampledArea)
{
  const vtkIdType numPoints = mesh->GetNumberOfPoints();
  vtkNew<vtkPoints> xyz;
  xyz->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> n;
  n->SetName("Normals");
  n->SetNumberOfComponents(3);
  xyz->Allocate(numPoints);
  n->Allocate(3 * numPoints);
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    xyz->InsertNextPoint(&points[3 * i]);
    n->InsertNextTuple(&normals[3 * i]);
  }
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> corners;
  creaseFaces = 0;
  sampledArea = 0;
  vtkNew<vtkPolyData> faces;
  faces->SetPoints(mesh->GetPoints());
  faces->SetPolys(mesh->GetPolys());
  faces->SetStrips(mesh->GetStrips());
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(faces);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  auto it = vtk::TakeSmartPointer(triangles->GetOutput()->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(size, ids);
    if (size < 3)
    {
      continue;
    }
    double face[3] = { 0, 0, 0 };
    const double area = vtkPolygon::ComputeArea(xyz, static_cast<int>(size), ids, face);
    double sum[3] = { 0, 0, 0 };
    for (vtkIdType c = 0; c < size; ++c)
    {
      for (int k = 0; k < 3; ++k)
      {
        sum[k] += normals[3 * ids[c] + k];
      }
    }
    const double len = std::sqrt(face[0] * face[0] + face[1] * face[1] + face[2] * face[2]);
    if (!(len > 0.5)) // ComputeArea leaves a degenerate face's normal at zero
    {
      continue;
    }
    // The file's winding may disagree with the oriented vertex normals: follow those.
    const double sign = (face[0] * sum[0] + face[1] * sum[1] + face[2] * sum[2]) < 0 ? -1.0 : 1.0;
    bool crease = false;
    for (vtkIdType c = 0; c < size && !crease; ++c)
    {
      const double* nc = &normals[3 * ids[c]];
      crease = sign * (face[0] * nc[0] + face[1] * nc[1] + face[2] * nc[2]) < creaseCosine;
    }
    if (!crease)
    {
      if (area >= minimumArea) // else about no sample expected: its vertices sample it
      {
        polys->InsertNextCell(size, ids);
        sampledArea += area;
      }
      continue;
    }
    ++creaseFaces;
    sampledArea += area;
    const double oriented[3] = { sign * face[0], sign * face[1], sign * face[2] };
    corners->SetNumberOfIds(size);
    for (vtkIdType c = 0; c < size; ++c)
    {
      corners->SetId(c, xyz->InsertNextPoint(xyz->GetPoint(ids[c])));
      n->InsertNextTuple(oriented);
    }
    polys->InsertNextCell(corners);
  }
  vtkNew<vtkPolyData> out;
  out->SetPoints(xyz);
  out->GetPointData()->SetNormals(n);
  out->SetPolys(polys);
  return out;
}
} // namespace

slimfit::FaceSamples slimfit::SampleFaces(vtkPolyData* mesh,
  double spacing,
  double creaseCosine,
  vtkIdType maximumSamples,
  std::vector<double>& points,
  std::vector<double>& normals)
{
  FaceSamples result;
  if (!mesh || !(spacing > 0) || mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0)
  {
    return result;
  }
  // The random mode gives a face about 2 area / spacing^2 points but at least one: faces
  // below half a spacing squared (dense scans' triangles) are left to their vertices.
  double area = 0;
  vtkSmartPointer<vtkPolyData> sampling = SamplingMesh(
    mesh, creaseCosine, 0.5 * spacing * spacing, points, normals, result.CreaseFaces, area);
  // Bound the count before sampling (a tiny spacing would ask the sampler for more points
  // than memory holds): about 2 area / spacing^2, and at least one per crease triangle.
  const double expected = 2.0 * area / (spacing * spacing);
  const double room = static_cast<double>(
    maximumSamples - std::min(maximumSamples, static_cast<vtkIdType>(result.CreaseFaces)));
  if (!(expected <= room))
  {
    spacing *= std::sqrt(expected / std::max(1.0, room));
  }
  vtkNew<vtkPolyDataPointSampler> sampler;
  sampler->SetInputData(sampling);
  // Random mode: about 2 area / spacing^2 points per face whatever its shape (the regular
  // mode's grid follows two edges, and gave CAD meshes' skinny triangles up to 12 times
  // that: 77,063 points on featuretype.stl against 6,497 for its area), from the sampler's
  // own seeded sequence, hence the same points at every run.
  sampler->SetPointGenerationModeToRandom();
  sampler->GenerateVertexPointsOff(); // the vertices are in `points` already
  sampler->GenerateEdgePointsOff();   // the interior points reach the edges
  sampler->GenerateInteriorPointsOn();
  sampler->GenerateVerticesOff();
  sampler->InterpolatePointDataOn();
  vtkPolyData* out = nullptr;
  for (int attempt = 0; attempt < 8; ++attempt)
  {
    sampler->SetDistance(spacing);
    sampler->Update();
    out = sampler->GetOutput();
    if (out->GetNumberOfPoints() <= maximumSamples)
    {
      break;
    }
    spacing *= 1.05 *
      std::sqrt(
        static_cast<double>(out->GetNumberOfPoints()) / static_cast<double>(maximumSamples));
    out = nullptr;
  }
  vtkDataArray* interpolated = out ? out->GetPointData()->GetNormals() : nullptr;
  if (!out || !interpolated || out->GetNumberOfPoints() == 0)
  {
    return result;
  }
  result.Spacing = spacing;
  const vtkIdType count = out->GetNumberOfPoints();
  points.reserve(points.size() + 3 * count);
  normals.reserve(normals.size() + 3 * count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    double p[3], nn[3];
    out->GetPoint(i, p);
    interpolated->GetTuple(i, nn);
    const double len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
    if (!(len > 1e-6) || !std::isfinite(len)) // opposite corner normals: no direction
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      points.push_back(p[k]);
      normals.push_back(nn[k] / len);
    }
    ++result.Count;
  }
  return result;
}
