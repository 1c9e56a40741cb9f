// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMTreePartition.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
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
// A point's coordinates in a frame (rows: its axes).
void ToFrame(const std::array<double, 9>& frame, const double p[3], double q[3])
{
  for (int k = 0; k < 3; ++k)
  {
    q[k] = frame[3 * k] * p[0] + frame[3 * k + 1] * p[1] + frame[3 * k + 2] * p[2];
  }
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

// A subtree handed to one piece whole: its root, the mean of its leaf centres, its leaf count,
// the sum of its leaves' weights and its leaves' range in the leaf table.
struct Unit
{
  vtkIdType Root = 0;
  double Centroid[3] = { 0.0, 0.0, 0.0 };
  vtkIdType Leaves = 0;
  double Weight = 0.0;
  size_t First = 0;
};

// A leaf as the weighted split sees it: centre, ghost reach and weight.
struct LeafInfo
{
  double Center[3];
  double Reach;
  double Weight;
};

// Sorted keys with prefix sums of the counts and weights: how many leaves (and what weight)
// have a key at most x.
struct KeyTable
{
  std::vector<std::pair<double, double>> Keys; // key, weight; sorted
  std::vector<double> Prefix;                  // Prefix[k]: weight of Keys[0, k)

  void Build(bool sorted)
  {
    if (!sorted)
    {
      std::sort(this->Keys.begin(), this->Keys.end());
    }
    this->Prefix.assign(this->Keys.size() + 1, 0.0);
    for (size_t k = 0; k < this->Keys.size(); ++k)
    {
      this->Prefix[k + 1] = this->Prefix[k] + this->Keys[k].second;
    }
  }
  // Leaves and weight with a key <= x.
  std::pair<double, double> AtMost(double x) const
  {
    const size_t k =
      std::upper_bound(this->Keys.begin(), this->Keys.end(), std::make_pair(x, VTK_DOUBLE_MAX)) -
      this->Keys.begin();
    return { static_cast<double>(k), this->Prefix[k] };
  }
};

struct Splitter
{
  std::vector<Unit> Units;
  std::vector<LeafInfo> LeafTable; // each unit's leaves, from Unit::First
  // Per axis, every leaf's two keys (see BestSplit) sorted once, with its leaf index.
  std::vector<std::pair<double, size_t>> Presorted[3][2];
  std::vector<char> InRange; // per leaf, for BestSplit
  bool LeavesOnly = true;
  std::vector<int> UnitPiece;
  std::vector<Unit> Sorted;
  std::vector<std::array<double, 6>> Boxes;
  // Choices imposed on the first bisections (in the order Bisect makes them): 2 axis + 0 for
  // count / 2 pieces on the left, + 1 for the rest; the others are the greedy best.
  std::vector<int> Choices;
  size_t NextChoice = 0;

  // Sorts units[begin, end) along an axis and returns the split (the first unit of the right
  // side) whose left side is nearest `fraction`, between two distinct coordinates (units on
  // the plane would belong to both sides), with its relative miss in `miss`. LeavesOnly: of
  // the leaves owned. Otherwise the larger miss of the leaves and of the weight that each
  // side draws, its ghosts included: the leaves of the other side that reach the plane (within
  // their ghost reach; counted from the leaf centres, as the ghost test does per box).
  size_t BestSplit(size_t begin, size_t end, int axis, double fraction, double& miss)
  {
    std::sort(this->Units.begin() + begin,
      this->Units.begin() + end,
      [axis](const Unit& a, const Unit& b)
      {
        return a.Centroid[axis] < b.Centroid[axis] ||
          (a.Centroid[axis] == b.Centroid[axis] && a.Root < b.Root);
      });
    double leaves = 0.0;
    double weight = 0.0;
    KeyTable below; // c - reach: a leaf reaches the half-space left of x when its key <= x
    KeyTable above; // -(c + reach): ... right of x when its key <= -x
    for (size_t u = begin; u < end; ++u)
    {
      leaves += static_cast<double>(this->Units[u].Leaves);
      weight += this->Units[u].Weight;
    }
    // A large range takes its keys, in order, from the axis' presorted keys of all leaves;
    // a small one sorts its own.
    const bool filter = !this->LeavesOnly && 16.0 * leaves >= this->LeafTable.size();
    if (filter && this->Presorted[axis][0].empty())
    {
      for (size_t i = 0; i < this->LeafTable.size(); ++i)
      {
        const LeafInfo& leaf = this->LeafTable[i];
        this->Presorted[axis][0].emplace_back(leaf.Center[axis] - leaf.Reach, i);
        this->Presorted[axis][1].emplace_back(-(leaf.Center[axis] + leaf.Reach), i);
      }
      std::sort(this->Presorted[axis][0].begin(), this->Presorted[axis][0].end());
      std::sort(this->Presorted[axis][1].begin(), this->Presorted[axis][1].end());
    }
    this->InRange.assign(filter ? this->LeafTable.size() : 0, 0);
    for (size_t u = begin; u < end && !this->LeavesOnly; ++u)
    {
      for (vtkIdType k = 0; k < this->Units[u].Leaves; ++k)
      {
        const size_t i = this->Units[u].First + k;
        const LeafInfo& leaf = this->LeafTable[i];
        if (filter)
        {
          this->InRange[i] = 1;
          continue;
        }
        below.Keys.emplace_back(leaf.Center[axis] - leaf.Reach, leaf.Weight);
        above.Keys.emplace_back(-(leaf.Center[axis] + leaf.Reach), leaf.Weight);
      }
    }
    for (int side = 0; filter && side < 2; ++side)
    {
      KeyTable& table = side == 0 ? below : above;
      for (const auto& key : this->Presorted[axis][side])
      {
        if (this->InRange[key.second])
        {
          table.Keys.emplace_back(key.first, this->LeafTable[key.second].Weight);
        }
      }
    }
    below.Build(filter);
    above.Build(filter);
    size_t split = begin + 1;
    miss = VTK_DOUBLE_MAX;
    double leftLeaves = 0.0;
    double leftWeight = 0.0;
    for (size_t u = begin; u + 1 < end; ++u)
    {
      leftLeaves += static_cast<double>(this->Units[u].Leaves);
      leftWeight += this->Units[u].Weight;
      const double a = this->Units[u].Centroid[axis];
      const double b = this->Units[u + 1].Centroid[axis];
      if (a == b)
      {
        continue;
      }
      double m = std::abs(leftLeaves - fraction * leaves) / leaves;
      if (!this->LeavesOnly)
      {
        const double plane = 0.5 * (a + b);
        // Every leaf of the left side reaches the left half-space (nearly: its unit's centroid
        // is there), so the rest of those that do are the right side's, the left's ghosts.
        const auto l = below.AtMost(plane);
        const auto r = above.AtMost(-plane);
        const double drawnLeft = leftLeaves + std::max(l.first - leftLeaves, 0.0);
        const double drawnRight =
          (leaves - leftLeaves) + std::max(r.first - (leaves - leftLeaves), 0.0);
        const double weightLeft = leftWeight + std::max(l.second - leftWeight, 0.0);
        const double weightRight =
          (weight - leftWeight) + std::max(r.second - (weight - leftWeight), 0.0);
        m = std::abs(drawnLeft / (drawnLeft + drawnRight) - fraction);
        if (weightLeft + weightRight > 0.0)
        {
          m = std::max(m, std::abs(weightLeft / (weightLeft + weightRight) - fraction));
        }
      }
      if (m < miss)
      {
        miss = m;
        split = u + 1;
      }
    }
    return split;
  }

  // Recursive k-d bisection of units[begin, end) among pieces [piece, piece + count) inside
  // box. LeavesOnly: by leaf count along the longest extent of the centroids, count / 2 pieces
  // on the left. Otherwise along the axis, and with the left share (count / 2 or the rest),
  // whose best plane balances both the drawn leaves and the weight best.
  void Bisect(size_t begin, size_t end, int piece, int count, const std::array<double, 6>& box)
  {
    if (count == 1 || end - begin <= 1)
    {
      for (size_t u = begin; u < end; ++u)
      {
        this->Sorted.push_back(this->Units[u]);
        this->UnitPiece.push_back(piece);
      }
      for (int p = piece; p < piece + count; ++p)
      {
        this->Boxes[p] = box; // more pieces than units here: the others stay empty
      }
      return;
    }
    double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
    double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    for (size_t u = begin; u < end; ++u)
    {
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], this->Units[u].Centroid[k]);
        hi[k] = std::max(hi[k], this->Units[u].Centroid[k]);
      }
    }
    int axis = 0;
    for (int k = 1; k < 3; ++k)
    {
      if (hi[k] - lo[k] > hi[axis] - lo[axis])
      {
        axis = k;
      }
    }
    int left = count / 2;
    const int choice =
      this->NextChoice < this->Choices.size() ? this->Choices[this->NextChoice] : -1;
    ++this->NextChoice;
    if (!this->LeavesOnly && choice >= 0 && hi[choice / 2] > lo[choice / 2])
    {
      axis = choice / 2;
      left = choice % 2 ? count - count / 2 : count / 2;
    }
    else if (!this->LeavesOnly)
    {
      double best = VTK_DOUBLE_MAX;
      int bestAxis = axis;
      int bestLeft = left;
      for (int k = 0; k < 3; ++k)
      {
        for (int l : { count / 2, count - count / 2 })
        {
          double m = 0.0;
          if (hi[k] > lo[k] && (this->BestSplit(begin, end, k, double(l) / count, m), m < best))
          {
            best = m;
            bestAxis = k;
            bestLeft = l;
          }
        }
      }
      axis = bestAxis;
      left = bestLeft;
    }
    double miss = 0.0;
    const size_t split = this->BestSplit(begin, end, axis, double(left) / count, miss);
    const double plane =
      0.5 * (this->Units[split - 1].Centroid[axis] + this->Units[split].Centroid[axis]);
    std::array<double, 6> leftBox = box;
    std::array<double, 6> rightBox = box;
    leftBox[2 * axis + 1] = plane;
    rightBox[2 * axis] = plane;
    this->Bisect(begin, split, piece, left, leftBox);
    this->Bisect(split, end, piece + left, count - left, rightBox);
  }

  // Partition all units among `pieces` with the current Choices.
  void Run(int pieces)
  {
    const double inf = VTK_DOUBLE_MAX;
    this->UnitPiece.clear();
    this->Sorted.clear();
    this->NextChoice = 0;
    this->Boxes.assign(pieces, { -inf, inf, -inf, inf, -inf, inf });
    this->Bisect(0, this->Units.size(), 0, pieces, { -inf, inf, -inf, inf, -inf, inf });
  }

  // The worse of the max/min ratios over the pieces of the leaves and of the weight they draw,
  // ghosts included (ExtractPiece's test), for the last Run().
  double Imbalance() const
  {
    std::vector<double> drawn;
    std::vector<double> weight;
    this->Measure(drawn, weight);
    auto ratio = [](const std::vector<double>& v)
    {
      const auto range = std::minmax_element(v.begin(), v.end());
      return *range.first > 0.0 ? *range.second / *range.first : VTK_DOUBLE_MAX;
    };
    return std::max(ratio(drawn), ratio(weight));
  }

  // The leaves and the weight each piece of the last Run() holds, its ghosts included.
  void Measure(std::vector<double>& drawn, std::vector<double>& weight) const
  {
    const size_t pieces = this->Boxes.size();
    drawn.assign(pieces, 0.0);
    weight.assign(pieces, 0.0);
    for (size_t u = 0; u < this->Sorted.size(); ++u)
    {
      const Unit& unit = this->Sorted[u];
      for (vtkIdType k = 0; k < unit.Leaves; ++k)
      {
        const LeafInfo& leaf = this->LeafTable[unit.First + k];
        for (size_t p = 0; p < pieces; ++p)
        {
          if (static_cast<int>(p) == this->UnitPiece[u] ||
            BoxDistance2(leaf.Center, this->Boxes[p]) <= leaf.Reach * leaf.Reach)
          {
            drawn[p] += 1.0;
            weight[p] += leaf.Weight;
          }
        }
      }
    }
  }
};

