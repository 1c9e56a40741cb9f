// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file slimPointCloudTestHelpers.h
 * @brief Helpers of the vtkSLIMPointCloudReader tests (header only, tests only).
 */
#ifndef slimPointCloudTestHelpers_h
#define slimPointCloudTestHelpers_h

#include "vtkSLIMNormalEstimation.h"
#include "vtkSLIMPointCloudReader.h"

#include "slimTestUtilities.h"

#include "vtkAbstractArray.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkStringArray.h"
#include "vtkTestErrorObserver.h"

#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace slimpc
{
using slimtest::Expect;

/// One read, with the reader's errors and warnings caught (and not printed); the normal
/// policy's settings (vtkSLIMNormalEstimation) given.
struct Read
{
  vtkNew<vtkSLIMPointCloudReader> Reader;
  vtkNew<vtkTest::ErrorObserver> Observer;
  vtkPolyData* Output = nullptr;

  explicit Read(const std::string& path,
    int source = vtkSLIMNormalEstimation::NORMALS_AUTO,
    int reorient = vtkSLIMNormalEstimation::REORIENT_DETECT,
    bool outwardCheck = true)
  {
    this->Reader->AddObserver(vtkCommand::ErrorEvent, this->Observer);
    this->Reader->AddObserver(vtkCommand::WarningEvent, this->Observer);
    this->Reader->SetFileName(path.c_str());
    this->Policy()->SetNormalSource(source);
    this->Policy()->SetReorientInputNormals(reorient);
    this->Policy()->SetOutwardCheck(outwardCheck);
    this->Reader->Update();
    this->Output = this->Reader->GetOutput();
  }
  vtkSLIMNormalEstimation* Policy() const { return this->Reader->GetNormalEstimation(); }
  vtkIdType Size() const { return this->Output->GetNumberOfPoints(); }
  std::string Source() const
  {
    auto* a = vtkStringArray::SafeDownCast(
      this->Output->GetFieldData()->GetAbstractArray("SLIMNormalSource"));
    return a && a->GetNumberOfValues() == 1 ? a->GetValue(0) : std::string("(none)");
  }
  std::array<double, 3> Normal(vtkIdType i) const
  {
    std::array<double, 3> n{};
    this->Output->GetPointData()->GetNormals()->GetTuple(i, n.data());
    return n;
  }
  std::array<double, 3> Point(vtkIdType i) const
  {
    std::array<double, 3> p{};
    this->Output->GetPoint(i, p.data());
    return p;
  }
};

inline double Dot(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// The output contract: double points, unit `Normals`, one vertex per point.
inline void ExpectWellFormed(const Read& r, const std::string& name)
{
  vtkPolyData* o = r.Output;
  vtkDataArray* n = o->GetPointData()->GetNormals();
  Expect(o->GetNumberOfPoints() > 0, name + ": has points");
  Expect(o->GetPoints() && o->GetPoints()->GetDataType() == VTK_DOUBLE, name + ": double points");
  Expect(n && std::string(n->GetName()) == "Normals" && n->GetNumberOfComponents() == 3 &&
      n->GetNumberOfTuples() == o->GetNumberOfPoints(),
    name + ": a 3-component Normals array, one tuple per point");
  Expect(o->GetNumberOfVerts() == o->GetNumberOfPoints() &&
      o->GetNumberOfCells() == o->GetNumberOfVerts(),
    name + ": one vertex cell per point and nothing else");
  vtkIdType notUnit = 0;
  for (vtkIdType i = 0; n && i < o->GetNumberOfPoints(); ++i)
  {
    const auto v = r.Normal(i);
    notUnit += std::fabs(std::sqrt(Dot(v, v)) - 1.0) > 1e-9 ? 1 : 0;
  }
  Expect(notUnit == 0, name + ": unit normals (" + std::to_string(notUnit) + " are not)");
}

/// Fraction of normals pointing away from the centroid (a coarse outward measure).
inline double AwayFraction(const Read& r)
{
  std::array<double, 3> c{};
  const vtkIdType n = r.Size();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const auto p = r.Point(i);
    for (int d = 0; d < 3; ++d)
    {
      c[d] += p[d] / n;
    }
  }
  vtkIdType away = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    auto p = r.Point(i);
    for (int d = 0; d < 3; ++d)
    {
      p[d] -= c[d];
    }
    away += Dot(p, r.Normal(i)) > 0.0 ? 1 : 0;
  }
  return n ? static_cast<double>(away) / n : 0.0;
}

