// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Level of detail and frustum culling of vtkSLIMMapper:
//  - culling leaves the picture bit-identical when part of the model is off-screen;
//  - at the default pixel threshold the LOD picture differs from the all-leaves picture on
//    at most 1% of the covered pixels for a large tree (163,840 leaves), with far fewer
//    nodes drawn;
//  - the cut follows the camera (zooming in draws more nodes);
//  - the error-guarded cut (vtkSLIMTreeCut::SCREEN_ERROR) is the radius cut without errors and
//  refines
//    nodes whose projected error is too large;
//  - a camera close to, and inside, the support spheres renders without error.
#include "vtkSLIMMapper.h"
#include "vtkSLIMTreeCut.h"

#include "slimSyntheticTrees.h"
#include "slimTestRendering.h"
#include "slimTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSLIMTree.h"
#include "vtk_glew.h"

#include <iostream>

namespace
{
using slimtest::Expect;

const unsigned char Background[3] = { 26, 26, 38 };

// Covered pixels (in either image) whose colour differs by more than `tol` in a channel.
double DifferingFraction(vtkImageData* a, vtkImageData* b, int tol, vtkIdType& covered)
{
  auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  vtkIdType differing = 0;
  covered = 0;
  for (vtkIdType i = 0; i < pa->GetNumberOfTuples(); ++i)
  {
    bool isCovered = false;
    int diff = 0;
    for (int c = 0; c < 3; ++c)
    {
      const int va = pa->GetTypedComponent(i, c);
      const int vb = pb->GetTypedComponent(i, c);
      isCovered = isCovered || std::abs(va - Background[c]) > 2 || std::abs(vb - Background[c]) > 2;
      diff = std::max(diff, std::abs(va - vb));
    }
    covered += isCovered ? 1 : 0;
    differing += (isCovered && diff > tol) ? 1 : 0;
  }
  return covered ? static_cast<double>(differing) / covered : 1.0;
}
} // namespace

