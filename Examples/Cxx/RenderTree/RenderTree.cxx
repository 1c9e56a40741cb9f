// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Read a SLIM tree (.slim2t, .slim2, .vtp) and ray cast it to a PNG on the default OpenGL
// backend (headless EGL when there is no X display):
//   RenderTree tree.vtp out.png
#include "vtkSLIMMapper.h"
#include "vtkSLIMReader.h"
#include "vtkSLIMRenderWindowFactory.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::cerr << "usage: " << argv[0] << " TREE OUT.png\n";
    return 2;
  }
  vtkNew<vtkSLIMReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();
  if (reader->GetOutput()->GetNumberOfPoints() == 0)
  {
    std::cerr << "cannot read a SLIM tree from " << argv[1] << "\n";
    return 1;
  }
  vtkSmartPointer<vtkRenderWindow> window;
  window.TakeReference(vtkSLIMRenderWindowFactory::CreateRenderWindow());
  if (!window)
  {
    return 1; // the factory said why
  }
  window->SetSize(400, 400);

  vtkNew<vtkSLIMMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.75, 0.6);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.1, 0.1, 0.15);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(argv[2]);
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  std::cout << "drew " << mapper->GetNumberOfDrawnNodes() << " nodes into " << argv[2] << "\n";
  return 0;
}
