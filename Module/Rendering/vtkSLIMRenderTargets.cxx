// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMRenderTargets.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

namespace
{
// A float render target of `components` (1, 2 or 4) channels; nullptr when it could not
// be allocated (too large for the context or its memory).
vtkSmartPointer<vtkTextureObject> MakeFloatTarget(vtkOpenGLRenderWindow* win,
  int w,
  int h,
  int components)
{
  static const GLenum internal[] = { GL_R32F, GL_RG32F, GL_RGBA32F, GL_RGBA32F };
  static const GLenum format[] = { GL_RED, GL_RG, GL_RGBA, GL_RGBA };
  auto t = vtkSmartPointer<vtkTextureObject>::New();
  t->SetContext(win);
  t->SetInternalFormat(internal[components - 1]);
  t->SetFormat(format[components - 1]);
  t->SetDataType(GL_FLOAT);
  t->SetMinificationFilter(vtkTextureObject::Nearest);
  t->SetMagnificationFilter(vtkTextureObject::Nearest);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  if (!t->Allocate2D(w, h, components, VTK_FLOAT))
  {
    return nullptr;
  }
  return t;
}

vtkSmartPointer<vtkOpenGLFramebufferObject> MakeFramebuffer(vtkOpenGLRenderWindow* win)
{
  auto fbo = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
  fbo->SetContext(win);
  fbo->Bind();
  return fbo;
}
} // namespace

//------------------------------------------------------------------------------
vtkSLIMRenderTargets::vtkSLIMRenderTargets() = default;

//------------------------------------------------------------------------------
vtkSLIMRenderTargets::~vtkSLIMRenderTargets() = default;

//------------------------------------------------------------------------------
void vtkSLIMRenderTargets::Release(vtkWindow* win)
{
  for (auto& fbo : this->Framebuffer)
  {
    if (fbo)
    {
      fbo->ReleaseGraphicsResources(win);
    }
    fbo = nullptr;
  }
  for (auto& t : this->Texture)
  {
    if (t)
    {
      t->ReleaseGraphicsResources(win);
    }
    t = nullptr;
  }
  this->Size[0] = this->Size[1] = 0;
}

//------------------------------------------------------------------------------
bool vtkSLIMRenderTargets::Prepare(vtkOpenGLRenderWindow* win, int w, int h, int offsetComponents)
{
  vtkOpenGLFramebufferObject* hitFBO = this->Framebuffer[HIT_FBO];
  if (hitFBO && (hitFBO->GetContext() != win || offsetComponents != this->OffsetComponents))
  {
    this->Release(win);
  }
  this->OffsetComponents = offsetComponents;
  if (!this->Framebuffer[HIT_FBO])
  {
    this->Texture[HIT] = MakeFloatTarget(win, w, h, 2);
    this->Texture[ACCUM_GRADIENT] = MakeFloatTarget(win, w, h, 4);
    this->Texture[ACCUM_OFFSET] = MakeFloatTarget(win, w, h, this->OffsetComponents);
    if (this->OffsetComponents == 4)
    {
      this->Texture[ACCUM_CURVATURE] = MakeFloatTarget(win, w, h, 4);
    }
    this->Texture[DEPTH] = vtkSmartPointer<vtkTextureObject>::New();
    this->Texture[DEPTH]->SetContext(win);
    if (!this->Texture[DEPTH]->AllocateDepth(w, h, vtkTextureObject::Float32))
    {
      this->Texture[DEPTH] = nullptr;
    }
    const bool curvature = this->OffsetComponents != 4 || this->Texture[ACCUM_CURVATURE];
    if (!this->Texture[HIT] || !this->Texture[ACCUM_GRADIENT] || !this->Texture[ACCUM_OFFSET] ||
      !curvature || !this->Texture[DEPTH])
    {
      // Nothing half made: the next frame tries again (and fails the same way).
      this->Release(win);
      return false;
    }

    vtkOpenGLState* ostate = win->GetState();
    ostate->PushFramebufferBindings();
    this->Framebuffer[HIT_FBO] = MakeFramebuffer(win);
    this->Framebuffer[HIT_FBO]->AddColorAttachment(0, this->Texture[HIT]);
    this->Framebuffer[HIT_FBO]->AddDepthAttachment(this->Texture[DEPTH]);
    this->Framebuffer[ACCUM_FBO] = MakeFramebuffer(win);
    vtkOpenGLFramebufferObject* accum = this->Framebuffer[ACCUM_FBO];
    accum->AddColorAttachment(0, this->Texture[ACCUM_GRADIENT]);
    accum->AddColorAttachment(1, this->Texture[ACCUM_OFFSET]);
    if (this->Texture[ACCUM_CURVATURE])
    {
      accum->AddColorAttachment(2, this->Texture[ACCUM_CURVATURE]);
    }
    // Pass 1's depth, tested (not written) by pass 2.
    accum->AddDepthAttachment(this->Texture[DEPTH]);
    ostate->PopFramebufferBindings();
  }
  else if (this->Size[0] != w || this->Size[1] != h)
  {
    // Resize keeps the GL names, so the attachments stay valid.
    for (Textures t : { HIT, ACCUM_GRADIENT, ACCUM_OFFSET, ACCUM_CURVATURE, DEPTH })
    {
      if (this->Texture[t])
      {
        this->Texture[t]->Resize(w, h);
      }
    }
  }
  this->Size[0] = w;
  this->Size[1] = h;
  return this->Texture[HIT]->GetHandle() != 0;
}

