// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim info [FILE] [--gl] [--backend B]`: versions, what each OpenGL backend offers, and
// with FILE a summary of a SLIM tree file (.slim2t, .slim2, .vtp).
#include "SlimCommands.h"
#include "SlimTreeFile.h"

#include "vtkSLIMEGLRenderWindow.h"
#include "vtkSLIMOpenGLProbe.h"
#include "vtkSLIMReader.h"
#include "vtkSLIMRenderWindowFactory.h"
#include "vtkSLIMTree.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkVersion.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

namespace
{
struct InfoOptions
{
  bool GL = false;
  std::string Backend;
  std::string File;
  std::string Format = "auto";
};

// Format, counts, bounds, radius range and oriented flag of a tree file, on `out`.
int ReportFile(const InfoOptions& opt, std::ostream& out)
{
  const int format = slim::ParseTreeFormat(opt.Format);
  if (format < 0)
  {
    return slim::Fail("unknown format '" + opt.Format + "' (use auto, slim2t, slim2 or vtp)");
  }
  vtkNew<vtkSLIMReader> reader;
  reader->SetFormat(format);
  std::string why;
  if (!slim::ReadTree(reader, opt.File, why))
  {
    return slim::Fail(why);
  }
  vtkPolyData* tree = reader->GetOutput();
  double b[6];
  tree->GetBounds(b);
  double r[2];
  tree->GetPointData()->GetArray(vtkSLIMTree::RadiusArrayName())->GetRange(r, 0);
  out << "file:      " << opt.File << "\n"
      << "format:    " << vtkSLIMReader::GetFormatAsString(reader->GetFormatRead());
  if (reader->GetFileDegree() != 0)
  {
    out << " (degree " << reader->GetFileDegree() << ")";
  }
  out << "\n"
      << "nodes:     " << reader->GetNumberOfNodes() << "\n"
      << "leaves:    " << reader->GetNumberOfLeaves() << "\n"
      << "roots:     " << reader->GetNumberOfRoots() << "\n"
      << "levels:    " << reader->GetNumberOfLevels() << " (max depth "
      << reader->GetNumberOfLevels() - 1 << ")\n";
  if (reader->GetNumberOfChildlessInternalNodes() > 0)
  {
    out << "childless internal balls: " << reader->GetNumberOfChildlessInternalNodes() << "\n";
  }
  if (reader->GetNumberOfUnparentedNodes() > 0)
  {
    out << "unparented balls (roots): " << reader->GetNumberOfUnparentedNodes() << "\n";
  }
  // Allowed by the schema (no nesting required): reported, not warned about.
  if (reader->GetNumberOfNodesOutsideParent() > 0)
  {
    out << "nodes reaching outside their parent's sphere: "
        << reader->GetNumberOfNodesOutsideParent() << "\n";
  }
  if (reader->GetNumberOfNodesWithLargerErrorThanParent() > 0)
  {
    out << "nodes with a larger error than their parent: "
        << reader->GetNumberOfNodesWithLargerErrorThanParent() << "\n";
  }
  out << "bounds:    x [" << b[0] << ", " << b[1] << "]  y [" << b[2] << ", " << b[3] << "]  z ["
      << b[4] << ", " << b[5] << "] (centres)\n"
      << "radius:    [" << r[0] << ", " << r[1] << "]\n"
      << "oriented:  " << (vtkSLIMTree::IsOriented(tree) ? "yes" : "no");
  if (reader->GetFormatRead() == vtkSLIMReader::FORMAT_SLIM2T && reader->GetFileDegree() < 0 &&
    vtkSLIMTree::IsOriented(tree))
  {
    out << " (the .slim2t default: the header's unoriented flag is unreliable)";
  }
  out << "\n";
  return 0;
}

// What each OpenGL backend offers, on `out`; a failure when none works.
int ReportGL(const InfoOptions& opt, std::ostream& out)
{
  std::vector<std::string> backends = vtkSLIMRenderWindowFactory::GetBackendNames();
  if (!opt.Backend.empty())
  {
    const std::string name = vtkSLIMRenderWindowFactory::NormalizeBackendName(opt.Backend);
    if (name.empty())
    {
      return slim::Fail("unknown backend '" + opt.Backend + "' (use egl, x or osmesa)");
    }
    backends = { name == "auto" ? vtkSLIMRenderWindowFactory::GetDefaultBackend() : name };
  }
  out << "Default OpenGL backend: " << vtkSLIMRenderWindowFactory::GetDefaultBackend() << "\n";
  int working = 0;
  std::string reasons;
  for (const std::string& backend : backends)
  {
    out << "\n[" << backend << "]\n";
    std::string why;
    vtkSmartPointer<vtkRenderWindow> win;
    win.TakeReference(vtkSLIMRenderWindowFactory::CreateRenderWindow(backend, why));
    if (!win)
    {
      out << "  available:       no (" << why << ")\n";
      reasons += (reasons.empty() ? "" : "; ") + backend + ": " + why;
      continue;
    }
    win->SetSize(64, 64);
    vtkNew<vtkSLIMOpenGLProbe> probe;
    if (!probe->Probe(win))
    {
      out << "  available:       no (no current OpenGL context)\n";
      reasons += (reasons.empty() ? "" : "; ") + backend + ": no current OpenGL context";
      continue;
    }
    ++working;
    out << "  available:       yes (" << win->GetClassName() << ")\n";
    if (auto* egl = vtkSLIMEGLRenderWindow::SafeDownCast(win))
    {
      out << "  EGL platform:    " << egl->GetPlatformDescription() << "\n";
    }
    out << "  GL vendor:       " << probe->GetVendor() << "\n"
        << "  GL renderer:     " << probe->GetRenderer() << "\n"
        << "  GL version:      " << probe->GetVersion() << "\n"
        << "  GLSL version:    " << probe->GetShadingLanguageVersion() << "\n"
        << "  max texture:     " << probe->GetMaxTextureSize() << "\n"
        << "  max renderbuffer: " << probe->GetMaxRenderbufferSize() << "\n"
        << "  max viewport:    " << probe->GetMaxViewportDims()[0] << " x "
        << probe->GetMaxViewportDims()[1] << "\n"
        << "  point sprites:   up to " << probe->GetPointSizeRange()[1] << " px, granularity "
        << probe->GetPointSizeGranularity() << " px\n"
        << "  RGBA32F additive blending, 2 draw buffers: "
        << (probe->GetFloatBlending() ? "yes" : "NO") << " (" << probe->GetFloatBlendingDetail()
        << ")\n";
  }
  const std::string option = opt.Backend.empty() ? "--gl" : "--backend " + opt.Backend;
  return working > 0 ? 0 : slim::Fail(option + ": no OpenGL backend works here (" + reasons + ")");
}
} // namespace

