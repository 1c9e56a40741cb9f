// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlimQtFilterController.h
 * @brief The pipeline's filters: adds Fit SLIM (on meshes and point clouds) and Polygonize
 * (on SLIM trees) items, and applies them: the algorithm runs in a FilterTask, one at a
 * time, and its output replaces the item's; a cancelled or failed run leaves the item (its
 * output and applied parameters) as it was before the Apply.
 */
#ifndef SlimQtFilterController_h
#define SlimQtFilterController_h

#include "SlimQtPipeline.h"
#include "slimQtExport.h"

#include <QObject>

namespace slimqt
{
class FilterTask;
class MessagesPanel;

class SLIMQT_EXPORT FilterController : public QObject
{
  Q_OBJECT
public:
  FilterController(Pipeline* pipeline, MessagesPanel* messages, QObject* parent = nullptr);
  ~FilterController() override;

  /** A Fit SLIM item (not applied) under a mesh or point cloud; nullptr otherwise. */
  PipelineItem* AddFit(PipelineItem* input);
  /** A Polygonize item (not applied) under a SLIM tree; nullptr otherwise. */
  PipelineItem* AddPolygonize(PipelineItem* input);
  /**
   * Runs the item's filter with these parameters when they differ from the applied ones
   * or it never ran; returns whether a run started (a warning if another one is running).
   */
  bool Apply(PipelineItem* item, const FitSettings& fit, const PolygonizeSettings& poly);
  void Cancel();
  bool IsRunning() const;
  /** Blocks until the running filter is done and its result is in the pipeline. */
  void Wait();
  PipelineItem* GetRunningItem() const { return this->Item; }

signals:
  void started(slimqt::PipelineItem* item, const QString& what);
  void progress(double fraction);
  void finished(slimqt::PipelineItem* item, bool ok, const QString& summary);

private:
  void Done();
  QString Summary(PipelineItem* item) const;

  Pipeline* ThePipeline;
  MessagesPanel* Messages;
  FilterTask* Task;
  PipelineItem* Item = nullptr;
  FitSettings FitBefore;
  PolygonizeSettings PolyBefore;
};
} // namespace slimqt

#endif
