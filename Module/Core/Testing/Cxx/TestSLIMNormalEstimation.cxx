// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMNormalEstimation on sampled analytic shapes (sphere, torus, an open dome):
// accuracy of the PCA normals, outward orientation, re-orientation of given normals with
// random signs, determinism, degenerate points and bad input.
#include "vtkSLIMNormalEstimation.h"

#include "slimTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace
{
using slimtest::Expect;
constexpr double Pi = 3.14159265358979323846;

// Small deterministic generator (same numbers on every platform).
struct Random
{
  uint64_t State;
  explicit Random(uint64_t seed)
    : State(seed)
  {
  }
  double Uniform() // [0, 1)
  {
    this->State = this->State * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(this->State >> 11) * (1.0 / 9007199254740992.0);
  }
};

struct Sample
{
  std::vector<double> Points;  // xyz
  std::vector<double> Normals; // true outward unit normals
  void Add(const double p[3], const double n[3])
  {
    this->Points.insert(this->Points.end(), p, p + 3);
    this->Normals.insert(this->Normals.end(), n, n + 3);
  }
  vtkIdType Size() const { return static_cast<vtkIdType>(this->Points.size() / 3); }
};

// Fibonacci sphere: nearly uniform.
void AddSphere(Sample& s, int n, const double c[3], double r)
{
  const double golden = Pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double rho = std::sqrt(1.0 - z * z);
    const double nrm[3] = { rho * std::cos(golden * i), rho * std::sin(golden * i), z };
    const double p[3] = { c[0] + r * nrm[0], c[1] + r * nrm[1], c[2] + r * nrm[2] };
    s.Add(p, nrm);
  }
}

// Torus around z, sampled like a scan: a jittered grid in (u, F(v)), where F is the
// cumulative area fraction along the tube angle v, so the density is uniform.
void AddTorus(Sample& s, int nu, int nv, const double c[3], double big, double small, Random& rng)
{
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const double u = 2.0 * Pi * (i + 0.25 + 0.5 * rng.Uniform()) / nu;
      const double t = (j + 0.25 + 0.5 * rng.Uniform()) / nv;
      double v = 2.0 * Pi * t; // Newton on (big v + small sin v) / (2 pi big) = t
      for (int it = 0; it < 30; ++it)
      {
        v -= (big * v + small * std::sin(v) - 2.0 * Pi * big * t) / (big + small * std::cos(v));
      }
      const double nrm[3] = { std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v) };
      const double p[3] = { c[0] + (big + small * std::cos(v)) * std::cos(u),
        c[1] + (big + small * std::cos(v)) * std::sin(u),
        c[2] + small * std::sin(v) };
      s.Add(p, nrm);
    }
  }
}

vtkSmartPointer<vtkPolyData> ToPolyData(const Sample& s, const std::vector<double>* normals)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(s.Size());
  for (vtkIdType i = 0; i < s.Size(); ++i)
  {
    pts->SetPoint(i, &s.Points[3 * i]);
  }
  pd->SetPoints(pts);
  vtkNew<vtkIntArray> ids; // to follow points through the filter
  ids->SetName("Id");
  ids->SetNumberOfTuples(s.Size());
  for (vtkIdType i = 0; i < s.Size(); ++i)
  {
    ids->SetValue(i, static_cast<int>(i));
  }
  pd->GetPointData()->AddArray(ids);
  if (normals)
  {
    vtkNew<vtkDoubleArray> n;
    n->SetName("Normals");
    n->SetNumberOfComponents(3);
    n->SetNumberOfTuples(s.Size());
    for (vtkIdType i = 0; i < s.Size(); ++i)
    {
      n->SetTypedTuple(i, &(*normals)[3 * i]);
    }
    pd->GetPointData()->SetNormals(n);
  }
  return pd;
}

struct Errors
{
  double MaxDegrees = 0.0; // of the unsigned angle to the true normal
  double MeanDegrees = 0.0;
  double P99Degrees = 0.0; // 99th percentile
  vtkIdType Inward = 0;    // normals with a negative dot product with the truth
  vtkIdType NotUnit = 0;
  vtkIdType Count = 0;
};

