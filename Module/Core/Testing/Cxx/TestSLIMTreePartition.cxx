// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMTreePartition on the fitted bumpy torus: every leaf owned once, pieces balanced by
// leaf count, each piece a valid tree, and the blend (vtkSLIMImplicitFunction, leaves, the
// mapper's default blend radius) of a piece equal to the whole tree's at points of its box.
// A ghost reach below the blend radius must break that equality (the check can fail).
// The view-footprint balance: pieces balanced by leaves and by weight, boxes in an
// orthonormal frame, the same blend equality in them.
#include "vtkSLIMFitter.h"
#include "vtkSLIMImplicitFunction.h"
#include "vtkSLIMTorusSource.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMTreePartition.h"

#include "slimCubeCloud.h"
#include "slimTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using slimtest::Expect;

bool InBox(const double p[3], const double b[6])
{
  return p[0] >= b[0] && p[0] < b[1] && p[1] >= b[2] && p[1] < b[3] && p[2] >= b[4] && p[2] < b[5];
}

// Points near the surface: the leaf centres moved by +-0.3 of their radius along x, y, z.
std::vector<std::array<double, 3>> SamplePoints(vtkPolyData* tree)
{
  std::vector<std::array<double, 3>> points;
  vtkDataArray* radius = tree->GetPointData()->GetArray(vtkSLIMTree::RadiusArrayName());
  vtkNew<vtkIdList> leaves;
  vtkSLIMTree::GetLeaves(tree, leaves);
  for (vtkIdType k = 0; k < leaves->GetNumberOfIds(); ++k)
  {
    const vtkIdType i = leaves->GetId(k);
    double c[3];
    tree->GetPoint(i, c);
    const double r = radius->GetComponent(i, 0);
    for (int axis = 0; axis < 3; ++axis)
    {
      for (double s : { -0.3, 0.3 })
      {
        std::array<double, 3> p = { c[0], c[1], c[2] };
        p[axis] += s * r;
        points.push_back(p);
      }
    }
  }
  return points;
}

