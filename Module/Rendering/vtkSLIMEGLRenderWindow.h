// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMEGLRenderWindow
 * @brief   Headless OpenGL render window on an EGL context (no X server).
 *
 * Debian 12's VTK 9.1 is built for X only (no vtkEGLRenderWindow) and its GLEW is
 * GLX-based. This window creates its own EGL context (desktop OpenGL, core profile
 * >= 3.2) and renders into VTK's own framebuffer objects, so no EGL surface is needed:
 * the context is made current without a surface (EGL_KHR_surfaceless_context) or, when
 * that extension is missing, with a small pbuffer. Sizes up to the GL limits
 * (4096x4096 and more) and resizing work because VTK sizes its framebuffers itself.
 *
 * Display selection, in order (override with SetPlatform() or env `SLIM_EGL_PLATFORM`
 * = `device`, `surfaceless` or `default`):
 *  1. an EGL device (EGL_EXT_platform_device; the NVIDIA driver's headless path);
 *     `SLIM_EGL_DEVICE` or SetDeviceIndex() picks one, default the first that works;
 *  2. Mesa's surfaceless platform (EGL_MESA_platform_surfaceless, llvmpipe here);
 *  3. EGL_DEFAULT_DISPLAY.
 *
 * OpenGLInitContext() accepts glewInit()'s GLEW_ERROR_NO_GLX_DISPLAY: GLEW has loaded
 * every GL entry point before it fails to find a GLX display.
 *
 * @warning One window owns one context; use it from the thread that created it.
 * @sa vtkSLIMRenderWindowFactory vtkGenericOpenGLRenderWindow
 */
#ifndef vtkSLIMEGLRenderWindow_h
#define vtkSLIMEGLRenderWindow_h

#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkSLIMRenderingModule.h" // For export macro

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class VTKSLIMRENDERING_EXPORT vtkSLIMEGLRenderWindow : public vtkGenericOpenGLRenderWindow
{
public:
  static vtkSLIMEGLRenderWindow* New();
  vtkTypeMacro(vtkSLIMEGLRenderWindow, vtkGenericOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * EGL platform to use: "auto" (default: device, then surfaceless, then default),
   * "device", "surfaceless" or "default". The environment variable SLIM_EGL_PLATFORM
   * overrides "auto". Takes effect when the context is created.
   */
  void SetPlatform(const std::string& platform);
  std::string GetPlatform() const { return this->Platform; }
  ///@}

  ///@{
  /**
   * Index of the EGL device for the "device" platform; -1 (default) picks the first
   * device that gives a working context. The environment variable SLIM_EGL_DEVICE
   * overrides -1.
   */
  vtkSetMacro(DeviceIndex, int);
  vtkGetMacro(DeviceIndex, int);
  ///@}

  /**
   * Create the EGL context now (it is otherwise created on first use). Returns false,
   * with the reason in GetContextError(), if no EGL context could be created.
   */
  bool CreateContext();

  /**
   * Platform actually used ("device", "surfaceless", "default"), empty before the
   * context exists; with the device index for "device" in GetPlatformDescription().
   */
  std::string GetActivePlatform() const;
  std::string GetPlatformDescription() const;

  /** Why the last context creation failed (empty if it did not). */
  std::string GetContextError() const;

  ///@{
  /** vtkRenderWindow API implemented on the EGL context. */
  void Initialize() override;
  void Finalize() override;
  void MakeCurrent() override;
  void ReleaseCurrent() override;
  bool IsCurrent() override;
  int SupportsOpenGL() override;
  vtkTypeBool IsDirect() override;
  void* GetGenericContext() override;
  void* GetGenericDisplayId() override;
  const char* ReportCapabilities() override;
  ///@}

  /**
   * Bit depths of VTK's render framebuffer (what this window renders into): there is no
   * default framebuffer to ask, and vtkHardwareSelector (prop picking) refuses a window
   * that reports 0 bits.
   */
  int GetColorBufferSizes(int* rgba) override;

protected:
  vtkSLIMEGLRenderWindow();
  ~vtkSLIMEGLRenderWindow() override;

  /** Creates the context if needed and makes it current before VTK's initialization. */
  void OpenGLInit() override;

  /** Like the base, but GLEW_ERROR_NO_GLX_DISPLAY counts as success (see class doc). */
  void OpenGLInitContext() override;

  void DestroyContext();

  std::string Platform = "auto";
  int DeviceIndex = -1;

private:
  vtkSLIMEGLRenderWindow(const vtkSLIMEGLRenderWindow&) = delete;
  void operator=(const vtkSLIMEGLRenderWindow&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
  std::string Capabilities;
};

#endif
