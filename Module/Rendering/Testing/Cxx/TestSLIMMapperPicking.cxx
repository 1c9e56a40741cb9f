// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Picking a SLIM surface with VTK's pickers: vtkPropPicker (hardware selection through
// the resolve pass) finds the SLIM actor and its surface point, or the polygonal actor in
// front of it, or nothing; vtkWorldPointPicker reads the depth the resolve pass wrote.
#include "vtkSLIMMapper.h"

#include "slimTestRendering.h"
#include "slimTestTrees.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkMath.h"
#include "vtkPolyDataMapper.h"
#include "vtkPropPicker.h"
#include "vtkRenderer.h"
#include "vtkWorldPointPicker.h"

#include <cmath>
#include <iostream>

namespace
{
int failures = 0;
void Expect(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok: " : "FAILED: ") << what << std::endl;
  failures += ok ? 0 : 1;
}
} // namespace

int TestSLIMMapperPicking(int, char*[])
{
  auto renWin = slimtest::MakeWindow(200, 200);
  if (!renWin)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkRenderer> renderer;
  renWin->AddRenderer(renderer);
  vtkNew<vtkSLIMMapper> mapper;
  mapper->SetInputData(slimtest::SphereTree(0, 0, 0, 1.0, 1.2));
  vtkNew<vtkActor> sphere;
  sphere->SetMapper(mapper);
  renderer->AddActor(sphere);
  // A small cube in front of the sphere's lower left.
  vtkNew<vtkCubeSource> cubeSource;
  cubeSource->SetCenter(-0.5, -0.5, 1.5);
  cubeSource->SetXLength(0.4);
  cubeSource->SetYLength(0.4);
  cubeSource->SetZLength(0.4);
  vtkNew<vtkPolyDataMapper> cubeMapper;
  cubeMapper->SetInputConnection(cubeSource->GetOutputPort());
  vtkNew<vtkActor> cube;
  cube->SetMapper(cubeMapper);
  renderer->AddActor(cube);
  renderer->GetActiveCamera()->SetPosition(0, 0, 6);
  renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
  renderer->ResetCameraClippingRange();
  renWin->Render();

  vtkNew<vtkPropPicker> picker;
  const int hitCentre = picker->Pick(100, 100, 0, renderer);
  double p[3];
  picker->GetPickPosition(p);
  Expect(hitCentre && picker->GetActor() == sphere, "the centre pixel picks the SLIM actor");
  Expect(std::abs(vtkMath::Norm(p) - 1.0) < 0.01,
    "the picked point lies on the sphere (|p| = " + std::to_string(vtkMath::Norm(p)) + ")");
  // The cube's centre projects to about (100 - 0.5/4.5 * 100 / tan(15 deg)) = 59 px.
  const int hitCube = picker->Pick(60, 60, 0, renderer);
  Expect(hitCube && picker->GetActor() == cube, "the cube in front is picked over the surface");
  const int hitCorner = picker->Pick(3, 197, 0, renderer);
  Expect(!hitCorner && !picker->GetActor(), "nothing is picked in an empty corner");

  vtkNew<vtkWorldPointPicker> worldPicker;
  worldPicker->Pick(120, 110, 0, renderer);
  worldPicker->GetPickPosition(p);
  Expect(std::abs(vtkMath::Norm(p) - 1.0) < 0.01,
    "vtkWorldPointPicker reads the surface depth (|p| = " + std::to_string(vtkMath::Norm(p)) + ")");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
