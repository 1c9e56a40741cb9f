// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMMapper inside VTK's level-of-detail machinery:
//  - with a tight desired update rate (as vtkRenderWindowInteractor sets while the user
//    interacts) the LOD threshold rises and fewer nodes are drawn; a still render (the
//    interactor's StillUpdateRate) goes back to the fine threshold and the fine cut;
//  - vtkLODProp3D filled with one mapper per tree depth picks a coarse level for a tiny
//    time budget and the finest for a generous one.
#include "vtkSLIMMapper.h"
#include "vtkSLIMTreeCut.h"

#include "slimSyntheticTrees.h"
#include "slimTestRendering.h"
#include "slimTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkIdList.h"
#include "vtkLODProp3D.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <iostream>

namespace
{
using slimtest::Expect;
} // namespace

int TestSLIMMapperInteractiveLOD(int, char*[])
{
  slimtest::Verbose() = true; // "ok: ..." for every check
  auto renWin = slimtest::MakeWindow(300, 300);
  if (!renWin)
  {
    return EXIT_FAILURE;
  }
  auto tree = slimtest::TorusPatchTree(1.0, 0.35, 40, 16, 2, 4); // 40,960 leaves
  vtkNew<vtkRenderer> renderer;
  renWin->AddRenderer(renderer);
  vtkNew<vtkSLIMMapper> mapper;
  mapper->SetInputData(tree);
  mapper->GetTreeCut()->SetModeToScreenRadius();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(40);
  renderer->ResetCameraClippingRange();

  // Still: the fine threshold.
  renWin->SetDesiredUpdateRate(0.0001);
  renWin->Render();
  renWin->Render();
  const vtkIdType fine = mapper->GetNumberOfDrawnNodes();
  Expect(mapper->GetEffectivePixelThreshold() == mapper->GetTreeCut()->GetPixelThreshold(),
    "still render uses the fine threshold");

  // Interaction with an impossible budget (10000 fps): the threshold rises.
  renWin->SetDesiredUpdateRate(10000.0);
  for (int frame = 0; frame < 12; ++frame)
  {
    renderer->GetActiveCamera()->Azimuth(1.0);
    renWin->Render();
  }
  const vtkIdType coarse = mapper->GetNumberOfDrawnNodes();
  std::cout << "fine cut " << fine << " nodes; interactive cut " << coarse << " nodes at "
            << mapper->GetEffectivePixelThreshold() << " px (last frame "
            << 1000.0 * mapper->GetLastFrameTime() << " ms)\n";
  Expect(mapper->GetLastFrameTime() > 0.0, "the frame time is measured");
  Expect(mapper->GetEffectivePixelThreshold() > mapper->GetTreeCut()->GetPixelThreshold(),
    "interaction raises the threshold");
  Expect(coarse < fine, "interaction draws fewer nodes");

  // Still again.
  renWin->SetDesiredUpdateRate(0.0001);
  renderer->GetActiveCamera()->Azimuth(-12.0);
  renWin->Render();
  Expect(mapper->GetNumberOfDrawnNodes() == fine, "the still render comes back to the fine cut");

  // vtkLODProp3D with one mapper per depth.
  vtkNew<vtkRenderer> lodRenderer;
  renWin->RemoveRenderer(renderer);
  renWin->AddRenderer(lodRenderer);
  vtkNew<vtkLODProp3D> lodProp;
  vtkNew<vtkProperty> property;
  property->SetColor(0.4, 0.8, 0.5);
  vtkNew<vtkIdList> lodIds;
  const int levels = vtkSLIMMapper::AddLevelsToLODProp3D(lodProp, tree, property, lodIds);
  Expect(levels == 4, "one LOD per depth (" + std::to_string(levels) + ")");
  lodRenderer->AddViewProp(lodProp);
  lodRenderer->ResetCamera();
  lodRenderer->GetActiveCamera()->Elevation(40);
  // Far enough that the leaves are sub-pixel: each still costs the rasterizer a block of
  // pixels (16 on llvmpipe), so the levels' times differ by far more than their noise.
  // Close up, every level covers the surface with a similar number of fragments and a
  // software rasterizer takes about the same time for each.
  lodRenderer->GetActiveCamera()->Dolly(0.2);
  lodRenderer->ResetCameraClippingRange();
  lodProp->AutomaticLODSelectionOn();
  // Let it measure every level once (each selected in turn), then choose.
  for (int i = 0; i < levels; ++i)
  {
    lodProp->AutomaticLODSelectionOff();
    lodProp->SetSelectedLODID(static_cast<int>(lodIds->GetId(i)));
    lodRenderer->GetActiveCamera()->Azimuth(0.5);
    renWin->Render();
    renWin->Render();
  }
  for (int i = 0; i < levels; ++i)
  {
    std::cout << "LOD " << lodIds->GetId(i) << " estimated "
              << 1000.0 * lodProp->GetLODEstimatedRenderTime(static_cast<int>(lodIds->GetId(i)))
              << " ms\n";
  }
  lodProp->AutomaticLODSelectionOn();
  renWin->SetDesiredUpdateRate(1e5);
  renWin->Render();
  const int fastId = lodProp->GetLastRenderedLODID();
  renWin->SetDesiredUpdateRate(0.0001);
  renWin->Render();
  const int stillId = lodProp->GetLastRenderedLODID();
  std::cout << "vtkLODProp3D picked LOD " << fastId << " for a tiny budget, " << stillId
            << " for a still render\n";
  Expect(fastId != stillId, "vtkLODProp3D picks different levels for different budgets");
  return slimtest::ExitCode();
}
