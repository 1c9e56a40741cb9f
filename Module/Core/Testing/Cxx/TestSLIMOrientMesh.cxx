// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMOrientMesh on small meshes built here: a cube as given, with two faces reversed,
// inside out (with and without OutwardCheck), an open sheet, a Moebius strip (not
// orientable), three triangles on one edge (non-manifold) and an unused vertex.
#include "vtkSLIMOrientMesh.h"

#include "slimTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using slimtest::Expect;

vtkSmartPointer<vtkPolyData> MakeMesh(const std::vector<double>& xyz,
  const std::vector<std::vector<vtkIdType>>& faces)
{
  vtkNew<vtkPoints> points;
  for (size_t i = 0; i + 2 < xyz.size(); i += 3)
  {
    points->InsertNextPoint(xyz[i], xyz[i + 1], xyz[i + 2]);
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& face : faces)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(face.size()), face.data());
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

// The unit cube, vertex x + 2y + 4z at (x, y, z), faces counter-clockwise from outside.
vtkSmartPointer<vtkPolyData> Cube(const std::vector<int>& reversed = {})
{
  std::vector<double> xyz;
  for (int i = 0; i < 8; ++i)
  {
    xyz.insert(xyz.end(), { double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1) });
  }
  std::vector<std::vector<vtkIdType>> faces = {
    { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 }
  };
  for (const int f : reversed)
  {
    faces[f] = { faces[f][3], faces[f][2], faces[f][1], faces[f][0] };
  }
  return MakeMesh(xyz, faces);
}

struct Run
{
  vtkNew<vtkSLIMOrientMesh> Filter;
  vtkNew<vtkTest::ErrorObserver> Observer;
  vtkPolyData* Output = nullptr;
  Run(vtkPolyData* input, bool outward = true)
  {
    this->Filter->AddObserver(vtkCommand::WarningEvent, this->Observer);
    this->Filter->AddObserver(vtkCommand::ErrorEvent, this->Observer);
    this->Filter->SetOutwardCheck(outward);
    this->Filter->SetInputData(input);
    this->Filter->Update();
    this->Output = this->Filter->GetOutput();
  }
  vtkDataArray* Normals() const { return this->Output->GetPointData()->GetNormals(); }
  // Sign of the smallest dot of a vertex normal with the direction from the centre.
  double MinAway(const double centre[3]) const
  {
    double m = 1.0;
    for (vtkIdType i = 0; this->Normals() && i < this->Output->GetNumberOfPoints(); ++i)
    {
      double p[3], n[3];
      this->Output->GetPoint(i, p);
      this->Normals()->GetTuple(i, n);
      const double d[3] = { p[0] - centre[0], p[1] - centre[1], p[2] - centre[2] };
      const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      m = std::min(m, (n[0] * d[0] + n[1] * d[1] + n[2] * d[2]) / len);
    }
    return m;
  }
};

const double CubeCentre[3] = { 0.5, 0.5, 0.5 };

void TestCube()
{
  {
    Run r(Cube());
    Expect(r.Filter->GetOrientable() && r.Filter->GetNumberOfInconsistentEdges() == 0 &&
        r.Filter->GetNumberOfReorientedFaces() == 0 &&
        r.Filter->GetNumberOfComponentsFlippedOutward() == 0,
      "cube: nothing to repair");
    Expect(r.Filter->GetNumberOfComponents() == 1 && r.Filter->GetNumberOfClosedComponents() == 1 &&
        r.Filter->GetNumberOfBoundaryEdges() == 0,
      "cube: one closed component");
    Expect(
      r.Output->GetNumberOfPolys() == 6 && r.Output->GetNumberOfPoints() == 8, "cube: 6 faces");
    Expect(r.Normals() && std::fabs(r.MinAway(CubeCentre) - 1.0) < 1e-12,
      "cube: vertex normals point away from the centre");
    Expect(!r.Observer->GetWarning(), "cube: no warning");
  }
  {
    Run r(Cube({ 1, 3 })); // top and +y faces reversed: they share an edge
    Expect(
      r.Filter->GetNumberOfInconsistentEdges() == 6, "two reversed faces: 6 inconsistent edges");
    Expect(r.Filter->GetNumberOfReorientedFaces() == 2, "two reversed faces: reversed back");
    Expect(r.MinAway(CubeCentre) > 0.99, "two reversed faces: outward");
  }
  {
    Run r(Cube({ 0, 1, 2, 3, 4, 5 }));
    Expect(r.Filter->GetNumberOfComponentsFlippedOutward() == 1, "inside out: flipped outward");
    Expect(r.MinAway(CubeCentre) > 0.99, "inside out: outward");
    Run kept(Cube({ 0, 1, 2, 3, 4, 5 }), false);
    Expect(
      kept.Filter->GetNumberOfComponentsFlippedOutward() == 0 && kept.MinAway(CubeCentre) < -0.99,
      "inside out, OutwardCheck off: left inward");
  }
}

