// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The original authors' SLIM files through vtkSLIMMapper: the paper's moai
// (moai_0.02.slim2, 5,421 leaves) and pai.slim2t (24,684 leaves), side by side. Skipped
// when ../shared is absent.
#include "vtkSLIMMapper.h"
#include "vtkSLIMReader.h"

#include "slimTestRendering.h"
#include "slimTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderer.h"

int TestSLIMMapperAuthorsModels(int argc, char* argv[])
{
  const std::string moai = slimtest::SharedFile("data/slim/moai_0.02.slim2");
  const std::string pai = slimtest::SharedFile("data/slim/pai.slim2t");
  if (moai.empty() || pai.empty())
  {
    return slimtest::SkipReturnCode;
  }
  auto renWin = slimtest::MakeWindow(400, 250);
  if (!renWin)
  {
    return EXIT_FAILURE;
  }
  const std::string files[2] = { moai, pai };
  const double views[2][2] = { { 30, 10 }, { 40, 30 } }; // azimuth, elevation
  const vtkIdType leaves[2] = { 5421, 24684 };
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkSLIMReader> reader;
    reader->SetFileName(files[i].c_str());
    reader->Update();
    vtkNew<vtkSLIMMapper> mapper;
    mapper->SetInputConnection(reader->GetOutputPort());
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
    renderer->GetActiveCamera()->Azimuth(views[i][0]);
    renderer->GetActiveCamera()->Elevation(views[i][1]);
    renderer->GetActiveCamera()->OrthogonalizeViewUp();
    renderer->GetActiveCamera()->Zoom(1.2);
    renderer->ResetCameraClippingRange();
    renWin->Render();
    if (mapper->GetNumberOfDrawnNodes() != leaves[i])
    {
      std::cerr << files[i] << ": drew " << mapper->GetNumberOfDrawnNodes() << " nodes, expected "
                << leaves[i] << " leaves\n";
      return EXIT_FAILURE;
    }
  }
  const int retVal = vtkRegressionTestImageThreshold(renWin, 0.05);
  return !retVal;
}
