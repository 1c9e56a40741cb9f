// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim bench`: figures of vtkSLIMMapper against the CPU reference and VTK's polygonal
// mapper.
//
//   slim bench [MODEL...] [--csv DIR]     Table 1 of Kanai et al. 2006 on every model
//   slim bench --render [MODEL...]        mapper / CPU / polygon fps, billboard tightness
//   slim bench --lod-sweep 2,3,4 [--lod-zooms 1,1.5] [--lod-reference 4] [MODEL...]
//                                         LOD speed-up and fidelity per threshold and zoom
//
// MODEL is a built-in name (moai, dino, feline, armadillo, dragon, lucy, pai, bunny, igea:
// from ../shared/data; generated, dense: made here) or a file (SLIM tree, mesh or point cloud,
// fitted first). The scene is that of `slim render` (same property, lights, background; camera from
// ResetCamera).
//
// Timing: the wall clock of vtkRenderWindow::Render() followed by glFinish()
// (vtkRenderWindow::WaitForCompletion()), per frame, best and median of N frames after
// warm-up frames; MeasurePasses (GL timer and pipeline-statistics queries) is on only in
// one separate frame that gives the per-pass GPU times and fragment counts.
#include "SlimCommands.h"
#include "SlimTreeFile.h"

#include "vtkSLIMEGLRenderWindow.h"
#include "vtkSLIMFitter.h"
#include "vtkSLIMMapper.h"
#include "vtkSLIMOpenGLProbe.h"
#include "vtkSLIMRayCaster.h"
#include "vtkSLIMReader.h"
#include "vtkSLIMRenderWindowFactory.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMTreeCut.h"
#include "vtkSLIMWriter.h"

#include "vtkAbstractPolyDataReader.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"
#include "vtksys/SystemTools.hxx"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>
#include <vector>

