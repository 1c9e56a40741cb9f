// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMSurfaceBuffers.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkSLIMFrameGeometry.h"
#include "vtkSLIMShaderMath.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <limits>

namespace
{
vtkSmartPointer<vtkFloatArray> MakeFloatArray(const char* name, int comps, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(comps);
  a->SetNumberOfTuples(n);
  return a;
}
} // namespace

//------------------------------------------------------------------------------
void vtkSLIMSurfaceBuffers::Reconstruct(const vtkSLIMFrameGeometry& frame,
  int w,
  int h,
  const float* hit,
  const float* gradient,
  const float* offset,
  int oc,
  const float* curvature,
  double proximity,
  vtkImageData* buffers,
  bool refinedHits,
  double hitsGate)
{
  const size_t n = static_cast<size_t>(w) * h;
  buffers->Initialize();
  buffers->SetDimensions(w, h, 1);
  auto depth = MakeFloatArray("Depth", 1, static_cast<vtkIdType>(n));
  auto pos = MakeFloatArray("Position", 3, static_cast<vtkIdType>(n));
  auto normal = MakeFloatArray("Normal", 3, static_cast<vtkIdType>(n));
  // The pass-1 hit under the blended point, for diagnostics: its node (-1: none), the
  // blend's weight sum there and the hit's world position.
  auto node = MakeFloatArray("HitNode", 1, static_cast<vtkIdType>(n));
  auto weight = MakeFloatArray("WeightSum", 1, static_cast<vtkIdType>(n));
  auto hitPos = MakeFloatArray("HitPosition", 3, static_cast<vtkIdType>(n));
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetName("Mask");
  mask->SetNumberOfTuples(static_cast<vtkIdType>(n));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const double nearDistance = frame.DepthRange[0];
  for (size_t i = 0; i < n; ++i)
  {
    const float noHit[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
    const float* hp = hit ? &hit[2 * i] : noHit;
    const float* gp = hit ? &gradient[4 * i] : noHit;
    // The blended point on the pixel's ray, as the resolve pass computes it.
    const double x = static_cast<double>(i % static_cast<size_t>(w)) + 0.5;
    const double y = static_cast<double>(i / static_cast<size_t>(w)) + 0.5;
    double origin[3], direction[3];
    frame.PixelRay(x, y, origin, direction);
    bool covered = hp[1] > 0.0f && gp[3] > 0.0f;
    double shift = 0.0;
    if (covered && oc == 4)
    {
      // Function blend: the resolve shader's root and reach gate (slimSummedRoot of
      // vtkSLIMBlendMath.glsl), in float as on the GPU: no real root means the ray passes
      // the blended surface by near P; a root farther from P than the nodes' blend radius
      // is not theirs.
      const float* pp = &offset[4 * i];
      float root = 0.0f;
      const bool onRoot = slimglsl::slimSummedRoot(slimglsl::vec3(pp[0], pp[1], pp[2]),
        gp[3],
        curvature[4 * i + 3],
        static_cast<float>(proximity),
        slimglsl::vec3(direction[0], direction[1], direction[2]),
        root);
      // Refined hits are roots of the previous blend already: they stay without a root.
      covered = onRoot || refinedHits;
      shift = onRoot ? root : 0.0f;
    }
    else if (covered)
    {
      // The blend of hits, and its gate (the resolve's slimHitsGate).
      shift = offset[oc * i] / gp[3];
      covered = gp[3] >= static_cast<float>(hitsGate);
    }
    const vtkIdType id = static_cast<vtkIdType>(i);
    mask->SetValue(id, covered ? 1 : 0);
    node->SetValue(id, hp[1] - 1.0f);
    weight->SetValue(id, gp[3]);
    {
      double pc[4] = { 0.0, 0.0, 0.0, 1.0 };
      for (int k = 0; k < 3; ++k)
      {
        pc[k] = origin[k] + static_cast<double>(hp[0]) * direction[k];
      }
      double pv[4], pw[4];
      frame.MCVC->MultiplyPoint(pc, pv);
      frame.VCWC->MultiplyPoint(pv, pw);
      hitPos->SetTuple3(id, pw[0] / pw[3], pw[1] / pw[3], pw[2] / pw[3]);
    }
    if (!covered)
    {
      depth->SetValue(id, nan);
      pos->SetTuple3(id, nan, nan, nan);
      normal->SetTuple3(id, 0.0, 0.0, 0.0);
      continue;
    }
    const double t = static_cast<double>(hp[0]) + shift;
    double mc[4] = { 0.0, 0.0, 0.0, 1.0 };
    for (int k = 0; k < 3; ++k)
    {
      mc[k] = origin[k] + t * direction[k];
    }
    double vc[4];
    frame.MCVC->MultiplyPoint(mc, vc);
    double g[3] = { 0.0, 0.0, 0.0 };
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        // Function blend: the summed gradient moved from P to the blended point.
        const double gc = gp[c] + (oc == 4 ? 2.0 * shift * curvature[4 * i + c] : 0.0);
        g[r] += frame.GradientToVC->GetElement(r, c) * gc;
      }
    }
    vtkMath::Normalize(g);
    const double view[3] = {
      frame.Parallel ? 0.0 : vc[0], frame.Parallel ? 0.0 : vc[1], frame.Parallel ? -1.0 : vc[2]
    };
    if (vtkMath::Dot(g, view) > 0.0)
    {
      g[0] = -g[0];
      g[1] = -g[1];
      g[2] = -g[2];
    }
    depth->SetValue(id,
      static_cast<float>(frame.Parallel ? -vc[2] - nearDistance : std::sqrt(vtkMath::Dot(vc, vc))));
    double wc[4];
    frame.VCWC->MultiplyPoint(vc, wc);
    pos->SetTuple3(id, wc[0] / wc[3], wc[1] / wc[3], wc[2] / wc[3]);
    double gw[3];
    for (int r = 0; r < 3; ++r)
    {
      gw[r] = frame.VCWC->GetElement(r, 0) * g[0] + frame.VCWC->GetElement(r, 1) * g[1] +
        frame.VCWC->GetElement(r, 2) * g[2];
    }
    vtkMath::Normalize(gw);
    normal->SetTuple(id, gw);
  }
  buffers->GetPointData()->AddArray(depth);
  buffers->GetPointData()->AddArray(pos);
  buffers->GetPointData()->AddArray(normal);
  buffers->GetPointData()->AddArray(mask);
  buffers->GetPointData()->AddArray(node);
  buffers->GetPointData()->AddArray(weight);
  buffers->GetPointData()->AddArray(hitPos);
}
