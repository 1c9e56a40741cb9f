// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The plain VTK route (issue #12 item 2): vtkSampleFunction of vtkSLIMImplicitFunction
// over the support bounds and vtkFlyingEdges3D at 0, in the default nearest-node outside
// mode and in OUTSIDE_CLASSIFIED, side by side, with vtkSLIMPolygonizer's pieces for
// reference.
//
//   BenchPlainRoute [INPUT...] [--res 64,128,256] [--no-analytic]
//
// INPUT: a SLIM tree (.vtp), or a mesh that vtkSLIMPointCloudReader reads, fitted by
// vtkSLIMFitter at its default tolerance and measured against (default: the shared dragon
// and bunny, ../shared/data/models/xyzrgb_dragon.obj and bunny_res2.ply, when present).
// The analytic sphere and torus trees of the tests (Testing/Cxx/slimSyntheticTrees.h) are
// measured against their analytic surfaces (largest distance of a vertex); the scans
// against the source mesh (99th percentile of the vertices' distances). Distances are
// over the diagonal of the support bounds. Per mode: BuildIndex() seconds (wall and
// process CPU) and the classification's bytes; per resolution: vtkSampleFunction
// seconds, triangles, pieces, open edges (not in exactly two triangles), distance.
#include "vtkSLIMFitter.h"
#include "vtkSLIMImplicitFunction.h"
#include "vtkSLIMPointCloudReader.h"
#include "vtkSLIMPolygonizer.h"
#include "vtkSLIMTree.h"

#include "slimSyntheticTrees.h"

#include "BenchTiming.h"
#include "SlimBenchFormat.h"

#include <CLI/CLI.hpp>

#include "vtkFeatureEdges.h"
#include "vtkFlyingEdges3D.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSampleFunction.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace
{
using slim::bench::EndsWith;
using slim::bench::Fixed;
using slim::bench::Grouped;
using slim::bench::Pieces;
using slim::bench::Time;
using slim::bench::Timing;

/// What is measured: a tree and the distance of a point to the truth.
struct Case
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Tree;
  std::function<double(const double*)> Distance; ///< |distance| to the truth
  bool Analytic = false;                         ///< max distance, else q99
  vtkSmartPointer<vtkPolyData> Source;           ///< scans: the source mesh
};

vtkIdType OpenEdges(vtkPolyData* mesh)
{
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(mesh);
  edges->BoundaryEdgesOn();
  edges->NonManifoldEdgesOn();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  return edges->GetOutput()->GetNumberOfLines();
}

/// Max (analytic) or 99th percentile (scans) of the vertices' distances.
double MeshDistance(vtkPolyData* mesh, const Case& c)
{
  std::vector<double> d(static_cast<size_t>(mesh->GetNumberOfPoints()));
  vtkSMPTools::For(0,
    mesh->GetNumberOfPoints(),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        double x[3];
        mesh->GetPoint(i, x);
        d[i] = c.Distance(x);
      }
    });
  if (d.empty())
  {
    return 0.0;
  }
  if (c.Analytic)
  {
    return *std::max_element(d.begin(), d.end());
  }
  const size_t q = static_cast<size_t>(0.99 * (d.size() - 1));
  std::nth_element(d.begin(), d.begin() + q, d.end());
  return d[q];
}

