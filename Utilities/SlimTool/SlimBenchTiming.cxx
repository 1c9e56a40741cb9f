// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim bench`: scenes, frame timing, snapshots, the run's heading, ForEachModel.
#include "SlimBench.h"
#include "SlimBenchCut.h"
#include "SlimScene.h"

#include "vtkSLIMEGLRenderWindow.h"
#include "vtkSLIMOpenGLProbe.h"
#include "vtkSLIMRayCaster.h"
#include "vtkSLIMRenderWindowFactory.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <thread>

namespace slim
{
namespace bench
{
void SetUpScene(vtkRenderer* renderer, vtkActor* actor)
{
  actor->GetProperty()->SetColor(0.85, 0.75, 0.6);
  actor->GetProperty()->SetSpecular(0.25);
  actor->GetProperty()->SetSpecularPower(25);
  renderer->SetBackground(0.1, 0.1, 0.15);
  renderer->AddActor(actor);
  renderer->ResetCamera();
  renderer->ResetCameraClippingRange();
}

double FrameTimes::Best() const
{
  return this->Seconds.empty() ? NAN
                               : *std::min_element(this->Seconds.begin(), this->Seconds.end());
}

double FrameTimes::Median() const
{
  if (this->Seconds.empty())
  {
    return NAN;
  }
  std::vector<double> s = this->Seconds;
  std::sort(s.begin(), s.end());
  const size_t n = s.size();
  return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

FrameTimes TimeFrames(vtkRenderWindow* win, int frames, int warmup, double maxSeconds)
{
  for (int i = 0; i < warmup; ++i)
  {
    win->Render();
    win->WaitForCompletion();
  }
  FrameTimes times;
  const auto begin = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i)
  {
    const auto start = std::chrono::steady_clock::now();
    win->Render();
    win->WaitForCompletion();
    const auto end = std::chrono::steady_clock::now();
    times.Seconds.push_back(std::chrono::duration<double>(end - start).count());
    if (i >= 2 && std::chrono::duration<double>(end - begin).count() > maxSeconds)
    {
      break;
    }
  }
  return times;
}

vtkSmartPointer<vtkRenderWindow> MakeWindow(const BenchOptions& opt,
  const int size[2],
  std::string& why)
{
  vtkSmartPointer<vtkRenderWindow> win;
  win.TakeReference(vtkSLIMRenderWindowFactory::CreateRenderWindow(opt.Backend, why));
  if (win)
  {
    win->SetSize(size[0], size[1]);
    win->SetMultiSamples(0);
  }
  return win;
}

bool MapperScene::Open(const BenchOptions& opt,
  vtkPolyData* tree,
  const int size[2],
  std::string& why)
{
  this->Mapper->SetInputData(tree);
  ConfigureCut(this->Mapper, Cut::Leaves);
  this->Actor->SetMapper(this->Mapper);
  SetUpScene(this->Renderer, this->Actor);
  this->LodMapper->SetInputData(tree);
  ConfigureCut(this->LodMapper, Cut::Leaves);
  this->LodActor->SetMapper(this->LodMapper);
  this->LodActor->SetProperty(this->Actor->GetProperty());
  this->LodActor->VisibilityOff();
  this->Renderer->AddActor(this->LodActor);
  this->Window = MakeWindow(opt, size, why);
  if (!this->Window)
  {
    return false;
  }
  this->Window->AddRenderer(this->Renderer);
  return true;
}

namespace
{
GLDescription DescribeGL(vtkRenderWindow* win)
{
  GLDescription gl;
  vtkNew<vtkSLIMOpenGLProbe> probe;
  if (probe->Probe(win))
  {
    gl.Renderer = probe->GetRenderer();
    gl.Version = probe->GetVersion();
  }
  if (auto* egl = vtkSLIMEGLRenderWindow::SafeDownCast(win))
  {
    gl.Platform = egl->GetPlatformDescription();
  }
  else
  {
    gl.Platform = win->GetClassName();
  }
  return gl;
}

} // namespace

double CpuReferenceSeconds(vtkPolyData* tree,
  vtkRenderer* renderer,
  vtkActor* actor,
  const int size[2],
  int frames)
{
  vtkSmartPointer<vtkSLIMRayCaster> caster = NewReferenceCaster(tree, renderer, actor, size);
  caster->Update();
  double best = 1e300;
  for (int i = 0; i < std::max(1, frames); ++i)
  {
    caster->Modified();
    const auto start = std::chrono::steady_clock::now();
    caster->Update();
    best = std::min(
      best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

Snapshot Grab(vtkRenderWindow* win, vtkSLIMMapper* mapper)
{
  Snapshot shot;
  win->Render();
  vtkNew<vtkImageData> buffers;
  if (mapper->GetSurfaceBuffers(buffers))
  {
    if (auto* mask = vtkUnsignedCharArray::SafeDownCast(buffers->GetPointData()->GetArray("Mask")))
    {
      shot.Mask.assign(mask->GetPointer(0), mask->GetPointer(0) + mask->GetNumberOfValues());
    }
  }
  vtkSmartPointer<vtkImageData> frame = GrabFrame(win);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(frame->GetPointData()->GetScalars());
  if (rgb)
  {
    shot.Rgb.assign(rgb->GetPointer(0), rgb->GetPointer(0) + rgb->GetNumberOfValues());
  }
  return shot;
}

double DifferingFraction(const Snapshot& a, const Snapshot& b)
{
  const size_t n = a.Mask.size();
  if (n == 0 || b.Mask.size() != n || a.Rgb.size() != 3 * n || b.Rgb.size() != 3 * n)
  {
    return NAN;
  }
  size_t covered = 0, differ = 0;
  for (size_t i = 0; i < n; ++i)
  {
    if (!a.Mask[i] && !b.Mask[i])
    {
      continue;
    }
    ++covered;
    for (int c = 0; c < 3; ++c)
    {
      if (std::abs(int(a.Rgb[3 * i + c]) - int(b.Rgb[3 * i + c])) > 16)
      {
        ++differ;
        break;
      }
    }
  }
  return covered ? double(differ) / double(covered) : 0.0;
}

LeavesAndLod MeasureLeavesAndLod(const BenchOptions& opt, MapperScene& scene)
{
  LeavesAndLod m;
  vtkRenderWindow* win = scene.Window;
  ConfigureCut(scene.Mapper, Cut::Leaves);
  vtkActor* actors[2] = { scene.Actor, scene.LodActor };
  vtkSLIMMapper* mappers[2] = { scene.Mapper, scene.LodMapper };
  MapperFigures* figures[2] = { &m.Leaves, &m.Lod };
  auto show = [&](int k)
  {
    actors[k]->SetVisibility(true);
    actors[1 - k]->SetVisibility(false);
  };
  for (int k = 0; k < 2; ++k)
  {
    show(k);
    mappers[k]->SetMeasurePasses(false);
    TimeFrames(win, 0, opt.Warmup, 0.0);
  }
  const auto begin = std::chrono::steady_clock::now();
  for (int i = 0; i < opt.Frames; ++i)
  {
    for (int k = 0; k < 2; ++k)
    {
      show(k);
      const auto start = std::chrono::steady_clock::now();
      win->Render();
      win->WaitForCompletion();
      const auto end = std::chrono::steady_clock::now();
      figures[k]->Times.Seconds.push_back(std::chrono::duration<double>(end - start).count());
    }
    if (i >= 2 &&
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count() >
        2.0 * opt.MaxSeconds)
    {
      break;
    }
  }
  Snapshot* shots[2] = { &m.LeafShot, &m.LodShot };
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  for (int k = 0; k < 2; ++k)
  {
    show(k);
    // The timed frames kept their cut (the view did not change). The cut's cost when the
    // camera moves: a frame at a view nudged by a thousandth of a degree, then one back
    // at the measured view, whose cut time is reported (the tree's one-off set-up, in a
    // mapper's first cut, is not in it).
    camera->Azimuth(1e-3);
    win->Render();
    camera->Azimuth(-1e-3);
    win->Render();
    figures[k]->Drawn = mappers[k]->GetNumberOfDrawnNodes();
    figures[k]->CutMs = mappers[k]->GetLastCutTime();
    *shots[k] = Grab(win, mappers[k]);
  }
  show(0);
  return m;
}

void PrintMachine(std::ostream& os, const Machine& m, const std::string& prefix)
{
  os << prefix << "machine: " << m.Cpu << ", nproc " << m.Cores << " (CPU reference: " << m.Threads
     << " threads, " << vtkSMPTools::GetBackend() << ")\n"
     << prefix << "GL renderer: " << m.GL.Renderer << " (" << m.GL.Version << "; " << m.GL.Platform
     << ")\n";
}

void PrintTiming(std::ostream& os, const BenchOptions& opt)
{
  os << "timing: wall clock of Render() + glFinish() per frame, best and median of up to "
     << opt.Frames << " frames (stopping after " << opt.MaxSeconds << " s once 3 are done) after "
     << opt.Warmup << " warm-up frame(s) (leaves and LOD: in alternating frames, up to "
     << 2 * opt.MaxSeconds << " s for both); CPU reference: best of " << opt.CpuFrames
     << " run(s) after an untimed one; pass times and fragments: GL queries (MeasurePasses) in one "
        "extra frame\n";
}

namespace
{
bool SetUpMachine(const BenchOptions& opt, const int size[2], Machine& m, std::string& why)
{
  m.Cpu = CpuModel();
  m.Cores = std::thread::hardware_concurrency();
  m.Threads = vtkSMPTools::GetEstimatedNumberOfThreads();
  vtkSmartPointer<vtkRenderWindow> win = MakeWindow(opt, size, why);
  if (!win)
  {
    return false;
  }
  m.GL = DescribeGL(win);
  return true;
}

} // namespace

bool BeginRun(const BenchOptions& opt,
  const std::string& title,
  const int size[2],
  Machine& machine,
  std::string& why)
{
  if (!SetUpMachine(opt, size, machine, why))
  {
    return false;
  }
  machine.LoadAtStart = LoadAverage();
  std::cout << title << ", " << size[0] << "x" << size[1] << "\n";
  PrintMachine(std::cout, machine, "");
  std::cout << "load average (1/5/15 min) at start: " << machine.LoadAtStart << "\n";
  PrintTiming(std::cout, opt);
  std::cout << "\n";
  return true;
}

bool ForEachModel(const BenchOptions& opt,
  bool withDense,
  const int size[2],
  const std::function<void(Model&, MapperScene&)>& visit,
  std::string& why)
{
  int visited = 0;
  for (const std::string& name : ModelNames(opt, withDense))
  {
    Model model;
    bool available = true;
    if (!LoadModel(opt, name, model, available, why))
    {
      if (!available)
      {
        std::cerr << "slim bench: skipping " << name << ": " << why << "\n";
        continue;
      }
      return false;
    }
    MapperScene scene;
    if (!scene.Open(opt, model.Tree, size, why))
    {
      return false;
    }
    visit(model, scene);
    std::cerr << "slim bench: " << model.Name << " done (" << model.Source << ")\n";
    ++visited;
  }
  if (visited == 0)
  {
    why = "no model to run";
    return false;
  }
  return true;
}
}
}
