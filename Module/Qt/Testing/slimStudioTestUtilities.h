// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file slimStudioTestUtilities.h
 * @brief Helpers of SLIM Studio's QtTest: files from the environment, images, mouse drags
 * (Qt5's QTest::mouseMove carries no buttons, so drags are QMouseEvents sent directly).
 */
#ifndef slimStudioTestUtilities_h
#define slimStudioTestUtilities_h

#include "SlimQtRenderView.h"
#include "slimTestRendering.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QMouseEvent>
#include <QTest>

#include <algorithm>
#include <cstdlib>

namespace slimstudiotest
{
inline QString Env(const char* name)
{
  const char* v = std::getenv(name);
  return v ? QString::fromLocal8Bit(v) : QString();
}

/** A file under SLIM_SHARED_DIR, empty when absent. */
inline QString SharedFile(const QString& relative)
{
  const QString path = QDir(Env("SLIM_SHARED_DIR")).filePath(relative);
  return !Env("SLIM_SHARED_DIR").isEmpty() && QFileInfo(path).isFile() ? path : QString();
}

inline QString DataFile(const QString& name)
{
  return QDir(Env("SLIM_DATA_DIR")).filePath(name);
}

inline QString OutputFile(const QString& name)
{
  const QString dir =
    Env("SLIM_STUDIO_OUTPUT").isEmpty() ? QDir::tempPath() : Env("SLIM_STUDIO_OUTPUT");
  return QDir(dir).filePath(name);
}

/** Lets the event loop run for `ms` (renders, queued calls). */
inline void Spin(int ms = 50)
{
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < ms)
  {
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  }
}

inline bool WritePNG(vtkImageData* image, const QString& path)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  const QByteArray name = path.toLocal8Bit();
  writer->SetFileName(name.constData());
  writer->Write();
  return writer->GetErrorCode() == 0;
}

using slimtest::MaxDifference; // largest per-channel difference, -1 if sizes differ

/** Pixels that differ from the first pixel (the background) by more than 8. */
inline long CoveredPixels(vtkImageData* image)
{
  auto* p = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  long count = 0;
  const int nc = p->GetNumberOfComponents();
  for (vtkIdType i = 0; i < p->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (std::abs(int(p->GetValue(i * nc + c)) - int(p->GetValue(c))) > 8)
      {
        ++count;
        break;
      }
    }
  }
  return count;
}

/** A left-button drag across a view's widget, as a user's. */
inline void Drag(QWidget* w, QPoint from, QPoint to, int steps = 8)
{
  auto send = [w](QEvent::Type type, QPoint at, Qt::MouseButton button, Qt::MouseButtons buttons)
  {
    QMouseEvent e(type, at, w->mapToGlobal(at), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(w, &e);
  };
  send(QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= steps; ++i)
  {
    send(QEvent::MouseMove, from + (to - from) * i / steps, Qt::NoButton, Qt::LeftButton);
    QApplication::processEvents();
  }
  send(QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  QApplication::processEvents();
}

inline void Click(QWidget* w, QPoint at)
{
  QMouseEvent press(QEvent::MouseButtonPress,
    at,
    w->mapToGlobal(at),
    Qt::LeftButton,
    Qt::LeftButton,
    Qt::NoModifier);
  QApplication::sendEvent(w, &press);
  QMouseEvent release(QEvent::MouseButtonRelease,
    at,
    w->mapToGlobal(at),
    Qt::LeftButton,
    Qt::NoButton,
    Qt::NoModifier);
  QApplication::sendEvent(w, &release);
}
} // namespace slimstudiotest

#endif
