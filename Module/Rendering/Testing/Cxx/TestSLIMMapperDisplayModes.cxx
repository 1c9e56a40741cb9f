// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMMapper's inspection display modes on a two-level torus: shaded, normal, depth,
// level (a mixed cut: the roots of one half, the leaves of the other), the support
// spheres and the billboards, one viewport each.
#include "vtkSLIMMapper.h"

#include "slimSyntheticTrees.h"
#include "slimTestRendering.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderer.h"

int TestSLIMMapperDisplayModes(int argc, char* argv[])
{
  auto renWin = slimtest::MakeWindow(450, 300);
  if (!renWin)
  {
    return EXIT_FAILURE;
  }
  auto tree = slimtest::TorusPatchTree(1.0, 0.35, 12, 6, 4, 2);
  // Mixed cut: the level-0 nodes with x < 0, the leaves with x >= 0.
  vtkNew<vtkIdList> mixed;
  vtkDataArray* level = tree->GetPointData()->GetArray("Level");
  vtkDataArray* parent = tree->GetPointData()->GetArray("Parent");
  for (vtkIdType i = 0; i < tree->GetNumberOfPoints(); ++i)
  {
    const vtkIdType top =
      level->GetComponent(i, 0) == 0 ? i : static_cast<vtkIdType>(parent->GetComponent(i, 0));
    const bool left = tree->GetPoint(top)[0] < 0.0;
    if ((left && level->GetComponent(i, 0) == 0) || (!left && level->GetComponent(i, 0) == 1))
    {
      mixed->InsertNextId(i);
    }
  }
  const int modes[6] = { vtkSLIMMapper::SHADED,
    vtkSLIMMapper::NORMAL,
    vtkSLIMMapper::DEPTH,
    vtkSLIMMapper::LEVEL,
    vtkSLIMMapper::SUPPORT_SPHERES,
    vtkSLIMMapper::BILLBOARDS };
  vtkNew<vtkCamera> camera;
  for (int i = 0; i < 6; ++i)
  {
    vtkNew<vtkSLIMMapper> mapper;
    mapper->SetInputData(tree);
    mapper->SetDisplayMode(modes[i]);
    if (modes[i] == vtkSLIMMapper::LEVEL || modes[i] == vtkSLIMMapper::BILLBOARDS)
    {
      mapper->SetNodeIds(mixed);
    }
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.9, 0.75, 0.45);
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport((i % 3) / 3.0, (i / 3) / 2.0, (i % 3 + 1) / 3.0, (i / 3 + 1) / 2.0);
    renderer->SetBackground(0.1, 0.1, 0.15);
    renderer->AddActor(actor);
    renderer->SetActiveCamera(camera);
    renWin->AddRenderer(renderer);
    if (i == 0)
    {
      renderer->ResetCamera();
      camera->Elevation(55);
      camera->Zoom(1.3);
      renderer->ResetCameraClippingRange();
    }
  }
  renWin->Render();
  const int retVal = vtkRegressionTestImageThreshold(renWin, 0.05);
  return !retVal;
}
