// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMFitter's sharp nodes (MPU's edge and corner functions) against exact creases:
// a cube (convex edges and corners, max), an L-shaped block (a concave edge, min) and a
// thin slab (both sides of a wall inside one support: two sheets). Fresh samples of the
// exact faces near the edges are measured against vtkSLIMImplicitFunction's blend (the
// Taubin distance |F| / |grad F|), with sharp nodes and without them; the slab's sheets
// are found as sign changes of F along lines across it; the CPU reference's image of the
// sharp cube must lie on the true cube with face normals only (crisp creases).
#include "vtkSLIMFitter.h"
#include "vtkSLIMImplicitFunction.h"
#include "vtkSLIMRayCaster.h"
#include "vtkSLIMSharpFunction.h"
#include "vtkSLIMTree.h"

#include "slimTestUtilities.h"

#include "vtkCamera.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{
using slimtest::Expect;

struct Box
{
  double Lo[3];
  double Hi[3];
  bool Inside(const double p[3], double eps) const
  {
    for (int k = 0; k < 3; ++k)
    {
      if (!(p[k] > this->Lo[k] + eps && p[k] < this->Hi[k] - eps))
      {
        return false;
      }
    }
    return true;
  }
  bool InsideClosed(const double p[3], double eps) const
  {
    for (int k = 0; k < 3; ++k)
    {
      if (p[k] < this->Lo[k] - eps || p[k] > this->Hi[k] + eps)
      {
        return false;
      }
    }
    return true;
  }
};

struct Sample
{
  double P[3];
  double N[3];
};

/// Points with exact outward normals on the boundary of a union of boxes: a grid of
/// `step` on every face, without the parts inside another box (or already sampled).
std::vector<Sample> SampleUnion(const std::vector<Box>& boxes, double step, double jitter, int seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<Sample> out;
  const double eps = 1e-9;
  for (size_t b = 0; b < boxes.size(); ++b)
  {
    const Box& box = boxes[b];
    for (int axis = 0; axis < 3; ++axis)
    {
      for (int side = 0; side < 2; ++side)
      {
        const int i1 = (axis + 1) % 3, i2 = (axis + 2) % 3;
        const int n1 = static_cast<int>(std::round((box.Hi[i1] - box.Lo[i1]) / step));
        const int n2 = static_cast<int>(std::round((box.Hi[i2] - box.Lo[i2]) / step));
        for (int a = 0; a <= n1; ++a)
        {
          for (int c = 0; c <= n2; ++c)
          {
            Sample s;
            s.P[axis] = side ? box.Hi[axis] : box.Lo[axis];
            s.P[i1] = std::min(box.Hi[i1],
              std::max(box.Lo[i1], box.Lo[i1] + a * step + (a > 0 && a < n1 ? u(rng) : 0.0)));
            s.P[i2] = std::min(box.Hi[i2],
              std::max(box.Lo[i2], box.Lo[i2] + c * step + (c > 0 && c < n2 ? u(rng) : 0.0)));
            s.N[0] = s.N[1] = s.N[2] = 0.0;
            s.N[axis] = side ? 1.0 : -1.0;
            bool keep = true;
            for (size_t o = 0; o < boxes.size() && keep; ++o)
            {
              if (o != b &&
                (boxes[o].Inside(s.P, eps) || (o < b && boxes[o].InsideClosed(s.P, eps))))
              {
                keep = false;
              }
            }
            // Points on a face's own border belong to the first face that has them.
            if (keep)
            {
              out.push_back(s);
            }
          }
        }
      }
    }
  }
  return out;
}

vtkSmartPointer<vtkPolyData> ToCloud(const std::vector<Sample>& samples)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (const Sample& s : samples)
  {
    points->InsertNextPoint(s.P);
    normals->InsertNextTuple(s.N);
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->GetPointData()->SetNormals(normals);
  return cloud;
}

struct Fit
{
  vtkSmartPointer<vtkPolyData> Tree;
  double Diagonal = 0;
  vtkIdType SharpLeaves = 0;
  double MaxBlended = 0;
};

