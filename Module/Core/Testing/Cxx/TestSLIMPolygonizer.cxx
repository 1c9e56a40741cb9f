// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMPolygonizer on analytic trees: the vertices lie on the sphere and the torus, the
// mesh is closed and manifold (every edge in exactly two triangles), has the right Euler
// characteristic (2, 0), consistently oriented triangles and outward unit normals; the
// three resolution modes agree; the proximity gate removes a spurious sheet; bad input
// (empty, invalid tree, no selection, bad or absurd resolution) is refused with one line.
#include "vtkSLIMPolygonizer.h"

#include "vtkSLIMImplicitFunction.h"
#include "vtkSLIMSharpFunction.h"

#include "slimSyntheticTrees.h"
#include "slimTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <utility>

namespace
{
using slimtest::Expect;

struct MeshStats
{
  vtkIdType Points = 0;
  vtkIdType Triangles = 0;
  vtkIdType Edges = 0;
  vtkIdType NonManifoldEdges = 0; ///< edges not in exactly two triangles
  vtkIdType Misoriented = 0;      ///< edges used twice in the same direction
  vtkIdType InwardNormals = 0;    ///< vertex normals against the triangle normals
  vtkIdType Regions = 0;
  double MaxDistance = 0.0;
  double MaxNormalError = 0.0; ///< 1 - n . (analytic normal)
  long Euler() const { return static_cast<long>(Points - Edges + Triangles); }
};

/// Topology and geometry of `mesh` against a signed distance (and its gradient).
MeshStats Measure(vtkPolyData* mesh,
  const std::function<double(const double*)>& distance,
  const std::function<void(const double*, double*)>& normal)
{
  MeshStats s;
  s.Points = mesh->GetNumberOfPoints();
  s.Triangles = mesh->GetNumberOfPolys();
  std::map<std::pair<vtkIdType, vtkIdType>, int> edges; // (min, max) -> +1/-1 uses
  std::map<std::pair<vtkIdType, vtkIdType>, int> counts;
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(ids[k], p[k]);
    }
    const double a[3] = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
    const double b[3] = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
    const double c[3] = {
      a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]
    };
    double nsum[3] = { 0, 0, 0 };
    for (int k = 0; k < 3; ++k)
    {
      double nk[3];
      normals->GetTuple(ids[k], nk);
      for (int d = 0; d < 3; ++d)
      {
        nsum[d] += nk[d];
      }
      const vtkIdType u = ids[k], v = ids[(k + 1) % 3];
      const auto key = std::make_pair(std::min(u, v), std::max(u, v));
      edges[key] += u < v ? 1 : -1;
      counts[key] += 1;
    }
    s.InwardNormals += (c[0] * nsum[0] + c[1] * nsum[1] + c[2] * nsum[2] < 0.0) ? 1 : 0;
  }
  s.Edges = static_cast<vtkIdType>(counts.size());
  for (const auto& e : counts)
  {
    s.NonManifoldEdges += e.second != 2 ? 1 : 0;
    s.Misoriented += edges[e.first] != 0 ? 1 : 0;
  }
  for (vtkIdType i = 0; i < s.Points; ++i)
  {
    double x[3], n[3], m[3];
    mesh->GetPoint(i, x);
    s.MaxDistance = std::max(s.MaxDistance, std::abs(distance(x)));
    normals->GetTuple(i, n);
    normal(x, m);
    s.MaxNormalError = std::max(s.MaxNormalError, 1.0 - (n[0] * m[0] + n[1] * m[1] + n[2] * m[2]));
  }
  vtkNew<vtkPolyDataConnectivityFilter> conn;
  conn->SetInputData(mesh);
  conn->SetExtractionModeToAllRegions();
  conn->Update();
  s.Regions = conn->GetNumberOfExtractedRegions();
  return s;
}

void Report(const std::string& what, const MeshStats& s, double voxel)
{
  std::cout << what << ": " << s.Points << " points, " << s.Triangles << " triangles, " << s.Regions
            << " regions, Euler " << s.Euler() << ", " << s.NonManifoldEdges
            << " non-manifold edges, " << s.Misoriented << " misoriented, " << s.InwardNormals
            << " inward, max distance " << s.MaxDistance / voxel << " voxel, max normal error "
            << s.MaxNormalError << "\n";
}

