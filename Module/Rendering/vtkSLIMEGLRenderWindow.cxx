// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMEGLRenderWindow.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLState.h"
#include "vtkRendererCollection.h"
#include "vtk_glew.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>

namespace
{
bool HasExtension(const char* list, const char* name)
{
  if (!list)
  {
    return false;
  }
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
  {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
    {
      return true;
    }
  }
  return false;
}

// eglTerminate() ends every context on a display in the process, so displays are
// reference counted across windows.
std::mutex DisplayMutex;
std::map<EGLDisplay, int>& DisplayUsers()
{
  static std::map<EGLDisplay, int> users;
  return users;
}

bool AcquireDisplay(EGLDisplay dpy)
{
  std::lock_guard<std::mutex> lock(DisplayMutex);
  int& count = DisplayUsers()[dpy];
  if (count == 0)
  {
    EGLint major = 0, minor = 0;
    if (eglInitialize(dpy, &major, &minor) != EGL_TRUE)
    {
      DisplayUsers().erase(dpy);
      return false;
    }
  }
  ++count;
  return true;
}

void ReleaseDisplay(EGLDisplay dpy)
{
  std::lock_guard<std::mutex> lock(DisplayMutex);
  auto it = DisplayUsers().find(dpy);
  if (it != DisplayUsers().end() && --it->second == 0)
  {
    DisplayUsers().erase(it);
    eglTerminate(dpy);
  }
}

std::string EGLErrorString(EGLint code)
{
  switch (code)
  {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    default:
    {
      std::ostringstream s;
      s << "EGL error 0x" << std::hex << code;
      return s.str();
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
struct vtkSLIMEGLRenderWindow::vtkInternals
{
  EGLDisplay Display = EGL_NO_DISPLAY;
  EGLContext Context = EGL_NO_CONTEXT;
  EGLSurface Surface = EGL_NO_SURFACE;
  std::string ActivePlatform;
  int ActiveDevice = -1;
  std::string Error;
  bool Failed = false; // creation was tried and failed: do not retry on every call

  // Try to create a context on an initialized display; fills Context/Surface.
  bool CreateOnDisplay(EGLDisplay dpy, std::string& why)
  {
    if (!AcquireDisplay(dpy))
    {
      why = "eglInitialize failed (" + EGLErrorString(eglGetError()) + ")";
      return false;
    }
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE)
    {
      why = "the EGL display has no desktop OpenGL (eglBindAPI(EGL_OPENGL_API) failed)";
      ReleaseDisplay(dpy);
      return false;
    }
    const char* exts = eglQueryString(dpy, EGL_EXTENSIONS);
    const bool surfaceless = HasExtension(exts, "EGL_KHR_surfaceless_context");

    const EGLint configAttribs[] = { EGL_SURFACE_TYPE,
      surfaceless ? 0 : EGL_PBUFFER_BIT,
      EGL_RED_SIZE,
      8,
      EGL_GREEN_SIZE,
      8,
      EGL_BLUE_SIZE,
      8,
      EGL_ALPHA_SIZE,
      8,
      EGL_DEPTH_SIZE,
      24,
      EGL_RENDERABLE_TYPE,
      EGL_OPENGL_BIT,
      EGL_NONE };
    EGLConfig config = nullptr;
    EGLint numConfigs = 0;
    if (eglChooseConfig(dpy, configAttribs, &config, 1, &numConfigs) != EGL_TRUE || numConfigs < 1)
    {
      why = "no RGBA8/depth24 desktop-OpenGL EGL config";
      ReleaseDisplay(dpy);
      return false;
    }
    const EGLint contextAttribs[] = { EGL_CONTEXT_MAJOR_VERSION,
      3,
      EGL_CONTEXT_MINOR_VERSION,
      2,
      EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
      EGL_NONE };
    EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, contextAttribs);
    if (ctx == EGL_NO_CONTEXT)
    {
      why = "eglCreateContext (OpenGL 3.2 core) failed (" + EGLErrorString(eglGetError()) + ")";
      ReleaseDisplay(dpy);
      return false;
    }
    EGLSurface surf = EGL_NO_SURFACE;
    if (!surfaceless)
    {
      // VTK renders into its own framebuffer objects; the pbuffer only makes the context
      // current and is never read.
      const EGLint pbufferAttribs[] = { EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE };
      surf = eglCreatePbufferSurface(dpy, config, pbufferAttribs);
      if (surf == EGL_NO_SURFACE)
      {
        why = "eglCreatePbufferSurface failed (" + EGLErrorString(eglGetError()) + ")";
        eglDestroyContext(dpy, ctx);
        ReleaseDisplay(dpy);
        return false;
      }
    }
    if (eglMakeCurrent(dpy, surf, surf, ctx) != EGL_TRUE)
    {
      why = "eglMakeCurrent failed (" + EGLErrorString(eglGetError()) + ")";
      if (surf != EGL_NO_SURFACE)
      {
        eglDestroySurface(dpy, surf);
      }
      eglDestroyContext(dpy, ctx);
      ReleaseDisplay(dpy);
      return false;
    }
    this->Display = dpy;
    this->Context = ctx;
    this->Surface = surf;
    return true;
  }

  bool TryDevices(int wanted, std::string& why)
  {
    const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!HasExtension(clientExts, "EGL_EXT_platform_device") ||
      !HasExtension(clientExts, "EGL_EXT_device_enumeration"))
    {
      why = "EGL_EXT_platform_device/EGL_EXT_device_enumeration not supported";
      return false;
    }
    auto queryDevices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!queryDevices || !getPlatformDisplay)
    {
      why = "eglQueryDevicesEXT/eglGetPlatformDisplayEXT not found";
      return false;
    }
    EGLint count = 0;
    if (queryDevices(0, nullptr, &count) != EGL_TRUE || count < 1)
    {
      why = "no EGL device";
      return false;
    }
    std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
    queryDevices(count, devices.data(), &count);
    if (wanted >= count)
    {
      std::ostringstream s;
      s << "EGL device " << wanted << " requested, " << count << " present";
      why = s.str();
      return false;
    }
    std::ostringstream reasons;
    for (int i = (wanted >= 0 ? wanted : 0); i < (wanted >= 0 ? wanted + 1 : count); ++i)
    {
      EGLDisplay dpy = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
      std::string reason;
      if (dpy != EGL_NO_DISPLAY && this->CreateOnDisplay(dpy, reason))
      {
        this->ActiveDevice = i;
        return true;
      }
      reasons << (i > 0 ? "; " : "") << "device " << i << ": "
              << (dpy == EGL_NO_DISPLAY ? "no display" : reason);
    }
    why = reasons.str();
    return false;
  }

