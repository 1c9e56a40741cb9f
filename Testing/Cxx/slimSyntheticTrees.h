// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file slimSyntheticTrees.h
 * @brief SLIM trees built in code from analytic surfaces, for tests and benchmarks
 * (header only, not part of any library). The one place the tests' synthetic trees come
 * from (the rendering tests, the CPU tests and BenchImplicitFunction).
 *
 * All polynomials use the schema's order (x^2, y^2, z^2, xy, yz, zx, x, y, z, 1) in
 * coordinates local to the node centre, f < 0 inside.
 *
 * Building blocks: SphereCoefficients / SphereNode (a sphere, |grad f| = 1 on it) and
 * Torus::Quadric / TorusPatch (a second-order patch of the torus at (u, v)).
 *
 * Multi-node trees of the CPU tests (MakeSphereTree, MakeTorusTree):
 * - Sphere: every node, at any level, carries the exact sphere quadric in its own local
 *   coordinates, f(y) = (|y + c - o|^2 - r^2) / (2 r), so every cut of the tree has the
 *   sphere as its exact zero set and |grad f| = 1 on it.
 * - Torus: leaves at a (u, v) grid carry the second-order Taylor expansion of the torus'
 *   signed distance at their surface point, f(y) = n.y + (k_u (t_u.y)^2 + k_v (t_v.y)^2)/2.
 *
 * Their hierarchies come from a recursive median split of the leaves (a binary tree); an
 * inner node sits at the mean of its children's centres with the smallest radius that
 * contains their supports, and its Error is its radius (so an error cut is a radius cut).
 *
 * Trees of the rendering tests (fixed node layouts, their baselines depend on them):
 * SphereTree, EllipsoidTree, PlaneTree (one node each), TorusTree (osculating spheres under
 * one root per ring sector) and TorusPatchTree (levels of torus patches on (u, v) grids).
 */
#ifndef slimSyntheticTrees_h
#define slimSyntheticTrees_h

#include "vtkSLIMNode.h"
#include "vtkSLIMTree.h"

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

namespace slimtest
{
constexpr double Pi = 3.14159265358979323846;

/// Coefficients of the sphere of `radius` centred at `offset` from the node centre:
/// |y - offset|^2 - radius^2, scaled by 1 / (2 radius) so that |grad f| = 1 on the sphere.
inline void SphereCoefficients(const double offset[3], double radius, double a[10])
{
  const double s = 1.0 / (2.0 * radius);
  a[0] = a[1] = a[2] = s;
  a[3] = a[4] = a[5] = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    a[6 + k] = -2.0 * offset[k] * s;
  }
  a[9] =
    (offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2] - radius * radius) * s;
}

/// Exact quadric of the sphere (centre o, radius r) in coordinates local to c.
inline void SphereQuadric(const double o[3], double r, const double c[3], double a[10])
{
  const double offset[3] = { o[0] - c[0], o[1] - c[1], o[2] - c[2] };
  SphereCoefficients(offset, r, a);
}

/// A node at `centre` whose polynomial is the sphere of `radius` about centre + offset.
inline vtkSLIMNode SphereNode(const double centre[3],
  const double offset[3],
  double radius,
  double support)
{
  vtkSLIMNode node;
  for (int k = 0; k < 3; ++k)
  {
    node.Center[k] = centre[k];
  }
  node.Radius = support;
  SphereCoefficients(offset, radius, node.Coefficients);
  return node;
}

/// Torus around the z axis through `Center`: major radius R, minor radius r.
struct Torus
{
  double Center[3] = { 0.0, 0.0, 0.0 };
  double R = 1.0;
  double r = 0.4;

  void Point(double u, double v, double p[3], double n[3]) const
  {
    n[0] = std::cos(v) * std::cos(u);
    n[1] = std::cos(v) * std::sin(u);
    n[2] = std::sin(v);
    const double rho = this->R + this->r * std::cos(v);
    p[0] = this->Center[0] + rho * std::cos(u);
    p[1] = this->Center[1] + rho * std::sin(u);
    p[2] = this->Center[2] + this->r * std::sin(v);
  }

  /// Signed distance (negative inside).
  double Distance(const double x[3]) const
  {
    const double dx = x[0] - this->Center[0], dy = x[1] - this->Center[1];
    const double dz = x[2] - this->Center[2];
    const double q = std::sqrt(dx * dx + dy * dy) - this->R;
    return std::sqrt(q * q + dz * dz) - this->r;
  }

