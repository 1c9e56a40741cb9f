// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlimQtFitTask.h
 * @brief One run of vtkSLIMFitter in a worker thread (a QThread): the fitter's
 * vtkCommand::ProgressEvent reaches the GUI thread as progress(), Cancel() sets the
 * algorithm's AbortExecute, finished() gives the tree (or why there is none). The input is
 * copied first, so the pipeline's data is never touched by the worker.
 */
#ifndef SlimQtFitTask_h
#define SlimQtFitTask_h

#include "SlimQtSettings.h"
#include "slimQtExport.h"

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <QObject>
#include <QPointer>
#include <QThread>

#include <atomic>

class vtkSLIMFitter;

namespace slimqt
{
class SLIMQT_EXPORT FitTask : public QObject
{
  Q_OBJECT
public:
  explicit FitTask(QObject* parent = nullptr);
  ~FitTask() override;

  /** Starts a fit of `input` (false if one is running). */
  bool Start(vtkPolyData* input, const FitSettings& settings);
  bool IsRunning() const { return this->Running; }
  /** Asks the fitter to stop; finished() follows with Cancelled set. */
  void Cancel();
  /** Blocks until the running fit ends (state loading, tests). */
  void Wait();

  struct Result
  {
    vtkSmartPointer<vtkPolyData> Tree; ///< nullptr when cancelled or failed
    bool Cancelled = false;
    QString Error;
    double Seconds = 0.0;
    long long Nodes = 0;
    long long Leaves = 0;
    double BlendedRMSError = 0.0;
    double BlendedMaximumError = 0.0;
  };
  const Result& GetResult() const { return this->Last; }

signals:
  void progress(double fraction);
  void finished();

private:
  void Done();

  vtkSmartPointer<vtkSLIMFitter> Fitter;
  QPointer<QThread> Worker;
  Result Last;
  bool Running = false;
  std::atomic<int> LastPercent{ -1 };
};
} // namespace slimqt

#endif
