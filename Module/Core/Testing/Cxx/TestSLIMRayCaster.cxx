// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMRayCaster: per-pixel depth, position and normal of a one-node sphere against
// the analytic ray-sphere intersection (perspective and parallel), a torus tree against
// sphere tracing of the true torus, orientation, no false hits outside the supports, a
// camera that sees nothing, VTK's Phong shading (headlight and light kit) computed
// independently, and the same image for 1 and 2 threads.
#include "vtkSLIMRayCaster.h"

#include "slimSyntheticTrees.h"
#include "slimTestUtilities.h"
#include "vtkSLIMImplicitFunction.h"
#include "vtkSLIMTree.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using slimtest::Expect;

/// One node, f = |y|^2 - r^2 around c, support radius R.
vtkSmartPointer<vtkPolyData> OneNodeSphere(const double c[3],
  double r,
  double R,
  bool oriented = true)
{
  std::vector<vtkSLIMNode> nodes(1);
  std::copy(c, c + 3, nodes[0].Center);
  nodes[0].Radius = R;
  nodes[0].Coefficients[0] = nodes[0].Coefficients[1] = nodes[0].Coefficients[2] = 1.0;
  nodes[0].Coefficients[9] = -r * r;
  return vtkSLIMTree::FromNodes(nodes, oriented);
}

/// The pixel ray computed from the camera's geometry (not from its matrices): origin
/// (eye for perspective, near-plane point for parallel) and unit direction.
void PixelRay(vtkCamera* cam, int w, int h, int i, int j, double o[3], double d[3])
{
  double eye[3], fp[3], up[3], fwd[3], right[3];
  cam->GetPosition(eye);
  cam->GetFocalPoint(fp);
  cam->GetViewUp(up);
  for (int k = 0; k < 3; ++k)
  {
    fwd[k] = fp[k] - eye[k];
  }
  vtkMath::Normalize(fwd);
  vtkMath::Cross(fwd, up, right);
  vtkMath::Normalize(right);
  vtkMath::Cross(right, fwd, up);
  const double x = (i + 0.5) / w * 2 - 1, y = (j + 0.5) / h * 2 - 1;
  const double aspect = static_cast<double>(w) / h;
  if (cam->GetParallelProjection())
  {
    const double s = cam->GetParallelScale();
    const double nearDist = cam->GetClippingRange()[0];
    for (int k = 0; k < 3; ++k)
    {
      o[k] = eye[k] + nearDist * fwd[k] + x * s * aspect * right[k] + y * s * up[k];
      d[k] = fwd[k];
    }
    return;
  }
  const double t = std::tan(vtkMath::RadiansFromDegrees(0.5 * cam->GetViewAngle()));
  for (int k = 0; k < 3; ++k)
  {
    o[k] = eye[k];
    d[k] = fwd[k] + x * t * aspect * right[k] + y * t * up[k];
  }
  vtkMath::Normalize(d);
}

/// Nearest ray-sphere hit distance t >= tmin, or -1; `disc` returns the discriminant.
double RaySphere(const double o[3],
  const double d[3],
  const double c[3],
  double r,
  double tmin,
  double& disc)
{
  double oc[3] = { o[0] - c[0], o[1] - c[1], o[2] - c[2] };
  const double b = vtkMath::Dot(oc, d);
  const double cc = vtkMath::Dot(oc, oc) - r * r;
  disc = b * b - cc;
  if (disc < 0)
  {
    return -1;
  }
  const double q = std::sqrt(disc);
  if (-b - q >= tmin)
  {
    return -b - q;
  }
  return -b + q >= tmin ? -b + q : -1;
}

vtkImageData* Cast(vtkSLIMRayCaster* caster)
{
  caster->Update();
  return caster->GetOutput();
}

