// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlimQtFilterTask.h
 * @brief One run of a filter (vtkSLIMFitter, vtkSLIMPolygonizer) in a worker thread (a
 * QThread): the algorithm's vtkCommand::ProgressEvent reaches the GUI thread as
 * progress(), Cancel() sets the algorithm's AbortExecute, finished() gives the output (or
 * why there is none). The input is copied first, so the pipeline's data is never touched
 * by the worker.
 */
#ifndef SlimQtFilterTask_h
#define SlimQtFilterTask_h

#include "slimQtExport.h"

#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h"

#include <QObject>
#include <QPointer>
#include <QThread>

#include <atomic>

namespace slimqt
{
class SLIMQT_EXPORT FilterTask : public QObject
{
  Q_OBJECT
public:
  explicit FilterTask(QObject* parent = nullptr);
  ~FilterTask() override;

  /** Runs `algorithm` (its parameters set) on a copy of `input`; false if one is running. */
  bool Start(vtkPolyDataAlgorithm* algorithm, vtkPolyData* input);
  bool IsRunning() const { return this->Running; }
  /** Asks the algorithm to stop; finished() follows with Cancelled set. */
  void Cancel();
  /** Blocks until the running filter ends (state loading, tests). */
  void Wait();

  struct Result
  {
    vtkSmartPointer<vtkPolyData> Output; ///< nullptr when cancelled or failed
    bool Cancelled = false;
    QString Error;
    double Seconds = 0.0;
    /** The algorithm that ran, for its figures (the fitter's errors...). */
    vtkSmartPointer<vtkPolyDataAlgorithm> Algorithm;
  };
  const Result& GetResult() const { return this->Last; }

signals:
  void progress(double fraction);
  void finished();

private:
  void Done();

  vtkSmartPointer<vtkPolyDataAlgorithm> Algorithm;
  QPointer<QThread> Worker;
  Result Last;
  bool Running = false;
  std::atomic<int> LastPercent{ -1 };
  std::atomic<qint64> LastReport{ 0 }; ///< steady clock, ms
};
} // namespace slimqt

#endif
