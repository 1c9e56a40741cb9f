// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMPeelMask
 * @brief   Where a peel of vtkSLIMMapper redraws: a max pyramid of the pixels to peel, so
 *          that the peel's billboards cull the nodes that cannot cover one.
 *
 * A hierarchical mask in the manner of a hierarchical z-buffer (Greene, Kass and Miller
 * 1993) and its GPU occlusion culling (Rakos 2010, "Hierarchical-Z map based occlusion
 * culling"), with "any pixel to peel" in place of the farthest depth: level 0 holds, per
 * tile of Tile x Tile pixels, 1 where the peel's starts (REFINED_HIT, second channel > 0)
 * mark a pixel to peel and 0 elsewhere; each level above holds the maximum of the 2 x 2
 * texels below it. Level 0's size is a power of two in each direction (the tiles padded
 * with zeros), so that every level halves the one below exactly and the chain ends at 1 x 1:
 * texel i of level L covers tiles [i 2^L, (i + 1) 2^L). A billboard whose pixels span at
 * most 2 x 2 texels of some level is tested by four fetches there
 * (vtkSLIMBillboardVS, SLIM_PEEL_CULL): a node none of whose texels is set draws no
 * fragment on a peeled pixel, and every pixel it could draw on elsewhere is finished (the
 * depth 0 of the peel's mask rejects it), so culling it changes nothing.
 *
 * Built level by level with a quad (vtkSLIMPeelMaskFS): GL_R8 mip levels of one texture,
 * each written through a framebuffer of its own while the texture's base and maximum
 * levels are the level below (no feedback loop), then reset to the whole chain.
 *
 * @sa vtkSLIMMapper
 */
#ifndef vtkSLIMPeelMask_h
#define vtkSLIMPeelMask_h

#include "vtkSLIMRenderingModule.h" // For export macro
#include "vtkSmartPointer.h"        // for vtkSmartPointer

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class VTKSLIMRENDERING_EXPORT vtkSLIMPeelMask
{
public:
  /** Pixels per side of a level-0 texel. */
  static constexpr int Tile = 4;

  vtkSLIMPeelMask();
  ~vtkSLIMPeelMask();

  /**
   * Build the pyramid from `starts` (width x height, the peel's starts: second channel > 0
   * on the pixels to peel; `everywhere`: every texel set instead, which culls nothing,
   * for comparison). Changes the framebuffer binding, the viewport, the blend and
   * depth-test enables (the caller restores them). False when a texture, framebuffer or
   * the program could not be made (then the caller draws unculled).
   */
  bool Build(vtkOpenGLRenderWindow* win,
    vtkTextureObject* starts,
    int width,
    int height,
    bool everywhere);
  /** The pyramid (all levels readable), after Build(). */
  vtkTextureObject* GetTexture() const { return this->Texture; }
  /** Level 0's size in texels (powers of two). */
  const int* GetBaseSize() const { return this->BaseSize; }
  /** Its highest level (1 x 1). */
  int GetTopLevel() const { return static_cast<int>(this->Levels.size()) - 1; }
  void ReleaseGraphicsResources(vtkWindow* win);

private:
  vtkSLIMPeelMask(const vtkSLIMPeelMask&) = delete;
  void operator=(const vtkSLIMPeelMask&) = delete;

  bool Allocate(vtkOpenGLRenderWindow* win, int width, int height);

  vtkSmartPointer<vtkTextureObject> Texture;
  std::vector<vtkSmartPointer<vtkOpenGLFramebufferObject>> Levels; // one per mip level
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  int PixelSize[2] = { 0, 0 }; // the starts' size the pyramid was made for
  int BaseSize[2] = { 0, 0 };  // level 0's
};

#endif
