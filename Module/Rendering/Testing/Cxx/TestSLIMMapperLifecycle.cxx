// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMMapper over a window's life: resizes, released graphics resources, a new
// context, several SLIM actors, a multisampled window, 500 frames without GL errors or
// memory growth, GL state left as found, bad input rejected without a crash.
#include "vtkSLIMMapper.h"
#include "vtkSLIMTreeCut.h"

#include "slimSyntheticTrees.h"
#include "slimTestRendering.h"
#include "slimTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkIdList.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtk_glew.h"

#include <algorithm>
#include <iostream>

namespace
{
using slimtest::Expect;

const unsigned char Background[3] = { 26, 26, 38 };

// A vtkSLIMMapper that shows which vertex buffer holds an attribute.
class SharingProbe : public vtkSLIMMapper
{
public:
  static SharingProbe* New();
  vtkTypeMacro(SharingProbe, vtkSLIMMapper);
  vtkOpenGLVertexBufferObject* Buffer(const char* attribute)
  {
    return this->VBOs->GetVBO(attribute);
  }
};
vtkStandardNewMacro(SharingProbe);
}

int TestSLIMMapperLifecycle(int, char*[])
{
  auto renWin = slimtest::MakeWindow(300, 300);
  if (!renWin)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(Background[0] / 255.0, Background[1] / 255.0, Background[2] / 255.0);
  renWin->AddRenderer(renderer);

  // Two SLIM actors sharing nothing.
  vtkNew<vtkSLIMMapper> torusMapper;
  torusMapper->SetInputData(slimtest::TorusTree(1.0, 0.35, 48, 16, 0.3));
  vtkNew<vtkActor> torus;
  torus->SetMapper(torusMapper);
  vtkNew<vtkSLIMMapper> sphereMapper;
  sphereMapper->SetInputData(slimtest::SphereTree(0, 0, 0, 0.4, 0.5));
  vtkNew<vtkActor> sphere;
  sphere->SetMapper(sphereMapper);
  sphere->GetProperty()->SetColor(0.3, 0.6, 0.9);
  renderer->AddActor(torus);
  renderer->AddActor(sphere);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(40);
  renderer->ResetCameraClippingRange();

  renWin->Render();
  auto reference = slimtest::Grab(renWin);
  const vtkIdType covered = slimtest::CountNot(reference, Background);
  Expect(covered > 10000, "the surfaces cover the picture (" + std::to_string(covered) + " px)");
  Expect(glGetError() == GL_NO_ERROR, "no GL error after the first frame");

  // GL state is left as VTK's cache knows it (blend, depth test, the framebuffer).
  auto* ogl = vtkOpenGLRenderWindow::SafeDownCast(renWin);
  {
    GLint drawFbo = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFbo);
    unsigned int cachedDraw = 0, cachedRead = 0;
    ogl->GetState()->GetCurrentDrawFramebufferState(cachedDraw, cachedRead);
    Expect(
      static_cast<unsigned int>(drawFbo) == cachedDraw, "draw framebuffer matches the state cache");
    GLboolean blend = glIsEnabled(GL_BLEND);
    Expect((blend == GL_TRUE) == ogl->GetState()->GetEnumState(GL_BLEND),
      "blend enable matches the state cache");
  }

  // Resize and back.
  renWin->SetSize(200, 150);
  renWin->Render();
  auto small = slimtest::Grab(renWin);
  Expect(small->GetDimensions()[0] == 200 && small->GetDimensions()[1] == 150, "resized grab");
  Expect(slimtest::CountNot(small, Background) > 3000, "surfaces after a resize");
  renWin->SetSize(300, 300);
  renWin->Render();
  Expect(slimtest::MaxDifference(slimtest::Grab(renWin), reference) == 0,
    "same picture after resizing back");

  // Released resources, then a fresh context. VTK 9.1's own X window cannot render again
  // after vtkOpenGLRenderWindow::ReleaseGraphicsResources (its texture-unit manager is left
  // exhausted, even with plain polydata mappers), so there the mappers release theirs.
  if (std::string(renWin->GetClassName()) == "vtkXOpenGLRenderWindow")
  {
    torusMapper->ReleaseGraphicsResources(renWin);
    sphereMapper->ReleaseGraphicsResources(renWin);
  }
  else
  {
    renWin->ReleaseGraphicsResources(renWin);
  }
  renWin->Render();
  Expect(slimtest::MaxDifference(slimtest::Grab(renWin), reference) == 0,
    "same picture after ReleaseGraphicsResources");
  renWin->Finalize();
  renWin->Render();
  Expect(slimtest::MaxDifference(slimtest::Grab(renWin), reference) == 0,
    "same picture in a new context");

  // A multisampled window (as a Qt widget's) gives the same surface.
  {
    auto msaa = slimtest::MakeWindow(300, 300, 4);
    vtkNew<vtkRenderer> ren2;
    ren2->SetBackground(renderer->GetBackground());
    ren2->SetActiveCamera(renderer->GetActiveCamera());
    ren2->AddActor(torus);
    ren2->AddActor(sphere);
    msaa->AddRenderer(ren2);
    msaa->Render();
    auto image = slimtest::Grab(msaa);
    // Silhouettes of the polygon-free SLIM surfaces are per pixel, so only the edge of
    // the background resolve may differ slightly.
    const vtkIdType coveredMsaa = slimtest::CountNot(image, Background);
    Expect(std::abs(coveredMsaa - covered) < covered / 50,
      "MSAA window covers the same pixels (" + std::to_string(coveredMsaa) + " vs " +
        std::to_string(covered) + ")");
  }

  // 500 frames, the camera moving: no GL error, no memory growth (small frames keep the
  // test quick on a software renderer).
  renWin->SetSize(100, 100);
  long rssAfterWarmup = 0;
  bool glError = false;
  bool gpuTimes = true;
  for (int frame = 0; frame < 500; ++frame)
  {
    renderer->GetActiveCamera()->Azimuth(0.72);
    renWin->Render();
    glError = glError || glGetError() != GL_NO_ERROR;
    // TimeToDraw is the GPU frame time every frame (the base class would put its own CPU
    // timing there every 101st frame).
    gpuTimes =
      gpuTimes && torusMapper->GetTimeToDraw() == std::max(torusMapper->GetLastFrameTime(), 1e-6);
    if (frame == 49)
    {
      rssAfterWarmup = slimtest::ResidentBytes();
    }
  }
  const long growth = slimtest::ResidentBytes() - rssAfterWarmup;
  Expect(!glError, "no GL error in 500 frames");
  Expect(gpuTimes, "TimeToDraw is the measured GPU frame time in every frame");
  Expect(growth < 16L * 1024 * 1024,
    "resident memory grew by " + std::to_string(growth / 1024) + " KiB over 450 frames");
  std::cout << "memory growth over 450 frames: " << growth / 1024 << " KiB\n";

  // Node subsets: the roots only, then back to the leaves.
  vtkNew<vtkIdList> roots;
  vtkPolyData* tree = vtkPolyData::SafeDownCast(torusMapper->GetInput());
  for (vtkIdType i = 0; i < tree->GetNumberOfPoints(); ++i)
  {
    if (tree->GetPointData()->GetArray("Parent")->GetComponent(i, 0) < 0)
    {
      roots->InsertNextId(i);
    }
  }
  torusMapper->SetNodeIds(roots);
  renWin->Render();
  Expect(torusMapper->GetNumberOfDrawnNodes() == 48, "48 roots drawn");
  torusMapper->SetNodeIds(nullptr);
  renWin->Render();
  Expect(torusMapper->GetNumberOfDrawnNodes() == 768, "768 leaves drawn again");

  // Not a SLIM tree: an error, nothing drawn, no crash.
  {
    vtkNew<vtkPolyData> bogus;
    vtkNew<vtkPoints> pts;
    pts->InsertNextPoint(0, 0, 0);
    bogus->SetPoints(pts);
    vtkNew<vtkCellArray> verts;
    verts->InsertNextCell(1);
    verts->InsertCellPoint(0);
    bogus->SetVerts(verts);
    vtkNew<vtkSLIMMapper> bad;
    bad->SetInputData(bogus);
    vtkNew<vtkActor> badActor;
    badActor->SetMapper(bad);
    renderer->AddActor(badActor);
    std::cout << "(an error about a missing 'Radius' array is expected next)\n";
    bad->SetGlobalWarningDisplay(0);
    renWin->Render();
    Expect(bad->GetNumberOfDrawnNodes() == 0, "nothing drawn for a bogus input");
    renderer->RemoveActor(badActor);
  }
  // A tree without its hierarchy arrays: its tree cuts are empty (the cut cannot be built),
  // explicit ids still draw, and a tree cut after them draws nothing again (not the
  // explicit ids left in the index buffer).
  {
    vtkNew<vtkPolyData> flat;
    flat->DeepCopy(slimtest::TorusPatchTree(1.0, 0.35, 24, 8, 1, 1));
    for (const char* name : { "Parent", "FirstChild", "ChildCount" })
    {
      flat->GetPointData()->RemoveArray(name);
    }
    vtkNew<vtkSLIMMapper> flatMapper;
    flatMapper->SetInputData(flat);
    flatMapper->SetGlobalWarningDisplay(0);
    vtkNew<vtkActor> flatActor;
    flatActor->SetMapper(flatMapper);
    renderer->AddActor(flatActor);
    std::cout << "(errors about the missing hierarchy arrays are expected next)\n";
    flatMapper->GetTreeCut()->SetModeToLeaves();
    renWin->Render();
    const vtkIdType first = flatMapper->GetNumberOfDrawnNodes();
    vtkNew<vtkIdList> ids;
    for (vtkIdType i = 0; i < 20; ++i)
    {
      ids->InsertNextId(i);
    }
    flatMapper->SetNodeIds(ids);
    renWin->Render();
    const vtkIdType explicitIds = flatMapper->GetNumberOfDrawnNodes();
    flatMapper->SetNodeIds(nullptr);
    renWin->Render();
    const vtkIdType again = flatMapper->GetNumberOfDrawnNodes();
    Expect(first == 0 && explicitIds == 20 && again == 0,
      "no hierarchy: leaves " + std::to_string(first) + ", 20 ids " + std::to_string(explicitIds) +
        ", leaves again " + std::to_string(again) + " (expected 0, 20, 0)");
    renderer->RemoveActor(flatActor);
  }
  // Mappers of one tree share its node buffers (the levels of a vtkLODProp3D: one copy,
  // not one per level), a mapper of another tree does not, the colouring values are each
  // mapper's own while it colours, and a modified tree gets new buffers that show it.
  {
    vtkSmartPointer<vtkPolyData> tree = slimtest::TorusPatchTree(1.0, 0.35, 24, 8, 1, 1);
    vtkNew<SharingProbe> a;
    vtkNew<SharingProbe> b;
    vtkNew<SharingProbe> other;
    a->SetInputData(tree);
    b->SetInputData(tree);
    b->GetTreeCut()->SetModeToLevel();
    other->SetInputData(slimtest::TorusPatchTree(1.0, 0.35, 24, 8, 1, 1));
    vtkNew<vtkRenderer> shared;
    renWin->RemoveRenderer(renderer);
    renWin->AddRenderer(shared);
    vtkNew<vtkActor> actors[3];
    SharingProbe* probes[3] = { a, b, other };
    for (int k = 0; k < 3; ++k)
    {
      actors[k]->SetMapper(probes[k]);
      shared->AddActor(actors[k]);
    }
    shared->ResetCamera();
    auto renderOnly = [&](int k)
    {
      for (int j = 0; j < 3; ++j)
      {
        actors[j]->SetVisibility(j == k);
      }
      renWin->Render();
      return slimtest::Grab(renWin);
    };
    renderOnly(0);
    renderOnly(1);
    const auto before = renderOnly(2);
    Expect(a->Buffer("vertexMC") && a->Buffer("vertexMC") == b->Buffer("vertexMC") &&
        a->Buffer("coefA") == b->Buffer("coefA") && a->Buffer("scalarMC") == b->Buffer("scalarMC"),
      "two mappers of one tree share its node buffers");
    Expect(a->Buffer("vertexMC") != other->Buffer("vertexMC"),
      "a mapper of another tree has buffers of its own");
    a->SetScalarModeToUsePointFieldData();
    a->SelectColorArray("Level");
    a->ScalarVisibilityOn();
    renderOnly(0);
    Expect(a->Buffer("scalarMC") != b->Buffer("scalarMC") &&
        a->Buffer("vertexMC") == b->Buffer("vertexMC"),
      "colouring by an array: its own colouring values, the shared node buffers");
    // Shrink every node's support: the surface changes, for both mappers.
    const auto levelBefore = renderOnly(1);
    auto* radius = tree->GetPointData()->GetArray("Radius");
    for (vtkIdType i = 0; i < radius->GetNumberOfTuples(); ++i)
    {
      radius->SetComponent(i, 0, 0.5 * radius->GetComponent(i, 0));
    }
    radius->Modified();
    const auto levelAfter = renderOnly(1);
    Expect(slimtest::MaxDifference(levelBefore, levelAfter) > 0,
      "a modified tree is drawn as modified (not from the shared buffers of before)");
    renderOnly(0);
    Expect(a->Buffer("vertexMC") == b->Buffer("vertexMC"),
      "after the change both mappers share the new buffers");
    (void)before;
    renWin->RemoveRenderer(shared);
    renWin->AddRenderer(renderer);
  }
  return slimtest::ExitCode();
}
