// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim bench render`: projected sphere areas (billboard tightness). The C++ twin of the
// billboard bound of vtkSLIMBillboardGS.glsl / vtkSLIMBillboardBound, the exact projected
// area of a sphere, and llvmpipe's count of fragment-shader invocations per billboard (see
// SlimBenchBillboards.h).
#include "SlimBenchBillboards.h"
#include "SlimBench.h"
#include "SlimBenchCut.h"

#include "vtkSLIMMapper.h"
#include "vtkSLIMShaderMath.h"
#include "vtkSLIMTree.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace slim
{
namespace bench
{
namespace
{
struct View
{
  double WorldToView[16]; // row-major
  double Projection[16];  // row-major, view -> clip
  double Composite[16];   // row-major, world -> clip
  double Eye[3];
  bool Parallel;
  int Size[2];
};

View GetView(vtkRenderer* renderer, const int size[2])
{
  View view;
  vtkCamera* camera = renderer->GetActiveCamera();
  const double aspect = double(size[0]) / double(size[1]);
  vtkMatrix4x4::DeepCopy(view.WorldToView, camera->GetViewTransformMatrix());
  vtkMatrix4x4::DeepCopy(view.Projection, camera->GetProjectionTransformMatrix(aspect, -1, 1));
  vtkMatrix4x4::DeepCopy(
    view.Composite, camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  camera->GetPosition(view.Eye);
  view.Parallel = camera->GetParallelProjection() != 0;
  view.Size[0] = size[0];
  view.Size[1] = size[1];
  return view;
}

/// The billboard of vtkSLIMBillboardGS.glsl for a sphere (centre c in view coordinates,
/// radius r), in pixels [lo, hi] (x right, y up), clamped to the viewport: the tight box of
/// the projected sphere (perspective), centre +- r (parallel), the whole viewport when the
/// sphere reaches the eye plane. False when the shader emits nothing (outside the view,
/// behind the eye).
bool BillboardRect(const View& v,
  const double c[3],
  double r,
  double lo[2],
  double hi[2],
  bool& whole)
{
  // As the shaders: slimBillboardBound of vtkSLIMBillboardMath.glsl, in float through GLM;
  // c is in view coordinates already (the identity for MCVC), radius r, no margin.
  slimglsl::vec2 ndcLo, ndcHi;
  float depth = 0.0f, side = 0.0f;
  const bool kept = slimglsl::slimBillboardBound(slimglsl::vec4(c[0], c[1], c[2], r),
    slimglsl::mat4(1.0f),
    slimglsl::FromRowMajor(v.Projection),
    v.Parallel,
    1.0f,
    1.0f,
    slimglsl::vec2(v.Size[0], v.Size[1]),
    0.0f,
    ndcLo,
    ndcHi,
    depth,
    side);
  whole = !v.Parallel && slimglsl::slimSphereCoversView(float(-c[2]), float(r));
  for (int a = 0; a < 2; ++a)
  {
    lo[a] = (ndcLo[a] + 1.0) * 0.5 * v.Size[a];
    hi[a] = (ndcHi[a] + 1.0) * 0.5 * v.Size[a];
  }
  return kept;
}

/// Area in pixels of the projection of the sphere (centre c in view coordinates, radius
/// r), clipped to the viewport: the exact ellipse area when its bounding box lies inside
/// the viewport, else the clipped area integrated over quarter-pixel columns. A sphere
/// that reaches the eye plane counts as the whole viewport (the billboard does).
double ProjectedArea(const View& v, const double c[3], double r)
{
  const double* P = v.Projection;
  const double w = v.Size[0], h = v.Size[1];
  const double sx = 0.5 * w * P[0], sy = 0.5 * h * P[5]; // pixels per NDC-slope unit
  double lo[2], hi[2];
  bool whole = false;
  if (!BillboardRect(v, c, r, lo, hi, whole))
  {
    return 0.0;
  }
  if (whole)
  {
    return w * h;
  }
  const bool inside = lo[0] > 0 && lo[1] > 0 && hi[0] < w && hi[1] < h;
  const double step = 0.25;
  double area = 0.0;
  if (v.Parallel)
  {
    const double cx = (P[0] * c[0] + P[3] + 1) * 0.5 * w, cy = (P[5] * c[1] + P[7] + 1) * 0.5 * h;
    const double rx = r * sx, ry = r * sy;
    if (inside)
    {
      return Pi * rx * ry;
    }
    for (double x = lo[0] + 0.5 * step; x < hi[0]; x += step)
    {
      const double t = (x - cx) / rx;
      if (std::abs(t) < 1)
      {
        const double half = ry * std::sqrt(1 - t * t);
        area += step * std::max(0.0, std::min(h, cy + half) - std::max(0.0, cy - half));
      }
    }
    return area;
  }
  const double den = c[2] * c[2] - r * r;
  const double K = c[0] * c[0] + c[1] * c[1] + c[2] * c[2] - r * r;
  if (inside)
  {
    // Ellipse on the plane z = -1: pi r^2 sqrt(|o|^2 - r^2) / (o_z^2 - r^2)^(3/2).
    return Pi * r * r * std::sqrt(K) / std::pow(den, 1.5) * sx * sy;
  }
  // Direction d = (u, v, -1) is inside the cone when (d.o)^2 >= |d|^2 (|o|^2 - r^2).
  const double A = c[1] * c[1] - K; // < 0: the sphere is in front of the eye plane
  for (double x = lo[0] + 0.5 * step; x < hi[0]; x += step)
  {
    const double u = ((2 * x / w - 1) + P[2]) / P[0];
    const double e = u * c[0] - c[2];
    const double B = 2 * e * c[1];
    const double C = e * e - K * (u * u + 1);
    const double disc = B * B - 4 * A * C;
    if (disc <= 0 || A >= 0)
    {
      continue;
    }
    const double q = std::sqrt(disc);
    const double v0 = (-B + q) / (2 * A), v1 = (-B - q) / (2 * A);
    const double y0 = ((P[5] * std::min(v0, v1) - P[6]) + 1) * 0.5 * h;
    const double y1 = ((P[5] * std::max(v0, v1) - P[6]) + 1) * 0.5 * h;
    area += step * std::max(0.0, std::min(h, y1) - std::max(0.0, y0));
  }
  return area;
}

/// Pixel centres a rasterizer covers in [lo, hi) on one axis: first index, count.
void CoveredRange(double lo, double hi, long& first, long& count)
{
  first = static_cast<long>(std::ceil(lo - 0.5));
  count = std::max(0L, static_cast<long>(std::ceil(hi - 0.5)) - first);
}

/// What llvmpipe counts as fragment-shader invocations for one billboard drawn as a quad:
/// 16 for every 4x4 block that a triangle of the quad (a strip of two triangles split
/// along the diagonal from (hi.x, lo.y) to (lo.x, hi.y)) covers at least one pixel centre
/// of (Mesa's lp_rast.c adds 16 per shaded 4x4 block).
double LlvmpipeQuadBlockFragments(const double lo[2], const double hi[2])
{
  long i0, ni, j0, nj;
  CoveredRange(lo[0], hi[0], i0, ni);
  CoveredRange(lo[1], hi[1], j0, nj);
  if (ni == 0 || nj == 0)
  {
    return 0.0;
  }
  const long i1 = i0 + ni - 1, j1 = j0 + nj - 1;
  const double wx = hi[0] - lo[0], wy = hi[1] - lo[1];
  auto L = [&](long i, long j) { return (i + 0.5 - lo[0]) / wx + (j + 0.5 - lo[1]) / wy; };
  double blocks = 0.0;
  for (long by = j0 / 4; by <= j1 / 4; ++by)
  {
    const long ya = std::max(j0, 4 * by), yb = std::min(j1, 4 * by + 3);
    for (long bx = i0 / 4; bx <= i1 / 4; ++bx)
    {
      const long xa = std::max(i0, 4 * bx), xb = std::min(i1, 4 * bx + 3);
      blocks += (L(xa, ya) < 1.0 ? 1 : 0) + (L(xb, yb) >= 1.0 ? 1 : 0);
    }
  }
  return 16.0 * blocks;
}

/// The same for a point sprite (one primitive): 16 per 4x4 block holding a covered pixel
/// centre of the square [lo, hi).
double LlvmpipePointBlockFragments(const double lo[2], const double hi[2], int width, int height)
{
  long i0, ni, j0, nj;
  CoveredRange(std::max(lo[0], 0.0), std::min(hi[0], double(width)), i0, ni);
  CoveredRange(std::max(lo[1], 0.0), std::min(hi[1], double(height)), j0, nj);
  if (ni == 0 || nj == 0)
  {
    return 0.0;
  }
  const long bx = (i0 + ni - 1) / 4 - i0 / 4 + 1;
  const long by = (j0 + nj - 1) / 4 - j0 / 4 + 1;
  return 16.0 * double(bx) * double(by);
}

/// The mapper's cut for this view (same tree cut, same settings), and the summed
/// projected areas of the spheres its billboards must cover: R in pass 1, the blend
/// radius in pass 2. Nodes that the billboard shader skips as wholly back-facing
/// (oriented trees; the same bound as vtkSLIMBillboardGS.glsl) are left out.
Coverage CoverageOfView(vtkPolyData* tree, vtkSLIMMapper* mapper, const View& view)
{
  Coverage cov;
  std::vector<unsigned int> ids;
  if (!MapperCutNodes(tree, mapper, view.Composite, view.Size[1], view.Eye, view.Parallel, ids))
  {
    return cov;
  }
  cov.CutNodes = static_cast<vtkIdType>(ids.size());

  vtkDataArray* radius = tree->GetPointData()->GetArray(vtkSLIMTree::RadiusArrayName());
  vtkDataArray* coefs = tree->GetPointData()->GetArray(vtkSLIMTree::CoefficientsArrayName());
  const int orientation = mapper->GetOrientation();
  const bool oriented = orientation >= 0 ? orientation == 1 : vtkSLIMTree::IsOriented(tree);
  const double* M = view.WorldToView;
  const double viewDir[3] = { -M[8], -M[9], -M[10] }; // world direction of view -z
  const double factors[2] = { 1.0, mapper->GetBlendRadiusFactor() };
  const double support[2] = { 1.0, mapper->GetBlendRadiusFactor() + mapper->GetProximityFactor() };
  const double pointSize = mapper->GetEffectivePointSpriteSize();
  const double margin = mapper->GetPointSpriteMargin();
  for (unsigned int id : ids)
  {
    double p[3];
    tree->GetPoint(id, p);
    const double R = radius->GetTuple1(id);
    double c[3];
    for (int k = 0; k < 3; ++k)
    {
      c[k] = M[4 * k] * p[0] + M[4 * k + 1] * p[1] + M[4 * k + 2] * p[2] + M[4 * k + 3];
    }
    double a[10];
    coefs->GetTuple(id, a);
    for (int pass = 0; pass < 2; ++pass)
    {
      // As the billboard shaders: slimFacesAway of vtkSLIMBillboardMath.glsl.
      if (oriented &&
        slimglsl::slimFacesAway(slimglsl::vec4(p[0], p[1], p[2], R),
          slimglsl::vec4(a[0], a[1], a[2], a[3]),
          slimglsl::vec4(a[4], a[5], a[6], a[7]),
          slimglsl::vec2(a[8], a[9]),
          float(support[pass]),
          view.Parallel,
          slimglsl::vec3(view.Eye[0], view.Eye[1], view.Eye[2]),
          slimglsl::vec3(viewDir[0], viewDir[1], viewDir[2])))
      {
        continue; // faces away: no billboard
      }
      const double r = R * factors[pass];
      double lo[2], hi[2];
      bool whole = false;
      if (!BillboardRect(view, c, r, lo, hi, whole))
      {
        continue;
      }
      ++cov.Emitted[pass];
      cov.Area[pass] += ProjectedArea(view, c, r);
      // As vtkSLIMBillboardBound: a point sprite of the bound's larger side (plus the margin
      // for size rounding), centred on the bound, unless that exceeds the largest sprite.
      const double side = std::max(hi[0] - lo[0], hi[1] - lo[1]) + margin;
      const bool point = side <= pointSize;
      double slo[2], shi[2];
      for (int a = 0; a < 2; ++a)
      {
        const double mid = 0.5 * (lo[a] + hi[a]);
        slo[a] = point ? mid - 0.5 * side : lo[a];
        shi[a] = point ? mid + 0.5 * side : hi[a];
      }
      long i0, ni, j0, nj;
      CoveredRange(std::max(slo[0], 0.0), std::min(shi[0], double(view.Size[0])), i0, ni);
      CoveredRange(std::max(slo[1], 0.0), std::min(shi[1], double(view.Size[1])), j0, nj);
      cov.Rect[pass] += double(ni) * double(nj);
      cov.Blocks[pass] += point ? LlvmpipePointBlockFragments(slo, shi, view.Size[0], view.Size[1])
                                : LlvmpipeQuadBlockFragments(lo, hi);
    }
  }
  return cov;
}
} // namespace

Coverage ComputeCoverage(vtkPolyData* tree,
  vtkSLIMMapper* mapper,
  vtkRenderer* renderer,
  const int size[2])
{
  return CoverageOfView(tree, mapper, GetView(renderer, size));
}
}
}
