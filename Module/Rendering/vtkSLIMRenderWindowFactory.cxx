// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMRenderWindowFactory.h"

#include "vtkGenericRenderWindowInteractor.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRenderingOpenGLConfigure.h" // for VTK_USE_X, VTK_OPENGL_HAS_EGL/OSMESA
#include "vtkSLIMEGLRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkVersion.h"

#ifdef VTK_USE_X
#include "vtkXOpenGLRenderWindow.h"
#include <X11/Xlib.h>
#endif
#ifdef VTK_OPENGL_HAS_EGL
#include "vtkEGLRenderWindow.h"
#endif
#ifdef VTK_OPENGL_HAS_OSMESA
#include "vtkOSOpenGLRenderWindow.h"
#endif

#include <cstdlib>

vtkStandardNewMacro(vtkSLIMRenderWindowFactory);

namespace
{
// The overrides of RegisterHeadlessOverrides().
vtkObject* NewHeadlessRenderWindow()
{
  vtkSLIMEGLRenderWindow* win = vtkSLIMEGLRenderWindow::New();
  win->SetOffScreenRendering(1);
  return win;
}

vtkObject* NewHeadlessInteractor()
{
  return vtkGenericRenderWindowInteractor::New();
}

class vtkSLIMHeadlessObjectFactory : public vtkObjectFactory
{
public:
  static vtkSLIMHeadlessObjectFactory* New()
  {
    auto* f = new vtkSLIMHeadlessObjectFactory;
    f->InitializeObjectBase();
    return f;
  }
  vtkTypeMacro(vtkSLIMHeadlessObjectFactory, vtkObjectFactory);
  const char* GetVTKSourceVersion() override { return VTK_SOURCE_VERSION; }
  const char* GetDescription() override { return "SLIM-VTK headless render windows"; }

protected:
  vtkSLIMHeadlessObjectFactory()
  {
    this->RegisterOverride("vtkRenderWindow",
      "vtkSLIMEGLRenderWindow",
      "SLIM-VTK headless EGL window",
      1,
      NewHeadlessRenderWindow);
    this->RegisterOverride("vtkRenderWindowInteractor",
      "vtkGenericRenderWindowInteractor",
      "an interactor that needs no display",
      1,
      NewHeadlessInteractor);
  }
};
} // namespace

namespace
{
#ifdef VTK_USE_X
bool XDisplayWorks(std::string& why)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    why = "DISPLAY is not set";
    return false;
  }
  // The probe connection stays open for the life of the process: closing it could make
  // it the X server's last client, and servers that reset then (Xvfb's default) refuse
  // the render window's own connection while they do.
  static std::string openedFor;
  static Display* probe = nullptr;
  if (probe && openedFor != display)
  {
    XCloseDisplay(probe);
    probe = nullptr;
  }
  if (!probe)
  {
    probe = XOpenDisplay(nullptr);
    openedFor = display;
  }
  if (!probe)
  {
    why = std::string("cannot open X display '") + display + "'";
    return false;
  }
  return true;
}
#endif
} // namespace

