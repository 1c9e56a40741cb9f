// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMImplicitFunction on many-node trees: the zero set of a sphere and a torus tree
// lies on the true surface, and marching cubes over a vtkSampleFunction of the bounding
// box gives one clean sheet (no spurious sheets at the inner edge of the supports).
#include "vtkSLIMImplicitFunction.h"

#include "slimSyntheticTrees.h"
#include "slimTestUtilities.h"

#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"
#include "vtkSampleFunction.h"

#include <cmath>
#include <functional>
#include <iostream>
#include <string>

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
  double MaxDistance = 0.0; ///< largest |signed distance| of a contour point
  int Regions = 0;
};

ContourStats Contour(vtkSLIMImplicitFunction* f,
  const double bounds[6],
  int res,
  const std::function<double(const double*)>& distance)
{
  vtkNew<vtkSampleFunction> sample;
  sample->SetImplicitFunction(f);
  sample->SetModelBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
  sample->SetSampleDimensions(res, res, res);
  sample->ComputeNormalsOff();
  sample->SetOutputScalarTypeToDouble();
  vtkNew<vtkFlyingEdges3D> mc;
  mc->SetInputConnection(sample->GetOutputPort());
  mc->SetValue(0, 0.0);
  mc->ComputeNormalsOff();
  vtkNew<vtkPolyDataConnectivityFilter> conn;
  conn->SetInputConnection(mc->GetOutputPort());
  conn->SetExtractionModeToAllRegions();
  conn->Update();
  ContourStats s;
  vtkPolyData* out = mc->GetOutput();
  s.Points = out->GetNumberOfPoints();
  for (vtkIdType i = 0; i < s.Points; ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    s.MaxDistance = std::max(s.MaxDistance, std::abs(distance(x)));
  }
  s.Regions = conn->GetNumberOfExtractedRegions();
  std::cout << "  contour " << res << "^3: " << s.Points << " points, " << s.Regions
            << " region(s), max |distance| " << s.MaxDistance << "\n";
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
} // namespace

int TestSLIMImplicitFunctionSurfaces(int, char*[])
{
  TestSphere();
  TestTorus();
  return slimtest::ExitCode();
}
