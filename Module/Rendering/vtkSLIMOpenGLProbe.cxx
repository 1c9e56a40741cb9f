// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMOpenGLProbe.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "vtkSLIMProbeBlendFS.h"

#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkSLIMOpenGLProbe);

namespace
{
std::string GLString(GLenum name)
{
  const char* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "";
}
} // namespace

//------------------------------------------------------------------------------
bool vtkSLIMOpenGLProbe::Probe(vtkRenderWindow* window)
{
  if (!this->ProbeLimits(window))
  {
    return false;
  }
  this->FloatBlending = this->ProbeFloatBlending(window);
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkSLIMOpenGLProbe::ProbeLimits(vtkRenderWindow* window)
{
  auto* win = vtkOpenGLRenderWindow::SafeDownCast(window);
  this->Vendor.clear();
  this->Renderer.clear();
  this->Version.clear();
  this->ShadingLanguageVersion.clear();
  this->MaxTextureSize = 0;
  this->MaxViewportDims[0] = this->MaxViewportDims[1] = 0;
  this->MaxRenderbufferSize = 0;
  this->PointSizeRange[0] = this->PointSizeRange[1] = 0.0;
  this->PointSizeGranularity = 0.0;
  this->FloatBlending = false;
  this->FloatBlendingDetail.clear();
  if (!win)
  {
    vtkErrorMacro("Probe needs an OpenGL render window.");
    return false;
  }
  win->Initialize();
  win->MakeCurrent();
  if (!win->IsCurrent() || !glGetString(GL_VERSION))
  {
    vtkErrorMacro("The render window has no current OpenGL context.");
    return false;
  }
  this->Vendor = GLString(GL_VENDOR);
  this->Renderer = GLString(GL_RENDERER);
  this->Version = GLString(GL_VERSION);
  this->ShadingLanguageVersion = GLString(GL_SHADING_LANGUAGE_VERSION);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &this->MaxTextureSize);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, this->MaxViewportDims);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &this->MaxRenderbufferSize);
  GLfloat pointSizes[2] = { 0.0f, 0.0f };
  GLfloat granularity = 0.0f;
  glGetFloatv(GL_POINT_SIZE_RANGE, pointSizes);
  glGetFloatv(GL_POINT_SIZE_GRANULARITY, &granularity);
  this->PointSizeRange[0] = pointSizes[0];
  this->PointSizeRange[1] = pointSizes[1];
  this->PointSizeGranularity = granularity;
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkSLIMOpenGLProbe::ProbeFloatBlending(vtkRenderWindow* window)
{
  auto* win = static_cast<vtkOpenGLRenderWindow*>(window);
  vtkOpenGLState* ostate = win->GetState();
  const int size = 8;
  while (glGetError() != GL_NO_ERROR)
  {
  }

  vtkNew<vtkTextureObject> targets[2];
  for (auto& t : targets)
  {
    t->SetContext(win);
    t->SetInternalFormat(GL_RGBA32F);
    t->SetFormat(GL_RGBA);
    t->SetDataType(GL_FLOAT);
    if (!t->Allocate2D(size, size, 4, VTK_FLOAT))
    {
      this->FloatBlendingDetail = "cannot allocate an RGBA32F texture";
      return false;
    }
  }
  vtkNew<vtkOpenGLFramebufferObject> fbo;
  fbo->SetContext(win);
  ostate->PushFramebufferBindings();
  fbo->Bind();
  fbo->AddColorAttachment(0, targets[0]);
  fbo->AddColorAttachment(1, targets[1]);
  fbo->ActivateDrawBuffers(2);
  const char* status = "";
  bool ok = fbo->GetFrameBufferStatus(vtkOpenGLFramebufferObject::GetDrawMode(), status) != 0;
  if (!ok)
  {
    this->FloatBlendingDetail =
      std::string("FBO with two RGBA32F attachments incomplete: ") + (status ? status : "");
  }

  float got[2][4] = { { 0 } };
  if (ok)
  {
    vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
    vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthSaver(ostate, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(ostate);
    vtkOpenGLState::ScopedglClearColor clearSaver(ostate);
    ostate->vtkglViewport(0, 0, size, size);
    ostate->vtkglDisable(GL_SCISSOR_TEST);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    ostate->vtkglClearColor(0, 0, 0, 0);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    ostate->vtkglEnable(GL_BLEND);
    ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);

    vtkOpenGLQuadHelper quad(win, nullptr, vtkSLIMProbeBlendFS, "");
    if (!quad.Program || !quad.Program->GetCompiled())
    {
      this->FloatBlendingDetail = "the probe shader did not compile";
      ok = false;
    }
    else
    {
      win->GetShaderCache()->ReadyShaderProgram(quad.Program);
      quad.Render();
      quad.Render();
      glFinish();
      for (int i = 0; i < 2; ++i)
      {
        fbo->ActivateReadBuffer(i);
        glReadPixels(size / 2, size / 2, 1, 1, GL_RGBA, GL_FLOAT, got[i]);
      }
    }
  }
  const GLenum err = glGetError();
  fbo->DeactivateDrawBuffers();
  ostate->PopFramebufferBindings();
  fbo->ReleaseGraphicsResources(win);
  for (auto& t : targets)
  {
    t->ReleaseGraphicsResources(win);
  }
  if (!ok)
  {
    return false;
  }
  const float want[2][4] = { { 3.0f, -4.0f, 2000.0f, 0.5f }, { 6.0f, 8.0f, -10.0f, 1.0f } };
  std::ostringstream s;
  bool exact = err == GL_NO_ERROR;
  for (int i = 0; i < 2; ++i)
  {
    s << (i ? " " : "") << "buffer" << i << "=(";
    for (int c = 0; c < 4; ++c)
    {
      s << (c ? "," : "") << got[i][c];
      exact = exact && std::abs(got[i][c] - want[i][c]) <= 1e-4f * std::abs(want[i][c]);
    }
    s << ")";
  }
  if (err != GL_NO_ERROR)
  {
    s << " GL error 0x" << std::hex << err;
  }
  this->FloatBlendingDetail = s.str();
  return exact;
}

//------------------------------------------------------------------------------
void vtkSLIMOpenGLProbe::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Vendor: " << this->Vendor << "\n";
  os << indent << "Renderer: " << this->Renderer << "\n";
  os << indent << "Version: " << this->Version << "\n";
  os << indent << "ShadingLanguageVersion: " << this->ShadingLanguageVersion << "\n";
  os << indent << "MaxTextureSize: " << this->MaxTextureSize << "\n";
  os << indent << "PointSizeRange: " << this->PointSizeRange[0] << " " << this->PointSizeRange[1]
     << "\n";
  os << indent << "PointSizeGranularity: " << this->PointSizeGranularity << "\n";
  os << indent << "MaxViewportDims: " << this->MaxViewportDims[0] << " x "
     << this->MaxViewportDims[1] << "\n";
  os << indent << "MaxRenderbufferSize: " << this->MaxRenderbufferSize << "\n";
  os << indent << "FloatBlending: " << (this->FloatBlending ? "yes" : "no") << " ("
     << this->FloatBlendingDetail << ")\n";
}
