// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMFrameGeometry
 * @brief   The per-frame geometry of vtkSLIMMapper: matrices, pixel rays, bounds (no GL).
 *
 * Pure math, computed in double precision from the camera's matrices, the actor's matrix,
 * the tree's shift (node centres are uploaded relative to the tree's centre: "shifted model
 * coordinates", MC below) and the viewport:
 *  - the matrices MC->VC, VC->MC, VC->DC, DC->VC, MC->DC and VC->WC, and the gradient
 *    matrix (MC covectors to VC: the inverse transpose of MCVC's 3x3);
 *  - the eye ray of viewport pixel (x, y) (gl_FragCoord convention, pixel centres at .5) as
 *    two affine maps of (1, x, y): origin = RayOrigin (1, x, y), direction = RayDirection
 *    (1, x, y). Perspective: origin at the eye, direction to the near-plane point; parallel:
 *    origin on the near plane, direction with z = -1 in VC (following a view shear). Every
 *    pass (and GetSurfaceBuffers) derives the same ray from these maps, so a hit is its ray
 *    parameter t;
 *  - whether any drawn node may need the quad draws (MayNeedQuads), and the NDC rectangle
 *    the resolve pass covers (ResolveRect).
 *
 * Matrices are in the usual mathematical orientation (what GLSL sees after the mapper
 * uploads them), not VTK's transposed key-matrix storage.
 *
 * @sa vtkSLIMMapper
 */
#ifndef vtkSLIMFrameGeometry_h
#define vtkSLIMFrameGeometry_h

#include "vtkNew.h"                 // for vtkNew
#include "vtkSLIMRenderingModule.h" // For export macro

class vtkMatrix3x3;
class vtkMatrix4x4;

class VTKSLIMRENDERING_EXPORT vtkSLIMFrameGeometry
{
public:
  vtkSLIMFrameGeometry();
  ~vtkSLIMFrameGeometry();

  /**
   * Compute the frame's geometry. `worldToView` and `viewToDisplay` in mathematical
   * orientation (the camera's view transform and projection), `modelToWorld` the actor's
   * matrix (nullptr: identity), `shift` the tree's centre (shifted MC + shift = tree
   * coordinates), the viewport's origin and size in pixels, the projection kind and the
   * camera's clipping range.
   */
  void Compute(const vtkMatrix4x4* worldToView,
    const vtkMatrix4x4* viewToDisplay,
    const vtkMatrix4x4* modelToWorld,
    const double shift[3],
    const int viewportOrigin[2],
    const int viewportSize[2],
    bool parallel,
    const double clippingRange[2]);

  /** The pixel's eye ray in shifted MC (x, y in viewport pixels, centres at .5). */
  void PixelRay(double x, double y, double origin[3], double direction[3]) const;

  /**
   * Whether some drawn node, at `factor` times its radius, may project to a square larger
   * than `maxPointSize` pixels (then the quad draws run too): a bound over the drawn nodes
   * from their largest radius and the box of their (shifted) centres.
   */
  bool MayNeedQuads(double factor,
    double maxRadius,
    const double centerBounds[6],
    double maxPointSize) const;

  /**
   * The NDC rectangle (x0, y0, x1, y1) holding the projection of `sphereBounds` (the box
   * of the drawn spheres, shifted MC) with a pixel of margin; the whole viewport when the
   * box reaches behind the eye.
   */
  void ResolveRect(const double sphereBounds[6], float rect[4]) const;

  /** The tree's coordinates (unshifted) to clip coordinates, row-major 4x4. */
  void ModelToClip(double matrix[16]) const;

  ///@{
  /** The matrices of the frame (shifted MC). */
  vtkNew<vtkMatrix4x4> MCVC, VCMC, VCDC, DCVC, MCDC, VCWC;
  vtkNew<vtkMatrix3x3> GradientToVC;
  ///@}
  /** Rows k: the k-th coordinate of the ray's origin and direction as maps of (1, x, y). */
  double RayOrigin[3][3];
  double RayDirection[3][3];
  /** Largest singular value of MCVC's 3x3: how much the actor scales radii. */
  double RadiusScale = 1.0;
  /** The eye in shifted MC, and the parallel view direction in MC. */
  float EyeMC[3] = { 0.0f, 0.0f, 0.0f };
  float ViewDirMC[3] = { 0.0f, 0.0f, -1.0f };
  int ViewportOrigin[2] = { 0, 0 };
  int ViewportSize[2] = { 1, 1 };
  bool Parallel = false;
  /** The camera's clipping range (VC distances). */
  double DepthRange[2] = { 0.0, 1.0 };
  double Shift[3] = { 0.0, 0.0, 0.0 };

private:
  vtkSLIMFrameGeometry(const vtkSLIMFrameGeometry&) = delete;
  void operator=(const vtkSLIMFrameGeometry&) = delete;

  void ComputeRays();
};

#endif
