// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimQtFitTask.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkSLIMFitter.h"

#include <QElapsedTimer>
#include <QPointer>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cmath>
#include <exception>
#include <string>

namespace slimqt
{
FitTask::FitTask(QObject* parent)
  : QObject(parent)
{
}

FitTask::~FitTask()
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

bool FitTask::Start(vtkPolyData* input, const FitSettings& settings)
{
  if (this->Running || !input)
  {
    return false;
  }
  this->Running = true;
  this->Last = Result();
  this->LastPercent = -1;
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(input);
  this->Fitter = vtkSmartPointer<vtkSLIMFitter>::New();
  settings.Apply(this->Fitter);
  this->Fitter->SetInputData(copy);

  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(this);
  onProgress->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* self = static_cast<FitTask*>(clientData);
      const double fraction = *static_cast<double*>(callData);
      const int percent = static_cast<int>(std::floor(fraction * 100.0));
      // One queued call per percent, not one per level step.
      if (percent == self->LastPercent.exchange(percent))
      {
        return;
      }
      QMetaObject::invokeMethod(
        self, [self, fraction]() { emit self->progress(fraction); }, Qt::QueuedConnection);
    });
  this->Fitter->AddObserver(vtkCommand::ProgressEvent, onProgress);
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
  this->Fitter->AddObserver(vtkCommand::ErrorEvent, onError);

  vtkSLIMFitter* fitter = this->Fitter;
  Result* result = &this->Last;
  this->Worker = QThread::create(
    [fitter, result]()
    {
      // Below the window and the rasterizer: nice 10 for this thread and those it starts
      // (Linux nice values are per thread and inherited). Not SCHED_IDLE, which starves
      // the fit on a busy machine.
      setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
      QElapsedTimer timer;
      timer.start();
      try
      {
        fitter->Update();
      }
      catch (const std::exception& e)
      {
        result->Error = QString::fromUtf8(e.what());
      }
      result->Seconds = timer.elapsed() / 1000.0;
    });
  connect(this->Worker, &QThread::finished, this, &FitTask::Done);
  connect(this->Worker, &QThread::finished, this->Worker, &QObject::deleteLater);
  this->Worker->start();
  return true;
}

void FitTask::Cancel()
{
  if (this->Running && this->Fitter)
  {
    this->Fitter->SetAbortExecute(1);
  }
}

void FitTask::Wait()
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

void FitTask::Done()
{
  if (!this->Running)
  {
    return;
  }
  this->Running = false;
  Result& r = this->Last;
  r.Cancelled = this->Fitter->GetAbortExecute() != 0;
  vtkPolyData* output = this->Fitter->GetOutput();
  if (!r.Cancelled && r.Error.isEmpty() && output && output->GetNumberOfPoints() > 0)
  {
    r.Tree = vtkSmartPointer<vtkPolyData>::New();
    r.Tree->ShallowCopy(output);
    r.Nodes = this->Fitter->GetNumberOfNodes();
    r.Leaves = this->Fitter->GetNumberOfLeaves();
    r.BlendedRMSError = this->Fitter->GetBlendedRMSError();
    r.BlendedMaximumError = this->Fitter->GetBlendedMaximumError();
  }
  else if (!r.Cancelled && r.Error.isEmpty())
  {
    r.Error = QStringLiteral("the fit gave an empty tree");
  }
  this->Fitter = nullptr;
  emit this->finished();
}
} // namespace slimqt
