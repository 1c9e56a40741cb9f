// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMFitter::FaceSampledMinimumPoints on a generated coarse CAD-like mesh (no shared
// data): a slab with a small step on top (2% of the diagonal high, as featuretype's), a few
// large triangles with their face normals. Its face samples are almost all of the fitted
// points, so the fit's balls hold 8 points (UsedMinimumPoints), and the Taubin distance of
// the fitted blend at points drawn on the true faces (own seed) must be well below the fit
// with 15 (FaceSampledMinimumPoints = MinimumPoints, the fit before). Inputs without face
// samples (the same points without faces, SampleFaces off) keep MinimumPoints.
#include "vtkSLIMFitter.h"
#include "vtkSLIMImplicitFunction.h"

#include "slimTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

namespace
{
using slimtest::Expect;
using Vec = std::array<double, 3>;
// Measured (2026-12-17): q99 0.00035 x diagonal with 8 points per ball (607 nodes), 0.00144
// with 15 (574 nodes): bounds 0.0006 and half the fit with 15.
constexpr double StepQ99 = 6e-4;
constexpr double StepRatio = 0.5;

struct Quad
{
  Vec Corner, U, V, Normal; // Corner + s U + t V, s and t in [0, 1]
};

// The slab [0,2]x[0,1]x[0,0.5] and the step [0,1]x[0,1]x[0.5,0.55] on it: a closed surface
// (the slab's top only where the step leaves it exposed).
std::vector<Quad> StepFaces()
{
  const double h = 0.5, s = 0.55;
  return {
    { { 0, 0, 0 }, { 0, 1, 0 }, { 2, 0, 0 }, { 0, 0, -1 } },     // bottom
    { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 0, h }, { 0, -1, 0 } },     // slab front
    { { 0, 1, 0 }, { 0, 0, h }, { 2, 0, 0 }, { 0, 1, 0 } },      // slab back
    { { 0, 0, 0 }, { 0, 0, h }, { 0, 1, 0 }, { -1, 0, 0 } },     // slab left
    { { 2, 0, 0 }, { 0, 1, 0 }, { 0, 0, h }, { 1, 0, 0 } },      // slab right
    { { 1, 0, h }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } },      // tread below
    { { 0, 0, h }, { 1, 0, 0 }, { 0, 0, s - h }, { 0, -1, 0 } }, // step front
    { { 0, 1, h }, { 0, 0, s - h }, { 1, 0, 0 }, { 0, 1, 0 } },  // step back
    { { 0, 0, h }, { 0, 0, s - h }, { 0, 1, 0 }, { -1, 0, 0 } }, // step left
    { { 1, 0, h }, { 0, 1, 0 }, { 0, 0, s - h }, { 1, 0, 0 } },  // riser
    { { 0, 0, s }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } },      // tread above
  };
}

/// Two triangles per face, each face with its own four vertices and its normal.
vtkNew<vtkPolyData> StepMesh(bool withFaces)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkCellArray> polys;
  for (const Quad& q : StepFaces())
  {
    const vtkIdType first = points->GetNumberOfPoints();
    for (int k = 0; k < 4; ++k)
    {
      const double a = (k == 1 || k == 2) ? 1.0 : 0.0, b = (k >= 2) ? 1.0 : 0.0;
      points->InsertNextPoint(q.Corner[0] + a * q.U[0] + b * q.V[0],
        q.Corner[1] + a * q.U[1] + b * q.V[1],
        q.Corner[2] + a * q.U[2] + b * q.V[2]);
      normals->InsertNextTuple(q.Normal.data());
    }
    const vtkIdType t0[3] = { first, first + 1, first + 2 };
    const vtkIdType t1[3] = { first, first + 2, first + 3 };
    polys->InsertNextCell(3, t0);
    polys->InsertNextCell(3, t1);
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->GetPointData()->SetNormals(normals);
  if (withFaces)
  {
    mesh->SetPolys(polys);
  }
  return mesh;
}

