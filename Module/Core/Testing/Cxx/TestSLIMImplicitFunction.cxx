// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMImplicitFunction: exact values and gradients, agreement of the indexed blend with
// a brute-force blend, node selection modes, outside behaviour, threads, bad input.
#include "vtkSLIMImplicitFunction.h"

#include "slimSyntheticTrees.h"
#include "slimTestUtilities.h"
#include "vtkSLIMQuadric.h"
#include "vtkSLIMTree.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <iostream>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace
{
using slimtest::Expect;

bool Near(double a, double b, double tol)
{
  return std::abs(a - b) <= tol;
}

/// Brute-force blend over the given nodes (no index): value, blended gradient, weight sum.
double BruteForce(const std::vector<vtkSLIMNode>& nodes,
  const std::vector<vtkIdType>& ids,
  const double x[3],
  double factor,
  double g[3],
  double& wsum)
{
  double fw = 0.0;
  wsum = 0.0;
  g[0] = g[1] = g[2] = 0.0;
  for (vtkIdType id : ids)
  {
    const vtkSLIMNode& n = nodes[id];
    const double y[3] = { x[0] - n.Center[0], x[1] - n.Center[1], x[2] - n.Center[2] };
    const double d = std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
    const double w = vtkSLIMQuadric::BSplineWeight(d, factor * n.Radius);
    if (w <= 0.0)
    {
      continue;
    }
    double gi[3];
    vtkSLIMQuadric::Gradient(n.Coefficients, y, gi);
    fw += w * vtkSLIMQuadric::Evaluate(n.Coefficients, y);
    wsum += w;
    for (int k = 0; k < 3; ++k)
    {
      g[k] += w * gi[k];
    }
  }
  if (wsum > 0.0)
  {
    for (int k = 0; k < 3; ++k)
    {
      g[k] /= wsum;
    }
    return fw / wsum;
  }
  return 0.0;
}

std::vector<vtkIdType> Ids(vtkIdList* list)
{
  return std::vector<vtkIdType>(list->begin(), list->end());
}

// Indexed evaluation agrees with the brute-force blend of the selected nodes.
void CheckAgainstBruteForce(vtkSLIMImplicitFunction* f, vtkPolyData* tree, const std::string& what)
{
  const std::vector<vtkSLIMNode> nodes = vtkSLIMTree::ToNodes(tree);
  vtkNew<vtkIdList> sel;
  f->GetSelectedNodeIds(sel);
  const std::vector<vtkIdType> ids = Ids(sel);
  double b[6];
  f->GetSupportBounds(b);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  int covered = 0, mismatches = 0;
  for (int s = 0; s < 3000; ++s)
  {
    double x[3];
    if (s % 2 == 0)
    {
      for (int d = 0; d < 3; ++d)
      {
        x[d] = b[2 * d] + uni(rng) * (b[2 * d + 1] - b[2 * d]);
      }
    }
    else
    {
      // Near a selected node, within 1.6 R (so often at the edge of its support).
      const vtkSLIMNode& n = nodes[ids[s % ids.size()]];
      for (int d = 0; d < 3; ++d)
      {
        x[d] = n.Center[d] + (2 * uni(rng) - 1) * 1.6 * n.Radius / std::sqrt(3.0);
      }
    }
    double gRef[3], wRef;
    const double vRef = BruteForce(nodes, ids, x, f->GetBlendRadiusFactor(), gRef, wRef);
    double v, g[3], w;
    const bool inside = f->Evaluate(x, v, g, w);
    if (inside != (wRef > 0.0) || !Near(w, wRef, 1e-12 * (1 + wRef)))
    {
      ++mismatches;
      continue;
    }
    if (inside)
    {
      ++covered;
      const double tol = 1e-10 * (1 + std::abs(vRef));
      if (!Near(v, vRef, tol) || !Near(g[0], gRef[0], 1e-9) || !Near(g[1], gRef[1], 1e-9) ||
        !Near(g[2], gRef[2], 1e-9))
      {
        ++mismatches;
      }
    }
  }
  Expect(mismatches == 0,
    what + ": " + std::to_string(mismatches) + " of 3000 points differ from the brute-force blend");
  Expect(covered > 500, what + ": too few covered sample points (" + std::to_string(covered) + ")");
}

void TestOneNodeSphere()
{
  // f = x^2 + y^2 + z^2 - r^2 in local coordinates, centre c, R = 1 (blend radius 1.5).
  const double c[3] = { 0.1, 0.2, -0.3 };
  const double r = 0.5;
  std::vector<vtkSLIMNode> nodes(1);
  std::copy(c, c + 3, nodes[0].Center);
  nodes[0].Radius = 1.0;
  nodes[0].Coefficients[0] = nodes[0].Coefficients[1] = nodes[0].Coefficients[2] = 1.0;
  nodes[0].Coefficients[9] = -r * r;
  auto tree = vtkSLIMTree::FromNodes(nodes, true);
  vtkNew<vtkSLIMImplicitFunction> f;
  f->SetTree(tree);
  Expect(f->GetNumberOfSelectedNodes() == 1, "one node selected");
  double b[6];
  Expect(f->GetSupportBounds(b) && Near(b[0], c[0] - 1.5, 1e-15) && Near(b[5], c[2] + 1.5, 1e-15),
    "support bounds = centre +- 1.5 R");
  const double offsets[][3] = { { 0, 0, 0 },
    { 0.5, 0, 0 },
    { 0.2, -0.3, 0.1 },
    { 0, 0, 1.2 },
    { 0.8, 0.8, 0.8 },
    { 1.0, 1.0, 0.0 },
    { 0, 0, 1.4999 } };
  for (const auto& y : offsets)
  {
    double x[3] = { c[0] + y[0], c[1] + y[1], c[2] + y[2] };
    const double d2 = y[0] * y[0] + y[1] * y[1] + y[2] * y[2];
    const double exact = d2 - r * r;
    double v, g[3], w;
    const bool inside = f->Evaluate(x, v, g, w);
    const std::string at = " at offset (" + std::to_string(y[0]) + ", " + std::to_string(y[1]) +
      ", " + std::to_string(y[2]) + ")";
    Expect(inside == (d2 < 2.25), "inside flag" + at);
    Expect(Near(v, exact, 1e-14), "value" + at);
    Expect(Near(f->EvaluateFunction(x), exact, 1e-14), "EvaluateFunction" + at);
    double ge[3];
    f->EvaluateGradient(x, ge);
    for (int k = 0; k < 3; ++k)
    {
      Expect(Near(g[k], 2 * y[k], 1e-14), "blended gradient" + at);
      // (near the support edge the exact formula divides by a tiny weight sum)
      Expect(Near(ge[k], 2 * y[k], 1e-10), "exact gradient" + at);
    }
    if (inside)
    {
      Expect(Near(w, vtkSLIMQuadric::BSplineWeight(std::sqrt(d2), 1.5), 1e-15), "weight sum" + at);
    }
    else
    {
      Expect(w == 0.0, "zero weight outside" + at);
    }
  }
  // Far outside: nearest node's polynomial (positive), or the constant.
  double far[3] = { c[0] + 3.0, c[1], c[2] };
  Expect(Near(f->EvaluateFunction(far), 9.0 - r * r, 1e-12), "outside: nearest polynomial");
  f->SetOutsideModeToConstant();
  f->SetOutsideValue(7.0);
  Expect(f->EvaluateFunction(far) == 7.0, "outside: constant");
  double g[3];
  f->EvaluateGradient(far, g);
  Expect(g[0] == 0 && g[1] == 0 && g[2] == 0, "outside: constant has zero gradient");
  // The blend radius factor scales the support.
  f->SetOutsideModeToNearestNode();
  f->SetBlendRadiusFactor(1.0);
  f->BuildIndex(); // the const API does not rebuild
  double x[3] = { c[0] + 1.2, c[1], c[2] };
  double v, w;
  Expect(!f->Evaluate(x, v, g, w) && w == 0.0, "factor 1: 1.2 R is outside");
}

void TestExactGradient()
{
  // Three overlapping nodes with different quadrics: the exact gradient includes the
  // grad w terms and matches central differences; the blended one does not.
  std::vector<vtkSLIMNode> nodes(3);
  const double centres[3][3] = { { 0, 0, 0 }, { 0.6, 0.1, 0 }, { 0.2, 0.5, 0.3 } };
  const double coeffs[3][10] = { { 1, 0.5, 0.2, 0.1, 0, 0.3, 0.2, -0.1, 0.4, -0.2 },
    { 0, 0, 0, 0, 0, 0, 1, 0, 0, 0.1 },
    { -0.3, 0.2, 0.1, 0.05, 0.2, 0, 0, 1, 0, -0.05 } };
  for (int i = 0; i < 3; ++i)
  {
    std::copy(centres[i], centres[i] + 3, nodes[i].Center);
    std::copy(coeffs[i], coeffs[i] + 10, nodes[i].Coefficients);
    nodes[i].Radius = 0.7 + 0.1 * i;
  }
  auto tree = vtkSLIMTree::FromNodes(nodes, true);
  vtkNew<vtkSLIMImplicitFunction> f;
  f->SetTree(tree);
  f->BuildIndex();
  const double pts[][3] = {
    { 0.3, 0.2, 0.1 }, { 0.1, 0.4, 0.2 }, { 0.5, 0.0, -0.2 }, { 0.0, 0.0, 0.0 }, { 0.9, 0.3, 0.2 }
  };
  const double h = 1e-6;
  double maxBlendedDiff = 0.0;
  for (const auto& p : pts)
  {
    double g[3], v;
    f->EvaluateWithGradient(p, v, g);
    for (int k = 0; k < 3; ++k)
    {
      double a[3] = { p[0], p[1], p[2] }, b[3] = { p[0], p[1], p[2] };
      a[k] += h;
      b[k] -= h;
      const double fd = (f->EvaluateFunction(a) - f->EvaluateFunction(b)) / (2 * h);
      Expect(Near(g[k], fd, 1e-6 * (1 + std::abs(fd))), "exact gradient vs central difference");
    }
    double vb, gb[3], w;
    f->Evaluate(p, vb, gb, w);
    Expect(vb == v, "Evaluate and EvaluateWithGradient agree on the value");
    for (int k = 0; k < 3; ++k)
    {
      maxBlendedDiff = std::max(maxBlendedDiff, std::abs(gb[k] - g[k]));
    }
  }
  Expect(maxBlendedDiff > 1e-3, "the blended gradient differs from the exact one off the surface");
}

void TestSelectionModes()
{
  // Hand tree (input order): root 0 (error 1.0) -> 1 (0.5), 2 (0.05); 1 -> 3, 4 (leaves);
  // 2 -> 5 (0.01) -> 6, 7 (leaves); second root 8, a leaf. Breadth first, the ids are
  // 0, 8 | 1, 2 | 3, 4, 5 | 6, 7 -> tree ids 0, 1 | 2, 3 | 4, 5, 6 | 7, 8.
  std::vector<vtkSLIMNode> nodes(9);
  const vtkIdType parents[9] = { -1, 0, 0, 1, 1, 2, 5, 5, -1 };
  const double errors[9] = { 1.0, 0.5, 0.05, 0, 0, 0.01, 0, 0, 0 };
  for (int i = 0; i < 9; ++i)
  {
    nodes[i].Center[0] = i;
    nodes[i].Radius = 0.4;
    nodes[i].Coefficients[6] = 1.0;
    nodes[i].Parent = parents[i];
    nodes[i].Error = errors[i];
  }
  std::vector<vtkIdType> newIds;
  auto tree = vtkSLIMTree::FromNodes(nodes, true, nullptr, &newIds);
  auto expectSet = [&](
                     vtkSLIMImplicitFunction* f, std::vector<int> inputIds, const std::string& what)
  {
    std::vector<vtkIdType> expected;
    for (int i : inputIds)
    {
      expected.push_back(newIds[i]);
    }
    std::sort(expected.begin(), expected.end());
    vtkNew<vtkIdList> got;
    f->GetSelectedNodeIds(got);
    Expect(Ids(got) == expected, what);
    Expect(
      f->GetNumberOfSelectedNodes() == static_cast<vtkIdType>(expected.size()), what + " (count)");
  };
  vtkNew<vtkSLIMImplicitFunction> f;
  f->SetTree(tree);
  expectSet(f, { 3, 4, 6, 7, 8 }, "leaves");
  f->SetNodeSelectionToLevel();
  f->SetLevel(0);
  expectSet(f, { 0, 8 }, "level 0");
  f->SetLevel(1);
  expectSet(f, { 1, 2, 8 }, "level 1 (+ shallower leaf 8)");
  f->SetLevel(2);
  expectSet(f, { 3, 4, 5, 8 }, "level 2");
  f->SetLevel(9);
  expectSet(f, { 3, 4, 6, 7, 8 }, "level beyond the deepest = leaves");
  f->SetLevel(-3);
  expectSet(f, { 0, 8 }, "negative level = roots");
  f->SetNodeSelectionToErrorThreshold();
  f->SetErrorThreshold(2.0);
  expectSet(f, { 0, 8 }, "error < 2: roots");
  f->SetErrorThreshold(0.6);
  expectSet(f, { 1, 2, 8 }, "error < 0.6");
  f->SetErrorThreshold(0.03);
  expectSet(f, { 3, 4, 5, 8 }, "error < 0.03");
  f->SetErrorThreshold(0.0);
  expectSet(f, { 3, 4, 6, 7, 8 }, "error < 0: leaves");
  f->SetNodeSelectionToNodeIds();
  vtkNew<vtkIdList> ids;
  ids->InsertNextId(newIds[2]);
  ids->InsertNextId(newIds[0]);
  ids->InsertNextId(newIds[2]);
  f->SetNodeIds(ids);
  expectSet(f, { 0, 2 }, "explicit ids (duplicates once)");
  ids->InsertNextId(newIds[7]);
  ids->Modified();
  expectSet(f, { 0, 2, 7 }, "explicit ids follow the list's changes");
  Expect(std::string(f->GetNodeSelectionAsString()) == "NodeIds", "selection as string");

  // A larger hierarchy: level and error cuts are complete (every leaf has exactly one
  // selected ancestor-or-self), and the indexed blend equals the brute-force blend.
  const double o[3] = { 0.2, -0.1, 0.05 };
  auto sphere = slimtest::MakeSphereTree(600, o, 1.0, true);
  const std::vector<vtkSLIMNode> sn = vtkSLIMTree::ToNodes(sphere);
  vtkNew<vtkSLIMImplicitFunction> g;
  g->SetTree(sphere);
  CheckAgainstBruteForce(g, sphere, "leaves of a 600-leaf sphere");
  for (int mode = 0; mode < 2; ++mode)
  {
    for (double p : { 2.0, 4.0, 6.0 })
    {
      if (mode == 0)
      {
        g->SetNodeSelectionToLevel();
        g->SetLevel(static_cast<int>(p));
      }
      else
      {
        g->SetNodeSelectionToErrorThreshold();
        g->SetErrorThreshold(0.9 / p);
      }
      const std::string what =
        (mode == 0 ? "level " : "error threshold ") + std::to_string(mode == 0 ? p : 0.9 / p);
      vtkNew<vtkIdList> sel;
      g->GetSelectedNodeIds(sel);
      std::set<vtkIdType> selected(sel->begin(), sel->end());
      int incomplete = 0;
      for (vtkIdType i = 0; i < static_cast<vtkIdType>(sn.size()); ++i)
      {
        bool isLeaf = true;
        for (const vtkSLIMNode& n : sn)
        {
          if (n.Parent == i)
          {
            isLeaf = false;
            break;
          }
        }
        if (!isLeaf)
        {
          continue;
        }
        int hits = 0;
        for (vtkIdType a = i; a >= 0; a = sn[a].Parent)
        {
          hits += selected.count(a) ? 1 : 0;
        }
        incomplete += hits == 1 ? 0 : 1;
      }
      Expect(incomplete == 0, what + ": cut is complete and disjoint");
      if (mode == 1)
      {
        for (vtkIdType id : selected)
        {
          const bool leaf =
            sphere->GetPointData()->GetArray("ChildCount")->GetComponent(id, 0) == 0;
          Expect(leaf || sn[id].Error < 0.9 / p,
            what + ": selected inner nodes are below the threshold");
          if (sn[id].Parent >= 0)
          {
            Expect(sn[sn[id].Parent].Error >= 0.9 / p, what + ": parents are not below it");
          }
        }
      }
      CheckAgainstBruteForce(g, sphere, what);
    }
  }
}

void TestThreads()
{
  slimtest::Torus torus;
  auto tree = slimtest::MakeTorusTree(torus, 60, 24, true);
  vtkNew<vtkSLIMImplicitFunction> f;
  f->SetTree(tree);
  f->BuildIndex();
  double b[6];
  f->GetSupportBounds(b);
  const int n = 40000;
  vtkNew<vtkDoubleArray> pts;
  pts->SetNumberOfComponents(3);
  pts->SetNumberOfTuples(n);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int i = 0; i < n; ++i)
  {
    for (int d = 0; d < 3; ++d)
    {
      pts->SetComponent(i, d, b[2 * d] + uni(rng) * (b[2 * d + 1] - b[2 * d]));
    }
  }
  std::vector<double> serial(4 * n), parallel(4 * n);
  auto evalRange = [&](std::vector<double>& out, vtkIdType begin, vtkIdType end)
  {
    for (vtkIdType i = begin; i < end; ++i)
    {
      double x[3], v, g[3], w;
      pts->GetTypedTuple(i, x);
      f->Evaluate(x, v, g, w);
      out[4 * i] = v;
      out[4 * i + 1] = g[0];
      out[4 * i + 2] = g[1];
      out[4 * i + 3] = w;
    }
  };
  evalRange(serial, 0, n);
  vtkSMPTools::For(
    0, n, 64, [&](vtkIdType begin, vtkIdType end) { evalRange(parallel, begin, end); });
  Expect(serial == parallel, "vtkSMPTools::For gives bitwise the serial results");
  // Batched evaluation (double and float output).
  vtkNew<vtkDoubleArray> out;
  f->EvaluateFunction(pts, out);
  bool same = out->GetNumberOfTuples() == n;
  for (int i = 0; same && i < n; ++i)
  {
    same = out->GetValue(i) == serial[4 * i];
  }
  Expect(same, "batched EvaluateFunction equals the point-wise values");
  vtkNew<vtkFloatArray> outF;
  f->EvaluateFunction(pts, outF);
  Expect(outF->GetNumberOfTuples() == n && outF->GetValue(17) == static_cast<float>(serial[4 * 17]),
    "batched EvaluateFunction into a float array");
  // After a change, the first evaluations come from many threads at once: the rebuild is
  // serialized and every thread sees the new index.
  f->SetBlendRadiusFactor(1.3);
  std::vector<double> fromThreads(n);
  vtkSMPTools::For(0,
    n,
    16,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        double x[3];
        pts->GetTypedTuple(i, x);
        fromThreads[i] = f->EvaluateFunction(x);
      }
    });
  int differ = 0;
  for (int i = 0; i < n; ++i)
  {
    double x[3], v, g[3], w;
    pts->GetTypedTuple(i, x);
    f->Evaluate(x, v, g, w);
    differ += v == fromThreads[i] ? 0 : 1;
  }
  Expect(differ == 0, "lazy rebuild from threads: " + std::to_string(differ) + " values differ");
}

