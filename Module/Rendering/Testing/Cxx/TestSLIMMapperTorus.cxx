// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// A torus of 768 overlapping leaves: blending across node seams. Left: perspective,
// right: parallel projection (two viewports, two cameras).
#include "vtkSLIMMapper.h"

#include "slimSyntheticTrees.h"
#include "slimTestRendering.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderer.h"

int TestSLIMMapperTorus(int argc, char* argv[])
{
  auto renWin = slimtest::MakeWindow(400, 200);
  if (!renWin)
  {
    return EXIT_FAILURE;
  }
  auto tree = slimtest::TorusTree(1.0, 0.35, 48, 16, 0.3);
  vtkNew<vtkSLIMMapper> mapper;
  mapper->SetInputData(tree);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.75, 0.4);
  actor->GetProperty()->SetSpecular(0.3);
  actor->GetProperty()->SetSpecularPower(20);

  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(0.5 * i, 0.0, 0.5 * (i + 1), 1.0);
    renderer->SetBackground(0.1, 0.1, 0.15);
    renderer->AddActor(actor);
    renWin->AddRenderer(renderer);
    renderer->GetActiveCamera()->SetParallelProjection(i == 1);
    renderer->ResetCamera();
    renderer->GetActiveCamera()->Elevation(55);
    renderer->GetActiveCamera()->Zoom(1.3);
    renderer->ResetCameraClippingRange();
  }
  renWin->Render();
  if (mapper->GetNumberOfDrawnNodes() != 48 * 16)
  {
    std::cerr << "drew " << mapper->GetNumberOfDrawnNodes() << " nodes, expected the 768 leaves\n";
    return EXIT_FAILURE;
  }
  const int retVal = vtkRegressionTestImageThreshold(renWin, 0.05);
  return !retVal;
}
