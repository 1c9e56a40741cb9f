// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimQtRepresentation.h"

#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSLIMMapper.h"

namespace slimqt
{
Representation::Representation(vtkRenderer* renderer, PipelineItem* item)
  : Renderer(renderer)
  , Item(item)
  , Actor(vtkSmartPointer<vtkActor>::New())
{
  this->Renderer->AddActor(this->Actor);
  this->Update();
}

Representation::~Representation()
{
  this->Renderer->RemoveActor(this->Actor);
}

vtkSLIMMapper* Representation::GetSLIMMapper() const
{
  return vtkSLIMMapper::SafeDownCast(this->Actor->GetMapper());
}

void Representation::SetVisible(bool visible)
{
  this->Visible = visible;
  this->Actor->SetVisibility(visible && this->Item->Output != nullptr);
}

void Representation::Update()
{
  vtkPolyData* data = this->Item->Output;
  const bool tree = this->Item->IsTree();
  if (data != this->Input || tree != this->Tree || !this->Actor->GetMapper())
  {
    vtkSmartPointer<vtkPolyDataMapper> mapper;
    if (tree)
    {
      mapper = vtkSmartPointer<vtkSLIMMapper>::New();
    }
    else
    {
      mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    }
    if (data)
    {
      mapper->SetInputData(data);
    }
    this->Actor->SetMapper(mapper);
    this->Input = data;
    this->Tree = tree;
  }
  this->Actor->SetVisibility(this->Visible && data != nullptr);
  this->Item->Display.Apply(this->Actor, data);
  if (!tree && data && data->GetNumberOfPolys() == 0)
  {
    this->Actor->GetProperty()->SetRepresentationToPoints();
  }
}
} // namespace slimqt