namespace
{
constexpr double Pi = 3.14159265358979323846;

struct BenchOptions
{
  std::vector<std::string> Models;
  bool Render = false;
  std::string Size = "512x512";
  int Frames = 20;
  int Warmup = 3;
  double MaxSeconds = 10.0;
  int CpuFrames = 1;
  std::string Backend;
  std::string Csv;
  std::string Data;
  double Tolerance = 1e-3;
  int GeneratedPoints = 30000;
  // About the paper's lucy (691,978 leaves): 739k leaves, 21 s and 1.3 GB to fit here.
  int DensePoints = 4000000;
  double DenseTolerance = 1e-5;
  double DenseDetail = 0.02;
  double PixelThreshold = 0.0;      // 0: the mapper's default
  std::string LodCut = "radius";    // radius: CUT_SCREEN_RADIUS, error: CUT_SCREEN_ERROR
  double ErrorPixelThreshold = 0.0; // 0: the mapper's default
  std::string SaveTrees;            // folder for each model's tree (.vtp), empty: none
  std::vector<double> LodSweep;     // --lod-sweep thresholds (px); empty: Table 1
  std::vector<double> LodZooms = { 1.0 };
  int LodReference = 0; // --lod-reference: supersampling of the leaves reference, 0: none
};

// ----------------------------------------------------------------------------------
// Machine, load, formatting.

std::string CpuModel()
{
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
  {
    if (line.rfind("model name", 0) == 0)
    {
      const size_t colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  }
  return "unknown CPU";
}

std::string LoadAverage()
{
  std::ifstream in("/proc/loadavg");
  double a = 0, b = 0, c = 0;
  if (!(in >> a >> b >> c))
  {
    return "n/a";
  }
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << a << " " << b << " " << c;
  return s.str();
}

std::string Fixed(double value, int digits)
{
  if (!std::isfinite(value))
  {
    return "-";
  }
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << value;
  return s.str();
}

std::string Grouped(long long value)
{
  std::string digits = std::to_string(value < 0 ? -value : value);
  std::string out;
  for (size_t i = 0; i < digits.size(); ++i)
  {
    if (i > 0 && (digits.size() - i) % 3 == 0)
    {
      out += ',';
    }
    out += digits[i];
  }
  return value < 0 ? "-" + out : out;
}

/// A Markdown table printed with aligned columns (also valid Markdown).
void PrintTable(std::ostream& os,
  const std::vector<std::string>& header,
  const std::vector<std::vector<std::string>>& rows)
{
  std::vector<size_t> width(header.size(), 3);
  for (size_t c = 0; c < header.size(); ++c)
  {
    width[c] = std::max(width[c], header[c].size());
    for (const auto& row : rows)
    {
      width[c] = std::max(width[c], c < row.size() ? row[c].size() : 0);
    }
  }
  auto line = [&](const std::vector<std::string>& cells, bool left)
  {
    os << "|";
    for (size_t c = 0; c < header.size(); ++c)
    {
      const std::string cell = c < cells.size() ? cells[c] : "";
      os << " " << (left || c == 0 ? std::left : std::right) << std::setw(int(width[c])) << cell
         << " |";
    }
    os << std::right << "\n";
  };
  line(header, true);
  os << "|";
  for (size_t c = 0; c < header.size(); ++c)
  {
    // Markdown alignment: the first column left, the figures right.
    os << (c == 0 ? ":" : "-") << std::string(width[c], '-') << (c == 0 ? "-" : ":") << "|";
  }
  os << "\n";
  for (const auto& row : rows)
  {
    line(row, false);
  }
}

bool ParseSize(const std::string& text, int out[2])
{
  char extra = 0;
  char s = 0;
  return std::sscanf(text.c_str(), "%d%c%d%c", &out[0], &s, &out[1], &extra) == 3 &&
    (s == 'x' || s == 'X') && out[0] > 0 && out[1] > 0;
}

// ----------------------------------------------------------------------------------
// Models.

struct Model
{
  std::string Name;
  std::string Source; // what it was made from
  vtkSmartPointer<vtkPolyData> Tree;
  std::string MeshPath; // polygonal source mesh, empty if none
};

/// ASCII OFF / COFF / NOFF (vertex positions and polygonal faces only).
vtkSmartPointer<vtkPolyData> ReadOFF(const std::string& path)
{
  std::ifstream in(path);
  std::string word;
  auto next = [&](std::string& token)
  {
    while (in >> token)
    {
      if (token[0] == '#')
      {
        std::string rest;
        std::getline(in, rest);
        continue;
      }
      return true;
    }
    return false;
  };
  if (!next(word) || word.find("OFF") == std::string::npos)
  {
    return nullptr;
  }
  std::string t;
  long long nv = 0, nf = 0, ne = 0;
  if (!next(t))
  {
    return nullptr;
  }
  nv = std::atoll(t.c_str());
  if (!(in >> nf >> ne) || nv <= 0)
  {
    return nullptr;
  }
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(nv);
  std::string rest;
  std::getline(in, rest);
  for (long long i = 0; i < nv; ++i)
  {
    std::string lineText;
    do
    {
      if (!std::getline(in, lineText))
      {
        return nullptr;
      }
    } while (lineText.find_first_not_of(" \t\r") == std::string::npos || lineText[0] == '#');
    std::istringstream ls(lineText);
    double x[3];
    if (!(ls >> x[0] >> x[1] >> x[2]))
    {
      return nullptr;
    }
    points->SetPoint(i, x);
  }
  vtkNew<vtkCellArray> polys;
  for (long long f = 0; f < nf; ++f)
  {
    long long n = 0;
    if (!(in >> n) || n < 3)
    {
      return nullptr;
    }
    std::vector<vtkIdType> ids(static_cast<size_t>(n));
    for (auto& id : ids)
    {
      long long v = 0;
      if (!(in >> v) || v < 0 || v >= nv)
      {
        return nullptr;
      }
      id = static_cast<vtkIdType>(v);
    }
    std::getline(in, rest); // face colours
    polys->InsertNextCell(static_cast<vtkIdType>(n), ids.data());
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

/// The polygons of a mesh file (ply, obj, off, stl), or nullptr.
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path)
{
  const std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(path));
  vtkSmartPointer<vtkPolyData> mesh;
  if (ext == ".off")
  {
    mesh = ReadOFF(path);
  }
  else if (ext == ".ply" || ext == ".obj" || ext == ".stl")
  {
    vtkSmartPointer<vtkAbstractPolyDataReader> reader;
    if (ext == ".ply")
    {
      reader = vtkSmartPointer<vtkPLYReader>::New();
    }
    else if (ext == ".obj")
    {
      reader = vtkSmartPointer<vtkOBJReader>::New();
    }
    else
    {
      reader = vtkSmartPointer<vtkSTLReader>::New();
    }
    reader->SetFileName(path.c_str());
    reader->Update();
    mesh = reader->GetOutput();
  }
  if (!mesh || mesh->GetNumberOfPolys() == 0)
  {
    return nullptr;
  }
  return mesh;
}

/// Fits oriented points (default options but the tolerance); prints what it did.
vtkSmartPointer<vtkPolyData> Fit(vtkPolyData* points, double tolerance, const std::string& what)
{
  vtkNew<vtkSLIMFitter> fitter;
  fitter->SetInputData(points);
  fitter->SetTolerance(tolerance);
  fitter->ComputeBlendedErrorOff();
  const auto start = std::chrono::steady_clock::now();
  fitter->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkSmartPointer<vtkPolyData> tree = fitter->GetOutput();
  if (!tree || tree->GetNumberOfPoints() == 0)
  {
    return nullptr;
  }
  std::cerr << "slim bench: fitted " << what << ": " << Grouped(points->GetNumberOfPoints())
            << " points, tolerance " << tolerance << " -> " << Grouped(tree->GetNumberOfPoints())
            << " nodes (" << Grouped(vtkSLIMTree::GetNumberOfLeaves(tree)) << " leaves) in "
            << Fixed(seconds, 1) << " s\n";
  return tree;
}

/// The generated shape: a torus (R = 1, r = 0.4) whose tube radius varies with a few
/// bumps, r(u, v) = 0.4 (1 + 0.12 sin(5u) cos(3v) + detail sin(48u) sin(20v)), sampled on
/// a staggered (u, v) grid of about `n` points with exact outward normals (cross product
/// of the partial derivatives).
vtkSmartPointer<vtkPolyData> GeneratedPoints(int n, double detail)
{
  const double R = 1.0, r0 = 0.4;
  auto radius = [&](double u, double v)
  {
    return r0 *
      (1.0 + 0.12 * std::sin(5 * u) * std::cos(3 * v) +
        detail * std::sin(48 * u) * std::sin(20 * v));
  };
  auto point = [&](double u, double v, double p[3])
  {
    const double r = radius(u, v);
    const double rho = R + r * std::cos(v);
    p[0] = rho * std::cos(u);
    p[1] = rho * std::sin(u);
    p[2] = r * std::sin(v);
  };
  const int nv = std::max(8, static_cast<int>(std::lround(std::sqrt(n * r0 / R))));
  const int nu = std::max(8, n / nv);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkCellArray> verts;
  const double h = 1e-6;
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      // Rows offset by half a step: a staggered grid.
      const double u = 2 * Pi * (i + 0.5 * (j % 2)) / nu, v = 2 * Pi * (j + 0.5) / nv;
      double p[3], pu0[3], pu1[3], pv0[3], pv1[3];
      point(u, v, p);
      point(u - h, v, pu0);
      point(u + h, v, pu1);
      point(u, v - h, pv0);
      point(u, v + h, pv1);
      double du[3], dv[3], nrm[3];
      for (int d = 0; d < 3; ++d)
      {
        du[d] = pu1[d] - pu0[d];
        dv[d] = pv1[d] - pv0[d];
      }
      nrm[0] = du[1] * dv[2] - du[2] * dv[1];
      nrm[1] = du[2] * dv[0] - du[0] * dv[2];
      nrm[2] = du[0] * dv[1] - du[1] * dv[0];
      const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
      // Outward: away from the tube's core circle.
      const double core[3] = { R * std::cos(u), R * std::sin(u), 0.0 };
      const double out = (p[0] - core[0]) * nrm[0] + (p[1] - core[1]) * nrm[1] + p[2] * nrm[2];
      const double sign = out < 0 ? -1.0 : 1.0;
      for (double& c : nrm)
      {
        c *= sign / len;
      }
      const vtkIdType id = points->InsertNextPoint(p);
      normals->InsertNextTuple(nrm);
      verts->InsertNextCell(1, &id);
    }
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->SetVerts(verts);
  cloud->GetPointData()->SetNormals(normals);
  return cloud;
}

/// ../shared/data (or --data, or $SLIM_SHARED_DIR/data).
std::string DataDirectory(const BenchOptions& opt)
{
  if (!opt.Data.empty())
  {
    return opt.Data;
  }
  if (const char* env = std::getenv("SLIM_SHARED_DIR"))
  {
    if (*env)
    {
      return std::string(env) + "/data";
    }
  }
  return "../shared/data";
}

bool LoadTreeOrFit(const std::string& path, double tolerance, Model& model, std::string& why)
{
  slim::LoadedSurface surface;
  if (!slim::LoadTreeOrFit(path, tolerance, surface, why))
  {
    return false;
  }
  model.Tree = surface.Tree;
  const std::string file = vtksys::SystemTools::GetFilenameName(path);
  if (surface.FittedPoints == 0)
  {
    model.Source = file;
    return true;
  }
  std::cerr << "slim bench: fitted " << file << ": " << Grouped(surface.FittedPoints)
            << " points, tolerance " << tolerance << " -> "
            << Grouped(model.Tree->GetNumberOfPoints()) << " nodes ("
            << Grouped(vtkSLIMTree::GetNumberOfLeaves(model.Tree)) << " leaves) in "
            << Fixed(surface.FitSeconds, 1) << " s\n";
  std::ostringstream s;
  s << file << " fitted, tolerance " << tolerance;
  model.Source = s.str();
  return true;
}

const std::vector<std::string>& BuiltinNames()
{
  // The paper's models first, in its Table 1 order, then the other shared scans.
  static const std::vector<std::string> names = { "moai",
    "dino",
    "feline",
    "armadillo",
    "dragon",
    "lucy",
    "pai",
    "bunny",
    "igea",
    "generated",
    "dense" };
  return names;
}

/// A built-in model or a file; `available` false (no error) when shared data is missing.
bool LoadModelTree(const BenchOptions& opt,
  const std::string& name,
  Model& model,
  bool& available,
  std::string& why)
{
  available = true;
  model.Name = name;
  const std::string data = DataDirectory(opt);
  struct Shared
  {
    const char* Name;
    const char* Tree;
    const char* Mesh;
  };
  // Point sets with native normals where the data has them, else the mesh (fitted from
  // its vertices and their area-weighted normals). igea.ply's triangles are strips, which
  // vtkPLYReader does not read, so it has no polygon comparison.
  static const Shared shared[] = { { "moai", "slim/moai_0.02.slim2", "models/moai.off" },
    { "dino", "models/dino.off", "models/dino.off" },
    { "feline", "models/feline.off", "models/feline.off" },
    { "armadillo", "models/armadillo_pts.xyz", "models/armadillo.obj" },
    { "dragon", "models/xyzrgb_dragon.obj", "models/xyzrgb_dragon.obj" },
    { "lucy", "models/lucy.obj", "models/lucy.obj" },
    { "pai", "slim/pai.slim2t", "" },
    { "bunny", "models/bunny_pts.xyz", "models/bunny.ply" },
    { "igea", "models/igea_pts.ply", "" } };
  for (const Shared& s : shared)
  {
    if (name == s.Name)
    {
      const std::string path = data + "/" + s.Tree;
      if (!vtksys::SystemTools::FileExists(path, true))
      {
        available = false;
        why = path + " is not there";
        return false;
      }
      if (!LoadTreeOrFit(path, opt.Tolerance, model, why))
      {
        return false;
      }
      const std::string mesh = data + "/" + s.Mesh;
      if (*s.Mesh && vtksys::SystemTools::FileExists(mesh, true))
      {
        model.MeshPath = mesh;
      }
      return true;
    }
  }
  if (name == "generated" || name == "dense")
  {
    const bool dense = name == "dense";
    const int n = dense ? opt.DensePoints : opt.GeneratedPoints;
    const double tolerance = dense ? opt.DenseTolerance : opt.Tolerance;
    vtkSmartPointer<vtkPolyData> cloud = GeneratedPoints(n, dense ? opt.DenseDetail : 0.0);
    model.Tree = Fit(cloud, tolerance, "bumpy torus");
    if (!model.Tree)
    {
      why = "fitting the generated torus gave no tree";
      return false;
    }
    std::ostringstream s;
    s << "bumpy torus, " << Grouped(cloud->GetNumberOfPoints()) << " points fitted, tolerance "
      << tolerance;
    model.Source = s.str();
    return true;
  }
  if (!vtksys::SystemTools::FileExists(name, true))
  {
    std::string names;
    for (const std::string& n : BuiltinNames())
    {
      names += (names.empty() ? "" : ", ") + n;
    }
    why = "'" + name + "' is neither a model name (" + names + ") nor a file";
    return false;
  }
  model.Name = vtksys::SystemTools::GetFilenameWithoutLastExtension(name);
  if (!LoadTreeOrFit(name, opt.Tolerance, model, why))
  {
    return false;
  }
  if (ReadMesh(name))
  {
    model.MeshPath = name;
  }
  return true;
}

/// LoadModelTree, then the tree written to --save-trees (so that slim render and other
/// tools can look at exactly what was measured).
bool LoadModel(const BenchOptions& opt,
  const std::string& name,
  Model& model,
  bool& available,
  std::string& why)
{
  if (!LoadModelTree(opt, name, model, available, why))
  {
    return false;
  }
  if (!opt.SaveTrees.empty())
  {
    vtksys::SystemTools::MakeDirectory(opt.SaveTrees);
    const std::string path = opt.SaveTrees + "/" + model.Name + ".vtp";
    if (!slim::WriteTree(model.Tree, path, vtkSLIMWriter::FORMAT_VTP, why))
    {
      available = true;
      return false;
    }
    std::cerr << "slim bench: " << model.Name << " tree written to " << path << "\n";
  }
  return true;
}

// ----------------------------------------------------------------------------------
// Scenes and timing.

/// The `slim render` scene around one actor.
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

struct FrameTimes
{
  std::vector<double> Seconds;
  double Best() const
  {
    return this->Seconds.empty() ? NAN
                                 : *std::min_element(this->Seconds.begin(), this->Seconds.end());
  }
  double Median() const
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
  double BestFps() const { return 1.0 / this->Best(); }
  double MedianFps() const { return 1.0 / this->Median(); }
};

/// Render() + glFinish per frame: `warmup` untimed frames, then up to `frames` timed ones
/// (at least 3, fewer than `frames` once `maxSeconds` have passed).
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

/// A vtkSLIMMapper of a tree in the `slim render` scene, in a window of its own, and a
/// second mapper of the same tree for the LOD cut (its actor hidden until
/// MeasureLeavesAndLod shows it), so that leaves and LOD frames can alternate.
struct MapperScene
{
  vtkNew<vtkSLIMMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkSLIMMapper> LodMapper;
  vtkNew<vtkActor> LodActor;
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> Window;

