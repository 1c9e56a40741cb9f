// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMFitter on analytic shapes sampled with exact normals: the leaves' blend must
// lie within 1e-4 of the bounding-box diagonal of the true surface (Taubin distance at
// fresh samples of it), be negative inside and positive outside, have |grad F| ~ 1,
// and the tree must be valid and sparse.
#include "vtkSLIMFitter.h"

#include "slimFitTestShapes.h"
#include "slimTestUtilities.h"

#include <iostream>
#include <string>

namespace
{
using slimtest::Expect;

void CheckShape(const std::string& name,
  const slimfittest::Shape& shape,
  int count,
  double tolerance,
  vtkIdType maxLeaves,
  double minGradient,
  double maxGradient)
{
  auto cloud = shape.Cloud(count, 7);
  vtkNew<vtkSLIMFitter> fitter;
  fitter->SetInputData(cloud);
  fitter->SetTolerance(tolerance);
  fitter->Update();
  vtkPolyData* tree = fitter->GetOutput();
  const std::string problem = vtkSLIMTree::Check(tree);
  Expect(problem.empty(), name + ": valid tree: " + problem);
  if (!problem.empty())
  {
    return;
  }
  const double diag = fitter->GetBoundingBoxDiagonal();
  const vtkIdType nodes = vtkSLIMTree::GetNumberOfNodes(tree);
  const vtkIdType leaves = vtkSLIMTree::GetNumberOfLeaves(tree);
  Expect(nodes == fitter->GetNumberOfNodes() && leaves == fitter->GetNumberOfLeaves(),
    name + ": counts agree with the tree");
  Expect(vtkSLIMTree::IsOriented(tree), name + ": oriented flag");

  slimfittest::LeafBlend blend(tree);
  const slimfittest::SurfaceReport r =
    slimfittest::MeasureSurface(blend, shape, 5000, 99, 0.01 * diag);
  // Spurious sheets: the sign of F anywhere in the supports, away from the surface.
  double box[6];
  cloud->GetBounds(box);
  for (int k = 0; k < 3; ++k)
  {
    box[2 * k] -= 0.1 * diag;
    box[2 * k + 1] += 0.1 * diag;
  }
  int tested = 0;
  const int wrongVolume =
    slimfittest::CountWrongSigns(blend, shape, box, 0.02 * diag, 20000, 5, tested);
  std::cout << name << ": " << count << " points, " << nodes << " nodes, " << leaves << " leaves ("
            << fitter->GetNumberOfLinearLeaves() << " linear), depth " << fitter->GetDepth()
            << "; input points: RMS " << fitter->GetBlendedRMSError() / diag << ", max "
            << fitter->GetBlendedMaximumError() / diag << " x diag; true surface: RMS "
            << r.RMSTaubin / diag << ", max " << r.MaxTaubin / diag << " x diag, |grad F| in ["
            << r.MinGradient << ", " << r.MaxGradient << "], uncovered " << r.Uncovered
            << ", wrong signs " << r.WrongInside << " in / " << r.WrongOutside
            << " out; wrong signs in the supports " << wrongVolume << " of " << tested << "\n";

  Expect(fitter->GetBlendedMaximumError() <= tolerance * diag * 1.5,
    name + ": blended error at the input points within the tolerance");
  Expect(fitter->GetBlendedUncoveredPoints() == 0, name + ": every input point covered");
  Expect(r.Uncovered == 0, name + ": the true surface is covered by the leaves");
  Expect(r.MaxTaubin <= 1e-4 * diag, name + ": zero set within 1e-4 diag of the surface");
  Expect(r.WrongInside == 0 && r.WrongOutside == 0, name + ": F < 0 inside, F > 0 outside");
  Expect(tested > 1000 && wrongVolume == 0, name + ": no spurious sheet in the supports");
  Expect(r.MinGradient > minGradient && r.MaxGradient < maxGradient,
    name + ": |grad F| ~ 1 on the surface");
  Expect(leaves <= maxLeaves, name + ": sparse (at most " + std::to_string(maxLeaves) + " leaves)");
  Expect(leaves * 5 < count, name + ": far fewer leaves than points");

  // The node errors are the fits' Taubin distances: every leaf within tolerance.
  for (const vtkSLIMNode& leaf : blend.Leaves)
  {
    if (leaf.Error > tolerance * diag)
    {
      Expect(false, name + ": a leaf's error exceeds the tolerance");
      break;
    }
  }
}
} // namespace

int TestSLIMFitterShapes(int, char*[])
{
  // Quadrics are represented exactly: one node suffices (the fit's constraint fixes the
  // mean normal derivative only, so an ellipsoid's |grad F| follows its quadric).
  CheckShape("sphere", slimfittest::Shape::MakeSphere(), 20000, 1e-4, 1, 0.99, 1.01);
  CheckShape("ellipsoid", slimfittest::Shape::MakeEllipsoid(), 20000, 1e-4, 1, 0.5, 2.0);
  // A torus is quartic: adaptive quadrics.
  CheckShape("torus", slimfittest::Shape::MakeTorus(), 40000, 1e-4, 6000, 0.95, 1.05);
  return slimtest::ExitCode();
}
