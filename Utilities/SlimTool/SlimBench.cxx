// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim bench`: figures of vtkSLIMMapper against the CPU reference and VTK's polygonal
// mapper, one subcommand per benchmark (the files are listed in SlimBench.h).
//
//   slim bench table [MODEL...] [--csv DIR]    Table 1 of Kanai et al. 2006 on every model
//   slim bench render [MODEL...]               mapper / CPU / polygon fps, billboard tightness
//   slim bench lod --thresholds 2,3,4 [--zooms 1,1.5] [--reference 4] [MODEL...]
//                                              LOD speed-up and fidelity per threshold and zoom
//
// MODEL is a built-in name (moai, dino, feline, armadillo, dragon, lucy, pai, bunny, igea:
// from ../shared/data; generated, dense: made here) or a file (SLIM tree, mesh or point cloud,
// fitted first).
#include "SlimBench.h"
#include "SlimCommands.h"
#include "SlimOptions.h"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace
{
using slim::bench::BenchOptions;

/// The options every subcommand has: the models, the image, the timing, the models' making.
void AddCommonOptions(CLI::App* cmd, BenchOptions& opt)
{
  cmd->add_option("MODEL",
    opt.Models,
    "moai, dino, feline, armadillo, dragon, lucy, pai, bunny, igea (from ../shared/data), "
    "generated, dense, or a file (default: every model available)");
  cmd->add_option("--size", opt.Size, "Image size WxH")
    ->check(slim::ImageSize())
    ->capture_default_str();
  cmd->add_option("--frames", opt.Frames, "Timed frames per measurement")
    ->check(slim::IntegerRange(1, 100000))
    ->capture_default_str();
  cmd->add_option("--warmup", opt.Warmup, "Untimed frames first")
    ->check(slim::IntegerRange(0, 1000))
    ->capture_default_str();
  cmd
    ->add_option(
      "--max-seconds", opt.MaxSeconds, "Stop a measurement after this long (at least 3 frames)")
    ->check(slim::Positive())
    ->capture_default_str();
  cmd->add_option("--cpu-frames", opt.CpuFrames, "Runs of the CPU reference (best taken)")
    ->check(slim::IntegerRange(1, 1000))
    ->capture_default_str();
  cmd->add_option("--backend", opt.Backend, "OpenGL backend: egl, x (default: auto)");
  cmd->add_option("--data",
    opt.Data,
    "Folder with slim/ and models/ (default: $SLIM_SHARED_DIR/data, else ../shared/data)");
  cmd->add_option("--tolerance", opt.Tolerance, "Fit tolerance of point and mesh models")
    ->check(slim::Tolerance())
    ->capture_default_str();
  cmd->add_flag_function(
    "--sharp,!--no-sharp",
    [&opt](std::int64_t n) { opt.Sharp = n > 0 ? 1 : 0; },
    "Fit point and mesh models with sharp nodes (edge and corner functions) or without "
    "(default: vtkSLIMFitter's)");
  cmd->add_flag("--no-face-samples",
    opt.NoFaceSamples,
    "Fit mesh models from their vertices only, not points sampled on their faces");
  cmd->add_option("--generated-points", opt.GeneratedPoints, "Points of the generated torus")
    ->check(slim::IntegerRange(100, 100000000))
    ->capture_default_str();
  cmd->add_option("--save-trees",
    opt.SaveTrees,
    "Write each model's tree (fitted or read) as NAME.vtp into this folder");
  cmd->add_option("--dense-points", opt.DensePoints, "Points of the dense (LOD) torus")
    ->check(slim::IntegerRange(100, 100000000))
    ->capture_default_str();
  cmd->add_option("--dense-tolerance", opt.DenseTolerance, "Fit tolerance of the dense torus")
    ->check(slim::Tolerance())
    ->capture_default_str();
  cmd
    ->add_option(
      "--dense-detail", opt.DenseDetail, "Relative amplitude of the dense torus' fine bumps")
    ->check(slim::NonNegative())
    ->capture_default_str();
}

/// A later value of an option replaces an earlier one (run-gpu-bench.sh appends
/// $SLIM_BENCH_ARGS to its own).
void TakeLastValues(CLI::App* cmd)
{
  for (CLI::Option* option : cmd->get_options())
  {
    if (option->get_name() != "MODEL" && option->get_expected_min() == 1 &&
      option->get_expected_max() == 1)
    {
      option->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    }
  }
}
}

slim::Command slim::AddBenchCommand(CLI::App& app)
{
  CLI::App* bench = app.add_subcommand("bench",
    "Benchmark vtkSLIMMapper: Table 1 of Kanai et al. 2006 (table), frame rates and billboard "
    "tightness (render), or the LOD cut's speed-up and fidelity (lod)");
  bench->require_subcommand(1);
  // The spellings before the subcommands are gone; each of them, given, says its new one.
  const std::pair<const char*, const char*> removed[] = { { "--csv", "slim bench table --csv" },
    { "--lod-sweep", "slim bench lod --thresholds" },
    { "--lod-zooms", "slim bench lod --zooms" },
    { "--lod-reference", "slim bench lod --reference" } };
  for (const auto& spelling : removed)
  {
    const std::string name = spelling.first, now = spelling.second;
    bench
      ->add_option_function<std::string>(
        name,
        [name, now](const std::string&)
        { throw CLI::ValidationError(name, "is now `" + now + "`"); },
        "")
      ->group("");
  }
  bench
    ->add_flag_function(
      "--render",
      [](std::int64_t) { throw CLI::ValidationError("--render", "is now `slim bench render`"); },
      "")
    ->group("");
  // One set of common options (only one subcommand is parsed), kept alive by the command.
  auto opt = std::make_shared<BenchOptions>();
  using Adder = bench::Runner (*)(CLI::App*, const BenchOptions&);
  struct Subcommand
  {
    const char* Name;
    const char* Description;
    Adder Add;
  };
  const Subcommand subcommands[] = {
    { "table",
      "Table 1 of Kanai et al. 2006 on every model: the CPU reference and the mapper on the "
      "leaves and on the LOD cut",
      &bench::AddTableCommand },
    { "render",
      "Frame rates of the mapper, the CPU reference and vtkPolyDataMapper, and fragments per "
      "pass against the projected sphere areas",
      &bench::AddRenderCommand },
    { "lod",
      "LOD speed-up and pixels differing from the leaves per PixelThreshold and camera zoom",
      &bench::AddLodCommand },
    { "surface",
      "Distance of the rendered surface to the source mesh (q50/q90/q99/max of the diagonal) "
      "and enclosed background pixels, per blend, with frame rates",
      &bench::AddSurfaceCommand },
  };
  auto runners = std::make_shared<std::vector<std::pair<const CLI::App*, bench::Runner>>>();
  for (const Subcommand& sub : subcommands)
  {
    CLI::App* cmd = bench->add_subcommand(sub.Name, sub.Description);
    AddCommonOptions(cmd, *opt);
    runners->emplace_back(cmd, sub.Add(cmd, *opt));
    TakeLastValues(cmd);
  }
  return [opt, runners]()
  {
    for (const auto& entry : *runners)
    {
      if (entry.first->parsed())
      {
        int size[2];
        if (!bench::ParseSize(opt->Size, size)) // checked by slim::ImageSize() already
        {
          return slim::Fail("--size: must be WxH, got " + opt->Size);
        }
        return entry.second(size);
      }
    }
    return slim::Fail("bench wants a subcommand: table, render or lod");
  };
}
