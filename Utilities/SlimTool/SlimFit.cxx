// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim fit INPUT -o OUT [--tolerance E] [--max-depth D] [--min-points N] [--face-min-points N]
// [--support-factor A] [--degree adaptive|linear|quadratic] [--threads T] [--sharp|--no-sharp]
// [--no-face-samples] [--face-spacing S]`: fits a SLIM tree to oriented points
// (vtkSLIMFitter); a mesh's faces are sampled too, not only its vertices. Sharp nodes are on
// by default (vtkSLIMFitter::SharpFeatures); an output in the authors' formats, which cannot
// hold them, fits without them (said in one line), or is refused up front with --sharp. INPUT is
// anything vtkSLIMPointCloudReader reads (.ply .obj .off .stl .xyz .npts .pwn) or a .vtp with a
// `Normals` point array; OUT is a tree file (.vtp, .slim2t, .slim2). Progress on stderr, summary on
// stdout.
#include "SlimCommands.h"
#include "SlimMessages.h"
#include "SlimOptions.h"
#include "SlimTreeFile.h"

#include "vtkSLIMFitter.h"
#include "vtkSLIMNormalEstimation.h"
#include "vtkSLIMPointCloudReader.h"
#include "vtkSLIMReader.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMWriter.h"

#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtksys/SystemTools.hxx"

#include <CLI/CLI.hpp>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

namespace
{
struct FitOptions
{
  std::string Input;
  std::string Output;
  double Tolerance = 1e-3;
  int MaximumDepth = 12;
  int MinimumPoints = 15;
  int FaceSampledMinimumPoints = 8;
  double SupportFactor = 0.75;
  std::string Degree = "adaptive";
  int Threads = 0;
  bool Quiet = false;
  int Sharp = -1; // --sharp 1, --no-sharp 0, neither -1 (the fitter's default: on)
  double SharpAngle = 25.0;
  bool NoFaceSamples = false;
  double FaceSpacing = 0.0;
};

/// A progress bar on stderr, redrawn when the percentage changes.
class ProgressBar : public vtkCommand
{
public:
  static ProgressBar* New() { return new ProgressBar; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    const int percent = static_cast<int>(100.0 * *static_cast<double*>(callData));
    if (percent == this->Last)
    {
      return;
    }
    this->Last = percent;
    const int filled = percent * 30 / 100;
    std::cerr << "\rfitting [" << std::string(filled, '#') << std::string(30 - filled, ' ') << "] "
              << std::setw(3) << percent << "%" << std::flush;
  }
  void Finish()
  {
    if (this->Last >= 0)
    {
      std::cerr << std::endl;
    }
  }

private:
  int Last = -1;
};

/// Where the read's normals came from (vtkSLIMNormalEstimation's UsedNormalSource), in the
/// summary's words: File, MeshVertexNormals or Estimate.
const char* NormalsFrom(int usedSource)
{
  switch (usedSource)
  {
    case vtkSLIMNormalEstimation::NORMALS_FROM_INPUT:
      return "File";
    case vtkSLIMNormalEstimation::NORMALS_FROM_MESH:
      return "MeshVertexNormals";
    default:
      return vtkSLIMNormalEstimation::GetNormalSourceAsString(usedSource);
  }
}

/// Reads the oriented points; nullptr with the reason in `why`.
vtkSmartPointer<vtkPolyData> ReadCloud(const std::string& path,
  std::string& why,
  std::string& normalsFrom)
{
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    why = path + ": no such file";
    return nullptr;
  }
  const std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(path));
  vtkNew<slim::MessageCatcher> messages;
  if (ext == ".vtp")
  {
    std::vector<std::string> warnings;
    vtkSmartPointer<vtkPolyData> cloud =
      vtkSLIMReader::ReadXMLPolyData(path.c_str(), why, &warnings);
    for (const std::string& warning : warnings)
    {
      std::cerr << "slim: warning: " << warning << std::endl;
    }
    if (!cloud || cloud->GetNumberOfPoints() == 0)
    {
      why = path + ": " + (cloud ? std::string("not a VTK XML PolyData file with points") : why);
      return nullptr;
    }
    if (!cloud->GetPointData()->GetArray("Normals") && !cloud->GetPointData()->GetNormals())
    {
      why = path + ": the points have no 'Normals' array";
      return nullptr;
    }
    normalsFrom = "file";
    return cloud;
  }
  if (!vtkSLIMPointCloudReader::CanReadFile(path.c_str()))
  {
    why = path + ": unknown point file type '" + ext +
      "' (use .ply .obj .off .stl .xyz .npts .pwn or .vtp)";
    return nullptr;
  }
  vtkNew<vtkSLIMPointCloudReader> reader;
  messages->Watch(reader);
  reader->SetFileName(path.c_str());
  reader->KeepFacesOn(); // the fitter samples the faces (SampleFaces)
  reader->Update();
  if (!messages->Error.empty() || reader->GetOutput()->GetNumberOfPoints() == 0)
  {
    why = slim::AboutFile(path, messages->Error.empty() ? "no points" : messages->Error);
    return nullptr;
  }
  normalsFrom = NormalsFrom(reader->GetNormalEstimation()->GetUsedNormalSource());
  return reader->GetOutput();
}

