// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Speed of vtkSLIMImplicitFunction (evaluations per second, 1 thread and all threads) on
// a generated sphere tiled with N leaves (default 100,000) in a binary tree, and of
// vtkSLIMRayCaster on the same tree (the paper's "CPU" column).
//
//   BenchImplicitFunction [--leaves N] [--points M] [--image W] [--no-raycast]
//
// Target: >= 2 million evaluations/s on 2 cores for points near the surface.
#include "vtkSLIMImplicitFunction.h"
#include "vtkSLIMRayCaster.h"

#include "slimSyntheticTrees.h"

#include "SlimBenchFormat.h"

#include <CLI/CLI.hpp>

#include "vtkCamera.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTimerLog.h"
#include "vtkVersion.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace
{
double Seconds(const std::function<void()>& fn)
{
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  fn();
  timer->StopTimer();
  return timer->GetElapsedTime();
}

/// Wall and process CPU seconds of the fastest of `repeats` runs with `threads` threads.
/// On a loaded machine the CPU time (all threads) shows the cost the wall time hides.
struct Timing
{
  double Wall = 1e300;
  double Cpu = 1e300;
};
Timing Best(int threads, int repeats, const std::function<void()>& fn)
{
  Timing best;
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads },
    [&]()
    {
      for (int r = 0; r < repeats; ++r)
      {
        const std::clock_t c0 = std::clock();
        const double wall = Seconds(fn);
        const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
        if (wall < best.Wall)
        {
          best.Wall = wall;
          best.Cpu = cpu;
        }
      }
    });
  return best;
}
} // namespace

