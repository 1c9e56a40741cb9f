// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimQtSettings.h"

#include "vtkActor.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkSLIMFitter.h"
#include "vtkSLIMMapper.h"
#include "vtkSLIMPolygonizer.h"
#include "vtkSLIMTreeCut.h"

#include <QJsonArray>
#include <QStringList>

namespace slimqt
{
namespace
{
struct ColorMapStop
{
  double X, R, G, B;
};

std::vector<ColorMapStop> Stops(const QString& name)
{
  if (name == QLatin1String("Viridis"))
  {
    return { { 0.0, 0.267, 0.005, 0.329 },
      { 0.25, 0.229, 0.322, 0.546 },
      { 0.5, 0.128, 0.567, 0.551 },
      { 0.75, 0.369, 0.789, 0.383 },
      { 1.0, 0.993, 0.906, 0.144 } };
  }
  if (name == QLatin1String("Rainbow"))
  {
    return { { 0.0, 0.0, 0.0, 1.0 },
      { 0.25, 0.0, 1.0, 1.0 },
      { 0.5, 0.0, 1.0, 0.0 },
      { 0.75, 1.0, 1.0, 0.0 },
      { 1.0, 1.0, 0.0, 0.0 } };
  }
  if (name == QLatin1String("Grayscale"))
  {
    return { { 0.0, 0.0, 0.0, 0.0 }, { 1.0, 1.0, 1.0, 1.0 } };
  }
  // Cool to Warm (Moreland's diverging map, ParaView's default).
  return {
    { 0.0, 0.230, 0.299, 0.754 }, { 0.5, 0.865, 0.865, 0.865 }, { 1.0, 0.706, 0.016, 0.150 }
  };
}

QJsonArray ToArray(const double v[3])
{
  return QJsonArray{ v[0], v[1], v[2] };
}
} // namespace

QStringList ColorMapNames()
{
  return { QStringLiteral("Cool to Warm"),
    QStringLiteral("Viridis"),
    QStringLiteral("Rainbow"),
    QStringLiteral("Grayscale") };
}

void BuildColorMap(vtkLookupTable* table, const QString& name)
{
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->SetColorSpace(name == QLatin1String("Cool to Warm") ? VTK_CTF_DIVERGING : VTK_CTF_RGB);
  for (const ColorMapStop& s : Stops(name))
  {
    ctf->AddRGBPoint(s.X, s.R, s.G, s.B);
  }
  const int n = 256;
  table->SetNumberOfTableValues(n);
  for (int i = 0; i < n; ++i)
  {
    double rgb[3];
    ctf->GetColor(i / double(n - 1), rgb);
    table->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  table->Build();
}

QJsonObject DisplaySettings::ToJson() const
{
  QJsonObject o;
  o["blendMode"] = this->BlendMode;
  o["hitsBlendGate"] = this->HitsBlendGate;
  o["displayMode"] = this->DisplayMode;
  o["colorArray"] = this->ColorArray;
  o["colorMap"] = this->ColorMap;
  o["color"] = ToArray(this->Color);
  o["ambient"] = this->Ambient;
  o["diffuse"] = this->Diffuse;
  o["specular"] = this->Specular;
  o["specularPower"] = this->SpecularPower;
  o["cutMode"] = this->CutMode;
  o["level"] = this->Level;
  o["errorThreshold"] = this->ErrorThreshold;
  o["pixelThreshold"] = this->PixelThreshold;
  o["errorPixelThreshold"] = this->ErrorPixelThreshold;
  o["frustumCulling"] = this->FrustumCulling;
  o["interactiveLOD"] = this->InteractiveLOD;
  o["pointSize"] = this->PointSize;
  o["showLegend"] = this->ShowLegend;
  return o;
}

DisplaySettings DisplaySettings::FromJson(const QJsonObject& o)
{
  DisplaySettings d;
  d.BlendMode = o["blendMode"].toInt(d.BlendMode);
  d.HitsBlendGate = o["hitsBlendGate"].toDouble(d.HitsBlendGate);
  d.DisplayMode = o["displayMode"].toInt(d.DisplayMode);
  d.ColorArray = o["colorArray"].toString(d.ColorArray);
  d.ColorMap = o["colorMap"].toString(d.ColorMap);
  const QJsonArray c = o["color"].toArray();
  for (int i = 0; i < 3 && c.size() == 3; ++i)
  {
    d.Color[i] = c[i].toDouble(d.Color[i]);
  }
  d.Ambient = o["ambient"].toDouble(d.Ambient);
  d.Diffuse = o["diffuse"].toDouble(d.Diffuse);
  d.Specular = o["specular"].toDouble(d.Specular);
  d.SpecularPower = o["specularPower"].toDouble(d.SpecularPower);
  d.CutMode = o["cutMode"].toInt(d.CutMode);
  d.Level = o["level"].toInt(d.Level);
  d.ErrorThreshold = o["errorThreshold"].toDouble(d.ErrorThreshold);
  d.PixelThreshold = o["pixelThreshold"].toDouble(d.PixelThreshold);
  d.ErrorPixelThreshold = o["errorPixelThreshold"].toDouble(d.ErrorPixelThreshold);
  d.FrustumCulling = o["frustumCulling"].toBool(d.FrustumCulling);
  d.InteractiveLOD = o["interactiveLOD"].toBool(d.InteractiveLOD);
  d.PointSize = o["pointSize"].toDouble(d.PointSize);
  d.ShowLegend = o["showLegend"].toBool(d.ShowLegend);
  return d;
}

void DisplaySettings::Apply(vtkActor* actor, vtkPolyData* data) const
{
  vtkProperty* p = actor->GetProperty();
  p->SetColor(this->Color[0], this->Color[1], this->Color[2]);
  p->SetAmbient(this->Ambient);
  p->SetDiffuse(this->Diffuse);
  p->SetSpecular(this->Specular);
  p->SetSpecularPower(this->SpecularPower);
  p->SetPointSize(this->PointSize);
  auto* mapper = vtkMapper::SafeDownCast(actor->GetMapper());
  if (!mapper)
  {
    return;
  }
  vtkDataArray* array = (data && !this->ColorArray.isEmpty())
    ? data->GetPointData()->GetArray(this->ColorArray.toUtf8().constData())
    : nullptr;
  if (array)
  {
    vtkNew<vtkLookupTable> table;
    BuildColorMap(table, this->ColorMap);
    double range[2];
    array->GetRange(range, array->GetNumberOfComponents() == 1 ? 0 : -1);
    if (range[1] <= range[0])
    {
      range[1] = range[0] + 1.0;
    }
    table->SetVectorModeToMagnitude();
    mapper->SetLookupTable(table);
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray(array->GetName());
    mapper->SetScalarRange(range);
    mapper->ScalarVisibilityOn();
  }
  else
  {
    mapper->ScalarVisibilityOff();
  }
  auto* slim = vtkSLIMMapper::SafeDownCast(mapper);
  if (!slim)
  {
    return;
  }
  slim->SetBlendMode(this->BlendMode);
  slim->SetHitsBlendGate(this->HitsBlendGate);
  slim->SetDisplayMode(this->DisplayMode);
  slim->SetAdaptPixelThreshold(this->InteractiveLOD);
  vtkSLIMTreeCut* cut = slim->GetTreeCut();
  cut->SetMode(this->CutMode);
  cut->SetLevel(this->Level);
  cut->SetErrorThreshold(this->ErrorThreshold);
  cut->SetPixelThreshold(this->PixelThreshold);
  cut->SetErrorPixelThreshold(this->ErrorPixelThreshold);
  cut->SetFrustumCulling(this->FrustumCulling);
}

FitSettings FitSettings::Defaults()
{
  vtkNew<vtkSLIMFitter> f;
  FitSettings s;
  s.Tolerance = f->GetTolerance();
  s.MaximumDepth = f->GetMaximumDepth();
  s.MinimumPoints = f->GetMinimumPoints();
  s.FaceSampledMinimumPoints = f->GetFaceSampledMinimumPoints();
  s.MaximumFitPoints = f->GetMaximumFitPoints();
  s.SupportFactor = f->GetSupportFactor();
  s.DegreePolicy = f->GetDegreePolicy();
  s.NormalWeight = f->GetNormalWeight();
  s.Regularization = f->GetRegularization();
  s.BoundingBoxPadding = f->GetBoundingBoxPadding();
  s.StopAtDataResolution = f->GetStopAtDataResolution();
  s.ComputeBlendedError = f->GetComputeBlendedError();
  s.SharpFeatures = f->GetSharpFeatures();
  return s;
}

QJsonObject FitSettings::ToJson() const
{
  QJsonObject o;
  o["tolerance"] = this->Tolerance;
  o["maximumDepth"] = this->MaximumDepth;
  o["minimumPoints"] = this->MinimumPoints;
  o["faceSampledMinimumPoints"] = this->FaceSampledMinimumPoints;
  o["maximumFitPoints"] = double(this->MaximumFitPoints);
  o["supportFactor"] = this->SupportFactor;
  o["degreePolicy"] = this->DegreePolicy;
  o["normalWeight"] = this->NormalWeight;
  o["regularization"] = this->Regularization;
  o["boundingBoxPadding"] = this->BoundingBoxPadding;
  o["stopAtDataResolution"] = this->StopAtDataResolution;
  o["computeBlendedError"] = this->ComputeBlendedError;
  o["sharpFeatures"] = this->SharpFeatures;
  return o;
}

FitSettings FitSettings::FromJson(const QJsonObject& o)
{
  FitSettings s = Defaults();
  s.Tolerance = o["tolerance"].toDouble(s.Tolerance);
  s.MaximumDepth = o["maximumDepth"].toInt(s.MaximumDepth);
  s.MinimumPoints = o["minimumPoints"].toInt(s.MinimumPoints);
  s.FaceSampledMinimumPoints = o["faceSampledMinimumPoints"].toInt(s.FaceSampledMinimumPoints);
  s.MaximumFitPoints = static_cast<long long>(o["maximumFitPoints"].toDouble(s.MaximumFitPoints));
  s.SupportFactor = o["supportFactor"].toDouble(s.SupportFactor);
  s.DegreePolicy = o["degreePolicy"].toInt(s.DegreePolicy);
  s.NormalWeight = o["normalWeight"].toDouble(s.NormalWeight);
  s.Regularization = o["regularization"].toDouble(s.Regularization);
  s.BoundingBoxPadding = o["boundingBoxPadding"].toDouble(s.BoundingBoxPadding);
  s.StopAtDataResolution = o["stopAtDataResolution"].toBool(s.StopAtDataResolution);
  s.ComputeBlendedError = o["computeBlendedError"].toBool(s.ComputeBlendedError);
  s.SharpFeatures = o["sharpFeatures"].toBool(s.SharpFeatures);
  return s;
}

void FitSettings::Apply(vtkSLIMFitter* f) const
{
  f->SetTolerance(this->Tolerance);
  f->SetMaximumDepth(this->MaximumDepth);
  f->SetMinimumPoints(this->MinimumPoints);
  f->SetFaceSampledMinimumPoints(this->FaceSampledMinimumPoints);
  f->SetMaximumFitPoints(static_cast<vtkIdType>(this->MaximumFitPoints));
  f->SetSupportFactor(this->SupportFactor);
  f->SetDegreePolicy(this->DegreePolicy);
  f->SetNormalWeight(this->NormalWeight);
  f->SetRegularization(this->Regularization);
  f->SetBoundingBoxPadding(this->BoundingBoxPadding);
  f->SetStopAtDataResolution(this->StopAtDataResolution);
  f->SetComputeBlendedError(this->ComputeBlendedError);
  f->SetSharpFeatures(this->SharpFeatures);
}

QJsonObject PolygonizeSettings::ToJson() const
{
  QJsonObject o;
  o["cellsAcrossDiagonal"] = this->CellsAcrossDiagonal;
  o["proximityGate"] = this->ProximityGate;
  o["proximityFactor"] = this->ProximityFactor;
  o["maximumMemory"] = this->MaximumMemory;
  return o;
}

PolygonizeSettings PolygonizeSettings::FromJson(const QJsonObject& o)
{
  PolygonizeSettings s;
  s.CellsAcrossDiagonal = o["cellsAcrossDiagonal"].toDouble(s.CellsAcrossDiagonal);
  s.ProximityGate = o["proximityGate"].toBool(s.ProximityGate);
  s.ProximityFactor = o["proximityFactor"].toDouble(s.ProximityFactor);
  s.MaximumMemory = o["maximumMemory"].toDouble(s.MaximumMemory);
  return s;
}

void PolygonizeSettings::Apply(vtkSLIMPolygonizer* p) const
{
  p->SetNumberOfCellsAcrossDiagonal(this->CellsAcrossDiagonal);
  p->SetProximityGate(this->ProximityGate);
  p->SetProximityFactor(this->ProximityFactor);
  p->SetMaximumMemory(this->MaximumMemory);
}
} // namespace slimqt
