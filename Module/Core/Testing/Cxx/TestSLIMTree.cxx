// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMTree: breadth-first construction, the schema checks and the error messages.
#include "vtkSLIMTree.h"

#include "slimTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

namespace
{
using slimtest::Expect;

void ExpectProblem(vtkPolyData* tree, const std::string& fragment, const std::string& what)
{
  const std::string problem = vtkSLIMTree::Check(tree);
  Expect(problem.find(fragment) != std::string::npos,
    what + ": expected a problem containing '" + fragment + "', got '" + problem + "'");
}

// Nodes given children-first: 0,1 children of 3; 2 child of 4; 3,4 children of root 5;
// 6 a second root.
std::vector<vtkSLIMNode> MakeNodes()
{
  std::vector<vtkSLIMNode> nodes(7);
  const vtkIdType parents[7] = { 3, 3, 4, 5, 5, -1, -1 };
  for (int i = 0; i < 7; ++i)
  {
    nodes[i].Center[0] = i;
    nodes[i].Radius = 1.0 + i;
    nodes[i].Coefficients[6] = 1.0;
    nodes[i].Coefficients[9] = -0.01 * i;
    nodes[i].Parent = parents[i];
    nodes[i].Error = 0.1 * i;
  }
  return nodes;
}
} // namespace

int TestSLIMTree(int, char*[])
{
  std::vector<vtkIdType> newIds;
  std::string why;
  auto tree = vtkSLIMTree::FromNodes(MakeNodes(), true, &why, &newIds);
  Expect(tree != nullptr, "FromNodes: " + why);
  if (!tree)
  {
    return 1;
  }
  Expect(vtkSLIMTree::Check(tree).empty(), "valid tree: " + vtkSLIMTree::Check(tree));
  Expect(vtkSLIMTree::GetNumberOfNodes(tree) == 7, "7 nodes");
  Expect(vtkSLIMTree::GetNumberOfLeaves(tree) == 4, "4 leaves (0, 1, 2 and root 6)");
  Expect(vtkSLIMTree::GetNumberOfRoots(tree) == 2, "2 roots");
  Expect(vtkSLIMTree::GetMaximumLevel(tree) == 2, "max level 2");
  Expect(vtkSLIMTree::IsOriented(tree), "oriented flag");
  // Breadth first: roots 5, 6 first, then 3, 4, then 0, 1, 2.
  const vtkIdType expected[7] = { 4, 5, 6, 2, 3, 0, 1 };
  for (int i = 0; i < 7; ++i)
  {
    Expect(newIds[i] == expected[i], "new id of node " + std::to_string(i));
  }
  // Round trip of the node data.
  auto nodes = vtkSLIMTree::ToNodes(tree);
  Expect(nodes.size() == 7, "ToNodes size");
  Expect(nodes[newIds[2]].Radius == 3.0 && nodes[newIds[2]].Parent == newIds[4],
    "node 2 keeps radius and parent");
  vtkNew<vtkIdList> leaves;
  vtkSLIMTree::GetLeaves(tree, leaves);
  Expect(leaves->GetNumberOfIds() == 4 && leaves->GetId(0) == 1, "leaf ids");

  // The surface bounds are the leaves' supports: a huge root does not count.
  {
    auto big = MakeNodes();
    big[5].Radius = 100.0;
    auto bigTree = vtkSLIMTree::FromNodes(big, true, &why);
    double bounds[6];
    vtkSLIMTree::GetSurfaceBounds(bigTree, bounds);
    // Leaves: x 0 (R 1), 1 (R 2), 2 (R 3), 6 (R 7).
    Expect(bounds[0] == -1.0 && bounds[1] == 13.0 && bounds[2] == -7.0 && bounds[3] == 7.0 &&
        bounds[4] == -7.0 && bounds[5] == 7.0,
      "surface bounds are the leaves' supports");
    vtkSLIMTree::GetSurfaceBounds(nullptr, bounds);
    Expect(!vtkMath::AreBoundsInitialized(bounds), "no tree: uninitialized bounds");
  }

  // Cycles and bad parents are refused with the node named.
  auto cyclic = MakeNodes();
  cyclic[5].Parent = 0; // 5 -> 0 -> 3 -> 5
  Expect(!vtkSLIMTree::FromNodes(cyclic, true, &why), "cycle rejected");
  Expect(why.find("cycle") != std::string::npos, "cycle message: " + why);
  auto badParent = MakeNodes();
  badParent[2].Parent = 99;
  Expect(!vtkSLIMTree::FromNodes(badParent, true, &why), "bad parent rejected");
  Expect(why.find("node 2") != std::string::npos, "bad parent message: " + why);
  Expect(!vtkSLIMTree::FromNodes({}, true, &why), "zero nodes rejected");

  // Check() names the node and the problem.
  ExpectProblem(nullptr, "null", "null tree");
  {
    vtkNew<vtkPolyData> copy;
    copy->DeepCopy(tree);
    copy->GetPointData()->GetArray("Radius")->SetComponent(3, 0, -1.0);
    ExpectProblem(copy, "node 3: radius", "negative radius");
  }
  {
    vtkNew<vtkPolyData> copy;
    copy->DeepCopy(tree);
    copy->GetPointData()
      ->GetArray("Coefficients")
      ->SetComponent(2, 4, std::numeric_limits<double>::quiet_NaN());
    ExpectProblem(copy, "node 2: coefficient a4", "NaN coefficient");
  }
  {
    vtkNew<vtkPolyData> copy;
    copy->DeepCopy(tree);
    copy->GetPointData()->GetArray("Parent")->SetComponent(3, 0, 5.0);
    ExpectProblem(copy, "node 3: parent 5 does not come before", "forward parent");
  }
  {
    vtkNew<vtkPolyData> copy;
    copy->DeepCopy(tree);
    copy->GetPointData()->GetArray("ChildCount")->SetComponent(2, 0, 3.0);
    ExpectProblem(copy, "node 2: ChildCount", "child count");
  }
  {
    vtkNew<vtkPolyData> copy;
    copy->DeepCopy(tree);
    copy->GetPointData()->RemoveArray("Level");
    ExpectProblem(copy, "missing point-data array 'Level'", "missing array");
  }
  // Out-of-range, non-finite and fractional values in the integer arrays (a .vtp may hold
  // them as Float64): refused on the double, naming the node, the array and the value,
  // never cast first (a cast of 1e300 to int is undefined and printed -2147483648).
  const char* ranges[4][2] = { { "Parent", "[-1, 6]" },
    { "Level", "[0, 6]" },
    { "FirstChild", "[-1, 7]" },
    { "ChildCount", "[0, 7]" } };
  for (const auto& range : ranges)
  {
    for (double value : { 1e300, std::numeric_limits<double>::quiet_NaN(), -1e300, 2.5 })
    {
      vtkNew<vtkPolyData> copy;
      copy->DeepCopy(tree);
      vtkNew<vtkDoubleArray> doubles;
      doubles->DeepCopy(copy->GetPointData()->GetArray(range[0]));
      doubles->SetName(range[0]);
      doubles->SetValue(2, value);
      copy->GetPointData()->AddArray(doubles); // replaces the array of that name
      std::ostringstream fragment;
      fragment << "node 2: " << range[0] << " " << value << " is not an integer in " << range[1];
      ExpectProblem(copy, fragment.str(), std::string(range[0]) + " " + fragment.str());
    }
  }
  return slimtest::ExitCode();
}