void CheckSphere(bool parallel)
{
  const std::string what = parallel ? "parallel sphere: " : "perspective sphere: ";
  const double c[3] = { 0.1, -0.2, 0.05 };
  const double r = 0.5;
  auto tree = OneNodeSphere(c, r, 1.0);
  vtkNew<vtkCamera> cam;
  cam->SetPosition(0.4, 0.3, 3.0);
  cam->SetFocalPoint(c);
  cam->SetViewUp(0.1, 1, 0);
  cam->SetViewAngle(28);
  cam->SetClippingRange(1.0, 6.0);
  if (parallel)
  {
    cam->ParallelProjectionOn();
    cam->SetParallelScale(0.7);
  }
  const int w = 64, h = 48;
  vtkNew<vtkSLIMRayCaster> caster;
  caster->SetInputData(tree);
  caster->SetCamera(cam);
  caster->SetImageSize(w, h);
  vtkImageData* img = Cast(caster);
  int dims[3];
  img->GetDimensions(dims);
  Expect(dims[0] == w && dims[1] == h && dims[2] == 1, what + "image size");
  auto* depth = vtkFloatArray::SafeDownCast(img->GetPointData()->GetArray("Depth"));
  auto* pos = vtkFloatArray::SafeDownCast(img->GetPointData()->GetArray("Position"));
  auto* nrm = vtkFloatArray::SafeDownCast(img->GetPointData()->GetArray("Normal"));
  auto* mask = vtkUnsignedCharArray::SafeDownCast(img->GetPointData()->GetArray("Mask"));
  Expect(depth && pos && nrm && mask && img->GetPointData()->GetScalars() &&
      std::string(img->GetPointData()->GetScalars()->GetName()) == "Colors",
    what + "output arrays");
  if (!depth || !pos || !nrm || !mask)
  {
    return;
  }
  int hits = 0, maskErrors = 0, depthErrors = 0, normalErrors = 0;
  double worstDepth = 0.0;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const vtkIdType p = j * w + i;
      double o[3], d[3], disc;
      PixelRay(cam, w, h, i, j, o, d);
      const double t = RaySphere(o, d, c, r, 0.0, disc);
      const bool expected = t >= 0;
      const bool got = mask->GetValue(p) == 1;
      if (expected != got)
      {
        // Only a grazing ray may disagree.
        maskErrors += disc > 1e-6 ? 1 : 0;
        if (disc > 1e-6)
        {
          std::cout << "  pixel " << i << ", " << j << ": expected " << expected << " t " << t
                    << " disc " << disc << "\n";
        }
        continue;
      }
      if (!got)
      {
        Expect(std::isnan(depth->GetValue(p)), what + "NaN depth where no hit");
        continue;
      }
      ++hits;
      const double err = std::abs(depth->GetValue(p) - t);
      worstDepth = std::max(worstDepth, err);
      depthErrors += err > 1e-5 * (1 + t) ? 1 : 0;
      double x[3], n[3], g[3];
      for (int k = 0; k < 3; ++k)
      {
        x[k] = o[k] + t * d[k];
        n[k] = (x[k] - c[k]) / r;
        g[k] = nrm->GetComponent(p, k);
      }
      normalErrors += vtkMath::Dot(n, g) < 1 - 1e-6 ? 1 : 0;
      for (int k = 0; k < 3; ++k)
      {
        depthErrors += std::abs(pos->GetComponent(p, k) - x[k]) > 1e-5 ? 1 : 0;
      }
    }
  }
  std::cout << what << hits << " hits, worst depth error " << worstDepth << "\n";
  Expect(hits > 300, what + "enough hits");
  vtkIdType ones = 0;
  for (vtkIdType p = 0; p < mask->GetNumberOfValues(); ++p)
  {
    ones += mask->GetValue(p);
  }
  Expect(caster->GetLastNumberOfHits() == ones, what + "hit count");
  Expect(
    maskErrors == 0, what + std::to_string(maskErrors) + " mask errors away from the silhouette");
  Expect(depthErrors == 0, what + std::to_string(depthErrors) + " depth/position errors");
  Expect(normalErrors == 0, what + std::to_string(normalErrors) + " normal errors");
}