  bool TrySurfaceless(std::string& why)
  {
    const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!HasExtension(clientExts, "EGL_MESA_platform_surfaceless"))
    {
      why = "EGL_MESA_platform_surfaceless not supported";
      return false;
    }
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay)
    {
      why = "eglGetPlatformDisplayEXT not found";
      return false;
    }
    EGLDisplay dpy =
      getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (dpy == EGL_NO_DISPLAY)
    {
      why = "no surfaceless display";
      return false;
    }
    return this->CreateOnDisplay(dpy, why);
  }

  bool TryDefault(std::string& why)
  {
    EGLDisplay dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (dpy == EGL_NO_DISPLAY)
    {
      why = "eglGetDisplay(EGL_DEFAULT_DISPLAY) failed";
      return false;
    }
    return this->CreateOnDisplay(dpy, why);
  }
};

//------------------------------------------------------------------------------
vtkStandardNewMacro(vtkSLIMEGLRenderWindow);

//------------------------------------------------------------------------------
vtkSLIMEGLRenderWindow::vtkSLIMEGLRenderWindow()
  : Internals(new vtkInternals)
{
  this->SetOffScreenRendering(1);
  this->OwnContext = 1;
  this->ShowWindow = false;
  this->UseOffScreenBuffers = true;
  // Nothing reads the EGL surface: VTK's display framebuffer is the front buffer.
  this->FrameBlitMode = NoBlit;
  this->SetWindowName("SLIM EGL");
}

//------------------------------------------------------------------------------
vtkSLIMEGLRenderWindow::~vtkSLIMEGLRenderWindow()
{
  // The base destructor would call only its own Finalize(): release here, while the
  // context still exists.
  this->Finalize();
  vtkRenderer* ren;
  vtkCollectionSimpleIterator rit;
  this->Renderers->InitTraversal(rit);
  while ((ren = this->Renderers->GetNextRenderer(rit)))
  {
    ren->SetRenderWindow(nullptr);
  }
}