// vtkSLIMMapper's test for a billboard it culls as facing away from a perspective eye
// (slimFacesAway in vtkSLIMBillboardMath.glsl): every point of the sphere of `support`
// radii has a gradient pointing away from the eye.
bool FacesAway(const vtkSLIMNode& node, const double eye[3], double support)
{
  const double* a = node.Coefficients;
  const double q = std::sqrt(
    a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + 0.5 * (a[3] * a[3] + a[4] * a[4] + a[5] * a[5]));
  const double r = node.Radius * support;
  double v[3];
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    v[k] = node.Center[k] - eye[k];
    d2 += v[k] * v[k];
  }
  const double d = std::sqrt(d2);
  if (d <= r)
  {
    return false;
  }
  const double g = std::sqrt(a[6] * a[6] + a[7] * a[7] + a[8] * a[8]);
  const double along = (v[0] * a[6] + v[1] * a[7] + v[2] * a[8]) / d;
  return along - g * (0.5 * vtkMath::Pi() * r / d) - 2.0 * q * r > 0.0;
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
    vtkSLIMTree::SharpKindArrayName(),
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
  this->OwnedWeight.clear();
  this->HeldLeaves.clear();
  this->HeldWeight.clear();
  this->NumberOfNodes = 0;
  this->Margin = 0.0;
  this->ErrorMessage = vtkSLIMTree::Check(tree);
  if (!this->ErrorMessage.empty())
  {
    return false;
  }
  double surface[6];
  vtkSLIMTree::GetSurfaceBounds(tree, surface);
  const double diagonal = std::sqrt((surface[1] - surface[0]) * (surface[1] - surface[0]) +
    (surface[3] - surface[2]) * (surface[3] - surface[2]) +
    (surface[5] - surface[4]) * (surface[5] - surface[4]));
  this->NearView = 1e-3 * diagonal;
  const std::vector<vtkSLIMNode> nodes = vtkSLIMTree::ToNodes(tree);
  const vtkIdType n = static_cast<vtkIdType>(nodes.size());
  std::vector<std::vector<vtkIdType>> children(n);
  std::vector<vtkIdType> roots;
  for (vtkIdType i = 0; i < n; ++i)
  {
    (nodes[i].Parent < 0 ? roots : children[nodes[i].Parent]).push_back(i);
  }
  const bool oriented = vtkSLIMTree::IsOriented(tree);
  // Leaf counts, weights and leaf-centre sums, children before parents (a post-order from a
  // stack).
  std::vector<vtkIdType> leaves(n, 0);
  std::vector<double> weights(n, 0.0);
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
      weights[i] = this->LeafWeight(nodes[i], oriented);
      for (int k = 0; k < 3; ++k)
      {
        sums[i][k] = nodes[i].Center[k];
      }
    }
    const vtkIdType parent = nodes[i].Parent;
    if (parent >= 0)
    {
      leaves[parent] += leaves[i];
      weights[parent] += weights[i];
      for (int k = 0; k < 3; ++k)
      {
        sums[parent][k] += sums[i][k];
      }
    }
  }
  vtkIdType totalLeaves = 0;
  double totalWeight = 0.0;
  for (vtkIdType r : roots)
  {
    totalLeaves += leaves[r];
    totalWeight += weights[r];
  }
  const int pieces = this->NumberOfPieces;
  if (totalLeaves < pieces)
  {
    std::ostringstream s;
    s << "the tree has " << totalLeaves << " leaves, fewer than the " << pieces << " pieces";
    this->ErrorMessage = s.str();
    return false;
  }

  // Units: subtrees of at most 1/(16 N) (weighted: 1/(64 N)) of the leaves and of the weight,
  // or leaves.
  // Finer units for the weighted modes: two criteria to meet at once.
  const int grain = this->BalanceMode == BALANCE_LEAVES ? 16 : 64;
  const vtkIdType largest = std::max<vtkIdType>(1, totalLeaves / (grain * pieces));
  const double heaviest = totalWeight / (grain * pieces);
  // The partition in a frame (rows: its axes): unit centroids and leaf centres in frame
  // coordinates, the greedy bisection and, weighted, the search over the first two choices.
  auto partitionIn = [&](const std::array<double, 9>& frame, Splitter& splitter)
  {
    splitter.LeavesOnly = this->BalanceMode == BALANCE_LEAVES;
    std::vector<vtkIdType> work(roots.rbegin(), roots.rend());
    std::vector<vtkIdType> below;
    while (!work.empty())
    {
      const vtkIdType i = work.back();
      work.pop_back();
      if ((leaves[i] > largest || weights[i] > heaviest) && !children[i].empty())
      {
        work.insert(work.end(), children[i].rbegin(), children[i].rend());
        continue;
      }
      Unit u;
      u.Root = i;
      u.Leaves = leaves[i];
      u.Weight = weights[i];
      u.First = splitter.LeafTable.size();
      double centroid[3];
      for (int k = 0; k < 3; ++k)
      {
        centroid[k] = sums[i][k] / static_cast<double>(leaves[i]);
      }
      ToFrame(frame, centroid, u.Centroid);
      splitter.Units.push_back(u);
      // Its leaves, for the ghost counts.
      below.assign(1, i);
      while (!below.empty())
      {
        const vtkIdType j = below.back();
        below.pop_back();
        below.insert(below.end(), children[j].begin(), children[j].end());
        if (children[j].empty())
        {
          LeafInfo leaf;
          ToFrame(frame, nodes[j].Center, leaf.Center);
          leaf.Reach = this->GhostRadiusFactor * nodes[j].Radius + 1e-3 * diagonal;
          leaf.Weight = weights[j];
          splitter.LeafTable.push_back(leaf);
        }
      }
    }
    splitter.Run(pieces);
    if (splitter.LeavesOnly || pieces < 2)
    {
      return 1.0;
    }
    // The greedy bisection balances each plane on its own; try every axis and share for the
    // first two bisections too (36 partitions at most, each measured with its ghosts) and
    // keep the best, where that costs less than about 2e8 leaf-box tests.
    const double cost = static_cast<double>(totalLeaves) * pieces;
    std::vector<int> best;
    double bestImbalance = splitter.Imbalance();
    for (int first = 0; first < 6 && 36.0 * cost < 2e8; ++first)
    {
      for (int second = 0; second < 6; ++second)
      {
        splitter.Choices = { first, second };
        splitter.Run(pieces);
        const double imbalance = splitter.Imbalance();
        if (imbalance < bestImbalance)
        {
          bestImbalance = imbalance;
          best = splitter.Choices;
        }
      }
    }
    splitter.Choices = best;
    splitter.Run(pieces);
    return bestImbalance;
  };

  // The world's axes; from a view point also a frame whose third axis is the view direction
  // towards the surface's centre (its other planes split the screen, each side near and far,
  // facing and not, as the whole), and the better of the two.
  this->Frame = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  Splitter world;
  const double worldImbalance = partitionIn(this->Frame, world);
  Splitter viewSplit;
  Splitter* chosen = &world;
  if (this->BalanceMode == BALANCE_VIEW_FOOTPRINT && pieces > 1)
  {
    double w[3];
    for (int k = 0; k < 3; ++k)
    {
      w[k] = 0.5 * (surface[2 * k] + surface[2 * k + 1]) - this->ViewPoint[k];
    }
    if (vtkMath::Normalize(w) > 0.0)
    {
      int least = 0;
      for (int k = 1; k < 3; ++k)
      {
        least = std::abs(w[k]) < std::abs(w[least]) ? k : least;
      }
      double e[3] = { 0.0, 0.0, 0.0 };
      e[least] = 1.0;
      double u[3];
      double v[3];
      vtkMath::Cross(w, e, u);
      vtkMath::Normalize(u);
      vtkMath::Cross(w, u, v);
      const std::array<double, 9> frame = { u[0], u[1], u[2], v[0], v[1], v[2], w[0], w[1], w[2] };
      if (partitionIn(frame, viewSplit) < worldImbalance)
      {
        chosen = &viewSplit;
        this->Frame = frame;
      }
    }
  }
  Splitter& splitter = *chosen;
  {
    std::vector<double> held;
    splitter.Measure(held, this->HeldWeight);
    this->HeldLeaves.assign(held.begin(), held.end());
  }
  this->Boxes = splitter.Boxes;
  std::vector<int> owner(n, -1);
  const std::vector<int>& unitPiece = splitter.UnitPiece;
  const std::vector<Unit>& sorted = splitter.Sorted;

  this->OwnedLeaves.assign(pieces, 0);
  this->OwnedWeight.assign(pieces, 0.0);
  for (size_t u = 0; u < sorted.size(); ++u)
  {
    const int piece = unitPiece[u];
    this->OwnedLeaves[piece] += sorted[u].Leaves;
    this->OwnedWeight[piece] += sorted[u].Weight;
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
  this->Margin = 1e-3 * diagonal;
  return true;
}