int Fit(const FitOptions& opt)
{
  const std::string degrees[] = { "adaptive", "linear", "quadratic" };
  int policy = -1;
  for (int i = 0; i < 3; ++i)
  {
    policy = (opt.Degree == degrees[i]) ? i : policy;
  }
  if (policy < 0)
  {
    return slim::Fail("unknown degree '" + opt.Degree + "' (use adaptive, linear or quadratic)");
  }
  std::string why, normalsFrom;
  if (!slim::CheckOutputPath("-o", opt.Output, why))
  {
    return slim::Fail(why);
  }
  // Sharp nodes: the fitter's default (on) unless told; before anything is read, so that
  // no fit is made that then cannot be written.
  int sharp = opt.Sharp;
  if (sharp == 1 && policy != vtkSLIMFitter::ADAPTIVE)
  {
    return slim::Fail("--sharp needs --degree adaptive (--degree " + opt.Degree +
      " keeps every node one polynomial)");
  }
  const std::string outExt =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(opt.Output));
  if (outExt == ".slim2t" || outExt == ".slim2")
  {
    if (sharp == 1)
    {
      return slim::Fail("-o " + opt.Output + ": " + outExt +
        " cannot hold sharp nodes (one polynomial per ball): write .vtp, or fit with --no-sharp; "
        "nothing fitted");
    }
    if (sharp < 0 && policy == vtkSLIMFitter::ADAPTIVE)
    {
      std::cerr << "slim: " << outExt
                << " cannot hold sharp nodes: fitting without them (as --no-sharp; write .vtp "
                   "for sharp edges and corners)"
                << std::endl;
    }
    sharp = 0;
  }
  vtkSmartPointer<vtkPolyData> cloud = ReadCloud(opt.Input, why, normalsFrom);
  if (!cloud)
  {
    return slim::Fail(why);
  }
  if (opt.Threads > 0)
  {
    vtkSMPTools::Initialize(opt.Threads);
  }

  vtkNew<vtkSLIMFitter> fitter;
  fitter->SetInputData(cloud);
  fitter->SetTolerance(opt.Tolerance);
  fitter->SetMaximumDepth(opt.MaximumDepth);
  fitter->SetMinimumPoints(opt.MinimumPoints);
  fitter->SetFaceSampledMinimumPoints(opt.FaceSampledMinimumPoints);
  fitter->SetSupportFactor(opt.SupportFactor);
  fitter->SetDegreePolicy(policy);
  if (sharp >= 0)
  {
    fitter->SetSharpFeatures(sharp != 0);
  }
  fitter->SetSharpAngle(opt.SharpAngle);
  fitter->SetSampleFaces(!opt.NoFaceSamples);
  fitter->SetFaceSampleSpacing(opt.FaceSpacing);
  vtkNew<slim::MessageCatcher> messages;
  messages->Watch(fitter);
  vtkNew<ProgressBar> progress;
  if (!opt.Quiet)
  {
    fitter->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  const auto start = std::chrono::steady_clock::now();
  fitter->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress->Finish();
  vtkPolyData* tree = fitter->GetOutput();
  if (!messages->Error.empty() || tree->GetNumberOfPoints() == 0)
  {
    return slim::Fail(slim::AboutFile(
      opt.Input, messages->Error.empty() ? "the fit produced no tree" : messages->Error));
  }
  if (!slim::WriteTree(tree, opt.Output, vtkSLIMWriter::FORMAT_AUTO, why))
  {
    return slim::Fail(why);
  }

  const double diag = fitter->GetBoundingBoxDiagonal();
  std::ostringstream s;
  s << std::setprecision(4);
  s << "input:      " << opt.Input << " (" << cloud->GetNumberOfPoints()
    << " points, normals: " << normalsFrom << ")\n";
  if (fitter->GetNumberOfFaceSamples() > 0)
  {
    s << "faces:      " << fitter->GetNumberOfFaceSamples() << " points sampled on "
      << cloud->GetNumberOfPolys() + cloud->GetNumberOfStrips() << " faces, spacing "
      << fitter->GetUsedFaceSampleSpacing() / diag << " x diagonal ("
      << fitter->GetNumberOfCreaseFaces() << " crease faces with their face normal)\n";
  }
  if (fitter->GetUsedMinimumPoints() != opt.MinimumPoints) // said only where it differs
  {
    s << "min points: " << fitter->GetUsedMinimumPoints()
      << " (a coarse mesh: --face-min-points; --min-points elsewhere)\n";
  }
  s << "nodes:      " << fitter->GetNumberOfNodes() << "\n";
  s << "leaves:     " << fitter->GetNumberOfLeaves() << " (" << fitter->GetNumberOfLinearLeaves()
    << " linear";
  if (fitter->GetSharpFeatures() && policy == vtkSLIMFitter::ADAPTIVE)
  {
    s << ", " << fitter->GetNumberOfSharpLeaves() << " sharp";
  }
  s << ")\n";
  s << "depth:      " << fitter->GetDepth() << "\n";
  s << "tolerance:  " << opt.Tolerance << " x diagonal " << diag << " = " << opt.Tolerance * diag
    << "\n";
  s << "RMS error:  " << fitter->GetBlendedRMSError() / diag << " x diagonal ("
    << fitter->GetBlendedRMSError() << ")\n";
  s << "max error:  " << fitter->GetBlendedMaximumError() / diag << " x diagonal ("
    << fitter->GetBlendedMaximumError() << ")\n";
  if (fitter->GetBlendedUncoveredPoints() > 0)
  {
    s << "uncovered:  " << fitter->GetBlendedUncoveredPoints() << " points\n";
  }
  s << "seconds:    " << seconds << " (" << vtkSMPTools::GetBackend() << ", "
    << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads)\n";
  s << "written:    " << opt.Output << "\n";
  if (fitter->GetBlendedPointsAboveTolerance() > 0)
  {
    const double* w = fitter->GetBlendedWorstPoint();
    s << "above tolerance: " << fitter->GetBlendedPointsAboveTolerance() << " points ("
      << 100.0 * static_cast<double>(fitter->GetBlendedPointsAboveTolerance()) /
        static_cast<double>(fitter->GetNumberOfFittedPoints())
      << "%), the worst at (" << w[0] << ", " << w[1] << ", " << w[2] << "), "
      << fitter->GetBlendedWorstPointCause() << "\n";
  }
  std::cout << s.str();
  return 0;
}
} // namespace

