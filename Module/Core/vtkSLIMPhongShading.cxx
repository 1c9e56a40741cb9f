// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMPhongShading.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>

namespace
{
/// GLSL reflect(i, n) = i - 2 dot(n, i) n.
inline void Reflect(const double i[3], const double n[3], double r[3])
{
  const double k = 2.0 * vtkMath::Dot(n, i);
  for (int c = 0; c < 3; ++c)
  {
    r[c] = i[c] - k * n[c];
  }
}

inline double Sign(double x)
{
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}
} // namespace

//------------------------------------------------------------------------------
void vtkSLIMPhongShading::Shade(const double n[3], const double p[3], double rgb[3]) const
{
  // vtkOpenGLPolyDataMapper::ReplaceShaderLight (VTK 9.1, non-PBR).
  const int complexity = this->Complexity;
  const std::vector<LightVC>& lights = this->Lights;
  const Material& m = this->Mat;
  if (complexity == 0)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = m.Ambient[c] + m.Diffuse[c];
    }
    return;
  }
  double diffuse[3] = { 0, 0, 0 }, specular[3] = { 0, 0, 0 };
  if (complexity == 1)
  {
    const double df = std::max(0.0, n[2]);
    const double sf = std::pow(df, m.Power);
    for (int c = 0; c < 3; ++c)
    {
      diffuse[c] = df * lights[0].Color[c];
      specular[c] = sf * lights[0].Color[c];
    }
  }
  else
  {
    double v[3] = { -p[0], -p[1], -p[2] };
    vtkMath::Normalize(v);
    for (const LightVC& l : lights)
    {
      double dir[3] = { l.Direction[0], l.Direction[1], l.Direction[2] };
      double attenuation = 1.0;
      if (complexity == 3 && l.Positional)
      {
        for (int c = 0; c < 3; ++c)
        {
          dir[c] = p[c] - l.Position[c];
        }
        const double distance = vtkMath::Norm(dir);
        vtkMath::Normalize(dir);
        attenuation = 1.0 /
          (l.Attenuation[0] + l.Attenuation[1] * distance + l.Attenuation[2] * distance * distance);
        if (l.ConeAngle < 90.0)
        {
          const double coneDot = vtkMath::Dot(dir, l.Direction);
          attenuation = coneDot >= std::cos(vtkMath::RadiansFromDegrees(l.ConeAngle))
            ? attenuation * std::pow(coneDot, l.Exponent)
            : 0.0;
        }
      }
      const double minusDir[3] = { -dir[0], -dir[1], -dir[2] };
      const double df = std::max(0.0, attenuation * vtkMath::Dot(n, minusDir));
      double r[3];
      Reflect(dir, n, r);
      const double sf =
        Sign(df) * attenuation * std::pow(std::max(0.0, vtkMath::Dot(r, v)), m.Power);
      for (int c = 0; c < 3; ++c)
      {
        diffuse[c] += df * l.Color[c];
        specular[c] += sf * l.Color[c];
      }
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = m.Ambient[c] + diffuse[c] * m.Diffuse[c] + specular[c] * m.Specular[c];
  }
}

//------------------------------------------------------------------------------
void vtkSLIMPhongShading::Configure(vtkRenderer* renderer,
  vtkProperty* prop,
  vtkCamera* camera,
  const double normalMatrix[3][3],
  vtkMatrix4x4* mv)
{
  // Lights, with vtkOpenGLRenderer::UpdateLights' complexity rules.
  std::vector<vtkSmartPointer<vtkLight>> on;
  int complexity = 0;
  if (renderer)
  {
    vtkLightCollection* lc = renderer->GetLights();
    vtkCollectionSimpleIterator it;
    lc->InitTraversal(it);
    while (vtkLight* light = lc->GetNextLight(it))
    {
      if (light->GetSwitch() > 0)
      {
        on.emplace_back(light);
        complexity = std::max(complexity, 1);
      }
      if (complexity == 1 && (on.size() > 1 || light->GetLightType() != VTK_LIGHT_TYPE_HEADLIGHT))
      {
        complexity = 2;
      }
      if (complexity < 3 && light->GetPositional())
      {
        complexity = 3;
      }
    }
    if (on.empty())
    {
      complexity = 0;
      if (renderer->GetAutomaticLightCreation())
      {
        auto head = vtkSmartPointer<vtkLight>::New();
        head->SetLightTypeToHeadlight();
        on.push_back(head);
        complexity = 1;
      }
    }
  }
  else
  {
    auto head = vtkSmartPointer<vtkLight>::New();
    head->SetLightTypeToHeadlight();
    on.push_back(head);
    complexity = 1;
  }
  if (!prop->GetLighting())
  {
    complexity = 0;
  }
  std::vector<LightVC> lights;
  for (vtkLight* light : on)
  {
    LightVC l;
    const double* color = light->GetDiffuseColor();
    for (int c = 0; c < 3; ++c)
    {
      l.Color[c] = color[c] * light->GetIntensity();
    }
    // Headlights and camera lights follow the camera (vtkRenderer::
    // UpdateLightsGeometryToFollowCamera); scene lights use their own transform.
    double lp[3], lfp[3];
    if (light->LightTypeIsHeadlight())
    {
      camera->GetPosition(lp);
      camera->GetFocalPoint(lfp);
    }
    else if (light->LightTypeIsCameraLight())
    {
      vtkMatrix4x4* m = camera->GetCameraLightTransformMatrix();
      double p4[4] = { 0, 0, 0, 1 }, q4[4];
      light->GetPosition(p4);
      p4[3] = 1.0;
      m->MultiplyPoint(p4, q4);
      for (int c = 0; c < 3; ++c)
      {
        lp[c] = q4[c] / q4[3];
      }
      light->GetFocalPoint(p4);
      p4[3] = 1.0;
      m->MultiplyPoint(p4, q4);
      for (int c = 0; c < 3; ++c)
      {
        lfp[c] = q4[c] / q4[3];
      }
    }
    else
    {
      light->GetTransformedPosition(lp);
      light->GetTransformedFocalPoint(lfp);
    }
    double dir[3] = { lfp[0] - lp[0], lfp[1] - lp[1], lfp[2] - lp[2] };
    vtkMath::Normalize(dir);
    for (int r = 0; r < 3; ++r)
    {
      l.Direction[r] = vtkMath::Dot(normalMatrix[r], dir);
    }
    const double lp4[4] = { lp[0], lp[1], lp[2], 1.0 };
    double lpv[4];
    mv->MultiplyPoint(lp4, lpv);
    for (int c = 0; c < 3; ++c)
    {
      l.Position[c] = lpv[c];
    }
    light->GetAttenuationValues(l.Attenuation);
    l.ConeAngle = light->GetConeAngle();
    l.Exponent = light->GetExponent();
    l.Positional = light->GetPositional() != 0;
    lights.push_back(l);
  }
  this->Complexity = complexity;
  this->Lights.swap(lights);
  Material& mat = this->Mat;
  {
    const double* a = prop->GetAmbientColor();
    const double* d = prop->GetDiffuseColor();
    const double* s = prop->GetSpecularColor();
    for (int c = 0; c < 3; ++c)
    {
      mat.Ambient[c] = prop->GetAmbient() * a[c];
      mat.Diffuse[c] = prop->GetDiffuse() * d[c];
      mat.Specular[c] = prop->GetSpecular() * s[c];
    }
    mat.Power = prop->GetSpecularPower();
  }
}