void ExpectClosed(const std::string& what, const MeshStats& s, long euler)
{
  Expect(s.Triangles > 1000, what + ": a mesh");
  Expect(s.NonManifoldEdges == 0, what + ": watertight (every edge in two triangles)");
  Expect(s.Misoriented == 0, what + ": consistently oriented");
  Expect(s.InwardNormals == 0, what + ": normals on the triangles' outer side");
  Expect(s.Regions == 1, what + ": one piece");
  Expect(s.Euler() == euler, what + ": Euler characteristic " + std::to_string(euler));
}

void TestSphere()
{
  const double o[3] = { 0.3, -0.2, 0.1 };
  const double r = 1.0;
  auto tree = slimtest::MakeSphereTree(1500, o, r, true);
  auto dist = [o, r](const double* x)
  { return std::sqrt(vtkMath::Distance2BetweenPoints(x, o)) - r; };
  auto grad = [o](const double* x, double* n)
  {
    for (int d = 0; d < 3; ++d)
    {
      n[d] = x[d] - o[d];
    }
    vtkMath::Normalize(n);
  };
  vtkNew<vtkSLIMPolygonizer> poly;
  poly->SetInputData(tree);
  poly->SetNumberOfCellsAcrossDiagonal(64);
  poly->Update();
  Expect(std::string(poly->GetErrorMessage()).empty(), "sphere: no error");
  const double voxel = poly->GetLastVoxelSize();
  const MeshStats s = Measure(poly->GetOutput(), dist, grad);
  Report("sphere, 64 cells", s, voxel);
  ExpectClosed("sphere", s, 2);
  Expect(s.MaxDistance < 0.01 * voxel, "sphere: vertices on the sphere");
  Expect(s.MaxNormalError < 1e-6, "sphere: normals are the sphere's");
  Expect(poly->GetLastNumberOfGatedTriangles() == 0, "sphere: the gate drops nothing");

  // Sparse: far fewer samples than the grid's points.
  const double gridPoints = static_cast<double>(poly->GetLastGridCells()[0] + 1) *
    (poly->GetLastGridCells()[1] + 1) * (poly->GetLastGridCells()[2] + 1);
  std::cout << "sphere: " << poly->GetLastNumberOfBlocks() << " blocks, "
            << poly->GetLastNumberOfSamples() << " samples for " << gridPoints << " grid points\n";

  // The same voxel size from the other two modes gives the same mesh.
  poly->SetVoxelSize(voxel);
  poly->Update();
  Expect(poly->GetOutput()->GetNumberOfPolys() == s.Triangles, "sphere: absolute voxel size");
  poly->SetRelativeVoxelSize(1.0 / 64.0);
  poly->Update();
  Expect(poly->GetOutput()->GetNumberOfPolys() == s.Triangles, "sphere: relative voxel size");
  Expect(poly->GetResolutionMode() == vtkSLIMPolygonizer::RELATIVE_VOXEL_SIZE,
    "setting a size selects its mode");

  // The traced route (with the gate) and the dense route over every listed block (without
  // it) give the same mesh where the gate drops nothing; the trace samples far less.
  const vtkIdType traced = poly->GetLastNumberOfSamples();
  poly->SetProximityGate(false);
  poly->Update();
  Expect(poly->GetOutput()->GetNumberOfPolys() == s.Triangles &&
      poly->GetOutput()->GetNumberOfPoints() == s.Points,
    "sphere: the dense route gives the same mesh");
  Expect(traced * 2 < poly->GetLastNumberOfSamples(), "sphere: the trace samples less");
  poly->SetProximityGate(true);

  // A finer grid: still closed, the triangle count grows about as the square.
  poly->SetNumberOfCellsAcrossDiagonal(128);
  poly->Update();
  const MeshStats f = Measure(poly->GetOutput(), dist, grad);
  Report("sphere, 128 cells", f, poly->GetLastVoxelSize());
  ExpectClosed("sphere 128", f, 2);
  Expect(f.Triangles > 3 * s.Triangles && f.Triangles < 5 * s.Triangles,
    "sphere: triangles grow as the square of the resolution");
}

