// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMFitter's face samples (SampleFaces) judged against the source mesh: the shared CAD
// parts and the bunny (../shared/data/models; skipped when absent), read as `slim fit`
// reads them (faces kept), fitted at the default tolerance with the faces sampled and with
// the vertices only, side by side. The truth is the mesh itself: the Taubin distance
// |F| / |grad F| of the fitted blend at 40,000 points drawn on the mesh's triangles
// (area-weighted, a fixed seed, independent of the fitter's regular samples), as quantiles
// of the bounding-box diagonal. With the faces sampled, q99 must stay under bounds set near
// the measured figures (2026-12-17), which the vertex-only fits exceed on every part (up to
// 40 times on featuretype), and no part may get worse. The bunny's triangles are smaller
// than the spacing: only its crease faces (a vertex normal more than 25 degrees from the
// face normal, 1,680 of 69,451) get a sample, with their face normal. Each mesh is also
// fitted with the sharp preview off (vtkSLIMFitter::SharpPreview, a speed-up): the default
// fit must keep that fit's accuracy and about its node count; and with
// FaceSampledMinimumPoints at MinimumPoints (15): the coarse meshes (block, casting,
// featuretype) must fit closer with the default 8, the others not change.
#include "vtkSLIMFitter.h"
#include "vtkSLIMImplicitFunction.h"
#include "vtkSLIMPointCloudReader.h"
#include "vtkSLIMTree.h"

#include "slimTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangle.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{
using slimtest::Expect;

// The sharp preview against the attempts on every point (bounds about twice the largest
// change measured on the six meshes).
constexpr double PreviewQ99 = 1.02;
constexpr double PreviewQ90 = 1.05;
constexpr double PreviewNodes = 0.05;

/// `count` points on the triangles (fans of the polygons) of `mesh`, area-weighted.
std::vector<double> MeshSamples(vtkPolyData* mesh, int count)
{
  std::vector<double> corners; // 9 per triangle
  std::vector<double> cumulative;
  double total = 0;
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(size, ids);
    for (vtkIdType c = 1; c + 1 < size; ++c)
    {
      double p[3][3];
      mesh->GetPoint(ids[0], p[0]);
      mesh->GetPoint(ids[c], p[1]);
      mesh->GetPoint(ids[c + 1], p[2]);
      total += vtkTriangle::TriangleArea(p[0], p[1], p[2]);
      cumulative.push_back(total);
      corners.insert(corners.end(), &p[0][0], &p[0][0] + 9);
    }
  }
  std::mt19937 rng(20261217u);
  const auto uniform = [&rng]() { return static_cast<double>(rng() >> 8) / 16777216.0; };
  std::vector<double> out;
  for (int i = 0; i < count && total > 0; ++i)
  {
    const size_t t = std::min(cumulative.size() - 1,
      static_cast<size_t>(
        std::lower_bound(cumulative.begin(), cumulative.end(), uniform() * total) -
        cumulative.begin()));
    double a = uniform(), b = uniform();
    if (a + b > 1)
    {
      a = 1 - a;
      b = 1 - b;
    }
    const double* p = &corners[9 * t];
    for (int k = 0; k < 3; ++k)
    {
      out.push_back(p[k] + a * (p[3 + k] - p[k]) + b * (p[6 + k] - p[k]));
    }
  }
  return out;
}

struct Figures
{
  double Q50 = 0, Q90 = 0, Q99 = 0, Seconds = 0;
  vtkIdType Samples = 0, Nodes = 0;
  int MinimumPoints = 0; // vtkSLIMFitter::GetUsedMinimumPoints
};

Figures FitAndMeasure(vtkPolyData* mesh,
  bool sampleFaces,
  const std::vector<double>& truth,
  bool sharpPreview = true,
  bool faceSampledMinimum = true)
{
  vtkNew<vtkSLIMFitter> fitter;
  fitter->SetInputData(mesh);
  fitter->SetSampleFaces(sampleFaces);
  fitter->SetSharpPreview(sharpPreview);
  if (!faceSampledMinimum)
  {
    fitter->SetFaceSampledMinimumPoints(fitter->GetMinimumPoints());
  }
  fitter->ComputeBlendedErrorOff();
  const auto start = std::chrono::steady_clock::now();
  fitter->Update();
  Figures f;
  f.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  f.Samples = fitter->GetNumberOfFaceSamples();
  f.Nodes = fitter->GetNumberOfNodes();
  f.MinimumPoints = fitter->GetUsedMinimumPoints();
  vtkPolyData* tree = fitter->GetOutput();
  Expect(vtkSLIMTree::IsValid(tree), "a valid tree");
  vtkNew<vtkSLIMImplicitFunction> implicit;
  implicit->SetTree(tree);
  implicit->BuildIndex();
  const double diagonal = fitter->GetBoundingBoxDiagonal();
  std::vector<double> distances;
  for (size_t i = 0; i < truth.size(); i += 3)
  {
    double value = 0, gradient[3] = { 0, 0, 0 };
    implicit->EvaluateWithGradient(&truth[i], value, gradient);
    const double g =
      std::sqrt(gradient[0] * gradient[0] + gradient[1] * gradient[1] + gradient[2] * gradient[2]);
    distances.push_back(g > 0 ? std::fabs(value) / g / diagonal : 1.0);
  }
  std::sort(distances.begin(), distances.end());
  const auto quantile = [&distances](double q)
  { return distances[static_cast<size_t>(q * static_cast<double>(distances.size() - 1))]; };
  f.Q50 = quantile(0.5);
  f.Q90 = quantile(0.9);
  f.Q99 = quantile(0.99);
  return f;
}
} // namespace

