// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file slimTestRendering.h
 * @brief Render-window and image helpers for SLIM's rendering tests (tests only).
 */
#ifndef slimTestRendering_h
#define slimTestRendering_h

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkSLIMRenderWindowFactory.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>

namespace slimtest
{
/// A window on the backend named by SLIM_GL_BACKEND (the test harness sets it), no MSAA.
inline vtkSmartPointer<vtkRenderWindow> MakeWindow(int w = 300, int h = 300, int samples = 0)
{
  vtkSmartPointer<vtkRenderWindow> win;
  win.TakeReference(vtkSLIMRenderWindowFactory::CreateRenderWindow());
  if (win)
  {
    win->SetMultiSamples(samples);
    win->SetSize(w, h);
  }
  return win;
}

/// The window's current RGB image.
inline vtkSmartPointer<vtkImageData> Grab(vtkRenderWindow* win)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

/// Largest per-channel difference between two RGB images of the same size (-1 if not).
inline int MaxDifference(vtkImageData* a, vtkImageData* b)
{
  auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  if (!pa || !pb || pa->GetNumberOfValues() != pb->GetNumberOfValues())
  {
    return -1;
  }
  int worst = 0;
  for (vtkIdType i = 0; i < pa->GetNumberOfValues(); ++i)
  {
    worst = std::max(worst, std::abs(int(pa->GetValue(i)) - int(pb->GetValue(i))));
  }
  return worst;
}

/// Number of pixels whose colour differs from `rgb` by more than `tol` in some channel.
inline vtkIdType CountNot(vtkImageData* image, const unsigned char rgb[3], int tol = 2)
{
  auto* p = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  vtkIdType count = 0;
  for (vtkIdType i = 0; p && i < p->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (std::abs(int(p->GetTypedComponent(i, c)) - int(rgb[c])) > tol)
      {
        ++count;
        break;
      }
    }
  }
  return count;
}

/// Number of background pixels (within `tol` of `rgb`) whose four neighbours are all
/// covered: pinholes in a surface.
inline vtkIdType CountPinholes(vtkImageData* image, const unsigned char rgb[3], int tol = 2)
{
  auto* p = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  int dims[3];
  image->GetDimensions(dims);
  if (!p || p->GetNumberOfComponents() < 3 ||
    p->GetNumberOfTuples() != vtkIdType(dims[0]) * dims[1])
  {
    return -1;
  }
  auto background = [&](int x, int y)
  {
    const vtkIdType i = vtkIdType(y) * dims[0] + x;
    for (int c = 0; c < 3; ++c)
    {
      if (std::abs(int(p->GetTypedComponent(i, c)) - int(rgb[c])) > tol)
      {
        return false;
      }
    }
    return true;
  };
  vtkIdType count = 0;
  for (int y = 1; y + 1 < dims[1]; ++y)
  {
    for (int x = 1; x + 1 < dims[0]; ++x)
    {
      count += background(x, y) && !background(x - 1, y) && !background(x + 1, y) &&
        !background(x, y - 1) && !background(x, y + 1);
    }
  }
  return count;
}

/// Resident set size of this process in bytes (Linux), 0 if unknown.
inline long ResidentBytes()
{
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  if (statm >> pages >> resident)
  {
    return resident * 4096L;
  }
  return 0;
}
} // namespace slimtest

#endif