//------------------------------------------------------------------------------
double vtkSLIMTreePartition::LeafWeight(const vtkSLIMNode& node, bool oriented) const
{
  switch (this->BalanceMode)
  {
    case BALANCE_SUPPORT_AREA:
      return node.Radius * node.Radius;
    case BALANCE_VIEW_FOOTPRINT:
    {
      // A sphere of radius r at distance d projects to a disc of angular radius asin(r / d):
      // its area on a screen at unit distance is about r^2 / (d^2 - r^2). Pass 1 draws the
      // support sphere, culled by the sphere itself; pass 2 the blend sphere, culled by it
      // grown by the mapper's default ProximityFactor (1).
      double d2 = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        d2 += (node.Center[k] - this->ViewPoint[k]) * (node.Center[k] - this->ViewPoint[k]);
      }
      double weight = 0.0;
      const double blend = this->GhostRadiusFactor;
      for (const auto& pass : { std::make_pair(1.0, 1.0), std::make_pair(blend, blend + 1.0) })
      {
        if (oriented && FacesAway(node, this->ViewPoint, pass.second))
        {
          continue;
        }
        const double r2 = node.Radius * node.Radius * pass.first * pass.first;
        weight += r2 / std::max(d2 - r2, std::max(this->NearView * this->NearView, r2 * 1e-2));
      }
      return weight;
    }
    default:
      return 1.0;
  }
}

