// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The normal policy of vtkSLIMNormalEstimation (NormalSource): mesh normals of an inside-out
// cube, given normals of a sphere that point inward or have random signs, Auto on bare
// points, and the errors of sources the input cannot serve.
#include "vtkSLIMNormalEstimation.h"

#include "slimTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <string>

namespace
{
using slimtest::Expect;

// n points on the unit sphere (Fibonacci), with normals sign * p where the sign is +1,
// -1, or random (signs = 0).
vtkSmartPointer<vtkPolyData> Sphere(int n, int signs, bool normals = true)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> given;
  given->SetName("Normals");
  given->SetNumberOfComponents(3);
  uint64_t state = 11;
  for (int i = 0; i < n; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double r = std::sqrt(1.0 - z * z), phi = 2.399963229728653 * i;
    const double p[3] = { r * std::cos(phi), r * std::sin(phi), z };
    points->InsertNextPoint(p);
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double s = signs ? signs : ((state >> 63) ? -1.0 : 1.0);
    given->InsertNextTuple3(s * p[0], s * p[1], s * p[2]);
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  if (normals)
  {
    cloud->GetPointData()->SetNormals(given);
  }
  return cloud;
}

struct Run
{
  vtkNew<vtkSLIMNormalEstimation> Filter;
  vtkNew<vtkTest::ErrorObserver> Observer;
  Run(vtkPolyData* input, int source)
  {
    this->Filter->AddObserver(vtkCommand::WarningEvent, this->Observer);
    this->Filter->AddObserver(vtkCommand::ErrorEvent, this->Observer);
    this->Filter->SetNormalSource(source);
    this->Filter->SetInputData(input);
    this->Filter->Update();
  }
  vtkPolyData* Output() { return this->Filter->GetOutput(); }
  // Smallest n . (p - centre) / |p - centre| over the output.
  double MinAway(const double centre[3])
  {
    double m = 1.0;
    vtkDataArray* normals = this->Output()->GetPointData()->GetNormals();
    for (vtkIdType i = 0; normals && i < this->Output()->GetNumberOfPoints(); ++i)
    {
      double p[3], nr[3];
      this->Output()->GetPoint(i, p);
      normals->GetTuple(i, nr);
      const double d[3] = { p[0] - centre[0], p[1] - centre[1], p[2] - centre[2] };
      const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      m = std::min(m, (nr[0] * d[0] + nr[1] * d[1] + nr[2] * d[2]) / len);
    }
    return normals ? m : -2.0;
  }
};
} // namespace