/// Points on the true faces, area-weighted, from a fixed seed.
std::vector<Vec> Truth(int count)
{
  const std::vector<Quad> faces = StepFaces();
  std::vector<double> areas;
  for (const Quad& q : faces)
  {
    const Vec c = { q.U[1] * q.V[2] - q.U[2] * q.V[1],
      q.U[2] * q.V[0] - q.U[0] * q.V[2],
      q.U[0] * q.V[1] - q.U[1] * q.V[0] };
    areas.push_back(std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]));
  }
  std::mt19937 random(20261217);
  std::discrete_distribution<int> pick(areas.begin(), areas.end());
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<Vec> out;
  for (int i = 0; i < count; ++i)
  {
    const Quad& q = faces[pick(random)];
    const double a = uniform(random), b = uniform(random);
    out.push_back({ q.Corner[0] + a * q.U[0] + b * q.V[0],
      q.Corner[1] + a * q.U[1] + b * q.V[1],
      q.Corner[2] + a * q.U[2] + b * q.V[2] });
  }
  return out;
}

struct Fit
{
  int MinimumPoints = 0;
  vtkIdType Nodes = 0;
  double Q99 = 0; // x diagonal
};

Fit FitStep(vtkPolyData* input, int faceSampledMinimum, bool sampleFaces = true)
{
  vtkNew<vtkSLIMFitter> fitter;
  fitter->SetInputData(input);
  fitter->SetFaceSampledMinimumPoints(faceSampledMinimum);
  fitter->SetSampleFaces(sampleFaces);
  fitter->ComputeBlendedErrorOff();
  fitter->Update();
  Fit f;
  f.MinimumPoints = fitter->GetUsedMinimumPoints();
  f.Nodes = fitter->GetNumberOfNodes();
  vtkNew<vtkSLIMImplicitFunction> implicit;
  implicit->SetTree(fitter->GetOutput());
  implicit->BuildIndex();
  std::vector<double> distances;
  for (const Vec& p : Truth(20000))
  {
    double value = 0, g[3] = { 0, 0, 0 };
    implicit->EvaluateWithGradient(p.data(), value, g);
    const double n = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    distances.push_back(n > 0 ? std::fabs(value) / n / fitter->GetBoundingBoxDiagonal() : 1.0);
  }
  std::sort(distances.begin(), distances.end());
  f.Q99 = distances[static_cast<size_t>(0.99 * static_cast<double>(distances.size() - 1))];
  return f;
}
} // namespace

int TestSLIMFitterCoarseMesh(int, char*[])
{
  vtkNew<vtkSLIMFitter> defaults;
  Expect(defaults->GetFaceSampledMinimumPoints() == 8, "FaceSampledMinimumPoints defaults to 8");
  Expect(defaults->GetUsedMinimumPoints() == 0, "UsedMinimumPoints is 0 before an execution");

  vtkNew<vtkPolyData> mesh = StepMesh(true);
  const Fit eight = FitStep(mesh, 8);
  const Fit fifteen = FitStep(mesh, 15);
  std::cout << "step mesh (44 vertices): q99 x diagonal with 8 points per ball " << eight.Q99
            << " (" << eight.Nodes << " nodes), with 15 " << fifteen.Q99 << " (" << fifteen.Nodes
            << " nodes)\n";
  Expect(eight.MinimumPoints == 8, "a coarse mesh's fit uses FaceSampledMinimumPoints");
  Expect(fifteen.MinimumPoints == 15, "FaceSampledMinimumPoints 15 gives 15");
  Expect(eight.Q99 <= StepQ99 && eight.Q99 <= StepRatio * fifteen.Q99,
    "8 points per ball fit the coarse mesh's step closer than 15");

  // No face samples: MinimumPoints, whatever FaceSampledMinimumPoints says.
  vtkNew<vtkPolyData> cloud = StepMesh(false);
  const Fit cloudFit = FitStep(cloud, 8);
  Expect(cloudFit.MinimumPoints == 15, "a point cloud keeps MinimumPoints");
  const Fit vertices = FitStep(mesh, 8, false);
  Expect(vertices.MinimumPoints == 15, "a mesh fitted from its vertices keeps MinimumPoints");
  return slimtest::ExitCode();
}