Fit RunFit(vtkPolyData* cloud, double tolerance, bool sharp)
{
  vtkNew<vtkSLIMFitter> fitter;
  fitter->SetInputData(cloud);
  fitter->SetTolerance(tolerance);
  fitter->SetSharpFeatures(sharp);
  fitter->Update();
  Fit fit;
  fit.Tree = fitter->GetOutput();
  fit.Diagonal = fitter->GetBoundingBoxDiagonal();
  fit.SharpLeaves = fitter->GetNumberOfSharpLeaves();
  fit.MaxBlended = fitter->GetBlendedMaximumError();
  Expect(vtkSLIMTree::IsValid(fit.Tree), "valid tree: " + vtkSLIMTree::Check(fit.Tree));
  Expect(
    (vtkSLIMTree::GetNumberOfSharpNodes(fit.Tree) > 0) == (fitter->GetNumberOfSharpNodes() > 0),
    "the sharp arrays hold the sharp nodes");
  return fit;
}

/// Largest and RMS Taubin distance of fresh samples near the edges to the fitted zero set.
void EdgeDistances(const Fit& fit, const std::vector<Sample>& probes, double& maximum, double& rms)
{
  vtkNew<vtkSLIMImplicitFunction> f;
  f->SetTree(fit.Tree);
  f->BuildIndex();
  maximum = 0;
  double sum2 = 0;
  for (const Sample& s : probes)
  {
    // The fitter's measure, the Taubin distance |F| / |grad F| (along the normal alone
    // is ill-posed within a tolerance of a concave edge, where the other face is nearer).
    double value, g[3], w;
    f->Evaluate(s.P, value, g, w);
    const double d = std::min(
      0.05 * fit.Diagonal, std::abs(value) / std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]));
    maximum = std::max(maximum, d);
    sum2 += d * d;
  }
  rms = std::sqrt(sum2 / std::max<size_t>(1, probes.size()));
}

/// Probes: fresh samples within `band` of an edge (two coordinates near a box bound).
std::vector<Sample> NearEdges(const std::vector<Box>& boxes, double band)
{
  std::vector<Sample> all = SampleUnion(boxes, 0.0137, 0.004, 7);
  std::vector<Sample> out;
  for (const Sample& s : all)
  {
    int near = 0, on = 0;
    for (const Box& b : boxes)
    {
      int k = 0, o = 0;
      for (int a = 0; a < 3; ++a)
      {
        k += (std::abs(s.P[a] - b.Lo[a]) < band || std::abs(s.P[a] - b.Hi[a]) < band) ? 1 : 0;
        o += (std::abs(s.P[a] - b.Lo[a]) < 1e-3 || std::abs(s.P[a] - b.Hi[a]) < 1e-3) ? 1 : 0;
      }
      near = std::max(near, k);
      on = std::max(on, o);
    }
    // Near an edge, but not on it (there the probe line runs inside the other face).
    if (near >= 2 && on == 1)
    {
      out.push_back(s);
    }
  }
  return out;
}

