// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMMapper draws a node as a point sprite when its billboard fits the largest point
// size and as a quad otherwise (MaximumPointSpriteSize). The picture must not depend on
// the kind: all quads, all points and a mix give the same image, at a distance and in a
// close-up whose nodes exceed any point sprite. Switching the blend mode and back gives
// the same image again, and the actor's face culling changes nothing.
#include "vtkSLIMMapper.h"

#include "slimSyntheticTrees.h"
#include "slimTestRendering.h"
#include "slimTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <iostream>

namespace
{
using slimtest::Expect;
const unsigned char Background[3] = { 26, 26, 38 };
} // namespace

int TestSLIMMapperBillboardKinds(int, char*[])
{
  slimtest::Verbose() = true; // "ok: ..." for every check
  auto renWin = slimtest::MakeWindow(300, 300);
  if (!renWin)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(Background[0] / 255.0, Background[1] / 255.0, Background[2] / 255.0);
  renWin->AddRenderer(renderer);
  vtkNew<vtkSLIMMapper> mapper;
  mapper->SetInputData(slimtest::TorusPatchTree(1.0, 0.35, 48, 16, 1, 1));
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.75, 0.45);
  renderer->AddActor(actor);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(40);
  renderer->ResetCameraClippingRange();

  auto renderWith = [&](double maximumPointSize)
  {
    mapper->SetMaximumPointSpriteSize(maximumPointSize);
    renWin->Render();
    return slimtest::Grab(renWin);
  };
  for (const char* view : { "whole torus", "close-up" })
  {
    if (std::string(view) == "close-up")
    {
      // Nodes several hundred pixels wide: quads even where point sprites are large.
      renderer->GetActiveCamera()->Dolly(8.0);
      renderer->ResetCameraClippingRange();
    }
    auto quads = renderWith(1.0);
    auto points = renderWith(0.0);
    auto mixed = renderWith(12.0);
    const vtkIdType covered = slimtest::CountNot(quads, Background);
    Expect(covered > 5000,
      std::string(view) + ": the surface covers " + std::to_string(covered) + " pixels");
    const int pointsDiff = slimtest::MaxDifference(quads, points);
    Expect(pointsDiff == 0,
      std::string(view) + ": point sprites (default) = quads (max difference " +
        std::to_string(pointsDiff) + ")");
    // Mixed kinds change the order of the additive blend: rounding only.
    const int mixedDiff = slimtest::MaxDifference(quads, mixed);
    Expect(mixedDiff >= 0 && mixedDiff <= 2,
      std::string(view) + ": mixed point sprites and quads = quads (max difference " +
        std::to_string(mixedDiff) + ")");
  }

  // Switching the blend mode rebuilds the programs and targets, and back again gives the
  // same picture.
  auto hits = renderWith(0.0);
  mapper->SetBlendModeToFunctions();
  auto functions = renderWith(0.0);
  mapper->FunctionBlendRefinementOn();
  auto refined = renderWith(0.0);
  auto refinedQuads = renderWith(1.0);
  renWin->SetSize(200, 150); // targets resized, refinement target included
  renderWith(0.0);
  renWin->SetSize(300, 300);
  auto refinedAgain = renderWith(0.0);
  mapper->ReleaseGraphicsResources(renWin); // the refinement's target and program too
  auto refinedReleased = renderWith(0.0);
  Expect(slimtest::CountNot(refined, Background) > 5000 &&
      slimtest::MaxDifference(refined, refinedQuads) == 0 &&
      slimtest::MaxDifference(refined, refinedAgain) == 0 &&
      slimtest::MaxDifference(refined, refinedReleased) == 0,
    "the refined function blend: the same picture with quads, after a resize and after "
    "releasing the mapper's graphics resources");
  mapper->FunctionBlendRefinementOff();
  mapper->SetBlendModeToHits();
  auto hitsAgain = renderWith(0.0);
  const vtkIdType coveredFunctions = slimtest::CountNot(functions, Background);
  Expect(coveredFunctions > 5000 && slimtest::MaxDifference(hits, functions) > 0,
    "the function blend draws the surface (" + std::to_string(coveredFunctions) +
      " pixels), not the same picture as the blend of hits");
  Expect(slimtest::MaxDifference(hits, hitsAgain) == 0, "back to the blend of hits: same picture");

  // The actor's face culling does not apply to billboards (quads included) or the resolve.
  for (const bool front : { false, true })
  {
    actor->GetProperty()->SetFrontfaceCulling(front);
    actor->GetProperty()->SetBackfaceCulling(!front);
    auto culledQuads = renderWith(1.0);
    auto culledPoints = renderWith(0.0);
    Expect(slimtest::MaxDifference(hits, culledQuads) == 0 &&
        slimtest::MaxDifference(hits, culledPoints) == 0,
      std::string(front ? "front" : "back") + "-face culling on the actor: same picture");
  }
  actor->GetProperty()->SetFrontfaceCulling(false);
  actor->GetProperty()->SetBackfaceCulling(false);
  return slimtest::ExitCode();
}
