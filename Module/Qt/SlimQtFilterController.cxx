// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimQtFilterController.h"

#include "SlimQtFilterTask.h"
#include "SlimQtMessages.h"

#include "vtkSLIMFitter.h"
#include "vtkSLIMPolygonizer.h"
#include "vtkSLIMTree.h"

namespace slimqt
{
FilterController::FilterController(Pipeline* pipeline, MessagesPanel* messages, QObject* parent)
  : QObject(parent)
  , ThePipeline(pipeline)
  , Messages(messages)
  , Task(new FilterTask(this))
{
  connect(this->Task, &FilterTask::progress, this, &FilterController::progress);
  connect(this->Task, &FilterTask::finished, this, &FilterController::Done);
  // A filter whose input goes away cannot finish into the pipeline.
  connect(pipeline,
    &Pipeline::itemRemoved,
    this,
    [this](PipelineItem* removed)
    {
      if (removed == this->Item)
      {
        this->Task->Cancel();
        this->Item = nullptr;
      }
    });
}

FilterController::~FilterController() = default;

PipelineItem* FilterController::AddFit(PipelineItem* input)
{
  if (!input || !input->Output || input->IsTree())
  {
    this->Messages->Post(
      MessagesPanel::Warning, tr("Fit SLIM: select a mesh or a point cloud first"));
    return nullptr;
  }
  return this->ThePipeline->AddItem(
    tr("FitSLIM%1").arg(input->Children.size() + 1), ItemKind::FitFilter, nullptr, input);
}

PipelineItem* FilterController::AddPolygonize(PipelineItem* input)
{
  if (!input || !input->IsTree())
  {
    this->Messages->Post(MessagesPanel::Warning, tr("Polygonize: select a SLIM tree first"));
    return nullptr;
  }
  return this->ThePipeline->AddItem(
    tr("Polygonize%1").arg(input->Children.size() + 1), ItemKind::Polygonize, nullptr, input);
}

bool FilterController::Apply(PipelineItem* item,
  const FitSettings& fit,
  const PolygonizeSettings& poly)
{
  if (!item->IsFilter() || !item->Parent || !item->Parent->Output)
  {
    return false;
  }
  const bool fitting = item->Kind == ItemKind::FitFilter;
  if (item->HasOutput() && (fitting ? fit == item->Fit : poly == item->Poly))
  {
    return false;
  }
  if (this->Task->IsRunning())
  {
    this->Messages->Post(
      MessagesPanel::Warning, tr("A filter is running: wait for it or cancel it"));
    return false;
  }
  this->FitBefore = item->Fit;
  this->PolyBefore = item->Poly;
  this->Item = item;
  vtkSmartPointer<vtkPolyDataAlgorithm> algorithm;
  if (fitting)
  {
    item->Fit = fit;
    auto fitter = vtkSmartPointer<vtkSLIMFitter>::New();
    fit.Apply(fitter);
    algorithm = fitter;
  }
  else
  {
    item->Poly = poly;
    auto polygonizer = vtkSmartPointer<vtkSLIMPolygonizer>::New();
    poly.Apply(polygonizer);
    algorithm = polygonizer;
  }
  emit this->started(item, tr("%1 of %2").arg(KindName(item->Kind), item->Parent->Name));
  return this->Task->Start(algorithm, item->Parent->Output);
}

void FilterController::Cancel()
{
  this->Task->Cancel();
}

bool FilterController::IsRunning() const
{
  return this->Task->IsRunning();
}

void FilterController::Wait()
{
  this->Task->Wait();
}

QString FilterController::Summary(PipelineItem* item) const
{
  const FilterTask::Result& r = this->Task->GetResult();
  const QString what = tr("%1 of %2").arg(KindName(item->Kind), item->Parent->Name);
  if (auto* fitter = vtkSLIMFitter::SafeDownCast(r.Algorithm))
  {
    return tr("%1: %2 nodes, %3 leaves in %4 s; blended error RMS %5, max %6")
      .arg(what)
      .arg(vtkSLIMTree::GetNumberOfNodes(r.Output))
      .arg(vtkSLIMTree::GetNumberOfLeaves(r.Output))
      .arg(r.Seconds, 0, 'f', 2)
      .arg(fitter->GetBlendedRMSError(), 0, 'g', 3)
      .arg(fitter->GetBlendedMaximumError(), 0, 'g', 3);
  }
  auto* polygonizer = vtkSLIMPolygonizer::SafeDownCast(r.Algorithm);
  return tr("%1: %2 triangles, %3 vertices in %4 s (voxel %5, %6 triangles gated)")
    .arg(what)
    .arg(r.Output->GetNumberOfPolys())
    .arg(r.Output->GetNumberOfPoints())
    .arg(r.Seconds, 0, 'f', 2)
    .arg(polygonizer ? polygonizer->GetLastVoxelSize() : 0.0, 0, 'g', 3)
    .arg(polygonizer ? polygonizer->GetLastNumberOfGatedTriangles() : 0);
}

void FilterController::Done()
{
  PipelineItem* item = this->Item;
  this->Item = nullptr;
  const FilterTask::Result& r = this->Task->GetResult();
  if (!item)
  {
    emit this->finished(nullptr, false, tr("the filter's item was deleted"));
    return;
  }
  const QString what = tr("%1 of %2").arg(KindName(item->Kind), item->Parent->Name);
  if (!r.Output)
  {
    // Cancelled or failed: the item keeps what it had before this Apply.
    item->Fit = this->FitBefore;
    item->Poly = this->PolyBefore;
    const QString summary =
      r.Cancelled ? tr("%1 cancelled").arg(what) : tr("%1 failed: %2").arg(what, r.Error);
    this->Messages->Post(r.Cancelled ? MessagesPanel::Info : MessagesPanel::Error, summary);
    emit this->finished(item, false, summary);
    return;
  }
  const bool first = !item->HasOutput();
  this->ThePipeline->SetOutput(item, r.Output);
  if (first)
  {
    // ParaView's habit: the input is hidden in the views that show the output.
    this->ThePipeline->SetVisibleWhereShown(item->Parent, false, item);
  }
  const QString summary = this->Summary(item);
  this->Messages->Post(MessagesPanel::Info, summary);
  emit this->finished(item, true, summary);
}
} // namespace slimqt
