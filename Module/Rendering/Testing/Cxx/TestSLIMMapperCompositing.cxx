// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// A SLIM sphere cut by a polygonal plane and a cube: the resolve pass writes depth, so the
// result does not depend on the actor order. Left viewport: SLIM actor first; right:
// polygonal actors first. Both halves must be identical, and match the baseline.
#include "vtkSLIMMapper.h"

#include "slimSyntheticTrees.h"
#include "slimTestRendering.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkExtractVOI.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderer.h"

int TestSLIMMapperCompositing(int argc, char* argv[])
{
  auto renWin = slimtest::MakeWindow(400, 200);
  if (!renWin)
  {
    return EXIT_FAILURE;
  }
  auto tree = slimtest::SphereTree(0, 0, 0, 1.0, 1.2);
  vtkNew<vtkSLIMMapper> slimMapper;
  slimMapper->SetInputData(tree);
  vtkNew<vtkActor> slimActor;
  slimActor->SetMapper(slimMapper);
  slimActor->GetProperty()->SetColor(0.9, 0.55, 0.3);

  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-1.6, -1.6, 0.2);
  plane->SetPoint1(1.6, -1.6, 0.2);
  plane->SetPoint2(-1.6, 1.6, -0.3);
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> planeActor;
  planeActor->SetMapper(planeMapper);
  planeActor->GetProperty()->SetColor(0.35, 0.6, 0.9);

  vtkNew<vtkCubeSource> cube;
  cube->SetCenter(0.9, 0.6, 0.5);
  cube->SetXLength(0.7);
  cube->SetYLength(0.7);
  cube->SetZLength(0.7);
  vtkNew<vtkPolyDataMapper> cubeMapper;
  cubeMapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> cubeActor;
  cubeActor->SetMapper(cubeMapper);
  cubeActor->GetProperty()->SetColor(0.5, 0.85, 0.5);

  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(0.5 * i, 0.0, 0.5 * (i + 1), 1.0);
    renderer->SetBackground(0.1, 0.1, 0.15);
    if (i == 0)
    {
      renderer->AddActor(slimActor);
    }
    renderer->AddActor(planeActor);
    renderer->AddActor(cubeActor);
    if (i == 1)
    {
      renderer->AddActor(slimActor);
    }
    renWin->AddRenderer(renderer);
    renderer->GetActiveCamera()->SetPosition(1.5, 2.0, 5.0);
    renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
    renderer->ResetCameraClippingRange();
  }
  renWin->Render();

  auto image = slimtest::Grab(renWin);
  vtkNew<vtkExtractVOI> left;
  left->SetInputData(image);
  left->SetVOI(0, 199, 0, 199, 0, 0);
  left->Update();
  vtkNew<vtkExtractVOI> right;
  right->SetInputData(image);
  right->SetVOI(200, 399, 0, 199, 0, 0);
  right->Update();
  vtkNew<vtkImageData> l, r;
  l->DeepCopy(left->GetOutput());
  r->DeepCopy(right->GetOutput());
  l->SetOrigin(0, 0, 0);
  r->SetOrigin(0, 0, 0);
  const int diff = slimtest::MaxDifference(l, r);
  if (diff != 0)
  {
    std::cerr << "actor order changes the picture: max channel difference " << diff << "\n";
    return EXIT_FAILURE;
  }
  const int retVal = vtkRegressionTestImageThreshold(renWin, 0.05);
  return !retVal;
}
