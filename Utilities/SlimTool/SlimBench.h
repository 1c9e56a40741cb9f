// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// What the `slim bench` subcommands share (namespace slim::bench):
//
//   SlimBench.cxx            `slim bench` and its subcommands' common options
//   SlimBenchFormat.cxx      machine description, number formatting, Markdown tables (also
//                            used by Utilities/Benchmarks)
//   SlimBenchModels.cxx      the models: built-in names, files, the generated tori
//   SlimBenchTiming.cxx      scenes, frame timing, snapshots, ForEachModel
//   SlimBenchCut.cxx         every cut/LOD setting the bench gives a mapper (SlimBenchCut.h)
//   SlimBenchBillboards.cxx  projected sphere areas, billboard tightness (SlimBenchBillboards.h)
//   SlimBenchTable.cxx       `slim bench table`: Table 1 of Kanai et al. 2006
//   SlimBenchRender.cxx      `slim bench render`: mapper / CPU / polygon fps, billboard tightness
//   SlimBenchLod.cxx         `slim bench lod`: LOD speed-up and fidelity per threshold and zoom
//
// The scene is that of `slim render` (same property, lights, background; camera from
// ResetCamera).
//
// Timing: the wall clock of vtkRenderWindow::Render() followed by glFinish()
// (vtkRenderWindow::WaitForCompletion()), per frame, best and median of N frames after
// warm-up frames; MeasurePasses (GL timer and pipeline-statistics queries) is on only in
// one separate frame that gives the per-pass GPU times and fragment counts.
#ifndef SlimBench_h
#define SlimBench_h

#include "SlimBenchFormat.h"

#include "vtkActor.h"        // for MapperScene
#include "vtkNew.h"          // for MapperScene
#include "vtkRenderWindow.h" // for MapperScene
#include "vtkRenderer.h"     // for MapperScene
#include "vtkSLIMMapper.h"   // for MapperScene
#include "vtkSmartPointer.h" // for Model
#include "vtkType.h"         // for vtkIdType

#include <cmath>      // for NAN
#include <functional> // for Runner
#include <iosfwd>
#include <string>
#include <vector>

class vtkPolyData;

namespace CLI
{
class App;
}

namespace slim
{
namespace bench
{
constexpr double Pi = 3.14159265358979323846;

/// The options of every subcommand: the models, the image, the timing, the models' making.
struct BenchOptions
{
  std::vector<std::string> Models;
  std::string Size = "512x512";
  int Frames = 20;
  int Warmup = 3;
  double MaxSeconds = 10.0;
  int CpuFrames = 1;
  std::string Backend;
  std::string Data;
  double Tolerance = 1e-3;
  bool NoFaceSamples = false; // fit a mesh model's vertices only (vtkSLIMFitter::SampleFaces)
  int GeneratedPoints = 30000;
  // About the paper's lucy (691,978 leaves): 739k leaves, 21 s and 1.3 GB to fit here.
  int DensePoints = 4000000;
  double DenseTolerance = 1e-5;
  double DenseDetail = 0.02;
  std::string SaveTrees; // folder for each model's tree (.vtp), empty: none
  int Sharp = -1;        // fits: vtkSLIMFitter::SharpFeatures 1 on, 0 off, -1 its default
};

/// A subcommand once its options are parsed: runs it at the --size given, returns the exit
/// status.
using Runner = std::function<int(const int size[2])>;

/// Each adds its own options to `cmd` (the common ones are already there) and returns what
/// runs it.
Runner AddTableCommand(CLI::App* cmd, const BenchOptions& opt);
Runner AddRenderCommand(CLI::App* cmd, const BenchOptions& opt);
Runner AddLodCommand(CLI::App* cmd, const BenchOptions& opt);
Runner AddSurfaceCommand(CLI::App* cmd, const BenchOptions& opt);

// ----------------------------------------------------------------------------------
// Models (SlimBenchModels.cxx).

struct Model
{
  std::string Name;
  std::string Source; // what it was made from
  vtkSmartPointer<vtkPolyData> Tree;
  std::string MeshPath;   // polygonal source mesh, empty if none
  std::string FittedFrom; // the file the tree was fitted from, empty if it was read
};

/// The polygons of a mesh file (ply, obj, off, stl), or nullptr.
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path);

/// The models to run: those named, else every built-in one (the dense torus if `withDense`).
std::vector<std::string> ModelNames(const BenchOptions& opt, bool withDense);

/// A built-in model or a file, then its tree written to --save-trees (so that slim render
/// and other tools can look at exactly what was measured); `available` false (no error)
/// when shared data is missing.
bool LoadModel(const BenchOptions& opt,
  const std::string& name,
  Model& model,
  bool& available,
  std::string& why);

// ----------------------------------------------------------------------------------
// Scenes and timing (SlimBenchTiming.cxx).

/// The `slim render` scene around one actor.
void SetUpScene(vtkRenderer* renderer, vtkActor* actor);

struct FrameTimes
{
  std::vector<double> Seconds;
  double Best() const;
  double Median() const;
  double BestFps() const { return 1.0 / this->Best(); }
  double MedianFps() const { return 1.0 / this->Median(); }
};

/// Render() + glFinish per frame: `warmup` untimed frames, then up to `frames` timed ones
/// (at least 3, fewer than `frames` once `maxSeconds` have passed).
FrameTimes TimeFrames(vtkRenderWindow* win, int frames, int warmup, double maxSeconds);

vtkSmartPointer<vtkRenderWindow> MakeWindow(const BenchOptions& opt,
  const int size[2],
  std::string& why);

/// A vtkSLIMMapper of a tree in the `slim render` scene, in a window of its own, and a
/// second mapper of the same tree for the LOD cut (its actor hidden until
/// MeasureLeavesAndLod shows it), so that leaves and LOD frames can alternate. Both draw
/// the leaves until a subcommand gives the second its cut (ConfigureCut).
struct MapperScene
{
  vtkNew<vtkSLIMMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkSLIMMapper> LodMapper;
  vtkNew<vtkActor> LodActor;
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> Window;

