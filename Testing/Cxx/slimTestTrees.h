// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file slimTestTrees.h
 * @brief Analytic SLIM trees for tests (header only, tests only).
 *
 * All polynomials use the schema's order (x^2, y^2, z^2, xy, yz, zx, x, y, z, 1) in
 * coordinates local to the node centre, f < 0 inside.
 */
#ifndef slimTestTrees_h
#define slimTestTrees_h

#include "vtkPolyData.h"
#include "vtkSLIMTree.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <vector>

namespace slimtest
{
/// A node whose polynomial is the sphere |x - (centre + offset)|^2 - radius^2, scaled by
/// 1 / (2 radius) so that |grad f| = 1 on the sphere.
inline vtkSLIMNode SphereNode(const double centre[3], const double offset[3], double radius,
  double support)
{
  vtkSLIMNode node;
  for (int k = 0; k < 3; ++k)
  {
    node.Center[k] = centre[k];
  }
  node.Radius = support;
  const double s = 1.0 / (2.0 * radius);
  node.Coefficients[0] = node.Coefficients[1] = node.Coefficients[2] = s;
  node.Coefficients[6] = -2.0 * offset[0] * s;
  node.Coefficients[7] = -2.0 * offset[1] * s;
  node.Coefficients[8] = -2.0 * offset[2] * s;
  node.Coefficients[9] =
    (offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2] - radius * radius) * s;
  return node;
}

/// One-node tree: the sphere of `radius` about the node centre, support `support`.
inline vtkSmartPointer<vtkPolyData> SphereTree(
  double cx, double cy, double cz, double radius, double support)
{
  const double c[3] = { cx, cy, cz };
  const double zero[3] = { 0.0, 0.0, 0.0 };
  return vtkSLIMTree::FromNodes({ SphereNode(c, zero, radius, support) }, true);
}

/// One-node tree: the ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 (about the centre).
inline vtkSmartPointer<vtkPolyData> EllipsoidTree(
  double cx, double cy, double cz, double a, double b, double c, double support)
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
inline vtkSmartPointer<vtkPolyData> PlaneTree(
  double cx, double cy, double cz, const double n[3], double support)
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
inline vtkSmartPointer<vtkPolyData> TorusTree(
  double R0, double r, int nu, int nv, double support)
{
  const double pi = 3.14159265358979323846;
  std::vector<vtkSLIMNode> nodes;
  for (int i = 0; i < nu; ++i)
  {
    const double u = 2.0 * pi * i / nu;
    // Root: the whole tube around this sector, a sphere about the ring point.
    const double ring[3] = { R0 * std::cos(u), R0 * std::sin(u), 0.0 };
    const double zero[3] = { 0.0, 0.0, 0.0 };
    vtkSLIMNode root = SphereNode(ring, zero, r, r + 2.0 * pi * R0 / nu);
    root.Error = 1.0;
    const vtkIdType rootId = static_cast<vtkIdType>(nodes.size());
    nodes.push_back(root);
    for (int j = 0; j < nv; ++j)
    {
      const double v = 2.0 * pi * j / nv;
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
  const double n[3] = { std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v) };
  const double e1[3] = { -std::sin(u), std::cos(u), 0.0 };
  const double e2[3] = { -std::sin(v) * std::cos(u), -std::sin(v) * std::sin(u), std::cos(v) };
  const double k1 = std::cos(v) / (R0 + r * std::cos(v));
  const double k2 = 1.0 / r;
  vtkSLIMNode node;
  node.Center[0] = (R0 + r * std::cos(v)) * std::cos(u);
  node.Center[1] = (R0 + r * std::cos(v)) * std::sin(u);
  node.Center[2] = r * std::sin(v);
  node.Radius = support;
  auto q = [&](int a, int b) { return 0.5 * (k1 * e1[a] * e1[b] + k2 * e2[a] * e2[b]); };
  node.Coefficients[0] = q(0, 0);
  node.Coefficients[1] = q(1, 1);
  node.Coefficients[2] = q(2, 2);
  node.Coefficients[3] = 2.0 * q(0, 1);
  node.Coefficients[4] = 2.0 * q(1, 2);
  node.Coefficients[5] = 2.0 * q(2, 0);
  node.Coefficients[6] = n[0];
  node.Coefficients[7] = n[1];
  node.Coefficients[8] = n[2];
  return node;
}

/**
 * A multi-level torus tree of second-order patches: level l has nu * f^l x nv * f^l nodes
 * on a regular (u, v) grid, each the child of the level-(l-1) node whose grid cell holds
 * it, with support 1.6 x the level's largest grid spacing. `levels` >= 1; the finest level
 * holds the leaves. Error = the level's spacing (coarser = larger).
 */
inline vtkSmartPointer<vtkPolyData> TorusPatchTree(
  double R0, double r, int nu, int nv, int factor, int levels)
{
  const double pi = 3.14159265358979323846;
  std::vector<vtkSLIMNode> nodes;
  std::vector<vtkIdType> previous; // ids of the previous level, row-major (i, j)
  int pu = 0, pv = 0;
  for (int l = 0, lu = nu, lv = nv; l < levels; ++l, lu *= factor, lv *= factor)
  {
    const double spacing = std::max(2.0 * pi * (R0 + r) / lu, 2.0 * pi * r / lv);
    std::vector<vtkIdType> current;
    current.reserve(static_cast<size_t>(lu) * lv);
    for (int i = 0; i < lu; ++i)
    {
      for (int j = 0; j < lv; ++j)
      {
        vtkSLIMNode node =
          TorusPatch(R0, r, 2.0 * pi * (i + 0.5) / lu, 2.0 * pi * (j + 0.5) / lv, 1.6 * spacing);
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
