// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMTreePartition.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSLIMNode.h"
#include "vtkSLIMTree.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

vtkStandardNewMacro(vtkSLIMTreePartition);

namespace
{
// A subtree handed to one piece whole: its root and the sum and count of its leaf centres.
struct Unit
{
  vtkIdType Root = 0;
  double Centroid[3] = { 0.0, 0.0, 0.0 };
  vtkIdType Leaves = 0;
};

// Recursive k-d bisection of units[begin, end) among pieces [piece, piece + count) inside box.
void Bisect(std::vector<Unit>& units,
  size_t begin,
  size_t end,
  int piece,
  int count,
  const std::array<double, 6>& box,
  std::vector<int>& unitPiece,
  std::vector<Unit>& sorted,
  std::vector<std::array<double, 6>>& boxes)
{
  if (count == 1 || end - begin <= 1)
  {
    for (size_t u = begin; u < end; ++u)
    {
      sorted.push_back(units[u]);
      unitPiece.push_back(piece);
    }
    for (int p = piece; p < piece + count; ++p)
    {
      boxes[p] = box; // more pieces than units here: the others stay empty
    }
    return;
  }
  double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  vtkIdType total = 0;
  for (size_t u = begin; u < end; ++u)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], units[u].Centroid[k]);
      hi[k] = std::max(hi[k], units[u].Centroid[k]);
    }
    total += units[u].Leaves;
  }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (hi[k] - lo[k] > hi[axis] - lo[axis])
    {
      axis = k;
    }
  }
  std::sort(units.begin() + begin,
    units.begin() + end,
    [axis](const Unit& a, const Unit& b)
    {
      return a.Centroid[axis] < b.Centroid[axis] ||
        (a.Centroid[axis] == b.Centroid[axis] && a.Root < b.Root);
    });
  const int left = count / 2;
  const double target = static_cast<double>(total) * left / count;
  // The split after unit `split - 1` whose left leaf count is nearest the target, between
  // two distinct coordinates (units on the plane would belong to both sides).
  size_t split = begin + 1;
  double best = VTK_DOUBLE_MAX;
  vtkIdType cumulative = 0;
  for (size_t u = begin; u + 1 < end; ++u)
  {
    cumulative += units[u].Leaves;
    if (units[u].Centroid[axis] == units[u + 1].Centroid[axis])
    {
      continue;
    }
    const double miss = std::abs(static_cast<double>(cumulative) - target);
    if (miss < best)
    {
      best = miss;
      split = u + 1;
    }
  }
  const double plane = 0.5 * (units[split - 1].Centroid[axis] + units[split].Centroid[axis]);
  std::array<double, 6> leftBox = box;
  std::array<double, 6> rightBox = box;
  leftBox[2 * axis + 1] = plane;
  rightBox[2 * axis] = plane;
  Bisect(units, begin, split, piece, left, leftBox, unitPiece, sorted, boxes);
  Bisect(units, split, end, piece + left, count - left, rightBox, unitPiece, sorted, boxes);
}

// Squared distance from a point to a box.
double BoxDistance2(const double p[3], const std::array<double, 6>& box)
{
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const double d = std::max({ box[2 * k] - p[k], 0.0, p[k] - box[2 * k + 1] });
    d2 += d * d;
  }
  return d2;
}

bool IsSchemaArray(const char* name)
{
  static const char* const schema[] = { vtkSLIMTree::RadiusArrayName(),
    vtkSLIMTree::CoefficientsArrayName(),
    vtkSLIMTree::ParentArrayName(),
    vtkSLIMTree::LevelArrayName(),
    vtkSLIMTree::FirstChildArrayName(),
    vtkSLIMTree::ChildCountArrayName(),
    vtkSLIMTree::ErrorArrayName(),
    vtkSLIMTreePartition::GhostArrayName(),
    vtkSLIMTreePartition::OriginalIdArrayName() };
  return name &&
    std::any_of(std::begin(schema),
      std::end(schema),
      [name](const char* s) { return std::string(s) == name; });
}
} // namespace

//------------------------------------------------------------------------------
vtkSLIMTreePartition::vtkSLIMTreePartition() = default;
vtkSLIMTreePartition::~vtkSLIMTreePartition() = default;

