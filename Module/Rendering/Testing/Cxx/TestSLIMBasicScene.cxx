// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// A shaded sphere and a cube through the backend named by SLIM_GL_BACKEND (egl or x),
// compared with Testing/Data/Baseline/TestSLIMBasicScene.png.
#include "vtkSLIMRenderWindowFactory.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

int TestSLIMBasicScene(int argc, char* argv[])
{
  vtkSmartPointer<vtkRenderWindow> renWin;
  renWin.TakeReference(vtkSLIMRenderWindowFactory::CreateRenderWindow());
  if (!renWin)
  {
    return EXIT_FAILURE; // the factory logged why
  }
  renWin->SetMultiSamples(0);
  renWin->SetSize(300, 300);

  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(32);
  sphere->SetCenter(-0.6, 0.0, 0.0);
  sphere->SetRadius(0.6);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> sphereActor;
  sphereActor->SetMapper(sphereMapper);
  sphereActor->GetProperty()->SetColor(0.9, 0.55, 0.3);
  sphereActor->GetProperty()->SetSpecular(0.4);
  sphereActor->GetProperty()->SetSpecularPower(30);

  vtkNew<vtkCubeSource> cube;
  cube->SetCenter(0.7, 0.0, 0.0);
  cube->SetXLength(0.8);
  cube->SetYLength(0.8);
  cube->SetZLength(0.8);
  vtkNew<vtkPolyDataMapper> cubeMapper;
  cubeMapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> cubeActor;
  cubeActor->SetMapper(cubeMapper);
  cubeActor->GetProperty()->SetColor(0.35, 0.6, 0.9);
  cubeActor->RotateX(30);
  cubeActor->RotateY(40);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(sphereActor);
  renderer->AddActor(cubeActor);
  renderer->SetBackground(0.1, 0.1, 0.15);
  renWin->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(15);
  renderer->ResetCameraClippingRange();
  renWin->Render();

  const int retVal = vtkRegressionTestImageThreshold(renWin, 0.05);
  return !retVal;
}