  /// Second-order Taylor expansion of the signed distance at P(u, v), local to P(u, v).
  void Quadric(double u, double v, double a[10]) const
  {
    double p[3], n[3];
    this->Point(u, v, p, n);
    const double tu[3] = { -std::sin(u), std::cos(u), 0.0 };
    const double tv[3] = { -std::sin(v) * std::cos(u), -std::sin(v) * std::sin(u), std::cos(v) };
    const double ku = std::cos(v) / (this->R + this->r * std::cos(v));
    const double kv = 1.0 / this->r;
    double Q[3][3];
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        Q[i][j] = 0.5 * (ku * tu[i] * tu[j] + kv * tv[i] * tv[j]);
      }
    }
    a[0] = Q[0][0];
    a[1] = Q[1][1];
    a[2] = Q[2][2];
    a[3] = 2 * Q[0][1];
    a[4] = 2 * Q[1][2];
    a[5] = 2 * Q[2][0];
    a[6] = n[0];
    a[7] = n[1];
    a[8] = n[2];
    a[9] = 0.0;
  }
};

/// n points spread evenly over the unit sphere (Fibonacci lattice).
inline std::vector<double> FibonacciSphere(int n)
{
  std::vector<double> pts(3 * static_cast<size_t>(n));
  const double golden = Pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double rr = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * i;
    pts[3 * i] = rr * std::cos(phi);
    pts[3 * i + 1] = rr * std::sin(phi);
    pts[3 * i + 2] = z;
  }
  return pts;
}

/**
 * Appends a binary hierarchy above `leaves` (indices into `nodes`) by recursive median
 * splits; `polynomial(centre, a)` gives an inner node's coefficients (or nullptr to copy
 * the first child's). Returns the index of the subtree root.
 */
template<typename PolyFn>
inline vtkIdType BuildHierarchy(std::vector<vtkSLIMNode>& nodes,
  std::vector<vtkIdType> leaves,
  PolyFn polynomial)
{
  if (leaves.size() == 1)
  {
    return leaves[0];
  }
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (vtkIdType i : leaves)
  {
    for (int d = 0; d < 3; ++d)
    {
      lo[d] = std::min(lo[d], nodes[i].Center[d]);
      hi[d] = std::max(hi[d], nodes[i].Center[d]);
    }
  }
  int axis = 0;
  for (int d = 1; d < 3; ++d)
  {
    axis = (hi[d] - lo[d] > hi[axis] - lo[axis]) ? d : axis;
  }
  const size_t mid = leaves.size() / 2;
  std::nth_element(leaves.begin(),
    leaves.begin() + mid,
    leaves.end(),
    [&](vtkIdType a, vtkIdType b) { return nodes[a].Center[axis] < nodes[b].Center[axis]; });
  std::vector<vtkIdType> left(leaves.begin(), leaves.begin() + mid);
  std::vector<vtkIdType> right(leaves.begin() + mid, leaves.end());
  const vtkIdType l = BuildHierarchy(nodes, left, polynomial);
  const vtkIdType r = BuildHierarchy(nodes, right, polynomial);
  vtkSLIMNode parent;
  for (int d = 0; d < 3; ++d)
  {
    parent.Center[d] = 0.5 * (nodes[l].Center[d] + nodes[r].Center[d]);
  }
  for (vtkIdType c : { l, r })
  {
    double dist = 0.0;
    for (int d = 0; d < 3; ++d)
    {
      dist += (nodes[c].Center[d] - parent.Center[d]) * (nodes[c].Center[d] - parent.Center[d]);
    }
    parent.Radius = std::max(parent.Radius, std::sqrt(dist) + nodes[c].Radius);
  }
  parent.Error = parent.Radius;
  polynomial(parent.Center, parent.Coefficients);
  const vtkIdType id = static_cast<vtkIdType>(nodes.size());
  nodes.push_back(parent);
  nodes[l].Parent = id;
  nodes[r].Parent = id;
  return id;
}

/**
 * Sphere (centre o, radius r) tiled with `leaves` nodes of radius `radiusFactor` times
 * the mean leaf spacing; with `hierarchy`, a binary tree above them, else a flat list of
 * root leaves.
 */