slim::Command slim::AddInfoCommand(CLI::App& app)
{
  auto opt = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand("info",
    "Versions; with FILE, a summary of a SLIM tree file; with --gl, what each OpenGL "
    "backend offers here");
  cmd->add_flag("--gl", opt->GL, "Probe the OpenGL backends (context, limits, float blending)");
  cmd->add_option("--backend", opt->Backend, "Probe only this backend (egl, x, osmesa)");
  cmd->add_option("FILE", opt->File, "A SLIM tree file (.slim2t, .slim2, .vtp) to summarise");
  cmd->add_option("--format",
    opt->Format,
    "Format of FILE: auto (from the extension), slim2t, "
    "slim2 or vtp");
  // The report is printed, after the versions, only when it is complete: a failure is the
  // one line slim::Fail prints.
  return [opt]()
  {
    std::ostringstream report;
    report << "SLIM-VTK " << SLIM_VERSION << "\n"
           << "VTK " << vtkVersion::GetVTKVersion() << "\n";
    if (!opt->File.empty() && ReportFile(*opt, report) != 0)
    {
      return 1;
    }
    if ((opt->GL || !opt->Backend.empty()) && ReportGL(*opt, report) != 0)
    {
      return 1;
    }
    std::cout << report.str();
    return 0;
  };
}
