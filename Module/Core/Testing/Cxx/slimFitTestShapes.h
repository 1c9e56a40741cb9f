// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file slimFitTestShapes.h
 * @brief Tests of vtkSLIMFitter: analytic shapes sampled with exact normals, and the
 * leaves' blend evaluated directly with vtkSLIMQuadric (tests only, header only).
 */
#ifndef slimFitTestShapes_h
#define slimFitTestShapes_h

#include "vtkSLIMNode.h"
#include "vtkSLIMQuadric.h"
#include "vtkSLIMTorusSource.h"
#include "vtkSLIMTree.h"

#include "slimSyntheticTrees.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace slimfittest
{
/// An analytic closed surface: sampling with outward unit normals, and a signed
/// "inside" test.
struct Shape
{
  enum Kind
  {
    Sphere,
    Ellipsoid,
    Torus,
    RoundedCube ///< |x|^6 + |y|^6 + |z|^6 = 1: flat faces, rounded edges and corners
  };
  Kind Type = Sphere;
  double Center[3] = { 0.1, -0.2, 0.3 };
  double Axes[3] = { 1.0, 1.0, 1.0 };                                ///< sphere/ellipsoid semi-axes
  double MajorRadius = 1.0;                                          ///< torus
  double MinorRadius = 0.35;                                         ///< torus
  double Rotation[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }; ///< local -> world

  static Shape MakeSphere()
  {
    Shape s;
    s.Type = Sphere;
    return s;
  }
  static Shape MakeEllipsoid()
  {
    Shape s;
    s.Type = Ellipsoid;
    s.Axes[0] = 1.0;
    s.Axes[1] = 0.7;
    s.Axes[2] = 0.45;
    s.SetRotation(0.3, 0.5);
    return s;
  }
  static Shape MakeRoundedCube()
  {
    Shape s;
    s.Type = RoundedCube;
    s.SetRotation(0.2, 0.1);
    return s;
  }
  static Shape MakeTorus()
  {
    Shape s;
    s.Type = Torus;
    s.SetRotation(0.4, -0.25);
    return s;
  }

  /// Rotation about z by a, then about x by b.
  void SetRotation(double a, double b)
  {
    const double rz[3][3] = {
      { std::cos(a), -std::sin(a), 0 }, { std::sin(a), std::cos(a), 0 }, { 0, 0, 1 }
    };
    const double rx[3][3] = {
      { 1, 0, 0 }, { 0, std::cos(b), -std::sin(b) }, { 0, std::sin(b), std::cos(b) }
    };
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        this->Rotation[i][j] = 0;
        for (int k = 0; k < 3; ++k)
        {
          this->Rotation[i][j] += rx[i][k] * rz[k][j];
        }
      }
    }
  }

  void ToWorld(const double l[3], double w[3], bool vector) const
  {
    for (int i = 0; i < 3; ++i)
    {
      w[i] = (vector ? 0.0 : this->Center[i]) + this->Rotation[i][0] * l[0] +
        this->Rotation[i][1] * l[1] + this->Rotation[i][2] * l[2];
    }
  }

  /// One point and its outward unit normal of a sphere, an ellipsoid or the rounded cube
  /// (uniform in area for the sphere); the torus is sampled by Cloud().
  void Sample(std::mt19937& rng, double p[3], double n[3]) const
  {
    std::normal_distribution<double> gauss(0.0, 1.0);
    double lp[3], ln[3];
    if (this->Type == RoundedCube)
    {
      double d[3], len;
      do
      {
        d[0] = gauss(rng);
        d[1] = gauss(rng);
        d[2] = gauss(rng);
        len = std::pow(
          std::pow(std::abs(d[0]), 6) + std::pow(std::abs(d[1]), 6) + std::pow(std::abs(d[2]), 6),
          1.0 / 6.0);
      } while (len < 1e-9);
      double nl = 0;
      for (int i = 0; i < 3; ++i)
      {
        lp[i] = d[i] / len;
        ln[i] = std::pow(lp[i], 5);
        nl += ln[i] * ln[i];
      }
      nl = std::sqrt(nl);
      for (int i = 0; i < 3; ++i)
      {
        ln[i] /= nl;
      }
    }
    else
    {
      double d[3], len;
      do
      {
        d[0] = gauss(rng);
        d[1] = gauss(rng);
        d[2] = gauss(rng);
        len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      } while (len < 1e-9);
      double nl = 0;
      for (int i = 0; i < 3; ++i)
      {
        d[i] /= len;
        lp[i] = this->Axes[i] * d[i];
        ln[i] = d[i] / this->Axes[i];
        nl += ln[i] * ln[i];
      }
      nl = std::sqrt(nl);
      for (int i = 0; i < 3; ++i)
      {
        ln[i] /= nl;
      }
    }
    this->ToWorld(lp, p, false);
    this->ToWorld(ln, n, true);
  }

  /// Signed value with the sign of the true implicit (< 0 inside) whose magnitude is a
  /// lower bound of the distance to the surface (exact for the sphere and the torus).
  double SignedDistanceBound(const double p[3]) const
  {
    double l[3];
    for (int i = 0; i < 3; ++i)
    {
      // local = R^T (p - c)
      l[i] = 0;
      for (int k = 0; k < 3; ++k)
      {
        l[i] += this->Rotation[k][i] * (p[k] - this->Center[k]);
      }
    }
    if (this->Type == Torus)
    {
      slimtest::Torus torus;
      torus.R = this->MajorRadius;
      torus.r = this->MinorRadius;
      return torus.Distance(l);
    }
    if (this->Type == RoundedCube)
    {
      // The L6 norm minus 1: |x - y|_2 >= |x - y|_6 >= | |x|_6 - 1 | for y on the surface.
      return std::pow(std::pow(std::abs(l[0]), 6) + std::pow(std::abs(l[1]), 6) +
                 std::pow(std::abs(l[2]), 6),
               1.0 / 6.0) -
        1.0;
    }
    // |A^-1 x| - 1 scaled by the smallest semi-axis: the ellipsoid scaled by rho passes
    // through x, and the two ellipsoids are at least (rho - 1) a_min apart.
    double rho = 0;
    for (int i = 0; i < 3; ++i)
    {
      rho += (l[i] / this->Axes[i]) * (l[i] / this->Axes[i]);
    }
    return (std::sqrt(rho) - 1.0) * std::min(this->Axes[0], std::min(this->Axes[1], this->Axes[2]));
  }

  /// An oriented point cloud (array "Normals"); the torus' comes from vtkSLIMTorusSource
  /// (uniform in area), moved by Center and Rotation.
  vtkSmartPointer<vtkPolyData> Cloud(int count, unsigned int seed) const
  {
    if (this->Type == Torus)
    {
      vtkNew<vtkSLIMTorusSource> source;
      source->SetMajorRadius(this->MajorRadius);
      source->SetMinorRadius(this->MinorRadius);
      source->SetNumberOfPoints(count);
      source->SetSeed(seed);
      source->Update();
      vtkPolyData* local = source->GetOutput();
      vtkDataArray* localNormals = local->GetPointData()->GetNormals();
      for (vtkIdType i = 0; i < local->GetNumberOfPoints(); ++i)
      {
        double lp[3], ln[3], p[3], n[3];
        local->GetPoint(i, lp);
        localNormals->GetTuple(i, ln);
        this->ToWorld(lp, p, false);
        this->ToWorld(ln, n, true);
        local->GetPoints()->SetPoint(i, p);
        localNormals->SetTuple(i, n);
      }
      return local;
    }
    std::mt19937 rng(seed);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(count);
    vtkNew<vtkDoubleArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(count);
    for (int i = 0; i < count; ++i)
    {
      double p[3], n[3];
      this->Sample(rng, p, n);
      points->SetPoint(i, p);
      normals->SetTypedTuple(i, n);
    }
    auto cloud = vtkSmartPointer<vtkPolyData>::New();
    cloud->SetPoints(points);
    cloud->GetPointData()->AddArray(normals);
    return cloud;
  }
};

