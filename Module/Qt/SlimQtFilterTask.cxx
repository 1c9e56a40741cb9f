// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimQtFilterTask.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"

#include <QElapsedTimer>
#include <QPointer>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <string>

namespace slimqt
{
FilterTask::FilterTask(QObject* parent)
  : QObject(parent)
{
}

FilterTask::~FilterTask()
{
  if (this->Running)
  {
    this->Cancel();
    if (this->Worker)
    {
      this->Worker->wait();
    }
  }
}

bool FilterTask::Start(vtkPolyDataAlgorithm* algorithm, vtkPolyData* input)
{
  if (this->Running || !input || !algorithm)
  {
    return false;
  }
  this->Running = true;
  this->Last = Result();
  this->LastPercent = -1;
  this->LastReport = 0;
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(input);
  this->Algorithm = algorithm;
  this->Algorithm->SetAbortExecute(0);
  this->Algorithm->SetInputData(copy);

  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(this);
  onProgress->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* self = static_cast<FilterTask*>(clientData);
      const double fraction = *static_cast<double*>(callData);
      const int percent = static_cast<int>(std::floor(fraction * 100.0));
      // At most one queued call per percent and per 50 ms (each repaints the window, which
      // on llvmpipe composes the whole window), and always the last one.
      const qint64 now = std::chrono::duration_cast<std::chrono::milliseconds>(
        std::chrono::steady_clock::now().time_since_epoch())
                           .count();
      if (fraction < 1.0 &&
        (percent == self->LastPercent.load() || now - self->LastReport.load() < 50))
      {
        return;
      }
      self->LastPercent = percent;
      self->LastReport = now;
      QMetaObject::invokeMethod(
        self, [self, fraction]() { emit self->progress(fraction); }, Qt::QueuedConnection);
    });
  this->Algorithm->AddObserver(vtkCommand::ProgressEvent, onProgress);
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&this->Last);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* result = static_cast<Result*>(clientData);
      if (callData && result->Error.isEmpty())
      {
        QString text = QString::fromUtf8(static_cast<const char*>(callData)).trimmed();
        const int at = text.lastIndexOf(QStringLiteral("): "));
        result->Error = (at >= 0 ? text.mid(at + 3) : text).simplified();
      }
    });
  this->Algorithm->AddObserver(vtkCommand::ErrorEvent, onError);

  Result* result = &this->Last;
  this->Worker = QThread::create(
    [algorithm, result]()
    {
      // Below the window and the rasterizer: nice 10 for this thread and those it starts
      // (Linux nice values are per thread and inherited). Not SCHED_IDLE, which starves
      // the filter on a busy machine.
      setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
      QElapsedTimer timer;
      timer.start();
      try
      {
        algorithm->Update();
      }
      catch (const std::exception& e)
      {
        result->Error = QString::fromUtf8(e.what());
      }
      result->Seconds = timer.elapsed() / 1000.0;
    });
  connect(this->Worker, &QThread::finished, this, &FilterTask::Done);
  connect(this->Worker, &QThread::finished, this->Worker, &QObject::deleteLater);
  this->Worker->start();
  return true;
}

void FilterTask::Cancel()
{
  if (this->Running && this->Algorithm)
  {
    this->Algorithm->SetAbortExecute(1);
  }
}

void FilterTask::Wait()
{
  if (this->Running)
  {
    if (this->Worker)
    {
      this->Worker->wait();
    }
    this->Done();
  }
}

void FilterTask::Done()
{
  if (!this->Running)
  {
    return;
  }
  this->Running = false;
  Result& r = this->Last;
  r.Cancelled = this->Algorithm->GetAbortExecute() != 0;
  r.Algorithm = this->Algorithm;
  vtkPolyData* output = this->Algorithm->GetOutput();
  if (!r.Cancelled && r.Error.isEmpty() && output && output->GetNumberOfPoints() > 0)
  {
    r.Output = vtkSmartPointer<vtkPolyData>::New();
    r.Output->ShallowCopy(output);
  }
  else if (!r.Cancelled && r.Error.isEmpty())
  {
    r.Error = QStringLiteral("the output is empty");
  }
  this->Algorithm = nullptr;
  emit this->finished();
}
} // namespace slimqt
