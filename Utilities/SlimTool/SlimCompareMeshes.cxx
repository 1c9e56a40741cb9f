// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim compare`: the meshes. The marching-cubes mesh of a tree (PolygonizeTree:
// vtkSLIMPolygonizer), the equal-memory mesh of OpenMesh's decimater
// (vtkPolyData <-> OpenMesh::TriMesh in memory; OpenMesh's IO is not used, see
// docs/dependencies.md), bytes in memory and distances to the source mesh.
#include "SlimCompare.h"

#include "SlimMessages.h"

#include "vtkSLIMPolygonizer.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkTriangleFilter.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace slim
{
namespace compare
{
namespace
{
double ArrayBytes(vtkAbstractArray* array)
{
  return array ? double(array->GetNumberOfValues()) * array->GetDataTypeSize() : 0.0;
}

double FieldBytes(vtkFieldData* data)
{
  double bytes = 0;
  for (int i = 0; data && i < data->GetNumberOfArrays(); ++i)
  {
    bytes += ArrayBytes(data->GetAbstractArray(i));
  }
  return bytes;
}

double CellBytes(vtkCellArray* cells)
{
  return cells ? ArrayBytes(cells->GetOffsetsArray()) + ArrayBytes(cells->GetConnectivityArray())
               : 0.0;
}

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;

/// The triangles of `mesh` as an OpenMesh TriMesh (faces OpenMesh refuses as non-manifold
/// are left out and counted in `refused`).
void ToOpenMesh(vtkPolyData* mesh, TriMesh& out, vtkIdType& refused)
{
  std::vector<TriMesh::VertexHandle> handles(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    handles[i] = out.add_vertex(TriMesh::Point(float(p[0]), float(p[1]), float(p[2])));
  }
  refused = 0;
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = mesh->GetPolys();
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(ids);
    if (ids->GetNumberOfIds() != 3)
    {
      ++refused;
      continue;
    }
    if (!out.add_face(handles[ids->GetId(0)], handles[ids->GetId(1)], handles[ids->GetId(2)])
           .is_valid())
    {
      ++refused;
    }
  }
}

vtkSmartPointer<vtkPolyData> FromOpenMesh(TriMesh& mesh)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.n_vertices()));
  for (auto v : mesh.vertices())
  {
    const TriMesh::Point& p = mesh.point(v);
    points->SetPoint(v.idx(), p[0], p[1], p[2]);
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(mesh.n_faces()), 3 * mesh.n_faces());
  for (auto f : mesh.faces())
  {
    vtkIdType ids[3];
    int k = 0;
    for (auto v : mesh.fv_range(f))
    {
      ids[k++] = v.idx();
    }
    polys->InsertNextCell(3, ids);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  return out;
}

/// The mesh decimated to `vertices` vertices (OpenMesh's quadric decimater, no error bound).
vtkSmartPointer<vtkPolyData> Decimate(vtkPolyData* mesh,
  size_t vertices,
  vtkIdType& refused,
  std::string& why)
{
  // Points that coincide exactly (a parametric seam, a scan's duplicates) become one, so
  // that OpenMesh sees the surface connected there rather than as a boundary.
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(mesh);
  clean->SetTolerance(0.0);
  clean->PointMergingOn();
  clean->Update();
  TriMesh om;
  // OpenMesh says "complex edge" on std::cerr for each non-manifold face it refuses: they
  // are counted instead.
  omerr().disable();
  ToOpenMesh(clean->GetOutput(), om, refused);
  omerr().enable();
  if (om.n_faces() == 0)
  {
    why = "OpenMesh took none of the mesh's triangles";
    return nullptr;
  }
  OpenMesh::Decimater::DecimaterT<TriMesh> decimater(om);
  OpenMesh::Decimater::ModQuadricT<TriMesh>::Handle quadric;
  decimater.add(quadric);
  decimater.module(quadric).unset_max_err();
  if (!decimater.initialize())
  {
    why = "OpenMesh's decimater did not initialize";
    return nullptr;
  }
  decimater.decimate_to(vertices);
  om.garbage_collection();
  return WithNormals(FromOpenMesh(om));
}
}