void CheckCreases(const std::string& name, const std::vector<Box>& boxes, bool wantMin)
{
  const double tolerance = 1e-3;
  const auto samples = SampleUnion(boxes, 0.02, 0.005, 1);
  auto cloud = ToCloud(samples);
  const Fit sharp = RunFit(cloud, tolerance, true);
  const Fit smooth = RunFit(cloud, tolerance, false);
  const auto probes = NearEdges(boxes, 0.06);
  double sharpMax, sharpRMS, smoothMax, smoothRMS;
  EdgeDistances(sharp, probes, sharpMax, sharpRMS);
  EdgeDistances(smooth, probes, smoothMax, smoothRMS);
  const double d = sharp.Diagonal;
  std::cout << name << ": " << samples.size() << " points, " << probes.size()
            << " probes near the edges; sharp: " << vtkSLIMTree::GetNumberOfNodes(sharp.Tree)
            << " nodes, " << sharp.SharpLeaves << " sharp leaves, max " << sharpMax / d << " RMS "
            << sharpRMS / d << " x diag (blended max at the points " << sharp.MaxBlended / d
            << "); smooth: " << vtkSLIMTree::GetNumberOfNodes(smooth.Tree) << " nodes, max "
            << smoothMax / d << " RMS " << smoothRMS / d << "\n";
  Expect(sharp.SharpLeaves > 0, name + ": sharp leaves at the creases");
  Expect(smooth.SharpLeaves == 0, name + ": none with SharpFeatures off");
  Expect(sharpRMS <= tolerance * d, name + ": RMS distance near the edges within the tolerance");
  Expect(sharpMax <= 3 * tolerance * d, name + ": largest distance near the edges within 3x");
  Expect(sharpRMS < 0.5 * smoothRMS, name + ": sharp nodes at least halve the RMS near edges");
  // The operators follow the edges: a concave edge needs a min somewhere.
  vtkDataArray* kind = sharp.Tree->GetPointData()->GetArray(vtkSLIMTree::SharpKindArrayName());
  bool anyMin = false, anyMax = false;
  for (vtkIdType i = 0; kind && i < kind->GetNumberOfTuples(); ++i)
  {
    const int k = static_cast<int>(kind->GetComponent(i, 0));
    if (k != 0)
    {
      const bool corner = vtkSLIMSharp::Count(k) == 3;
      anyMax = anyMax || (k & vtkSLIMSharp::MaxFirstPair) != 0 ||
        (corner && (k & vtkSLIMSharp::MaxWithThird) != 0);
      anyMin = anyMin || (k & vtkSLIMSharp::MaxFirstPair) == 0 ||
        (corner && (k & vtkSLIMSharp::MaxWithThird) == 0);
    }
  }
  Expect(anyMax, name + ": max (convex) edges");
  Expect(anyMin == wantMin, name + (wantMin ? ": min (concave) edges" : ": no min edge"));
}

/// A smooth surface with noise (a torus, points jittered along the normal and normals
/// tilted, as a scan's): SharpFeatures must not turn the noise into creases. No sharp
/// node at all, and a fit as accurate as the smooth one (the sharp attempts cost little).
void CheckNoisyTorus()
{
  const double major = 1.0, minor = 0.4;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * vtkMath::Pi());
  std::vector<Sample> samples;
  for (int i = 0; i < 40000; ++i)
  {
    const double u = angle(rng), v = angle(rng);
    // Area-uniform on the torus: accept v with probability (R + r cos v) / (R + r).
    if (std::uniform_real_distribution<double>(0.0, 1.0)(rng) * (major + minor) >
      major + minor * std::cos(v))
    {
      continue;
    }
    Sample s;
    s.N[0] = std::cos(v) * std::cos(u);
    s.N[1] = std::cos(v) * std::sin(u);
    s.N[2] = std::sin(v);
    const double offset = 0.002 * noise(rng); // 0.07% of the diagonal
    for (int k = 0; k < 3; ++k)
    {
      const double centre = k < 2 ? major * (k == 0 ? std::cos(u) : std::sin(u)) : 0.0;
      s.P[k] = centre + (minor + offset) * s.N[k];
      s.N[k] += 0.1 * noise(rng); // about 6 degrees of tilt
    }
    vtkMath::Normalize(s.N);
    samples.push_back(s);
  }
  auto cloud = ToCloud(samples);
  const double tolerance = 1e-3;
  const Fit sharp = RunFit(cloud, tolerance, true);
  const Fit smooth = RunFit(cloud, tolerance, false);
  const vtkIdType sharpNodes = vtkSLIMTree::GetNumberOfSharpNodes(sharp.Tree);
  std::cout << "noisy torus (" << samples.size() << " points): sharp fit "
            << vtkSLIMTree::GetNumberOfNodes(sharp.Tree) << " nodes, " << sharpNodes << " sharp ("
            << sharp.SharpLeaves << " leaves), blended max " << sharp.MaxBlended / sharp.Diagonal
            << "; smooth fit " << vtkSLIMTree::GetNumberOfNodes(smooth.Tree)
            << " nodes, blended max " << smooth.MaxBlended / smooth.Diagonal << " x diag\n";
  Expect(sharpNodes == 0, "noisy torus: no sharp node on a smooth surface");
  Expect(sharp.MaxBlended <= 1.0000001 * smooth.MaxBlended,
    "noisy torus: the sharp fit as accurate as the smooth one");
}

