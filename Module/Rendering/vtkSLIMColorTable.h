// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMColorTable
 * @brief   A lookup table sampled into a texture, for vtkSLIMMapper's scalar colouring.
 *
 * The resolve pass maps the blended per-node value through it: 256 RGBA samples from the
 * table's range[0] to range[1], interpolated linearly (texel k holds the colour of
 * range[0] + k / 255 of the range). Sampled again only when the table (or what the caller
 * says it depends on) changed, or for another context.
 *
 * @sa vtkSLIMMapper
 */
#ifndef vtkSLIMColorTable_h
#define vtkSLIMColorTable_h

#include "vtkSLIMRenderingModule.h" // For export macro
#include "vtkSmartPointer.h"        // for vtkSmartPointer
#include "vtkType.h"                // for vtkMTimeType

class vtkOpenGLRenderWindow;
class vtkScalarsToColors;
class vtkTextureObject;
class vtkWindow;

class VTKSLIMRENDERING_EXPORT vtkSLIMColorTable
{
public:
  vtkSLIMColorTable();
  ~vtkSLIMColorTable();

  /** Sample `table` (built, its range set) unless `time` and the context are those of the
   * last sampling; returns the texture. */
  vtkTextureObject* Update(vtkOpenGLRenderWindow* win,
    vtkScalarsToColors* table,
    vtkMTimeType time);
  /** The range of the last sampling. */
  const double* GetRange() const { return this->Range; }
  void ReleaseGraphicsResources(vtkWindow* win);

private:
  vtkSLIMColorTable(const vtkSLIMColorTable&) = delete;
  void operator=(const vtkSLIMColorTable&) = delete;

  vtkSmartPointer<vtkTextureObject> Texture;
  vtkMTimeType Time = 0;
  double Range[2] = { 0.0, 1.0 };
};

#endif