  bool Open(const BenchOptions& opt, vtkPolyData* tree, const int size[2], std::string& why)
  {
    this->Mapper->SetInputData(tree);
    this->Mapper->AdaptPixelThresholdOff();
    this->Actor->SetMapper(this->Mapper);
    SetUpScene(this->Renderer, this->Actor);
    this->LodMapper->SetInputData(tree);
    this->LodMapper->AdaptPixelThresholdOff();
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
};

struct GLDescription
{
  std::string Renderer = "unknown";
  std::string Version;
  std::string Platform;
};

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

/// CPU reference time for the renderer's camera: best of `frames` runs after one untimed
/// run, which builds the implicit function's search structure over the tree (a one-off
/// cost, as the mapper's upload is in its warm-up frames; 2 s of the first run on the
/// dense torus).
double CpuReferenceSeconds(vtkPolyData* tree,
  vtkRenderer* renderer,
  vtkActor* actor,
  const int size[2],
  int frames)
{
  vtkNew<vtkSLIMRayCaster> caster;
  caster->SetInputData(tree);
  caster->SetImageSize(size[0], size[1]);
  caster->SetRenderer(renderer);
  caster->SetCamera(renderer->GetActiveCamera());
  caster->SetProperty(actor->GetProperty());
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

struct Snapshot
{
  std::vector<unsigned char> Rgb;
  std::vector<unsigned char> Mask;
};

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
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
  if (rgb)
  {
    shot.Rgb.assign(rgb->GetPointer(0), rgb->GetPointer(0) + rgb->GetNumberOfValues());
  }
  return shot;
}

/// Fraction of the pixels covered in either image whose colours differ by more than
/// 16/255 in a channel (0 when neither covers any); NaN if the images cannot be compared.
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

// ----------------------------------------------------------------------------------
// Projected sphere areas (billboard tightness).

struct View
{
  double WorldToView[16]; // row-major
  double Projection[16];  // row-major, view -> clip
  double Composite[16];   // row-major, world -> clip
  double Eye[3];
  bool Parallel;
  int Size[2];
};

View GetView(vtkRenderer* renderer, const int size[2])
{
  View view;
  vtkCamera* camera = renderer->GetActiveCamera();
  const double aspect = double(size[0]) / double(size[1]);
  vtkMatrix4x4::DeepCopy(view.WorldToView, camera->GetViewTransformMatrix());
  vtkMatrix4x4::DeepCopy(view.Projection, camera->GetProjectionTransformMatrix(aspect, -1, 1));
  vtkMatrix4x4::DeepCopy(
    view.Composite, camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  camera->GetPosition(view.Eye);
  view.Parallel = camera->GetParallelProjection() != 0;
  view.Size[0] = size[0];
  view.Size[1] = size[1];
  return view;
}

/// The billboard of vtkSLIMBillboardGS.glsl for a sphere (centre c in view coordinates,
/// radius r), in pixels [lo, hi] (x right, y up), clamped to the viewport: the tight box of
/// the projected sphere (perspective), centre +- r (parallel), the whole viewport when the
/// sphere reaches the eye plane. False when the shader emits nothing (outside the view,
/// behind the eye).
bool BillboardRect(const View& v,
  const double c[3],
  double r,
  double lo[2],
  double hi[2],
  bool& whole)
{
  const double* P = v.Projection;
  const double size[2] = { double(v.Size[0]), double(v.Size[1]) };
  whole = false;
  double nlo[2], nhi[2];
  if (v.Parallel)
  {
    for (int a = 0; a < 2; ++a)
    {
      const double Paa = P[a * 5], Pa3 = P[a * 4 + 3];
      const double n0 = Paa * (c[a] - r) + Pa3, n1 = Paa * (c[a] + r) + Pa3;
      nlo[a] = std::min(n0, n1);
      nhi[a] = std::max(n0, n1);
    }
  }
  else
  {
    const double D = -c[2];
    if (D <= -r)
    {
      return false;
    }
    const double den = D * D - r * r;
    if (D <= r || den <= 1e-6 * D * D)
    {
      whole = true;
      nlo[0] = nlo[1] = -1.0;
      nhi[0] = nhi[1] = 1.0;
    }
    else
    {
      // NDC = P_aa u - P_a2 with u = x / -z; the tangent planes give u.
      for (int a = 0; a < 2; ++a)
      {
        const double s = r * std::sqrt(c[a] * c[a] + den);
        const double u0 = (c[a] * D - s) / den, u1 = (c[a] * D + s) / den;
        const double Paa = P[a * 5], Pa2 = P[a * 4 + 2];
        const double n0 = Paa * u0 - Pa2, n1 = Paa * u1 - Pa2;
        nlo[a] = std::min(n0, n1);
        nhi[a] = std::max(n0, n1);
      }
    }
  }
  if (nlo[0] > 1.0 || nlo[1] > 1.0 || nhi[0] < -1.0 || nhi[1] < -1.0)
  {
    return false;
  }
  for (int a = 0; a < 2; ++a)
  {
    lo[a] = (std::max(nlo[a], -1.0) + 1) * 0.5 * size[a];
    hi[a] = (std::min(nhi[a], 1.0) + 1) * 0.5 * size[a];
  }
  return true;
}

/// Area in pixels of the projection of the sphere (centre c in view coordinates, radius
/// r), clipped to the viewport: the exact ellipse area when its bounding box lies inside
/// the viewport, else the clipped area integrated over quarter-pixel columns. A sphere
/// that reaches the eye plane counts as the whole viewport (the billboard does).
double ProjectedArea(const View& v, const double c[3], double r)
{
  const double* P = v.Projection;
  const double w = v.Size[0], h = v.Size[1];
  const double sx = 0.5 * w * P[0], sy = 0.5 * h * P[5]; // pixels per NDC-slope unit
  double lo[2], hi[2];
  bool whole = false;
  if (!BillboardRect(v, c, r, lo, hi, whole))
  {
    return 0.0;
  }
  if (whole)
  {
    return w * h;
  }
  const bool inside = lo[0] > 0 && lo[1] > 0 && hi[0] < w && hi[1] < h;
  const double step = 0.25;
  double area = 0.0;
  if (v.Parallel)
  {
    const double cx = (P[0] * c[0] + P[3] + 1) * 0.5 * w, cy = (P[5] * c[1] + P[7] + 1) * 0.5 * h;
    const double rx = r * sx, ry = r * sy;
    if (inside)
    {
      return Pi * rx * ry;
    }
    for (double x = lo[0] + 0.5 * step; x < hi[0]; x += step)
    {
      const double t = (x - cx) / rx;
      if (std::abs(t) < 1)
      {
        const double half = ry * std::sqrt(1 - t * t);
        area += step * std::max(0.0, std::min(h, cy + half) - std::max(0.0, cy - half));
      }
    }
    return area;
  }
  const double den = c[2] * c[2] - r * r;
  const double K = c[0] * c[0] + c[1] * c[1] + c[2] * c[2] - r * r;
  if (inside)
  {
    // Ellipse on the plane z = -1: pi r^2 sqrt(|o|^2 - r^2) / (o_z^2 - r^2)^(3/2).
    return Pi * r * r * std::sqrt(K) / std::pow(den, 1.5) * sx * sy;
  }
  // Direction d = (u, v, -1) is inside the cone when (d.o)^2 >= |d|^2 (|o|^2 - r^2).
  const double A = c[1] * c[1] - K; // < 0: the sphere is in front of the eye plane
  for (double x = lo[0] + 0.5 * step; x < hi[0]; x += step)
  {
    const double u = ((2 * x / w - 1) + P[2]) / P[0];
    const double e = u * c[0] - c[2];
    const double B = 2 * e * c[1];
    const double C = e * e - K * (u * u + 1);
    const double disc = B * B - 4 * A * C;
    if (disc <= 0 || A >= 0)
    {
      continue;
    }
    const double q = std::sqrt(disc);
    const double v0 = (-B + q) / (2 * A), v1 = (-B - q) / (2 * A);
    const double y0 = ((P[5] * std::min(v0, v1) - P[6]) + 1) * 0.5 * h;
    const double y1 = ((P[5] * std::max(v0, v1) - P[6]) + 1) * 0.5 * h;
    area += step * std::max(0.0, std::min(h, y1) - std::max(0.0, y0));
  }
  return area;
}

/// Pixel centres a rasterizer covers in [lo, hi) on one axis: first index, count.
void CoveredRange(double lo, double hi, long& first, long& count)
{
  first = static_cast<long>(std::ceil(lo - 0.5));
  count = std::max(0L, static_cast<long>(std::ceil(hi - 0.5)) - first);
}

/// What llvmpipe counts as fragment-shader invocations for one billboard drawn as a quad:
/// 16 for every 4x4 block that a triangle of the quad (a strip of two triangles split
/// along the diagonal from (hi.x, lo.y) to (lo.x, hi.y)) covers at least one pixel centre
/// of (Mesa's lp_rast.c adds 16 per shaded 4x4 block).
double LlvmpipeQuadBlockFragments(const double lo[2], const double hi[2])
{
  long i0, ni, j0, nj;
  CoveredRange(lo[0], hi[0], i0, ni);
  CoveredRange(lo[1], hi[1], j0, nj);
  if (ni == 0 || nj == 0)
  {
    return 0.0;
  }
  const long i1 = i0 + ni - 1, j1 = j0 + nj - 1;
  const double wx = hi[0] - lo[0], wy = hi[1] - lo[1];
  auto L = [&](long i, long j) { return (i + 0.5 - lo[0]) / wx + (j + 0.5 - lo[1]) / wy; };
  double blocks = 0.0;
  for (long by = j0 / 4; by <= j1 / 4; ++by)
  {
    const long ya = std::max(j0, 4 * by), yb = std::min(j1, 4 * by + 3);
    for (long bx = i0 / 4; bx <= i1 / 4; ++bx)
    {
      const long xa = std::max(i0, 4 * bx), xb = std::min(i1, 4 * bx + 3);
      blocks += (L(xa, ya) < 1.0 ? 1 : 0) + (L(xb, yb) >= 1.0 ? 1 : 0);
    }
  }
  return 16.0 * blocks;
}

/// The same for a point sprite (one primitive): 16 per 4x4 block holding a covered pixel
/// centre of the square [lo, hi).
double LlvmpipePointBlockFragments(const double lo[2], const double hi[2], int width, int height)
{
  long i0, ni, j0, nj;
  CoveredRange(std::max(lo[0], 0.0), std::min(hi[0], double(width)), i0, ni);
  CoveredRange(std::max(lo[1], 0.0), std::min(hi[1], double(height)), j0, nj);
  if (ni == 0 || nj == 0)
  {
    return 0.0;
  }
  const long bx = (i0 + ni - 1) / 4 - i0 / 4 + 1;
  const long by = (j0 + nj - 1) / 4 - j0 / 4 + 1;
  return 16.0 * double(bx) * double(by);
}

struct Coverage
{
  vtkIdType CutNodes = 0;          // nodes of the cut (what the mapper draws)
  vtkIdType Emitted[2] = { 0, 0 }; // per pass, after the billboard shader's back-facing test
  double Area[2] = { 0.0, 0.0 };   // per pass: projected sphere areas, pixels
  double Rect[2] = { 0.0, 0.0 };   // per pass: pixel centres inside the billboards
  double Blocks[2] = { 0.0, 0.0 }; // per pass: llvmpipe's count for those billboards
};

/// The mapper's cut for this view (same tree cut, same settings), and the summed
/// projected areas of the spheres its billboards must cover: R in pass 1, the blend
/// radius in pass 2. Nodes that the billboard shader skips as wholly back-facing
/// (oriented trees; the same bound as vtkSLIMBillboardGS.glsl) are left out.
Coverage ComputeCoverage(vtkPolyData* tree, vtkSLIMMapper* mapper, const View& view)
{
  Coverage cov;
  if (mapper->GetUsesNodeIds())
  {
    return cov;
  }
  vtkNew<vtkSLIMTreeCut> cut;
  cut->SetTree(tree);
  vtkSLIMTreeCut* settings = mapper->GetTreeCut();
  cut->SetMode(settings->GetMode());
  cut->SetLevel(settings->GetLevel());
  cut->SetErrorThreshold(settings->GetErrorThreshold());
  cut->SetPixelThreshold(settings->GetPixelThreshold());
  cut->SetErrorPixelThreshold(settings->GetErrorPixelThreshold());
  cut->SetFrustumCulling(settings->GetFrustumCulling());
  cut->SetCullRadiusFactor(std::max(1.0, mapper->GetBlendRadiusFactor()));
  cut->SetView(view.Composite, view.Size[1], view.Eye, view.Parallel);
  cut->Update();
  const std::vector<unsigned int>& ids = cut->GetCut();
  cov.CutNodes = static_cast<vtkIdType>(ids.size());

  vtkDataArray* radius = tree->GetPointData()->GetArray(vtkSLIMTree::RadiusArrayName());
  vtkDataArray* coefs = tree->GetPointData()->GetArray(vtkSLIMTree::CoefficientsArrayName());
  const int orientation = mapper->GetOrientation();
  const bool oriented = orientation >= 0 ? orientation == 1 : vtkSLIMTree::IsOriented(tree);
  const double* M = view.WorldToView;
  const double viewDir[3] = { -M[8], -M[9], -M[10] }; // world direction of view -z
  const double factors[2] = { 1.0, mapper->GetBlendRadiusFactor() };
  const double support[2] = { 1.0, mapper->GetBlendRadiusFactor() + mapper->GetProximityFactor() };
  const double pointSize = mapper->GetEffectivePointSpriteSize();
  const double margin = mapper->GetPointSpriteMargin();
  for (unsigned int id : ids)
  {
    double p[3];
    tree->GetPoint(id, p);
    const double R = radius->GetTuple1(id);
    double c[3];
    for (int k = 0; k < 3; ++k)
    {
      c[k] = M[4 * k] * p[0] + M[4 * k + 1] * p[1] + M[4 * k + 2] * p[2] + M[4 * k + 3];
    }
    double a[10];
    coefs->GetTuple(id, a);
    for (int pass = 0; pass < 2; ++pass)
    {
      if (oriented)
      {
        const double g0[3] = { a[6], a[7], a[8] };
        const double q = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2] +
          0.5 * (a[3] * a[3] + a[4] * a[4] + a[5] * a[5]));
        const double Rs = R * support[pass];
        double dir[3];
        double spread = 0.0;
        bool test = true;
        if (view.Parallel)
        {
          std::copy(viewDir, viewDir + 3, dir);
        }
        else
        {
          double d = 0.0;
          for (int k = 0; k < 3; ++k)
          {
            dir[k] = p[k] - view.Eye[k];
            d += dir[k] * dir[k];
          }
          d = std::sqrt(d);
          test = d > Rs;
          for (double& x : dir)
          {
            x /= d;
          }
          spread = 0.5 * Pi * Rs / d;
        }
        const double g0len = std::sqrt(g0[0] * g0[0] + g0[1] * g0[1] + g0[2] * g0[2]);
        if (test &&
          dir[0] * g0[0] + dir[1] * g0[1] + dir[2] * g0[2] - g0len * spread - 2 * q * Rs > 0)
        {
          continue; // faces away: no billboard
        }
      }
      const double r = R * factors[pass];
      double lo[2], hi[2];
      bool whole = false;
      if (!BillboardRect(view, c, r, lo, hi, whole))
      {
        continue;
      }
      ++cov.Emitted[pass];
      cov.Area[pass] += ProjectedArea(view, c, r);
      // As vtkSLIMBillboardBound: a point sprite of the bound's larger side (plus the margin
      // for size rounding), centred on the bound, unless that exceeds the largest sprite.
      const double side = std::max(hi[0] - lo[0], hi[1] - lo[1]) + margin;
      const bool point = side <= pointSize;
      double slo[2], shi[2];
      for (int a = 0; a < 2; ++a)
      {
        const double mid = 0.5 * (lo[a] + hi[a]);
        slo[a] = point ? mid - 0.5 * side : lo[a];
        shi[a] = point ? mid + 0.5 * side : hi[a];
      }
      long i0, ni, j0, nj;
      CoveredRange(std::max(slo[0], 0.0), std::min(shi[0], double(view.Size[0])), i0, ni);
      CoveredRange(std::max(slo[1], 0.0), std::min(shi[1], double(view.Size[1])), j0, nj);
      cov.Rect[pass] += double(ni) * double(nj);
      cov.Blocks[pass] += point ? LlvmpipePointBlockFragments(slo, shi, view.Size[0], view.Size[1])
                                : LlvmpipeQuadBlockFragments(lo, hi);
    }
  }
  return cov;
}

// ----------------------------------------------------------------------------------
// Measurements of one model.

struct MapperFigures
{
  FrameTimes Times;
  vtkIdType Drawn = 0;
  double PassMs[3] = { NAN, NAN, NAN };
  vtkIdType Fragments[3] = { -1, -1, -1 };
  double CutMs = NAN;
  Coverage Cov;
};

MapperFigures MeasureMapper(const BenchOptions& opt,
  vtkRenderWindow* win,
  vtkRenderer* renderer,
  vtkSLIMMapper* mapper,
  vtkPolyData* tree,
  const int size[2],
  bool coverage)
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
    fig.Cov = ComputeCoverage(tree, mapper, GetView(renderer, size));
  }
  return fig;
}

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