void TestBadInput()
{
  vtkNew<vtkSLIMImplicitFunction> f;
  vtkNew<vtkTest::ErrorObserver> errors;
  f->AddObserver(vtkCommand::ErrorEvent, errors);
  f->AddObserver(vtkCommand::WarningEvent, errors);
  double x[3] = { 0, 0, 0 };
  Expect(f->EvaluateFunction(x) == 1.0, "no tree: OutsideValue");
  Expect(f->GetNumberOfSelectedNodes() == 0, "no tree: nothing selected");
  double b[6];
  Expect(!f->GetSupportBounds(b) && b[0] > b[1], "no tree: empty bounds");

  const double o[3] = { 0, 0, 0 };
  auto tree = slimtest::MakeSphereTree(50, o, 1.0, false);
  vtkNew<vtkPolyData> bad;
  bad->DeepCopy(tree);
  bad->GetPointData()->GetArray("Radius")->SetComponent(4, 0, -1.0);
  f->SetTree(bad);
  Expect(f->GetNumberOfSelectedNodes() == 0, "invalid tree: nothing selected");
  Expect(
    errors->GetError() && errors->GetErrorMessage().find("node 4: radius") != std::string::npos,
    "invalid tree: error names the node");
  Expect(f->EvaluateFunction(x) == 1.0, "invalid tree: OutsideValue");
  errors->Clear();
  f->SetOutsideModeToClassified();
  Expect(f->EvaluateFunction(x) == 1.0 && f->GetClassificationVoxelSize() == 0.0 &&
      f->GetClassificationMemorySize() == 0.0 && errors->GetError(),
    "invalid tree, OUTSIDE_CLASSIFIED: the error again, OutsideValue, no classification");
  f->SetOutsideModeToNearestNode();
  errors->Clear();

  f->SetTree(tree);
  f->SetNodeSelectionToNodeIds();
  vtkNew<vtkIdList> ids;
  ids->InsertNextId(3);
  ids->InsertNextId(99);
  ids->InsertNextId(-2);
  f->SetNodeIds(ids);
  Expect(f->GetNumberOfSelectedNodes() == 1, "out-of-range ids skipped");
  Expect(errors->GetError() && errors->GetErrorMessage().find("2 node id(s)") != std::string::npos,
    "out-of-range ids reported");
  errors->Clear();
  f->SetNodeIds(nullptr);
  Expect(
    f->GetNumberOfSelectedNodes() == 0 && errors->GetWarning(), "NodeIds mode without ids warns");
  errors->Clear();

  vtkNew<vtkDoubleArray> two;
  two->SetNumberOfComponents(2);
  two->SetNumberOfTuples(3);
  vtkNew<vtkDoubleArray> out;
  f->EvaluateFunction(two, out);
  Expect(errors->GetError(), "batched evaluation of 2-component input is refused");
  errors->Clear();
  // The const API before any build behaves as "no node selected".
  vtkNew<vtkSLIMImplicitFunction> fresh;
  fresh->SetTree(tree);
  double v, g[3], w;
  Expect(!fresh->Evaluate(x, v, g, w) && v == 1.0 && w == 0.0, "const Evaluate before BuildIndex");
  fresh->SetOutsideModeToClassified();
  Expect(!fresh->Evaluate(x, v, g, w) && v == 1.0 && w == 0.0,
    "const Evaluate before BuildIndex, OUTSIDE_CLASSIFIED");
}
} // namespace

int TestSLIMImplicitFunction(int, char*[])
{
  TestOneNodeSphere();
  TestExactGradient();
  TestSelectionModes();
  TestThreads();
  TestBadInput();
  return slimtest::ExitCode();
}
