// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Real scans fitted at test time (vtkSLIMPointCloudReader + vtkSLIMFitter at the default
// tolerance) and ray cast by vtkSLIMMapper: the Stanford bunny (bunny_pts.xyz) and the
// armadillo (armadillo_pts.xyz) from ../shared/data/models, side by side. Skipped when
// ../shared is absent.
#include "vtkSLIMFitter.h"
#include "vtkSLIMMapper.h"
#include "vtkSLIMPointCloudReader.h"

#include "slimTestRendering.h"
#include "slimTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderer.h"
#include "vtkSLIMTree.h"

int TestSLIMMapperFittedScans(int argc, char* argv[])
{
  const std::string bunny = slimtest::SharedFile("data/models/bunny_pts.xyz");
  const std::string armadillo = slimtest::SharedFile("data/models/armadillo_pts.xyz");
  if (bunny.empty() || armadillo.empty())
  {
    return slimtest::SkipReturnCode;
  }
  auto renWin = slimtest::MakeWindow(400, 250);
  if (!renWin)
  {
    return EXIT_FAILURE;
  }
  const std::string files[2] = { bunny, armadillo };
  const double azimuth[2] = { 0, 0 };
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkSLIMPointCloudReader> reader;
    reader->SetFileName(files[i].c_str());
    vtkNew<vtkSLIMFitter> fitter;
    fitter->SetInputConnection(reader->GetOutputPort());
    fitter->Update();
    if (!vtkSLIMTree::IsValid(fitter->GetOutput()) ||
      vtkSLIMTree::GetNumberOfLeaves(fitter->GetOutput()) < 1000)
    {
      std::cerr << files[i] << ": fitting gave no usable tree\n";
      return EXIT_FAILURE;
    }
    vtkNew<vtkSLIMMapper> mapper;
    mapper->SetInputConnection(fitter->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.85, 0.75, 0.6);
    actor->GetProperty()->SetSpecular(0.25);
    actor->GetProperty()->SetSpecularPower(25);
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(0.5 * i, 0.0, 0.5 * (i + 1), 1.0);
    renderer->SetBackground(0.1, 0.1, 0.15);
    renderer->AddActor(actor);
    renWin->AddRenderer(renderer);
    renderer->ResetCamera();
    renderer->GetActiveCamera()->Azimuth(azimuth[i]);
    renderer->GetActiveCamera()->Zoom(1.3);
    renderer->ResetCameraClippingRange();
  }
  renWin->Render();
  const int retVal = vtkRegressionTestImageThreshold(renWin, 0.05);
  return !retVal;
}