void CheckTorus()
{
  slimtest::Torus torus;
  auto tree = slimtest::MakeTorusTree(torus, 120, 48, false);
  vtkNew<vtkCamera> cam;
  cam->SetPosition(0.5, -2.5, 2.0);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 0, 1);
  cam->SetViewAngle(40);
  cam->SetClippingRange(0.5, 8.0);
  const int w = 60, h = 50;
  vtkNew<vtkSLIMRayCaster> caster;
  caster->SetInputData(tree);
  caster->SetCamera(cam);
  caster->SetImageSize(w, h);
  vtkImageData* img = Cast(caster);
  auto* depth = img->GetPointData()->GetArray("Depth");
  auto* pos = img->GetPointData()->GetArray("Position");
  auto* nrm = img->GetPointData()->GetArray("Normal");
  auto* mask = img->GetPointData()->GetArray("Mask");
  double b[6];
  caster->GetImplicitFunction()->GetSupportBounds(b);
  const double diag = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  // Sphere tracing of the true torus gives the expected hit and distance of every pixel.
  std::vector<double> expectedT(static_cast<size_t>(w) * h, -1.0);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      double o[3], d[3];
      PixelRay(cam, w, h, i, j, o, d);
      double t = 0.0;
      for (int it = 0; it < 5000 && t < 8.0; ++it)
      {
        const double x[3] = { o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2] };
        const double s = torus.Distance(x);
        if (s < 1e-12)
        {
          expectedT[j * w + i] = t;
          break;
        }
        t += s;
      }
    }
  }
  // A pixel on the silhouette (a neighbour differs) may go either way.
  auto silhouette = [&](int i, int j)
  {
    const bool e = expectedT[j * w + i] >= 0;
    for (int dj = -1; dj <= 1; ++dj)
    {
      for (int di = -1; di <= 1; ++di)
      {
        const int ii = i + di, jj = j + dj;
        if (ii >= 0 && jj >= 0 && ii < w && jj < h && (expectedT[jj * w + ii] >= 0) != e)
        {
          return true;
        }
      }
    }
    return false;
  };
  int hits = 0, maskErrors = 0, surfaceErrors = 0, normalErrors = 0;
  double worst = 0.0;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const vtkIdType p = j * w + i;
      const double t = expectedT[p];
      const bool expected = t >= 0;
      const bool got = mask->GetComponent(p, 0) == 1;
      if (expected != got)
      {
        maskErrors += silhouette(i, j) ? 0 : 1;
        continue;
      }
      if (!got)
      {
        continue;
      }
      ++hits;
      double x[3], g[3];
      for (int k = 0; k < 3; ++k)
      {
        x[k] = pos->GetComponent(p, k);
        g[k] = nrm->GetComponent(p, k);
      }
      const double e = std::abs(torus.Distance(x));
      worst = std::max(worst, e);
      const bool depthOff =
        !silhouette(i, j) && std::abs(depth->GetComponent(p, 0) - t) > 1e-4 * diag;
      surfaceErrors += e > 1e-4 * diag || depthOff ? 1 : 0;
      // Analytic normal at the hit.
      const double rho = std::hypot(x[0], x[1]);
      double n[3] = { (rho - torus.R) * x[0] / rho, (rho - torus.R) * x[1] / rho, x[2] };
      vtkMath::Normalize(n);
      normalErrors += vtkMath::Dot(n, g) < 0.999 ? 1 : 0;
    }
  }
  std::cout << "torus: " << hits << " hits, worst |distance| of a hit " << worst << " (diagonal "
            << diag << "), " << caster->GetLastNumberOfEvaluations() << " evaluations\n";
  Expect(hits > 400, "torus: enough hits");
  Expect(maskErrors == 0,
    "torus: " + std::to_string(maskErrors) + " mask errors away from the silhouette");
  Expect(surfaceErrors == 0, "torus: " + std::to_string(surfaceErrors) + " hits off the surface");
  Expect(normalErrors == 0, "torus: " + std::to_string(normalErrors) + " normal errors");

  // The same image with 1 and 2 threads.
  vtkNew<vtkImageData> one;
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ 1 },
    [&]()
    {
      caster->Modified();
      caster->Update();
      one->DeepCopy(caster->GetOutput());
    });
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ 2 },
    [&]()
    {
      caster->Modified();
      caster->Update();
    });
  bool same = true;
  for (const char* name : { "Depth", "Position", "Normal", "Mask", "Colors" })
  {
    vtkDataArray* a = one->GetPointData()->GetArray(name);
    vtkDataArray* b2 = caster->GetOutput()->GetPointData()->GetArray(name);
    for (vtkIdType k = 0; same && k < a->GetNumberOfValues(); ++k)
    {
      const double va =
        a->GetComponent(k / a->GetNumberOfComponents(), k % a->GetNumberOfComponents());
      const double vb =
        b2->GetComponent(k / a->GetNumberOfComponents(), k % a->GetNumberOfComponents());
      same = (va == vb) || (std::isnan(va) && std::isnan(vb));
    }
  }
  Expect(same, "torus: identical images with 1 and 2 threads");
}