void TestTorus()
{
  slimtest::Torus torus;
  torus.Center[0] = 0.1;
  torus.Center[2] = -0.2;
  auto tree = slimtest::MakeTorusTree(torus, 120, 48, true);
  auto dist = [&torus](const double* x) { return torus.Distance(x); };
  auto grad = [&torus](const double* x, double* n)
  {
    const double dx = x[0] - torus.Center[0], dy = x[1] - torus.Center[1];
    const double rho = std::sqrt(dx * dx + dy * dy);
    n[0] = (rho - torus.R) * dx / rho;
    n[1] = (rho - torus.R) * dy / rho;
    n[2] = x[2] - torus.Center[2];
    vtkMath::Normalize(n);
  };
  vtkNew<vtkSLIMPolygonizer> poly;
  poly->SetInputData(tree);
  poly->SetNumberOfCellsAcrossDiagonal(96);
  poly->Update();
  const double voxel = poly->GetLastVoxelSize();
  const MeshStats s = Measure(poly->GetOutput(), dist, grad);
  Report("torus, 96 cells", s, voxel);
  ExpectClosed("torus", s, 0);
  // The tree's zero set is within 1e-4 of the diagonal of the torus
  // (TestSLIMImplicitFunctionSurfaces); the vertices lie on it.
  Expect(s.MaxDistance < 0.02 * voxel, "torus: vertices on the torus");
  Expect(s.MaxNormalError < 1e-3, "torus: normals are the torus'");
  Expect(poly->GetLastNumberOfGatedTriangles() == 0, "torus: the gate drops nothing");
}

/// A sphere tree plus two far nodes whose planes face away from each other: neither
/// has its own zero set within R of the middle, yet their blend crosses 0 there. The mapper
/// draws nothing there (no node's own hit), so the polygonizer must not either.
void TestGate()
{
  const double o[3] = { 0.0, 0.0, 0.0 };
  auto sphere = slimtest::MakeSphereTree(400, o, 1.0, false);
  std::vector<vtkSLIMNode> nodes = vtkSLIMTree::ToNodes(sphere);
  for (int k = 0; k < 2; ++k)
  {
    vtkSLIMNode node;
    node.Center[0] = 5.0 + k;
    node.Radius = 1.0;
    node.Coefficients[6] = 1.0;                 // f = y_x + 3 and f = y_x - 3:
    node.Coefficients[9] = k == 0 ? 3.0 : -3.0; // zero planes 3 R from each centre
    nodes.push_back(node);
  }
  auto tree = vtkSLIMTree::FromNodes(nodes, true);
  vtkNew<vtkSLIMPolygonizer> poly;
  poly->SetInputData(tree);
  poly->SetNumberOfCellsAcrossDiagonal(96);
  poly->SetProximityGate(false);
  poly->Update();
  vtkNew<vtkPolyDataConnectivityFilter> conn;
  conn->SetInputData(poly->GetOutput());
  conn->SetExtractionModeToAllRegions();
  conn->Update();
  const int ungated = conn->GetNumberOfExtractedRegions();
  const vtkIdType ungatedSamples = poly->GetLastNumberOfSamples();
  poly->SetProximityGate(true);
  poly->Update();
  conn->Update();
  const int gated = conn->GetNumberOfExtractedRegions();
  std::cout << "gate: " << ungated << " regions without the gate, " << gated << " with it ("
            << poly->GetLastNumberOfGatedTriangles() << " triangles gated)\n";
  Expect(ungated == 2, "without the gate the blend of the far pair makes a second sheet");
  // With the gate, the cells are traced from the nodes' own zero sets: the sheet, where no
  // node has a surface of its own, is never reached (nor sampled), so nothing is gated.
  Expect(gated == 1, "the gate removes it");
  Expect(poly->GetLastNumberOfSamples() < ungatedSamples / 2, "the traced route samples less");
  double b[6];
  poly->GetOutput()->GetBounds(b);
  Expect(b[1] < 1.1, "what is left is the sphere");
}

