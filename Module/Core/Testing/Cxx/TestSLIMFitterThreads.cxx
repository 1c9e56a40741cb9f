// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMFitter is deterministic: the output is bit-identical for 1 and 2 threads and
// for every vtkSMPTools backend available, and so are the reported errors.
#include "vtkSLIMFitter.h"

#include "slimFitTestShapes.h"
#include "slimTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkSMPTools.h"

#include <cstring>
#include <iostream>
#include <string>

namespace
{
using slimtest::Expect;

bool SameBits(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b || a->GetDataType() != b->GetDataType() ||
    a->GetNumberOfTuples() != b->GetNumberOfTuples() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents())
  {
    return false;
  }
  const size_t bytes = static_cast<size_t>(a->GetNumberOfValues()) * a->GetDataTypeSize();
  return std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0), bytes) == 0;
}

struct Run
{
  vtkSmartPointer<vtkPolyData> Tree;
  double RMS = 0;
  double Max = 0;
};

Run Fit(vtkPolyData* cloud, const char* backend, int threads)
{
  Expect(vtkSMPTools::SetBackend(backend), std::string("backend ") + backend);
  vtkSMPTools::Initialize(threads);
  vtkNew<vtkSLIMFitter> fitter;
  fitter->SetInputData(cloud);
  fitter->SetTolerance(3e-4);
  fitter->SetMaximumFitPoints(512); // exercise the subsampled fits of coarse balls
  fitter->Update();
  Run r;
  r.Tree = fitter->GetOutput();
  r.RMS = fitter->GetBlendedRMSError();
  r.Max = fitter->GetBlendedMaximumError();
  std::cout << backend << " x " << vtkSMPTools::GetEstimatedNumberOfThreads() << ": "
            << r.Tree->GetNumberOfPoints() << " nodes, RMS " << r.RMS << "\n";
  return r;
}

void Compare(const Run& a, const Run& b, const std::string& what)
{
  Expect(a.Tree->GetNumberOfPoints() > 100, what + ": a real tree");
  Expect(SameBits(a.Tree->GetPoints()->GetData(), b.Tree->GetPoints()->GetData()),
    what + ": identical centres");
  const char* arrays[] = {
    "Radius", "Coefficients", "Parent", "Level", "FirstChild", "ChildCount", "Error"
  };
  for (const char* name : arrays)
  {
    Expect(SameBits(a.Tree->GetPointData()->GetArray(name), b.Tree->GetPointData()->GetArray(name)),
      what + ": identical " + name);
  }
  Expect(a.RMS == b.RMS && a.Max == b.Max, what + ": identical blended errors");
}
} // namespace

int TestSLIMFitterThreads(int, char*[])
{
  auto cloud = slimfittest::Shape::MakeTorus().Cloud(30000, 21);
  const std::string initial = vtkSMPTools::GetBackend();
  const Run sequential = Fit(cloud, "Sequential", 1);
  const Run stdOne = Fit(cloud, "STDThread", 1);
  const Run stdTwo = Fit(cloud, "STDThread", 2);
  Compare(sequential, stdOne, "Sequential vs STDThread x1");
  Compare(sequential, stdTwo, "Sequential vs STDThread x2");
  if (vtkSMPTools::SetBackend("TBB"))
  {
    const Run tbbTwo = Fit(cloud, "TBB", 2);
    Compare(sequential, tbbTwo, "Sequential vs TBB x2");
  }
  vtkSMPTools::SetBackend(initial.c_str());
  vtkSMPTools::Initialize(0);
  return slimtest::ExitCode();
}
