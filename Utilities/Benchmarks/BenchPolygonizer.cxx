// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMPolygonizer against vtkSampleFunction of vtkSLIMImplicitFunction over the support
// box at the same voxel size (issue #12's goal: the polygonizer at least 10x faster at 256
// cells across), side by side in alternating runs.
//
//   BenchPolygonizer [INPUT...] [--cells N] [--runs R]
//
// INPUT: a SLIM tree (.vtp), or a point set or mesh that vtkSLIMPointCloudReader reads,
// fitted by vtkSLIMFitter at its default tolerance (default: the shared dragon,
// ../shared/data/models/xyzrgb_dragon.obj). Per run, both "with the index" (each starts
// from the tree: a fresh vtkSLIMImplicitFunction builds its spatial index inside the
// timing) and "index built" (the same implicit function, its index built beforehand).
// Wall and process CPU seconds (all threads): on a loaded machine the CPU time shows the
// cost the wall time hides. The "dense" column is the polygonizer without its gate, which
// samples every cell of the blocks that cover the supports (the route before the trace).
#include "vtkSLIMFitter.h"
#include "vtkSLIMImplicitFunction.h"
#include "vtkSLIMPointCloudReader.h"
#include "vtkSLIMPolygonizer.h"
#include "vtkSLIMTree.h"

#include "BenchTiming.h"
#include "SlimBenchFormat.h"

#include <CLI/CLI.hpp>

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"
#include "vtkSMPTools.h"
#include "vtkSampleFunction.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace
{
using slim::bench::EndsWith;
using slim::bench::Pieces;
using slim::bench::Time;
using slim::bench::Timing;

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

/// The tree of `path`: read (.vtp) or fitted; null with a message when it cannot be.
vtkSmartPointer<vtkPolyData> LoadTree(const std::string& path, std::string& what)
{
  if (EndsWith(path, ".vtp"))
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    what = "tree";
    vtkSLIMTree::CompactSharpArrays(reader->GetOutput()); // files of the dense sharp layout
    return reader->GetOutput()->GetNumberOfPoints() > 0 ? reader->GetOutput() : nullptr;
  }
  if (!vtkSLIMPointCloudReader::CanReadFile(path.c_str()))
  {
    return nullptr;
  }
  vtkNew<vtkSLIMPointCloudReader> points;
  points->SetFileName(path.c_str());
  vtkNew<vtkSLIMFitter> fitter;
  fitter->SetInputConnection(points->GetOutputPort());
  fitter->Update();
  what = "fitted at the default tolerance";
  return fitter->GetOutput()->GetNumberOfPoints() > 0 ? fitter->GetOutput() : nullptr;
}