slim::Command slim::AddFitCommand(CLI::App& app)
{
  auto opt = std::make_shared<FitOptions>();
  CLI::App* sub = app.add_subcommand("fit", "Fit a SLIM tree to oriented points");
  sub
    ->add_option("input",
      opt->Input,
      "Points with outward normals: .ply .obj .off .stl .xyz .npts .pwn (read by "
      "vtkSLIMPointCloudReader) or .vtp with a 'Normals' point array")
    ->required();
  sub->add_option("-o,--output", opt->Output, "Tree file to write (.vtp, .slim2t, .slim2)")
    ->required();
  sub
    ->add_option("--tolerance",
      opt->Tolerance,
      "Approximation tolerance relative to the bounding-box diagonal")
    ->check(slim::Tolerance())
    ->capture_default_str();
  sub->add_option("--max-depth", opt->MaximumDepth, "Deepest octree level")
    ->check(slim::IntegerRange(0, 20))
    ->capture_default_str();
  sub
    ->add_option("--min-points",
      opt->MinimumPoints,
      "Points a support ball must hold (N_min); smaller balls grow")
    ->check(slim::IntegerRange(1, 100000))
    ->capture_default_str();
  sub
    ->add_option("--face-min-points",
      opt->FaceSampledMinimumPoints,
      "N_min of coarse meshes (face samples beyond one per crease face at least a quarter of the "
      "points)")
    ->check(slim::IntegerRange(1, 100000))
    ->capture_default_str();
  sub
    ->add_option(
      "--support-factor", opt->SupportFactor, "Support radius over the cell diagonal (alpha)")
    ->check(slim::Range(0.5, 4.0))
    ->capture_default_str();
  sub->add_option("--degree", opt->Degree, "Node degrees: adaptive, linear or quadratic")
    ->check(CLI::IsMember({ "adaptive", "linear", "quadratic" }))
    ->capture_default_str();
  sub->add_option("--threads", opt->Threads, "Threads (0: vtkSMPTools' default)")
    ->check(slim::IntegerRange(0, 1024))
    ->capture_default_str();
  sub->add_flag("-q,--quiet", opt->Quiet, "No progress bar");
  sub->add_flag_function(
    "--sharp,!--no-sharp",
    [opt](std::int64_t n)
    {
      if (n == 0)
      {
        throw CLI::ValidationError("--sharp", "and --no-sharp both given");
      }
      opt->Sharp = n > 0 ? 1 : 0;
    },
    "Sharp nodes (default on): edge and corner functions (min/max of 2 or 3 functions) at "
    "creases and thin walls, drawn by the GPU mapper, the CPU reference and the implicit "
    "function, held by .vtp only: -o .slim2t/.slim2 fits without them. --no-sharp: smooth "
    "nodes only (docs/sharp-features.md)");
  sub
    ->add_option("--sharp-angle",
      opt->SharpAngle,
      "Crease angle in degrees between the normal clusters of a sharp node")
    ->check(slim::Range(1.0, 179.0))
    ->capture_default_str();
  sub->add_flag("--no-face-samples",
    opt->NoFaceSamples,
    "Fit a mesh's vertices only, not points sampled on its faces (docs/accuracy.md)");
  sub
    ->add_option("--face-spacing",
      opt->FaceSpacing,
      "Spacing of the face samples relative to the diagonal (0: 0.5 sqrt(tolerance))")
    ->check(slim::Range(0.0, 1.0))
    ->capture_default_str();
  return [opt]() { return Fit(*opt); };
}
