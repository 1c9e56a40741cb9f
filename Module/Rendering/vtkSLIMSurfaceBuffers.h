// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMSurfaceBuffers
 * @brief   The blended surface of a vtkSLIMMapper frame from its render targets (no GL).
 *
 * What the resolve pass computes per pixel, on the CPU, from the targets read back by
 * vtkSLIMMapper::GetSurfaceBuffers(): the blended point on the pixel's ray, its depth and
 * its normal, as point arrays of an image of the viewport's size: `Depth` (float; distance
 * along the ray from the eye, or from the near-plane point under parallel projection; NaN
 * where no hit), `Position` (3 floats, world), `Normal` (3 floats, world, toward the
 * viewer), `Mask` (unsigned char, 1 where hit), the layout of vtkSLIMRayCaster's output;
 * and, for diagnostics, the pass-1 hit under each pixel: `HitNode` (float, its node id, -1
 * where none), `WeightSum` (float, the blend's sum of weights there) and `HitPosition` (3
 * floats, world; the ray's start where none).
 *
 * @sa vtkSLIMMapper vtkSLIMFrameGeometry vtkSLIMRenderTargets
 */
#ifndef vtkSLIMSurfaceBuffers_h
#define vtkSLIMSurfaceBuffers_h

#include "vtkSLIMRenderingModule.h" // For export macro

class vtkImageData;
class vtkSLIMFrameGeometry;

class VTKSLIMRENDERING_EXPORT vtkSLIMSurfaceBuffers
{
public:
  /**
   * Fill `buffers` (w x h, row 0 at the bottom) from the targets' contents: `hit` (2 floats
   * per pixel: t, node id + 1), `gradient` (4: sum w grad f, sum w), `offset`
   * (`offsetComponents` per pixel: sum w s, or for the function blend (4) the summed ray
   * polynomial's a, b, c), `curvature` (4, function blend only, else nullptr: sum w M D,
   * sum w R); `proximity` the mapper's ProximityFactor. Null `hit` means no hit anywhere.
   * `refinedHits`: the hits are refined ones (roots of a blend already), kept where no root
   * lies within reach (the resolve's slimRefinedHits). `hitsGate`: the blend of hits' gate
   * (vtkSLIMMapper::HitsBlendGate): no surface where sum w is below it.
   */
  static void Reconstruct(const vtkSLIMFrameGeometry& frame,
    int w,
    int h,
    const float* hit,
    const float* gradient,
    const float* offset,
    int offsetComponents,
    const float* curvature,
    double proximity,
    vtkImageData* buffers,
    bool refinedHits = false,
    double hitsGate = 0.0);
};

#endif
