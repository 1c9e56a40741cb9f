// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMEGLRenderWindow without an X server: context creation, GL version, large
// off-screen sizes, resizing, pixel read-back and re-creation after Finalize().
#include "vtkSLIMEGLRenderWindow.h"
#include "vtkSLIMRenderWindowFactory.h"

#include "vtkNew.h"
#include "vtkOpenGLState.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
bool CheckClearColor(vtkRenderWindow* win, int w, int h, const char* what)
{
  win->SetSize(w, h);
  win->Render();
  const int* size = win->GetSize();
  if (size[0] != w || size[1] != h)
  {
    std::cerr << what << ": size " << size[0] << "x" << size[1] << ", expected " << w << "x" << h
              << "\n";
    return false;
  }
  vtkNew<vtkUnsignedCharArray> pixels;
  win->GetPixelData(0, 0, w - 1, h - 1, 0, pixels);
  if (pixels->GetNumberOfTuples() != static_cast<vtkIdType>(w) * h)
  {
    std::cerr << what << ": read " << pixels->GetNumberOfTuples() << " pixels\n";
    return false;
  }
  // Background is (0.2, 0.4, 0.6): check the corners and the centre.
  const vtkIdType probes[] = { 0,
    w - 1,
    static_cast<vtkIdType>(w) * (h - 1),
    static_cast<vtkIdType>(w) * h - 1,
    static_cast<vtkIdType>(w) * (h / 2) + w / 2 };
  for (vtkIdType p : probes)
  {
    unsigned char rgb[3];
    pixels->GetTypedTuple(p, rgb);
    if (std::abs(rgb[0] - 51) > 1 || std::abs(rgb[1] - 102) > 1 || std::abs(rgb[2] - 153) > 1)
    {
      std::cerr << what << ": pixel " << p << " is (" << int(rgb[0]) << "," << int(rgb[1]) << ","
                << int(rgb[2]) << "), expected the background (51,102,153)\n";
      return false;
    }
  }
  return true;
}
} // namespace

int TestSLIMEGLRenderWindow(int, char*[])
{
  const std::string backend = vtkSLIMRenderWindowFactory::GetDefaultBackend();
  vtkSmartPointer<vtkRenderWindow> win;
  win.TakeReference(vtkSLIMRenderWindowFactory::CreateRenderWindow(backend));
  if (!win)
  {
    return EXIT_FAILURE;
  }
  if (backend == "egl")
  {
    auto* egl = vtkSLIMEGLRenderWindow::SafeDownCast(win);
    if (!egl)
    {
      std::cerr << "egl backend gave a " << win->GetClassName() << "\n";
      return EXIT_FAILURE;
    }
    std::cout << "EGL platform: " << egl->GetPlatformDescription() << "\n";
  }
  win->SetMultiSamples(0);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0.2, 0.4, 0.6);
  win->AddRenderer(ren);

  bool ok = CheckClearColor(win, 64, 48, "small");
  ok = ok && CheckClearColor(win, 4096, 4096, "4096x4096");
  ok = ok && CheckClearColor(win, 300, 200, "shrunk to 300x200");
  std::cout << win->ReportCapabilities();

  // A new context after Finalize() must work too.
  win->Finalize();
  ok = ok && CheckClearColor(win, 120, 90, "after Finalize");

  // Unknown and unavailable backends give clear errors, never a crash.
  std::string why;
  vtkRenderWindow* none = vtkSLIMRenderWindowFactory::CreateRenderWindow("vulkan", why);
  if (none || why.find("unknown OpenGL backend") == std::string::npos)
  {
    std::cerr << "unknown backend not rejected: " << why << "\n";
    ok = false;
  }
  none = vtkSLIMRenderWindowFactory::CreateRenderWindow("osmesa", why);
  if (none)
  {
    none->Delete();
  }
  else if (why.find("OSMesa") == std::string::npos ||
    why.find("Missing GL version") == std::string::npos)
  {
    // The reason measured on Debian's VTK 9.1 (docs/user-guide.md, #16 item 12).
    std::cerr << "osmesa failure does not say why: " << why << "\n";
    ok = false;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