//------------------------------------------------------------------------------
double vtkSLIMTreePartition::GetOwnedWeight(int piece) const
{
  return (piece >= 0 && piece < static_cast<int>(this->OwnedWeight.size()))
    ? this->OwnedWeight[piece]
    : 0.0;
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
vtkIdType vtkSLIMTreePartition::GetNumberOfHeldLeaves(int piece) const
{
  return (piece >= 0 && piece < static_cast<int>(this->HeldLeaves.size())) ? this->HeldLeaves[piece]
                                                                           : 0;
}

//------------------------------------------------------------------------------
double vtkSLIMTreePartition::GetHeldWeight(int piece) const
{
  return (piece >= 0 && piece < static_cast<int>(this->HeldWeight.size())) ? this->HeldWeight[piece]
                                                                           : 0.0;
}

//------------------------------------------------------------------------------
void vtkSLIMTreePartition::GetRegionFrame(double frame[9]) const
{
  std::copy(this->Frame.begin(), this->Frame.end(), frame);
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
      double c[3];
      ToFrame(this->Frame, nodes[i].Center, c);
      if (BoxDistance2(c, box) <= reach * reach)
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
    // The sharp rows follow the piece's nodes (FromNodes), never the whole tree's.
    vtkAbstractArray* in = inFD->GetAbstractArray(a);
    if (in && in->GetName() && !outFD->HasArray(in->GetName()) &&
      std::string(in->GetName()) != vtkSLIMTree::SharpCoefficientsArrayName())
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
  vtkNew<vtkDoubleArray> frame;
  frame->SetName(RegionFrameArrayName());
  for (double f : this->Frame)
  {
    frame->InsertNextValue(f);
  }
  outFD->AddArray(frame);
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
  os << indent << "BalanceMode: " << this->BalanceMode << "\n";
  os << indent << "ViewPoint: " << this->ViewPoint[0] << " " << this->ViewPoint[1] << " "
     << this->ViewPoint[2] << "\n";
  for (size_t p = 0; p < this->OwnedLeaves.size(); ++p)
  {
    os << indent << "Piece " << p << ": " << this->OwnedLeaves[p] << " leaves, weight "
       << this->OwnedWeight[p] << "\n";
  }
}