/// A slab thinner than the supports at the sampling resolution: the blend must keep two
/// sheets, F < 0 between them and > 0 outside, with the zeros at +-t.
void CheckThinSlab()
{
  const double t = 0.01;
  const std::vector<Box> boxes = { Box{ { -1, -1, -t }, { 1, 1, t } } };
  const auto samples = SampleUnion(boxes, 0.025, 0.004, 3);
  auto cloud = ToCloud(samples);
  const double tolerance = 1e-3;
  const Fit fit = RunFit(cloud, tolerance, true);
  vtkNew<vtkSLIMImplicitFunction> f;
  f->SetTree(fit.Tree);
  f->BuildIndex();
  int bad = 0, probes = 0;
  double worst = 0;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (int i = 0; i < 300; ++i)
  {
    const double x = u(rng), y = u(rng);
    // Roots of F along z over [-4t, 4t], on a grid finer than t / 10.
    std::vector<double> roots;
    const int steps = 400;
    double previous = 0;
    for (int k = 0; k <= steps; ++k)
    {
      const double z = -4 * t + 8 * t * k / steps;
      double p[3] = { x, y, z };
      const double v = f->EvaluateFunction(p);
      if (k > 0 && (previous <= 0) != (v <= 0))
      {
        roots.push_back(z);
      }
      previous = v;
    }
    double mid[3] = { x, y, 0.0 };
    ++probes;
    if (roots.size() != 2 || !(f->EvaluateFunction(mid) < 0))
    {
      ++bad;
      continue;
    }
    worst = std::max(worst, std::max(std::abs(roots[0] + t), std::abs(roots[1] - t)));
  }
  std::cout << "thin slab (thickness " << 2 * t << ", " << samples.size()
            << " points): " << vtkSLIMTree::GetNumberOfNodes(fit.Tree) << " nodes, "
            << fit.SharpLeaves << " sharp leaves; " << bad << " of " << probes
            << " lines without exactly two sheets around an inside, worst sheet offset "
            << worst / fit.Diagonal << " x diag\n";
  Expect(bad == 0, "thin slab: two sheets and an inside on every line");
  Expect(worst <= 2 * tolerance * fit.Diagonal, "thin slab: sheets within 2x the tolerance");
}

/// The CPU reference (vtkSLIMRayCaster) on the sharp cube: every hit on the true cube,
/// every normal one of the six face normals (crisp creases: no rounded band), no pixel
/// outside the cube's silhouette (no spurious surface).
void CheckCubeImage()
{
  const std::vector<Box> boxes = { Box{ { -1, -1, -1 }, { 1, 1, 1 } } };
  auto cloud = ToCloud(SampleUnion(boxes, 0.02, 0.005, 1));
  const Fit fit = RunFit(cloud, 1e-3, true);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(4, 3, 5);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30);
  camera->SetClippingRange(1, 20);
  vtkNew<vtkSLIMRayCaster> caster;
  caster->SetInputData(fit.Tree);
  caster->SetCamera(camera);
  caster->SetImageSize(96, 96);
  caster->Update();
  vtkImageData* image = caster->GetOutput();
  vtkDataArray* position = image->GetPointData()->GetArray("Position");
  vtkDataArray* normal = image->GetPointData()->GetArray("Normal");
  vtkDataArray* mask = image->GetPointData()->GetArray("Mask");
  vtkIdType hits = 0, off = 0, tilted = 0;
  double worst = 0, worstCosine = 1;
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    if (mask->GetComponent(i, 0) == 0)
    {
      continue;
    }
    ++hits;
    double p[3], n[3];
    position->GetTuple(i, p);
    normal->GetTuple(i, n);
    // Distance to the cube's surface (inside points: to the nearest face).
    double outside = 0, inside = 1e300;
    for (int k = 0; k < 3; ++k)
    {
      const double e = std::abs(p[k]) - 1.0;
      outside += e > 0 ? e * e : 0.0;
      inside = std::min(inside, -e);
    }
    const double d = outside > 0 ? std::sqrt(outside) : inside;
    worst = std::max(worst, d);
    off += d > 1e-3 * fit.Diagonal ? 1 : 0;
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double cosine =
      std::max(std::abs(n[0]), std::max(std::abs(n[1]), std::abs(n[2]))) / std::max(len, 1e-300);
    worstCosine = std::min(worstCosine, cosine);
    tilted += cosine < std::cos(3.0 * 3.14159265358979 / 180.0) ? 1 : 0;
  }
  std::cout << "cube image (CPU reference, 96x96): " << hits << " hits, worst distance "
            << worst / fit.Diagonal << " x diag, " << off << " beyond the tolerance, " << tilted
            << " normals more than 3 degrees off a face normal (smallest cosine " << worstCosine
            << ")\n";
  Expect(hits > 2000, "cube image: the cube is hit");
  Expect(off == 0, "cube image: every hit on the true cube");
  Expect(tilted == 0, "cube image: crisp creases (every normal a face normal)");
}

