// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMRenderTargets
 * @brief   vtkSLIMMapper's own float render targets and framebuffers, sized to the viewport.
 *
 * | texture         | format   | holds                                           |
 * |-----------------|----------|-------------------------------------------------|
 * | HIT             | RG32F    | pass 1: (t, node id + 1); 0 means no hit        |
 * | DEPTH           | depth32F | pass 1's depth, tested (not written) by pass 2  |
 * | ACCUM_GRADIENT  | RGBA32F  | pass 2: (sum w grad f, sum w)                   |
 * | ACCUM_OFFSET    | see below| pass 2: sum w s, and more (below)               |
 * | ACCUM_CURVATURE | RGBA32F  | function blend: (sum w M D, sum w R)            |
 * | REFINED_HIT     | RG32F    | refinement: the refined hits                    |
 *
 * ACCUM_OFFSET is R32F (sum w s), RG32F with scalar colours (and sum w v), RGBA32F for
 * the function blend (sum w (a, b, c, v)).
 *
 * Framebuffers: HIT_FBO (HIT + DEPTH), ACCUM_FBO (the accumulation targets + DEPTH),
 * REFINE_FBO (REFINED_HIT). Created lazily by Prepare(); a new size resizes the textures
 * (their GL names, and so the attachments, stay); a new context or accumulation layout
 * recreates them; Release() frees them all.
 *
 * @sa vtkSLIMMapper
 */
#ifndef vtkSLIMRenderTargets_h
#define vtkSLIMRenderTargets_h

#include "vtkSLIMRenderingModule.h" // For export macro
#include "vtkSmartPointer.h"        // for vtkSmartPointer

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class VTKSLIMRENDERING_EXPORT vtkSLIMRenderTargets
{
public:
  enum Textures
  {
    HIT = 0,
    DEPTH,
    ACCUM_GRADIENT,
    ACCUM_OFFSET,
    ACCUM_CURVATURE,
    REFINED_HIT,
    NUMBER_OF_TEXTURES
  };
  enum Framebuffers
  {
    HIT_FBO = 0,
    ACCUM_FBO,
    REFINE_FBO,
    NUMBER_OF_FRAMEBUFFERS
  };

  vtkSLIMRenderTargets();
  ~vtkSLIMRenderTargets();

  /**
   * Create (or resize) the targets of passes 1 and 2 for a w x h viewport, with
   * `offsetComponents` (1, 2 or 4) channels in ACCUM_OFFSET; 4 also creates
   * ACCUM_CURVATURE. False, with nothing allocated, if any texture could not be (a size
   * beyond the context's limits or memory).
   */
  bool Prepare(vtkOpenGLRenderWindow* win, int w, int h, int offsetComponents);
  /** Create (or resize) REFINED_HIT and REFINE_FBO (after Prepare()); false if the
   * texture could not be allocated. */
  bool PrepareRefinement(vtkOpenGLRenderWindow* win);
  /** Free every texture and framebuffer (idempotent). */
  void Release(vtkWindow* win);

  /** The texture or framebuffer, nullptr when not created. */
  vtkTextureObject* Get(Textures t) const { return this->Texture[t]; }
  vtkOpenGLFramebufferObject* Get(Framebuffers f) const { return this->Framebuffer[f]; }
  /** The framebuffer whose first colour attachment is `hits` (HIT or REFINED_HIT). */
  vtkOpenGLFramebufferObject* FramebufferOf(vtkTextureObject* hits) const;
  /** Number of colour targets of ACCUM_FBO (2, or 3 with ACCUM_CURVATURE). */
  unsigned int GetNumberOfAccumulationTargets() const;
  int GetOffsetComponents() const { return this->OffsetComponents; }
  int GetWidth() const { return this->Size[0]; }
  int GetHeight() const { return this->Size[1]; }

  /**
   * Read `components` (1, 2 or 4) float channels of colour attachment `attachment` of
   * framebuffer `fbo` into `data` (w x h, rows bottom up, tightly packed). The context
   * must be current; the read framebuffer binding is restored.
   */
  void Read(vtkOpenGLRenderWindow* win,
    vtkOpenGLFramebufferObject* fbo,
    unsigned int attachment,
    int components,
    float* data) const;

private:
  vtkSLIMRenderTargets(const vtkSLIMRenderTargets&) = delete;
  void operator=(const vtkSLIMRenderTargets&) = delete;

  vtkSmartPointer<vtkTextureObject> Texture[NUMBER_OF_TEXTURES];
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer[NUMBER_OF_FRAMEBUFFERS];
  int OffsetComponents = 1;
  int Size[2] = { 0, 0 };
};

#endif