/// Fraction of points whose 8 nearest neighbours include a nearly opposite normal pair.
inline double OpposedNeighbourRate(const Read& r)
{
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(r.Output);
  locator->BuildLocator();
  vtkNew<vtkIdList> ids;
  vtkIdType opposed = 0, pairs = 0;
  for (vtkIdType i = 0; i < r.Size(); ++i)
  {
    const auto p = r.Point(i);
    locator->FindClosestNPoints(9, p.data(), ids);
    const auto n = r.Normal(i);
    for (vtkIdType m = 0; m < ids->GetNumberOfIds(); ++m)
    {
      if (ids->GetId(m) != i)
      {
        ++pairs;
        opposed += Dot(n, r.Normal(ids->GetId(m))) < -0.5 ? 1 : 0;
      }
    }
  }
  return pairs ? static_cast<double>(opposed) / pairs : 0.0;
}

/// Sign agreement and mean unsigned angle (degrees) with the normals of the nearest
/// point of `reference`.
struct Agreement
{
  double SameSign = 0.0;
  double MeanDegrees = 0.0;
};

inline Agreement CompareWith(const Read& r, const Read& reference)
{
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(reference.Output);
  locator->BuildLocator();
  Agreement a;
  for (vtkIdType i = 0; i < r.Size(); ++i)
  {
    const auto p = r.Point(i);
    const vtkIdType j = locator->FindClosestPoint(p.data());
    const double d = Dot(r.Normal(i), reference.Normal(j));
    a.SameSign += d > 0.0 ? 1 : 0;
    a.MeanDegrees += std::acos(std::min(1.0, std::fabs(d))) * 180.0 / 3.14159265358979323846;
  }
  if (r.Size() > 0)
  {
    a.SameSign /= r.Size();
    a.MeanDegrees /= r.Size();
  }
  return a;
}

/// Independent outward test for a closed triangle mesh: p + e n must be outside and
/// p - e n inside, by the parity of ray crossings (Moeller-Trumbore). Every `step`-th
/// point is tested; returns the fraction that passes.
inline double RayParityOutward(const Read& r, vtkPolyData* mesh, double e, vtkIdType step)
{
  std::vector<std::array<double, 9>> tris;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts;
  const vtkIdType* pts;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      std::array<double, 9> t;
      mesh->GetPoint(pts[0], &t[0]);
      mesh->GetPoint(pts[k], &t[3]);
      mesh->GetPoint(pts[k + 1], &t[6]);
      tris.push_back(t);
    }
  }
  const double dir[3] = { 0.5773, 0.5812, 0.5735 }; // generic direction
  auto inside = [&](const double q[3])
  {
    int crossings = 0;
    for (const auto& t : tris)
    {
      const double e1[3] = { t[3] - t[0], t[4] - t[1], t[5] - t[2] };
      const double e2[3] = { t[6] - t[0], t[7] - t[1], t[8] - t[2] };
      const double h[3] = { dir[1] * e2[2] - dir[2] * e2[1],
        dir[2] * e2[0] - dir[0] * e2[2],
        dir[0] * e2[1] - dir[1] * e2[0] };
      const double det = e1[0] * h[0] + e1[1] * h[1] + e1[2] * h[2];
      if (std::fabs(det) < 1e-300)
      {
        continue;
      }
      const double s[3] = { q[0] - t[0], q[1] - t[1], q[2] - t[2] };
      const double u = (s[0] * h[0] + s[1] * h[1] + s[2] * h[2]) / det;
      if (u < 0.0 || u > 1.0)
      {
        continue;
      }
      const double qv[3] = {
        s[1] * e1[2] - s[2] * e1[1], s[2] * e1[0] - s[0] * e1[2], s[0] * e1[1] - s[1] * e1[0]
      };
      const double v = (dir[0] * qv[0] + dir[1] * qv[1] + dir[2] * qv[2]) / det;
      if (v < 0.0 || u + v > 1.0)
      {
        continue;
      }
      const double dist = (e2[0] * qv[0] + e2[1] * qv[1] + e2[2] * qv[2]) / det;
      crossings += dist > 0.0 ? 1 : 0;
    }
    return (crossings % 2) == 1;
  };
  vtkIdType tested = 0, passed = 0;
  for (vtkIdType i = 0; i < r.Size(); i += step)
  {
    const auto p = r.Point(i);
    const auto n = r.Normal(i);
    const double out[3] = { p[0] + e * n[0], p[1] + e * n[1], p[2] + e * n[2] };
    const double in[3] = { p[0] - e * n[0], p[1] - e * n[1], p[2] - e * n[2] };
    ++tested;
    passed += (!inside(out) && inside(in)) ? 1 : 0;
  }
  return tested ? static_cast<double>(passed) / tested : 0.0;
}

inline void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
}
} // namespace slimpc

#endif