/// Two disjoint spheres of different sizes in one tree: the trace seeds both (each
/// component has nodes with their own surface on it), as the dense route finds both.
void TestTwoSpheres()
{
  const double o1[3] = { 0.0, 0.0, 0.0 }, o2[3] = { 3.0, 0.5, 0.0 };
  std::vector<vtkSLIMNode> nodes =
    vtkSLIMTree::ToNodes(slimtest::MakeSphereTree(600, o1, 1.0, false));
  for (const vtkSLIMNode& n : vtkSLIMTree::ToNodes(slimtest::MakeSphereTree(300, o2, 0.4, false)))
  {
    nodes.push_back(n);
  }
  auto tree = vtkSLIMTree::FromNodes(nodes, true);
  vtkNew<vtkSLIMPolygonizer> poly;
  poly->SetInputData(tree);
  poly->SetNumberOfCellsAcrossDiagonal(96);
  vtkNew<vtkPolyDataConnectivityFilter> conn;
  conn->SetInputConnection(poly->GetOutputPort());
  conn->SetExtractionModeToAllRegions();
  conn->Update();
  const int traced = conn->GetNumberOfExtractedRegions();
  const vtkIdType tracedTriangles = poly->GetOutput()->GetNumberOfPolys();
  poly->SetProximityGate(false);
  conn->Update();
  std::cout << "two spheres: " << traced << " regions, " << tracedTriangles << " triangles traced; "
            << conn->GetNumberOfExtractedRegions() << " regions, "
            << poly->GetOutput()->GetNumberOfPolys() << " triangles dense\n";
  Expect(traced == 2, "two spheres: both traced");
  Expect(tracedTriangles == poly->GetOutput()->GetNumberOfPolys(),
    "two spheres: the same triangles as the dense route");
}

