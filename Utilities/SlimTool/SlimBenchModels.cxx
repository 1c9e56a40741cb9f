// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim bench`: the models. MODEL is a built-in name (moai, dino, feline, armadillo, dragon,
// lucy, pai, bunny, igea: from ../shared/data; generated, dense: made here) or a file (SLIM
// tree, mesh or point cloud, fitted first).
#include "SlimBench.h"
#include "SlimTreeFile.h"

#include "vtkSLIMFitter.h"
#include "vtkSLIMNormalEstimation.h"
#include "vtkSLIMPointCloudReader.h"
#include "vtkSLIMTorusSource.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMWriter.h"

#include "vtkAbstractPolyDataReader.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

namespace slim
{
namespace bench
{
namespace
{
/// An OFF mesh through vtkSLIMPointCloudReader, its faces kept (and its warnings, which
/// are about fitting, not drawing, kept quiet), or nullptr.
vtkSmartPointer<vtkPolyData> ReadOFF(const std::string& path)
{
  vtkNew<vtkSLIMPointCloudReader> reader;
  vtkNew<vtkCallbackCommand> quiet;
  reader->AddObserver(vtkCommand::WarningEvent, quiet);
  reader->AddObserver(vtkCommand::ErrorEvent, quiet);
  reader->SetFileName(path.c_str());
  reader->KeepFacesOn();
  reader->GetNormalEstimation()->SetNormalSourceToFromMesh();
  reader->Update();
  if (reader->GetErrorCode() != 0)
  {
    return nullptr;
  }
  return reader->GetOutput();
}

} // namespace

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

namespace
{
/// Fits oriented points (default options but the tolerance and, unless -1, SharpFeatures);
/// prints what it did.
vtkSmartPointer<vtkPolyData> Fit(vtkPolyData* points,
  double tolerance,
  int sharp,
  const std::string& what)
{
  vtkNew<vtkSLIMFitter> fitter;
  fitter->SetInputData(points);
  fitter->SetTolerance(tolerance);
  if (sharp >= 0)
  {
    fitter->SetSharpFeatures(sharp != 0);
  }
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
  // The bumpy torus on a staggered grid: R 1, r 0.4, bumps 0.12, fine detail `detail`.
  vtkNew<vtkSLIMTorusSource> torus;
  torus->SetSamplingToGrid();
  torus->SetMinorRadius(0.4);
  torus->SetNumberOfPoints(n);
  torus->SetBumpAmplitude(0.12);
  torus->SetDetailAmplitude(detail);
  torus->Update();
  return torus->GetOutput();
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

bool LoadTreeOrFit(const std::string& path, const BenchOptions& opt, Model& model, std::string& why)
{
  slim::LoadedSurface surface;
  slim::FitChoices fit;
  fit.Sharp = opt.Sharp;
  fit.SampleFaces = !opt.NoFaceSamples;
  if (!slim::LoadTreeOrFit(path, opt.Tolerance, surface, why, fit))
  {
    return false;
  }
  model.Tree = surface.Tree;
  model.FittedFrom = surface.FittedPoints > 0 ? path : std::string();
  const std::string file = vtksys::SystemTools::GetFilenameName(path);
  if (surface.FittedPoints == 0)
  {
    model.Source = file;
    return true;
  }
  std::cerr << "slim bench: fitted " << file << ": " << Grouped(surface.FittedPoints)
            << " points, tolerance " << opt.Tolerance << " -> "
            << Grouped(model.Tree->GetNumberOfPoints()) << " nodes ("
            << Grouped(vtkSLIMTree::GetNumberOfLeaves(model.Tree)) << " leaves) in "
            << Fixed(surface.FitSeconds, 1) << " s\n";
  std::ostringstream s;
  s << file << " fitted, tolerance " << opt.Tolerance;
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
  // its vertices, with their area-weighted normals, and points sampled on its faces unless
  // --no-face-samples: vtkSLIMFitter::SampleFaces). igea.ply's triangles are strips, which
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
      if (!LoadTreeOrFit(path, opt, model, why))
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
    model.Tree = Fit(cloud, tolerance, opt.Sharp, "bumpy torus");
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
  if (!LoadTreeOrFit(name, opt, model, why))
  {
    return false;
  }
  if (ReadMesh(name))
  {
    model.MeshPath = name;
  }
  return true;
}

} // namespace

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
}
}