Errors Compare(vtkPolyData* out, const Sample& truth)
{
  Errors e;
  vtkDataArray* n = out->GetPointData()->GetNormals();
  vtkDataArray* ids = out->GetPointData()->GetArray("Id");
  if (!n || !ids || n->GetNumberOfTuples() != out->GetNumberOfPoints())
  {
    e.Inward = std::numeric_limits<vtkIdType>::max();
    return e;
  }
  e.Count = out->GetNumberOfPoints();
  std::vector<double> degrees;
  for (vtkIdType i = 0; i < e.Count; ++i)
  {
    double v[3];
    n->GetTuple(i, v);
    const vtkIdType id = static_cast<vtkIdType>(ids->GetTuple1(i));
    const double* t = &truth.Normals[3 * id];
    const double d = v[0] * t[0] + v[1] * t[1] + v[2] * t[2];
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    e.NotUnit += std::fabs(len - 1.0) > 1e-9 ? 1 : 0;
    e.Inward += d < 0.0 ? 1 : 0;
    const double deg = std::acos(std::min(1.0, std::fabs(d) / len)) * 180.0 / Pi;
    e.MaxDegrees = std::max(e.MaxDegrees, deg);
    e.MeanDegrees += deg;
    degrees.push_back(deg);
  }
  e.MeanDegrees /= std::max<vtkIdType>(1, e.Count);
  if (!degrees.empty())
  {
    auto at = degrees.begin() + (degrees.size() * 99) / 100;
    std::nth_element(degrees.begin(), at, degrees.end());
    e.P99Degrees = *at;
  }
  return e;
}

vtkSmartPointer<vtkPolyData> Run(vtkSLIMNormalEstimation* f, vtkPolyData* in)
{
  f->SetInputData(in);
  f->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(f->GetOutput());
  return out;
}

void Report(const std::string& name, const Errors& e)
{
  std::cout << name << ": " << e.Count << " points, max " << e.MaxDegrees << " deg, 99% "
            << e.P99Degrees << " deg, mean " << e.MeanDegrees << " deg, inward " << e.Inward
            << "\n";
}

