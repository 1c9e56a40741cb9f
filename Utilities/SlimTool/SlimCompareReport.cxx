// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim compare`: comparison.csv (one line per model and row) and report.md (the machine,
// the settings, the reference, a table per model, its plots and pictures, and where each
// side wins).
#include "SlimCompare.h"

#include <fstream>
#include <sstream>

namespace slim
{
namespace compare
{
namespace
{
std::string Csv(double value, int digits)
{
  if (!std::isfinite(value))
  {
    return "";
  }
  std::ostringstream s;
  s.precision(digits);
  s << value;
  return s.str();
}

std::string Percent(double fraction, int digits)
{
  return bench::Fixed(100.0 * fraction, digits);
}

std::string KiB(double bytes)
{
  return bench::Grouped(std::llround(bytes / 1024.0));
}
}

bool WriteCsv(const std::vector<ModelReport>& reports, const std::string& path, std::string& why)
{
  std::ofstream out(path);
  out << "model,row,kind,cells_across,triangles,nodes,bytes,prepare_s,first_frame_s,"
         "first_image_s,fps_median,depth_error_median,depth_error_q99,normal_error_median_deg,"
         "normal_error_q99_deg,coverage_mismatch,distance_to_mesh_median,distance_to_mesh_q99\n";
  for (const ModelReport& report : reports)
  {
    for (const Row& r : report.Rows)
    {
      out << report.Name << "," << r.Name << "," << r.Kind << "," << r.Cells << "," << r.Triangles
          << "," << r.Nodes << "," << std::llround(r.Bytes) << "," << Csv(r.PrepareSeconds, 6)
          << "," << Csv(r.FirstFrameSeconds, 6) << "," << Csv(r.FirstImageSeconds(), 6) << ","
          << Csv(r.Fps, 6) << "," << Csv(r.Errors.DepthMedian, 6) << ","
          << Csv(r.Errors.DepthQ99, 6) << "," << Csv(r.Errors.NormalMedian, 6) << ","
          << Csv(r.Errors.NormalQ99, 6) << "," << Csv(r.Errors.CoverageMismatch, 6) << ","
          << Csv(r.DistanceMedian, 6) << "," << Csv(r.DistanceQ99, 6) << "\n";
    }
  }
  out.close();
  if (!out)
  {
    why = path + ": cannot be written";
    return false;
  }
  return true;
}

namespace
{
/// Where each side wins, in plain sentences, from the figures of one model.
void PrintVerdict(std::ostream& md, const ModelReport& report)
{
  const Row* slim = nullptr;
  std::vector<const Row*> meshes;
  for (const Row& r : report.Rows)
  {
    if (r.Kind == "slim")
    {
      slim = &r;
    }
    else if (r.Kind == "marching cubes")
    {
      meshes.push_back(&r);
    }
  }
  if (!slim || meshes.empty())
  {
    return;
  }
  // The geometric error of the plot: the distance to the source mesh when there is one,
  // else the depth error against the reference.
  auto error = [&report](const Row& r)
  { return report.HasMesh ? r.DistanceQ99 : r.Errors.DepthQ99; };
  const char* errorName = report.HasMesh ? "q99 distance to the source mesh" : "q99 depth error";
  int faster = 0;
  const Row* equal = nullptr; // the smallest mesh at least as accurate as the tree
  for (const Row* m : meshes)
  {
    faster += m->Fps > slim->Fps ? 1 : 0;
    if (error(*m) <= error(*slim) && (!equal || m->Bytes < equal->Bytes))
    {
      equal = m;
    }
  }
  md << "- frame rate: " << faster << " of " << meshes.size()
     << " marching-cubes meshes draw faster than the SLIM mapper (" << bench::Fixed(slim->Fps, 1)
     << " fps)";
  md << (faster > 0 ? "; there marching cubes wins.\n" : ".\n");
  md << "- memory at equal " << errorName << ": ";
  if (equal)
  {
    md << "the smallest marching-cubes mesh as accurate as the tree, " << equal->Name << ", takes "
       << bench::Fixed(equal->Bytes / slim->Bytes, 1) << "x the tree's bytes.\n";
  }
  else
  {
    md << "no marching-cubes mesh here is as accurate as the tree (" << errorName << " "
       << Percent(error(*slim), 3) << "% of the diagonal).\n";
  }
  md << "- time to the first image: the tree " << bench::Fixed(slim->FirstImageSeconds(), 3)
     << " s; the meshes " << bench::Fixed(meshes.front()->FirstImageSeconds(), 3) << " s ("
     << meshes.front()->Name << ") to " << bench::Fixed(meshes.back()->FirstImageSeconds(), 3)
     << " s (" << meshes.back()->Name << ").\n";
}
}

bool WriteMarkdown(const std::vector<ModelReport>& reports,
  const CompareOptions& opt,
  const bench::Machine& machine,
  const std::string& path,
  std::string& why)
{
  std::ofstream md(path);
  md << "# slim compare: the SLIM mapper against marching-cubes meshes\n\n";
  bench::PrintMachine(md, machine, "- ");
  md << "- load average (1/5/15 min) at start: " << machine.LoadAtStart << "\n";
  md << "- image " << opt.Size << ", " << opt.Views
     << " views around the bounding sphere (azimuths 30 + k 360/" << opt.Views
     << " degrees, elevation 20 degrees), the `slim render` property and lights\n";
  md << "- frames per second: the median of up to " << opt.Frames << " frames (Render() + "
     << "glFinish(), stopping after " << opt.MaxSeconds << " s once 3 are done) after "
     << opt.Warmup << " warm-up frames, pooled over the views\n";
  md << "- time to the first image: prepare (read the tree file / polygonize the tree in "
        "memory / decimate) + upload and first frame in a new mapper\n";
  md << "- bytes: the arrays of the vtkPolyData in memory (tree: points and node arrays; "
        "mesh: float points, normals, cell offsets and connectivity)\n";
  md << "- depth error: |depth - reference depth| per pixel covered in both, as a fraction "
        "of the bounding-box diagonal, leaving out the pixels at the reference's silhouettes "
        "and depth jumps (a pixel whose four neighbours are not all covered, or where the "
        "depth's second difference exceeds half the sum of its first differences); normal error: "
        "angle between the normals (degrees); "
        "coverage mismatch: pixels covered in one only / covered in either\n";
  md << "- marching cubes: " << PolygonizerDescription() << "\n";
  md << "- decimated: OpenMesh's Decimater with its quadric module (no error bound), to the "
        "tree's bytes, from the source mesh when there is one, else from the finest "
        "marching-cubes mesh\n\n";
  for (const ModelReport& report : reports)
  {
    md << "## " << report.Name << "\n\n";
    md << "- source: " << report.Source << "\n";
    md << "- reference of the per-pixel errors: " << report.Reference << "\n";
    if (report.HasMesh)
    {
      md << "- distance to the source mesh: of the surface points seen in the views' pixels, "
            "as a fraction of the diagonal\n";
    }
    md << "\n";
    std::vector<std::vector<std::string>> rows;
    for (const Row& r : report.Rows)
    {
      rows.push_back({ r.Name,
        r.Cells ? std::to_string(r.Cells) : "-",
        r.Triangles ? bench::Grouped(r.Triangles) : "-",
        r.Nodes ? bench::Grouped(r.Nodes) : "-",
        KiB(r.Bytes),
        bench::Fixed(r.PrepareSeconds, 3),
        bench::Fixed(r.FirstFrameSeconds, 3),
        bench::Fixed(r.FirstImageSeconds(), 3),
        bench::Fixed(r.Fps, 1),
        Percent(r.Errors.DepthMedian, 4) + " / " + Percent(r.Errors.DepthQ99, 4),
        bench::Fixed(r.Errors.NormalMedian, 2) + " / " + bench::Fixed(r.Errors.NormalQ99, 2),
        Percent(r.Errors.CoverageMismatch, 2),
        report.HasMesh ? Percent(r.DistanceMedian, 4) + " / " + Percent(r.DistanceQ99, 4) : "-" });
    }
    bench::PrintTable(md,
      { "row",
        "cells across",
        "triangles",
        "nodes",
        "KiB",
        "prepare s",
        "upload + frame s",
        "first image s",
        "fps",
        "depth error % diag median / q99",
        "normal error deg median / q99",
        "coverage mismatch %",
        "distance to mesh % diag median / q99" },
      rows);
    md << "\n";
    PrintVerdict(md, report);
    md << "\n";
    for (size_t i = 0; i < report.Images.size(); ++i)
    {
      md << "![" << report.ImageCaptions[i] << "](" << report.Images[i] << ")\n\n";
    }
  }
  md.close();
  if (!md)
  {
    why = path + ": cannot be written";
    return false;
  }
  return true;
}
}
}
