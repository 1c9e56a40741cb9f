// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMFrameGeometry, the mapper's per-frame math, without OpenGL:
//  - the pixel rays pass through the points that project to their pixels (perspective and
//    parallel, with an actor matrix and a tree shift), and start at the eye or the near
//    plane;
//  - the radius scale is the actor's largest scale;
//  - the resolve rectangle holds the projection of the box, and is the whole viewport when
//    the box reaches behind the eye;
//  - MayNeedQuads never says no for a sphere whose projection exceeds the point size;
//  - ModelToClip maps tree coordinates as MCDC maps shifted ones.
#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkSLIMFrameGeometry.h"
#include "vtkTransform.h"

#include "slimTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace
{
using slimtest::Expect;

struct Setup
{
  vtkNew<vtkCamera> Camera;
  vtkNew<vtkTransform> Actor;
  double Shift[3] = { 0.3, -0.2, 0.5 };
  int Origin[2] = { 7, 3 };
  int Size[2] = { 320, 200 };
  vtkSLIMFrameGeometry Frame;

  void Compute(bool parallel)
  {
    this->Camera->SetPosition(1.0, 2.0, 8.0);
    this->Camera->SetFocalPoint(0.2, 0.1, 0.0);
    this->Camera->SetViewUp(0.1, 1.0, 0.0);
    this->Camera->SetViewAngle(35.0);
    this->Camera->SetParallelProjection(parallel);
    this->Camera->SetParallelScale(2.5);
    this->Camera->SetClippingRange(2.0, 20.0);
    this->Actor->Identity();
    this->Actor->Translate(0.1, 0.2, -0.3);
    this->Actor->RotateWXYZ(20.0, 0.3, 1.0, 0.2);
    this->Actor->Scale(1.5, 0.8, 1.1);
    const double aspect = static_cast<double>(this->Size[0]) / this->Size[1];
    this->Frame.Compute(this->Camera->GetViewTransformMatrix(),
      this->Camera->GetProjectionTransformMatrix(aspect, -1.0, 1.0),
      this->Actor->GetMatrix(),
      this->Shift,
      this->Origin,
      this->Size,
      parallel,
      this->Camera->GetClippingRange());
  }

  // Viewport pixel (gl_FragCoord less the viewport origin) of shifted model point p.
  void Pixel(const double p[3], double& x, double& y) const
  {
    const double in[4] = { p[0], p[1], p[2], 1.0 };
    double clip[4];
    this->Frame.MCDC->MultiplyPoint(in, clip);
    x = 0.5 * (clip[0] / clip[3] + 1.0) * this->Size[0];
    y = 0.5 * (clip[1] / clip[3] + 1.0) * this->Size[1];
  }
};

double DistanceToRay(const double p[3], const double o[3], const double d[3])
{
  double v[3] = { p[0] - o[0], p[1] - o[1], p[2] - o[2] };
  double c[3];
  vtkMath::Cross(v, d, c);
  return vtkMath::Norm(c) / vtkMath::Norm(d);
}
} // namespace

