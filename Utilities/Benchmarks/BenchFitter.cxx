// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Speed of vtkSLIMFitter on generated oriented points: a "bumpy sphere"
// r = 1 + 0.1 sin(5x) sin(5y) sin(5z) (x, y, z on the unit sphere) or a torus (R 1, r 0.35,
// vtkSLIMTorusSource),
// with Gaussian noise along the normals, fitted with 1 and 2 threads side by side.
//
//   BenchFitter [--points N] [--tolerance E] [--shape bumpy|torus] [--noise S]
//               [--threads 1,2]
//
// Prints points/s, nodes, leaves, depth, wall and CPU seconds, the blended errors and the
// peak resident memory (getrusage), and whether the trees are bit-identical.
// Target: 1,000,000 points at tolerance 1e-3 in <= 60 s on 2 cores.
#include "vtkSLIMFitter.h"
#include "vtkSLIMTorusSource.h"
#include "vtkSLIMTree.h"

#include "SlimBenchFormat.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"

#include <CLI/CLI.hpp>

#include <sys/resource.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
double PeakMemoryMiB()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0; // kB on Linux
}

/// N oriented points of the shape, noise `sigma` (absolute) along the normals.
vtkSmartPointer<vtkPolyData> Generate(vtkIdType n, bool torus, double sigma)
{
  if (torus)
  {
    vtkNew<vtkSLIMTorusSource> source;
    source->SetNumberOfPoints(n);
    source->SetSeed(12345);
    source->SetNoise(sigma);
    source->Update();
    return source->GetOutput();
  }
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> gauss(0.0, 1.0);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3], nn[3];
    // Surface |x| = 1 + a h(x / |x|); normal = grad (|x| - a h(x / |x|)).
    const double a = 0.1, k = 5.0;
    double d[3], len;
    do
    {
      d[0] = gauss(rng);
      d[1] = gauss(rng);
      d[2] = gauss(rng);
      len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    } while (len < 1e-12);
    for (double& x : d)
    {
      x /= len;
    }
    const double s[3] = { std::sin(k * d[0]), std::sin(k * d[1]), std::sin(k * d[2]) };
    const double c[3] = { std::cos(k * d[0]), std::cos(k * d[1]), std::cos(k * d[2]) };
    const double gh[3] = { k * c[0] * s[1] * s[2], k * s[0] * c[1] * s[2], k * s[0] * s[1] * c[2] };
    const double radius = 1.0 + a * s[0] * s[1] * s[2];
    const double dg = d[0] * gh[0] + d[1] * gh[1] + d[2] * gh[2];
    double nl = 0;
    for (int j = 0; j < 3; ++j)
    {
      nn[j] = d[j] - a * (gh[j] - dg * d[j]) / radius;
      nl += nn[j] * nn[j];
      p[j] = radius * d[j];
    }
    nl = std::sqrt(nl);
    for (double& x : nn)
    {
      x /= nl;
    }
    const double e = sigma * gauss(rng);
    for (int j = 0; j < 3; ++j)
    {
      p[j] += e * nn[j];
    }
    points->SetPoint(i, p);
    normals->SetTypedTuple(i, nn);
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->GetPointData()->AddArray(normals);
  return cloud;
}

bool SameBits(vtkDataArray* a, vtkDataArray* b)
{
  return a && b && a->GetDataType() == b->GetDataType() &&
    a->GetNumberOfValues() == b->GetNumberOfValues() &&
    std::memcmp(a->GetVoidPointer(0),
      b->GetVoidPointer(0),
      static_cast<size_t>(a->GetNumberOfValues()) * a->GetDataTypeSize()) == 0;
}

bool SameTree(vtkPolyData* a, vtkPolyData* b)
{
  if (!SameBits(a->GetPoints()->GetData(), b->GetPoints()->GetData()))
  {
    return false;
  }
  for (int i = 0; i < a->GetPointData()->GetNumberOfArrays(); ++i)
  {
    const char* name = a->GetPointData()->GetArrayName(i);
    if (!SameBits(a->GetPointData()->GetArray(i), b->GetPointData()->GetArray(name)))
    {
      return false;
    }
  }
  return true;
}
} // namespace

