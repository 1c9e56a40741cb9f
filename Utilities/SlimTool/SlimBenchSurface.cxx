// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim bench surface [MODEL...]`: the rendered surface against its source mesh, per blend
// mode, with the frame rates side by side (issue 14): the distance of each covered pixel's
// blended point (vtkSLIMMapper::GetSurfaceBuffers' Position) to the mesh, as quantiles of
// the bounding-box diagonal, and the enclosed background pixels (pinholes).
#include "SlimBench.h"
#include "SlimBenchFormat.h"
#include "SlimCommands.h"
#include "SlimScene.h"

#include "vtkSLIMMapper.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkStaticCellLocator.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

namespace slim
{
namespace bench
{
namespace
{
struct Blend
{
  const char* Name;
  int Mode;
  int Iterations;  // 0: not refined
  double HitsGate; // vtkSLIMMapper::HitsBlendGate
};
const Blend Blends[] = { { "hits", vtkSLIMMapper::BLEND_HITS, 0, 0.0 },
  { "hits gated 0.5", vtkSLIMMapper::BLEND_HITS, 0, 0.5 },
  { "functions", vtkSLIMMapper::BLEND_FUNCTIONS, 0, 0.0 },
  { "refined", vtkSLIMMapper::BLEND_FUNCTIONS, 1, 0.0 },
  { "refined x4", vtkSLIMMapper::BLEND_FUNCTIONS, 4, 0.0 } };

/// Background pixels (mask 0) not 4-connected to the image border.
long long EnclosedBackground(const std::vector<unsigned char>& mask, int w, int h)
{
  std::vector<unsigned char> reached(mask.size(), 0);
  std::vector<int> stack;
  auto push = [&](int x, int y)
  {
    const size_t i = static_cast<size_t>(y) * w + x;
    if (!mask[i] && !reached[i])
    {
      reached[i] = 1;
      stack.push_back(static_cast<int>(i));
    }
  };
  for (int x = 0; x < w; ++x)
  {
    push(x, 0);
    push(x, h - 1);
  }
  for (int y = 0; y < h; ++y)
  {
    push(0, y);
    push(w - 1, y);
  }
  while (!stack.empty())
  {
    const int i = stack.back();
    stack.pop_back();
    const int x = i % w, y = i / w;
    if (x > 0)
      push(x - 1, y);
    if (x + 1 < w)
      push(x + 1, y);
    if (y > 0)
      push(x, y - 1);
    if (y + 1 < h)
      push(x, y + 1);
  }
  long long count = 0;
  for (size_t i = 0; i < mask.size(); ++i)
  {
    count += !mask[i] && !reached[i];
  }
  return count;
}

double Quantile(std::vector<double>& v, double q)
{
  if (v.empty())
  {
    return NAN;
  }
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

int RunSurface(const BenchOptions& opt, const int size[2])
{
  std::string why;
  Machine machine;
  if (!BeginRun(opt, "slim bench surface", size, machine, why))
  {
    return slim::Fail(why);
  }
  std::vector<std::vector<std::string>> rows;
  const bool loaded = ForEachModel(
    opt,
    false,
    size,
    [&](Model& model, MapperScene& scene)
    {
      vtkSmartPointer<vtkPolyData> mesh =
        model.MeshPath.empty() ? nullptr : ReadMesh(model.MeshPath);
      double b[6];
      model.Tree->GetBounds(b);
      const double diag = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
        (b[5] - b[4]) * (b[5] - b[4]));
      // A built-in tree and its mesh may come from different sources (the authors' moai is
      // placed and scaled otherwise than moai.off): no distance unless their boxes agree.
      // A tree fitted from the mesh itself is where the mesh is, though the centres of its
      // coarse data-resolution leaves may lie beyond the mesh's box (casting, counter).
      double mb[6] = { 0, 0, 0, 0, 0, 0 };
      if (mesh && model.FittedFrom != model.MeshPath)
      {
        mesh->GetBounds(mb);
      }
      for (int k = 0; mesh && model.FittedFrom != model.MeshPath && k < 6; ++k)
      {
        if (std::abs(mb[k] - b[k]) > 0.02 * diag)
        {
          std::cerr << "slim bench: " << model.Name << ": "
                    << vtksys::SystemTools::GetFilenameName(model.MeshPath)
                    << " is not where the tree is (bounds differ): no distances\n";
          mesh = nullptr;
        }
      }
      for (const Blend& blend : Blends)
      {
        vtkSLIMMapper* mapper = scene.Mapper;
        mapper->SetBlendMode(blend.Mode);
        mapper->SetFunctionBlendRefinement(blend.Iterations > 0);
        mapper->SetFunctionBlendRefinementIterations(std::max(blend.Iterations, 1));
        mapper->SetHitsBlendGate(blend.HitsGate);
        const FrameTimes times = TimeFrames(scene.Window, opt.Frames, opt.Warmup, opt.MaxSeconds);
        vtkNew<vtkImageData> buffers;
        if (!mapper->GetSurfaceBuffers(buffers))
        {
          std::cerr << "slim bench: " << model.Name << ": no surface buffers\n";
          continue;
        }
        vtkDataArray* mask = buffers->GetPointData()->GetArray("Mask");
        vtkDataArray* pos = buffers->GetPointData()->GetArray("Position");
        std::vector<unsigned char> covered(static_cast<size_t>(mask->GetNumberOfTuples()));
        std::vector<float> points;
        for (vtkIdType i = 0; i < mask->GetNumberOfTuples(); ++i)
        {
          covered[static_cast<size_t>(i)] = mask->GetTuple1(i) > 0 ? 1 : 0;
          if (covered[static_cast<size_t>(i)])
          {
            const double* p = pos->GetTuple3(i);
            points.insert(points.end(), p, p + 3);
          }
        }
        std::string q[4] = { "-", "-", "-", "-" };
        if (mesh && !points.empty())
        {
          std::vector<double> d = DistancesToMesh(mesh, points);
          const double qs[4] = { 0.5, 0.9, 0.99, 1.0 };
          for (int k = 0; k < 4; ++k)
          {
            q[k] = Fixed(100.0 * Quantile(d, qs[k]) / diag, 3);
          }
        }
        rows.push_back({ model.Name,
          blend.Name,
          Fixed(times.BestFps(), 2),
          Fixed(times.MedianFps(), 2),
          Grouped(static_cast<long long>(points.size() / 3)),
          Grouped(EnclosedBackground(covered, size[0], size[1])),
          q[0],
          q[1],
          q[2],
          q[3] });
      }
      mesh = nullptr;
    },
    why);
  if (!loaded)
  {
    return slim::Fail(why);
  }
  std::cout << "## The rendered surface against the source mesh (" << size[0] << "x" << size[1]
            << ", leaves), per blend\n\n";
  PrintTable(std::cout,
    { "model",
      "blend",
      "fps best",
      "median",
      "covered px",
      "enclosed background px",
      "distance % diag q50",
      "q90",
      "q99",
      "max" },
    rows);
  std::cout << "\ndistance: of each covered pixel's blended point (GetSurfaceBuffers Position) "
               "to the source mesh (vtkStaticCellLocator), in % of the tree's bounding-box "
               "diagonal; '-' where the model has no mesh or one placed otherwise than the tree. "
               "Enclosed background: pixels "
               "without surface not connected to the image border. Each model's blends are "
               "timed one after the other on the same scene.\n";
  std::cout << "goal (issue 14): q99 <= 0.2% of the diagonal in the default blend (hits)\n";
  std::cout << "load average at end: " << LoadAverage() << "\n";
  return 0;
}
} // namespace

Runner AddSurfaceCommand(CLI::App*, const BenchOptions& opt)
{
  return [&opt](const int size[2]) { return RunSurface(opt, size); };
}
}
}