LeavesAndLod MeasureLeavesAndLod(const BenchOptions& opt, MapperScene& scene)
{
  LeavesAndLod m;
  vtkRenderWindow* win = scene.Window;
  scene.Mapper->GetTreeCut()->SetModeToLeaves();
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

/// The leaves rendered `factor` times larger each way and box-filtered down to the
/// window's size: an antialiased reference that judges the leaves and LOD images alike
/// (where the leaves' sub-pixel detail aliases, the leaves image is itself far from it).
/// Mask: 1 where any subsample is covered. The window gets its size back.
Snapshot SupersampledLeaves(MapperScene& scene, int factor)
{
  vtkRenderWindow* win = scene.Window;
  const int w = win->GetSize()[0];
  const int h = win->GetSize()[1];
  scene.Actor->VisibilityOn();
  scene.LodActor->VisibilityOff();
  scene.Mapper->GetTreeCut()->SetModeToLeaves();
  win->SetSize(factor * w, factor * h);
  const Snapshot big = Grab(win, scene.Mapper);
  win->SetSize(w, h);
  win->Render();
  Snapshot shot;
  const size_t W = static_cast<size_t>(factor) * w;
  if (big.Mask.size() != W * factor * h || big.Rgb.size() != 3 * big.Mask.size())
  {
    std::cerr << "slim bench: the " << factor << "x" << factor
              << " supersampled reference could not be rendered at " << W << "x" << factor * h
              << "; its columns are n/a\n";
    return shot; // empty: DifferingFraction gives NaN
  }
  shot.Rgb.assign(3 * static_cast<size_t>(w) * h, 0);
  shot.Mask.assign(static_cast<size_t>(w) * h, 0);
  const int samples = factor * factor;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      int sum[3] = { 0, 0, 0 };
      unsigned char covered = 0;
      for (int j = 0; j < factor; ++j)
      {
        for (int i = 0; i < factor; ++i)
        {
          const size_t k =
            (static_cast<size_t>(y) * factor + j) * W + static_cast<size_t>(x) * factor + i;
          covered |= big.Mask[k];
          for (int c = 0; c < 3; ++c)
          {
            sum[c] += big.Rgb[3 * k + c];
          }
        }
      }
      const size_t o = static_cast<size_t>(y) * w + x;
      shot.Mask[o] = covered ? 1 : 0;
      for (int c = 0; c < 3; ++c)
      {
        shot.Rgb[3 * o + c] = static_cast<unsigned char>((sum[c] + samples / 2) / samples);
      }
    }
  }
  return shot;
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

