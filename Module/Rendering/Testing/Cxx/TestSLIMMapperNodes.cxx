// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// One-node trees through vtkSLIMMapper: a sphere, an ellipsoid and a tilted plane patch
// (a linear node, clipped by its support sphere), each its own actor.
#include "vtkSLIMMapper.h"

#include "slimSyntheticTrees.h"
#include "slimTestRendering.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderer.h"

int TestSLIMMapperNodes(int argc, char* argv[])
{
  auto renWin = slimtest::MakeWindow(360, 200);
  if (!renWin)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.15);
  renWin->AddRenderer(renderer);

  const double normal[3] = { 0.3, 1.0, 0.6 };
  vtkSmartPointer<vtkPolyData> trees[3] = { slimtest::SphereTree(-2.2, 0, 0, 0.8, 1.0),
    slimtest::EllipsoidTree(0, 0, 0, 0.5, 0.9, 0.6, 1.0),
    slimtest::PlaneTree(2.2, 0, 0, normal, 0.9) };
  const double colors[3][3] = { { 0.9, 0.55, 0.3 }, { 0.4, 0.8, 0.4 }, { 0.35, 0.6, 0.9 } };
  for (int i = 0; i < 3; ++i)
  {
    vtkNew<vtkSLIMMapper> mapper;
    mapper->SetInputData(trees[i]);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(colors[i][0], colors[i][1], colors[i][2]);
    actor->GetProperty()->SetSpecular(0.4);
    actor->GetProperty()->SetSpecularPower(30);
    renderer->AddActor(actor);
  }
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(20);
  renderer->GetActiveCamera()->Zoom(1.5);
  renderer->ResetCameraClippingRange();
  renWin->Render();

  const int retVal = vtkRegressionTestImageThreshold(renWin, 0.05);
  return !retVal;
}