inline vtkSmartPointer<vtkPolyData> MakeSphereTree(int leaves,
  const double o[3],
  double r,
  bool hierarchy = true,
  double radiusFactor = 1.0)
{
  const std::vector<double> pts = FibonacciSphere(leaves);
  const double spacing = r * std::sqrt(4.0 * Pi / leaves);
  std::vector<vtkSLIMNode> nodes(static_cast<size_t>(leaves));
  std::vector<vtkIdType> ids(static_cast<size_t>(leaves));
  for (int i = 0; i < leaves; ++i)
  {
    for (int d = 0; d < 3; ++d)
    {
      nodes[i].Center[d] = o[d] + r * pts[3 * i + d];
    }
    nodes[i].Radius = radiusFactor * spacing;
    SphereQuadric(o, r, nodes[i].Center, nodes[i].Coefficients);
    ids[i] = i;
  }
  if (hierarchy && leaves > 1)
  {
    BuildHierarchy(
      nodes, ids, [o, r](const double c[3], double a[10]) { SphereQuadric(o, r, c, a); });
  }
  return vtkSLIMTree::FromNodes(nodes, true);
}

/// Torus leaves on an nu x nv grid of (u, v) (offset by half a cell in v), radius
/// `radiusFactor` times the larger local grid spacing; optional hierarchy (inner nodes
/// copy the Taylor quadric of the surface point nearest to their centre).
inline vtkSmartPointer<vtkPolyData> MakeTorusTree(const Torus& torus,
  int nu,
  int nv,
  bool hierarchy = false,
  double radiusFactor = 1.0)
{
  std::vector<vtkSLIMNode> nodes;
  nodes.reserve(2 * static_cast<size_t>(nu) * nv);
  std::vector<vtkIdType> ids;
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const double u = 2 * Pi * i / nu, v = 2 * Pi * (j + 0.5) / nv;
      vtkSLIMNode node;
      double n[3];
      torus.Point(u, v, node.Center, n);
      const double du = 2 * Pi * (torus.R + torus.r * std::cos(v)) / nu;
      const double dv = 2 * Pi * torus.r / nv;
      node.Radius = radiusFactor * std::max(du, dv);
      torus.Quadric(u, v, node.Coefficients);
      ids.push_back(static_cast<vtkIdType>(nodes.size()));
      nodes.push_back(node);
    }
  }
  if (hierarchy)
  {
    const Torus t = torus;
    BuildHierarchy(nodes,
      ids,
      [t](const double c[3], double a[10])
      {
        const double u = std::atan2(c[1] - t.Center[1], c[0] - t.Center[0]);
        const double rho = std::hypot(c[0] - t.Center[0], c[1] - t.Center[1]) - t.R;
        const double v = std::atan2(c[2] - t.Center[2], rho);
        double p[3], n[3];
        t.Point(u, v, p, n);
        t.Quadric(u, v, a);
        // Shift the expansion from p to the node centre c: f(y') with y' = y + (c - p).
        const double s[3] = { c[0] - p[0], c[1] - p[1], c[2] - p[2] };
        const double g0[3] = { 2 * a[0] * s[0] + a[3] * s[1] + a[5] * s[2] + a[6],
          2 * a[1] * s[1] + a[3] * s[0] + a[4] * s[2] + a[7],
          2 * a[2] * s[2] + a[4] * s[1] + a[5] * s[0] + a[8] };
        const double f0 = a[0] * s[0] * s[0] + a[1] * s[1] * s[1] + a[2] * s[2] * s[2] +
          a[3] * s[0] * s[1] + a[4] * s[1] * s[2] + a[5] * s[2] * s[0] + a[6] * s[0] + a[7] * s[1] +
          a[8] * s[2] + a[9];
        a[6] = g0[0];
        a[7] = g0[1];
        a[8] = g0[2];
        a[9] = f0;
      });
  }
  return vtkSLIMTree::FromNodes(nodes, true);
}

/// One-node tree: the sphere of `radius` about the node centre, support `support`.
inline vtkSmartPointer<vtkPolyData> SphereTree(double cx,
  double cy,
  double cz,
  double radius,
  double support)
{
  const double c[3] = { cx, cy, cz };
  const double zero[3] = { 0.0, 0.0, 0.0 };
  return vtkSLIMTree::FromNodes({ SphereNode(c, zero, radius, support) }, true);
}

/// One-node tree: the ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 (about the centre).
inline vtkSmartPointer<vtkPolyData>
EllipsoidTree(double cx, double cy, double cz, double a, double b, double c, double support)
{
  vtkSLIMNode node;
  node.Center[0] = cx;
  node.Center[1] = cy;
  node.Center[2] = cz;
  node.Radius = support;
  const double s = 0.5 * std::min({ a, b, c });
  node.Coefficients[0] = s / (a * a);
  node.Coefficients[1] = s / (b * b);
  node.Coefficients[2] = s / (c * c);
  node.Coefficients[9] = -s;
  return vtkSLIMTree::FromNodes({ node }, true);
}