struct Machine
{
  std::string Cpu;
  unsigned Cores;
  int Threads;
  GLDescription GL;
};

void PrintMachine(std::ostream& os, const Machine& m, const std::string& prefix)
{
  os << prefix << "machine: " << m.Cpu << ", nproc " << m.Cores << " (CPU reference: " << m.Threads
     << " threads, " << vtkSMPTools::GetBackend() << ")\n"
     << prefix << "GL renderer: " << m.GL.Renderer << " (" << m.GL.Version << "; " << m.GL.Platform
     << ")\n";
}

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

/// The models to run: those named, else every built-in one that is available.
std::vector<std::string> ModelNames(const BenchOptions& opt, bool withDense)
{
  if (!opt.Models.empty())
  {
    return opt.Models;
  }
  std::vector<std::string> names;
  for (const std::string& n : BuiltinNames())
  {
    if (n != "dense" || withDense)
    {
      names.push_back(n);
    }
  }
  return names;
}

/// Each model of the run (those whose shared data is missing are skipped with a message),
/// loaded and shown in a scene of its own, handed to `visit`. False, with `why`, when a
/// model cannot be loaded or its window cannot be opened.
bool ForEachModel(const BenchOptions& opt,
  bool withDense,
  const int size[2],
  const std::function<void(Model&, MapperScene&)>& visit,
  std::string& why)
{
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
  }
  return true;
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

// ----------------------------------------------------------------------------------
// slim bench --render