//------------------------------------------------------------------------------
std::string vtkSLIMRenderWindowFactory::NormalizeBackendName(const std::string& backend)
{
  if (backend == "egl")
  {
    return "egl";
  }
  if (backend == "x" || backend == "x11" || backend == "glx")
  {
    return "x";
  }
  if (backend == "osmesa")
  {
    return "osmesa";
  }
  if (backend.empty() || backend == "auto")
  {
    return "auto";
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::vector<std::string> vtkSLIMRenderWindowFactory::GetBackendNames()
{
  return { "egl", "x", "osmesa" };
}

//------------------------------------------------------------------------------
std::string vtkSLIMRenderWindowFactory::GetDefaultBackend()
{
  const char* env = std::getenv("SLIM_GL_BACKEND");
  if (env && *env)
  {
    const std::string name = NormalizeBackendName(env);
    if (!name.empty() && name != "auto")
    {
      return name;
    }
  }
#ifdef VTK_USE_X
  std::string why;
  if (XDisplayWorks(why))
  {
    return "x";
  }
#endif
  return "egl";
}

//------------------------------------------------------------------------------
bool vtkSLIMRenderWindowFactory::IsBackendAvailable(const std::string& backend)
{
  std::string why;
  return IsBackendAvailable(backend, why);
}

//------------------------------------------------------------------------------
bool vtkSLIMRenderWindowFactory::IsBackendAvailable(const std::string& backend, std::string& why)
{
  vtkSmartPointer<vtkRenderWindow> win;
  win.TakeReference(CreateRenderWindow(backend, why));
  return win != nullptr;
}

//------------------------------------------------------------------------------
vtkRenderWindow* vtkSLIMRenderWindowFactory::CreateRenderWindow(const std::string& backend)
{
  std::string why;
  vtkRenderWindow* win = CreateRenderWindow(backend, why);
  if (!win)
  {
    vtkLogF(ERROR, "%s", why.c_str());
  }
  return win;
}

//------------------------------------------------------------------------------
vtkRenderWindow* vtkSLIMRenderWindowFactory::CreateRenderWindow(const std::string& backendName,
  std::string& why)
{
  why.clear();
  std::string backend = NormalizeBackendName(backendName);
  if (backend.empty())
  {
    why = "unknown OpenGL backend '" + backendName + "' (use egl, x or osmesa)";
    return nullptr;
  }
  if (backend == "auto")
  {
    backend = GetDefaultBackend();
  }

  if (backend == "egl")
  {
#ifdef VTK_OPENGL_HAS_EGL
    // VTK's own EGL window knows this VTK best.
    vtkEGLRenderWindow* vtkWin = vtkEGLRenderWindow::New();
    vtkWin->SetOffScreenRendering(1);
    return vtkWin;
#else
    vtkSLIMEGLRenderWindow* win = vtkSLIMEGLRenderWindow::New();
    if (!win->CreateContext() || !win->SupportsOpenGL())
    {
      why = "egl backend: " + win->GetContextError();
      if (win->GetContextError().empty())
      {
        why += "the EGL context does not provide OpenGL 3.2";
      }
      win->Delete();
      return nullptr;
    }
    return win;
#endif
  }

  if (backend == "x")
  {
#ifdef VTK_USE_X
    std::string reason;
    if (!XDisplayWorks(reason))
    {
      why = "x backend: " + reason + " (run under xvfb-run, or use --backend egl)";
      return nullptr;
    }
    vtkXOpenGLRenderWindow* win = vtkXOpenGLRenderWindow::New();
    win->SetOffScreenRendering(1);
    return win;
#else
    why = "x backend: this VTK was built without X support";
    return nullptr;
#endif
  }

  // osmesa
#ifdef VTK_OPENGL_HAS_OSMESA
  vtkOSOpenGLRenderWindow* win = vtkOSOpenGLRenderWindow::New();
  return win;
#else
  why = "osmesa backend: this VTK was not built with OSMesa (VTK_OPENGL_HAS_OSMESA is off); "
        "its OpenGL calls go through glvnd and GLEW takes every entry point from "
        "glXGetProcAddressARB, so under an OSMesa context glGetString(GL_VERSION) is NULL "
        "and glewInit() fails ('Missing GL version'); resolving them to OSMesa's would take "
        "the whole process, not one window (docs/user-guide.md). Use the egl backend for "
        "headless rendering.";
  return nullptr;
#endif
}

//------------------------------------------------------------------------------
bool vtkSLIMRenderWindowFactory::RegisterHeadlessOverrides()
{
  static bool registered = false;
  if (registered)
  {
    return true;
  }
  if (GetDefaultBackend() != "egl")
  {
    return false;
  }
  // VTK's factories were registered first and would win: their overrides of these two
  // classes are switched off, ours (registered after) stays on.
  vtkObjectFactory::SetAllEnableFlags(0, "vtkRenderWindow");
  vtkObjectFactory::SetAllEnableFlags(0, "vtkRenderWindowInteractor");
  vtkNew<vtkSLIMHeadlessObjectFactory> factory;
  vtkObjectFactory::RegisterFactory(factory);
  registered = true;
  return true;
}

//------------------------------------------------------------------------------
void vtkSLIMRenderWindowFactory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DefaultBackend: " << GetDefaultBackend() << "\n";
}