int TestSLIMNormalEstimationSources(int, char*[])
{
  const double origin[3] = { 0.0, 0.0, 0.0 };
  const double cubeCentre[3] = { 0.5, 0.5, 0.5 };

  // FromMesh: the inside-out unit cube comes out with outward vertex normals.
  {
    vtkNew<vtkPoints> points;
    for (int i = 0; i < 8; ++i)
    {
      points->InsertNextPoint(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    }
    vtkNew<vtkCellArray> polys;
    const vtkIdType faces[6][4] = {
      { 1, 3, 2, 0 }, { 6, 7, 5, 4 }, { 4, 5, 1, 0 }, { 3, 7, 6, 2 }, { 2, 6, 4, 0 }, { 5, 7, 3, 1 }
    }; // all clockwise from outside
    for (const auto& face : faces)
    {
      polys->InsertNextCell(4, face);
    }
    vtkNew<vtkPolyData> cube;
    cube->SetPoints(points);
    cube->SetPolys(polys);
    Run r(cube, vtkSLIMNormalEstimation::NORMALS_FROM_MESH);
    Expect(r.Filter->GetUsedNormalSource() == vtkSLIMNormalEstimation::NORMALS_FROM_MESH &&
        r.Filter->GetNormalsFlippedOutward(),
      "cube: mesh normals, turned outward");
    Expect(r.Output()->GetNumberOfPoints() == 8 && r.MinAway(cubeCentre) > 0.99, "cube: outward");
    Expect(r.Filter->GetNumberOfBoundaryEdges() == 0 && r.Filter->GetNumberOfEstimatedPoints() == 0,
      "cube: closed, nothing estimated");
    Run automatic(cube, vtkSLIMNormalEstimation::NORMALS_AUTO);
    Expect(automatic.Filter->GetUsedNormalSource() == vtkSLIMNormalEstimation::NORMALS_FROM_MESH,
      "cube, Auto: mesh normals");
  }

  // FromInput: inward normals of a closed sphere are flipped; random signs re-oriented.
  {
    Run inward(Sphere(2000, -1), vtkSLIMNormalEstimation::NORMALS_FROM_INPUT);
    Expect(inward.Filter->GetNormalsFlippedOutward() &&
        inward.Filter->GetInputNormalsDisagreement() > 0.99 && inward.MinAway(origin) > 0.9999,
      "inward sphere: flipped outward");
    Expect(inward.Observer->GetWarningMessage().find("point inward") != std::string::npos,
      "inward sphere: warning");
    Run random(Sphere(2000, 0), vtkSLIMNormalEstimation::NORMALS_FROM_INPUT);
    Expect(random.Filter->GetInputNormalsReoriented() && random.MinAway(origin) > 0.9999,
      "random signs: re-oriented, directions kept");
    Run never(Sphere(2000, 0), vtkSLIMNormalEstimation::NORMALS_FROM_INPUT);
    never.Filter->SetReorientInputNormalsToNever();
    never.Filter->Update();
    Expect(!never.Filter->GetInputNormalsReoriented() && never.MinAway(origin) < -0.9999 &&
        never.Filter->GetInputNormalsDisagreement() == -1.0,
      "random signs, Never: as given");
    Run good(Sphere(2000, 1), vtkSLIMNormalEstimation::NORMALS_AUTO);
    Expect(good.Filter->GetUsedNormalSource() == vtkSLIMNormalEstimation::NORMALS_FROM_INPUT &&
        !good.Observer->GetWarning() && good.Filter->GetInputNormalsDisagreement() == 0.0,
      "outward sphere, Auto: taken, no warning");
  }

  // Auto without normals or faces: estimated, with a warning; a non-finite point removed.
  {
    vtkSmartPointer<vtkPolyData> bare = Sphere(2000, 1, false);
    bare->GetPoints()->SetPoint(7, std::numeric_limits<double>::quiet_NaN(), 0, 0);
    Run r(bare, vtkSLIMNormalEstimation::NORMALS_AUTO);
    Expect(r.Filter->GetUsedNormalSource() == vtkSLIMNormalEstimation::NORMALS_ESTIMATE &&
        r.Observer->GetWarningMessage().find("estimating") != std::string::npos,
      "bare points, Auto: estimated with a warning");
    Expect(r.Output()->GetNumberOfPoints() == 1999 && r.Filter->GetNumberOfRemovedPoints() == 1 &&
        r.Observer->GetWarningMessage().find("Removed 1 of 2000") != std::string::npos,
      "bare points: the NaN point removed");
    Expect(r.MinAway(origin) > 0.99, "bare points: outward");
  }

  // Sources the input cannot serve.
  {
    Run noFaces(Sphere(100, 1), vtkSLIMNormalEstimation::NORMALS_FROM_MESH);
    Expect(noFaces.Observer->GetErrorMessage().find("no polygons") != std::string::npos &&
        noFaces.Output()->GetNumberOfPoints() == 0,
      "FromMesh without polygons: error");
    Run noNormals(Sphere(100, 1, false), vtkSLIMNormalEstimation::NORMALS_FROM_INPUT);
    Expect(noNormals.Observer->GetErrorMessage().find("no 3-component point normals") !=
          std::string::npos &&
        noNormals.Output()->GetNumberOfPoints() == 0,
      "FromInput without normals: error");
  }

  return slimtest::ExitCode();
}
