// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMFitter's sharp nodes on the shared CAD parts (../shared/data/models: fandisk,
// block, casting, featuretype, counter; skipped when absent), read as `slim fit` reads
// them. Per part, with sharp nodes and without, side by side: the blended RMS and largest
// Taubin distance of the points, the fit time. Sharp nodes must lower the RMS error on
// every part; where the largest error still exceeds the tolerance, the fitter must say
// where (a point above it, the worst point inside the bounds) and why (a diagnosis).
#include "vtkSLIMFitter.h"
#include "vtkSLIMPointCloudReader.h"
#include "vtkSLIMTree.h"

#include "slimTestUtilities.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <chrono>
#include <iostream>
#include <string>

namespace
{
using slimtest::Expect;

struct Result
{
  double RMS = 0, Max = 0, Seconds = 0, Diagonal = 1;
  vtkIdType Nodes = 0, Sharp = 0, Above = 0;
  std::string Cause;
  double Worst[3] = { 0, 0, 0 };
};

Result FitOnce(vtkPolyData* cloud, bool sharp)
{
  vtkNew<vtkSLIMFitter> fitter;
  fitter->SetInputData(cloud);
  fitter->SetSharpFeatures(sharp);
  const auto start = std::chrono::steady_clock::now();
  fitter->Update();
  Result r;
  r.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.Diagonal = fitter->GetBoundingBoxDiagonal();
  r.RMS = fitter->GetBlendedRMSError() / r.Diagonal;
  r.Max = fitter->GetBlendedMaximumError() / r.Diagonal;
  r.Nodes = fitter->GetNumberOfNodes();
  r.Sharp = fitter->GetNumberOfSharpNodes();
  r.Above = fitter->GetBlendedPointsAboveTolerance();
  r.Cause = fitter->GetBlendedWorstPointCause();
  fitter->GetBlendedWorstPoint(r.Worst);
  Expect(vtkSLIMTree::IsValid(fitter->GetOutput()), "valid tree");
  return r;
}
} // namespace

int TestSLIMFitterSharpModels(int, char*[])
{
  int found = 0;
  for (const char* name :
    { "fandisk.obj", "block.off", "casting.off", "featuretype.stl", "counter.stl" })
  {
    const std::string path = slimtest::SharedFile(std::string("data/models/") + name);
    if (path.empty())
    {
      continue;
    }
    ++found;
    vtkNew<vtkSLIMPointCloudReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkPolyData* cloud = reader->GetOutput();
    Expect(cloud->GetNumberOfPoints() > 1000, std::string(name) + ": read");
    const Result smooth = FitOnce(cloud, false);
    const Result sharp = FitOnce(cloud, true);
    std::cout << name << " (" << cloud->GetNumberOfPoints() << " points), tolerance 1e-3:"
              << " smooth RMS " << smooth.RMS << " max " << smooth.Max << ", " << smooth.Nodes
              << " nodes, " << smooth.Seconds << " s; sharp RMS " << sharp.RMS << " max "
              << sharp.Max << ", " << sharp.Nodes << " nodes (" << sharp.Sharp << " sharp), "
              << sharp.Seconds << " s (x" << sharp.Seconds / smooth.Seconds << ")\n";
    Expect(sharp.Sharp > 0, std::string(name) + ": sharp nodes");
    Expect(sharp.RMS < smooth.RMS, std::string(name) + ": sharp nodes lower the RMS error");
    if (sharp.Max > 1e-3)
    {
      std::cout << "  above the tolerance: " << sharp.Above << " points, the worst at ("
                << sharp.Worst[0] << ", " << sharp.Worst[1] << ", " << sharp.Worst[2]
                << "): " << sharp.Cause << "\n";
      Expect(sharp.Above > 0 && !sharp.Cause.empty(),
        std::string(name) + ": the fit says where and why it misses the tolerance");
    }
  }
  if (found == 0)
  {
    std::cout << "SKIP: none of the shared CAD parts is present\n";
    return slimtest::SkipReturnCode;
  }
  return slimtest::ExitCode();
}