/// The leaves of a tree and their blend, as vtkSLIMImplicitFunction defines it, with a
/// uniform grid over the supports so that tests stay fast.
class LeafBlend
{
public:
  explicit LeafBlend(vtkPolyData* tree)
  {
    for (const vtkSLIMNode& node : vtkSLIMTree::ToNodes(tree))
    {
      this->All.push_back(node);
    }
    std::vector<char> hasChild(this->All.size(), 0);
    for (const vtkSLIMNode& node : this->All)
    {
      if (node.Parent >= 0)
      {
        hasChild[node.Parent] = 1;
      }
    }
    for (size_t i = 0; i < this->All.size(); ++i)
    {
      if (!hasChild[i])
      {
        this->Leaves.push_back(this->All[i]);
      }
    }
    double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
    double smallest = 1e300;
    for (const vtkSLIMNode& n : this->Leaves)
    {
      const double s = 1.5 * n.Radius;
      smallest = std::min(smallest, s);
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], n.Center[k] - s);
        hi[k] = std::max(hi[k], n.Center[k] + s);
      }
    }
    this->Cell = std::max(smallest, (hi[0] - lo[0]) / 64.0);
    for (int k = 0; k < 3; ++k)
    {
      this->Origin[k] = lo[k];
      this->Dims[k] = std::max(1, static_cast<int>(std::ceil((hi[k] - lo[k]) / this->Cell)));
    }
    this->Bins.resize(static_cast<size_t>(this->Dims[0]) * this->Dims[1] * this->Dims[2]);
    for (size_t i = 0; i < this->Leaves.size(); ++i)
    {
      const vtkSLIMNode& n = this->Leaves[i];
      const double s = 1.5 * n.Radius;
      int b0[3], b1[3];
      for (int k = 0; k < 3; ++k)
      {
        b0[k] = this->Clamp(k, (n.Center[k] - s - this->Origin[k]) / this->Cell);
        b1[k] = this->Clamp(k, (n.Center[k] + s - this->Origin[k]) / this->Cell);
      }
      for (int z = b0[2]; z <= b1[2]; ++z)
      {
        for (int y = b0[1]; y <= b1[1]; ++y)
        {
          for (int x = b0[0]; x <= b1[0]; ++x)
          {
            this->Bins[this->Bin(x, y, z)].push_back(static_cast<int>(i));
          }
        }
      }
    }
  }

  /// F, the blended gradient and the weight sum at x (false when no leaf covers x).
  bool Evaluate(const double x[3], double& value, double grad[3], double& weights) const
  {
    value = 0;
    grad[0] = grad[1] = grad[2] = 0;
    weights = 0;
    int b[3];
    for (int k = 0; k < 3; ++k)
    {
      const double t = (x[k] - this->Origin[k]) / this->Cell;
      if (t < 0 || t >= this->Dims[k])
      {
        return false;
      }
      b[k] = static_cast<int>(t);
    }
    for (int i : this->Bins[this->Bin(b[0], b[1], b[2])])
    {
      const vtkSLIMNode& n = this->Leaves[i];
      const double l[3] = { x[0] - n.Center[0], x[1] - n.Center[1], x[2] - n.Center[2] };
      const double w = vtkSLIMQuadric::BSplineWeight(
        std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]), 1.5 * n.Radius);
      if (w > 0)
      {
        double g[3];
        vtkSLIMQuadric::Gradient(n.Coefficients, l, g);
        value += w * vtkSLIMQuadric::Evaluate(n.Coefficients, l);
        for (int k = 0; k < 3; ++k)
        {
          grad[k] += w * g[k];
        }
        weights += w;
      }
    }
    if (weights <= 0)
    {
      return false;
    }
    value /= weights;
    for (int k = 0; k < 3; ++k)
    {
      grad[k] /= weights;
    }
    return true;
  }

  std::vector<vtkSLIMNode> All;
  std::vector<vtkSLIMNode> Leaves;