double Diagonal(const double b[6])
{
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

void Bench(const Case& c, const std::vector<int>& resolutions)
{
  vtkNew<vtkSLIMPolygonizer> poly;
  poly->SetInputData(c.Tree);
  poly->SetNumberOfCellsAcrossDiagonal(256);
  poly->Update();
  std::cout << "\n"
            << c.Name << ": " << Grouped(c.Tree->GetNumberOfPoints())
            << " nodes; vtkSLIMPolygonizer at 256 cells: "
            << Grouped(poly->GetOutput()->GetNumberOfPolys()) << " triangles, "
            << Pieces(poly->GetOutput()) << " piece(s)\n";
  std::vector<std::vector<std::string>> rows;
  for (int mode :
    { vtkSLIMImplicitFunction::OUTSIDE_NEAREST_NODE, vtkSLIMImplicitFunction::OUTSIDE_CLASSIFIED })
  {
    vtkNew<vtkSLIMImplicitFunction> f;
    f->SetTree(c.Tree);
    f->SetOutsideMode(mode);
    const Timing build = Time([&]() { f->BuildIndex(); });
    double b[6];
    f->GetSupportBounds(b);
    const double diagonal = Diagonal(b);
    const std::string name = mode == vtkSLIMImplicitFunction::OUTSIDE_CLASSIFIED
      ? "classified (voxel " + Fixed(f->GetClassificationVoxelSize() / diagonal * 1000.0, 2) +
        "e-3 diag.)"
      : "nearest node";
    for (int res : resolutions)
    {
      vtkNew<vtkSampleFunction> sample;
      sample->SetImplicitFunction(f);
      sample->SetModelBounds(b);
      sample->SetSampleDimensions(res, res, res);
      sample->ComputeNormalsOff();
      vtkNew<vtkFlyingEdges3D> contour;
      contour->SetInputConnection(sample->GetOutputPort());
      contour->SetValue(0, 0.0);
      contour->ComputeNormalsOff();
      const Timing ts = Time([&]() { sample->Update(); });
      contour->Update();
      vtkPolyData* mesh = contour->GetOutput();
      rows.push_back({ name,
        Fixed(build.Wall, 3),
        Fixed(build.Cpu, 3),
        Grouped(static_cast<long long>(f->GetClassificationMemorySize())),
        std::to_string(res),
        Fixed(ts.Wall, 3),
        Fixed(ts.Cpu, 3),
        Grouped(mesh->GetNumberOfPolys()),
        std::to_string(Pieces(mesh)),
        Grouped(OpenEdges(mesh)),
        Fixed(MeshDistance(mesh, c) / diagonal * 1000.0, 4) });
    }
  }
  slim::bench::PrintTable(std::cout,
    { "outside mode",
      "BuildIndex s",
      "cpu s",
      "classification bytes",
      "samples^3",
      "vtkSampleFunction s",
      "cpu s",
      "triangles",
      "pieces",
      "open edges",
      std::string(c.Analytic ? "max" : "q99") + " distance (1e-3 diag.)" },
    rows);
}

/// A scan: fitted (or read as a tree, then without a source to measure against).
bool LoadCase(const std::string& path, Case& c)
{
  c.Name = path;
  if (EndsWith(path, ".vtp"))
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    c.Tree = reader->GetOutput();
    vtkSLIMTree::CompactSharpArrays(c.Tree); // files of the dense sharp layout
    c.Distance = [](const double*) { return 0.0; };
    c.Name += " (tree, no source: distances 0)";
    return c.Tree->GetNumberOfPoints() > 0;
  }
  if (!vtkSLIMPointCloudReader::CanReadFile(path.c_str()))
  {
    return false;
  }
  vtkNew<vtkSLIMPointCloudReader> points;
  points->SetFileName(path.c_str());
  vtkNew<vtkSLIMFitter> fitter;
  fitter->SetInputConnection(points->GetOutputPort());
  fitter->Update();
  c.Tree = fitter->GetOutput();
  c.Name += " (fitted, " + Grouped(fitter->GetNumberOfLeaves()) + " leaves)";
  vtkSmartPointer<vtkPolyData> source;
  if (EndsWith(path, ".obj"))
  {
    vtkNew<vtkOBJReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    source = reader->GetOutput();
  }
  else if (EndsWith(path, ".ply"))
  {
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    source = reader->GetOutput();
  }
  if (!source || source->GetNumberOfPolys() == 0)
  {
    c.Distance = [](const double*) { return 0.0; };
    c.Name += ", no source mesh: distances 0";
    return c.Tree->GetNumberOfPoints() > 0;
  }
  c.Source = source;
  auto locator = vtkSmartPointer<vtkStaticCellLocator>::New();
  locator->SetDataSet(source);
  locator->BuildLocator();
  c.Distance = [locator](const double* x)
  {
    double closest[3], d2;
    vtkIdType cell;
    int sub;
    vtkNew<vtkGenericCell> scratch;
    locator->FindClosestPoint(x, closest, scratch, cell, sub, d2);
    return std::sqrt(d2);
  };
  return c.Tree->GetNumberOfPoints() > 0;
}
} // namespace

int main(int argc, char* argv[])
{
  std::vector<std::string> inputs;
  std::vector<int> resolutions = { 64, 128, 256 };
  bool noAnalytic = false;
  CLI::App app{ "The plain VTK route: vtkSampleFunction + vtkFlyingEdges3D per outside mode" };
  app.add_option("inputs", inputs, "SLIM trees (.vtp) or meshes to fit and measure against");
  app.add_option("--res", resolutions, "Samples along each axis")
    ->delimiter(',')
    ->check(CLI::Range(4, 1024));
  app.add_flag("--no-analytic", noAnalytic, "Skip the analytic sphere and torus trees");
  CLI11_PARSE(app, argc, argv);
  std::cout << "machine: " << slim::bench::CpuModel() << ", nproc "
            << std::thread::hardware_concurrency() << ", vtkSMPTools backend "
            << vtkSMPTools::GetBackend() << " ("
            << std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads()) << " threads), load average "
            << slim::bench::LoadAverage() << "\n";
  if (!noAnalytic)
  {
    const double o[3] = { 0.3, -0.2, 0.1 };
    Case sphere;
    sphere.Name = "analytic sphere (1,500 leaves)";
    sphere.Tree = slimtest::MakeSphereTree(1500, o, 1.0, true);
    sphere.Analytic = true;
    sphere.Distance = [o](const double* x)
    {
      return std::abs(std::sqrt((x[0] - o[0]) * (x[0] - o[0]) + (x[1] - o[1]) * (x[1] - o[1]) +
                        (x[2] - o[2]) * (x[2] - o[2])) -
        1.0);
    };
    Bench(sphere, resolutions);
    slimtest::Torus torus;
    torus.Center[0] = 0.1;
    torus.Center[2] = -0.2;
    Case t;
    t.Name = "analytic torus (5,760 leaves)";
    t.Tree = slimtest::MakeTorusTree(torus, 120, 48, true);
    t.Analytic = true;
    t.Distance = [torus](const double* x) { return std::abs(torus.Distance(x)); };
    Bench(t, resolutions);
  }
  if (inputs.empty())
  {
    const char* shared = std::getenv("SLIM_SHARED_DIR");
    const std::string models = std::string(shared ? shared : "../shared") + "/data/models/";
    for (const char* name : { "xyzrgb_dragon.obj", "bunny_res2.ply" })
    {
      if (std::ifstream(models + name).good())
      {
        inputs.push_back(models + name);
      }
    }
  }
  int status = 0;
  for (const std::string& path : inputs)
  {
    Case c;
    if (!LoadCase(path, c))
    {
      std::cerr << path << ": not a SLIM tree (.vtp) nor a readable point set or mesh\n";
      status = 1;
      continue;
    }
    Bench(c, resolutions);
  }
  return status;
}
