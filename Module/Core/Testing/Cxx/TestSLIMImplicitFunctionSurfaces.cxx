// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMImplicitFunction on many-node trees: the zero set of a sphere and a torus tree
// lies on the true surface, and marching cubes over a vtkSampleFunction of the bounding
// box gives one clean sheet (no spurious sheets at the inner edge of the supports); with
// OUTSIDE_CLASSIFIED, one closed sheet with the right Euler characteristic at any sampling.
#include "vtkSLIMImplicitFunction.h"

#include "slimSyntheticTrees.h"
#include "slimTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"
#include "vtkSampleFunction.h"

#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <utility>

namespace
{
using slimtest::Expect;

double Diagonal(const double b[6])
{
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

/// Root of F along p + t n, t in [-delta, delta], by bisection; NaN without a bracket.
double RootAlongNormal(vtkSLIMImplicitFunction* f,
  const double p[3],
  const double n[3],
  double delta)
{
  auto at = [&](double t)
  {
    double x[3] = { p[0] + t * n[0], p[1] + t * n[1], p[2] + t * n[2] };
    return f->EvaluateFunction(x);
  };
  double a = -delta, b = delta;
  double fa = at(a), fb = at(b);
  if (!(fa < 0 && fb > 0))
  {
    return std::nan("");
  }
  for (int i = 0; i < 80; ++i)
  {
    const double c = 0.5 * (a + b);
    const double fc = at(c);
    (fc < 0 ? a : b) = c;
    (fc < 0 ? fa : fb) = fc;
  }
  return 0.5 * (a + b);
}

struct ContourStats
{
  vtkIdType Points = 0;
  vtkIdType Triangles = 0;
  vtkIdType Edges = 0;
  vtkIdType OpenEdges = 0; ///< edges not in exactly two triangles
  int Regions = 0;
  double MaxDistance = 0.0; ///< largest |signed distance| of a vertex
  long Euler() const { return static_cast<long>(Points - Edges + Triangles); }
};

/// vtkSampleFunction of f over `box` at res^3 and vtkFlyingEdges3D at 0, measured.
ContourStats Contour(vtkSLIMImplicitFunction* f,
  const double box[6],
  int res,
  const std::function<double(const double*)>& distance)
{
  vtkNew<vtkSampleFunction> sample;
  sample->SetImplicitFunction(f);
  sample->SetModelBounds(box[0], box[1], box[2], box[3], box[4], box[5]);
  sample->SetSampleDimensions(res, res, res);
  sample->ComputeNormalsOff();
  sample->SetOutputScalarTypeToDouble();
  vtkNew<vtkFlyingEdges3D> mc;
  mc->SetInputConnection(sample->GetOutputPort());
  mc->SetValue(0, 0.0);
  mc->ComputeNormalsOff();
  mc->Update();
  vtkPolyData* out = mc->GetOutput();
  ContourStats s;
  s.Points = out->GetNumberOfPoints();
  s.Triangles = out->GetNumberOfPolys();
  for (vtkIdType i = 0; i < s.Points; ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    s.MaxDistance = std::max(s.MaxDistance, std::abs(distance(x)));
  }
  std::map<std::pair<vtkIdType, vtkIdType>, int> edges;
  auto it = vtk::TakeSmartPointer(out->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      const vtkIdType u = ids[k], v = ids[(k + 1) % n];
      ++edges[std::make_pair(std::min(u, v), std::max(u, v))];
    }
  }
  s.Edges = static_cast<vtkIdType>(edges.size());
  for (const auto& e : edges)
  {
    s.OpenEdges += e.second != 2 ? 1 : 0;
  }
  vtkNew<vtkPolyDataConnectivityFilter> conn;
  conn->SetInputData(out);
  conn->SetExtractionModeToAllRegions();
  conn->Update();
  s.Regions = conn->GetNumberOfExtractedRegions();
  std::cout << "  contour " << res << "^3: " << s.Triangles << " triangles, " << s.Regions
            << " region(s), " << s.OpenEdges << " open edges, Euler " << s.Euler()
            << ", max |distance| " << s.MaxDistance << "\n";
  return s;
}

void Pad(const double in[6], double out[6], double fraction)
{
  for (int d = 0; d < 3; ++d)
  {
    const double e = fraction * (in[2 * d + 1] - in[2 * d]);
    out[2 * d] = in[2 * d] - e;
    out[2 * d + 1] = in[2 * d + 1] + e;
  }
}

/// The plain route at several sample counts: one closed sheet with Euler characteristic
/// `euler`, its vertices within a tenth of a sample spacing of the surface.
void CheckRoute(const std::string& what,
  vtkSLIMImplicitFunction* f,
  const std::function<double(const double*)>& distance,
  long euler,
  std::initializer_list<int> resolutions)
{
  double b[6], box[6];
  f->GetSupportBounds(b);
  Pad(b, box, 0.05);
  const double h = f->GetClassificationVoxelSize();
  std::cout << what << ": classification voxel " << h << "\n";
  Expect(h > 0.0, what + ": the classification is built");
  for (int res : resolutions)
  {
    const double spacing = (box[1] - box[0]) / (res - 1);
    const ContourStats s = Contour(f, box, res, distance);
    const std::string at = what + " " + std::to_string(res) + "^3 (spacing " +
      std::to_string(spacing / h) + " classification voxels): ";
    Expect(s.Triangles > 500, at + "a mesh");
    Expect(s.Regions == 1, at + "one piece (" + std::to_string(s.Regions) + ")");
    Expect(s.OpenEdges == 0, at + "closed (" + std::to_string(s.OpenEdges) + " open edges)");
    Expect(s.Euler() == euler, at + "Euler characteristic " + std::to_string(s.Euler()));
    Expect(s.MaxDistance < 0.1 * spacing,
      at + "on the surface (max distance " + std::to_string(s.MaxDistance / spacing) + " spacing)");
  }
}

void TestSphere()
{
  const double o[3] = { 0.3, -0.2, 0.1 };
  const double r = 1.0;
  auto tree = slimtest::MakeSphereTree(1500, o, r, true);
  vtkNew<vtkSLIMImplicitFunction> f;
  f->SetTree(tree);
  double b[6];
  f->GetSupportBounds(b);
  const double tol = 1e-4 * Diagonal(b);
  // Zero set along the normals at points between the node centres.
  const std::vector<double> dirs = slimtest::FibonacciSphere(997);
  double worst = 0.0;
  int missing = 0;
  for (size_t i = 0; i < dirs.size() / 3; ++i)
  {
    const double* n = &dirs[3 * i];
    const double p[3] = { o[0] + r * n[0], o[1] + r * n[1], o[2] + r * n[2] };
    const double t = RootAlongNormal(f, p, n, 0.05);
    missing += std::isnan(t) ? 1 : 0;
    worst = std::isnan(t) ? worst : std::max(worst, std::abs(t));
  }
  std::cout << "sphere (" << f->GetNumberOfSelectedNodes() << " leaves): worst zero-set offset "
            << worst << ", tolerance " << tol << "\n";
  Expect(missing == 0, "sphere: a zero crossing along every normal");
  Expect(worst < tol,
    "sphere: zero set within 1e-4 of the diagonal (worst " + std::to_string(worst) + ")");

  auto dist = [o, r](const double* x)
  {
    return std::sqrt((x[0] - o[0]) * (x[0] - o[0]) + (x[1] - o[1]) * (x[1] - o[1]) +
             (x[2] - o[2]) * (x[2] - o[2])) -
      r;
  };
  double box[6];
  Pad(b, box, 0.05);
  const int res = 40;
  const double voxel = (box[1] - box[0]) / (res - 1);
  const ContourStats s = Contour(f, box, res, dist);
  Expect(s.Points > 1000 && s.Regions == 1 && s.MaxDistance < 0.1 * voxel,
    "sphere: marching cubes gives one sheet on the surface (" + std::to_string(s.Regions) +
      " regions, max distance " + std::to_string(s.MaxDistance) + ", voxel " +
      std::to_string(voxel) + ")");
  // The test can fail: with a constant positive outside value the inner edge of the
  // support shell makes a second sheet.
  f->SetOutsideModeToConstant();
  f->SetOutsideValue(1.0);
  const ContourStats c = Contour(f, box, res, dist);
  Expect(c.Regions >= 2 && c.MaxDistance > 0.5 * voxel,
    "sphere, constant outside value: the spurious inner sheet is there (" +
      std::to_string(c.Regions) + " regions)");
  // OUTSIDE_CLASSIFIED: the enclosed space is negative, the rest positive.
  f->SetOutsideModeToClassified();
  f->BuildIndex();
  const double centre[3] = { o[0], o[1], o[2] };
  const double far[3] = { o[0] + 10.0, o[1], o[2] };
  double value, g[3], w;
  f->Evaluate(centre, value, g, w);
  Expect(value < 0.0 && w == 0.0, "classified: the centre is inside");
  f->Evaluate(far, value, g, w);
  Expect(value > 0.0 && w == 0.0, "classified: far away is outside");
}

void TestTorus()
{
  slimtest::Torus torus;
  torus.Center[0] = 0.1;
  torus.Center[2] = -0.2;
  auto tree = slimtest::MakeTorusTree(torus, 120, 48, true);
  vtkNew<vtkSLIMImplicitFunction> f;
  f->SetTree(tree);
  double b[6];
  f->GetSupportBounds(b);
  const double tol = 1e-4 * Diagonal(b);
  double worst = 0.0;
  int missing = 0;
  for (int i = 0; i < 53; ++i)
  {
    for (int j = 0; j < 29; ++j)
    {
      // Points between the node grid lines.
      const double u = 2 * slimtest::Pi * (i + 0.37) / 53, v = 2 * slimtest::Pi * (j + 0.61) / 29;
      double p[3], n[3];
      torus.Point(u, v, p, n);
      const double t = RootAlongNormal(f, p, n, 0.05);
      missing += std::isnan(t) ? 1 : 0;
      worst = std::isnan(t) ? worst : std::max(worst, std::abs(t));
    }
  }
  std::cout << "torus (" << f->GetNumberOfSelectedNodes() << " leaves): worst zero-set offset "
            << worst << ", tolerance " << tol << "\n";
  Expect(missing == 0, "torus: a zero crossing along every normal");
  Expect(worst < tol,
    "torus: zero set within 1e-4 of the diagonal (worst " + std::to_string(worst) + ", tolerance " +
      std::to_string(tol) + ")");

  auto dist = [&torus](const double* x) { return torus.Distance(x); };
  double box[6];
  Pad(b, box, 0.05);
  const int res = 48;
  const double voxel = (box[1] - box[0]) / (res - 1);
  const ContourStats s = Contour(f, box, res, dist);
  Expect(s.Points > 1000 && s.Regions == 1 && s.MaxDistance < 0.1 * voxel,
    "torus: marching cubes gives one sheet on the surface (" + std::to_string(s.Regions) +
      " regions, max distance " + std::to_string(s.MaxDistance) + ", voxel " +
      std::to_string(voxel) + ")");
  // A coarser cut of the same tree still closes cleanly.
  f->SetNodeSelectionToLevel();
  f->SetLevel(10);
  const ContourStats l = Contour(f, box, res, dist);
  Expect(l.Regions == 1 && l.MaxDistance < 0.5 * voxel,
    "torus level 10: one sheet (" + std::to_string(l.Regions) + " regions, max distance " +
      std::to_string(l.MaxDistance) + ")");
}
// OUTSIDE_CLASSIFIED, the plain VTK route: one closed sheet on the surface at sample
// spacings finer and coarser than the classification's voxel, with and without
// BuildIndex() first (the lazy build from vtkSampleFunction's threads).
void TestSphereClassified()
{
  const double o[3] = { 0.3, -0.2, 0.1 };
  const double r = 1.0;
  auto tree = slimtest::MakeSphereTree(1500, o, r, true);
  auto dist = [o, r](const double* x)
  {
    return std::sqrt((x[0] - o[0]) * (x[0] - o[0]) + (x[1] - o[1]) * (x[1] - o[1]) +
             (x[2] - o[2]) * (x[2] - o[2])) -
      r;
  };
  // Lazily built from vtkSampleFunction's threads first.
  vtkNew<vtkSLIMImplicitFunction> f;
  f->SetTree(tree);
  f->SetOutsideModeToClassified();
  double b[6], box[6];
  f->GetSupportBounds(b); // builds the index, not the classification's use
  Pad(b, box, 0.05);
  f->Modified();
  const ContourStats lazy = Contour(f, box, 48, dist);
  Expect(lazy.Regions == 1 && lazy.OpenEdges == 0,
    "sphere, built from vtkSampleFunction's threads: one closed sheet");
  CheckRoute("sphere", f, dist, 2, { 16, 40, 64 });

  // The side values: the centre inside, far away outside (the nearest node's polynomial,
  // which has the right sign there).
  double value, g[3], w;
  f->Evaluate(o, value, g, w);
  Expect(value < 0.0 && w == 0.0, "sphere: the centre is inside");
  const double far[3] = { o[0] + 10.0, o[1], o[2] };
  f->Evaluate(far, value, g, w);
  Expect(value > 0.0 && w == 0.0, "sphere: far away is outside");
  // Off the surface by a few classification voxels, inside and outside: the sign of the
  // distance everywhere.
  const double h = f->GetClassificationVoxelSize();
  const std::vector<double> dirs = slimtest::FibonacciSphere(400);
  int wrong = 0;
  for (size_t i = 0; i < dirs.size() / 3; ++i)
  {
    for (double t : { -4.0 * h, -2.5 * h, 2.5 * h, 4.0 * h, 0.3 })
    {
      double x[3];
      for (int d = 0; d < 3; ++d)
      {
        x[d] = o[d] + (r + t) * dirs[3 * i + d];
      }
      wrong += (f->EvaluateFunction(x) > 0.0) != (t > 0.0) ? 1 : 0;
    }
  }
  Expect(wrong == 0,
    "sphere: F has the sign of the distance off the surface (" + std::to_string(wrong) + " wrong)");
}

void TestTorusClassified()
{
  slimtest::Torus torus;
  torus.Center[0] = 0.1;
  torus.Center[2] = -0.2;
  auto tree = slimtest::MakeTorusTree(torus, 120, 48, true);
  auto dist = [&torus](const double* x) { return torus.Distance(x); };
  vtkNew<vtkSLIMImplicitFunction> f;
  f->SetTree(tree);
  f->SetOutsideModeToClassified();
  f->BuildIndex();
  CheckRoute("torus", f, dist, 0, { 24, 48, 80 });
  // The hole of the torus is outside, the tube's core inside.
  double value, g[3], w;
  f->Evaluate(torus.Center, value, g, w);
  Expect(value > 0.0, "torus: the centre of the hole is outside");
  double core[3] = { torus.Center[0] + torus.R, torus.Center[1], torus.Center[2] };
  Expect(f->EvaluateFunction(core) < 0.0, "torus: the tube's core is inside");
}
} // namespace

int TestSLIMImplicitFunctionSurfaces(int, char*[])
{
  TestSphere();
  TestTorus();
  TestSphereClassified();
  TestTorusClassified();
  return slimtest::ExitCode();
}
