// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlimQtSettings.h
 * @brief The applied properties of a pipeline item: how it is displayed (DisplaySettings)
 * and the parameters of its filter (FitSettings, PolygonizeSettings), each with its
 * JSON form (state files) and the code that puts it on VTK objects.
 */
#ifndef SlimQtSettings_h
#define SlimQtSettings_h

#include "slimQtExport.h"

#include <QJsonObject>
#include <QString>

class vtkActor;
class vtkMapper;
class vtkPolyData;
class vtkLookupTable;
class vtkSLIMFitter;
class vtkSLIMPolygonizer;

namespace slimqt
{
/** Display properties of one pipeline item (all views show an item alike; its visibility is per
 * view, RenderView). */
struct SLIMQT_EXPORT DisplaySettings
{
  int BlendMode = 0;          ///< vtkSLIMMapper::BlendModes
  double HitsBlendGate = 0.0; ///< vtkSLIMMapper::HitsBlendGate (the blend of hits; 0: off)
  int DisplayMode = 0;        ///< vtkSLIMMapper::DisplayModes
  QString ColorArray;         ///< node (point) array to colour by; empty: solid colour
  QString ColorMap = QStringLiteral("Cool to Warm");
  double Color[3] = { 0.9, 0.9, 0.9 };
  double Ambient = 0.1;
  double Diffuse = 0.9;
  double Specular = 0.2;
  double SpecularPower = 20.0;
  int CutMode = 0; ///< vtkSLIMTreeCut::Modes
  int Level = 0;
  double ErrorThreshold = 1e-5;
  double PixelThreshold = 2.0;
  double ErrorPixelThreshold = 0.1;
  bool FrustumCulling = true;
  bool InteractiveLOD = true; ///< vtkSLIMMapper::AdaptPixelThreshold
  double PointSize = 2.0;     ///< meshes and point clouds
  bool ShowLegend = true;     ///< a scalar bar while colouring by an array

  QJsonObject ToJson() const;
  static DisplaySettings FromJson(const QJsonObject& json);
  bool operator==(const DisplaySettings& other) const { return this->ToJson() == other.ToJson(); }
  bool operator!=(const DisplaySettings& other) const { return !(*this == other); }

  /** Puts these settings on an actor whose mapper is a vtkSLIMMapper or a polydata mapper. */
  void Apply(vtkActor* actor, vtkPolyData* data) const;
};

/** Every parameter of vtkSLIMFitter. */
struct SLIMQT_EXPORT FitSettings
{
  double Tolerance = 1e-3;
  int MaximumDepth = 12;
  int MinimumPoints = 15;
  int FaceSampledMinimumPoints = 8;
  long long MaximumFitPoints = 4096;
  double SupportFactor = 0.75;
  int DegreePolicy = 0;
  double NormalWeight = 0.1;
  double Regularization = 1e-6;
  double BoundingBoxPadding = 0.05;
  bool StopAtDataResolution = true;
  bool ComputeBlendedError = true;
  bool SharpFeatures = true; ///< edge and corner nodes (vtkSLIMFitter::SharpFeatures)

  QJsonObject ToJson() const;
  static FitSettings FromJson(const QJsonObject& json);
  /** The fitter's own defaults (a fresh vtkSLIMFitter). */
  static FitSettings Defaults();
  bool operator==(const FitSettings& other) const { return this->ToJson() == other.ToJson(); }
  bool operator!=(const FitSettings& other) const { return !(*this == other); }
  void Apply(vtkSLIMFitter* fitter) const;
};

/** The parameters of vtkSLIMPolygonizer that the Polygonize filter offers. */
struct SLIMQT_EXPORT PolygonizeSettings
{
  double CellsAcrossDiagonal = 128.0;
  bool ProximityGate = true;
  double ProximityFactor = 1.0;
  double MaximumMemory = 4096.0; ///< MiB

  QJsonObject ToJson() const;
  static PolygonizeSettings FromJson(const QJsonObject& json);
  bool operator==(const PolygonizeSettings& o) const { return this->ToJson() == o.ToJson(); }
  bool operator!=(const PolygonizeSettings& o) const { return !(*this == o); }
  void Apply(vtkSLIMPolygonizer* polygonizer) const;
};

/** Names of the colour maps offered; fills a 256-entry table with one of them. */
SLIMQT_EXPORT QStringList ColorMapNames();
SLIMQT_EXPORT void BuildColorMap(vtkLookupTable* table, const QString& name);
} // namespace slimqt

#endif