// Points of piece boxes where the piece's blend differs from the whole tree's.
int CountMismatches(vtkPolyData* tree,
  int pieces,
  double ghostFactor,
  double blendFactor,
  int balance = vtkSLIMTreePartition::BALANCE_LEAVES,
  const double eye[3] = nullptr)
{
  vtkNew<vtkSLIMTreePartition> partition;
  partition->SetNumberOfPieces(pieces);
  partition->SetGhostRadiusFactor(ghostFactor);
  partition->SetBalanceMode(balance);
  if (eye)
  {
    partition->SetViewPoint(eye[0], eye[1], eye[2]);
  }
  if (!Expect(partition->Compute(tree), "Compute() on the torus: " + partition->GetErrorMessage()))
  {
    return -1;
  }
  vtkNew<vtkSLIMImplicitFunction> whole;
  whole->SetTree(tree);
  whole->SetBlendRadiusFactor(blendFactor);
  const std::vector<std::array<double, 3>> points = SamplePoints(tree);
  int mismatches = 0;
  for (int p = 0; p < pieces; ++p)
  {
    vtkSmartPointer<vtkPolyData> piece = partition->ExtractPiece(tree, p);
    if (!Expect(piece && vtkSLIMTree::Check(piece).empty(), "piece is a valid tree"))
    {
      return -1;
    }
    vtkNew<vtkSLIMImplicitFunction> part;
    part->SetTree(piece);
    part->SetBlendRadiusFactor(blendFactor);
    double box[6];
    partition->GetRegionBounds(p, box);
    double frame[9];
    partition->GetRegionFrame(frame);
    for (const auto& x : points)
    {
      double q[3] = { x[0], x[1], x[2] };
      double f[3];
      for (int k = 0; k < 3; ++k)
      {
        f[k] = frame[3 * k] * q[0] + frame[3 * k + 1] * q[1] + frame[3 * k + 2] * q[2];
      }
      if (!InBox(f, box))
      {
        continue;
      }
      const double a = whole->EvaluateFunction(q);
      const double b = part->EvaluateFunction(q);
      mismatches += std::abs(a - b) > 1e-9 * (1.0 + std::abs(a));
    }
  }
  return mismatches;
}
// A tree with sharp nodes (a cube's edges and corners): each piece keeps the sharp rows
// of the nodes it holds (ghosts included), in its own node order, and its blend is the
// whole tree's in its box.
void CheckSharpPieces()
{
  vtkNew<vtkSLIMFitter> fitter;
  fitter->SetInputData(slimtest::CubeCloud(24));
  fitter->SetComputeBlendedError(false);
  fitter->Update();
  vtkPolyData* tree = fitter->GetOutput();
  const vtkIdType sharp = vtkSLIMTree::GetNumberOfSharpNodes(tree);
  std::cout << "cube: " << tree->GetNumberOfPoints() << " nodes, " << sharp << " sharp\n";
  if (!Expect(sharp > 0 && vtkSLIMTree::IsValid(tree), "the fitted cube has sharp nodes"))
  {
    return;
  }
  const std::vector<vtkSLIMNode> whole = vtkSLIMTree::ToNodes(tree);
  for (int pieces : { 3, 5 })
  {
    vtkNew<vtkSLIMTreePartition> partition;
    partition->SetNumberOfPieces(pieces);
    partition->SetGhostRadiusFactor(1.5);
    Expect(partition->Compute(tree), "Compute() on the cube");
    vtkIdType wrong = 0, held = 0;
    for (int p = 0; p < pieces; ++p)
    {
      vtkSmartPointer<vtkPolyData> piece = partition->ExtractPiece(tree, p);
      if (!Expect(piece && vtkSLIMTree::IsValid(piece),
            "sharp piece is a valid tree: " + vtkSLIMTree::Check(piece)))
      {
        return;
      }
      vtkDataArray* original =
        piece->GetPointData()->GetArray(vtkSLIMTreePartition::OriginalIdArrayName());
      const std::vector<vtkSLIMNode> nodes = vtkSLIMTree::ToNodes(piece);
      for (size_t j = 0; j < nodes.size(); ++j)
      {
        const vtkSLIMNode& a = nodes[j];
        const vtkSLIMNode& b = whole[static_cast<size_t>(original->GetComponent(j, 0))];
        held += a.Kind != 0;
        bool same = a.Kind == b.Kind;
        for (int c = 0; same && c < 20; ++c)
        {
          same = a.Extra[c] == b.Extra[c];
        }
        wrong += !same;
      }
    }
    std::cout << pieces << " cube pieces: " << held << " sharp nodes held (ghosts included)\n";
    Expect(wrong == 0 && held >= sharp,
      std::to_string(pieces) + " pieces: every node keeps its kind and sharp coefficients");
  }
  Expect(CountMismatches(tree, 3, 1.5, 1.5) == 0,
    "3 pieces of a sharp tree: each piece's blend is the whole tree's in its box");
  Expect(CountMismatches(tree, 5, 2.0, 1.5) == 0,
    "5 pieces of a sharp tree: each piece's blend is the whole tree's in its box");
}
} // namespace