void CheckOrientationAndSupports()
{
  const double c[3] = { 0, 0, 0 };
  // Camera inside the sphere, looking at its wall: the ray leaves the solid (- to +);
  // an oriented tree shows nothing, an unoriented one the wall.
  for (bool oriented : { true, false })
  {
    auto tree = OneNodeSphere(c, 0.5, 1.0, oriented);
    vtkNew<vtkCamera> cam;
    cam->SetPosition(0, 0, 0.1);
    cam->SetFocalPoint(0, 0, -1);
    cam->SetViewAngle(40);
    cam->SetClippingRange(0.01, 3.0);
    vtkNew<vtkSLIMRayCaster> caster;
    caster->SetInputData(tree);
    caster->SetCamera(cam);
    caster->SetImageSize(16, 16);
    vtkImageData* img = Cast(caster);
    const vtkIdType hits = caster->GetLastNumberOfHits();
    if (oriented)
    {
      Expect(hits == 0, "inside an oriented sphere: no hit");
    }
    else
    {
      Expect(hits == 256, "inside an unoriented sphere: every pixel hits the wall");
      // Depth: from the eye to the wall along the centre ray ~ 0.6.
      const double dCentre = img->GetPointData()->GetArray("Depth")->GetComponent(8 * 16 + 8, 0);
      Expect(std::abs(dCentre - 0.6) < 1e-3, "inside an unoriented sphere: wall depth");
    }
  }
  // A plane node f = z: the plane is hit only inside the support (|x - c| < 1.5 R).
  std::vector<vtkSLIMNode> nodes(1);
  nodes[0].Radius = 0.2;
  nodes[0].Coefficients[8] = 1.0;
  auto plane = vtkSLIMTree::FromNodes(nodes, true);
  vtkNew<vtkCamera> cam;
  cam->SetPosition(0, 0, 2);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewAngle(30);
  cam->SetClippingRange(0.5, 4.0);
  vtkNew<vtkSLIMRayCaster> caster;
  caster->SetInputData(plane);
  caster->SetCamera(cam);
  caster->SetImageSize(40, 40);
  vtkImageData* img = Cast(caster);
  int wrong = 0;
  for (int j = 0; j < 40; ++j)
  {
    for (int i = 0; i < 40; ++i)
    {
      double o[3], d[3];
      PixelRay(cam, 40, 40, i, j, o, d);
      const double t = -o[2] / d[2];
      const double rr = std::hypot(o[0] + t * d[0], o[1] + t * d[1]);
      const bool got = img->GetPointData()->GetArray("Mask")->GetComponent(j * 40 + i, 0) == 1;
      if (std::abs(rr - 0.3) > 1e-3)
      {
        wrong += (got != (rr < 0.3)) ? 1 : 0;
      }
    }
  }
  Expect(wrong == 0,
    "plane node: hits exactly inside the support disc (" + std::to_string(wrong) + " wrong)");
}

