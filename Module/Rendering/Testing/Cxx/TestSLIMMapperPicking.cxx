// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Picking a SLIM surface with VTK's pickers: vtkPropPicker (hardware selection through
// the resolve pass) finds the SLIM actor and its surface point, or the polygonal actor in
// front of it, or nothing; vtkWorldPointPicker reads the depth the resolve pass wrote;
// vtkHardwareSelector's point and cell selections give the node hit first at each pixel
// (checked against the surface point: it lies in that node's support sphere).
#include "vtkSLIMMapper.h"

#include "slimSyntheticTrees.h"
#include "slimTestRendering.h"
#include "slimTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkCullerCollection.h"
#include "vtkDataObject.h"
#include "vtkHardwareSelector.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPropPicker.h"
#include "vtkRenderer.h"
#include "vtkSelection.h"
#include "vtkSelectionNode.h"
#include "vtkWorldPointPicker.h"

#include <cmath>
#include <iostream>

namespace
{
using slimtest::Expect;
} // namespace

int TestSLIMMapperPicking(int, char*[])
{
  slimtest::Verbose() = true; // "ok: ..." for every check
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

  // Node ids by hardware selection, on a tree of 768 nodes.
  renderer->RemoveActor(cube);
  vtkSmartPointer<vtkPolyData> torus = slimtest::TorusPatchTree(1.0, 0.35, 48, 16, 1, 1);
  mapper->SetInputData(torus);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(35);
  renderer->ResetCameraClippingRange();
  renWin->Render();
  vtkNew<vtkImageData> buffers;
  Expect(mapper->GetSurfaceBuffers(buffers), "surface buffers of the torus");
  auto* position = buffers->GetPointData()->GetArray("Position");
  auto* mask = buffers->GetPointData()->GetArray("Mask");
  for (int association :
    { vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataObject::FIELD_ASSOCIATION_CELLS })
  {
    const std::string kind =
      association == vtkDataObject::FIELD_ASSOCIATION_POINTS ? "point" : "cell";
    vtkNew<vtkHardwareSelector> selector;
    selector->SetRenderer(renderer);
    selector->SetFieldAssociation(association);
    selector->SetArea(0, 0, 199, 199);
    if (!selector->CaptureBuffers())
    {
      Expect(false, kind + " selection buffers");
      continue;
    }
    vtkSmartPointer<vtkSelection> selection;
    selection.TakeReference(selector->GenerateSelection());
    vtkIdType selected = 0;
    for (unsigned int i = 0; selection && i < selection->GetNumberOfNodes(); ++i)
    {
      if (selection->GetNode(i)->GetProperties()->Get(vtkSelectionNode::PROP()) == sphere)
      {
        selected = selection->GetNode(i)->GetSelectionList()->GetNumberOfTuples();
      }
    }
    // A visible part of the torus shows a few hundred of its 768 nodes first.
    Expect(selected > 100 && selected < 768,
      kind + " selection of the whole view: " + std::to_string(selected) + " nodes");
    // Pixel by pixel: the node selected there contains the surface point in its support
    // (up to the blend's small shift of the first hit).
    int checked = 0;
    int inside = 0;
    double worst = 0.0;
    for (int y = 20; y < 200; y += 9)
    {
      for (int x = 20; x < 200; x += 9)
      {
        const vtkIdType pixel = static_cast<vtkIdType>(y) * 200 + x;
        if (mask->GetComponent(pixel, 0) == 0)
        {
          continue;
        }
        const unsigned int at[2] = { static_cast<unsigned int>(x), static_cast<unsigned int>(y) };
        vtkHardwareSelector::PixelInformation info = selector->GetPixelInformation(at);
        if (!info.Valid || info.Prop != sphere)
        {
          continue;
        }
        double p[3];
        position->GetTuple(pixel, p);
        double c[3];
        torus->GetPoint(info.AttributeID, c);
        const double r =
          torus->GetPointData()->GetArray("Radius")->GetComponent(info.AttributeID, 0);
        ++checked;
        const double ratio = std::sqrt(vtkMath::Distance2BetweenPoints(p, c)) / r;
        worst = std::max(worst, ratio);
        // The first hit lies in the node's sphere R; the blended point is that hit moved
        // along the ray by the blend, a small fraction of R here.
        inside += ratio <= 1.05 ? 1 : 0;
      }
    }
    selector->ClearBuffers();
    Expect(checked > 50 && inside == checked,
      kind + " ids: the surface point lies in the selected node's support at " +
        std::to_string(inside) + " of " + std::to_string(checked) +
        " pixels (largest |p - c| / R " + std::to_string(worst) + ")");
  }

  // A frame that draws no node (the camera looks away: the mapper culls every node; the
  // renderer's own prop culling is off, or the mapper would not be called at all) gives
  // surface buffers with no hit, not the previous frame's.
  renderer->GetCullers()->RemoveAllItems();
  renderer->GetActiveCamera()->SetPosition(0, 0, 6);
  renderer->GetActiveCamera()->SetFocalPoint(0, 0, 12);
  renderer->GetActiveCamera()->SetViewUp(0, 1, 0);
  renderer->GetActiveCamera()->SetClippingRange(0.1, 10.0);
  renWin->Render();
  vtkNew<vtkImageData> away;
  Expect(mapper->GetNumberOfDrawnNodes() == 0, "no node drawn looking away");
  Expect(mapper->GetSurfaceBuffers(away), "surface buffers of an empty frame");
  auto* awayMask = away->GetPointData()->GetArray("Mask");
  double awayRange[2] = { -1.0, -1.0 };
  if (awayMask && away->GetDimensions()[0] == 200 && away->GetDimensions()[1] == 200)
  {
    awayMask->GetRange(awayRange, 0);
  }
  Expect(awayRange[0] == 0.0 && awayRange[1] == 0.0,
    "an empty frame's surface buffers have the viewport's size and no hit");
  return slimtest::ExitCode();
}
