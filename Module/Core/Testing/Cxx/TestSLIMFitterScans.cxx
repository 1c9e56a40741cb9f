// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMFitter on real scans (../shared/data/models, skipped when absent): the RMS
// Taubin distance of the input points to the leaves' blend is within the tolerance,
// the tree is valid and sparse, interior nodes carry their own fits (errors that shrink
// towards the leaves), and vtkSLIMImplicitFunction evaluates the same blend.
#include "vtkSLIMFitter.h"
#include "vtkSLIMImplicitFunction.h"

#include "slimFitTestShapes.h"
#include "slimTestUtilities.h"

#include "vtkDataArray.h"

#include <chrono>
#include <iostream>
#include <string>

namespace
{
using slimtest::Expect;

void CheckScan(const std::string& path, double tolerance, double maxLeafShare)
{
  auto cloud = slimfittest::ReadXYZ(path);
  Expect(cloud && cloud->GetNumberOfPoints() > 1000, path + ": read");
  if (!cloud)
  {
    return;
  }
  vtkNew<vtkSLIMFitter> fitter;
  fitter->SetInputData(cloud);
  fitter->SetTolerance(tolerance);
  const auto start = std::chrono::steady_clock::now();
  fitter->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkPolyData* tree = fitter->GetOutput();
  Expect(vtkSLIMTree::IsValid(tree), path + ": valid tree: " + vtkSLIMTree::Check(tree));
  const double diag = fitter->GetBoundingBoxDiagonal();
  const vtkIdType points = cloud->GetNumberOfPoints();
  const vtkIdType leaves = vtkSLIMTree::GetNumberOfLeaves(tree);
  std::cout << path << ": " << points << " points, tolerance " << tolerance << ": "
            << vtkSLIMTree::GetNumberOfNodes(tree) << " nodes, " << leaves << " leaves ("
            << fitter->GetNumberOfLinearLeaves() << " linear), depth " << fitter->GetDepth()
            << ", blended RMS " << fitter->GetBlendedRMSError() / diag << " max "
            << fitter->GetBlendedMaximumError() / diag << " x diag, " << seconds << " s\n";
  Expect(fitter->GetBlendedRMSError() <= tolerance * diag, path + ": RMS within the tolerance");
  Expect(fitter->GetBlendedUncoveredPoints() == 0, path + ": every point covered");
  Expect(leaves < maxLeafShare * points, path + ": sparse");

  // Interior nodes keep their own fits: the root's error is the largest, and the mean
  // error falls level by level towards the leaves.
  vtkDataArray* error = tree->GetPointData()->GetArray(vtkSLIMTree::ErrorArrayName());
  vtkDataArray* level = tree->GetPointData()->GetArray(vtkSLIMTree::LevelArrayName());
  std::vector<double> sum(fitter->GetDepth() + 1, 0.0);
  std::vector<int> count(fitter->GetDepth() + 1, 0);
  for (vtkIdType i = 0; i < tree->GetNumberOfPoints(); ++i)
  {
    const int l = static_cast<int>(level->GetComponent(i, 0));
    sum[l] += error->GetComponent(i, 0);
    ++count[l];
  }
  Expect(sum[0] / count[0] > 10 * tolerance * diag, path + ": the root is a coarse fit");
  Expect(sum[2] / count[2] < sum[0] / count[0] && sum.back() / count.back() < sum[2] / count[2],
    path + ": errors fall towards the leaves");

  // The implicit function blends the same way: its Taubin distances at the input points
  // give the same RMS.
  vtkNew<vtkSLIMImplicitFunction> implicit;
  implicit->SetTree(tree);
  implicit->BuildIndex();
  double sum2 = 0;
  for (vtkIdType i = 0; i < points; ++i)
  {
    double p[3], value, g[3], w;
    cloud->GetPoint(i, p);
    implicit->Evaluate(p, value, g, w);
    const double t = std::abs(value) / std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    sum2 += t * t;
  }
  const double rms = std::sqrt(sum2 / points);
  Expect(std::abs(rms - fitter->GetBlendedRMSError()) <= 1e-9 * diag,
    path + ": vtkSLIMImplicitFunction gives the same RMS (" + std::to_string(rms / diag) + ")");
}
} // namespace

int TestSLIMFitterScans(int, char*[])
{
  const std::string bunny = slimtest::SharedFile("data/models/bunny_pts.xyz");
  const std::string armadillo = slimtest::SharedFile("data/models/armadillo_pts.xyz");
  if (bunny.empty() || armadillo.empty())
  {
    return slimtest::SkipReturnCode;
  }
  CheckScan(bunny, 1e-3, 0.4);
  // 12k points only: at 1e-3 most of the armadillo is fitted at the sampling resolution.
  CheckScan(armadillo, 1e-3, 0.8);
  CheckScan(armadillo, 5e-3, 0.4);
  return slimtest::ExitCode();
}