int main(int argc, char* argv[])
{
  vtkIdType n = 1000000;
  double tolerance = 1e-3;
  std::string shape = "bumpy";
  double noise = 1e-4; // relative to the bounding-box diagonal
  std::vector<int> threads = { 1, 2 };
  CLI::App app{ "Speed of vtkSLIMFitter on generated oriented points, 1 and 2 threads side by "
                "side" };
  app.add_option("--points", n, "Points generated")
    ->check(CLI::Range(vtkIdType(100), vtkIdType(1) << 40))
    ->capture_default_str();
  app.add_option("--tolerance", tolerance, "Fit tolerance")->capture_default_str();
  app.add_option("--shape", shape, "Generated shape")
    ->check(CLI::IsMember({ "bumpy", "torus" }))
    ->capture_default_str();
  app.add_option("--noise", noise, "Gaussian noise along the normals, times the diagonal")
    ->capture_default_str();
  app.add_option("--threads", threads, "Thread counts, comma-separated")
    ->delimiter(',')
    ->check(CLI::Range(1, 4096))
    ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (threads.empty())
  {
    std::cerr << "BenchFitter: --threads wants at least one thread count\n";
    return 2;
  }
  const bool torus = shape == "torus";

  const double diagonal = torus ? std::sqrt(2.7 * 2.7 * 2 + 0.7 * 0.7) : 2.2 * std::sqrt(3.0);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  auto cloud = Generate(n, torus, noise * diagonal);
  timer->StopTimer();
  std::cout << "BenchFitter: vtkSLIMFitter on a generated " << (torus ? "torus" : "bumpy sphere")
            << ", " << n << " points with normals, noise " << noise << " x diagonal\n"
            << "CPU: " << slim::bench::CpuModel() << ", SMP backend " << vtkSMPTools::GetBackend()
            << "\n"
            << "generated in " << std::fixed << std::setprecision(2) << timer->GetElapsedTime()
            << " s, peak memory so far " << std::setprecision(0) << PeakMemoryMiB() << " MiB\n\n";

  std::cout << std::left << std::setw(8) << "threads" << std::right << std::setw(10) << "wall s"
            << std::setw(10) << "CPU s" << std::setw(12) << "points/s" << std::setw(9) << "nodes"
            << std::setw(9) << "leaves" << std::setw(7) << "depth" << std::setw(12) << "RMS/diag"
            << std::setw(12) << "max/diag" << std::setw(11) << "peak MiB"
            << "\n";
  vtkSmartPointer<vtkPolyData> first;
  bool identical = true;
  for (int t : threads)
  {
    vtkSMPTools::Initialize(t);
    vtkNew<vtkSLIMFitter> fitter;
    fitter->SetInputData(cloud);
    fitter->SetTolerance(tolerance);
    const std::clock_t c0 = std::clock();
    timer->StartTimer();
    fitter->Update();
    timer->StopTimer();
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const double wall = timer->GetElapsedTime();
    const double diag = fitter->GetBoundingBoxDiagonal();
    std::cout << std::left << std::setw(8) << vtkSMPTools::GetEstimatedNumberOfThreads()
              << std::right << std::fixed << std::setprecision(2) << std::setw(10) << wall
              << std::setw(10) << cpu << std::setprecision(0) << std::setw(12) << n / wall
              << std::setw(9) << fitter->GetNumberOfNodes() << std::setw(9)
              << fitter->GetNumberOfLeaves() << std::setw(7) << fitter->GetDepth()
              << std::scientific << std::setprecision(2) << std::setw(12)
              << fitter->GetBlendedRMSError() / diag << std::setw(12)
              << fitter->GetBlendedMaximumError() / diag << std::fixed << std::setprecision(0)
              << std::setw(11) << PeakMemoryMiB() << "\n";
    if (!first)
    {
      first = fitter->GetOutput();
    }
    else
    {
      identical = identical && SameTree(first, fitter->GetOutput());
    }
  }
  if (threads.size() > 1)
  {
    std::cout << "\ntrees bit-identical across thread counts: " << (identical ? "yes" : "NO")
              << "\n";
  }
  std::cout << "(peak memory is the process's, cumulative: input, fitter and kept trees)\n";
  return identical ? 0 : 1;
}
