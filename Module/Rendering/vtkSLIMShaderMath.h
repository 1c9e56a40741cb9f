// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkSLIMShaderMath.h
 * @brief The mapper's shader math compiled as C++ against GLM (header only, not installed).
 *
 * The files glsl/vtkSLIM*Math.glsl are the one source of the math that the shaders and
 * C++ share: the ray-quadric roots (vtkSLIMRayQuadricMath), the billboard bound and the
 * back-facing test (vtkSLIMBillboardMath), the blend's B-spline weight and the function
 * blend's root with its reach gate (vtkSLIMBlendMath), a sharp node's roots and active
 * function (vtkSLIMSharpMath). The mapper embeds them in its shaders; this header
 * includes the very same files as C++, in namespace slimglsl, where GLM provides GLSL's
 * types and functions. CPU tests, tools and the mapper's read-back
 * thus run the shader code itself, in float as on the GPU:
 *
 * @code
 * float t;
 * bool hit = slimglsl::slimFirstHit(o, d, R, oriented, A, B, C, t); // vec3, vec4, ...
 * @endcode
 *
 * Those files are written in the common subset of GLSL 1.50 and C++ with GLM:
 * - functions only (no uniforms, inputs or globals): the GLSL wrappers that read the
 *   uniforms pass them on as parameters (vtkSLIMBillboardBound.glsl, ...);
 * - each function declared SLIM_INLINE (C++: inline, so that the one-definition rule
 *   holds in every translation unit), output parameters as SLIM_OUT(T) (GLSL: out T;
 *   C++: T&), parameters read and written as SLIM_INOUT(T) (GLSL: inout T; C++: T&);
 *   glsl/vtkSLIMMathMacros.glsl defines the GLSL side;
 * - float literals with the f suffix (1.0f: a bare 1.0 is a double in C++, which changes
 *   the precision and defeats GLM's templates);
 * - no swizzles: vec2(c.x, c.y) for c.xy, vec3(v) for v.xyz;
 * - the first line is the tag of vtkSLIMMathMacros.glsl (a comment in C++), and no other
 *   "//SLIM::<Name>::Dec" text, not even in a comment: the mapper replaces such tags by the
 *   files they name, in the inserted text too.
 */
#ifndef vtkSLIMShaderMath_h
#define vtkSLIMShaderMath_h

#include <glm/glm.hpp>

#define SLIM_OUT(T) T&
#define SLIM_INOUT(T) T&
#define SLIM_INLINE inline

namespace slimglsl
{
using namespace glm;

#include "glsl/vtkSLIMBillboardMath.glsl"
#include "glsl/vtkSLIMBlendMath.glsl"
#include "glsl/vtkSLIMRayQuadricMath.glsl"
#include "glsl/vtkSLIMSharpMath.glsl"

/// The GLSL matrix (column-major) of a VTK row-major 4x4 matrix (vtkMatrix4x4's Element).
inline mat4 FromRowMajor(const double m[16])
{
  mat4 r;
  for (int row = 0; row < 4; ++row)
  {
    for (int col = 0; col < 4; ++col)
    {
      r[col][row] = static_cast<float>(m[4 * row + col]);
    }
  }
  return r;
}
} // namespace slimglsl

#undef SLIM_OUT
#undef SLIM_INOUT
#undef SLIM_INLINE

#endif
// VTK-HeaderTest-Exclude: vtkSLIMShaderMath.h
