// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMTorusSource: points on the torus with exact outward unit normals, area-uniform
// random sampling, the staggered grid, bumps, noise along the normals, determinism by
// seed, and bad radii.
#include "vtkSLIMTorusSource.h"

#include "slimSyntheticTrees.h"
#include "slimTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
using slimtest::Expect;

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The output's structure: double points, unit "Normals" (active), one vertex per point.
void ExpectWellFormed(vtkPolyData* out, vtkIdType count, const std::string& what)
{
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  Expect(out->GetNumberOfPoints() == count,
    what + ": " + std::to_string(count) + " points, got " +
      std::to_string(out->GetNumberOfPoints()));
  Expect(
    out->GetPoints() && out->GetPoints()->GetDataType() == VTK_DOUBLE, what + ": double points");
  Expect(normals && std::string(normals->GetName()) == "Normals" &&
      normals->GetNumberOfComponents() == 3 && normals->GetNumberOfTuples() == count,
    what + ": active 3-component Normals, one per point");
  Expect(out->GetNumberOfVerts() == count && out->GetNumberOfCells() == count,
    what + ": one vertex cell per point");
}

// Plain torus: every point on the surface, its normal the gradient of the distance.
void TestRandom()
{
  vtkNew<vtkSLIMTorusSource> source;
  Expect(source->GetMajorRadius() == 1.0 && source->GetMinorRadius() == 0.35 &&
      source->GetNumberOfPoints() == 20000 &&
      source->GetSampling() == vtkSLIMTorusSource::SAMPLING_RANDOM,
    "defaults: R 1, r 0.35, 20000 random points");
  source->Update();
  vtkPolyData* out = source->GetOutput();
  ExpectWellFormed(out, 20000, "random");
  slimtest::Torus torus;
  torus.R = 1.0;
  torus.r = 0.35;
  double worstDistance = 0.0, worstNormal = 0.0, meanCos = 0.0;
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3], n[3];
    out->GetPoint(i, p);
    normals->GetTuple(i, n);
    worstDistance = std::max(worstDistance, std::abs(torus.Distance(p)));
    // The distance's gradient: from the tube's core circle to p.
    const double rho = std::hypot(p[0], p[1]);
    const double q[3] = { p[0] - p[0] / rho, p[1] - p[1] / rho, p[2] };
    const double len = std::sqrt(Dot(q, q));
    const double g[3] = { q[0] / len, q[1] / len, q[2] / len };
    worstNormal = std::max(worstNormal, 1.0 - Dot(g, n));
    meanCos += (rho - 1.0) / 0.35; // cos v
  }
  meanCos /= out->GetNumberOfPoints();
  Expect(worstDistance < 1e-12, "random: on the torus (" + std::to_string(worstDistance) + ")");
  Expect(worstNormal < 1e-12, "random: exact outward unit normals");
  // Uniform in area: density of v proportional to R + r cos v, so E[cos v] = r / (2 R).
  Expect(std::abs(meanCos - 0.175) < 0.015,
    "random: area-uniform, mean cos v " + std::to_string(meanCos) + " (0.175 expected)");

  // Determinism: the same seed gives the same points, another seed others.
  vtkNew<vtkSLIMTorusSource> again;
  again->Update();
  vtkNew<vtkSLIMTorusSource> other;
  other->SetSeed(2);
  other->Update();
  double p[3], q[3], r[3];
  out->GetPoint(12345, p);
  again->GetOutput()->GetPoint(12345, q);
  other->GetOutput()->GetPoint(12345, r);
  Expect(p[0] == q[0] && p[1] == q[1] && p[2] == q[2], "random: same seed, same points");
  Expect(p[0] != r[0] || p[1] != r[1] || p[2] != r[2], "random: another seed, other points");
}