void CheckNoHitAndBadInput()
{
  const double c[3] = { 0, 0, 0 };
  auto tree = OneNodeSphere(c, 0.5, 1.0);
  vtkNew<vtkCamera> cam;
  cam->SetPosition(0, 0, 3);
  cam->SetFocalPoint(0, 0, 6); // looking away
  cam->SetClippingRange(0.1, 10);
  vtkNew<vtkSLIMRayCaster> caster;
  caster->SetInputData(tree);
  caster->SetCamera(cam);
  caster->SetImageSize(20, 10);
  caster->SetBackground(0.2, 0.4, 1.0);
  vtkImageData* img = Cast(caster);
  bool ok = caster->GetLastNumberOfHits() == 0;
  vtkDataArray* colors = img->GetPointData()->GetArray("Colors");
  for (vtkIdType p = 0; ok && p < 200; ++p)
  {
    ok = img->GetPointData()->GetArray("Mask")->GetComponent(p, 0) == 0 &&
      std::isnan(img->GetPointData()->GetArray("Depth")->GetComponent(p, 0)) &&
      colors->GetComponent(p, 0) == 51 && colors->GetComponent(p, 1) == 102 &&
      colors->GetComponent(p, 2) == 255;
  }
  Expect(ok, "no-hit camera: empty mask, NaN depth, background colour");

  // No camera: the default one frames the supports and sees the sphere.
  vtkNew<vtkSLIMRayCaster> framed;
  framed->SetInputData(tree);
  framed->SetImageSize(20, 20);
  framed->Update();
  // (the sphere, r = 0.5, is a third of the support radius 1.5 that the camera frames)
  Expect(framed->GetLastNumberOfHits() > 5, "default camera sees the tree");

  // Invalid tree: reported, image without hits.
  vtkNew<vtkPolyData> bad;
  bad->DeepCopy(tree);
  bad->GetPointData()->GetArray("Radius")->SetComponent(0, 0, 0.0);
  vtkNew<vtkTest::ErrorObserver> errors;
  caster->AddObserver(vtkCommand::ErrorEvent, errors);
  caster->GetImplicitFunction()->AddObserver(vtkCommand::ErrorEvent, errors);
  caster->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  caster->SetInputData(bad);
  cam->SetFocalPoint(0, 0, 0);
  img = Cast(caster);
  Expect(errors->GetError(), "invalid tree is reported");
  Expect(caster->GetLastNumberOfHits() == 0 && img->GetNumberOfPoints() == 200,
    "invalid tree: full image without hits");
}

