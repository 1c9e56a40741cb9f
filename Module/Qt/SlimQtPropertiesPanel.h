// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlimQtPropertiesPanel.h
 * @brief The properties panel of the selected item, with ParaView's Apply/Reset
 * semantics: edits stay pending (highlighted) until Apply, Reset goes back to the applied
 * values, Auto Apply applies every edit at once. It shows the Fit SLIM filter's parameters
 * (every vtkSLIMFitter setting), the Polygonize filter's and the display properties: blend mode,
 * display mode, colouring by a node array with a colour map and legend, material, cut mode and
 * thresholds, culling, interactive LOD.
 */
#ifndef SlimQtPropertiesPanel_h
#define SlimQtPropertiesPanel_h

#include "SlimQtPipeline.h"
#include "slimQtExport.h"

#include <QWidget>

#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QGroupBox;
class QPushButton;
class QSpinBox;

namespace slimqt
{
class SLIMQT_EXPORT PropertiesPanel : public QWidget
{
  Q_OBJECT
public:
  explicit PropertiesPanel(QWidget* parent = nullptr);

  /** Shows `item`'s applied values (nullptr: nothing). Pending edits are dropped. */
  void SetItem(PipelineItem* item);
  PipelineItem* GetItem() const { return this->Item; }
  bool HasPendingChanges() const { return this->Pending; }
  void SetAutoApply(bool on);
  bool GetAutoApply() const;

  /** The values shown in the panel (pending or not). */
  DisplaySettings EditedDisplay() const;
  FitSettings EditedFit() const;
  PolygonizeSettings EditedPoly() const;
  /** Puts values in the panel as if the user typed them (they become pending). */
  void Edit(const DisplaySettings& display);
  void Edit(const FitSettings& fit);
  void Edit(const PolygonizeSettings& poly);

  // The editors, for tests and the state file.
  QComboBox* BlendMode = nullptr;
  QDoubleSpinBox* HitsBlendGate = nullptr;
  QComboBox* DisplayMode = nullptr;
  QComboBox* ColorArray = nullptr;
  QComboBox* ColorMap = nullptr;
  QCheckBox* ShowLegend = nullptr;
  QPushButton* ColorButton = nullptr;
  QDoubleSpinBox* Ambient = nullptr;
  QDoubleSpinBox* Diffuse = nullptr;
  QDoubleSpinBox* Specular = nullptr;
  QDoubleSpinBox* SpecularPower = nullptr;
  QDoubleSpinBox* PointSize = nullptr;
  QComboBox* CutMode = nullptr;
  QSpinBox* Level = nullptr;
  QDoubleSpinBox* ErrorThreshold = nullptr;
  QDoubleSpinBox* PixelThreshold = nullptr;
  QDoubleSpinBox* ErrorPixelThreshold = nullptr;
  QCheckBox* FrustumCulling = nullptr;
  QCheckBox* InteractiveLOD = nullptr;

  QDoubleSpinBox* Tolerance = nullptr;
  QSpinBox* MaximumDepth = nullptr;
  QSpinBox* MinimumPoints = nullptr;
  QSpinBox* FaceSampledMinimumPoints = nullptr;
  QSpinBox* MaximumFitPoints = nullptr;
  QDoubleSpinBox* SupportFactor = nullptr;
  QComboBox* DegreePolicy = nullptr;
  QDoubleSpinBox* NormalWeight = nullptr;
  QDoubleSpinBox* Regularization = nullptr;
  QDoubleSpinBox* BoundingBoxPadding = nullptr;
  QCheckBox* StopAtDataResolution = nullptr;
  QCheckBox* ComputeBlendedError = nullptr;
  QCheckBox* SharpFeatures = nullptr;

  QDoubleSpinBox* CellsAcrossDiagonal = nullptr;
  QCheckBox* ProximityGate = nullptr;
  QDoubleSpinBox* PolyProximityFactor = nullptr;
  QDoubleSpinBox* MaximumMemory = nullptr;

  QPushButton* ApplyButton = nullptr;
  QPushButton* ResetButton = nullptr;

public slots:
  void Apply();
  void Reset();

signals:
  /** Apply pressed (or auto-applied) with these values for `item`. */
  void applyRequested(slimqt::PipelineItem* item,
    const slimqt::DisplaySettings& display,
    const slimqt::FitSettings& fit,
    const slimqt::PolygonizeSettings& poly);

private:
  void BuildFitGroup();
  void BuildPolygonizeGroup();
  void BuildDisplayGroup();
  void Show(const DisplaySettings& display, const FitSettings& fit, const PolygonizeSettings& poly);
  void MarkPending(QWidget* editor);
  void ClearPending();
  void Watch(QWidget* editor);
  void UpdateVisibility();
  QDoubleSpinBox* AddDouble(QFormLayout* form,
    const QString& label,
    double min,
    double max,
    bool scientific,
    const QString& tip);
  QSpinBox* AddInt(QFormLayout* form, const QString& label, int min, int max, const QString& tip);
  QComboBox* AddCombo(QFormLayout* form,
    const QString& label,
    const QStringList& items,
    const QString& tip);
  QCheckBox* AddCheck(QFormLayout* form, const QString& label, const QString& tip);

  PipelineItem* Item = nullptr;
  bool Pending = false;
  bool Loading = false;
  double Color[3] = { 1, 1, 1 };
  QGroupBox* FitGroup = nullptr;
  QGroupBox* PolyGroup = nullptr;
  QGroupBox* DisplayGroup = nullptr;
  QGroupBox* TreeGroup = nullptr;
  QCheckBox* AutoApply = nullptr;
  std::vector<QWidget*> PendingEditors;
};
} // namespace slimqt

#endif
