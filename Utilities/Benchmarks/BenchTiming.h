// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Shared by the VTK benchmarks of Utilities/Benchmarks (header only): wall and process
// CPU time of a call, the file name test, and the connected pieces of a mesh.
#ifndef BenchTiming_h
#define BenchTiming_h

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"
#include "vtkTimerLog.h"

#include <ctime>
#include <functional>
#include <string>

namespace slim
{
namespace bench
{
/// Wall seconds and process CPU seconds (all threads) of one call.
struct Timing
{
  double Wall = 0.0;
  double Cpu = 0.0;
};

inline Timing Time(const std::function<void()>& fn)
{
  vtkNew<vtkTimerLog> timer;
  const std::clock_t c0 = std::clock();
  timer->StartTimer();
  fn();
  timer->StopTimer();
  Timing t;
  t.Wall = timer->GetElapsedTime();
  t.Cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  return t;
}

inline bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// Connected pieces of a mesh (vtkPolyDataConnectivityFilter, all regions).
inline int Pieces(vtkPolyData* mesh)
{
  vtkNew<vtkPolyDataConnectivityFilter> connectivity;
  connectivity->SetInputData(mesh);
  connectivity->SetExtractionModeToAllRegions();
  connectivity->Update();
  return connectivity->GetNumberOfExtractedRegions();
}
}
}

#endif