void TestSheetAndMoebius()
{
  // A 3 x 3 grid of quads in z = 0: open, 12 boundary edges, normals +z as given.
  std::vector<double> xyz;
  for (int j = 0; j < 4; ++j)
  {
    for (int i = 0; i < 4; ++i)
    {
      xyz.insert(xyz.end(), { double(i), double(j), 0.0 });
    }
  }
  std::vector<std::vector<vtkIdType>> quads;
  for (int j = 0; j < 3; ++j)
  {
    for (int i = 0; i < 3; ++i)
    {
      const vtkIdType a = 4 * j + i;
      quads.push_back({ a, a + 1, a + 5, a + 4 });
    }
  }
  Run sheet(MakeMesh(xyz, quads));
  Expect(sheet.Filter->GetNumberOfBoundaryEdges() == 12 &&
      sheet.Filter->GetNumberOfClosedComponents() == 0,
    "sheet: open");
  double n[3];
  sheet.Normals()->GetTuple(5, n);
  Expect(std::fabs(n[2] - 1.0) < 1e-12, "sheet: +z normals kept");

  // A Moebius strip of 12 quads: the faces cannot agree.
  const int segments = 12;
  const double pi = 3.14159265358979323846;
  xyz.clear();
  for (int i = 0; i < segments; ++i)
  {
    const double u = 2 * pi * i / segments;
    for (const double v : { 0.3, -0.3 })
    {
      xyz.insert(xyz.end(),
        { (1 + v * std::cos(u / 2)) * std::cos(u),
          (1 + v * std::cos(u / 2)) * std::sin(u),
          v * std::sin(u / 2) });
    }
  }
  std::vector<std::vector<vtkIdType>> strip;
  for (int i = 0; i + 1 < segments; ++i)
  {
    strip.push_back({ 2 * i, 2 * i + 1, 2 * i + 3, 2 * i + 2 });
  }
  strip.push_back({ 2 * segments - 2, 2 * segments - 1, 0, 1 }); // the half twist
  Run moebius(MakeMesh(xyz, strip));
  Expect(!moebius.Filter->GetOrientable(), "Moebius: not orientable");
  Expect(moebius.Observer->GetWarningMessage().find("cannot be oriented") != std::string::npos,
    "Moebius: warning");
  Expect(!moebius.Normals() && moebius.Output->GetNumberOfPolys() == segments,
    "Moebius: faces passed, no normals");
}

void TestNonManifold()
{
  // Three triangles on the edge 0-1, and vertex 5 used by none.
  const std::vector<double> xyz = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 5, 5, 5 };
  Run r(MakeMesh(xyz, { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } }));
  Expect(r.Filter->GetNumberOfNonManifoldEdges() == 1, "fin: one non-manifold edge");
  Expect(r.Filter->GetNumberOfUnreliableVertices() == 3, "fin: 2 edge vertices and 1 unused");
  double n[3];
  for (const vtkIdType v : { 0, 1, 5 })
  {
    r.Normals()->GetTuple(v, n);
    Expect(n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0, "fin: zero normal at " + std::to_string(v));
  }
  r.Normals()->GetTuple(4, n);
  Expect(std::fabs(std::fabs(n[1]) - 1.0) < 1e-12, "fin: the others have their face's normal");
  std::ostringstream print;
  r.Filter->PrintSelf(print, vtkIndent());
  Expect(print.str().find("NumberOfUnreliableVertices: 3") != std::string::npos &&
      print.str().find("Orientable: On") != std::string::npos,
    "PrintSelf");
}
} // namespace

int TestSLIMOrientMesh(int, char*[])
{
  TestCube();
  TestSheetAndMoebius();
  TestNonManifold();
  return slimtest::ExitCode();
}