/// The kernels of vtkSLIMSharpFunction.h: kinds, combination, ray roots.
void CheckKernels()
{
  Expect(vtkSLIMSharp::IsValidKind(0) && vtkSLIMSharp::IsValidKind(1) &&
      vtkSLIMSharp::IsValidKind(5) && vtkSLIMSharp::IsValidKind(14) &&
      !vtkSLIMSharp::IsValidKind(3) && !vtkSLIMSharp::IsValidKind(9) &&
      !vtkSLIMSharp::IsValidKind(4) && !vtkSLIMSharp::IsValidKind(16),
    "kind codes");
  // max(x, y): the quarter x < 0, y < 0 is inside. Planes f0 = x, f1 = y.
  double a[10] = { 0, 0, 0, 0, 0, 0, 1, 0, 0, 0 };
  double extra[20] = { 0 };
  extra[7] = 1; // f1 = y
  const int kind = vtkSLIMSharp::MakeKind(2, true, false);
  const double o[3] = { -0.5, 2.0, 0.0 }, d[3] = { 0, -1, 0 };
  double t = 0;
  int active = -1;
  const bool hit = vtkSLIMSharp::IntersectRay(kind, a, extra, o, d, 0.0, 10.0, 10.0, t, active);
  Expect(hit && std::abs(t - 2.0) < 1e-12 && active == 1, "ray meets max(x, y) at y = 0");
  // A ray along x = 0.5 > 0 never enters max(x, y) < 0: the root of f1 is not active.
  const double o2[3] = { 0.5, 2.0, 0.0 };
  Expect(!vtkSLIMSharp::IntersectRay(kind, a, extra, o2, d, 0.0, 10.0, 10.0, t, active),
    "no spurious root of an inactive function");
  // min(x, y) (a concave edge): the same ray now meets the x = 0.5 side... at y = 0.
  const int kindMin = vtkSLIMSharp::MakeKind(2, false, false);
  Expect(vtkSLIMSharp::IntersectRay(kindMin, a, extra, o2, d, 0.0, 10.0, 10.0, t, active) &&
      std::abs(t - 2.0) < 1e-12,
    "ray meets min(x, y)");
  double g[3];
  const double x[3] = { -0.2, -0.1, 0 };
  const double v = vtkSLIMSharp::EvaluateWithGradient(kind, a, extra, x, g);
  Expect(std::abs(v + 0.1) < 1e-15 && g[1] == 1.0 && g[0] == 0.0, "value and gradient of max");
}
} // namespace

int TestSLIMFitterSharp(int, char*[])
{
  CheckKernels();
  CheckCreases("cube", { Box{ { -1, -1, -1 }, { 1, 1, 1 } } }, false);
  CheckCreases(
    "L block", { Box{ { -1, -1, -1 }, { 1, 0, 1 } }, Box{ { -1, -1, -1 }, { 0, 1, 1 } } }, true);
  CheckThinSlab();
  CheckNoisyTorus();
  CheckCubeImage();
  return slimtest::ExitCode();
}