void TestShapes()
{
  Random rng(7);
  const double c1[3] = { 0.3, -0.2, 0.5 };
  Sample sphere;
  AddSphere(sphere, 3000, c1, 1.0);
  Sample torus;
  const double c2[3] = { 0.0, 0.0, 0.0 };
  AddTorus(torus, 160, 60, c2, 1.0, 0.35, rng);

  vtkNew<vtkSLIMNormalEstimation> f;
  Expect(f->GetNumberOfNeighbors() == 16, "default k is 16");
  Expect(f->GetPropagationCriterion() == vtkSLIMNormalEstimation::PROPAGATE_MIRRORED_DOT,
    "default criterion: mirrored");
  for (const int criterion : { vtkSLIMNormalEstimation::PROPAGATE_MIRRORED_DOT,
         vtkSLIMNormalEstimation::PROPAGATE_NORMAL_DOT })
  {
    f->SetPropagationCriterion(criterion);
    for (const auto* shape : { &sphere, &torus })
    {
      const std::string name = std::string(shape == &sphere ? "sphere" : "torus") +
        (criterion == vtkSLIMNormalEstimation::PROPAGATE_MIRRORED_DOT ? "" : " (NormalDot)");
      auto out = Run(f, ToPolyData(*shape, nullptr));
      const Errors e = Compare(out, *shape);
      Report(name + " (estimated)", e);
      Expect(e.Count == shape->Size(), name + ": every point kept");
      Expect(out->GetNumberOfVerts() == shape->Size(), name + ": one vertex cell per point");
      Expect(out->GetPoints()->GetDataType() == VTK_DOUBLE, name + ": double points");
      Expect(e.NotUnit == 0, name + ": unit normals");
      Expect(e.MaxDegrees < 5.0, name + ": max angle error");
      Expect(e.P99Degrees < 3.0, name + ": 99th percentile of the angle error");
      Expect(e.MeanDegrees < 1.5, name + ": mean angle error");
      Expect(e.Inward == 0, name + ": all normals outward");
      Expect(f->GetNumberOfComponents() == 1, name + ": one component");
      Expect(f->GetNumberOfClosedComponents() == 1, name + ": closed");
    }
  }
  f->SetPropagationCriterionToMirroredDot();

  // A flat ellipsoid (semi-axes 1, 1, 0.08): around its rim the normal turns by 180
  // degrees within a few neighbours. Comparing mirrored normals keeps the orientation;
  // plain dot products (Hoppe et al.) flip one side (figure printed, not required).
  {
    Sample flat;
    const double c0[3] = { 0.0, 0.0, 0.0 };
    AddSphere(flat, 4000, c0, 1.0);
    for (vtkIdType i = 0; i < flat.Size(); ++i)
    {
      flat.Points[3 * i + 2] *= 0.08;
      double* nrm = &flat.Normals[3 * i];
      nrm[2] /= 0.08;
      const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
      for (int d = 0; d < 3; ++d)
      {
        nrm[d] /= len;
      }
    }
    auto out = Run(f, ToPolyData(flat, nullptr));
    const Errors e = Compare(out, flat);
    Report("flat ellipsoid", e);
    Expect(e.Inward == 0 && e.Count == flat.Size(), "flat ellipsoid: all outward");
    vtkNew<vtkSLIMNormalEstimation> hoppe;
    hoppe->SetPropagationCriterionToNormalDot();
    Report("flat ellipsoid (NormalDot)", Compare(Run(hoppe, ToPolyData(flat, nullptr)), flat));
  }

  // Both shapes in one cloud, far apart: two components, each outward. The given normals
  // are exact but half of them, at random, point inward.
  Sample both = sphere;
  for (vtkIdType i = 0; i < torus.Size(); ++i)
  {
    const double p[3] = {
      torus.Points[3 * i] + 5.0, torus.Points[3 * i + 1], torus.Points[3 * i + 2]
    };
    both.Add(p, &torus.Normals[3 * i]);
  }
  std::vector<double> signs = both.Normals;
  vtkIdType flippedIn = 0;
  for (vtkIdType i = 0; i < both.Size(); ++i)
  {
    if (rng.Uniform() < 0.5)
    {
      ++flippedIn;
      for (int d = 0; d < 3; ++d)
      {
        signs[3 * i + d] = -signs[3 * i + d];
      }
    }
  }
  f->KeepExistingNormalsOn();
  auto out = Run(f, ToPolyData(both, &signs));
  Errors e = Compare(out, both);
  Report("sphere + torus, random signs re-oriented", e);
  Expect(f->GetNumberOfComponents() == 2, "two components");
  Expect(e.Count == both.Size() && e.Inward == 0, "random signs: all re-oriented outward");
  Expect(e.MaxDegrees < 1e-4, "random signs: directions kept exactly");
  Expect(f->GetNumberOfFlippedNormals() == flippedIn, "random signs: flipped count");

  // Consistent but inward: the outward check flips the whole closed component.
  std::vector<double> inward = sphere.Normals;
  for (double& v : inward)
  {
    v = -v;
  }
  out = Run(f, ToPolyData(sphere, &inward));
  e = Compare(out, sphere);
  Expect(e.Inward == 0, "inward sphere flipped");
  Expect(f->GetNumberOfFlippedNormals() == sphere.Size(), "inward sphere: every normal flipped");
  f->OutwardCheckOff();
  out = Run(f, ToPolyData(sphere, &inward));
  e = Compare(out, sphere);
  Expect(e.Inward == sphere.Size(), "OutwardCheck off: consistent inward normals kept");
  f->OutwardCheckOn();
  f->KeepExistingNormalsOff();

  // Determinism: a second run gives the same bits.
  auto first = Run(f, ToPolyData(torus, nullptr));
  auto second = Run(f, ToPolyData(torus, nullptr));
  bool same = first->GetNumberOfPoints() == second->GetNumberOfPoints();
  for (vtkIdType i = 0; same && i < first->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    first->GetPointData()->GetNormals()->GetTuple(i, a);
    second->GetPointData()->GetNormals()->GetTuple(i, b);
    same = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
  }
  Expect(same, "deterministic");
}