int TestSLIMMapperLOD(int, char*[])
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
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.75, 0.45);
  renderer->AddActor(actor);
  // 1. Culling: a torus of 768 patches, zoomed so that about half is off-screen.
  mapper->SetInputData(slimtest::TorusPatchTree(1.0, 0.35, 48, 16, 1, 1));
  vtkNew<vtkCamera> camera1;
  renderer->SetActiveCamera(camera1);
  vtkCamera* camera = camera1;
  renderer->ResetCamera();
  camera->Elevation(50);
  camera->Zoom(2.2);
  camera->SetFocalPoint(1.0, 0.0, 0.0);
  renderer->ResetCameraClippingRange();
  mapper->GetTreeCut()->FrustumCullingOff();
  renWin->Render();
  auto unculled = slimtest::Grab(renWin);
  const vtkIdType drawnUnculled = mapper->GetNumberOfDrawnNodes();
  mapper->GetTreeCut()->FrustumCullingOn();
  renWin->Render();
  auto culled = slimtest::Grab(renWin);
  Expect(mapper->GetNumberOfCulledNodes() > 100,
    "culling removes off-screen nodes (" + std::to_string(mapper->GetNumberOfCulledNodes()) +
      " of " + std::to_string(drawnUnculled) + ")");
  Expect(
    slimtest::MaxDifference(unculled, culled) == 0, "culling leaves the picture bit-identical");

  // 2. A large tree: 5 levels, 163,840 leaves, seen small enough that the leaves are under
  // a pixel. LOD at the default threshold vs leaves.
  mapper->SetInputData(slimtest::TorusPatchTree(1.0, 0.35, 40, 16, 2, 5));
  vtkNew<vtkCamera> camera2;
  renderer->SetActiveCamera(camera2);
  camera = camera2;
  renderer->ResetCamera();
  camera->Elevation(50);
  camera->Zoom(0.6);
  renderer->ResetCameraClippingRange();
  mapper->GetTreeCut()->SetModeToLeaves();
  renWin->Render();
  auto leaves = slimtest::Grab(renWin);
  const vtkIdType leafCount = mapper->GetNumberOfDrawnNodes();
  mapper->GetTreeCut()->SetModeToScreenRadius();
  renWin->Render();
  auto lod = slimtest::Grab(renWin);
  const vtkIdType lodCount = mapper->GetNumberOfDrawnNodes();
  vtkIdType covered = 0;
  const double differing = DifferingFraction(leaves, lod, 16, covered);
  std::cout << "leaves: " << leafCount << " nodes; LOD ("
            << mapper->GetTreeCut()->GetPixelThreshold() << " px): " << lodCount << " nodes, "
            << mapper->GetLastCutTime() << " ms cut; " << 100.0 * differing << "% of " << covered
            << " covered pixels differ\n";
  Expect(leafCount == 163840, "all 163,840 leaves drawn in leaves mode");
  Expect(slimtest::CountPinholes(leaves, Background) == 0,
    "no pinholes among sub-pixel leaves (" +
      std::to_string(slimtest::CountPinholes(leaves, Background)) + ")");
  Expect(lodCount <= leafCount / 3, "the LOD cut is at most a third of the leaves");
  Expect(covered > 5000, "the torus covers the picture");
  Expect(differing <= 0.01, "LOD differs from leaves on <= 1% of the covered pixels");

  // 3. The cut follows the camera: zooming in (the torus still in view) draws more nodes.
  camera->Zoom(1.6);
  renderer->ResetCameraClippingRange();
  renWin->Render();
  const vtkIdType zoomedIn = mapper->GetNumberOfDrawnNodes();
  Expect(zoomedIn > lodCount,
    "zooming in refines the cut (" + std::to_string(zoomedIn) + " nodes vs " +
      std::to_string(lodCount) + ")");
  camera->Zoom(1.0 / 1.6);
  renderer->ResetCameraClippingRange();
  renWin->Render();
  Expect(mapper->GetNumberOfDrawnNodes() == lodCount, "zooming back gives the same cut");

  // 3b. The error-guarded cut: with unknown errors (0) it is the radius cut; with every
  // internal node's error set to its radius, no internal node passes the guard and the
  // leaves are drawn, with the leaves' picture.
  {
    vtkPolyData* tree = vtkPolyData::SafeDownCast(mapper->GetInput());
    vtkDataArray* radius = tree->GetPointData()->GetArray(vtkSLIMTree::RadiusArrayName());
    vtkDataArray* children = tree->GetPointData()->GetArray(vtkSLIMTree::ChildCountArrayName());
    vtkDataArray* error = tree->GetPointData()->GetArray(vtkSLIMTree::ErrorArrayName());
    auto setErrors = [&](bool known)
    {
      for (vtkIdType i = 0; i < tree->GetNumberOfPoints(); ++i)
      {
        const bool inner = children->GetComponent(i, 0) > 0;
        error->SetComponent(i, 0, known && inner ? radius->GetComponent(i, 0) : 0.0);
      }
      error->Modified();
      tree->Modified();
    };
    mapper->GetTreeCut()->SetModeToScreenError();
    setErrors(false);
    renWin->Render();
    Expect(mapper->GetNumberOfDrawnNodes() == lodCount,
      "SCREEN_ERROR with unknown errors draws the radius cut (" +
        std::to_string(mapper->GetNumberOfDrawnNodes()) + " nodes)");
    setErrors(true);
    renWin->Render();
    Expect(mapper->GetNumberOfDrawnNodes() == leafCount,
      "SCREEN_ERROR refines poorly fitted nodes down to the leaves (" +
        std::to_string(mapper->GetNumberOfDrawnNodes()) + " nodes)");
    Expect(slimtest::MaxDifference(leaves, slimtest::Grab(renWin)) == 0,
      "SCREEN_ERROR with every internal node refined gives the leaves' picture");
    mapper->GetTreeCut()->SetModeToScreenRadius();
  }

  // 4. A camera close to the surface, then within the support spheres of the nodes near it.
  while (glGetError() != GL_NO_ERROR)
  {
  }
  camera->SetFocalPoint(1.0, 0.3, 0.0);
  camera->SetPosition(1.0, -0.05, 0.5);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCameraClippingRange();
  renWin->Render();
  auto close = slimtest::Grab(renWin);
  Expect(slimtest::CountNot(close, Background) > 1000, "a close camera sees the surface");
  // 0.012 outside the surface point (1.35, 0, 0), inside the supports of the leaves around
  // it (R = 0.021), looking at it.
  mapper->GetTreeCut()->SetModeToLeaves();
  camera->SetPosition(1.362, 0.0, 0.0);
  camera->SetFocalPoint(1.35, 0.0, 0.0);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCameraClippingRange();
  renWin->Render();
  auto inside = slimtest::Grab(renWin);
  Expect(glGetError() == GL_NO_ERROR, "no GL error with the camera inside the supports");
  Expect(
    slimtest::CountNot(inside, Background) > 1000, "from within the supports, the surface is seen");
  return slimtest::ExitCode();
}