/// VTK 9.1 Phong for one pixel, written from the shader text (ReplaceShaderLight):
/// view-coordinate unit normal n and position p.
void ExpectedColour(int complexity,
  const std::vector<vtkLight*>& lights,
  vtkCamera* cam,
  vtkProperty* prop,
  const double nWorld[3],
  const double pWorld[3],
  double rgb[3])
{
  vtkMatrix4x4* mv = cam->GetModelViewTransformMatrix();
  double n[3], p[3];
  for (int r = 0; r < 3; ++r)
  {
    n[r] = p[r] = 0;
    for (int k = 0; k < 3; ++k)
    {
      n[r] += mv->GetElement(r, k) * nWorld[k]; // rigid: the normal matrix is the rotation
      p[r] += mv->GetElement(r, k) * pWorld[k];
    }
    p[r] += mv->GetElement(r, 3);
  }
  double ambient[3], diffuseC[3], specularC[3];
  for (int k = 0; k < 3; ++k)
  {
    ambient[k] = prop->GetAmbient() * prop->GetAmbientColor()[k];
    diffuseC[k] = prop->GetDiffuse() * prop->GetDiffuseColor()[k];
    specularC[k] = prop->GetSpecular() * prop->GetSpecularColor()[k];
  }
  double diffuse[3] = { 0, 0, 0 }, specular[3] = { 0, 0, 0 };
  for (vtkLight* l : lights)
  {
    double lc[3];
    for (int k = 0; k < 3; ++k)
    {
      lc[k] = l->GetDiffuseColor()[k] * l->GetIntensity();
    }
    if (complexity == 1)
    {
      const double df = std::max(0.0, n[2]);
      const double sf = std::pow(df, prop->GetSpecularPower());
      for (int k = 0; k < 3; ++k)
      {
        diffuse[k] += df * lc[k];
        specular[k] += sf * lc[k];
      }
      continue;
    }
    // Scene light direction in view coordinates.
    double dirW[3], dir[3] = { 0, 0, 0 };
    for (int k = 0; k < 3; ++k)
    {
      dirW[k] = l->GetFocalPoint()[k] - l->GetPosition()[k];
    }
    vtkMath::Normalize(dirW);
    for (int r = 0; r < 3; ++r)
    {
      for (int k = 0; k < 3; ++k)
      {
        dir[r] += mv->GetElement(r, k) * dirW[k];
      }
    }
    double attenuation = 1.0;
    if (complexity == 3 && l->GetPositional())
    {
      // vertLightDirectionVC = vertexVC - lightPositionVC, with attenuation and cone.
      double lp[3] = { 0, 0, 0 };
      for (int r = 0; r < 3; ++r)
      {
        for (int k = 0; k < 3; ++k)
        {
          lp[r] += mv->GetElement(r, k) * l->GetPosition()[k];
        }
        lp[r] += mv->GetElement(r, 3);
      }
      const double coneAxis[3] = { dir[0], dir[1], dir[2] };
      for (int k = 0; k < 3; ++k)
      {
        dir[k] = p[k] - lp[k];
      }
      const double dist = vtkMath::Normalize(dir);
      const double* at = l->GetAttenuationValues();
      attenuation = 1.0 / (at[0] + at[1] * dist + at[2] * dist * dist);
      if (l->GetConeAngle() < 90.0)
      {
        const double coneDot = vtkMath::Dot(dir, coneAxis);
        attenuation = coneDot >= std::cos(vtkMath::RadiansFromDegrees(l->GetConeAngle()))
          ? attenuation * std::pow(coneDot, l->GetExponent())
          : 0.0;
      }
    }
    const double df = std::max(0.0, -attenuation * vtkMath::Dot(n, dir));
    double refl[3], v[3] = { -p[0], -p[1], -p[2] };
    vtkMath::Normalize(v);
    const double nd = vtkMath::Dot(n, dir);
    for (int k = 0; k < 3; ++k)
    {
      refl[k] = dir[k] - 2 * nd * n[k];
    }
    const double sf = (df > 0 ? 1.0 : 0.0) * attenuation *
      std::pow(std::max(0.0, vtkMath::Dot(refl, v)), prop->GetSpecularPower());
    for (int k = 0; k < 3; ++k)
    {
      diffuse[k] += df * lc[k];
      specular[k] += sf * lc[k];
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    rgb[k] = ambient[k] + diffuse[k] * diffuseC[k] + specular[k] * specularC[k];
  }
}

void CheckShading()
{
  const double c[3] = { 0.0, 0.1, 0.0 };
  const double r = 0.5;
  auto tree = OneNodeSphere(c, r, 1.0);
  vtkNew<vtkCamera> cam;
  cam->SetPosition(0.3, 0.5, 2.5);
  cam->SetFocalPoint(c);
  cam->SetViewAngle(30);
  cam->SetClippingRange(0.5, 5);
  vtkNew<vtkProperty> prop;
  prop->SetColor(0.8, 0.6, 0.4);
  prop->SetAmbient(0.15);
  prop->SetAmbientColor(1.0, 0.5, 0.25);
  prop->SetDiffuse(0.7);
  prop->SetSpecular(0.4);
  prop->SetSpecularColor(0.9, 0.9, 1.0);
  prop->SetSpecularPower(25);
  const int w = 40, h = 40;
  for (int config = 0; config < 3; ++config)
  {
    vtkNew<vtkSLIMRayCaster> caster;
    caster->SetInputData(tree);
    caster->SetCamera(cam);
    caster->SetProperty(prop);
    caster->SetImageSize(w, h);
    vtkNew<vtkRenderer> ren;
    vtkNew<vtkLight> l1, l2, head, spot;
    std::vector<vtkLight*> lights;
    int complexity = 1;
    if (config == 0)
    {
      // Headlight (no renderer): white, intensity 1.
      lights.push_back(head);
      Cast(caster);
    }
    else if (config == 2)
    {
      // A positional spot light and a directional one (complexity 3).
      spot->SetLightTypeToSceneLight();
      spot->SetPositional(true);
      spot->SetPosition(0.8, 1.2, 1.5);
      spot->SetFocalPoint(c);
      spot->SetConeAngle(12);
      spot->SetExponent(3);
      spot->SetAttenuationValues(1.0, 0.2, 0.05);
      spot->SetDiffuseColor(1.0, 1.0, 0.9);
      spot->SetIntensity(1.5);
      l2->SetLightTypeToSceneLight();
      l2->SetPosition(-1, 0.2, 0.5);
      l2->SetFocalPoint(0, 0, 0);
      l2->SetIntensity(0.3);
      ren->AddLight(spot);
      ren->AddLight(l2);
      ren->SetBackground(0.1, 0.2, 0.3);
      caster->SetRenderer(ren);
      lights = { spot, l2 };
      complexity = 3;
      Cast(caster);
    }
    else
    {
      // Two directional scene lights with colours and intensities (light kit).
      l1->SetLightTypeToSceneLight();
      l1->SetPosition(1, 1, 1);
      l1->SetFocalPoint(0, 0, 0);
      l1->SetDiffuseColor(1.0, 0.9, 0.8);
      l1->SetIntensity(0.8);
      l2->SetLightTypeToSceneLight();
      l2->SetPosition(-1, 0.2, 0.5);
      l2->SetFocalPoint(0, 0, 0);
      l2->SetDiffuseColor(0.5, 0.6, 1.0);
      l2->SetIntensity(0.5);
      ren->AddLight(l1);
      ren->AddLight(l2);
      ren->SetBackground(0.1, 0.2, 0.3);
      caster->SetRenderer(ren);
      lights = { l1, l2 };
      complexity = 2;
      Cast(caster);
    }
    Expect(caster->GetLastLightComplexity() == complexity,
      "light complexity " + std::to_string(complexity));
    vtkImageData* img = caster->GetOutput();
    vtkDataArray* colors = img->GetPointData()->GetArray("Colors");
    vtkDataArray* mask = img->GetPointData()->GetArray("Mask");
    int worst = 0, hits = 0, lit = 0;
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const vtkIdType p = j * w + i;
        if (mask->GetComponent(p, 0) == 0)
        {
          if (config != 0)
          {
            worst = std::max(worst, static_cast<int>(std::abs(colors->GetComponent(p, 2) - 77)));
          }
          continue;
        }
        ++hits;
        double o[3], d[3], disc;
        PixelRay(cam, w, h, i, j, o, d);
        const double t = RaySphere(o, d, c, r, 0.0, disc);
        if (t < 0)
        {
          continue;
        }
        double x[3], n[3];
        for (int k = 0; k < 3; ++k)
        {
          x[k] = o[k] + t * d[k];
          n[k] = (x[k] - c[k]) / r;
        }
        double rgb[3];
        ExpectedColour(complexity, lights, cam, prop, n, x, rgb);
        for (int k = 0; k < 3; ++k)
        {
          const int expected =
            static_cast<int>(std::floor(std::min(1.0, std::max(0.0, rgb[k])) * 255 + 0.5));
          worst =
            std::max(worst, static_cast<int>(std::abs(colors->GetComponent(p, k) - expected)));
          lit += expected > 200 ? 1 : 0;
        }
      }
    }
    std::cout << "shading, light complexity " << complexity << ": " << hits
              << " hits, largest 8-bit difference " << worst << "\n";
    Expect(hits > 200 && lit > 0, "shading: hits and some bright pixels");
    Expect(worst <= 1,
      "shading, complexity " + std::to_string(complexity) +
        ": colours match VTK's Phong within 1/255 (worst " + std::to_string(worst) + ")");
  }
}
} // namespace

int TestSLIMRayCaster(int, char*[])
{
  CheckSphere(false);
  CheckSphere(true);
  CheckTorus();
  CheckOrientationAndSupports();
  CheckNoHitAndBadInput();
  CheckShading();
  return slimtest::ExitCode();
}
