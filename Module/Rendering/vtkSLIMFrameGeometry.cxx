// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMFrameGeometry.h"

#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
vtkSLIMFrameGeometry::vtkSLIMFrameGeometry()
{
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->RayOrigin[r][c] = 0.0;
      this->RayDirection[r][c] = 0.0;
    }
  }
}

//------------------------------------------------------------------------------
vtkSLIMFrameGeometry::~vtkSLIMFrameGeometry() = default;

//------------------------------------------------------------------------------
void vtkSLIMFrameGeometry::Compute(const vtkMatrix4x4* worldToView,
  const vtkMatrix4x4* viewToDisplay,
  const vtkMatrix4x4* modelToWorld,
  const double shift[3],
  const int viewportOrigin[2],
  const int viewportSize[2],
  bool parallel,
  const double clippingRange[2])
{
  for (int k = 0; k < 2; ++k)
  {
    this->ViewportOrigin[k] = viewportOrigin[k];
    this->ViewportSize[k] = std::max(viewportSize[k], 1);
    this->DepthRange[k] = clippingRange[k];
  }
  std::copy(shift, shift + 3, this->Shift);
  this->Parallel = parallel;

  vtkMatrix4x4::Invert(worldToView, this->VCWC);
  this->VCDC->DeepCopy(viewToDisplay);
  vtkNew<vtkMatrix4x4> mcwc;
  if (modelToWorld)
  {
    mcwc->DeepCopy(modelToWorld);
  }
  vtkNew<vtkMatrix4x4> shiftMatrix;
  for (int k = 0; k < 3; ++k)
  {
    shiftMatrix->SetElement(k, 3, shift[k]);
  }
  vtkMatrix4x4::Multiply4x4(mcwc, shiftMatrix, mcwc);
  vtkMatrix4x4::Multiply4x4(worldToView, mcwc, this->MCVC);
  vtkMatrix4x4::Invert(this->MCVC, this->VCMC);
  vtkMatrix4x4::Multiply4x4(this->VCDC, this->MCVC, this->MCDC);
  vtkMatrix4x4::Invert(this->VCDC, this->DCVC);

  const double eyeVC[4] = { 0.0, 0.0, 0.0, 1.0 };
  const double viewVC[4] = { 0.0, 0.0, -1.0, 0.0 };
  double eye[4], view[4];
  this->VCMC->MultiplyPoint(eyeVC, eye);
  this->VCMC->MultiplyPoint(viewVC, view);
  vtkMath::Normalize(view);
  for (int k = 0; k < 3; ++k)
  {
    this->EyeMC[k] = static_cast<float>(eye[k] / eye[3]);
    this->ViewDirMC[k] = static_cast<float>(view[k]);
  }

  double m3[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m3[r][c] = this->MCVC->GetElement(r, c);
      // Gradients are covectors: MC -> VC by the inverse transpose.
      this->GradientToVC->SetElement(r, c, this->VCMC->GetElement(c, r));
    }
  }
  double u[3][3], sigma[3], vt[3][3];
  vtkMath::SingularValueDecomposition3x3(m3, u, sigma, vt);
  this->RadiusScale = std::max({ std::abs(sigma[0]), std::abs(sigma[1]), std::abs(sigma[2]) });
  this->ComputeRays();
}