/// One-node tree: the plane n . x = 0 through the centre (a linear node), support R.
inline vtkSmartPointer<vtkPolyData> PlaneTree(double cx,
  double cy,
  double cz,
  const double n[3],
  double support)
{
  vtkSLIMNode node;
  node.Center[0] = cx;
  node.Center[1] = cy;
  node.Center[2] = cz;
  node.Radius = support;
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (int k = 0; k < 3; ++k)
  {
    node.Coefficients[6 + k] = n[k] / len;
  }
  return vtkSLIMTree::FromNodes({ node }, true);
}

/**
 * A torus (tube radius r about a circle of radius R0 in the xy plane) tiled with
 * `nu` x `nv` leaves, each the osculating sphere of the tube at its centre (exact along
 * the tube's circle, approximate along the ring), under one root per ring sector (so the
 * tree has two levels). Support radius `support`.
 */
inline vtkSmartPointer<vtkPolyData> TorusTree(double R0, double r, int nu, int nv, double support)
{
  std::vector<vtkSLIMNode> nodes;
  for (int i = 0; i < nu; ++i)
  {
    const double u = 2.0 * Pi * i / nu;
    // Root: the whole tube around this sector, a sphere about the ring point.
    const double ring[3] = { R0 * std::cos(u), R0 * std::sin(u), 0.0 };
    const double zero[3] = { 0.0, 0.0, 0.0 };
    vtkSLIMNode root = SphereNode(ring, zero, r, r + 2.0 * Pi * R0 / nu);
    root.Error = 1.0;
    const vtkIdType rootId = static_cast<vtkIdType>(nodes.size());
    nodes.push_back(root);
    for (int j = 0; j < nv; ++j)
    {
      const double v = 2.0 * Pi * j / nv;
      const double n[3] = { std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v) };
      const double p[3] = { ring[0] + r * n[0], ring[1] + r * n[1], r * n[2] };
      const double offset[3] = { -r * n[0], -r * n[1], -r * n[2] };
      vtkSLIMNode leaf = SphereNode(p, offset, r, support);
      leaf.Parent = rootId;
      nodes.push_back(leaf);
    }
  }
  return vtkSLIMTree::FromNodes(nodes, true);
}
/// Second-order patch of the torus (ring radius R0, tube radius r) at angles (u, v): the
/// quadric f(x) = n.x + (k1 (e1.x)^2 + k2 (e2.x)^2) / 2 in coordinates local to the point.
inline vtkSLIMNode TorusPatch(double R0, double r, double u, double v, double support)
{
  Torus torus;
  torus.R = R0;
  torus.r = r;
  vtkSLIMNode node;
  double n[3];
  torus.Point(u, v, node.Center, n);
  node.Radius = support;
  torus.Quadric(u, v, node.Coefficients);
  return node;
}

/**
 * A multi-level torus tree of second-order patches: level l has nu * f^l x nv * f^l nodes
 * on a regular (u, v) grid, each the child of the level-(l-1) node whose grid cell holds
 * it, with support 1.6 x the level's largest grid spacing. `levels` >= 1; the finest level
 * holds the leaves. Error = the level's spacing (coarser = larger).
 */
inline vtkSmartPointer<vtkPolyData> TorusPatchTree(double R0,
  double r,
  int nu,
  int nv,
  int factor,
  int levels)
{
  std::vector<vtkSLIMNode> nodes;
  std::vector<vtkIdType> previous; // ids of the previous level, row-major (i, j)
  int pu = 0, pv = 0;
  for (int l = 0, lu = nu, lv = nv; l < levels; ++l, lu *= factor, lv *= factor)
  {
    const double spacing = std::max(2.0 * Pi * (R0 + r) / lu, 2.0 * Pi * r / lv);
    std::vector<vtkIdType> current;
    current.reserve(static_cast<size_t>(lu) * lv);
    for (int i = 0; i < lu; ++i)
    {
      for (int j = 0; j < lv; ++j)
      {
        vtkSLIMNode node =
          TorusPatch(R0, r, 2.0 * Pi * (i + 0.5) / lu, 2.0 * Pi * (j + 0.5) / lv, 1.6 * spacing);
        node.Error = (l + 1 < levels) ? spacing : 0.0;
        node.Parent = l == 0 ? -1 : previous[static_cast<size_t>(i / factor) * pv + j / factor];
        current.push_back(static_cast<vtkIdType>(nodes.size()));
        nodes.push_back(node);
      }
    }
    previous.swap(current);
    pu = lu;
    pv = lv;
  }
  (void)pu;
  return vtkSLIMTree::FromNodes(nodes, true);
}
} // namespace slimtest

#endif
