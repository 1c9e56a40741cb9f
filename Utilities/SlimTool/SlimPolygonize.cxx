// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim polygonize TREE -o MESH`: the watertight triangle mesh of a SLIM surface
// (vtkSLIMPolygonizer), written as .vtp, .ply, .stl or .obj. Summary on stdout.
#include "SlimCommands.h"
#include "SlimMessages.h"
#include "SlimOptions.h"
#include "SlimTreeFile.h"

#include "vtkNew.h"
#include "vtkOBJWriter.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkSLIMPolygonizer.h"
#include "vtkSLIMReader.h"
#include "vtkSMPTools.h"
#include "vtkSTLWriter.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <CLI/CLI.hpp>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace
{
struct PolygonizeOptions
{
  std::string Input;
  std::string Output;
  double Cells = 256.0;
  double VoxelSize = 0.0;
  double RelativeVoxelSize = 0.0;
  double MaximumMemory = 4096.0;
  bool NoGate = false;
};

/// The mesh file's extension, lower case, when it is one the command writes; "" else.
std::string MeshExtension(const std::string& path)
{
  const std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(path));
  return (ext == ".vtp" || ext == ".ply" || ext == ".stl" || ext == ".obj") ? ext : "";
}

/// Writes `mesh` with `writer` (file name set); false with the reason in `why`.
template<typename Writer>
bool Write(Writer* writer, vtkPolyData* mesh, const std::string& path, std::string& why)
{
  vtkNew<slim::MessageCatcher> messages;
  messages->Watch(writer);
  writer->SetFileName(path.c_str());
  writer->SetInputData(mesh);
  const bool ok = writer->Write() != 0 && messages->Error.empty();
  why =
    ok ? "" : slim::AboutFile(path, messages->Error.empty() ? "the write failed" : messages->Error);
  return ok;
}

bool WriteMesh(vtkPolyData* mesh, const std::string& path, std::string& why)
{
  const std::string ext = MeshExtension(path);
  if (ext == ".vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetDataModeToAppended();
    w->SetCompressorTypeToZLib();
    return Write(w.Get(), mesh, path, why);
  }
  if (ext == ".ply")
  {
    vtkNew<vtkPLYWriter> w;
    w->SetFileTypeToBinary();
    return Write(w.Get(), mesh, path, why);
  }
  if (ext == ".stl")
  {
    vtkNew<vtkSTLWriter> w;
    w->SetFileTypeToBinary();
    return Write(w.Get(), mesh, path, why);
  }
  vtkNew<vtkOBJWriter> w;
  return Write(w.Get(), mesh, path, why);
}

int Polygonize(const PolygonizeOptions& opt, const CLI::App& cmd)
{
  std::string why;
  if (!slim::CheckOutputPath("-o", opt.Output, why))
  {
    return slim::Fail(why);
  }
  if (MeshExtension(opt.Output).empty())
  {
    return slim::Fail("-o " + opt.Output + ": unknown mesh format (use .vtp, .ply, .stl or .obj)");
  }
  vtkNew<vtkSLIMReader> reader;
  if (!slim::ReadTree(reader, opt.Input, why))
  {
    return slim::Fail(why);
  }
  vtkNew<vtkSLIMPolygonizer> polygonizer;
  polygonizer->SetInputData(reader->GetOutput());
  if (cmd.count("--voxel-size") > 0)
  {
    polygonizer->SetVoxelSize(opt.VoxelSize);
  }
  else if (cmd.count("--relative-voxel-size") > 0)
  {
    polygonizer->SetRelativeVoxelSize(opt.RelativeVoxelSize);
  }
  else
  {
    polygonizer->SetNumberOfCellsAcrossDiagonal(opt.Cells);
  }
  polygonizer->SetProximityGate(!opt.NoGate);
  polygonizer->SetMaximumMemory(opt.MaximumMemory);
  vtkNew<slim::MessageCatcher> messages;
  messages->Watch(polygonizer);
  const auto start = std::chrono::steady_clock::now();
  polygonizer->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkPolyData* mesh = polygonizer->GetOutput();
  if (!messages->Error.empty())
  {
    return slim::Fail(slim::AboutFile(opt.Input, messages->Error));
  }
  if (mesh->GetNumberOfPolys() == 0)
  {
    return slim::Fail(slim::AboutFile(opt.Input, "the surface has no triangle at this resolution"));
  }
  if (!WriteMesh(mesh, opt.Output, why))
  {
    return slim::Fail(why);
  }
  const vtkIdType* cells = polygonizer->GetLastGridCells();
  std::ostringstream s;
  s << std::setprecision(4);
  s << "input:      " << opt.Input << " (" << reader->GetNumberOfNodes() << " nodes, "
    << reader->GetNumberOfLeaves() << " leaves)\n";
  s << "voxel size: " << polygonizer->GetLastVoxelSize() << " (grid " << cells[0] << " x "
    << cells[1] << " x " << cells[2] << " cells, " << polygonizer->GetLastNumberOfBlocks()
    << " blocks of 8^3 sampled)\n";
  s << "triangles:  " << mesh->GetNumberOfPolys() << " (" << mesh->GetNumberOfPoints()
    << " vertices; " << polygonizer->GetLastNumberOfGatedTriangles() << " gated)\n";
  s << "seconds:    " << seconds << " (" << vtkSMPTools::GetBackend() << ", "
    << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads)\n";
  s << "written:    " << opt.Output << "\n";
  std::cout << s.str();
  return 0;
}
} // namespace

slim::Command slim::AddPolygonizeCommand(CLI::App& app)
{
  auto opt = std::make_shared<PolygonizeOptions>();
  CLI::App* cmd = app.add_subcommand("polygonize",
    "Triangle mesh of a SLIM surface (watertight sparse marching cubes, vtkSLIMPolygonizer)");
  cmd->add_option("TREE", opt->Input, "SLIM tree (.slim2t, .slim2, .vtp)")->required();
  cmd->add_option("-o,--output", opt->Output, "Mesh file to write (.vtp, .ply, .stl, .obj)")
    ->required();
  CLI::Option* cells = cmd
                         ->add_option("--cells",
                           opt->Cells,
                           "Grid cells across the diagonal of the leaves' supports (default 256)")
                         ->check(slim::NumberIn(1.0, 1e7));
  CLI::Option* voxel =
    cmd->add_option("--voxel-size", opt->VoxelSize, "Voxel size, in the tree's units")
      ->check(slim::Positive());
  CLI::Option* relative =
    cmd->add_option("--relative-voxel-size", opt->RelativeVoxelSize, "Voxel size over the diagonal")
      ->check(slim::NumberIn(0.0, 1.0, true));
  cells->excludes(voxel)->excludes(relative);
  voxel->excludes(relative);
  cmd
    ->add_option("--max-memory", opt->MaximumMemory, "Memory limit in MiB; larger runs are refused")
    ->check(slim::NumberIn(1.0, 1e9))
    ->capture_default_str();
  cmd->add_flag("--no-gate", opt->NoGate, "Keep triangles the mapper's proximity gate would drop");
  return [opt, cmd]() { return Polygonize(*opt, *cmd); };
}