/// A synthetic sharp cube [-1, 1]^3, turned off the grid axes by a rotation Q: nodes on a
/// grid of its faces (spacing 1/4, R 1/4),
/// each with the max of the face planes its blend sphere meets (a smooth plane on a face,
/// an edge function on an edge, a corner function at a corner): every node function has
/// the sign of the cube's max(|p_k|) - 1 in its blend sphere and equals it near the
/// surface, so F's zero set is the cube, with crisp creases.
void TestSharpCube()
{
  const double step = 0.25, radius = 0.25;
  // Q: 0.5 rad about (1, 2, 3); the cube's frame is p = Q^T x.
  double Q[3][3];
  {
    double axis[3] = { 1.0, 2.0, 3.0 };
    vtkMath::Normalize(axis);
    const double c = std::cos(0.5), sn = std::sin(0.5);
    for (int r = 0; r < 3; ++r)
    {
      for (int k = 0; k < 3; ++k)
      {
        Q[r][k] = (r == k ? c : 0.0) + (1.0 - c) * axis[r] * axis[k];
      }
    }
    Q[0][1] -= sn * axis[2];
    Q[0][2] += sn * axis[1];
    Q[1][0] += sn * axis[2];
    Q[1][2] -= sn * axis[0];
    Q[2][0] -= sn * axis[1];
    Q[2][1] += sn * axis[0];
  }
  const auto toCube = [&Q](const double* x, double* p)
  {
    for (int k = 0; k < 3; ++k)
    {
      p[k] = Q[0][k] * x[0] + Q[1][k] * x[1] + Q[2][k] * x[2];
    }
  };
  std::vector<vtkSLIMNode> nodes;
  const int n = static_cast<int>(std::round(2.0 / step));
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n; ++j)
    {
      for (int k = 0; k <= n; ++k)
      {
        if (i != 0 && i != n && j != 0 && j != n && k != 0 && k != n)
        {
          continue; // inside the cube
        }
        const double p[3] = { -1.0 + i * step, -1.0 + j * step, -1.0 + k * step };
        vtkSLIMNode node;
        for (int r = 0; r < 3; ++r)
        {
          node.Center[r] = Q[r][0] * p[0] + Q[r][1] * p[1] + Q[r][2] * p[2];
        }
        node.Radius = radius;
        std::vector<std::array<double, 10>> planes;
        for (int axis = 0; axis < 3; ++axis)
        {
          for (double sign : { -1.0, 1.0 })
          {
            // The plane sign p_axis = 1, in local coordinates: m . y + sign p_axis - 1 with
            // m = sign Q e_axis.
            if (1.0 - sign * p[axis] <= 1.5 * radius)
            {
              std::array<double, 10> a{};
              for (int r = 0; r < 3; ++r)
              {
                a[6 + r] = sign * Q[r][axis];
              }
              a[9] = sign * p[axis] - 1.0;
              planes.push_back(a);
            }
          }
        }
        std::copy(planes[0].begin(), planes[0].end(), node.Coefficients);
        for (size_t p = 1; p < planes.size(); ++p)
        {
          std::copy(planes[p].begin(), planes[p].end(), node.Extra + 10 * (p - 1));
        }
        node.Kind = vtkSLIMSharp::MakeKind(static_cast<int>(planes.size()), true, true);
        nodes.push_back(node);
      }
    }
  }
  auto tree = vtkSLIMTree::FromNodes(nodes, true);
  Expect(vtkSLIMTree::GetNumberOfSharpNodes(tree) > 0, "sharp cube: the tree has sharp nodes");
  auto dist = [&toCube](const double* x)
  {
    // Signed distance to the cube's surface.
    double p[3];
    toCube(x, p);
    double outside = 0.0, inside = -1e300;
    for (int k = 0; k < 3; ++k)
    {
      const double e = std::abs(p[k]) - 1.0;
      outside += e > 0.0 ? e * e : 0.0;
      inside = std::max(inside, e);
    }
    return outside > 0.0 ? std::sqrt(outside) : inside;
  };
  auto grad = [&Q, &toCube](const double* x, double* g)
  {
    // The normal of the nearest face: sign Q e_axis.
    double p[3];
    toCube(x, p);
    int axis = 0;
    for (int k = 1; k < 3; ++k)
    {
      axis = std::abs(p[k]) > std::abs(p[axis]) ? k : axis;
    }
    for (int r = 0; r < 3; ++r)
    {
      g[r] = (p[axis] > 0.0 ? 1.0 : -1.0) * Q[r][axis];
    }
  };
  vtkNew<vtkSLIMPolygonizer> poly;
  poly->SetInputData(tree);
  poly->SetNumberOfCellsAcrossDiagonal(64);
  poly->Update();
  Expect(std::string(poly->GetErrorMessage()).empty(), "sharp cube: no error");
  const double voxel = poly->GetLastVoxelSize();
  vtkPolyData* mesh = poly->GetOutput();
  const MeshStats s = Measure(mesh, dist, grad);
  Report("sharp cube, 64 cells", s, voxel);
  // Closed as the smooth surfaces; but a vertex on a crease has the normal of one face
  // while marching cubes' triangles cut across the crease, so a few crease vertices may
  // have their normal beyond 90 degrees of the triangles around them.
  Expect(s.Triangles > 1000, "sharp cube: a mesh");
  Expect(s.NonManifoldEdges == 0, "sharp cube: watertight (every edge in two triangles)");
  Expect(s.Misoriented == 0, "sharp cube: consistently oriented");
  Expect(s.Regions == 1 && s.Euler() == 2, "sharp cube: one piece, Euler characteristic 2");
  Expect(s.InwardNormals < s.Points / 100, "sharp cube: normals on the triangles' outer side");
  Expect(s.MaxDistance < 1e-3 * voxel, "sharp cube: vertices on the cube (exact planes)");
  Expect(poly->GetLastNumberOfGatedTriangles() == 0, "sharp cube: the gate drops nothing");
  // Crisp: the vertices a voxel or more from every edge have the face normal.
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  vtkIdType faceVertices = 0;
  double worst = 0.0;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double x[3], p[3], nrm[3], g[3];
    mesh->GetPoint(i, x);
    toCube(x, p);
    int near = 0;
    for (int k = 0; k < 3; ++k)
    {
      near += std::abs(p[k]) > 1.0 - voxel ? 1 : 0;
    }
    if (near != 1)
    {
      continue;
    }
    ++faceVertices;
    normals->GetTuple(i, nrm);
    grad(x, g);
    worst = std::max(worst, 1.0 - vtkMath::Dot(nrm, g));
  }
  std::cout << "sharp cube: " << faceVertices << " face vertices, largest 1 - n.face normal "
            << worst << "\n";
  Expect(faceVertices > s.Points / 2, "sharp cube: most vertices on faces");
  Expect(worst < 1e-6, "sharp cube: face vertices have the face normal (crisp creases)");
  // The dense route (no gate) gives the same surface.
  poly->SetProximityGate(false);
  poly->Update();
  Expect(
    poly->GetOutput()->GetNumberOfPolys() == s.Triangles, "sharp cube: the same without the gate");
}

