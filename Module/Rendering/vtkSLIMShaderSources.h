// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMShaderSources
 * @brief   vtkSLIMMapper's GLSL programs, assembled from the files of glsl/.
 *
 * The shaders are embedded at build time (one C string per glsl/ file). This class puts
 * them together: the billboard programs of passes 1 and 2 (vertex shader, the quad geometry
 * shader for large nodes, the pass's fragment shader) with their compile-time variant, the
 * resolve's replacements of VTK's polydata fragment template tags, the node-id encoding of
 * hardware selection, and the refinement's full-screen shader. Files include one another
 * through `//SLIM::<Name>::Dec` tags (the math shared with C++, see vtkSLIMShaderMath.h),
 * expanded by Expand().
 *
 * @sa vtkSLIMMapper vtkSLIMShaderMath.h
 */
#ifndef vtkSLIMShaderSources_h
#define vtkSLIMShaderSources_h

#include "vtkSLIMRenderingModule.h" // For export macro

#include <string> // for std::string

class VTKSLIMRENDERING_EXPORT vtkSLIMShaderSources
{
public:
  /** `source` with each //SLIM::<Name>::Dec tag replaced by glsl/vtkSLIM<Name>.glsl, the
   * tags of the inserted files too. */
  static std::string Expand(std::string source);

  /**
   * The program of a billboard pass: pass 1 (nearest hit) or 2 (`blend`), drawn as point
   * sprites or as quads (`quads`: vertex and geometry shader). `geometry`: 0 the quadrics,
   * 1 the support spheres, 2 the billboards; the blend kind, the scalar colours and
   * `sharp` (the tree has sharp nodes: vtkSLIMSharp.glsl) are compiled in too (SIMD
   * rasterizers run every side of a branch). `peel`: pass 1 of the function blend's peel
   * (no depth writes, see vtkSLIMNearestHitFS). `cull`: a peel's draw (its pass 1 or its
   * blend), whose vertex shader culls the nodes that cover no pixel to peel
   * (vtkSLIMPeelMask).
   */
  static void Billboard(bool blend,
    bool quads,
    int geometry,
    bool functionBlend,
    bool scalarColors,
    bool sharp,
    bool peel,
    bool cull,
    std::string& vertex,
    std::string& geometryShader,
    std::string& fragment);

  /** The resolve's vertex shader: the rectangle of the drawn spheres, no attributes. */
  static std::string ResolveVertex();

  /**
   * Replace the tags of VTK's polydata fragment template `fragment` that the resolve
   * computes itself: the surface point, its normal and depth from the accumulation targets,
   * the display modes, and with `scalarColors` the surface colour from the lookup table.
   */
  static void ResolveFragment(std::string& fragment, bool functionBlend, bool scalarColors);

  /** Hardware selection's id passes: the id of the node hit first, encoded as
   * vtkHardwareSelector reads it (`low`: the low 24 bits, else the high bits). */
  static void PickingIds(std::string& vertex, std::string& fragment, bool low);

  /** The refinement's full-screen fragment shader (vtkOpenGLQuadHelper). */
  static std::string Refine();

  /** One level of the peel mask's pyramid (vtkSLIMPeelMask, vtkOpenGLQuadHelper). */
  static std::string PeelMask();
};

#endif
