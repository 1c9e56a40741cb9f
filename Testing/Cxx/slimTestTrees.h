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
} // namespace slimtest

#endif