//------------------------------------------------------------------------------
bool vtkSLIMTreePartition::Compute(vtkPolyData* tree)
{
  this->Owner.clear();
  this->Boxes.clear();
  this->OwnedLeaves.clear();
  this->NumberOfNodes = 0;
  this->Margin = 0.0;
  this->ErrorMessage = vtkSLIMTree::Check(tree);
  if (!this->ErrorMessage.empty())
  {
    return false;
  }
  const std::vector<vtkSLIMNode> nodes = vtkSLIMTree::ToNodes(tree);
  const vtkIdType n = static_cast<vtkIdType>(nodes.size());
  std::vector<std::vector<vtkIdType>> children(n);
  std::vector<vtkIdType> roots;
  for (vtkIdType i = 0; i < n; ++i)
  {
    (nodes[i].Parent < 0 ? roots : children[nodes[i].Parent]).push_back(i);
  }
  // Leaf counts and leaf-centre sums, children before parents (a post-order from a stack).
  std::vector<vtkIdType> leaves(n, 0);
  std::vector<std::array<double, 3>> sums(n, { 0.0, 0.0, 0.0 });
  std::vector<vtkIdType> order;
  order.reserve(n);
  std::vector<vtkIdType> stack(roots.rbegin(), roots.rend());
  while (!stack.empty())
  {
    const vtkIdType i = stack.back();
    stack.pop_back();
    order.push_back(i);
    stack.insert(stack.end(), children[i].begin(), children[i].end());
  }
  for (auto it = order.rbegin(); it != order.rend(); ++it)
  {
    const vtkIdType i = *it;
    if (children[i].empty())
    {
      leaves[i] = 1;
      for (int k = 0; k < 3; ++k)
      {
        sums[i][k] = nodes[i].Center[k];
      }
    }
    const vtkIdType parent = nodes[i].Parent;
    if (parent >= 0)
    {
      leaves[parent] += leaves[i];
      for (int k = 0; k < 3; ++k)
      {
        sums[parent][k] += sums[i][k];
      }
    }
  }
  vtkIdType totalLeaves = 0;
  for (vtkIdType r : roots)
  {
    totalLeaves += leaves[r];
  }
  const int pieces = this->NumberOfPieces;
  if (totalLeaves < pieces)
  {
    std::ostringstream s;
    s << "the tree has " << totalLeaves << " leaves, fewer than the " << pieces << " pieces";
    this->ErrorMessage = s.str();
    return false;
  }

  // Units: subtrees of at most 1/(16 N) of the leaves, or leaves.
  const vtkIdType largest = std::max<vtkIdType>(1, totalLeaves / (16 * pieces));
  std::vector<Unit> units;
  std::vector<int> owner(n, -1);
  stack.assign(roots.rbegin(), roots.rend());
  while (!stack.empty())
  {
    const vtkIdType i = stack.back();
    stack.pop_back();
    if (leaves[i] > largest && !children[i].empty())
    {
      stack.insert(stack.end(), children[i].rbegin(), children[i].rend());
      continue;
    }
    Unit u;
    u.Root = i;
    u.Leaves = leaves[i];
    for (int k = 0; k < 3; ++k)
    {
      u.Centroid[k] = sums[i][k] / static_cast<double>(leaves[i]);
    }
    units.push_back(u);
  }

  const double inf = VTK_DOUBLE_MAX;
  this->Boxes.assign(pieces, { -inf, inf, -inf, inf, -inf, inf });
  std::vector<int> unitPiece;
  std::vector<Unit> sorted;
  Bisect(units,
    0,
    units.size(),
    0,
    pieces,
    { -inf, inf, -inf, inf, -inf, inf },
    unitPiece,
    sorted,
    this->Boxes);

  this->OwnedLeaves.assign(pieces, 0);
  for (size_t u = 0; u < sorted.size(); ++u)
  {
    const int piece = unitPiece[u];
    this->OwnedLeaves[piece] += sorted[u].Leaves;
    stack.assign(1, sorted[u].Root);
    while (!stack.empty())
    {
      const vtkIdType i = stack.back();
      stack.pop_back();
      owner[i] = piece;
      stack.insert(stack.end(), children[i].begin(), children[i].end());
    }
  }
  this->Owner = std::move(owner);
  this->NumberOfNodes = n;
  double surface[6];
  vtkSLIMTree::GetSurfaceBounds(tree, surface);
  this->Margin = 1e-3 *
    std::sqrt((surface[1] - surface[0]) * (surface[1] - surface[0]) +
      (surface[3] - surface[2]) * (surface[3] - surface[2]) +
      (surface[5] - surface[4]) * (surface[5] - surface[4]));
  return true;
}