int RunRender(const BenchOptions& opt, const int size[2])
{
  std::string why;
  Machine machine;
  if (!SetUpMachine(opt, size, machine, why))
  {
    return slim::Fail(why);
  }
  std::cout << "slim bench --render, " << size[0] << "x" << size[1] << "\n";
  PrintMachine(std::cout, machine, "");
  std::cout << "load average (1/5/15 min) at start: " << LoadAverage() << "\n";
  PrintTiming(std::cout, opt);
  std::cout << "\n";

  std::vector<std::vector<std::string>> rows, tight;
  int ran = 0;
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
      const MapperFigures fig = MeasureMapper(opt, win, renderer, mapper, model.Tree, size, true);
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
        const double area = fig.Cov.Area[p];
        const double frag = fig.Fragments[p] >= 0 ? double(fig.Fragments[p]) : NAN;
        const double ratio = area > 0 ? frag / area : NAN;
        tight.push_back({ model.Name,
          radii[p],
          Grouped(fig.Cov.CutNodes) +
            (fig.Cov.CutNodes == fig.Drawn ? "" : " (mapper: " + Grouped(fig.Drawn) + ")"),
          Grouped(fig.Cov.Emitted[p]),
          fig.Fragments[p] >= 0 ? Grouped(fig.Fragments[p]) : "n/a",
          Grouped(std::llround(area)),
          Fixed(ratio, 3),
          Fixed(area > 0 ? fig.Cov.Rect[p] / area : NAN, 3),
          Fixed(fig.Cov.Blocks[p] > 0 ? frag / fig.Cov.Blocks[p] : NAN, 3) });
        if (std::isfinite(ratio))
        {
          worstRatio = std::isfinite(worstRatio) ? std::max(worstRatio, ratio) : ratio;
        }
        const double geometric = area > 0 ? fig.Cov.Rect[p] / area : NAN;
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
      ++ran;
      std::cerr << "slim bench: " << model.Name << " done (" << model.Source << ")\n";
    },
    why);
  if (!loaded)
  {
    return slim::Fail(why);
  }
  if (ran == 0)
  {
    return slim::Fail("no model to run");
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

// ----------------------------------------------------------------------------------
// slim bench [--csv DIR]: Table 1

/// The LOD cut of the measurements (--lod-cut, --pixel-threshold, --error-pixel-threshold).
void SetLodCut(const BenchOptions& opt, vtkSLIMMapper* mapper, double pixelThreshold)
{
  if (opt.LodCut == "error")
  {
    mapper->GetTreeCut()->SetModeToScreenError();
  }
  else
  {
    mapper->GetTreeCut()->SetModeToScreenRadius();
  }
  mapper->GetTreeCut()->SetPixelThreshold(pixelThreshold);
  if (opt.ErrorPixelThreshold > 0.0)
  {
    mapper->GetTreeCut()->SetErrorPixelThreshold(opt.ErrorPixelThreshold);
  }
}

/// One line that names the LOD cut, e.g. "CUT_SCREEN_RADIUS at PixelThreshold 2 px".
std::string DescribeLodCut(const BenchOptions& opt, double pixelThreshold)
{
  std::ostringstream s;
  if (opt.LodCut == "error")
  {
    const double e = opt.ErrorPixelThreshold > 0.0
      ? opt.ErrorPixelThreshold
      : vtkNew<vtkSLIMTreeCut>()->GetErrorPixelThreshold();
    s << "CUT_SCREEN_ERROR at PixelThreshold " << pixelThreshold << " px, ErrorPixelThreshold " << e
      << " px";
  }
  else
  {
    s << "CUT_SCREEN_RADIUS at PixelThreshold " << pixelThreshold << " px";
  }
  return s.str();
}

struct TableRow
{
  std::string Name;
  std::string Source;
  vtkIdType Nodes = 0;
  vtkIdType Leaves = 0;
  double Cpu = NAN;
  double Leaf = NAN;
  double Lod = NAN;
  vtkIdType LeafDrawn = 0;
  vtkIdType LodDrawn = 0;
  double LodDiff = NAN;
  double LeafCutMs = NAN;
  double LodCutMs = NAN;
};

int RunTable(const BenchOptions& opt, const int size[2])
{
  std::string why;
  Machine machine;
  if (!SetUpMachine(opt, size, machine, why))
  {
    return slim::Fail(why);
  }
  const std::string loadStart = LoadAverage();
  std::cout << "slim bench: Table 1 of Kanai et al. 2006, " << size[0] << "x" << size[1] << "\n";
  PrintMachine(std::cout, machine, "");
  std::cout << "load average (1/5/15 min) at start: " << loadStart << "\n";
  PrintTiming(std::cout, opt);
  std::cout << "\n";

  std::vector<TableRow> table;
  const double pixelThreshold =
    opt.PixelThreshold > 0 ? opt.PixelThreshold : vtkNew<vtkSLIMTreeCut>()->GetPixelThreshold();
  const bool loaded = ForEachModel(
    opt,
    true,
    size,
    [&](Model& model, MapperScene& scene)
    {
      TableRow row;
      row.Name = model.Name;
      row.Source = model.Source;
      row.Nodes = model.Tree->GetNumberOfPoints();
      row.Leaves = vtkSLIMTree::GetNumberOfLeaves(model.Tree);

      vtkActor* actor = scene.Actor;
      vtkRenderer* renderer = scene.Renderer;

      SetLodCut(opt, scene.LodMapper, pixelThreshold);
      const LeavesAndLod both = MeasureLeavesAndLod(opt, scene);
      row.Leaf = both.Leaves.Times.BestFps();
      row.LeafDrawn = both.Leaves.Drawn;
      row.LeafCutMs = both.Leaves.CutMs;
      row.Lod = both.Lod.Times.BestFps();
      row.LodDrawn = both.Lod.Drawn;
      row.LodCutMs = both.Lod.CutMs;
      row.LodDiff = DifferingFraction(both.LeafShot, both.LodShot);

      row.Cpu = 1.0 / CpuReferenceSeconds(model.Tree, renderer, actor, size, opt.CpuFrames);
      renderer->RemoveAllViewProps();
      table.push_back(row);
      std::cerr << "slim bench: " << model.Name << " done (" << model.Source << ")\n";
    },
    why);
  if (!loaded)
  {
    return slim::Fail(why);
  }
  if (table.empty())
  {
    return slim::Fail("no model to run");
  }
  const std::string loadEnd = LoadAverage();

  const std::vector<std::string> header = { "model",
    "total nodes",
    "leaf nodes",
    "CPU fps",
    "mapper fps (leaves)",
    "mapper fps (LOD)",
    "LOD nodes",
    "mapper/CPU",
    "LOD speed-up",
    "LOD pixels differing",
    "cut ms leaves / LOD" };
  std::vector<std::vector<std::string>> rows;
  for (const TableRow& r : table)
  {
    rows.push_back({ r.Name,
      Grouped(r.Nodes),
      Grouped(r.Leaves),
      Fixed(r.Cpu, 3),
      Fixed(r.Leaf, 2),
      Fixed(r.Lod, 2),
      Grouped(r.LodDrawn),
      Fixed(r.Leaf / r.Cpu, 1),
      Fixed(r.Lod / r.Leaf, 2),
      Fixed(100.0 * r.LodDiff, 2) + "%",
      Fixed(r.LeafCutMs, 1) + " / " + Fixed(r.LodCutMs, 1) });
  }
  // The paper's own figures for the moai (paper-summary.md, Table 1).
  const std::vector<std::string> paperMoai = {
    "moai (paper, 512x512: Pentium D 840, GeForce 7900 GTX)",
    "6,948",
    "5,421",
    "2.91",
    "21.53",
    "-",
    "-",
    Fixed(21.53 / 2.91, 1),
    "-",
    "-",
    "-"
  };
  PrintTable(std::cout, header, rows);
  std::cout << "\nCPU: vtkSLIMRayCaster (perspective, " << machine.Threads
            << " threads); the paper's CPU column is Ohtake's orthographic renderer.\n"
            << "LOD: " << DescribeLodCut(opt, pixelThreshold)
            << "; differing: covered pixels with a channel differing by > 16/255 between the "
               "LOD and leaves images; cut ms: the cut's CPU time when the camera moves (the "
               "timed frames of the still camera keep their cut).\n"
            << "paper (moai, 512x512): " << paperMoai[3] << " fps CPU, " << paperMoai[4]
            << " fps GPU (" << paperMoai[7] << "x)\n"
            << "load average at end: " << loadEnd << "\n";
  std::cout << "goals:\n";
  for (const TableRow& r : table)
  {
    if (r.Name == "moai")
    {
      std::cout << "  moai at " << size[0] << "x" << size[1]
                << " >= 21.5 fps: " << (r.Leaf >= 21.5 ? "met" : "NOT met") << " ("
                << Fixed(r.Leaf, 2) << ")\n";
    }
  }
  double lowest = 1e300;
  for (const TableRow& r : table)
  {
    lowest = std::min(lowest, r.Leaf / r.Cpu);
  }
  std::cout << "  mapper >= 5x CPU reference: " << (lowest >= 5 ? "met" : "NOT met") << " (lowest "
            << Fixed(lowest, 1) << "x)\n";

  if (!opt.Csv.empty())
  {
    vtksys::SystemTools::MakeDirectory(opt.Csv);
    const std::string csvPath = opt.Csv + "/table1.csv";
    std::ofstream csv(csvPath);
    csv
      << "model,total_nodes,leaf_nodes,cpu_fps,mapper_fps_leaves,mapper_fps_lod,lod_nodes,"
         "leaves_drawn,mapper_over_cpu,lod_speedup,lod_differing_fraction,cut_ms_leaves,cut_ms_lod,"
         "pixel_threshold,lod_cut,source\n";
    for (const TableRow& r : table)
    {
      csv << r.Name << "," << r.Nodes << "," << r.Leaves << "," << Fixed(r.Cpu, 4) << ","
          << Fixed(r.Leaf, 3) << "," << Fixed(r.Lod, 3) << "," << r.LodDrawn << "," << r.LeafDrawn
          << "," << Fixed(r.Leaf / r.Cpu, 2) << "," << Fixed(r.Lod / r.Leaf, 3) << ","
          << Fixed(r.LodDiff, 5) << "," << Fixed(r.LeafCutMs, 2) << "," << Fixed(r.LodCutMs, 2)
          << "," << pixelThreshold << "," << opt.LodCut << ",\"" << r.Source << "\"\n";
    }
    const std::string mdPath = opt.Csv + "/table1.md";
    std::ofstream md(mdPath);
    md << "# Table 1 (Kanai et al. 2006) reproduced by `slim bench`\n\n"
       << "- image: " << size[0] << "x" << size[1] << ", whole model in view (ResetCamera), "
       << "perspective\n";
    PrintMachine(md, machine, "- ");
    md << "- load average (1/5/15 min): " << loadStart << " at start, " << loadEnd << " at end\n"
       << "- ";
    PrintTiming(md, opt);
    md << "- CPU: vtkSLIMRayCaster (perspective); the paper's CPU column is Ohtake's "
          "orthographic renderer\n"
       << "- LOD: " << DescribeLodCut(opt, pixelThreshold)
       << " (the timed frames of the still camera keep their cut; \"cut ms\": its CPU time "
          "when the camera moves); \"LOD pixels differing\": "
          "covered pixels with a channel differing by more than 16/255 from the leaves image\n\n";
    std::vector<std::vector<std::string>> withPaper = rows;
    withPaper.push_back(paperMoai);
    PrintTable(md, header, withPaper);
    md << "\nSources:\n\n";
    for (const TableRow& r : table)
    {
      md << "- " << r.Name << ": " << r.Source << "\n";
    }
    md << "\nThe last row is the paper's own figure for the moai (Pentium D 840 3.2 GHz CPU, "
          "GeForce 7900 GTX GPU), not a measurement of this build.\n";
    if (!csv || !md)
    {
      return slim::Fail("cannot write under '" + opt.Csv + "'");
    }
    std::cout << "wrote " << csvPath << " and " << mdPath << "\n";
  }
  return 0;
}

// ----------------------------------------------------------------------------------
// LOD sweep: speed-up and fidelity of the LOD cut over thresholds and camera zooms.

struct SweepRow
{
  std::string Name;
  double Zoom = 1.0;
  double Threshold = 0.0;
  vtkIdType LeavesDrawn = 0;
  vtkIdType LodDrawn = 0;
  double LeafFps = NAN;
  double LodFps = NAN;
  double Differing = NAN;
  double LeavesVsReference = NAN; // --lod-reference: pixels differing from it
  double LodVsReference = NAN;
};

int RunLodSweep(const BenchOptions& opt, const int size[2])
{
  for (double t : opt.LodSweep)
  {
    if (!(t >= 0.1 && t <= 1e4))
    {
      return slim::Fail("--lod-sweep thresholds must lie in [0.1, 10000] pixels");
    }
  }
  for (double z : opt.LodZooms)
  {
    if (!(z > 0.0 && z <= 1000.0))
    {
      return slim::Fail("--lod-zooms must lie in (0, 1000]");
    }
  }
  if (opt.LodReference != 0 &&
    (opt.LodReference < 2 ||
      static_cast<std::int64_t>(opt.LodReference) * std::max(size[0], size[1]) > 4096))
  {
    return slim::Fail("--lod-reference must be 0 (none) or 2 or more, with at most 4096 pixels "
                      "across the supersampled image");
  }
  std::string why;
  Machine machine;
  if (!SetUpMachine(opt, size, machine, why))
  {
    return slim::Fail(why);
  }
  std::cout << "slim bench --lod-sweep: " << DescribeLodCut(opt, opt.LodSweep.front())
            << " and the other thresholds, against the leaves, " << size[0] << "x" << size[1]
            << "\n";
  PrintMachine(std::cout, machine, "");
  std::cout << "load average (1/5/15 min) at start: " << LoadAverage() << "\n";
  PrintTiming(std::cout, opt);
  std::cout << "\n";

  std::vector<SweepRow> rows;
  const bool loaded = ForEachModel(
    opt,
    true,
    size,
    [&](Model& model, MapperScene& scene)
    {
      for (double zoom : opt.LodZooms)
      {
        scene.Renderer->ResetCamera();
        scene.Renderer->GetActiveCamera()->Dolly(zoom);
        scene.Renderer->ResetCameraClippingRange();
        const Snapshot reference =
          opt.LodReference ? SupersampledLeaves(scene, opt.LodReference) : Snapshot();
        for (double threshold : opt.LodSweep)
        {
          SetLodCut(opt, scene.LodMapper, threshold);
          const LeavesAndLod both = MeasureLeavesAndLod(opt, scene);
          SweepRow row;
          row.Name = model.Name;
          row.Zoom = zoom;
          row.Threshold = threshold;
          row.LeavesDrawn = both.Leaves.Drawn;
          row.LodDrawn = both.Lod.Drawn;
          row.LeafFps = both.Leaves.Times.BestFps();
          row.LodFps = both.Lod.Times.BestFps();
          row.Differing = DifferingFraction(both.LeafShot, both.LodShot);
          if (opt.LodReference)
          {
            row.LeavesVsReference = DifferingFraction(reference, both.LeafShot);
            row.LodVsReference = DifferingFraction(reference, both.LodShot);
          }
          rows.push_back(row);
        }
      }
      std::cerr << "slim bench: " << model.Name << " done (" << model.Source << ")\n";
    },
    why);
  if (!loaded)
  {
    return slim::Fail(why);
  }
  if (rows.empty())
  {
    return slim::Fail("no model to run");
  }
  std::vector<std::string> header = { "model",
    "zoom",
    "threshold px",
    "leaves drawn",
    "LOD nodes",
    "leaves fps",
    "LOD fps",
    "LOD speed-up",
    "pixels differing" };
  const std::string reference =
    std::to_string(opt.LodReference) + "x" + std::to_string(opt.LodReference) + " reference";
  if (opt.LodReference)
  {
    header.push_back("leaves vs " + reference);
    header.push_back("LOD vs " + reference);
  }
  std::vector<std::vector<std::string>> cells;
  for (const SweepRow& r : rows)
  {
    cells.push_back({ r.Name,
      Fixed(r.Zoom, 2),
      Fixed(r.Threshold, 2),
      Grouped(r.LeavesDrawn),
      Grouped(r.LodDrawn),
      Fixed(r.LeafFps, 2),
      Fixed(r.LodFps, 2),
      Fixed(r.LodFps / r.LeafFps, 2),
      Fixed(100.0 * r.Differing, 2) + "%" });
    if (opt.LodReference)
    {
      cells.back().push_back(Fixed(100.0 * r.LeavesVsReference, 2) + "%");
      cells.back().push_back(Fixed(100.0 * r.LodVsReference, 2) + "%");
    }
  }
  PrintTable(std::cout, header, cells);
  if (opt.LodReference)
  {
    std::cout << "\nreference: the leaves rendered at " << opt.LodReference
              << " times the size each way, box-filtered down; 'vs': covered pixels with a "
                 "channel differing from it by > 16/255\n";
  }
  // Per threshold, the worst case over models and zooms.
  std::cout << "\nper threshold, over every model and zoom (zoom: vtkCamera::Dolly after "
               "ResetCamera; differing: covered pixels with a channel differing by > 16/255):\n";
  for (double threshold : opt.LodSweep)
  {
    double worstDiff = 0.0, lowest = 1e300, highest = 0.0;
    for (const SweepRow& r : rows)
    {
      if (r.Threshold == threshold)
      {
        worstDiff = std::max(worstDiff, std::isnan(r.Differing) ? 1.0 : r.Differing);
        lowest = std::min(lowest, r.LodFps / r.LeafFps);
        highest = std::max(highest, r.LodFps / r.LeafFps);
      }
    }
    std::cout << "  " << Fixed(threshold, 2) << " px: most pixels differing "
              << Fixed(100.0 * worstDiff, 2) << "%, speed-up " << Fixed(lowest, 2) << "x to "
              << Fixed(highest, 2) << "x";
    if (opt.LodReference)
    {
      // How much farther from the reference the LOD image is than the leaves image.
      double worstExcess = -1.0;
      for (const SweepRow& r : rows)
      {
        if (r.Threshold == threshold)
        {
          // NaN (no reference): counted as the worst, as for the leaves comparison.
          const double excess = r.LodVsReference - r.LeavesVsReference;
          worstExcess = std::max(worstExcess, std::isnan(excess) ? 1.0 : excess);
        }
      }
      std::cout << "; LOD farther from the reference than the leaves by at most "
                << Fixed(100.0 * worstExcess, 2) << " points";
    }
    std::cout << "\n";
  }
  std::cout << "load average at end: " << LoadAverage() << "\n";
  if (!opt.Csv.empty())
  {
    vtksys::SystemTools::MakeDirectory(opt.Csv);
    const std::string csvPath = opt.Csv + "/lod_sweep.csv";
    std::ofstream csv(csvPath);
    csv << "model,zoom,pixel_threshold,lod_cut,leaves_drawn,lod_nodes,leaves_fps,lod_fps,"
           "lod_speedup,differing_fraction,reference_supersampling,leaves_vs_reference,"
           "lod_vs_reference\n";
    for (const SweepRow& r : rows)
    {
      csv << r.Name << "," << r.Zoom << "," << r.Threshold << "," << opt.LodCut << ","
          << r.LeavesDrawn << "," << r.LodDrawn << "," << Fixed(r.LeafFps, 3) << ","
          << Fixed(r.LodFps, 3) << "," << Fixed(r.LodFps / r.LeafFps, 3) << ","
          << Fixed(r.Differing, 5) << "," << opt.LodReference << ","
          << (opt.LodReference ? Fixed(r.LeavesVsReference, 5) : std::string()) << ","
          << (opt.LodReference ? Fixed(r.LodVsReference, 5) : std::string()) << "\n";
    }
    if (!csv)
    {
      return slim::Fail("cannot write '" + csvPath + "'");
    }
    std::cout << "wrote " << csvPath << "\n";
  }
  return 0;
}

int Run(const BenchOptions& opt)
{
  int size[2];
  if (!ParseSize(opt.Size, size))
  {
    return slim::Fail("--size wants WxH, e.g. 512x512 (got '" + opt.Size + "')");
  }
  if (opt.Render && !opt.Csv.empty())
  {
    return slim::Fail("--csv writes Table 1 or the LOD sweep; it does not go with --render");
  }
  if (opt.Render && !opt.LodSweep.empty())
  {
    return slim::Fail("--lod-sweep and --render are separate benchmarks; give one");
  }
  if (opt.LodReference != 0 && opt.LodSweep.empty())
  {
    return slim::Fail("--lod-reference applies to --lod-sweep only");
  }
  if (!opt.LodSweep.empty())
  {
    return RunLodSweep(opt, size);
  }
  return opt.Render ? RunRender(opt, size) : RunTable(opt, size);
}
} // namespace