//------------------------------------------------------------------------------
void vtkSLIMEGLRenderWindow::SetPlatform(const std::string& platform)
{
  if (platform != "auto" && platform != "device" && platform != "surfaceless" &&
    platform != "default")
  {
    vtkErrorMacro(
      "Unknown EGL platform '" << platform << "': use auto, device, surfaceless or default.");
    return;
  }
  if (this->Platform != platform)
  {
    this->Platform = platform;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkSLIMEGLRenderWindow::CreateContext()
{
  auto& in = *this->Internals;
  if (in.Context != EGL_NO_CONTEXT)
  {
    return true;
  }
  in.Error.clear();
  in.ActiveDevice = -1;

  std::string platform = this->Platform;
  if (platform == "auto")
  {
    const char* env = std::getenv("SLIM_EGL_PLATFORM");
    if (env && *env)
    {
      platform = env;
    }
  }
  int device = this->DeviceIndex;
  if (device < 0)
  {
    const char* env = std::getenv("SLIM_EGL_DEVICE");
    if (env && *env)
    {
      device = std::atoi(env);
    }
  }

  std::ostringstream reasons;
  std::string why;
  bool ok = false;
  if (platform == "auto" || platform == "device")
  {
    ok = in.TryDevices(device, why);
    if (ok)
    {
      in.ActivePlatform = "device";
    }
    else
    {
      reasons << "device platform: " << why;
    }
  }
  if (!ok && (platform == "auto" || platform == "surfaceless"))
  {
    ok = in.TrySurfaceless(why);
    if (ok)
    {
      in.ActivePlatform = "surfaceless";
    }
    else
    {
      reasons << (reasons.tellp() > 0 ? "; " : "") << "surfaceless platform: " << why;
    }
  }
  if (!ok && (platform == "auto" || platform == "default"))
  {
    ok = in.TryDefault(why);
    if (ok)
    {
      in.ActivePlatform = "default";
    }
    else
    {
      reasons << (reasons.tellp() > 0 ? "; " : "") << "default display: " << why;
    }
  }
  if (!ok && platform != "auto" && platform != "device" && platform != "surfaceless" &&
    platform != "default")
  {
    reasons << "unknown SLIM_EGL_PLATFORM '" << platform << "'";
  }
  if (!ok)
  {
    in.Error = "no EGL context: " + reasons.str();
    in.Failed = true;
    return false;
  }
  in.Failed = false;
  return true;
}

//------------------------------------------------------------------------------
void vtkSLIMEGLRenderWindow::DestroyContext()
{
  auto& in = *this->Internals;
  if (in.Context == EGL_NO_CONTEXT)
  {
    return;
  }
  if (eglGetCurrentContext() == in.Context)
  {
    eglMakeCurrent(in.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  if (in.Surface != EGL_NO_SURFACE)
  {
    eglDestroySurface(in.Display, in.Surface);
  }
  eglDestroyContext(in.Display, in.Context);
  ReleaseDisplay(in.Display);
  in.Display = EGL_NO_DISPLAY;
  in.Context = EGL_NO_CONTEXT;
  in.Surface = EGL_NO_SURFACE;
  in.ActivePlatform.clear();
  in.ActiveDevice = -1;
}

//------------------------------------------------------------------------------
std::string vtkSLIMEGLRenderWindow::GetActivePlatform() const
{
  return this->Internals->ActivePlatform;
}

//------------------------------------------------------------------------------
std::string vtkSLIMEGLRenderWindow::GetPlatformDescription() const
{
  const auto& in = *this->Internals;
  if (in.ActivePlatform == "device")
  {
    return "EGL device " + std::to_string(in.ActiveDevice);
  }
  if (in.ActivePlatform.empty())
  {
    return "none";
  }
  return "EGL " + in.ActivePlatform + " platform";
}

//------------------------------------------------------------------------------
std::string vtkSLIMEGLRenderWindow::GetContextError() const
{
  return this->Internals->Error;
}

//------------------------------------------------------------------------------
void vtkSLIMEGLRenderWindow::Initialize()
{
  if (!this->CreateContext())
  {
    vtkErrorMacro(<< this->Internals->Error);
    return;
  }
  this->MakeCurrent();
  if (!this->Initialized)
  {
    this->OpenGLInit();
  }
}

//------------------------------------------------------------------------------
void vtkSLIMEGLRenderWindow::Finalize()
{
  if (this->Internals->Context != EGL_NO_CONTEXT)
  {
    this->MakeCurrent();
    this->ReleaseGraphicsResources(this);
  }
  this->DestroyContext();
  this->Initialized = false;
}

//------------------------------------------------------------------------------
void vtkSLIMEGLRenderWindow::MakeCurrent()
{
  auto& in = *this->Internals;
  if (in.Context == EGL_NO_CONTEXT)
  {
    if (in.Failed || !this->CreateContext())
    {
      return;
    }
  }
  if (eglGetCurrentContext() != in.Context)
  {
    eglMakeCurrent(in.Display, in.Surface, in.Surface, in.Context);
  }
}

//------------------------------------------------------------------------------
void vtkSLIMEGLRenderWindow::ReleaseCurrent()
{
  auto& in = *this->Internals;
  if (in.Context != EGL_NO_CONTEXT && eglGetCurrentContext() == in.Context)
  {
    eglMakeCurrent(in.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
}

//------------------------------------------------------------------------------
bool vtkSLIMEGLRenderWindow::IsCurrent()
{
  auto& in = *this->Internals;
  return in.Context != EGL_NO_CONTEXT && eglGetCurrentContext() == in.Context;
}

//------------------------------------------------------------------------------
int vtkSLIMEGLRenderWindow::SupportsOpenGL()
{
  if (!this->CreateContext())
  {
    return 0;
  }
  this->MakeCurrent();
  if (!this->Initialized)
  {
    this->OpenGLInit();
  }
  return this->Initialized ? 1 : 0;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkSLIMEGLRenderWindow::IsDirect()
{
  return this->Internals->Context != EGL_NO_CONTEXT ? 1 : 0;
}

//------------------------------------------------------------------------------
void* vtkSLIMEGLRenderWindow::GetGenericContext()
{
  return this->Internals->Context;
}

//------------------------------------------------------------------------------
void* vtkSLIMEGLRenderWindow::GetGenericDisplayId()
{
  return this->Internals->Display;
}

//------------------------------------------------------------------------------
void vtkSLIMEGLRenderWindow::OpenGLInit()
{
  // vtkGenericOpenGLRenderWindow::Render() initializes before it makes the context
  // current (it expects an external context); ours may not exist yet, e.g. after
  // Finalize().
  this->MakeCurrent();
  if (!this->IsCurrent())
  {
    vtkErrorMacro(<< this->Internals->Error);
    return;
  }
  this->Superclass::OpenGLInit();
}

//------------------------------------------------------------------------------
void vtkSLIMEGLRenderWindow::OpenGLInitContext()
{
  this->ContextCreationTime.Modified();
  if (this->Initialized)
  {
    return;
  }
  const GLenum result = glewInit();
  // Debian's GLEW initializes GL first, then fails on the missing GLX display.
  if (result != GLEW_OK && result != GLEW_ERROR_NO_GLX_DISPLAY)
  {
    vtkErrorMacro("GLEW could not be initialized on the EGL context: "
      << reinterpret_cast<const char*>(glewGetErrorString(result)));
    return;
  }
  if (!GLEW_VERSION_3_2)
  {
    vtkErrorMacro("The EGL context does not provide OpenGL 3.2 or later.");
    return;
  }
  this->GlewInitValid = true;
  this->Initialized = true;
  GLfloat range[2] = { 1.0f, 1.0f };
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
  this->MaximumHardwareLineWidth = (glGetError() == GL_NO_ERROR) ? range[1] : 1.0f;
}

//------------------------------------------------------------------------------
int vtkSLIMEGLRenderWindow::GetColorBufferSizes(int* rgba)
{
  vtkOpenGLFramebufferObject* fbo = this->GetRenderFramebuffer();
  if (!rgba || !this->Initialized || !fbo || fbo->GetFBOIndex() == 0)
  {
    return this->Superclass::GetColorBufferSizes(rgba);
  }
  this->MakeCurrent();
  vtkOpenGLState* ostate = this->GetState();
  ostate->PushDrawFramebufferBinding();
  fbo->Bind(GL_DRAW_FRAMEBUFFER);
  fbo->ActivateDrawBuffer(0);
  const int bits = this->Superclass::GetColorBufferSizes(rgba);
  ostate->PopDrawFramebufferBinding();
  return bits;
}

//------------------------------------------------------------------------------
const char* vtkSLIMEGLRenderWindow::ReportCapabilities()
{
  this->MakeCurrent();
  if (!this->IsCurrent())
  {
    this->Capabilities = "no EGL context: " + this->Internals->Error + "\n";
    return this->Capabilities.c_str();
  }
  std::ostringstream s;
  EGLDisplay dpy = this->Internals->Display;
  s << "EGL vendor:  " << eglQueryString(dpy, EGL_VENDOR) << "\n"
    << "EGL version: " << eglQueryString(dpy, EGL_VERSION) << "\n"
    << "EGL platform: " << this->GetPlatformDescription() << "\n";
  const char* vendor = reinterpret_cast<const char*>(glGetString(GL_VENDOR));
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  s << "OpenGL vendor string:  " << (vendor ? vendor : "?") << "\n"
    << "OpenGL renderer string:  " << (renderer ? renderer : "?") << "\n"
    << "OpenGL version string:  " << (version ? version : "?") << "\n";
  this->Capabilities = s.str();
  return this->Capabilities.c_str();
}

//------------------------------------------------------------------------------
void vtkSLIMEGLRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Platform: " << this->Platform << "\n";
  os << indent << "DeviceIndex: " << this->DeviceIndex << "\n";
  os << indent << "ActivePlatform: " << this->GetPlatformDescription() << "\n";
  os << indent << "ContextError: " << this->Internals->Error << "\n";
}
