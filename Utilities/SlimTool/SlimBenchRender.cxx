// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim bench render [MODEL...]`: frame rates of vtkSLIMMapper (leaves), of the CPU
// reference and of vtkPolyDataMapper on the source mesh, the GPU time per pass, and the
// billboards' tightness: fragments shaded per pass against the projected sphere areas.
#include "SlimBench.h"
#include "SlimBenchBillboards.h"
#include "SlimCommands.h"

#include "vtkSLIMTree.h"

#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace slim
{
namespace bench
{
namespace
{
MapperFigures MeasureMapper(const BenchOptions& opt,
  vtkRenderWindow* win,
  vtkRenderer* renderer,
  vtkSLIMMapper* mapper,
  vtkPolyData* tree,
  const int size[2],
  Coverage* coverage)
{
  MapperFigures fig;
  mapper->SetMeasurePasses(false);
  fig.Times = TimeFrames(win, opt.Frames, opt.Warmup, opt.MaxSeconds);
  fig.Drawn = mapper->GetNumberOfDrawnNodes();
  fig.CutMs = mapper->GetLastCutTime();
  // One frame with the GL queries on: GPU time and fragment-shader invocations per pass.
  mapper->SetMeasurePasses(true);
  win->Render();
  win->WaitForCompletion();
  for (int p = 0; p < 3; ++p)
  {
    fig.PassMs[p] = mapper->GetPassTime(p);
    fig.Fragments[p] = mapper->GetPassFragments(p);
  }
  mapper->SetMeasurePasses(false);
  if (coverage)
  {
    *coverage = ComputeCoverage(tree, mapper, renderer, size);
  }
  return fig;
}

/// vtkPolyDataMapper on the source mesh (smooth normals), framed by its own ResetCamera.
FrameTimes MeasurePolygons(const BenchOptions& opt,
  const std::string& meshPath,
  const int size[2],
  vtkIdType& triangles,
  std::string& why)
{
  vtkSmartPointer<vtkPolyData> mesh = ReadMesh(meshPath);
  if (!mesh)
  {
    why = "cannot read the mesh " + meshPath;
    return {};
  }
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(mesh);
  normals->SplittingOff();
  normals->ConsistencyOn();
  normals->Update();
  triangles = normals->GetOutput()->GetNumberOfPolys();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  SetUpScene(renderer, actor);
  vtkSmartPointer<vtkRenderWindow> win = MakeWindow(opt, size, why);
  if (!win)
  {
    return {};
  }
  win->AddRenderer(renderer);
  FrameTimes t = TimeFrames(win, opt.Frames, opt.Warmup, opt.MaxSeconds);
  renderer->RemoveAllViewProps();
  return t;
}

int RunRender(const BenchOptions& opt, const int size[2])
{
  std::string why;
  Machine machine;
  if (!BeginRun(opt, "slim bench render", size, machine, why))
  {
    return slim::Fail(why);
  }

  std::vector<std::vector<std::string>> rows, tight;
  double moaiFps = NAN;
  double worstRatio = NAN;
  double worstGeometric = NAN;
  std::vector<double> cpuRatios;
  const bool loaded = ForEachModel(
    opt,
    false,
    size,
    [&](Model& model, MapperScene& scene)
    {
      vtkSLIMMapper* mapper = scene.Mapper;
      vtkActor* actor = scene.Actor;
      vtkRenderer* renderer = scene.Renderer;
      vtkSmartPointer<vtkRenderWindow>& win = scene.Window;
      Coverage cov;
      const MapperFigures fig = MeasureMapper(opt, win, renderer, mapper, model.Tree, size, &cov);
      const double cpu = CpuReferenceSeconds(model.Tree, renderer, actor, size, opt.CpuFrames);
      renderer->RemoveAllViewProps();
      win = nullptr;

      std::string polyFps = "-", mesh = "-";
      if (!model.MeshPath.empty())
      {
        vtkIdType triangles = 0;
        const FrameTimes poly = MeasurePolygons(opt, model.MeshPath, size, triangles, why);
        if (!poly.Seconds.empty())
        {
          polyFps = Fixed(poly.BestFps(), 1) + " / " + Fixed(poly.MedianFps(), 1);
          mesh = vtksys::SystemTools::GetFilenameName(model.MeshPath) + " (" + Grouped(triangles) +
            " polys)";
        }
        else
        {
          std::cerr << "slim bench: " << why << "\n";
        }
      }
      const double ratioCpu = fig.Times.BestFps() * cpu;
      cpuRatios.push_back(ratioCpu);
      rows.push_back({ model.Name,
        Grouped(model.Tree->GetNumberOfPoints()),
        Grouped(fig.Drawn),
        Fixed(fig.Times.BestFps(), 2),
        Fixed(fig.Times.MedianFps(), 2),
        std::to_string(fig.Times.Seconds.size()),
        Fixed(1.0 / cpu, 3),
        Fixed(ratioCpu, 1),
        Fixed(fig.PassMs[0], 1) + " / " + Fixed(fig.PassMs[1], 1) + " / " + Fixed(fig.PassMs[2], 1),
        mesh,
        polyFps });
      const char* radii[2] = { "1 (R)", "2 (1.5 R)" };
      for (int p = 0; p < 2; ++p)
      {
        const double area = cov.Area[p];
        const double frag = fig.Fragments[p] >= 0 ? double(fig.Fragments[p]) : NAN;
        const double ratio = area > 0 ? frag / area : NAN;
        tight.push_back({ model.Name,
          radii[p],
          Grouped(cov.CutNodes) +
            (cov.CutNodes == fig.Drawn ? "" : " (mapper: " + Grouped(fig.Drawn) + ")"),
          Grouped(cov.Emitted[p]),
          fig.Fragments[p] >= 0 ? Grouped(fig.Fragments[p]) : "n/a",
          Grouped(std::llround(area)),
          Fixed(ratio, 3),
          Fixed(area > 0 ? cov.Rect[p] / area : NAN, 3),
          Fixed(cov.Blocks[p] > 0 ? frag / cov.Blocks[p] : NAN, 3) });
        if (std::isfinite(ratio))
        {
          worstRatio = std::isfinite(worstRatio) ? std::max(worstRatio, ratio) : ratio;
        }
        const double geometric = area > 0 ? cov.Rect[p] / area : NAN;
        if (std::isfinite(geometric))
        {
          worstGeometric =
            std::isfinite(worstGeometric) ? std::max(worstGeometric, geometric) : geometric;
        }
      }
      if (model.Name == "moai")
      {
        moaiFps = fig.Times.BestFps();
      }
    },
    why);
  if (!loaded)
  {
    return slim::Fail(why);
  }
  std::cout << "## Frame rates (" << size[0] << "x" << size[1] << ", leaves)\n\n";
  PrintTable(std::cout,
    { "model",
      "nodes",
      "drawn",
      "mapper fps best",
      "median",
      "frames",
      "CPU fps",
      "mapper/CPU",
      "GPU ms pass 1/2/3",
      "source mesh",
      "vtkPolyDataMapper fps best / median" },
    rows);
  std::cout << "\nvtkPolyDataMapper: the source mesh with smooth normals (vtkPolyDataNormals), "
               "same property and lights, framed by its own ResetCamera\n";
  std::cout << "\n## Billboard tightness (fragments shaded / projected sphere areas)\n\n";
  PrintTable(std::cout,
    { "model",
      "pass",
      "cut nodes",
      "billboards",
      "fragments",
      "sphere area px",
      "fragments/area",
      "billboard px/area",
      "fragments/llvmpipe 4x4 model" },
    tight);
  std::cout
    << "\nsphere area: exact ellipse of each drawn node's projected sphere (R in pass 1, 1.5 R "
       "in pass 2), clipped to the viewport, summed; billboards: cut nodes less those the "
       "billboard shaders skip as back-facing (oriented trees); fragments: "
       "GL_FRAGMENT_SHADER_INVOCATIONS; billboard px: pixel centres inside the billboards "
       "(point-sprite squares, or quads for nodes beyond the largest point sprite: what a "
       "per-pixel count would give with no early depth rejection); llvmpipe 4x4 model: 16 "
       "per 4x4 block each billboard primitive (a point, or each triangle of a quad) "
       "touches, which is how Mesa's llvmpipe counts invocations\n";
  std::cout << "\ngoals:\n";
  if (std::isfinite(moaiFps))
  {
    std::cout << "  moai at " << size[0] << "x" << size[1]
              << " >= 21.5 fps: " << (moaiFps >= 21.5 ? "met" : "NOT met") << " ("
              << Fixed(moaiFps, 2) << ")\n";
  }
  const double minRatio = *std::min_element(cpuRatios.begin(), cpuRatios.end());
  std::cout << "  mapper >= 5x CPU reference: " << (minRatio >= 5 ? "met" : "NOT met")
            << " (lowest " << Fixed(minRatio, 1) << "x)\n";
  std::cout << "  billboard tightness (fragments/area) <= 1.3: "
            << (std::isfinite(worstRatio) ? (worstRatio <= 1.3 ? "met" : "NOT met") : "n/a")
            << " (highest " << Fixed(worstRatio, 3) << "; billboard px/area at most "
            << Fixed(worstGeometric, 3) << ")\n";
  std::cout << "load average at end: " << LoadAverage() << "\n";
  return 0;
}
} // namespace

Runner AddRenderCommand(CLI::App*, const BenchOptions& opt)
{
  return [&opt](const int size[2]) { return RunRender(opt, size); };
}
}
}