slim::Command slim::AddBenchCommand(CLI::App& app)
{
  auto opt = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench",
    "Benchmark vtkSLIMMapper: Table 1 of Kanai et al. 2006 (default) or, with --render, "
    "mapper / CPU / polygon frame rates and billboard tightness");
  cmd->add_option("MODEL",
    opt->Models,
    "moai, dino, feline, armadillo, dragon, lucy, pai, bunny, igea (from ../shared/data), "
    "generated, dense, or a file (default: every model available)");
  cmd->add_flag("--render",
    opt->Render,
    "Frame rates of the mapper, the CPU reference and vtkPolyDataMapper, and fragments per "
    "pass against the projected sphere areas");
  cmd->add_option("--csv",
    opt->Csv,
    "Write table1.csv and table1.md (with --lod-sweep: lod_sweep.csv) into this folder");
  cmd->add_option("--size", opt->Size, "Image size WxH")->capture_default_str();
  cmd->add_option("--frames", opt->Frames, "Timed frames per measurement")
    ->check(CLI::Range(1, 100000))
    ->capture_default_str();
  cmd->add_option("--warmup", opt->Warmup, "Untimed frames first")
    ->check(CLI::Range(0, 1000))
    ->capture_default_str();
  cmd
    ->add_option(
      "--max-seconds", opt->MaxSeconds, "Stop a measurement after this long (at least 3 frames)")
    ->capture_default_str();
  cmd->add_option("--cpu-frames", opt->CpuFrames, "Runs of the CPU reference (best taken)")
    ->check(CLI::Range(1, 1000))
    ->capture_default_str();
  cmd->add_option("--pixel-threshold",
    opt->PixelThreshold,
    "LOD threshold in pixels (default: the mapper's default)");
  cmd
    ->add_option("--lod-sweep",
      opt->LodSweep,
      "Instead of Table 1: LOD speed-up and pixels differing from the leaves at these "
      "PixelThresholds (comma-separated), per model and zoom")
    ->delimiter(',');
  cmd
    ->add_option("--lod-zooms",
      opt->LodZooms,
      "Camera zooms of --lod-sweep (vtkCamera::Dolly after ResetCamera, comma-separated)")
    ->delimiter(',')
    ->capture_default_str();
  cmd
    ->add_option("--lod-cut",
      opt->LodCut,
      "LOD cut: radius (CUT_SCREEN_RADIUS, the paper's) or error (CUT_SCREEN_ERROR: the "
      "radius cut where the nodes' projected fit error is also small)")
    ->check(CLI::IsMember({ "radius", "error" }))
    ->capture_default_str();
  cmd
    ->add_option("--lod-reference",
      opt->LodReference,
      "--lod-sweep: also judge the leaves and LOD images against the leaves rendered this "
      "many times larger each way and box-filtered down (antialiased; 0: off)")
    ->check(CLI::Range(0, 16))
    ->capture_default_str();
  cmd->add_option("--error-pixel-threshold",
    opt->ErrorPixelThreshold,
    "--lod-cut error: largest projected node error in pixels (default: the mapper's)");
  cmd->add_option("--backend", opt->Backend, "OpenGL backend: egl, x (default: auto)");
  cmd->add_option("--data",
    opt->Data,
    "Folder with slim/ and models/ (default: $SLIM_SHARED_DIR/data, else ../shared/data)");
  cmd->add_option("--tolerance", opt->Tolerance, "Fit tolerance of point and mesh models")
    ->capture_default_str();
  cmd->add_option("--generated-points", opt->GeneratedPoints, "Points of the generated torus")
    ->check(CLI::Range(100, 100000000))
    ->capture_default_str();
  cmd->add_option("--save-trees",
    opt->SaveTrees,
    "Write each model's tree (fitted or read) as NAME.vtp into this folder");
  cmd->add_option("--dense-points", opt->DensePoints, "Points of the dense (LOD) torus")
    ->check(CLI::Range(100, 100000000))
    ->capture_default_str();
  cmd->add_option("--dense-tolerance", opt->DenseTolerance, "Fit tolerance of the dense torus")
    ->capture_default_str();
  cmd
    ->add_option(
      "--dense-detail", opt->DenseDetail, "Relative amplitude of the dense torus' fine bumps")
    ->capture_default_str();
  // A later value of an option replaces an earlier one (run-gpu-bench.sh appends
  // $SLIM_BENCH_ARGS to its own).
  for (CLI::Option* option : cmd->get_options())
  {
    if (option->get_name() != "MODEL" && option->get_expected_min() == 1 &&
      option->get_expected_max() == 1)
    {
      option->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    }
  }
  return [opt]() { return Run(*opt); };
}