// Noise moves each point of the noise-free cloud along its normal.
void TestNoise()
{
  vtkNew<vtkSLIMTorusSource> clean;
  clean->SetNumberOfPoints(5000);
  clean->Update();
  vtkNew<vtkSLIMTorusSource> noisy;
  noisy->SetNumberOfPoints(5000);
  noisy->SetNoise(0.01);
  noisy->Update();
  double sum2 = 0.0, worstAcross = 0.0;
  for (vtkIdType i = 0; i < 5000; ++i)
  {
    double a[3], b[3], n[3];
    clean->GetOutput()->GetPoint(i, a);
    noisy->GetOutput()->GetPoint(i, b);
    clean->GetOutput()->GetPointData()->GetNormals()->GetTuple(i, n);
    const double d[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double along = Dot(d, n);
    sum2 += along * along;
    const double across[3] = {
      d[1] * n[2] - d[2] * n[1], d[2] * n[0] - d[0] * n[2], d[0] * n[1] - d[1] * n[0]
    };
    worstAcross = std::max(worstAcross, std::sqrt(Dot(across, across)));
  }
  const double sigma = std::sqrt(sum2 / 5000);
  Expect(std::abs(sigma - 0.01) < 0.001,
    "noise: offsets of standard deviation 0.01 (" + std::to_string(sigma) + ")");
  Expect(worstAcross < 1e-14, "noise: offsets along the normals only");
}

// Grid with bumps: about N points, normals orthogonal to the surface's tangents.
void TestGridBumps()
{
  vtkNew<vtkSLIMTorusSource> source;
  source->SetSamplingToGrid();
  source->SetMinorRadius(0.4);
  source->SetNumberOfPoints(30000);
  source->SetBumpAmplitude(0.12);
  source->SetDetailAmplitude(0.02);
  source->Update();
  // nv = round(sqrt(30000 * 0.4)) = 110, nu = 30000 / 110 = 272.
  ExpectWellFormed(source->GetOutput(), 110 * 272, "grid");
  double worstTangent = 0.0, worstUnit = 0.0, worstPoint = 0.0;
  const double h = 1e-6;
  for (int k = 0; k < 200; ++k)
  {
    const double u = 0.37 * k, v = 0.61 * k + 0.2;
    double p[3], n[3], pu0[3], pu1[3], pv0[3], pv1[3], unused[3];
    source->EvaluateSurface(u, v, p, n);
    source->EvaluateSurface(u - h, v, pu0, unused);
    source->EvaluateSurface(u + h, v, pu1, unused);
    source->EvaluateSurface(u, v - h, pv0, unused);
    source->EvaluateSurface(u, v + h, pv1, unused);
    const double du[3] = { pu1[0] - pu0[0], pu1[1] - pu0[1], pu1[2] - pu0[2] };
    const double dv[3] = { pv1[0] - pv0[0], pv1[1] - pv0[1], pv1[2] - pv0[2] };
    worstTangent = std::max({ worstTangent,
      std::abs(Dot(du, n)) / std::sqrt(Dot(du, du)),
      std::abs(Dot(dv, n)) / std::sqrt(Dot(dv, dv)) });
    worstUnit = std::max(worstUnit, std::abs(Dot(n, n) - 1.0));
    // Outward: away from the tube's core circle.
    const double core[3] = { std::cos(u), std::sin(u), 0.0 };
    const double out[3] = { p[0] - core[0], p[1] - core[1], p[2] };
    Expect(Dot(out, n) > 0, "grid: outward normal at sample " + std::to_string(k));
  }
  // Grid point (i, j) = (3, 5): u = 2 pi (3 + 1/2) / 272, v = 2 pi 5.5 / 110.
  double p[3], n[3], q[3];
  source->EvaluateSurface(2 * slimtest::Pi * 3.5 / 272, 2 * slimtest::Pi * 5.5 / 110, p, n);
  source->GetOutput()->GetPoint(3 * 110 + 5, q);
  worstPoint = std::max({ std::abs(p[0] - q[0]), std::abs(p[1] - q[1]), std::abs(p[2] - q[2]) });
  Expect(worstTangent < 1e-8,
    "grid: normals orthogonal to the tangents (" + std::to_string(worstTangent) + ")");
  Expect(worstUnit < 1e-14, "grid: unit normals");
  Expect(worstPoint == 0.0, "grid: staggered rows (odd rings shifted by half a step)");
}

void ExpectError(vtkSLIMTorusSource* source, const std::string& fragment, const std::string& what)
{
  vtkNew<vtkTest::ErrorObserver> errors;
  source->AddObserver(vtkCommand::ErrorEvent, errors);
  source->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  source->Update();
  Expect(errors->GetError() && errors->GetErrorMessage().find(fragment) != std::string::npos,
    what + ": an error naming '" + fragment + "', got: " + errors->GetErrorMessage());
  Expect(source->GetOutput()->GetNumberOfPoints() == 0, what + ": empty output");
}

void TestBadInput()
{
  vtkNew<vtkSLIMTorusSource> fat;
  fat->SetMinorRadius(1.5);
  ExpectError(fat, "MinorRadius", "tube wider than the ring");
  vtkNew<vtkSLIMTorusSource> bumps;
  bumps->SetBumpAmplitude(0.5);
  bumps->SetDetailAmplitude(0.5);
  ExpectError(bumps, "BumpAmplitude + DetailAmplitude", "bumps that close the tube");
}
} // namespace

int TestSLIMTorusSource(int, char*[])
{
  TestRandom();
  TestNoise();
  TestGridBumps();
  TestBadInput();
  return slimtest::ExitCode();
}
