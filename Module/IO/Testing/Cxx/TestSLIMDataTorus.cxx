// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The repository's Data/torus.xyz and Data/torus.vtp (Data/generate.py) read as the
// examples read them: the points lie on the torus with its outward normals, and the tree
// is a valid, oriented fit whose zero set is that torus, with the right sign on both
// sides. (Data/generate.py --check keeps the files what the generator writes today.)
#include "vtkSLIMImplicitFunction.h"
#include "vtkSLIMNormalEstimation.h"
#include "vtkSLIMPointCloudReader.h"
#include "vtkSLIMReader.h"
#include "vtkSLIMTree.h"

#include "slimSyntheticTrees.h"
#include "slimTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
using slimtest::Expect;

void TestDataTorus(const std::string& points, const std::string& treeFile)
{
  vtkNew<vtkSLIMPointCloudReader> cloudReader;
  cloudReader->SetFileName(points.c_str());
  cloudReader->Update();
  vtkPolyData* cloud = cloudReader->GetOutput();
  vtkDataArray* normals = cloud->GetPointData()->GetNormals();
  Expect(cloud->GetNumberOfPoints() == 2000 && normals, "torus.xyz: 2,000 oriented points");
  Expect(cloudReader->GetNormalEstimation()->GetUsedNormalSource() ==
      vtkSLIMNormalEstimation::NORMALS_FROM_INPUT,
    "torus.xyz: the normals come from the file");

  vtkNew<vtkSLIMReader> reader;
  reader->SetFileName(treeFile.c_str());
  reader->Update();
  vtkPolyData* tree = reader->GetOutput();
  Expect(vtkSLIMTree::Check(tree).empty(), "torus.vtp: valid tree: " + vtkSLIMTree::Check(tree));
  Expect(vtkSLIMTree::IsOriented(tree), "torus.vtp: oriented");
  Expect(reader->GetNumberOfNodes() == 780 && reader->GetNumberOfLeaves() == 560,
    "torus.vtp: 780 nodes, 560 leaves (Data/README.md)");
  if (!normals || tree->GetNumberOfPoints() == 0)
  {
    return;
  }

  slimtest::Torus torus;
  torus.R = 1.0;
  torus.r = 0.35;
  vtkNew<vtkSLIMImplicitFunction> blend;
  blend->SetTree(tree);
  const double diagonal = std::sqrt(2.7 * 2.7 * 2 + 0.7 * 0.7); // the cloud's bounding box
  double worstPoint = 0.0, worstNormal = 0.0, worstTaubin = 0.0;
  vtkIdType wrongSigns = 0;
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    double p[3], n[3], g[3];
    cloud->GetPoint(i, p);
    normals->GetTuple(i, n);
    worstPoint = std::max(worstPoint, std::abs(torus.Distance(p)));
    // The distance's gradient: from the tube's core circle to p.
    const double rho = std::hypot(p[0], p[1]);
    double q[3] = { p[0] - p[0] / rho, p[1] - p[1] / rho, p[2] };
    const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    worstNormal = std::max(worstNormal, 1.0 - (q[0] * n[0] + q[1] * n[1] + q[2] * n[2]) / len);
    const double f = blend->EvaluateFunction(p);
    blend->EvaluateGradient(p, g);
    const double gradient = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    worstTaubin = std::max(worstTaubin, std::abs(f) / gradient);
    double inside[3], outside[3];
    for (int k = 0; k < 3; ++k)
    {
      inside[k] = p[k] - 0.05 * n[k];
      outside[k] = p[k] + 0.05 * n[k];
    }
    wrongSigns += (blend->EvaluateFunction(inside) < 0 ? 0 : 1) +
      (blend->EvaluateFunction(outside) > 0 ? 0 : 1);
  }
  Expect(worstPoint < 1e-6, "torus.xyz: points on the torus (" + std::to_string(worstPoint) + ")");
  Expect(worstNormal < 1e-10, "torus.xyz: outward unit normals");
  Expect(worstTaubin < 1e-3 * diagonal,
    "torus.vtp: |F| / |grad F| within the fit tolerance at the points (" +
      std::to_string(worstTaubin / diagonal) + " x diagonal)");
  Expect(wrongSigns == 0,
    "torus.vtp: F < 0 inside and > 0 outside, 0.05 from the points (" + std::to_string(wrongSigns) +
      " wrong)");
}
} // namespace

int TestSLIMDataTorus(int, char*[])
{
  const std::string points = slimtest::DataFile("torus.xyz");
  const std::string tree = slimtest::DataFile("torus.vtp");
  if (points.empty() || tree.empty())
  {
    return 1;
  }
  TestDataTorus(points, tree);
  return slimtest::ExitCode();
}
