// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMTreeCut: the screen-radius cut and the error-guarded screen cut on a tree whose
// radii and errors are known in pixels (parallel view, 1 model unit = 100 pixels).
#include "vtkSLIMTree.h"
#include "vtkSLIMTreeCut.h"

#include "slimTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <iostream>
#include <string>
#include <vector>

namespace
{
using slimtest::Expect;

// A root (R = 0.04: 4 px) with two children (R = 0.02: 2 px), each with two leaves
// (R = 0.01: 1 px). Errors in model units; a second root far away has error 0 (unknown).
vtkSmartPointer<vtkPolyData> MakeTree(double rootError, double childError0, double childError1)
{
  std::vector<vtkSLIMNode> nodes;
  auto add = [&](double x, double r, vtkIdType parent, double error)
  {
    vtkSLIMNode n;
    n.Center[0] = x;
    n.Radius = r;
    n.Coefficients[6] = 1.0;
    n.Parent = parent;
    n.Error = error;
    nodes.push_back(n);
    return static_cast<vtkIdType>(nodes.size() - 1);
  };
  const vtkIdType root = add(0.0, 0.04, -1, rootError);
  const vtkIdType a = add(-0.02, 0.02, root, childError0);
  const vtkIdType b = add(0.02, 0.02, root, childError1);
  for (vtkIdType child : { a, b })
  {
    add(nodes[child].Center[0] - 0.01, 0.01, child, 0.0);
    add(nodes[child].Center[0] + 0.01, 0.01, child, 0.0);
  }
  const vtkIdType unknown = add(0.5, 0.04, -1, 0.0);
  add(0.49, 0.02, unknown, 0.0);
  add(0.51, 0.02, unknown, 0.0);
  std::string why;
  auto tree = vtkSLIMTree::FromNodes(nodes, true, &why);
  Expect(tree != nullptr, "FromNodes: " + why);
  return tree;
}

// Parallel view: clip = model x 2 (so a viewport of height 100 px maps 1 unit to 100 px).
void SetView(vtkSLIMTreeCut* cut)
{
  const double m[16] = { 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, -0.1, 0, 0, 0, 0, 1 };
  const double eye[3] = { 0, 0, 10 };
  cut->SetView(m, 100, eye, true);
  cut->FrustumCullingOff();
}

vtkIdType CutSize(vtkPolyData* tree, int mode, double pixels, double errorPixels)
{
  vtkNew<vtkSLIMTreeCut> cut;
  cut->SetTree(tree);
  SetView(cut);
  cut->SetMode(mode);
  cut->SetPixelThreshold(pixels);
  cut->SetErrorPixelThreshold(errorPixels);
  return cut->Update();
}
} // namespace

