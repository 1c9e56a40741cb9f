// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimScene.h"

#include "vtkSLIMRayCaster.h"

#include "vtkActor.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"

vtkSmartPointer<vtkSLIMRayCaster> slim::NewReferenceCaster(vtkPolyData* tree,
  vtkRenderer* renderer,
  vtkActor* actor,
  const int size[2])
{
  auto caster = vtkSmartPointer<vtkSLIMRayCaster>::New();
  caster->SetInputData(tree);
  caster->SetImageSize(size[0], size[1]);
  caster->SetRenderer(renderer);
  caster->SetCamera(renderer->GetActiveCamera());
  caster->SetProperty(actor->GetProperty());
  return caster;
}

vtkSmartPointer<vtkImageData> slim::GrabFrame(vtkRenderWindow* win)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  return grab->GetOutput();
}