int TestSLIMFitterFaceSamples(int, char*[])
{
  struct Part
  {
    const char* Name;
    double Bound; // q99 with the faces sampled, x diagonal
    bool Coarse;  // vtkSLIMFitter::FaceSampledMinimumPoints applies
  };
  // Bounds about 1.3x the q99 measured on 2026-12-17 with the faces sampled (docs/accuracy.md);
  // measured: fandisk 0.0032, block 0.0039, casting 0.0036, featuretype 0.0058, counter
  // 0.0048, bunny 0.00065; vertices only: fandisk 0.0055, block 0.0118, casting 0.0144,
  // featuretype 0.235, counter 0.0326, bunny 0.00079, each above its bound. The coarse
  // meshes' (FaceSampledMinimumPoints 8 instead of MinimumPoints 15) about 1.3x their q99
  // then (2026-12-17): block 0.00102, casting 0.00092, featuretype 0.00157; with 15 they
  // were 0.00164, 0.00131 and 0.00281, each above its bound.
  const Part parts[] = { { "fandisk.obj", 4e-3, false },
    { "block.off", 1.35e-3, true },
    { "casting.off", 1.2e-3, true },
    { "featuretype.stl", 2.1e-3, true },
    { "counter.stl", 5.8e-3, false },
    { "bunny.ply", 7e-4, false } };
  int found = 0;
  for (const Part& part : parts)
  {
    const std::string name = part.Name;
    const std::string path = slimtest::SharedFile("data/models/" + name);
    if (path.empty())
    {
      continue;
    }
    ++found;
    vtkNew<vtkSLIMPointCloudReader> reader;
    reader->SetFileName(path.c_str());
    reader->KeepFacesOn();
    reader->Update();
    vtkPolyData* mesh = reader->GetOutput();
    Expect(mesh->GetNumberOfPolys() > 1000, name + ": read with its faces");
    const std::vector<double> truth = MeshSamples(mesh, 40000);
    const Figures vertices = FitAndMeasure(mesh, false, truth);
    const Figures faces = FitAndMeasure(mesh, true, truth);
    const Figures full = FitAndMeasure(mesh, true, truth, false);
    const Figures fifteen = FitAndMeasure(mesh, true, truth, true, false);
    std::cout << std::setprecision(3) << name << " (" << mesh->GetNumberOfPoints()
              << " vertices), distance of the mesh to the fit x diagonal, q50 / q90 / q99:"
              << " vertices only " << vertices.Q50 << " / " << vertices.Q90 << " / " << vertices.Q99
              << " (" << vertices.Nodes << " nodes, " << vertices.Seconds << " s); faces sampled (+"
              << faces.Samples << " points) " << faces.Q50 << " / " << faces.Q90 << " / "
              << faces.Q99 << " (" << faces.Nodes << " nodes, " << faces.Seconds << " s, x"
              << faces.Seconds / vertices.Seconds << "); without the sharp preview " << full.Q50
              << " / " << full.Q90 << " / " << full.Q99 << " (" << full.Nodes << " nodes, "
              << full.Seconds << " s); min points " << faces.MinimumPoints << ", with "
              << fifteen.MinimumPoints << ": " << fifteen.Q50 << " / " << fifteen.Q90 << " / "
              << fifteen.Q99 << " (" << fifteen.Nodes << " nodes, " << fifteen.Seconds << " s)\n";
    Expect(faces.Q99 <= part.Bound, name + ": q99 with the faces sampled within its bound");
    Expect(faces.Q99 <= 1.05 * vertices.Q99, name + ": sampling the faces makes nothing worse");
    // A coarse mesh's face samples lie exactly on its faces: 8 points per ball hold there,
    // and smaller balls resolve its small steps (measured: q99 x0.56-0.70, nodes +7-12%).
    // The dense meshes' fits (fandisk, counter, the bunny) are the same as with 15.
    Expect(faces.MinimumPoints == (part.Coarse ? 8 : 15), name + ": the minimum points used");
    if (part.Coarse)
    {
      Expect(faces.Q99 <= 0.85 * fifteen.Q99 &&
          static_cast<double>(faces.Nodes) <= 1.2 * static_cast<double>(fifteen.Nodes),
        name + ": the coarse mesh's minimum points make q99 lower for few more nodes");
    }
    else
    {
      Expect(faces.Nodes == fifteen.Nodes && faces.Q99 == fifteen.Q99,
        name + ": a dense mesh's fit does not depend on FaceSampledMinimumPoints");
    }
    // The preview of large cells' sharp attempts (vtkSLIMFitter::SharpPreview) is a speed-up
    // only: against the attempts on every point the same accuracy (measured 2026-12-17: q99
    // within 1%, q90 within 3%) and about as many nodes (within 3%: a wrongly stopped
    // attempt subdivides).
    Expect(faces.Q99 <= PreviewQ99 * full.Q99 && faces.Q90 <= PreviewQ90 * full.Q90,
      name + ": the sharp preview keeps the accuracy of the attempts on every point");
    Expect(std::abs(static_cast<double>(faces.Nodes - full.Nodes)) <=
        PreviewNodes * static_cast<double>(full.Nodes),
      name + ": the sharp preview keeps about the nodes of the attempts on every point");
  }
  if (found == 0)
  {
    std::cout << "SKIP: none of the shared meshes is present\n";
    return slimtest::SkipReturnCode;
  }
  return slimtest::ExitCode();
}