//------------------------------------------------------------------------------
bool vtkSLIMRenderTargets::PrepareRefinement(vtkOpenGLRenderWindow* win)
{
  vtkTextureObject* refined = this->Texture[REFINED_HIT];
  const int w = this->Size[0];
  const int h = this->Size[1];
  if (!refined || refined->GetContext() != win)
  {
    this->Texture[REFINED_HIT] = MakeFloatTarget(win, w, h, 2);
    if (!this->Texture[REFINED_HIT])
    {
      return false;
    }
    this->Framebuffer[REFINE_FBO] = MakeFramebuffer(win);
    this->Framebuffer[REFINE_FBO]->AddColorAttachment(0, this->Texture[REFINED_HIT]);
  }
  else if (static_cast<int>(refined->GetWidth()) != w ||
    static_cast<int>(refined->GetHeight()) != h)
  {
    refined->Resize(w, h);
  }
  return true;
}

//------------------------------------------------------------------------------
vtkOpenGLFramebufferObject* vtkSLIMRenderTargets::FramebufferOf(vtkTextureObject* hits) const
{
  return hits == this->Texture[REFINED_HIT].Get() ? this->Framebuffer[REFINE_FBO].Get()
                                                  : this->Framebuffer[HIT_FBO].Get();
}

//------------------------------------------------------------------------------
unsigned int vtkSLIMRenderTargets::GetNumberOfAccumulationTargets() const
{
  return this->Texture[ACCUM_CURVATURE] ? 3 : 2;
}

//------------------------------------------------------------------------------
void vtkSLIMRenderTargets::Read(vtkOpenGLRenderWindow* win,
  vtkOpenGLFramebufferObject* fbo,
  unsigned int attachment,
  int components,
  float* data) const
{
  static const GLenum format[] = { GL_RED, GL_RG, GL_RGBA, GL_RGBA };
  vtkOpenGLState* ostate = win->GetState();
  ostate->PushReadFramebufferBinding();
  fbo->Bind(GL_READ_FRAMEBUFFER);
  fbo->ActivateReadBuffer(attachment);
  // Tightly packed rows whatever the widths.
  GLint packAlignment = 4;
  glGetIntegerv(GL_PACK_ALIGNMENT, &packAlignment);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, this->Size[0], this->Size[1], format[components - 1], GL_FLOAT, data);
  glPixelStorei(GL_PACK_ALIGNMENT, packAlignment);
  ostate->PopReadFramebufferBinding();
}