private:
  int Clamp(int k, double t) const
  {
    return std::max(0, std::min(this->Dims[k] - 1, static_cast<int>(std::floor(t))));
  }
  size_t Bin(int x, int y, int z) const
  {
    return (static_cast<size_t>(z) * this->Dims[1] + y) * this->Dims[0] + x;
  }
  double Origin[3];
  double Cell;
  int Dims[3];
  std::vector<std::vector<int>> Bins;
};

/// Statistics of the blend at fresh samples of the true surface.
struct SurfaceReport
{
  double MaxTaubin = 0; ///< max |F| / |grad F| on the true surface
  double RMSTaubin = 0;
  double MinGradient = 1e300; ///< range of |grad F| on the true surface
  double MaxGradient = 0;
  int Uncovered = 0;    ///< samples outside every leaf support
  int WrongInside = 0;  ///< F >= 0 at p - delta n
  int WrongOutside = 0; ///< F <= 0 at p + delta n
};

inline SurfaceReport MeasureSurface(const LeafBlend& blend,
  const Shape& shape,
  int count,
  unsigned int seed,
  double delta)
{
  SurfaceReport r;
  vtkSmartPointer<vtkPolyData> samples = shape.Cloud(count, seed);
  vtkDataArray* normals = samples->GetPointData()->GetArray("Normals");
  double sum2 = 0;
  for (int i = 0; i < count; ++i)
  {
    double p[3], n[3], value, g[3], w;
    samples->GetPoint(i, p);
    normals->GetTuple(i, n);
    if (!blend.Evaluate(p, value, g, w))
    {
      ++r.Uncovered;
      continue;
    }
    const double gl = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    const double t = std::abs(value) / gl;
    r.MaxTaubin = std::max(r.MaxTaubin, t);
    sum2 += t * t;
    r.MinGradient = std::min(r.MinGradient, gl);
    r.MaxGradient = std::max(r.MaxGradient, gl);
    const double in[3] = { p[0] - delta * n[0], p[1] - delta * n[1], p[2] - delta * n[2] };
    const double out[3] = { p[0] + delta * n[0], p[1] + delta * n[1], p[2] + delta * n[2] };
    if (!blend.Evaluate(in, value, g, w) || !(value < 0))
    {
      ++r.WrongInside;
    }
    if (!blend.Evaluate(out, value, g, w) || !(value > 0))
    {
      ++r.WrongOutside;
    }
  }
  r.RMSTaubin = std::sqrt(sum2 / std::max(1, count - r.Uncovered));
  return r;
}