int main(int argc, char* argv[])
{
  int leaves = 100000;
  int points = 2000000;
  int image = 512;
  bool noRaycast = false;
  CLI::App app{ "Speed of vtkSLIMImplicitFunction and vtkSLIMRayCaster on a generated sphere "
                "tree" };
  app.add_option("--leaves", leaves, "Leaves of the sphere tree")
    ->check(CLI::Range(2, 100000000))
    ->capture_default_str();
  app.add_option("--points", points, "Evaluation points")
    ->check(CLI::Range(1000, 1000000000))
    ->capture_default_str();
  app.add_option("--image", image, "Ray-cast image width and height")
    ->check(CLI::Range(16, 16384))
    ->capture_default_str();
  app.add_flag("--no-raycast", noRaycast, "Skip the vtkSLIMRayCaster timing");
  CLI11_PARSE(app, argc, argv);
  const bool raycast = !noRaycast;
  const int maxThreads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  std::cout << "machine: " << slim::bench::CpuModel() << ", nproc "
            << std::thread::hardware_concurrency() << ", vtkSMPTools backend "
            << vtkSMPTools::GetBackend() << " (" << maxThreads << " threads), VTK "
            << vtkVersion::GetVTKVersion() << "\n";

  const double o[3] = { 0.0, 0.0, 0.0 };
  const double r = 1.0;
  vtkSmartPointer<vtkPolyData> tree;
  const double tTree = Seconds([&]() { tree = slimtest::MakeSphereTree(leaves, o, r, true); });
  vtkNew<vtkSLIMImplicitFunction> f;
  f->SetTree(tree);
  const double tIndex = Seconds([&]() { f->BuildIndex(); });
  std::cout << "tree: sphere, " << tree->GetNumberOfPoints() << " nodes, "
            << f->GetNumberOfSelectedNodes() << " leaves selected (generated in " << std::fixed
            << std::setprecision(2) << tTree << " s, index built in " << tIndex << " s)\n";

  // Points: (a) in the shell where the supports overlap (every point is inside some
  // support: the realistic case for ray marching and contouring); (b) uniform in the
  // bounding box of the supports (mostly outside: nearest-node fallback).
  const double s = 1.5 * r * std::sqrt(4.0 * slimtest::Pi / leaves);
  std::vector<double> shell(3 * static_cast<size_t>(points)), box(3 * static_cast<size_t>(points));
  {
    std::mt19937 rng(1);
    std::normal_distribution<double> gauss;
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    double b[6];
    f->GetSupportBounds(b);
    for (int i = 0; i < points; ++i)
    {
      double d[3] = { gauss(rng), gauss(rng), gauss(rng) };
      const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const double rad = r + 0.9 * s * uni(rng);
      for (int k = 0; k < 3; ++k)
      {
        shell[3 * i + k] = o[k] + rad * d[k] / len;
        box[3 * i + k] =
          0.5 * (b[2 * k] + b[2 * k + 1]) + 0.5 * (b[2 * k + 1] - b[2 * k]) * uni(rng);
      }
    }
  }
  std::vector<double> values(static_cast<size_t>(points));
  auto evaluateAll = [&](const std::vector<double>& pts)
  {
    vtkSMPTools::For(0,
      points,
      4096,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          double v, g[3], w;
          f->Evaluate(&pts[3 * i], v, g, w);
          values[i] = v;
        }
      });
  };
  // The virtual vtkImplicitFunction entry point (what vtkSampleFunction calls): value
  // only, plus the modification-time check of the lazy index.
  auto evaluateValues = [&](const std::vector<double>& pts)
  {
    vtkSMPTools::For(0,
      points,
      4096,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          double x[3] = { pts[3 * i], pts[3 * i + 1], pts[3 * i + 2] };
          values[i] = f->EvaluateFunction(x);
        }
      });
  };
  vtkNew<vtkDoubleArray> input;
  input->SetNumberOfComponents(3);
  input->SetNumberOfTuples(points);
  std::copy(shell.begin(), shell.end(), input->GetPointer(0));
  vtkNew<vtkDoubleArray> output;

  // (c) the shell points in a spatially coherent order (Z order of a 1024^3 grid), as
  // ray marching and grid sampling visit them.
  std::vector<double> sorted(shell.size());
  {
    double b[6];
    f->GetSupportBounds(b);
    std::vector<std::pair<std::uint64_t, int>> keys(static_cast<size_t>(points));
    for (int i = 0; i < points; ++i)
    {
      std::uint64_t key = 0;
      for (int k = 0; k < 3; ++k)
      {
        const auto q = static_cast<std::uint64_t>(std::min(1023.0,
          std::max(0.0, 1024.0 * (shell[3 * i + k] - b[2 * k]) / (b[2 * k + 1] - b[2 * k]))));
        for (int bit = 0; bit < 10; ++bit)
        {
          key |= ((q >> bit) & 1ULL) << (3 * bit + k);
        }
      }
      keys[i] = { key, i };
    }
    std::sort(keys.begin(), keys.end());
    for (int i = 0; i < points; ++i)
    {
      std::copy(&shell[3 * keys[i].second], &shell[3 * keys[i].second] + 3, &sorted[3 * i]);
    }
  }

  std::vector<int> threadCounts = { 1 };
  if (maxThreads > 1)
  {
    threadCounts.push_back(maxThreads);
  }
  std::cout << "evaluations per second, " << points
            << " points, best of 3 (wall clock; per CPU-second, which a loaded machine does not "
               "distort; CPU/wall = cores actually used):\n";
  struct Case
  {
    const char* Name;
    std::function<void()> Run;
  };
  const Case cases[] = {
    { "shell, random order, Evaluate()", [&]() { evaluateAll(shell); } },
    { "shell, coherent order, Evaluate()", [&]() { evaluateAll(sorted); } },
    { "shell, coherent order, EvaluateFunction(x)", [&]() { evaluateValues(sorted); } },
    { "shell, random order, batched EvaluateFunction()",
      [&]() { f->EvaluateFunction(input, output); } },
    { "bounding box, random order, Evaluate()", [&]() { evaluateAll(box); } },
  };
  for (const Case& c : cases)
  {
    for (int t : threadCounts)
    {
      const Timing x = Best(t, 3, c.Run);
      std::cout << "  " << std::left << std::setw(48) << c.Name << std::right << t
                << (t == 1 ? " thread:  " : " threads: ") << std::fixed << std::setprecision(2)
                << std::setw(6) << points / x.Wall / 1e6 << " M/s wall, " << std::setw(6)
                << points / x.Cpu / 1e6 << " M/s per CPU-second, CPU/wall " << x.Cpu / x.Wall
                << "\n";
    }
  }
  std::cout << std::right;

  if (raycast)
  {
    // The CPU ray caster on the same tree: perspective camera looking at the sphere.
    vtkNew<vtkCamera> camera;
    camera->SetPosition(0.3, 0.4, 4.0);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(30);
    camera->SetClippingRange(1.0, 8.0);
    vtkNew<vtkSLIMRayCaster> caster;
    caster->SetInputData(tree);
    caster->SetCamera(camera);
    caster->SetImageSize(image, image);
    std::cout << "ray casting " << image << "x" << image << " (best of 2):\n";
    for (int t : threadCounts)
    {
      const Timing sec = Best(t,
        2,
        [&]()
        {
          caster->Modified();
          caster->Update();
        });
      std::cout << "  " << t << (t == 1 ? " thread:  " : " threads: ") << std::setprecision(3)
                << sec.Wall << " s = " << std::setprecision(2) << 1.0 / sec.Wall
                << " frames/s (CPU " << std::setprecision(3) << sec.Cpu << " s, CPU/wall "
                << std::setprecision(2) << sec.Cpu / sec.Wall << "), "
                << caster->GetLastNumberOfHits() << " hit pixels, "
                << caster->GetLastNumberOfEvaluations() << " evaluations of F\n";
    }
  }
  return 0;
}
