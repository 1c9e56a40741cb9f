// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMFitter degree policies ("low degree"): Linear gives planes only, Quadratic
// quadrics only, Adaptive planes where they are accurate enough (the flat faces of a
// rounded cube) and quadrics elsewhere, with no more nodes than Quadratic. A plane is
// fitted by one linear node in the schema's convention (local to the centre, f(x) the
// signed distance).
#include "vtkSLIMFitter.h"

#include "slimFitTestShapes.h"
#include "slimTestUtilities.h"

#include "vtkMath.h"

#include <iostream>
#include <string>

namespace
{
using slimtest::Expect;

struct Counts
{
  vtkIdType Nodes = 0;
  vtkIdType Leaves = 0;
  vtkIdType LinearLeaves = 0;   ///< leaves with vtkSLIMQuadric::Degree <= 1
  vtkIdType LinearNodes = 0;    ///< all nodes with degree <= 1
  vtkIdType ReportedLinear = 0; ///< GetNumberOfLinearLeaves()
  double MaxError = 0;          ///< blended, relative to the diagonal
};

Counts Fit(vtkPolyData* cloud, int policy, double tolerance)
{
  vtkNew<vtkSLIMFitter> fitter;
  fitter->SetInputData(cloud);
  fitter->SetTolerance(tolerance);
  fitter->SetDegreePolicy(policy);
  fitter->Update();
  vtkPolyData* tree = fitter->GetOutput();
  Expect(vtkSLIMTree::IsValid(tree),
    std::string("valid tree, policy ") + fitter->GetDegreePolicyAsString() + ": " +
      vtkSLIMTree::Check(tree));
  Counts c;
  c.ReportedLinear = fitter->GetNumberOfLinearLeaves();
  c.MaxError = fitter->GetBlendedMaximumError() / fitter->GetBoundingBoxDiagonal();
  const std::vector<vtkSLIMNode> nodes = vtkSLIMTree::ToNodes(tree);
  std::vector<char> hasChild(nodes.size(), 0);
  for (const vtkSLIMNode& n : nodes)
  {
    if (n.Parent >= 0)
    {
      hasChild[n.Parent] = 1;
    }
  }
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    const bool linear = vtkSLIMQuadric::Degree(nodes[i].Coefficients) <= 1;
    ++c.Nodes;
    c.LinearNodes += linear ? 1 : 0;
    if (!hasChild[i])
    {
      ++c.Leaves;
      c.LinearLeaves += linear ? 1 : 0;
    }
  }
  std::cout << fitter->GetDegreePolicyAsString() << ": " << c.Nodes << " nodes, " << c.Leaves
            << " leaves, " << c.LinearLeaves << " linear leaves, " << c.LinearNodes
            << " linear nodes, blended max error " << c.MaxError << " x diag\n";
  return c;
}
} // namespace

int TestSLIMFitterDegree(int, char*[])
{
  const double tolerance = 1e-3;
  auto cube = slimfittest::Shape::MakeRoundedCube().Cloud(20000, 3);
  const Counts adaptive = Fit(cube, vtkSLIMFitter::ADAPTIVE, tolerance);
  const Counts linear = Fit(cube, vtkSLIMFitter::LINEAR, tolerance);
  const Counts quadratic = Fit(cube, vtkSLIMFitter::QUADRATIC, tolerance);

  Expect(linear.LinearNodes == linear.Nodes, "Linear: every node is a plane");
  Expect(quadratic.LinearNodes == 0, "Quadratic: every node is a quadric");
  Expect(adaptive.LinearLeaves > adaptive.Leaves / 10, "Adaptive: planes on the flat faces");
  Expect(adaptive.LinearLeaves < adaptive.Leaves, "Adaptive: quadrics on the rounded parts");
  Expect(adaptive.ReportedLinear == adaptive.LinearLeaves &&
      linear.ReportedLinear == linear.Leaves && quadratic.ReportedLinear == 0,
    "GetNumberOfLinearLeaves() counts the planar leaves");
  // Adaptive subdivides a cell only where both degrees fail, Quadratic where the quadric
  // fails; planes need much smaller cells on the curved parts.
  Expect(adaptive.Nodes <= quadratic.Nodes, "Adaptive needs no more nodes than Quadratic");
  Expect(linear.Leaves > 2 * adaptive.Leaves, "Linear needs many more leaves");
  Expect(adaptive.MaxError <= 1.5 * tolerance && quadratic.MaxError <= 1.5 * tolerance,
    "Adaptive and Quadratic within the tolerance");

  // A tilted plane patch: one linear root whose polynomial is the signed distance.
  {
    const int n = 2000;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkDoubleArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    double normal[3] = { -0.1, 0.05, 1.0 };
    vtkMath::Normalize(normal);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    for (int i = 0; i < n; ++i)
    {
      const double x = uni(rng), y = uni(rng);
      points->InsertNextPoint(x, y, 0.3 + 0.1 * x - 0.05 * y);
      normals->InsertNextTuple(normal);
    }
    vtkNew<vtkPolyData> plane;
    plane->SetPoints(points);
    plane->GetPointData()->AddArray(normals);
    const Counts c = Fit(plane, vtkSLIMFitter::ADAPTIVE, tolerance);
    Expect(c.Nodes == 1 && c.LinearLeaves == 1, "plane: one linear node");
    vtkNew<vtkSLIMFitter> fitter;
    fitter->SetInputData(plane);
    fitter->Update();
    const std::vector<vtkSLIMNode> nodes = vtkSLIMTree::ToNodes(fitter->GetOutput());
    if (nodes.size() == 1)
    {
      const vtkSLIMNode& root = nodes[0];
      double distance = 0; // signed distance of the centre to the plane
      const double onPlane[3] = { 0, 0, 0.3 };
      for (int k = 0; k < 3; ++k)
      {
        Expect(std::abs(root.Coefficients[6 + k] - normal[k]) < 1e-9, "plane: gradient = normal");
        distance += normal[k] * (root.Center[k] - onPlane[k]);
      }
      Expect(std::abs(root.Coefficients[9] - distance) < 1e-9,
        "plane: a9 = f(centre) = signed distance of the centre");
      Expect(root.Error < 1e-9, "plane: zero error");
    }
  }
  return slimtest::ExitCode();
}