int TestSLIMFrameGeometry(int, char*[])
{
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(11);
  auto uniform = [&](double lo, double hi)
  {
    random->Next();
    return random->GetRangeValue(lo, hi);
  };

  for (bool parallel : { false, true })
  {
    const std::string kind = parallel ? "parallel" : "perspective";
    Setup s;
    s.Compute(parallel);
    const vtkSLIMFrameGeometry& f = s.Frame;

    // Rays through projected points.
    double worst = 0.0;
    for (int i = 0; i < 200; ++i)
    {
      const double p[3] = { uniform(-1.5, 1.5), uniform(-1.5, 1.5), uniform(-1.5, 1.5) };
      double x, y;
      s.Pixel(p, x, y);
      double o[3], d[3];
      f.PixelRay(x, y, o, d);
      worst = std::max(worst, DistanceToRay(p, o, d));
      // The point lies ahead along the ray.
      const double ahead[3] = { p[0] - o[0], p[1] - o[1], p[2] - o[2] };
      Expect(vtkMath::Dot(ahead, d) > 0.0, kind + ": point behind its pixel's ray origin");
    }
    Expect(worst < 1e-9, kind + ": ray misses its point by " + std::to_string(worst));

    // Origin: the eye (perspective), or a point of the near plane (parallel).
    double o[3], d[3];
    f.PixelRay(0.5 * s.Size[0], 0.5 * s.Size[1], o, d);
    double vc[4];
    const double oh[4] = { o[0], o[1], o[2], 1.0 };
    f.MCVC->MultiplyPoint(oh, vc);
    if (parallel)
    {
      Expect(std::abs(-vc[2] / vc[3] - 2.0) < 1e-9,
        kind + ": ray origin not on the near plane (z " + std::to_string(vc[2]) + ")");
      const double dh[4] = { d[0], d[1], d[2], 0.0 };
      double dv[4];
      f.MCVC->MultiplyPoint(dh, dv);
      Expect(std::abs(dv[2] + 1.0) < 1e-9, kind + ": direction's VC z is not -1");
    }
    else
    {
      Expect(vtkMath::Norm(vc) < 1e-9, kind + ": ray origin is not the eye");
      const double eye[3] = { f.EyeMC[0], f.EyeMC[1], f.EyeMC[2] };
      Expect(std::sqrt(vtkMath::Distance2BetweenPoints(eye, o)) < 1e-5,
        kind + ": EyeMC is not the ray origin");
    }

    // The actor's largest scale.
    Expect(std::abs(f.RadiusScale - 1.5) < 1e-9,
      kind + ": radius scale " + std::to_string(f.RadiusScale) + ", expected 1.5");

    // The resolve rectangle holds the projected box.
    const double box[6] = { -0.4, 0.3, -0.2, 0.5, -0.6, 0.1 };
    float rect[4];
    f.ResolveRect(box, rect);
    for (int corner = 0; corner < 8; ++corner)
    {
      const double p[3] = {
        box[(corner & 1) ? 1 : 0], box[(corner & 2) ? 3 : 2], box[(corner & 4) ? 5 : 4]
      };
      double x, y;
      s.Pixel(p, x, y);
      const double nx = 2.0 * x / s.Size[0] - 1.0;
      const double ny = 2.0 * y / s.Size[1] - 1.0;
      Expect(nx >= rect[0] && nx <= rect[2] && ny >= rect[1] && ny <= rect[3],
        kind + ": box corner outside the resolve rectangle");
    }
    Expect(rect[2] - rect[0] < 1.5 && rect[3] - rect[1] < 1.5,
      kind + ": resolve rectangle of a small box is not small");

    // MayNeedQuads bounds the projected size of every sphere of the drawn set.
    int missed = 0;
    for (int i = 0; i < 300; ++i)
    {
      const double c[3] = { uniform(-1.0, 1.0), uniform(-1.0, 1.0), uniform(-1.0, 1.0) };
      const double r = std::pow(10.0, uniform(-3.0, 0.0));
      const double maxPointSize = std::pow(2.0, uniform(2.0, 9.0));
      const double centers[6] = { c[0], c[0], c[1], c[1], c[2], c[2] };
      // Brute force: the projected extent of points of the sphere (actor-scaled in MC).
      double lo[2] = { 1e300, 1e300 };
      double hi[2] = { -1e300, -1e300 };
      for (int k = 0; k < 400; ++k)
      {
        double u[3] = { uniform(-1.0, 1.0), uniform(-1.0, 1.0), uniform(-1.0, 1.0) };
        vtkMath::Normalize(u);
        const double p[3] = { c[0] + r * u[0], c[1] + r * u[1], c[2] + r * u[2] };
        double x, y;
        s.Pixel(p, x, y);
        lo[0] = std::min(lo[0], x);
        lo[1] = std::min(lo[1], y);
        hi[0] = std::max(hi[0], x);
        hi[1] = std::max(hi[1], y);
      }
      const double side = std::max(hi[0] - lo[0], hi[1] - lo[1]);
      if (side > maxPointSize && side < s.Size[0] && !f.MayNeedQuads(1.0, r, centers, maxPointSize))
      {
        ++missed;
      }
    }
    Expect(missed == 0,
      kind + ": MayNeedQuads said no for " + std::to_string(missed) +
        " spheres larger than the point size");
    const double far[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
    Expect(!f.MayNeedQuads(1.0, 1e-4, far, 64.0), kind + ": a tiny sphere needs quads");

    // ModelToClip takes tree coordinates: shifted + Shift.
    double m[16];
    f.ModelToClip(m);
    const double p[4] = { 0.2, -0.1, 0.3, 1.0 };
    const double tree[4] = { p[0] + s.Shift[0], p[1] + s.Shift[1], p[2] + s.Shift[2], 1.0 };
    double a[4], b[4];
    f.MCDC->MultiplyPoint(p, a);
    vtkMatrix4x4::MultiplyPoint(m, tree, b);
    double diff = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      diff = std::max(diff, std::abs(a[k] - b[k]));
    }
    Expect(diff < 1e-12, kind + ": ModelToClip differs from MCDC of the shifted point");
  }

  // A box reaching behind the eye: the whole viewport.
  {
    Setup s;
    s.Compute(false);
    const double box[6] = { -1.0, 1.0, -1.0, 1.0, -1.0, 40.0 };
    float rect[4];
    s.Frame.ResolveRect(box, rect);
    Expect(rect[0] == -1.0f && rect[1] == -1.0f && rect[2] == 1.0f && rect[3] == 1.0f,
      "box behind the eye: resolve rectangle is not the whole viewport");
  }

  if (slimtest::Failures() == 0)
  {
    std::cout << "vtkSLIMFrameGeometry: all checks passed\n";
  }
  return slimtest::ExitCode();
}
