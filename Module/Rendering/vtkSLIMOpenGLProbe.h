// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMOpenGLProbe
 * @brief   Reports what an OpenGL context offers vtkSLIMMapper, by testing it.
 *
 * Probe() makes the window current and records the GL vendor, renderer and version
 * strings, GL_MAX_TEXTURE_SIZE, GL_MAX_VIEWPORT_DIMS and GL_MAX_RENDERBUFFER_SIZE, and then
 * actually renders two additive full-screen passes into an FBO with two RGBA32F colour attachments
 * (two draw buffers) and reads both back: the float-blending check passes only if the sums are
 * exact, including negative and > 1 values. This is what the mapper's blend pass needs.
 *
 * @sa vtkSLIMRenderWindowFactory
 */
#ifndef vtkSLIMOpenGLProbe_h
#define vtkSLIMOpenGLProbe_h

#include "vtkObject.h"
#include "vtkSLIMRenderingModule.h" // For export macro

#include <string> // for std::string

class vtkRenderWindow;

class VTKSLIMRENDERING_EXPORT vtkSLIMOpenGLProbe : public vtkObject
{
public:
  static vtkSLIMOpenGLProbe* New();
  vtkTypeMacro(vtkSLIMOpenGLProbe, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Probe the context of `window` (an OpenGL render window; it is initialized if
   * needed). Returns false if the window has no usable OpenGL context.
   */
  bool Probe(vtkRenderWindow* window);

  /**
   * Only the strings and limits of Probe(), without the float-blending test (which
   * renders): what a caller needs to check an image size before rendering it.
   */
  bool ProbeLimits(vtkRenderWindow* window);

  ///@{
  /** Results of the last Probe(). */
  std::string GetVendor() const { return this->Vendor; }
  std::string GetRenderer() const { return this->Renderer; }
  std::string GetVersion() const { return this->Version; }
  std::string GetShadingLanguageVersion() const { return this->ShadingLanguageVersion; }
  vtkGetMacro(MaxTextureSize, int);
  vtkGetVector2Macro(MaxViewportDims, int);
  vtkGetMacro(MaxRenderbufferSize, int);
  /** GL_POINT_SIZE_RANGE and GL_POINT_SIZE_GRANULARITY (vtkSLIMMapper's point sprites). */
  vtkGetVector2Macro(PointSizeRange, double);
  vtkGetMacro(PointSizeGranularity, double);
  vtkGetMacro(FloatBlending, bool);
  std::string GetFloatBlendingDetail() const { return this->FloatBlendingDetail; }
  ///@}

protected:
  vtkSLIMOpenGLProbe() = default;
  ~vtkSLIMOpenGLProbe() override = default;

  std::string Vendor;
  std::string Renderer;
  std::string Version;
  std::string ShadingLanguageVersion;
  int MaxTextureSize = 0;
  int MaxViewportDims[2] = { 0, 0 };
  int MaxRenderbufferSize = 0;
  double PointSizeRange[2] = { 0.0, 0.0 };
  double PointSizeGranularity = 0.0;
  bool FloatBlending = false;
  std::string FloatBlendingDetail;

private:
  vtkSLIMOpenGLProbe(const vtkSLIMOpenGLProbe&) = delete;
  void operator=(const vtkSLIMOpenGLProbe&) = delete;

  bool ProbeFloatBlending(vtkRenderWindow* window);
};

#endif