/// Random points of `box` inside some leaf support and at least `margin` from the true
/// surface where the sign of F differs from the true sign (spurious sheets), counted;
/// `tested` receives the number of such points checked.
inline int CountWrongSigns(const LeafBlend& blend,
  const Shape& shape,
  const double box[6],
  double margin,
  int count,
  unsigned int seed,
  int& tested)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  int wrong = 0;
  tested = 0;
  for (int i = 0; i < count; ++i)
  {
    const double p[3] = { box[0] + (box[1] - box[0]) * uni(rng),
      box[2] + (box[3] - box[2]) * uni(rng),
      box[4] + (box[5] - box[4]) * uni(rng) };
    const double truth = shape.SignedDistanceBound(p);
    double value, g[3], w;
    if (std::abs(truth) < margin || !blend.Evaluate(p, value, g, w))
    {
      continue;
    }
    ++tested;
    if ((value < 0) != (truth < 0))
    {
      ++wrong;
    }
  }
  return wrong;
}

/// Reads an "x y z nx ny nz" text file (blank and '#' lines skipped) into an oriented
/// cloud; nullptr on a malformed line.
inline vtkSmartPointer<vtkPolyData> ReadXYZ(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    return nullptr;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  std::string line;
  while (std::getline(in, line))
  {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#')
    {
      continue;
    }
    std::istringstream s(line);
    double v[6];
    for (double& x : v)
    {
      if (!(s >> x))
      {
        return nullptr;
      }
    }
    points->InsertNextPoint(v);
    normals->InsertNextTuple(v + 3);
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->GetPointData()->AddArray(normals);
  return cloud;
}
} // namespace slimfittest

#endif
