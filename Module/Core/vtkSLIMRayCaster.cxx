// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMRayCaster.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSLIMImplicitFunction.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkSLIMRayCaster);
vtkCxxSetObjectMacro(vtkSLIMRayCaster, Camera, vtkCamera);
vtkCxxSetObjectMacro(vtkSLIMRayCaster, Renderer, vtkRenderer);
vtkCxxSetObjectMacro(vtkSLIMRayCaster, Property, vtkProperty);

namespace
{
/// One light in view coordinates, as vtkOpenGLRenderer::UpdateLightingUniforms sets it.
struct LightVC
{
  double Color[3];     ///< diffuse colour * intensity
  double Direction[3]; ///< normalized, from the light toward its focal point
  double Position[3];
  double Attenuation[3];
  double ConeAngle;
  double Exponent;
  bool Positional;
};

/// Material terms of the fragment shader (ambientColor, diffuseColor, ...).
struct Material
{
  double Ambient[3];
  double Diffuse[3];
  double Specular[3];
  double Power;
};

inline double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// GLSL reflect(i, n) = i - 2 dot(n, i) n.
inline void Reflect(const double i[3], const double n[3], double r[3])
{
  const double k = 2.0 * Dot(n, i);
  for (int c = 0; c < 3; ++c)
  {
    r[c] = i[c] - k * n[c];
  }
}

inline double Sign(double x)
{
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

/**
 * vtkOpenGLPolyDataMapper::ReplaceShaderLight (VTK 9.1, non-PBR) for a view-coordinate
 * normal n (unit) and position p.
 */
void Shade(int complexity, const std::vector<LightVC>& lights, const Material& m,
  const double n[3], const double p[3], double rgb[3])
{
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
        attenuation =
          1.0 / (l.Attenuation[0] + l.Attenuation[1] * distance + l.Attenuation[2] * distance * distance);
        if (l.ConeAngle < 90.0)
        {
          const double coneDot = Dot(dir, l.Direction);
          attenuation = coneDot >= std::cos(vtkMath::RadiansFromDegrees(l.ConeAngle))
            ? attenuation * std::pow(coneDot, l.Exponent)
            : 0.0;
        }
      }
      const double minusDir[3] = { -dir[0], -dir[1], -dir[2] };
      const double df = std::max(0.0, attenuation * Dot(n, minusDir));
      double r[3];
      Reflect(dir, n, r);
      const double sf = Sign(df) * attenuation * std::pow(std::max(0.0, Dot(r, v)), m.Power);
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

inline unsigned char ToByte(double c)
{
  // GL's conversion of a clamped float to an 8-bit normalized integer: round(c * 255).
  return static_cast<unsigned char>(std::floor(std::min(1.0, std::max(0.0, c)) * 255.0 + 0.5));
}

void TransformPoint(const vtkMatrix4x4* m, const double in[4], double out[4])
{
  for (int r = 0; r < 4; ++r)
  {
    out[r] = 0.0;
    for (int c = 0; c < 4; ++c)
    {
      out[r] += m->GetElement(r, c) * in[c];
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkSLIMRayCaster::vtkSLIMRayCaster()
{
  this->ImplicitFunction = vtkSLIMImplicitFunction::New();
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkSLIMRayCaster::~vtkSLIMRayCaster()
{
  this->SetCamera(nullptr);
  this->SetRenderer(nullptr);
  this->SetProperty(nullptr);
  if (this->ImplicitFunction)
  {
    this->ImplicitFunction->Delete();
  }
}

//------------------------------------------------------------------------------
void vtkSLIMRayCaster::SetImplicitFunction(vtkSLIMImplicitFunction* f)
{
  if (!f)
  {
    vtkErrorMacro("SetImplicitFunction: the implicit function cannot be null; kept the current one");
    return;
  }
  if (f == this->ImplicitFunction)
  {
    return;
  }
  f->Register(this);
  this->ImplicitFunction->UnRegister(this);
  this->ImplicitFunction = f;
  this->Modified();
}

//------------------------------------------------------------------------------
vtkProperty* vtkSLIMRayCaster::GetProperty()
{
  if (!this->Property)
  {
    this->Property = vtkProperty::New();
  }
  return this->Property;
}

//------------------------------------------------------------------------------
void vtkSLIMRayCaster::SetNodeSelection(int mode)
{
  this->ImplicitFunction->SetNodeSelection(mode);
}
int vtkSLIMRayCaster::GetNodeSelection()
{
  return this->ImplicitFunction->GetNodeSelection();
}
void vtkSLIMRayCaster::SetLevel(int level)
{
  this->ImplicitFunction->SetLevel(level);
}
int vtkSLIMRayCaster::GetLevel()
{
  return this->ImplicitFunction->GetLevel();
}
void vtkSLIMRayCaster::SetErrorThreshold(double threshold)
{
  this->ImplicitFunction->SetErrorThreshold(threshold);
}
double vtkSLIMRayCaster::GetErrorThreshold()
{
  return this->ImplicitFunction->GetErrorThreshold();
}
void vtkSLIMRayCaster::SetNodeIds(vtkIdList* ids)
{
  this->ImplicitFunction->SetNodeIds(ids);
}
void vtkSLIMRayCaster::SetBlendRadiusFactor(double factor)
{
  this->ImplicitFunction->SetBlendRadiusFactor(factor);
}
double vtkSLIMRayCaster::GetBlendRadiusFactor()
{
  return this->ImplicitFunction->GetBlendRadiusFactor();
}

//------------------------------------------------------------------------------
vtkMTimeType vtkSLIMRayCaster::GetMTime()
{
  vtkMTimeType t = std::max(this->Superclass::GetMTime(), this->ImplicitFunction->GetMTime());
  for (vtkObject* o : { static_cast<vtkObject*>(this->Camera),
         static_cast<vtkObject*>(this->Property), static_cast<vtkObject*>(this->Renderer) })
  {
    if (o)
    {
      t = std::max(t, o->GetMTime());
    }
  }
  if (this->Renderer)
  {
    vtkLightCollection* lights = this->Renderer->GetLights();
    t = std::max(t, lights->GetMTime());
    vtkCollectionSimpleIterator it;
    lights->InitTraversal(it);
    while (vtkLight* l = lights->GetNextLight(it))
    {
      t = std::max(t, l->GetMTime());
    }
    if (!this->Camera && this->Renderer->GetActiveCamera())
    {
      t = std::max(t, this->Renderer->GetActiveCamera()->GetMTime());
    }
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkSLIMRayCaster::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkSLIMRayCaster::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int w = std::max(1, this->ImageSize[0]);
  const int h = std::max(1, this->ImageSize[1]);
  const int extent[6] = { 0, w - 1, 0, h - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double spacing[3] = { 1, 1, 1 }, origin[3] = { 0, 0, 0 };
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 3);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSLIMRayCaster::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  this->LastNumberOfHits = 0;
  this->LastNumberOfEvaluations = 0;
  vtkPolyData* tree = vtkPolyData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  const int w = std::max(1, this->ImageSize[0]);
  const int h = std::max(1, this->ImageSize[1]);
  const vtkIdType numPixels = static_cast<vtkIdType>(w) * h;

  // PASS 1: the image with no hit.
  output->SetExtent(0, w - 1, 0, h - 1, 0, 0);
  output->SetSpacing(1, 1, 1);
  output->SetOrigin(0, 0, 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  vtkNew<vtkFloatArray> depth;
  depth->SetName("Depth");
  depth->SetNumberOfTuples(numPixels);
  depth->FillValue(nan);
  vtkNew<vtkFloatArray> position;
  position->SetName("Position");
  position->SetNumberOfComponents(3);
  position->SetNumberOfTuples(numPixels);
  position->FillValue(nan);
  vtkNew<vtkFloatArray> normal;
  normal->SetName("Normal");
  normal->SetNumberOfComponents(3);
  normal->SetNumberOfTuples(numPixels);
  normal->FillValue(0.0f);
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetName("Mask");
  mask->SetNumberOfTuples(numPixels);
  mask->FillValue(0);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(numPixels);
  double background[3] = { this->Background[0], this->Background[1], this->Background[2] };
  if (this->Renderer)
  {
    this->Renderer->GetBackground(background);
  }
  const unsigned char bg[3] = { ToByte(background[0]), ToByte(background[1]), ToByte(background[2]) };
  for (int c = 0; c < 3; ++c)
  {
    colors->FillComponent(c, bg[c]);
  }
  vtkPointData* pd = output->GetPointData();
  pd->Initialize();
  pd->SetScalars(colors);
  pd->AddArray(depth);
  pd->AddArray(position);
  pd->AddArray(normal);
  pd->AddArray(mask);

  if (!tree)
  {
    vtkErrorMacro("No input SLIM tree");
    return 1;
  }
  vtkSLIMImplicitFunction* f = this->ImplicitFunction;
  f->SetTree(tree);
  f->BuildIndex();
  double bounds[6];
  if (!f->GetSupportBounds(bounds))
  {
    vtkErrorMacro("No node of the input tree is selected (empty or invalid tree): nothing to cast");
    return 1;
  }
  const double diag = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) + (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));

  // PASS 2: camera matrices.
  vtkSmartPointer<vtkCamera> camera = this->Camera;
  if (!camera && this->Renderer)
  {
    camera = this->Renderer->GetActiveCamera();
  }
  if (!camera)
  {
    // Frame the supports from +z, as vtkRenderer::ResetCamera does with a 30 degree angle.
    camera = vtkSmartPointer<vtkCamera>::New();
    const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
      0.5 * (bounds[4] + bounds[5]) };
    const double radius = 0.5 * diag;
    const double distance = radius / std::sin(vtkMath::RadiansFromDegrees(15.0));
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0], centre[1], centre[2] + distance);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(30.0);
    camera->SetClippingRange(std::max(1e-3 * radius, distance - 1.01 * radius), distance + 1.01 * radius);
  }
  const double aspect = static_cast<double>(w) / h;
  vtkNew<vtkMatrix4x4> inverse;
  inverse->DeepCopy(camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  if (inverse->Determinant() == 0.0)
  {
    vtkErrorMacro("The camera's projection is degenerate");
    return 1;
  }
  inverse->Invert();
  const bool parallel = camera->GetParallelProjection() != 0;
  double eye[3];
  camera->GetPosition(eye);
  vtkMatrix4x4* mv = camera->GetModelViewTransformMatrix();
  // Normal matrix: inverse transpose of the model-view's 3x3 (vtkOpenGLCamera).
  double normalMatrix[3][3];
  {
    double a[3][3];
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        a[r][c] = mv->GetElement(r, c);
      }
    }
    double inv[3][3];
    vtkMath::Invert3x3(a, inv);
    vtkMath::Transpose3x3(inv, normalMatrix);
  }

  // PASS 3: lights, with vtkOpenGLRenderer::UpdateLights' complexity rules.
  std::vector<vtkSmartPointer<vtkLight>> on;
  int complexity = 0;
  if (this->Renderer)
  {
    vtkLightCollection* lc = this->Renderer->GetLights();
    vtkCollectionSimpleIterator it;
    lc->InitTraversal(it);
    while (vtkLight* light = lc->GetNextLight(it))
    {
      if (light->GetSwitch() > 0)
      {
        on.emplace_back(light);
        complexity = std::max(complexity, 1);
      }
      if (complexity == 1 &&
        (on.size() > 1 || light->GetLightType() != VTK_LIGHT_TYPE_HEADLIGHT))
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
      if (this->Renderer->GetAutomaticLightCreation())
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
  vtkProperty* prop = this->GetProperty();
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
      TransformPoint(m, p4, q4);
      for (int c = 0; c < 3; ++c)
      {
        lp[c] = q4[c] / q4[3];
      }
      light->GetFocalPoint(p4);
      p4[3] = 1.0;
      TransformPoint(m, p4, q4);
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
      l.Direction[r] = Dot(normalMatrix[r], dir);
    }
    const double lp4[4] = { lp[0], lp[1], lp[2], 1.0 };
    double lpv[4];
    TransformPoint(mv, lp4, lpv);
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
  this->LastLightComplexity = complexity;
  Material mat;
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

  // PASS 4: one ray per pixel, rows in parallel.
  const bool oriented = f->GetTreeOriented();
  const double tolerance = this->RelativeTolerance * diag;
  const double stepFactor = this->StepFactor;
  vtkSMPThreadLocal<vtkSLIMImplicitFunction::RayWorkspace> workspaces;
  vtkSMPThreadLocal<vtkIdType> hits(0);
  vtkSMPThreadLocal<vtkIdType> evaluations(0);
  float* depthPtr = depth->GetPointer(0);
  float* positionPtr = position->GetPointer(0);
  float* normalPtr = normal->GetPointer(0);
  unsigned char* maskPtr = mask->GetPointer(0);
  unsigned char* colorPtr = colors->GetPointer(0);
  vtkSMPTools::For(0, h, 1, [&](vtkIdType rowBegin, vtkIdType rowEnd) {
    vtkSLIMImplicitFunction::RayWorkspace& ws = workspaces.Local();
    vtkIdType& localHits = hits.Local();
    vtkIdType& localEvals = evaluations.Local();
    vtkSLIMImplicitFunction::RayHit hit;
    for (vtkIdType j = rowBegin; j < rowEnd; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const double ndc[2] = { (i + 0.5) / w * 2.0 - 1.0, (j + 0.5) / h * 2.0 - 1.0 };
        double p0[4] = { ndc[0], ndc[1], -1.0, 1.0 }, p1[4] = { ndc[0], ndc[1], 1.0, 1.0 };
        double n0[4], n1[4];
        TransformPoint(inverse, p0, n0);
        TransformPoint(inverse, p1, n1);
        double origin[3], dir[3];
        for (int c = 0; c < 3; ++c)
        {
          origin[c] = n0[c] / n0[3];
          dir[c] = n1[c] / n1[3] - origin[c];
        }
        const double length = vtkMath::Normalize(dir);
        if (!(length > 0.0))
        {
          continue;
        }
        const bool found =
          f->IntersectRay(origin, dir, 0.0, length, stepFactor, tolerance, oriented, ws, hit);
        localEvals += hit.NumberOfEvaluations;
        if (!found)
        {
          continue;
        }
        ++localHits;
        const vtkIdType pixel = j * w + i;
        double nw[3] = { hit.Gradient[0], hit.Gradient[1], hit.Gradient[2] };
        if (!(vtkMath::Normalize(nw) > 0.0))
        {
          nw[0] = -dir[0];
          nw[1] = -dir[1];
          nw[2] = -dir[2];
        }
        depthPtr[pixel] = static_cast<float>(
          parallel ? hit.T : std::sqrt(vtkMath::Distance2BetweenPoints(hit.Position, eye)));
        for (int c = 0; c < 3; ++c)
        {
          positionPtr[3 * pixel + c] = static_cast<float>(hit.Position[c]);
          normalPtr[3 * pixel + c] = static_cast<float>(nw[c]);
        }
        maskPtr[pixel] = 1;
        // Two-sided lighting: the shading normal faces the eye.
        double ns[3] = { nw[0], nw[1], nw[2] };
        if (Dot(ns, dir) > 0.0)
        {
          ns[0] = -ns[0];
          ns[1] = -ns[1];
          ns[2] = -ns[2];
        }
        double nvc[3];
        for (int r = 0; r < 3; ++r)
        {
          nvc[r] = Dot(normalMatrix[r], ns);
        }
        vtkMath::Normalize(nvc);
        const double hp[4] = { hit.Position[0], hit.Position[1], hit.Position[2], 1.0 };
        double pvc[4];
        TransformPoint(mv, hp, pvc);
        double rgb[3];
        Shade(complexity, lights, mat, nvc, pvc, rgb);
        for (int c = 0; c < 3; ++c)
        {
          colorPtr[3 * pixel + c] = ToByte(rgb[c]);
        }
      }
    }
  });
  for (vtkIdType n : hits)
  {
    this->LastNumberOfHits += n;
  }
  for (vtkIdType n : evaluations)
  {
    this->LastNumberOfEvaluations += n;
  }
  timer->StopTimer();
  this->LastRenderTime = timer->GetElapsedTime();
  return 1;
}

//------------------------------------------------------------------------------
void vtkSLIMRayCaster::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "Renderer: " << this->Renderer << "\n";
  os << indent << "Property: " << this->Property << "\n";
  os << indent << "Background: (" << this->Background[0] << ", " << this->Background[1] << ", "
     << this->Background[2] << ")\n";
  os << indent << "StepFactor: " << this->StepFactor << "\n";
  os << indent << "RelativeTolerance: " << this->RelativeTolerance << "\n";
  os << indent << "LastRenderTime: " << this->LastRenderTime << "\n";
  os << indent << "LastNumberOfHits: " << this->LastNumberOfHits << "\n";
  os << indent << "LastNumberOfEvaluations: " << this->LastNumberOfEvaluations << "\n";
  os << indent << "LastLightComplexity: " << this->LastLightComplexity << "\n";
  os << indent << "ImplicitFunction:\n";
  this->ImplicitFunction->PrintSelf(os, indent.GetNextIndent());
}