//------------------------------------------------------------------------------
void vtkSLIMTreePartition::GetRegionBounds(int piece, double bounds[6]) const
{
  for (int k = 0; k < 6; ++k)
  {
    bounds[k] =
      (piece >= 0 && piece < static_cast<int>(this->Boxes.size())) ? this->Boxes[piece][k] : 0.0;
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkSLIMTreePartition::GetNumberOfOwnedLeaves(int piece) const
{
  return (piece >= 0 && piece < static_cast<int>(this->OwnedLeaves.size()))
    ? this->OwnedLeaves[piece]
    : 0;
}

//------------------------------------------------------------------------------
int vtkSLIMTreePartition::GetOwner(vtkIdType node) const
{
  return (node >= 0 && node < this->NumberOfNodes) ? this->Owner[node] : -1;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> vtkSLIMTreePartition::ExtractPiece(vtkPolyData* tree, int piece) const
{
  if (!tree || piece < 0 || piece >= static_cast<int>(this->Boxes.size()) ||
    vtkSLIMTree::GetNumberOfNodes(tree) != this->NumberOfNodes)
  {
    return nullptr;
  }
  const std::vector<vtkSLIMNode> nodes = vtkSLIMTree::ToNodes(tree);
  const vtkIdType n = this->NumberOfNodes;
  std::vector<bool> isLeaf(n, true);
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (nodes[i].Parent >= 0)
    {
      isLeaf[nodes[i].Parent] = false;
    }
  }
  const std::array<double, 6>& box = this->Boxes[piece];
  std::vector<unsigned char> kind(n, 255); // 255: not in the piece
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (this->Owner[i] == piece)
    {
      kind[i] = OWNED;
    }
    else if (isLeaf[i])
    {
      const double reach = this->GhostRadiusFactor * nodes[i].Radius + this->Margin;
      if (BoxDistance2(nodes[i].Center, box) <= reach * reach)
      {
        kind[i] = GHOST;
      }
    }
  }
  // Connect every kept node to its root.
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (vtkIdType p = kind[i] != 255 ? nodes[i].Parent : -1; p >= 0 && kind[p] == 255;
         p = nodes[p].Parent)
    {
      kind[p] = this->Owner[p] < 0 ? ANCESTOR : GHOST;
    }
  }
  std::vector<vtkIdType> kept;
  std::vector<vtkIdType> newIndex(n, -1);
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (kind[i] != 255)
    {
      newIndex[i] = static_cast<vtkIdType>(kept.size());
      kept.push_back(i);
    }
  }
  std::vector<vtkSLIMNode> pieceNodes;
  pieceNodes.reserve(kept.size());
  for (vtkIdType i : kept)
  {
    vtkSLIMNode node = nodes[i];
    node.Parent = node.Parent >= 0 ? newIndex[node.Parent] : -1;
    pieceNodes.push_back(node);
  }
  std::vector<vtkIdType> outIds;
  auto out = vtkSLIMTree::FromNodes(pieceNodes, vtkSLIMTree::IsOriented(tree), nullptr, &outIds);
  if (!out)
  {
    return nullptr;
  }
  // SLIMOriginalId, SLIMGhost and the input's other point arrays, in the output's order.
  const vtkIdType m = static_cast<vtkIdType>(kept.size());
  vtkNew<vtkIdTypeArray> originalIds;
  originalIds->SetName(OriginalIdArrayName());
  originalIds->SetNumberOfTuples(m);
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(GhostArrayName());
  ghosts->SetNumberOfTuples(m);
  for (vtkIdType j = 0; j < m; ++j)
  {
    originalIds->SetValue(outIds[j], kept[j]);
    ghosts->SetValue(outIds[j], kind[kept[j]]);
  }
  vtkPointData* inPD = tree->GetPointData();
  vtkPointData* outPD = out->GetPointData();
  for (int a = 0; a < inPD->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* in = inPD->GetAbstractArray(a);
    if (!in || IsSchemaArray(in->GetName()) || outPD->HasArray(in->GetName()))
    {
      continue;
    }
    vtkSmartPointer<vtkAbstractArray> copy;
    copy.TakeReference(in->NewInstance());
    copy->SetName(in->GetName());
    copy->SetNumberOfComponents(in->GetNumberOfComponents());
    copy->SetNumberOfTuples(m);
    for (vtkIdType j = 0; j < m; ++j)
    {
      copy->SetTuple(outIds[j], kept[j], in);
    }
    outPD->AddArray(copy);
  }
  outPD->AddArray(originalIds);
  outPD->AddArray(ghosts);

  vtkFieldData* inFD = tree->GetFieldData();
  vtkFieldData* outFD = out->GetFieldData();
  for (int a = 0; a < inFD->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* in = inFD->GetAbstractArray(a);
    if (in && in->GetName() && !outFD->HasArray(in->GetName()))
    {
      outFD->AddArray(in);
    }
  }
  vtkNew<vtkDoubleArray> bounds;
  bounds->SetName(RegionBoundsArrayName());
  bounds->SetNumberOfValues(6);
  for (int k = 0; k < 6; ++k)
  {
    bounds->SetValue(k, box[k]);
  }
  vtkNew<vtkDoubleArray> margin;
  margin->SetName(RegionMarginArrayName());
  margin->InsertNextValue(this->Margin);
  outFD->AddArray(margin);
  vtkNew<vtkIntArray> pieceArray;
  pieceArray->SetName(PieceArrayName());
  pieceArray->InsertNextValue(piece);
  vtkNew<vtkIntArray> piecesArray;
  piecesArray->SetName(NumberOfPiecesArrayName());
  piecesArray->InsertNextValue(static_cast<int>(this->Boxes.size()));
  vtkNew<vtkDoubleArray> factor;
  factor->SetName(GhostRadiusFactorArrayName());
  factor->InsertNextValue(this->GhostRadiusFactor);
  outFD->AddArray(bounds);
  outFD->AddArray(pieceArray);
  outFD->AddArray(piecesArray);
  outFD->AddArray(factor);
  return out;
}

//------------------------------------------------------------------------------
void vtkSLIMTreePartition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPieces: " << this->NumberOfPieces << "\n";
  os << indent << "GhostRadiusFactor: " << this->GhostRadiusFactor << "\n";
  for (size_t p = 0; p < this->OwnedLeaves.size(); ++p)
  {
    os << indent << "Piece " << p << ": " << this->OwnedLeaves[p] << " leaves\n";
  }
}