int TestSLIMTreePartition(int, char*[])
{
  CheckSharpPieces();

  vtkNew<vtkSLIMTorusSource> torus;
  torus->SetNumberOfPoints(4000);
  vtkNew<vtkSLIMFitter> fitter;
  fitter->SetInputConnection(torus->GetOutputPort());
  fitter->SetComputeBlendedError(false);
  fitter->Update();
  vtkPolyData* tree = fitter->GetOutput();
  const vtkIdType leaves = vtkSLIMTree::GetNumberOfLeaves(tree);
  Expect(leaves > 100, "the fitted torus has leaves");

  for (int pieces : { 2, 3, 5 })
  {
    vtkNew<vtkSLIMTreePartition> partition;
    partition->SetNumberOfPieces(pieces);
    Expect(partition->Compute(tree), "Compute() succeeds");
    vtkIdType sum = 0;
    vtkIdType most = 0;
    vtkIdType least = leaves;
    for (int p = 0; p < pieces; ++p)
    {
      const vtkIdType owned = partition->GetNumberOfOwnedLeaves(p);
      sum += owned;
      most = std::max(most, owned);
      least = std::min(least, owned);
    }
    Expect(sum == leaves, std::to_string(pieces) + " pieces own every leaf once");
    const double mean = static_cast<double>(leaves) / pieces;
    std::cout << pieces << " pieces: owned leaves " << least << " .. " << most << " (mean " << mean
              << ")\n";
    Expect(most <= 1.2 * mean && least >= 0.8 * mean,
      std::to_string(pieces) + " pieces balanced within 20%");
    // The piece trees hold their owned leaves, flagged OWNED.
    vtkIdType flagged = 0;
    for (int p = 0; p < pieces; ++p)
    {
      vtkSmartPointer<vtkPolyData> piece = partition->ExtractPiece(tree, p);
      vtkDataArray* kind = piece->GetPointData()->GetArray(vtkSLIMTreePartition::GhostArrayName());
      vtkNew<vtkIdList> pieceLeaves;
      vtkSLIMTree::GetLeaves(piece, pieceLeaves);
      for (vtkIdType k = 0; k < pieceLeaves->GetNumberOfIds(); ++k)
      {
        flagged += kind->GetComponent(pieceLeaves->GetId(k), 0) == vtkSLIMTreePartition::OWNED;
      }
    }
    Expect(flagged == leaves, "the OWNED leaves of the pieces are the tree's leaves");
  }

  Expect(CountMismatches(tree, 3, 1.5, 1.5) == 0,
    "3 pieces, ghost reach 1.5 = blend radius: each piece's blend is the whole tree's in its box");
  Expect(CountMismatches(tree, 5, 2.0, 1.5) == 0,
    "5 pieces, ghost reach 2 > blend radius: each piece's blend is the whole tree's in its box");
  Expect(CountMismatches(tree, 3, 1.0, 1.5) > 0,
    "3 pieces, ghost reach 1 < blend radius 1.5: the blend near borders differs (control)");

  // The view-footprint balance from a camera off the axes: leaves and weight balanced within
  // 20%, an orthonormal frame, and each piece's blend the whole tree's in its box.
  double bounds[6];
  tree->GetBounds(bounds);
  const double eye[3] = { 3.0 * bounds[1], 0.5 * bounds[3], 2.0 * bounds[5] };
  for (int pieces : { 2, 3 })
  {
    vtkNew<vtkSLIMTreePartition> view;
    view->SetNumberOfPieces(pieces);
    view->SetBalanceMode(vtkSLIMTreePartition::BALANCE_VIEW_FOOTPRINT);
    view->SetViewPoint(eye[0], eye[1], eye[2]);
    Expect(view->Compute(tree), "Compute() with the view-footprint balance");
    double most[2] = { 0.0, 0.0 };
    double least[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
    vtkIdType owned = 0;
    for (int p = 0; p < pieces; ++p)
    {
      const double v[2] = { static_cast<double>(view->GetNumberOfHeldLeaves(p)),
        view->GetHeldWeight(p) };
      owned += view->GetNumberOfOwnedLeaves(p);
      for (int k = 0; k < 2; ++k)
      {
        most[k] = std::max(most[k], v[k]);
        least[k] = std::min(least[k], v[k]);
      }
    }
    std::cout << pieces << " pieces, view footprint: held leaves (ghosts included) max/min "
              << most[0] / least[0] << ", weight max/min " << most[1] / least[1] << "\n";
    Expect(owned == leaves, "view balance: every leaf owned once");
    Expect(least[1] > 0.0 && most[0] <= 1.2 * least[0] && most[1] <= 1.2 * least[1],
      std::to_string(pieces) + " pieces, view balance: leaves and weight within 20%");
    double frame[9];
    view->GetRegionFrame(frame);
    double worst = 0.0;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double dot = frame[3 * r] * frame[3 * c] + frame[3 * r + 1] * frame[3 * c + 1] +
          frame[3 * r + 2] * frame[3 * c + 2];
        worst = std::max(worst, std::abs(dot - (r == c ? 1.0 : 0.0)));
      }
    }
    Expect(worst < 1e-12, "the region frame is orthonormal");
  }
  Expect(CountMismatches(tree, 3, 1.5, 1.5, vtkSLIMTreePartition::BALANCE_VIEW_FOOTPRINT, eye) == 0,
    "3 pieces, view balance: each piece's blend is the whole tree's in its box (frame)");
  Expect(CountMismatches(tree, 3, 1.0, 1.5, vtkSLIMTreePartition::BALANCE_VIEW_FOOTPRINT, eye) > 0,
    "3 pieces, view balance, ghost reach 1 < blend radius 1.5: the blend differs (control)");

  vtkNew<vtkSLIMTreePartition> bad;
  bad->SetNumberOfPieces(leaves + 1);
  Expect(!bad->Compute(tree) && !bad->GetErrorMessage().empty(), "more pieces than leaves refused");
  vtkNew<vtkPolyData> empty;
  Expect(!bad->Compute(empty) && bad->ExtractPiece(empty, 0) == nullptr,
    "an invalid tree refused, no piece");
  return slimtest::ExitCode();
}