//------------------------------------------------------------------------------
// The eye ray of the viewport's pixels as affine maps of (1, x, y): exact for perspective
// and parallel projections (VTK's DCVC keeps w fixed on a plane of constant NDC z).
void vtkSLIMFrameGeometry::ComputeRays()
{
  const double px[3][2] = { { 0.0, 0.0 }, { 1.0, 0.0 }, { 0.0, 1.0 } };
  double origin[3][3];
  double direction[3][3];
  for (int i = 0; i < 3; ++i)
  {
    const double ndc[4] = { 2.0 * px[i][0] / this->ViewportSize[0] - 1.0,
      2.0 * px[i][1] / this->ViewportSize[1] - 1.0,
      -1.0,
      1.0 };
    double q[4];
    this->DCVC->MultiplyPoint(ndc, q);
    // Parallel: the direction from the near to the far plane (not always -z: view shear),
    // scaled to -1 in z.
    const double farNdc[4] = { ndc[0], ndc[1], 1.0, 1.0 };
    double f[4];
    this->DCVC->MultiplyPoint(farNdc, f);
    const double along[3] = {
      f[0] / f[3] - q[0] / q[3], f[1] / f[3] - q[1] / q[3], f[2] / f[3] - q[2] / q[3]
    };
    const double dz = along[2] != 0.0 ? -along[2] : 1.0;
    const double originVC[4] = { this->Parallel ? q[0] / q[3] : 0.0,
      this->Parallel ? q[1] / q[3] : 0.0,
      this->Parallel ? q[2] / q[3] : 0.0,
      1.0 };
    const double dirVC[4] = { this->Parallel ? along[0] / dz : q[0] / q[3],
      this->Parallel ? along[1] / dz : q[1] / q[3],
      this->Parallel ? -1.0 : q[2] / q[3],
      0.0 };
    double o[4];
    double d[4];
    this->VCMC->MultiplyPoint(originVC, o);
    this->VCMC->MultiplyPoint(dirVC, d);
    for (int k = 0; k < 3; ++k)
    {
      origin[i][k] = o[k] / o[3];
      direction[i][k] = d[k];
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    this->RayOrigin[k][0] = origin[0][k];
    this->RayOrigin[k][1] = origin[1][k] - origin[0][k];
    this->RayOrigin[k][2] = origin[2][k] - origin[0][k];
    this->RayDirection[k][0] = direction[0][k];
    this->RayDirection[k][1] = direction[1][k] - direction[0][k];
    this->RayDirection[k][2] = direction[2][k] - direction[0][k];
  }
}

//------------------------------------------------------------------------------
void vtkSLIMFrameGeometry::PixelRay(double x, double y, double origin[3], double direction[3]) const
{
  for (int k = 0; k < 3; ++k)
  {
    origin[k] = this->RayOrigin[k][0] + x * this->RayOrigin[k][1] + y * this->RayOrigin[k][2];
    direction[k] =
      this->RayDirection[k][0] + x * this->RayDirection[k][1] + y * this->RayDirection[k][2];
  }
}

//------------------------------------------------------------------------------
// Per axis the bound is P_aa W_a r |c| / (D^2 - r^2): the largest radius r, the nearest
// depth D and the farthest distance |c| of the centres' bounding box.
bool vtkSLIMFrameGeometry::MayNeedQuads(double factor,
  double maxRadius,
  const double centerBounds[6],
  double maxPointSize) const
{
  const double width = this->ViewportSize[0];
  const double height = this->ViewportSize[1];
  // The billboard square is at most the viewport plus a pixel.
  if (std::max(width, height) + 2.0 <= maxPointSize)
  {
    return false;
  }
  const double r = maxRadius * this->RadiusScale * factor;
  const double scale = std::max(std::abs(this->VCDC->GetElement(0, 0)) * width,
    std::abs(this->VCDC->GetElement(1, 1)) * height);
  double bound = 0.0;
  if (this->Parallel)
  {
    bound = scale * r;
  }
  else
  {
    double nearest = VTK_DOUBLE_MAX;
    double farthest = 0.0;
    for (int corner = 0; corner < 8; ++corner)
    {
      const double p[4] = { centerBounds[(corner & 1) ? 1 : 0],
        centerBounds[(corner & 2) ? 3 : 2],
        centerBounds[(corner & 4) ? 5 : 4],
        1.0 };
      double v[4];
      this->MCVC->MultiplyPoint(p, v);
      nearest = std::min(nearest, -v[2]);
      farthest = std::max(farthest, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    }
    if (nearest <= 1.001 * r)
    {
      return true;
    }
    bound = scale * r * farthest / (nearest * nearest - r * r);
  }
  return bound + 1.0 > maxPointSize;
}

//------------------------------------------------------------------------------
void vtkSLIMFrameGeometry::ResolveRect(const double sphereBounds[6], float rect[4]) const
{
  double lo[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double hi[2] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  bool whole = false;
  for (int corner = 0; corner < 8 && !whole; ++corner)
  {
    const double p[4] = { sphereBounds[(corner & 1) ? 1 : 0],
      sphereBounds[(corner & 2) ? 3 : 2],
      sphereBounds[(corner & 4) ? 5 : 4],
      1.0 };
    double clip[4];
    this->MCDC->MultiplyPoint(p, clip);
    if (clip[3] <= 1e-9 * std::abs(clip[2]) || clip[3] <= 0.0)
    {
      whole = true;
      break;
    }
    for (int a = 0; a < 2; ++a)
    {
      lo[a] = std::min(lo[a], clip[a] / clip[3]);
      hi[a] = std::max(hi[a], clip[a] / clip[3]);
    }
  }
  for (int a = 0; a < 2; ++a)
  {
    const double margin = 2.0 / this->ViewportSize[a];
    rect[a] = whole ? -1.0f : static_cast<float>(std::max(-1.0, lo[a] - margin));
    rect[a + 2] = whole ? 1.0f : static_cast<float>(std::min(1.0, hi[a] + margin));
  }
}

//------------------------------------------------------------------------------
void vtkSLIMFrameGeometry::ModelToClip(double matrix[16]) const
{
  vtkNew<vtkMatrix4x4> unshift;
  for (int k = 0; k < 3; ++k)
  {
    unshift->SetElement(k, 3, -this->Shift[k]);
  }
  vtkNew<vtkMatrix4x4> modelToClip;
  vtkMatrix4x4::Multiply4x4(this->MCDC, unshift, modelToClip);
  std::copy(modelToClip->GetData(), modelToClip->GetData() + 16, matrix);
}
