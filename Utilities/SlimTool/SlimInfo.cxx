// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim info [--gl] [--backend B]`: versions and what each OpenGL backend offers.
#include "SlimCommands.h"

#include "vtkSLIMEGLRenderWindow.h"
#include "vtkSLIMOpenGLProbe.h"
#include "vtkSLIMRenderWindowFactory.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkVersion.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <vector>

namespace
{
struct InfoOptions
{
  bool GL = false;
  std::string Backend;
};

int ReportGL(const InfoOptions& opt)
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
  std::cout << "Default OpenGL backend: " << vtkSLIMRenderWindowFactory::GetDefaultBackend()
            << "\n";
  int working = 0;
  for (const std::string& backend : backends)
  {
    std::cout << "\n[" << backend << "]\n";
    std::string why;
    vtkSmartPointer<vtkRenderWindow> win;
    win.TakeReference(vtkSLIMRenderWindowFactory::CreateRenderWindow(backend, why));
    if (!win)
    {
      std::cout << "  available:       no (" << why << ")\n";
      continue;
    }
    win->SetSize(64, 64);
    vtkNew<vtkSLIMOpenGLProbe> probe;
    if (!probe->Probe(win))
    {
      std::cout << "  available:       no (no current OpenGL context)\n";
      continue;
    }
    ++working;
    std::cout << "  available:       yes (" << win->GetClassName() << ")\n";
    if (auto* egl = vtkSLIMEGLRenderWindow::SafeDownCast(win))
    {
      std::cout << "  EGL platform:    " << egl->GetPlatformDescription() << "\n";
    }
    std::cout << "  GL vendor:       " << probe->GetVendor() << "\n"
              << "  GL renderer:     " << probe->GetRenderer() << "\n"
              << "  GL version:      " << probe->GetVersion() << "\n"
              << "  GLSL version:    " << probe->GetShadingLanguageVersion() << "\n"
              << "  max texture:     " << probe->GetMaxTextureSize() << "\n"
              << "  max viewport:    " << probe->GetMaxViewportDims()[0] << " x "
              << probe->GetMaxViewportDims()[1] << "\n"
              << "  RGBA32F additive blending, 2 draw buffers: "
              << (probe->GetFloatBlending() ? "yes" : "NO") << " ("
              << probe->GetFloatBlendingDetail() << ")\n";
  }
  return working > 0 ? 0 : slim::Fail("no OpenGL backend works here");
}
} // namespace

slim::Command slim::AddInfoCommand(CLI::App& app)
{
  auto opt = std::make_shared<InfoOptions>();
  CLI::App* cmd =
    app.add_subcommand("info", "Versions; with --gl, what each OpenGL backend offers here");
  cmd->add_flag("--gl", opt->GL, "Probe the OpenGL backends (context, limits, float blending)");
  cmd->add_option("--backend", opt->Backend, "Probe only this backend (egl, x, osmesa)");
  return [opt]() {
    std::cout << "SLIM-VTK " << SLIM_VERSION << "\n"
              << "VTK " << vtkVersion::GetVTKVersion() << "\n";
    if (opt->GL || !opt->Backend.empty())
    {
      return ReportGL(*opt);
    }
    return 0;
  };
}
