// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMColorTable.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkScalarsToColors.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <vector>

//------------------------------------------------------------------------------
vtkSLIMColorTable::vtkSLIMColorTable() = default;

//------------------------------------------------------------------------------
vtkSLIMColorTable::~vtkSLIMColorTable() = default;

//------------------------------------------------------------------------------
vtkTextureObject* vtkSLIMColorTable::Update(vtkOpenGLRenderWindow* win,
  vtkScalarsToColors* table,
  vtkMTimeType time)
{
  if (this->Texture && this->Texture->GetContext() == win && this->Time == time)
  {
    return this->Texture;
  }
  const double* range = table->GetRange();
  this->Range[0] = range[0];
  this->Range[1] = range[1];
  const int samples = 256;
  std::vector<unsigned char> rgba(4 * samples);
  for (int k = 0; k < samples; ++k)
  {
    const double v = range[0] + (range[1] - range[0]) * k / (samples - 1.0);
    const unsigned char* c = table->MapValue(v);
    std::copy(c, c + 4, &rgba[4 * k]);
  }
  if (!this->Texture || this->Texture->GetContext() != win)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
    this->Texture->SetContext(win);
  }
  this->Texture->SetMinificationFilter(vtkTextureObject::Linear);
  this->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
  this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  this->Texture->Create2DFromRaw(samples, 1, 4, VTK_UNSIGNED_CHAR, rgba.data());
  this->Time = time;
  return this->Texture;
}

//------------------------------------------------------------------------------
void vtkSLIMColorTable::ReleaseGraphicsResources(vtkWindow* win)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(win);
  }
  this->Texture = nullptr;
  this->Time = 0;
}