  bool Open(const BenchOptions& opt, vtkPolyData* tree, const int size[2], std::string& why);
};

/// CPU reference time for the renderer's camera: best of `frames` runs after one untimed
/// run, which builds the implicit function's search structure over the tree (a one-off
/// cost, as the mapper's upload is in its warm-up frames; 2 s of the first run on the
/// dense torus).
double CpuReferenceSeconds(vtkPolyData* tree,
  vtkRenderer* renderer,
  vtkActor* actor,
  const int size[2],
  int frames);

struct Snapshot
{
  std::vector<unsigned char> Rgb;
  std::vector<unsigned char> Mask;
};

/// One frame of `win`: its colours and `mapper`'s coverage mask.
Snapshot Grab(vtkRenderWindow* win, vtkSLIMMapper* mapper);

/// Fraction of the pixels covered in either image whose colours differ by more than
/// 16/255 in a channel (0 when neither covers any); NaN if the images cannot be compared.
double DifferingFraction(const Snapshot& a, const Snapshot& b);

struct MapperFigures
{
  FrameTimes Times;
  vtkIdType Drawn = 0;
  double PassMs[3] = { NAN, NAN, NAN };
  vtkIdType Fragments[3] = { -1, -1, -1 };
  double CutMs = NAN;
};

/// The leaves (scene.Mapper) and an LOD cut (scene.LodMapper, already set) of one view,
/// timed in alternating frames so that both see the same machine: the VM's speed drifts
/// by some 20% within minutes, which would otherwise bias their ratio. Then the cut's cost
/// and a snapshot of each. The scene's Actor is left visible.
struct LeavesAndLod
{
  MapperFigures Leaves;
  MapperFigures Lod;
  Snapshot LeafShot;
  Snapshot LodShot;
};

LeavesAndLod MeasureLeavesAndLod(const BenchOptions& opt, MapperScene& scene);

struct GLDescription
{
  std::string Renderer = "unknown";
  std::string Version;
  std::string Platform;
};

struct Machine
{
  std::string Cpu;
  unsigned Cores;
  int Threads;
  GLDescription GL;
  std::string LoadAtStart; // load average when the run began
};

void PrintMachine(std::ostream& os, const Machine& m, const std::string& prefix);

/// How the frames are timed, one line.
void PrintTiming(std::ostream& os, const BenchOptions& opt);

/// The machine described (a window opened to probe GL), then the run's heading printed on
/// stdout: "`title`, WxH", the machine, the load average, the timing, a blank line. False
/// with `why` when no window opens.
bool BeginRun(const BenchOptions& opt,
  const std::string& title,
  const int size[2],
  Machine& machine,
  std::string& why);

/// Each model of the run (those whose shared data is missing are skipped with a message),
/// loaded and shown in a scene of its own, handed to `visit`, then said done on stderr.
/// False, with `why`, when a model cannot be loaded or its window cannot be opened, or
/// when no model was there to run.
bool ForEachModel(const BenchOptions& opt,
  bool withDense,
  const int size[2],
  const std::function<void(Model&, MapperScene&)>& visit,
  std::string& why);
}
}

#endif
