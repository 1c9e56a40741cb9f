// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMPeelMask.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkSLIMShaderSources.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm> // for std::max

namespace
{
// The smallest power of two >= n (n >= 1).
int PowerOfTwoAbove(int n)
{
  int p = 1;
  while (p < n)
  {
    p *= 2;
  }
  return p;
}

// The bound texture's base and maximum levels (kept equal to vtkTextureObject's, which
// sends its own only when its parameters changed since it last sent them).
void SetLevels(int base, int max)
{
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, base);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, max);
}
} // namespace

//------------------------------------------------------------------------------
vtkSLIMPeelMask::vtkSLIMPeelMask() = default;

//------------------------------------------------------------------------------
vtkSLIMPeelMask::~vtkSLIMPeelMask() = default;

//------------------------------------------------------------------------------
void vtkSLIMPeelMask::ReleaseGraphicsResources(vtkWindow* win)
{
  for (auto& fbo : this->Levels)
  {
    fbo->ReleaseGraphicsResources(win);
  }
  this->Levels.clear();
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(win);
  }
  this->Texture = nullptr;
  if (this->Quad)
  {
    this->Quad->ReleaseGraphicsResources(win);
  }
  this->Quad.reset();
  this->PixelSize[0] = this->PixelSize[1] = 0;
}

//------------------------------------------------------------------------------
bool vtkSLIMPeelMask::Allocate(vtkOpenGLRenderWindow* win, int width, int height)
{
  if (this->Texture && this->Texture->GetContext() == win && this->PixelSize[0] == width &&
    this->PixelSize[1] == height)
  {
    return true;
  }
  this->ReleaseGraphicsResources(win);
  const int w = PowerOfTwoAbove((width + Tile - 1) / Tile);
  const int h = PowerOfTwoAbove((height + Tile - 1) / Tile);
  this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  vtkTextureObject* t = this->Texture;
  t->SetContext(win);
  t->SetInternalFormat(GL_R8);
  t->SetFormat(GL_RED);
  t->SetDataType(GL_UNSIGNED_BYTE);
  t->SetMinificationFilter(vtkTextureObject::NearestMipmapNearest);
  t->SetMagnificationFilter(vtkTextureObject::Nearest);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  if (!t->Allocate2D(w, h, 1, VTK_UNSIGNED_CHAR))
  {
    this->Texture = nullptr;
    return false;
  }
  // The levels above 0, down to 1 x 1 (vtkTextureObject allocates level 0 only).
  int levels = 1;
  t->Bind();
  for (int lw = w, lh = h; lw > 1 || lh > 1; ++levels)
  {
    lw = std::max(lw / 2, 1);
    lh = std::max(lh / 2, 1);
    glTexImage2D(GL_TEXTURE_2D, levels, GL_R8, lw, lh, 0, GL_RED, GL_UNSIGNED_BYTE, nullptr);
  }
  vtkOpenGLState* ostate = win->GetState();
  ostate->PushFramebufferBindings();
  for (int level = 0; level < levels; ++level)
  {
    auto fbo = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    fbo->SetContext(win);
    fbo->Bind();
    fbo->AddColorAttachment(0, t, 0, 0, static_cast<unsigned int>(level));
    fbo->ActivateDrawBuffers(1);
    this->Levels.push_back(fbo);
  }
  ostate->PopFramebufferBindings();
  this->PixelSize[0] = width;
  this->PixelSize[1] = height;
  this->BaseSize[0] = w;
  this->BaseSize[1] = h;
  return true;
}

//------------------------------------------------------------------------------
bool vtkSLIMPeelMask::Build(vtkOpenGLRenderWindow* win,
  vtkTextureObject* starts,
  int width,
  int height,
  bool everywhere)
{
  if (!this->Allocate(win, width, height))
  {
    return false;
  }
  if (!this->Quad)
  {
    this->Quad.reset(
      new vtkOpenGLQuadHelper(win, nullptr, vtkSLIMShaderSources::PeelMask().c_str(), ""));
  }
  else
  {
    win->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  vtkShaderProgram* program = this->Quad->Program;
  if (!program)
  {
    return false;
  }
  vtkOpenGLState* ostate = win->GetState();
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  vtkTextureObject* mask = this->Texture;
  starts->Activate();
  program->SetUniformi("slimTile", Tile);
  program->SetUniformi("slimEverywhere", everywhere ? 1 : 0);
  program->SetUniformi("slimStarts", starts->GetTextureUnit());
  const int top = this->GetTopLevel();
  for (int level = 0; level <= top; ++level)
  {
    // Level `level` is written while the texture reads as the level below only.
    const int below = std::max(level - 1, 0);
    mask->SetBaseLevel(below);
    mask->SetMaxLevel(below);
    if (level > 0)
    {
      mask->Activate();
      SetLevels(below, below);
    }
    program->SetUniformi("slimLevel", level);
    program->SetUniformi(
      "slimBelow", level > 0 ? mask->GetTextureUnit() : starts->GetTextureUnit());
    this->Levels[level]->Bind();
    this->Levels[level]->ActivateDrawBuffers(1);
    ostate->vtkglViewport(
      0, 0, std::max(this->BaseSize[0] >> level, 1), std::max(this->BaseSize[1] >> level, 1));
    this->Quad->Render();
    if (level > 0)
    {
      mask->Deactivate();
    }
  }
  starts->Deactivate();
  mask->SetBaseLevel(0);
  mask->SetMaxLevel(top);
  mask->Bind();
  SetLevels(0, top);
  return true;
}
