// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMRenderWindowFactory
 * @brief   One way to get an OpenGL render window for a named backend.
 *
 * Backends:
 *  - `egl`: vtkSLIMEGLRenderWindow (headless, no X server), or VTK's own EGL window
 *    where VTK was built with EGL;
 *  - `x`: VTK's X window (vtkXOpenGLRenderWindow); needs a reachable X display
 *    (`xvfb-run` in tests);
 *  - `osmesa`: only where VTK itself was built with OSMesa. Debian's VTK 9.1 is not,
 *    and an OSMesa context cannot serve it (its GL calls go through glvnd, which OSMesa
 *    contexts bypass), so there it fails with a message saying so.
 *
 * The default backend is the environment variable `SLIM_GL_BACKEND` if set, else `x` when
 * `DISPLAY` is set and an X connection opens, else `egl`.
 */
#ifndef vtkSLIMRenderWindowFactory_h
#define vtkSLIMRenderWindowFactory_h

#include "vtkObject.h"
#include "vtkSLIMRenderingModule.h" // For export macro
#include "vtkWrappingHints.h"       // For VTK_NEWINSTANCE

#include <string> // for std::string
#include <vector> // for std::vector

class vtkRenderWindow;

class VTKSLIMRENDERING_EXPORT vtkSLIMRenderWindowFactory : public vtkObject
{
public:
  static vtkSLIMRenderWindowFactory* New();
  vtkTypeMacro(vtkSLIMRenderWindowFactory, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Create an off-screen capable render window for `backend` ("egl", "x", "osmesa";
   * empty or "auto" means GetDefaultBackend()). Returns nullptr and logs an error with
   * the reason when the backend cannot give a working OpenGL context. For "egl" the
   * context is created before returning, so a non-null window is usable.
   */
  VTK_NEWINSTANCE
  static vtkRenderWindow* CreateRenderWindow(const std::string& backend = std::string());

  /** Same, without logging: the reason for a nullptr result goes to `why`. */
  VTK_WRAPEXCLUDE
  static vtkRenderWindow* CreateRenderWindow(const std::string& backend, std::string& why);

  /** The backend CreateRenderWindow("") uses (see class doc). */
  static std::string GetDefaultBackend();

  /** All backend names this build knows, whether or not they work here. */
  static std::vector<std::string> GetBackendNames();

  /**
   * Whether `backend` can give a context here; if not, `why` says why. Cheap for "x"
   * and "osmesa"; creates and destroys a context for "egl".
   */
  VTK_WRAPEXCLUDE
  static bool IsBackendAvailable(const std::string& backend, std::string& why);
  static bool IsBackendAvailable(const std::string& backend);

  /** Canonical name of a backend alias ("x11" -> "x"); empty if unknown. */
  static std::string NormalizeBackendName(const std::string& backend);

  /**
   * Where the default backend is `egl` (no usable X display, or SLIM_GL_BACKEND=egl),
   * make plain `vtkRenderWindow::New()` give the headless EGL window (created off
   * screen, its context made on first render) and `vtkRenderWindowInteractor::New()` a
   * vtkGenericRenderWindowInteractor, through an object factory registered ahead of VTK's
   * X classes, which abort or crash without a display. `import vtkslim` calls it. Returns
   * whether the overrides are in place (idempotent; false where X is the default).
   */
  static bool RegisterHeadlessOverrides();

protected:
  vtkSLIMRenderWindowFactory() = default;
  ~vtkSLIMRenderWindowFactory() override = default;

private:
  vtkSLIMRenderWindowFactory(const vtkSLIMRenderWindowFactory&) = delete;
  void operator=(const vtkSLIMRenderWindowFactory&) = delete;
};

#endif