int TestSLIMTreeCut(int, char*[])
{
  // Errors: root 0.002 (0.2 px), children 0.0005 (0.05 px) and 0.004 (0.4 px).
  auto tree = MakeTree(0.002, 0.0005, 0.004);
  if (!tree)
  {
    return 1;
  }
  const int radius = vtkSLIMTreeCut::SCREEN_RADIUS;
  const int error = vtkSLIMTreeCut::SCREEN_ERROR;
  // Radii: 4 px roots, 2 px children, 1 px leaves.
  Expect(CutSize(tree, radius, 4.0, 0.1) == 2, "radius 4 px: the two roots");
  Expect(CutSize(tree, radius, 2.0, 0.1) == 4, "radius 2 px: the four children");
  Expect(CutSize(tree, radius, 1.0, 0.1) == 6, "radius 1 px: 4 leaves + the unknown's children");
  // The guard: the root (0.2 px) stops at 0.25 px, not at 0.1 px; then child a (0.05 px)
  // stops and child b (0.4 px) is refined to its leaves. The unknown root stops by radius.
  Expect(CutSize(tree, error, 4.0, 0.25) == 2, "error 0.25 px: the root's error passes");
  Expect(CutSize(tree, error, 4.0, 0.1) == 1 + 2 + 1, "error 0.1 px: a, b's leaves, unknown root");
  Expect(CutSize(tree, error, 4.0, 0.01) == 4 + 1, "error 0.01 px: leaves and the unknown root");
  // Never coarser than the radius cut at the same pixel threshold.
  Expect(CutSize(tree, error, 2.0, 1e6) == CutSize(tree, radius, 2.0, 0.1),
    "a huge error threshold gives the radius cut");
  for (double px : { 0.5, 1.0, 2.0, 4.0, 8.0 })
  {
    for (double e : { 0.0, 0.01, 0.1, 1.0 })
    {
      Expect(CutSize(tree, error, px, e) >= CutSize(tree, radius, px, e),
        "SCREEN_ERROR at least as fine as SCREEN_RADIUS (" + std::to_string(px) + " px, " +
          std::to_string(e) + " px)");
    }
  }
  // No view: both screen modes draw the leaves.
  {
    vtkNew<vtkSLIMTreeCut> cut;
    cut->SetTree(tree);
    cut->SetModeToScreenError();
    Expect(cut->Update() == 6, "no view: leaves");
  }
  // A tree without errors (all 0): the guard never applies.
  auto unknown = MakeTree(0.0, 0.0, 0.0);
  Expect(CutSize(unknown, error, 4.0, 0.1) == CutSize(unknown, radius, 4.0, 0.1),
    "unknown errors: the radius cut");
  // Changing the mode or thresholds updates the cut of the same object.
  {
    vtkNew<vtkSLIMTreeCut> cut;
    cut->SetTree(tree);
    SetView(cut);
    cut->SetModeToScreenRadius();
    cut->SetPixelThreshold(4.0);
    Expect(cut->Update() == 2, "same object: radius");
    cut->SetModeToScreenError();
    cut->SetErrorPixelThreshold(0.1);
    Expect(cut->Update() == 4, "same object: error");
  }
  // The cut is kept while nothing changes, and computed again when anything does: the
  // settings, the view (the same arguments are no change) or the tree.
  {
    vtkNew<vtkSLIMTreeCut> cut;
    cut->SetTree(tree);
    SetView(cut);
    cut->SetModeToScreenRadius();
    cut->SetPixelThreshold(2.0);
    Expect(cut->Update() == 4, "kept: first cut");
    vtkMTimeType last = cut->GetCutTime();
    SetView(cut);
    cut->SetPixelThreshold(2.0);
    Expect(
      cut->Update() == 4 && cut->GetCutTime() == last, "the same view and settings keep the cut");
    auto changed = [&](const std::string& what, vtkIdType expected)
    {
      const vtkIdType size = cut->Update();
      Expect(cut->GetCutTime() != last && size == expected,
        what + " computes the cut again (" + std::to_string(size) + " nodes)");
      last = cut->GetCutTime();
    };
    cut->SetPixelThreshold(4.0);
    changed("a new threshold", 2);
    // Zoom by 2: every radius is 8 px, so the 4 px threshold reaches the leaves' parents.
    const double zoomed[16] = { 4, 0, 0, 0, 0, 4, 0, 0, 0, 0, -0.1, 0, 0, 0, 0, 1 };
    const double eye[3] = { 0, 0, 10 };
    cut->SetView(zoomed, 100, eye, true);
    changed("a new view", 4);
    cut->SetView(zoomed, 200, eye, true);
    changed("a new viewport height", 6);
    cut->ClearView();
    changed("no view", 6);
    SetView(cut);
    changed("the first view again", 2);
    tree->Modified();
    changed("a modified tree", 2);
    // The interactive scale coarsens both thresholds: 2 px x 2 stops at the 4 px roots; it
    // and the view are frame state, not settings: the MTime stays.
    cut->SetPixelThreshold(2.0);
    changed("the 2 px threshold", 4);
    const vtkMTimeType settingsTime = cut->GetMTime();
    cut->SetThresholdScale(2.0);
    changed("threshold scale 2", 2);
    cut->SetThresholdScale(2.0);
    Expect(cut->Update() == 2 && cut->GetCutTime() == last, "the same scale keeps the cut");
    cut->SetThresholdScale(0.5);
    Expect(cut->GetThresholdScale() == 1.0, "a scale below 1 is clamped to 1");
    changed("threshold scale 1", 4);
    const double zoomedAgain[16] = { 4, 0, 0, 0, 0, 4, 0, 0, 0, 0, -0.1, 0, 0, 0, 0, 1 };
    cut->SetView(zoomedAgain, 100, eye, true);
    changed("a view after the scale", 6);
    Expect(cut->GetMTime() == settingsTime,
      "SetView and SetThresholdScale do not modify the cut's settings (MTime)");
    cut->SetTree(nullptr);
    Expect(cut->Update() == 0, "no tree: an empty cut");
  }
  // Cuts of one tree share its node data; each still sees the tree as it is now, with its
  // own culling radius.
  {
    auto shared = MakeTree(0.002, 0.0005, 0.004);
    vtkNew<vtkSLIMTreeCut> first;
    vtkNew<vtkSLIMTreeCut> second;
    for (vtkSLIMTreeCut* cut : { first.Get(), second.Get() })
    {
      cut->SetTree(shared);
      SetView(cut);
      cut->SetModeToScreenRadius();
      cut->SetPixelThreshold(2.0);
    }
    second->SetCullRadiusFactor(3.0);
    Expect(first->Update() == 4 && second->Update() == 4, "two cuts of one tree");
    // Halve every radius: the 2 px threshold now stops at the roots (2 px).
    auto* radius = shared->GetPointData()->GetArray(vtkSLIMTree::RadiusArrayName());
    for (vtkIdType i = 0; i < radius->GetNumberOfTuples(); ++i)
    {
      radius->SetComponent(i, 0, 0.5 * radius->GetComponent(i, 0));
    }
    radius->Modified();
    const vtkIdType a = first->Update();
    const vtkIdType b = second->Update();
    Expect(a == 2 && b == 2,
      "both cuts see the modified tree (" + std::to_string(a) + ", " + std::to_string(b) + ")");
  }
  if (slimtest::Failures() == 0)
  {
    std::cout << "vtkSLIMTreeCut: all checks passed\n";
  }
  return slimtest::ExitCode();
}