/// Alternating runs of both on one tree; prints a table and the median ratios.
void Bench(vtkPolyData* tree, double cells, int runs)
{
  std::vector<std::vector<std::string>> rows;
  std::vector<double> ratioWall, ratioCpu, builtWall, builtCpu;
  using slim::bench::Fixed;
  using slim::bench::Grouped;
  for (int run = 0; run < runs; ++run)
  {
    for (int built = 0; built < 2; ++built)
    {
      // The polygonizer.
      vtkNew<vtkSLIMPolygonizer> poly;
      poly->SetInputData(tree);
      poly->SetNumberOfCellsAcrossDiagonal(cells);
      if (built)
      {
        poly->GetImplicitFunction()->SetTree(tree);
        poly->GetImplicitFunction()->BuildIndex();
      }
      // The dense route (every cell of the blocks that cover the supports, no gate), with
      // the index built by the run above.
      vtkNew<vtkSLIMPolygonizer> dense;
      dense->SetInputData(tree);
      dense->SetNumberOfCellsAcrossDiagonal(cells);
      dense->SetProximityGate(false);
      dense->SetImplicitFunction(poly->GetImplicitFunction());
      const Timing tp = Time([&]() { poly->Update(); });
      const Timing td = Time([&]() { dense->Update(); });
      const double h = poly->GetLastVoxelSize();
      // vtkSampleFunction over the support box at the same voxel size.
      vtkNew<vtkSLIMImplicitFunction> f;
      f->SetTree(tree);
      double b[6];
      f->GetSupportBounds(b); // builds the index
      vtkNew<vtkSLIMImplicitFunction> fresh;
      fresh->SetTree(tree);
      int dims[3];
      for (int d = 0; d < 3; ++d)
      {
        dims[d] = std::max(2, static_cast<int>(std::lround((b[2 * d + 1] - b[2 * d]) / h)) + 1);
      }
      vtkNew<vtkSampleFunction> sample;
      sample->SetImplicitFunction(built ? f.Get() : fresh.Get());
      sample->SetModelBounds(b);
      sample->SetSampleDimensions(dims);
      sample->ComputeNormalsOff();
      const Timing ts = Time([&]() { sample->Update(); });
      const double points = static_cast<double>(dims[0]) * dims[1] * dims[2];
      (built ? builtWall : ratioWall).push_back(ts.Wall / tp.Wall);
      (built ? builtCpu : ratioCpu).push_back(ts.Cpu / tp.Cpu);
      vtkPolyData* mesh = poly->GetOutput();
      rows.push_back({ std::to_string(run + 1),
        built ? "index built" : "with the index",
        Fixed(tp.Wall, 3),
        Fixed(tp.Cpu, 3),
        Grouped(poly->GetLastNumberOfSamples()),
        Fixed(ts.Wall, 3),
        Fixed(ts.Cpu, 3),
        Grouped(static_cast<long long>(points)),
        Fixed(td.Cpu, 3),
        Grouped(dense->GetLastNumberOfSamples()),
        Fixed(ts.Wall / tp.Wall, 2),
        Fixed(ts.Cpu / tp.Cpu, 2),
        Grouped(mesh->GetNumberOfPolys()),
        std::to_string(Pieces(mesh)),
        Grouped(poly->GetLastNumberOfGatedTriangles()) });
    }
  }
  slim::bench::PrintTable(std::cout,
    { "run",
      "timing",
      "polygonizer s",
      "cpu s",
      "samples",
      "vtkSampleFunction s",
      "cpu s",
      "samples",
      "dense cpu s",
      "samples",
      "ratio",
      "cpu ratio",
      "triangles",
      "pieces",
      "gated" },
    rows);
  std::cout << "median ratio vtkSampleFunction / polygonizer: with the index build "
            << Fixed(Median(ratioWall), 2) << " (cpu " << Fixed(Median(ratioCpu), 2)
            << "), index built " << Fixed(Median(builtWall), 2) << " (cpu "
            << Fixed(Median(builtCpu), 2) << "); goal >= 10\n";
}
} // namespace

int main(int argc, char* argv[])
{
  std::vector<std::string> inputs;
  double cells = 256.0;
  int runs = 3;
  CLI::App app{ "vtkSLIMPolygonizer against vtkSampleFunction at the same voxel size" };
  app.add_option("inputs", inputs, "SLIM trees (.vtp) or point sets / meshes to fit");
  app.add_option("--cells", cells, "Polygonizer cells across the diagonal")
    ->check(CLI::Range(4.0, 4096.0));
  app.add_option("--runs", runs, "Alternating runs")->check(CLI::Range(1, 100));
  CLI11_PARSE(app, argc, argv);
  if (inputs.empty())
  {
    const char* shared = std::getenv("SLIM_SHARED_DIR");
    inputs.push_back(std::string(shared ? shared : "../shared") + "/data/models/xyzrgb_dragon.obj");
  }
  std::cout << "machine: " << slim::bench::CpuModel() << ", nproc "
            << std::thread::hardware_concurrency() << ", vtkSMPTools backend "
            << vtkSMPTools::GetBackend() << " ("
            << std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads()) << " threads), load average "
            << slim::bench::LoadAverage() << "\n";
  using slim::bench::Fixed;
  using slim::bench::Grouped;
  int status = 0;
  for (const std::string& path : inputs)
  {
    std::string what;
    vtkSmartPointer<vtkPolyData> tree = LoadTree(path, what);
    if (!tree)
    {
      std::cerr << path << ": not a SLIM tree (.vtp) nor a readable point set or mesh\n";
      status = 1;
      continue;
    }
    vtkNew<vtkSLIMImplicitFunction> f;
    f->SetTree(tree);
    const Timing index = Time([&]() { f->BuildIndex(); });
    std::cout << "\n"
              << path << " (" << what << "): " << Grouped(tree->GetNumberOfPoints()) << " nodes, "
              << Grouped(f->GetNumberOfSelectedNodes()) << " leaves; index " << Fixed(index.Wall, 3)
              << " s; " << cells << " cells across\n";
    Bench(tree, cells, runs);
  }
  return status;
}