std::string PolygonizerDescription()
{
  return "vtkSLIMPolygonizer (sparse marching cubes of the cells the surface crosses, traced "
         "from the leaves' own zero sets, with the mapper's proximity gate; normals: the "
         "blended gradient), N cells across the diagonal of the leaves' support bounds";
}

vtkSmartPointer<vtkPolyData> PolygonizeTree(vtkPolyData* tree, int cellsAcross, std::string& why)
{
  vtkNew<vtkSLIMPolygonizer> polygonizer;
  vtkNew<MessageCatcher> catcher;
  catcher->Watch(polygonizer);
  polygonizer->SetInputData(tree);
  polygonizer->SetNumberOfCellsAcrossDiagonal(cellsAcross);
  polygonizer->Update();
  vtkSmartPointer<vtkPolyData> mesh = polygonizer->GetOutput();
  if (!catcher->Error.empty() || !mesh || mesh->GetNumberOfPolys() == 0)
  {
    why = !catcher->Error.empty() ? catcher->Error : "the polygonizer gave no triangle";
    return nullptr;
  }
  // The mesh as drawn: points and the polygonizer's normals (no other array counts).
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(mesh->GetPoints());
  out->SetPolys(mesh->GetPolys());
  out->GetPointData()->SetNormals(mesh->GetPointData()->GetNormals());
  return out;
}

double Bytes(vtkPolyData* data)
{
  if (!data)
  {
    return 0.0;
  }
  double bytes = data->GetPoints() ? ArrayBytes(data->GetPoints()->GetData()) : 0.0;
  bytes += FieldBytes(data->GetPointData()) + FieldBytes(data->GetCellData()) +
    FieldBytes(data->GetFieldData());
  bytes += CellBytes(data->GetVerts()) + CellBytes(data->GetLines()) + CellBytes(data->GetPolys()) +
    CellBytes(data->GetStrips());
  return bytes;
}

vtkSmartPointer<vtkPolyData> WithNormals(vtkPolyData* mesh)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(mesh);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(triangles->GetOutputPort());
  normals->SplittingOff();
  normals->ConsistencyOn();
  normals->ComputeCellNormalsOff();
  normals->Update();
  vtkSmartPointer<vtkPolyData> out = normals->GetOutput();
  // Only the geometry and its normals count (and are drawn).
  vtkDataArray* n = out->GetPointData()->GetNormals();
  vtkSmartPointer<vtkDataArray> keep = n;
  out->GetPointData()->Initialize();
  out->GetCellData()->Initialize();
  out->GetFieldData()->Initialize();
  out->GetPointData()->SetNormals(keep);
  return out;
}

vtkSmartPointer<vtkPolyData> DecimateToBytes(vtkPolyData* mesh,
  double targetBytes,
  vtkIdType& refused,
  std::string& why)
{
  const double sourceBytes = Bytes(mesh);
  const vtkIdType n = mesh->GetNumberOfPoints();
  if (n < 4 || sourceBytes <= 0)
  {
    why = "no mesh to decimate";
    return nullptr;
  }
  if (targetBytes >= sourceBytes)
  {
    why = "the mesh already takes fewer bytes than the tree";
    return nullptr;
  }
  // Bytes grow with the vertex count (about two triangles per vertex): aim, measure, aim
  // again from the bytes per vertex of the last result.
  double perVertex = sourceBytes / n;
  vtkSmartPointer<vtkPolyData> best;
  double bestGap = 1e300;
  for (int attempt = 0; attempt < 3; ++attempt)
  {
    const size_t vertices = static_cast<size_t>(std::max(4.0, std::round(targetBytes / perVertex)));
    vtkSmartPointer<vtkPolyData> out = Decimate(mesh, vertices, refused, why);
    if (!out || out->GetNumberOfPoints() == 0)
    {
      return best;
    }
    const double bytes = Bytes(out);
    const double gap = std::abs(bytes - targetBytes) / targetBytes;
    if (gap < bestGap)
    {
      best = out;
      bestGap = gap;
    }
    if (gap < 0.03)
    {
      break;
    }
    perVertex = bytes / out->GetNumberOfPoints();
  }
  return best;
}

}
}
