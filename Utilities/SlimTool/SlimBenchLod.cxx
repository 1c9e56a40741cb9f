// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim bench lod --thresholds 2,3,4 [--zooms 1,1.5] [--reference 4] [MODEL...]`: speed-up
// and fidelity of the LOD cut against the leaves over PixelThresholds and camera zooms.
#include "SlimBench.h"
#include "SlimBenchCut.h"
#include "SlimCommands.h"
#include "SlimOptions.h"

#include "vtkCamera.h"
#include "vtksys/SystemTools.hxx"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <memory>

namespace slim
{
namespace bench
{
namespace
{
struct LodOptions
{
  std::vector<double> Thresholds; // PixelThresholds of the LOD cut, px
  std::vector<double> Zooms = { 1.0 };
  int Reference = 0; // supersampling of the leaves reference, 0: none
  std::string Csv;
  CutOptions Cut;
};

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
  ConfigureCut(scene.Mapper, Cut::Leaves);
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

int RunLod(const BenchOptions& opt, const LodOptions& lod, const int size[2])
{
  for (double t : lod.Thresholds)
  {
    if (!(t >= 0.1 && t <= 1e4))
    {
      return slim::Fail("--thresholds must lie in [0.1, 10000] pixels");
    }
  }
  for (double z : lod.Zooms)
  {
    if (!(z > 0.0 && z <= 1000.0))
    {
      return slim::Fail("--zooms must lie in (0, 1000]");
    }
  }
  if (lod.Reference != 0 &&
    (lod.Reference < 2 ||
      static_cast<std::int64_t>(lod.Reference) * std::max(size[0], size[1]) > 4096))
  {
    return slim::Fail("--reference must be 0 (none) or 2 or more, with at most 4096 pixels "
                      "across the supersampled image");
  }
  CutOptions first = lod.Cut;
  first.PixelThreshold = lod.Thresholds.front();
  std::string why;
  Machine machine;
  if (!BeginRun(opt,
        "slim bench lod: " + DescribeCut(first) + " and the other thresholds, against the leaves",
        size,
        machine,
        why))
  {
    return slim::Fail(why);
  }

  std::vector<SweepRow> rows;
  const bool loaded = ForEachModel(
    opt,
    true,
    size,
    [&](Model& model, MapperScene& scene)
    {
      for (double zoom : lod.Zooms)
      {
        scene.Renderer->ResetCamera();
        scene.Renderer->GetActiveCamera()->Dolly(zoom);
        scene.Renderer->ResetCameraClippingRange();
        const Snapshot reference =
          lod.Reference ? SupersampledLeaves(scene, lod.Reference) : Snapshot();
        for (double threshold : lod.Thresholds)
        {
          CutOptions cut = lod.Cut;
          cut.PixelThreshold = threshold;
          ConfigureCut(scene.LodMapper, Cut::Lod, cut);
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
          if (lod.Reference)
          {
            row.LeavesVsReference = DifferingFraction(reference, both.LeafShot);
            row.LodVsReference = DifferingFraction(reference, both.LodShot);
          }
          rows.push_back(row);
        }
      }
    },
    why);
  if (!loaded)
  {
    return slim::Fail(why);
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
    std::to_string(lod.Reference) + "x" + std::to_string(lod.Reference) + " reference";
  if (lod.Reference)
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
    if (lod.Reference)
    {
      cells.back().push_back(Fixed(100.0 * r.LeavesVsReference, 2) + "%");
      cells.back().push_back(Fixed(100.0 * r.LodVsReference, 2) + "%");
    }
  }
  PrintTable(std::cout, header, cells);
  if (lod.Reference)
  {
    std::cout << "\nreference: the leaves rendered at " << lod.Reference
              << " times the size each way, box-filtered down; 'vs': covered pixels with a "
                 "channel differing from it by > 16/255\n";
  }
  // Per threshold, the worst case over models and zooms.
  std::cout << "\nper threshold, over every model and zoom (zoom: vtkCamera::Dolly after "
               "ResetCamera; differing: covered pixels with a channel differing by > 16/255):\n";
  for (double threshold : lod.Thresholds)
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
    if (lod.Reference)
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
  if (!lod.Csv.empty())
  {
    vtksys::SystemTools::MakeDirectory(lod.Csv);
    const std::string csvPath = lod.Csv + "/lod_sweep.csv";
    std::ofstream csv(csvPath);
    csv << "model,zoom,pixel_threshold,lod_cut,leaves_drawn,lod_nodes,leaves_fps,lod_fps,"
           "lod_speedup,differing_fraction,reference_supersampling,leaves_vs_reference,"
           "lod_vs_reference\n";
    for (const SweepRow& r : rows)
    {
      csv << r.Name << "," << r.Zoom << "," << r.Threshold << "," << lod.Cut.LodCut << ","
          << r.LeavesDrawn << "," << r.LodDrawn << "," << Fixed(r.LeafFps, 3) << ","
          << Fixed(r.LodFps, 3) << "," << Fixed(r.LodFps / r.LeafFps, 3) << ","
          << Fixed(r.Differing, 5) << "," << lod.Reference << ","
          << (lod.Reference ? Fixed(r.LeavesVsReference, 5) : std::string()) << ","
          << (lod.Reference ? Fixed(r.LodVsReference, 5) : std::string()) << "\n";
    }
    if (!csv)
    {
      return slim::Fail("cannot write '" + csvPath + "'");
    }
    std::cout << "wrote " << csvPath << "\n";
  }
  return 0;
}
} // namespace

Runner AddLodCommand(CLI::App* cmd, const BenchOptions& opt)
{
  auto lod = std::make_shared<LodOptions>();
  cmd
    ->add_option("--thresholds",
      lod->Thresholds,
      "PixelThresholds of the LOD cut (comma-separated): its speed-up and pixels differing "
      "from the leaves at each, per model and zoom")
    ->delimiter(',')
    ->check(slim::Positive())
    ->required();
  cmd
    ->add_option(
      "--zooms", lod->Zooms, "Camera zooms (vtkCamera::Dolly after ResetCamera, comma-separated)")
    ->delimiter(',')
    ->check(slim::Positive())
    ->capture_default_str();
  cmd
    ->add_option("--reference",
      lod->Reference,
      "Also judge the leaves and LOD images against the leaves rendered this many times "
      "larger each way and box-filtered down (antialiased; 0: off)")
    ->check(slim::IntegerRange(0, 16))
    ->capture_default_str();
  cmd->add_option("--csv", lod->Csv, "Write lod_sweep.csv into this folder");
  AddCutOptions(cmd, lod->Cut, false);
  return [&opt, lod](const int size[2]) { return RunLod(opt, *lod, size); };
}
}
}