// An open dome z = -0.4 (x^2 + y^2) over the unit disc: no inside. Without given normals
// the seed rule makes them point up (+z at the top); given normals that consistently
// point down are kept (majority vote), even with the outward check on.
void TestOpenSurface()
{
  Sample dome;
  Random rng(11);
  for (int i = 0; i < 2500; ++i)
  {
    const double r = std::sqrt(rng.Uniform());
    const double t = 2.0 * Pi * rng.Uniform();
    const double xy[2] = { r * std::cos(t), r * std::sin(t) };
    const double p[3] = { xy[0], xy[1], -0.4 * (xy[0] * xy[0] + xy[1] * xy[1]) };
    double n[3] = { 0.8 * xy[0], 0.8 * xy[1], 1.0 };
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& v : n)
    {
      v /= len;
    }
    dome.Add(p, n);
  }
  vtkNew<vtkSLIMNormalEstimation> f;
  auto out = Run(f, ToPolyData(dome, nullptr));
  Errors e = Compare(out, dome);
  Report("open dome", e);
  Expect(e.Inward == 0 && e.MaxDegrees < 3.0, "open dome: normals up, accurate");
  Expect(f->GetNumberOfClosedComponents() == 0, "open dome: not closed");

  std::vector<double> down = dome.Normals;
  for (double& v : down)
  {
    v = -v;
  }
  down[0] = -down[0]; // one wrong sign among consistent ones is corrected
  down[1] = -down[1];
  down[2] = -down[2];
  f->KeepExistingNormalsOn();
  out = Run(f, ToPolyData(dome, &down));
  e = Compare(out, dome);
  Expect(e.Inward == dome.Size(), "open dome: the given (downward) side is kept");
  Expect(f->GetNumberOfFlippedNormals() == 1, "open dome: the odd normal flipped");
}

// Non-finite points are dropped, coincident points get normals, invalid given normals
// are replaced by estimates.
void TestDegenerate()
{
  Sample sphere;
  const double c[3] = { 0.0, 0.0, 0.0 };
  AddSphere(sphere, 800, c, 2.0);
  for (int copy = 0; copy < 4; ++copy) // 5 coincident points
  {
    sphere.Add(&sphere.Points[30], &sphere.Normals[30]);
  }
  std::vector<double> given = sphere.Normals;
  given[3 * 5] = given[3 * 5 + 1] = given[3 * 5 + 2] = 0.0;
  given[3 * 6] = std::numeric_limits<double>::quiet_NaN();
  auto in = ToPolyData(sphere, &given);
  in->GetPoints()->SetPoint(7, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  in->GetPoints()->SetPoint(8, 0.0, std::numeric_limits<double>::infinity(), 0.0);

  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkSLIMNormalEstimation> f;
  f->AddObserver(vtkCommand::WarningEvent, observer);
  f->KeepExistingNormalsOn();
  auto out = Run(f, in);
  const Errors e = Compare(out, sphere);
  Report("degenerate sphere", e);
  Expect(f->GetNumberOfRemovedPoints() == 2 && e.Count == sphere.Size() - 2,
    "non-finite points removed");
  Expect(observer->GetWarningMessage().find("Removed 2 of") != std::string::npos,
    "warning with the count: " + observer->GetWarningMessage());
  Expect(e.Inward == 0 && e.MaxDegrees < 3.0, "zero / NaN given normals re-estimated");
}

void TestBadInput()
{
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkSLIMNormalEstimation> f;
  f->AddObserver(vtkCommand::ErrorEvent, observer);

  vtkNew<vtkPolyData> empty;
  f->SetInputData(empty);
  f->Update();
  Expect(observer->GetError() && f->GetOutput()->GetNumberOfPoints() == 0, "empty input");
  Expect(observer->GetErrorMessage().find("no points") != std::string::npos,
    "empty input message: " + observer->GetErrorMessage());

  observer->Clear();
  vtkNew<vtkPolyData> two;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, 0);
  pts->InsertNextPoint(1, 0, 0);
  pts->InsertNextPoint(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  two->SetPoints(pts);
  f->SetInputData(two);
  f->Update();
  Expect(observer->GetError() && f->GetOutput()->GetNumberOfPoints() == 0, "two finite points");
  Expect(observer->GetErrorMessage().find("at least 3") != std::string::npos,
    "too few points message: " + observer->GetErrorMessage());

  observer->Clear();
  Sample sphere;
  const double c[3] = { 0.0, 0.0, 0.0 };
  AddSphere(sphere, 100, c, 1.0);
  f->KeepExistingNormalsOn();
  f->SetInputData(ToPolyData(sphere, nullptr));
  f->Update();
  Expect(observer->GetError() && f->GetOutput()->GetNumberOfPoints() == 0,
    "KeepExistingNormals without normals");
  Expect(observer->GetErrorMessage().find("no 3-component point normals") != std::string::npos,
    "missing normals message: " + observer->GetErrorMessage());
}
} // namespace

int TestSLIMNormalEstimation(int, char*[])
{
  TestShapes();
  TestOpenSurface();
  TestDegenerate();
  TestBadInput();
  return slimtest::ExitCode();
}