/// One error line, an empty output.
void ExpectRefusal(vtkSLIMPolygonizer* poly, const std::string& what, const std::string& words)
{
  vtkNew<vtkTest::ErrorObserver> errors;
  poly->AddObserver(vtkCommand::ErrorEvent, errors);
  poly->Update();
  poly->RemoveObserver(errors);
  Expect(errors->GetError() &&
      errors->GetErrorMessage().find(poly->GetErrorMessage()) != std::string::npos,
    what + ": reported as a VTK error");
  const std::string message = poly->GetErrorMessage();
  std::cout << what << ": \"" << message << "\"\n";
  Expect(!message.empty() && message.find('\n') == std::string::npos, what + ": one error line");
  Expect(message.find(words) != std::string::npos, what + ": the message says why (" + words + ")");
  Expect(poly->GetOutput()->GetNumberOfPoints() == 0, what + ": empty output");
}

void TestBadInput()
{
  vtkNew<vtkSLIMPolygonizer> poly;
  vtkNew<vtkPolyData> empty;
  poly->SetInputData(empty);
  ExpectRefusal(poly, "empty tree", "empty");

  const double o[3] = { 0.0, 0.0, 0.0 };
  auto tree = slimtest::MakeSphereTree(200, o, 1.0, true);
  vtkNew<vtkPolyData> invalid;
  invalid->DeepCopy(tree);
  invalid->GetPointData()->GetArray("Radius")->SetComponent(3, 0, -1.0);
  poly->SetInputData(invalid);
  ExpectRefusal(poly, "invalid tree", "not a valid SLIM tree");

  poly->SetInputData(tree);
  poly->GetImplicitFunction()->SetNodeSelectionToNodeIds();
  vtkNew<vtkIdList> none;
  poly->GetImplicitFunction()->SetNodeIds(none);
  ExpectRefusal(poly, "no selected node", "no node");
  poly->GetImplicitFunction()->SetNodeSelectionToLeaves();

  poly->SetNumberOfCellsAcrossDiagonal(0.5);
  ExpectRefusal(poly, "half a cell", "at least 1");
  poly->SetNumberOfCellsAcrossDiagonal(std::nan(""));
  ExpectRefusal(poly, "NaN cells", "at least 1");
  poly->SetVoxelSize(-1.0);
  ExpectRefusal(poly, "negative voxel size", "positive");
  poly->SetRelativeVoxelSize(0.0);
  ExpectRefusal(poly, "zero relative voxel size", "positive");
  poly->SetNumberOfCellsAcrossDiagonal(1e7);
  ExpectRefusal(poly, "1e7 cells", "cells along an axis");
  // Within the axis limit but far beyond the memory limit: refused from the estimate,
  // before the block list is made.
  poly->SetNumberOfCellsAcrossDiagonal(500000);
  ExpectRefusal(poly, "500000 cells", "MaximumMemory");
  poly->SetNumberOfCellsAcrossDiagonal(512);
  poly->SetMaximumMemory(1.0);
  ExpectRefusal(poly, "1 MiB limit", "MaximumMemory");
  poly->SetMaximumMemory(4096.0);

  // Recovery: a valid run afterwards clears the error.
  poly->SetNumberOfCellsAcrossDiagonal(32);
  poly->Update();
  Expect(std::string(poly->GetErrorMessage()).empty() && poly->GetOutput()->GetNumberOfPolys() > 0,
    "a valid run after refusals succeeds");
}

/// Abort: an abort request during the execution gives an empty output.
void TestAbort()
{
  const double o[3] = { 0.0, 0.0, 0.0 };
  auto tree = slimtest::MakeSphereTree(800, o, 1.0, true);
  vtkNew<vtkSLIMPolygonizer> poly;
  poly->SetInputData(tree);
  poly->SetNumberOfCellsAcrossDiagonal(256);
  int calls = 0;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&calls);
  progress->SetCallback(
    [](vtkObject* caller, unsigned long, void* data, void*)
    {
      auto* algorithm = static_cast<vtkSLIMPolygonizer*>(caller);
      int& n = *static_cast<int*>(data);
      if (++n == 3)
      {
        algorithm->SetAbortExecute(1);
      }
    });
  poly->AddObserver(vtkCommand::ProgressEvent, progress);
  poly->Update();
  Expect(calls >= 3, "progress is reported");
  Expect(poly->GetOutput()->GetNumberOfPoints() == 0, "abort: empty output");
}
} // namespace

int TestSLIMPolygonizer(int, char*[])
{
  TestSphere();
  TestTorus();
  TestGate();
  TestTwoSpheres();
  TestSharpCube();
  TestBadInput();
  TestAbort();
  return slimtest::ExitCode();
}
