// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim bench table [MODEL...] [--csv DIR]`: Table 1 of Kanai et al. 2006 on every model:
// the CPU reference, the mapper on the leaves and on the LOD cut (timed in alternating
// frames), the LOD's pixels differing from the leaves and the cut's cost.
#include "SlimBench.h"
#include "SlimBenchCut.h"
#include "SlimCommands.h"

#include "vtkSLIMTree.h"

#include "vtkPolyData.h"
#include "vtksys/SystemTools.hxx"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

namespace slim
{
namespace bench
{
namespace
{
struct TableOptions
{
  std::string Csv;
  CutOptions Cut;
};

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

int RunTable(const BenchOptions& opt, const TableOptions& tableOpt, const int size[2])
{
  std::string why;
  Machine machine;
  if (!BeginRun(opt, "slim bench table: Table 1 of Kanai et al. 2006", size, machine, why))
  {
    return slim::Fail(why);
  }
  const std::string& loadStart = machine.LoadAtStart;

  std::vector<TableRow> table;
  const double pixelThreshold = LodPixelThreshold(tableOpt.Cut);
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

      ConfigureCut(scene.LodMapper, Cut::Lod, tableOpt.Cut);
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
    },
    why);
  if (!loaded)
  {
    return slim::Fail(why);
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
            << "LOD: " << DescribeCut(tableOpt.Cut)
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

  if (!tableOpt.Csv.empty())
  {
    vtksys::SystemTools::MakeDirectory(tableOpt.Csv);
    const std::string csvPath = tableOpt.Csv + "/table1.csv";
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
          << "," << pixelThreshold << "," << tableOpt.Cut.LodCut << ",\"" << r.Source << "\"\n";
    }
    const std::string mdPath = tableOpt.Csv + "/table1.md";
    std::ofstream md(mdPath);
    md << "# Table 1 (Kanai et al. 2006) reproduced by `slim bench table`\n\n"
       << "- image: " << size[0] << "x" << size[1] << ", whole model in view (ResetCamera), "
       << "perspective\n";
    PrintMachine(md, machine, "- ");
    md << "- load average (1/5/15 min): " << loadStart << " at start, " << loadEnd << " at end\n"
       << "- ";
    PrintTiming(md, opt);
    md << "- CPU: vtkSLIMRayCaster (perspective); the paper's CPU column is Ohtake's "
          "orthographic renderer\n"
       << "- LOD: " << DescribeCut(tableOpt.Cut)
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
      return slim::Fail("cannot write under '" + tableOpt.Csv + "'");
    }
    std::cout << "wrote " << csvPath << " and " << mdPath << "\n";
  }
  return 0;
}
} // namespace

Runner AddTableCommand(CLI::App* cmd, const BenchOptions& opt)
{
  auto tableOpt = std::make_shared<TableOptions>();
  cmd->add_option("--csv", tableOpt->Csv, "Write table1.csv and table1.md into this folder");
  AddCutOptions(cmd, tableOpt->Cut, true);
  return [&opt, tableOpt](const int size[2]) { return RunTable(opt, *tableOpt, size); };
}
}
}
