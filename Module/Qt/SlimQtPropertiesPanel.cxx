// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimQtPropertiesPanel.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace slimqt
{
namespace
{
const char* PendingStyle = "background-color: #fff0a0;";

/** A spin box that shows and reads any double in %g form (tolerances from 1e-9 to 1). */
class ScientificSpinBox : public QDoubleSpinBox
{
public:
  using QDoubleSpinBox::QDoubleSpinBox;
  QString textFromValue(double value) const override { return QString::number(value, 'g', 6); }
  double valueFromText(const QString& text) const override { return text.toDouble(); }
  QValidator::State validate(QString& text, int&) const override
  {
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (ok && v >= this->minimum() && v <= this->maximum())
    {
      return QValidator::Acceptable;
    }
    return text.isEmpty() || text.endsWith('e') || text.endsWith('-') || text.endsWith('.')
      ? QValidator::Intermediate
      : (ok ? QValidator::Intermediate : QValidator::Invalid);
  }
  void stepBy(int steps) override
  {
    const double v = this->value();
    this->setValue(v > 0 ? v * std::pow(10.0, 0.25 * steps) : this->minimum());
  }
};

QString ColorStyle(const double c[3])
{
  return QStringLiteral("background-color: rgb(%1, %2, %3);")
    .arg(int(c[0] * 255))
    .arg(int(c[1] * 255))
    .arg(int(c[2] * 255));
}
} // namespace

PropertiesPanel::PropertiesPanel(QWidget* parent)
  : QWidget(parent)
{
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(2, 2, 2, 2);
  auto* buttons = new QHBoxLayout();
  this->ApplyButton = new QPushButton(tr("Apply"), this);
  this->ApplyButton->setObjectName("Apply");
  this->ResetButton = new QPushButton(tr("Reset"), this);
  this->AutoApply = new QCheckBox(tr("Auto Apply"), this);
  buttons->addWidget(this->ApplyButton);
  buttons->addWidget(this->ResetButton);
  buttons->addWidget(this->AutoApply);
  buttons->addStretch(1);
  outer->addLayout(buttons);
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  auto* body = new QWidget(scroll);
  auto* layout = new QVBoxLayout(body);
  this->BuildFitGroup();
  this->BuildPolygonizeGroup();
  this->BuildDisplayGroup();
  layout->addWidget(this->FitGroup);
  layout->addWidget(this->PolyGroup);
  layout->addWidget(this->DisplayGroup);
  layout->addWidget(this->TreeGroup);
  layout->addStretch(1);
  scroll->setWidget(body);
  outer->addWidget(scroll);
  connect(this->ApplyButton, &QPushButton::clicked, this, &PropertiesPanel::Apply);
  connect(this->ResetButton, &QPushButton::clicked, this, &PropertiesPanel::Reset);
  connect(this->AutoApply,
    &QCheckBox::toggled,
    this,
    [this](bool on)
    {
      if (on && this->Pending)
      {
        this->Apply();
      }
    });
  this->SetItem(nullptr);
}

QDoubleSpinBox* PropertiesPanel::AddDouble(QFormLayout* form,
  const QString& label,
  double min,
  double max,
  bool scientific,
  const QString& tip)
{
  QDoubleSpinBox* box = scientific ? new ScientificSpinBox() : new QDoubleSpinBox();
  box->setRange(min, max);
  box->setDecimals(scientific ? 12 : 3);
  box->setSingleStep(scientific ? 1.0 : 0.05);
  box->setToolTip(tip);
  box->setKeyboardTracking(false);
  form->addRow(label, box);
  this->Watch(box);
  return box;
}

QSpinBox* PropertiesPanel::AddInt(QFormLayout* form,
  const QString& label,
  int min,
  int max,
  const QString& tip)
{
  auto* box = new QSpinBox();
  box->setRange(min, max);
  box->setToolTip(tip);
  box->setKeyboardTracking(false);
  form->addRow(label, box);
  this->Watch(box);
  return box;
}

QComboBox* PropertiesPanel::AddCombo(QFormLayout* form,
  const QString& label,
  const QStringList& items,
  const QString& tip)
{
  auto* box = new QComboBox();
  box->addItems(items);
  box->setToolTip(tip);
  form->addRow(label, box);
  this->Watch(box);
  return box;
}

QCheckBox* PropertiesPanel::AddCheck(QFormLayout* form, const QString& label, const QString& tip)
{
  auto* box = new QCheckBox();
  box->setToolTip(tip);
  form->addRow(label, box);
  this->Watch(box);
  return box;
}

void PropertiesPanel::BuildFitGroup()
{
  this->FitGroup = new QGroupBox(tr("Fit SLIM (vtkSLIMFitter)"));
  auto* f = new QFormLayout(this->FitGroup);
  this->Tolerance = this->AddDouble(f,
    tr("Tolerance"),
    1e-9,
    1.0,
    true,
    tr("Largest node error, as a fraction of the bounding-box diagonal"));
  this->MaximumDepth = this->AddInt(f, tr("Maximum depth"), 0, 20, tr("Octree levels at most"));
  this->MinimumPoints =
    this->AddInt(f, tr("Minimum points"), 1, 100000, tr("Points a support ball must hold"));
  this->FaceSampledMinimumPoints = this->AddInt(f,
    tr("Minimum points (face-sampled)"),
    1,
    100000,
    tr("Points a support ball must hold on coarse meshes (many samples per face)"));
  this->MaximumFitPoints = this->AddInt(f,
    tr("Maximum fit points"),
    64,
    100000000,
    tr("Points a local fit uses at most (subsampled beyond)"));
  this->SupportFactor = this->AddDouble(
    f, tr("Support factor"), 0.5, 4.0, false, tr("Support radius over the cell's half diagonal"));
  this->DegreePolicy = this->AddCombo(
    f, tr("Degree"), { tr("Adaptive"), tr("Linear"), tr("Quadratic") }, tr("Local fit degree"));
  this->NormalWeight = this->AddDouble(
    f, tr("Normal weight"), 1e-6, 1e3, true, tr("Weight of the normal constraints"));
  this->Regularization =
    this->AddDouble(f, tr("Regularization"), 0.0, 1.0, true, tr("Ridge term of the local fits"));
  this->BoundingBoxPadding = this->AddDouble(
    f, tr("Bounding box padding"), 0.0, 1.0, false, tr("Root cell padding, fraction"));
  this->StopAtDataResolution =
    this->AddCheck(f, tr("Stop at data resolution"), tr("A cell whose ball had to grow is a leaf"));
  this->ComputeBlendedError = this->AddCheck(
    f, tr("Compute blended error"), tr("Evaluate the blended surface at every input point"));
  this->SharpFeatures = this->AddCheck(f,
    tr("Sharp features"),
    tr("Edge and corner nodes at creases and thin walls (adaptive degree; .vtp only)"));
}

void PropertiesPanel::BuildPolygonizeGroup()
{
  this->PolyGroup = new QGroupBox(tr("Polygonize (vtkSLIMPolygonizer)"));
  auto* f = new QFormLayout(this->PolyGroup);
  this->CellsAcrossDiagonal = this->AddDouble(f,
    tr("Cells across diagonal"),
    1.0,
    1e6,
    true,
    tr("Marching-cubes resolution: cells across the supports' diagonal"));
  this->ProximityGate = this->AddCheck(
    f, tr("Proximity gate"), tr("Drop the sheets the mapper does not draw (see the class)"));
  this->PolyProximityFactor = this->AddDouble(
    f, tr("Proximity factor"), 0.0, 100.0, false, tr("Gate distance in support radii"));
  this->MaximumMemory =
    this->AddDouble(f, tr("Maximum memory (MiB)"), 1.0, 1e9, true, tr("Refuse runs above it"));
}

void PropertiesPanel::BuildDisplayGroup()
{
  this->DisplayGroup = new QGroupBox(tr("Display"));
  auto* d = new QFormLayout(this->DisplayGroup);
  this->ColorArray = this->AddCombo(d,
    tr("Colour by"),
    { tr("Solid colour") },
    tr("A node (point) array; blended like the surface for SLIM trees"));
  this->ColorMap = this->AddCombo(d, tr("Colour map"), ColorMapNames(), QString());
  this->ShowLegend = this->AddCheck(d, tr("Colour legend"), tr("Show a scalar bar"));
  this->ColorButton = new QPushButton(tr("..."));
  d->addRow(tr("Solid colour"), this->ColorButton);
  connect(this->ColorButton,
    &QPushButton::clicked,
    this,
    [this]()
    {
      const QColor initial = QColor::fromRgbF(this->Color[0], this->Color[1], this->Color[2]);
      const QColor c = QColorDialog::getColor(initial, this, tr("Solid colour"));
      if (c.isValid())
      {
        this->Color[0] = c.redF();
        this->Color[1] = c.greenF();
        this->Color[2] = c.blueF();
        this->MarkPending(this->ColorButton);
      }
    });
  this->Ambient = this->AddDouble(d, tr("Ambient"), 0.0, 1.0, false, QString());
  this->Diffuse = this->AddDouble(d, tr("Diffuse"), 0.0, 1.0, false, QString());
  this->Specular = this->AddDouble(d, tr("Specular"), 0.0, 1.0, false, QString());
  this->SpecularPower = this->AddDouble(d, tr("Specular power"), 1.0, 128.0, false, QString());
  this->PointSize = this->AddDouble(d, tr("Point size"), 1.0, 20.0, false, tr("Point clouds"));

  this->TreeGroup = new QGroupBox(tr("SLIM surface (vtkSLIMMapper)"));
  auto* t = new QFormLayout(this->TreeGroup);
  this->BlendMode = this->AddCombo(t,
    tr("Blend mode"),
    { tr("Hits"), tr("Functions") },
    tr("Blend the nodes' hit points (authors) or their functions"));
  this->HitsBlendGate = this->AddDouble(t,
    tr("Hits gate"),
    0.0,
    10.0,
    false,
    tr("Blend of hits: draw again behind pixels whose sum of weights is below this, drop "
       "those still below (0: off; 0.5 removes the fringes of CAD parts)"));
  this->DisplayMode = this->AddCombo(t,
    tr("Display mode"),
    { tr("Shaded"),
      tr("Normal"),
      tr("Depth"),
      tr("Node id"),
      tr("Weight sum"),
      tr("Level"),
      tr("Support spheres"),
      tr("Billboards") },
    QString());
  this->CutMode = this->AddCombo(t,
    tr("Cut mode"),
    { tr("Leaves"), tr("Level"), tr("Error threshold"), tr("Screen radius"), tr("Screen error") },
    tr("Which nodes are drawn (vtkSLIMTreeCut)"));
  this->Level = this->AddInt(t, tr("Level"), 0, 64, tr("Level cut"));
  this->ErrorThreshold =
    this->AddDouble(t, tr("Error threshold"), 0.0, 1e9, true, tr("Error cut, input units"));
  this->PixelThreshold = this->AddDouble(
    t, tr("Pixel threshold"), 0.0, 1e6, true, tr("Screen-radius cut: largest radius, pixels"));
  this->ErrorPixelThreshold = this->AddDouble(
    t, tr("Error pixel threshold"), 0.0, 1e6, true, tr("Screen-error cut: largest error, pixels"));
  this->FrustumCulling = this->AddCheck(t, tr("Frustum culling"), QString());
  this->InteractiveLOD = this->AddCheck(t,
    tr("Interactive LOD"),
    tr("Coarser screen cuts while the camera moves (the mapper's adaptive threshold)"));
}

void PropertiesPanel::Watch(QWidget* editor)
{
  if (auto* box = qobject_cast<QDoubleSpinBox*>(editor))
  {
    connect(box,
      QOverload<double>::of(&QDoubleSpinBox::valueChanged),
      this,
      [this, editor]() { this->MarkPending(editor); });
  }
  else if (auto* ibox = qobject_cast<QSpinBox*>(editor))
  {
    connect(ibox,
      QOverload<int>::of(&QSpinBox::valueChanged),
      this,
      [this, editor]() { this->MarkPending(editor); });
  }
  else if (auto* combo = qobject_cast<QComboBox*>(editor))
  {
    connect(combo,
      QOverload<int>::of(&QComboBox::currentIndexChanged),
      this,
      [this, editor]() { this->MarkPending(editor); });
  }
  else if (auto* check = qobject_cast<QCheckBox*>(editor))
  {
    connect(check, &QCheckBox::toggled, this, [this, editor]() { this->MarkPending(editor); });
  }
}

void PropertiesPanel::MarkPending(QWidget* editor)
{
  if (this->Loading || !this->Item)
  {
    return;
  }
  if (editor != this->ColorButton)
  {
    editor->setStyleSheet(PendingStyle);
  }
  if (std::find(this->PendingEditors.begin(), this->PendingEditors.end(), editor) ==
    this->PendingEditors.end())
  {
    this->PendingEditors.push_back(editor);
  }
  this->Pending = true;
  this->ApplyButton->setEnabled(true);
  this->ResetButton->setEnabled(true);
  this->ApplyButton->setStyleSheet("background-color: #70b0ff; font-weight: bold;");
  if (editor == this->ColorButton)
  {
    this->ColorButton->setStyleSheet(ColorStyle(this->Color) + "border: 2px solid #e0a000;");
  }
  this->UpdateVisibility();
  if (this->AutoApply->isChecked())
  {
    this->Apply();
  }
}

void PropertiesPanel::ClearPending()
{
  for (QWidget* editor : this->PendingEditors)
  {
    editor->setStyleSheet(QString());
  }
  this->PendingEditors.clear();
  this->ColorButton->setStyleSheet(ColorStyle(this->Color));
  this->Pending = false;
  // A filter never applied can always be applied.
  const bool unapplied = this->Item && !this->Item->HasOutput();
  this->ApplyButton->setEnabled(unapplied);
  this->ApplyButton->setStyleSheet(
    unapplied ? "background-color: #70b0ff; font-weight: bold;" : "");
  this->ResetButton->setEnabled(false);
}

void PropertiesPanel::SetAutoApply(bool on)
{
  this->AutoApply->setChecked(on);
}

bool PropertiesPanel::GetAutoApply() const
{
  return this->AutoApply->isChecked();
}

void PropertiesPanel::SetItem(PipelineItem* item)
{
  this->Item = item;
  this->FitGroup->setVisible(item && item->Kind == ItemKind::FitFilter);
  this->PolyGroup->setVisible(item && item->Kind == ItemKind::Polygonize);
  this->DisplayGroup->setVisible(item != nullptr);
  this->Reset();
}

void PropertiesPanel::UpdateVisibility()
{
  const bool tree = this->Item &&
    (this->Item->IsTree() || (this->Item->Kind == ItemKind::FitFilter && !this->Item->HasOutput()));
  this->TreeGroup->setVisible(tree);
  this->PointSize->setEnabled(!tree);
  this->HitsBlendGate->setEnabled(this->BlendMode->currentIndex() == 0);
  const int mode = this->CutMode->currentIndex();
  this->Level->setEnabled(mode == 1);
  this->ErrorThreshold->setEnabled(mode == 2);
  this->PixelThreshold->setEnabled(mode == 3 || mode == 4);
  this->ErrorPixelThreshold->setEnabled(mode == 4);
  const bool colored = this->ColorArray->currentIndex() > 0;
  this->ColorMap->setEnabled(colored);
  this->ShowLegend->setEnabled(colored);
}

void PropertiesPanel::Show(const DisplaySettings& d,
  const FitSettings& f,
  const PolygonizeSettings& p)
{
  this->Loading = true;
  // The arrays of the item's output (a filter not applied yet: of its input).
  this->ColorArray->clear();
  this->ColorArray->addItem(tr("Solid colour"));
  vtkPolyData* data = this->Item ? this->Item->Output.Get() : nullptr;
  for (int i = 0; data && i < data->GetPointData()->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = data->GetPointData()->GetArray(i);
    if (a && a->GetName())
    {
      this->ColorArray->addItem(QString::fromUtf8(a->GetName()));
    }
  }
  const int array = d.ColorArray.isEmpty() ? 0 : this->ColorArray->findText(d.ColorArray);
  if (array < 0)
  {
    this->ColorArray->addItem(d.ColorArray); // kept, the item may get it back
  }
  this->ColorArray->setCurrentIndex(array < 0 ? this->ColorArray->count() - 1 : array);
  this->ColorMap->setCurrentIndex(std::max(0, this->ColorMap->findText(d.ColorMap)));
  this->ShowLegend->setChecked(d.ShowLegend);
  std::copy(d.Color, d.Color + 3, this->Color);
  this->Ambient->setValue(d.Ambient);
  this->Diffuse->setValue(d.Diffuse);
  this->Specular->setValue(d.Specular);
  this->SpecularPower->setValue(d.SpecularPower);
  this->PointSize->setValue(d.PointSize);
  this->BlendMode->setCurrentIndex(d.BlendMode);
  this->HitsBlendGate->setValue(d.HitsBlendGate);
  this->DisplayMode->setCurrentIndex(d.DisplayMode);
  this->CutMode->setCurrentIndex(d.CutMode);
  this->Level->setValue(d.Level);
  this->ErrorThreshold->setValue(d.ErrorThreshold);
  this->PixelThreshold->setValue(d.PixelThreshold);
  this->ErrorPixelThreshold->setValue(d.ErrorPixelThreshold);
  this->FrustumCulling->setChecked(d.FrustumCulling);
  this->InteractiveLOD->setChecked(d.InteractiveLOD);

  this->Tolerance->setValue(f.Tolerance);
  this->MaximumDepth->setValue(f.MaximumDepth);
  this->MinimumPoints->setValue(f.MinimumPoints);
  this->FaceSampledMinimumPoints->setValue(f.FaceSampledMinimumPoints);
  this->MaximumFitPoints->setValue(
    static_cast<int>(std::min<long long>(f.MaximumFitPoints, 100000000)));
  this->SupportFactor->setValue(f.SupportFactor);
  this->DegreePolicy->setCurrentIndex(f.DegreePolicy);
  this->NormalWeight->setValue(f.NormalWeight);
  this->Regularization->setValue(f.Regularization);
  this->BoundingBoxPadding->setValue(f.BoundingBoxPadding);
  this->StopAtDataResolution->setChecked(f.StopAtDataResolution);
  this->ComputeBlendedError->setChecked(f.ComputeBlendedError);
  this->SharpFeatures->setChecked(f.SharpFeatures);
  this->CellsAcrossDiagonal->setValue(p.CellsAcrossDiagonal);
  this->ProximityGate->setChecked(p.ProximityGate);
  this->PolyProximityFactor->setValue(p.ProximityFactor);
  this->MaximumMemory->setValue(p.MaximumMemory);
  this->Loading = false;
  this->UpdateVisibility();
}

void PropertiesPanel::Reset()
{
  this->setEnabled(this->Item != nullptr);
  this->Show(this->Item ? this->Item->Display : DisplaySettings(),
    this->Item ? this->Item->Fit : FitSettings::Defaults(),
    this->Item ? this->Item->Poly : PolygonizeSettings());
  this->ClearPending();
}

void PropertiesPanel::Apply()
{
  if (!this->Item)
  {
    return;
  }
  PipelineItem* item = this->Item;
  const DisplaySettings display = this->EditedDisplay();
  const FitSettings fit = this->EditedFit();
  const PolygonizeSettings poly = this->EditedPoly();
  this->ClearPending();
  emit this->applyRequested(item, display, fit, poly);
}

DisplaySettings PropertiesPanel::EditedDisplay() const
{
  DisplaySettings d;
  d.ColorArray = this->ColorArray->currentIndex() > 0 ? this->ColorArray->currentText() : QString();
  d.ColorMap = this->ColorMap->currentText();
  d.ShowLegend = this->ShowLegend->isChecked();
  std::copy(this->Color, this->Color + 3, d.Color);
  d.Ambient = this->Ambient->value();
  d.Diffuse = this->Diffuse->value();
  d.Specular = this->Specular->value();
  d.SpecularPower = this->SpecularPower->value();
  d.PointSize = this->PointSize->value();
  d.BlendMode = this->BlendMode->currentIndex();
  d.HitsBlendGate = this->HitsBlendGate->value();
  d.DisplayMode = this->DisplayMode->currentIndex();
  d.CutMode = this->CutMode->currentIndex();
  d.Level = this->Level->value();
  d.ErrorThreshold = this->ErrorThreshold->value();
  d.PixelThreshold = this->PixelThreshold->value();
  d.ErrorPixelThreshold = this->ErrorPixelThreshold->value();
  d.FrustumCulling = this->FrustumCulling->isChecked();
  d.InteractiveLOD = this->InteractiveLOD->isChecked();
  return d;
}

FitSettings PropertiesPanel::EditedFit() const
{
  FitSettings f;
  f.Tolerance = this->Tolerance->value();
  f.MaximumDepth = this->MaximumDepth->value();
  f.MinimumPoints = this->MinimumPoints->value();
  f.FaceSampledMinimumPoints = this->FaceSampledMinimumPoints->value();
  f.MaximumFitPoints = this->MaximumFitPoints->value();
  f.SupportFactor = this->SupportFactor->value();
  f.DegreePolicy = this->DegreePolicy->currentIndex();
  f.NormalWeight = this->NormalWeight->value();
  f.Regularization = this->Regularization->value();
  f.BoundingBoxPadding = this->BoundingBoxPadding->value();
  f.StopAtDataResolution = this->StopAtDataResolution->isChecked();
  f.ComputeBlendedError = this->ComputeBlendedError->isChecked();
  f.SharpFeatures = this->SharpFeatures->isChecked();
  return f;
}

PolygonizeSettings PropertiesPanel::EditedPoly() const
{
  PolygonizeSettings p;
  p.CellsAcrossDiagonal = this->CellsAcrossDiagonal->value();
  p.ProximityGate = this->ProximityGate->isChecked();
  p.ProximityFactor = this->PolyProximityFactor->value();
  p.MaximumMemory = this->MaximumMemory->value();
  return p;
}

void PropertiesPanel::Edit(const DisplaySettings& display)
{
  const FitSettings fit = this->EditedFit();
  const bool wasPending = this->Pending;
  this->Show(display, fit, this->EditedPoly());
  if (this->Item && (wasPending || display != this->Item->Display))
  {
    this->MarkPending(this->DisplayGroup);
  }
}

void PropertiesPanel::Edit(const FitSettings& fit)
{
  const DisplaySettings display = this->EditedDisplay();
  this->Show(display, fit, this->EditedPoly());
  if (this->Item)
  {
    this->MarkPending(this->FitGroup);
  }
}

void PropertiesPanel::Edit(const PolygonizeSettings& poly)
{
  this->Show(this->EditedDisplay(), this->EditedFit(), poly);
  if (this->Item)
  {
    this->MarkPending(this->PolyGroup);
  }
}
} // namespace slimqt
