// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// slim-studio: the SLIM Studio desktop application (see docs/studio.md).
//   slim-studio [FILE...] [--state STATE.json] [--screenshot OUT.png] [--bench N] [--size WxH]
// Files are opened as with File > Open; --screenshot renders the view once the files are
// open, writes the image and exits (0 when written); --bench renders N frames of the view
// at --size, turning the camera, prints the mean frame time and exits (the figure to set
// beside `slim bench render` at the same size, docs/studio.md).
#include "SlimQtMainWindow.h"
#include "SlimQtMessages.h"
#include "SlimQtRenderView.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkCamera.h"
#include "vtkGenericOpenGLRenderWindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdio>
#include <iostream>

namespace
{
/** Mean milliseconds of `frames` renders of the active view at its size, camera turning. */
double BenchFrames(slimqt::MainWindow& window, int frames)
{
  slimqt::RenderView* view = window.GetActiveView();
  vtkGenericOpenGLRenderWindow* gl = view->GetRenderWindow();
  view->ResetCamera();
  for (int i = 0; i < 3; ++i) // shaders, buffers, the first cut
  {
    view->Render();
  }
  gl->WaitForCompletion();
  QElapsedTimer timer;
  timer.start();
  for (int i = 0; i < frames; ++i)
  {
    view->GetCamera()->Azimuth(360.0 / frames);
    view->Render();
    gl->WaitForCompletion();
  }
  return timer.nsecsElapsed() / 1e6 / frames;
}
} // namespace

int main(int argc, char* argv[])
{
  // A 4.5 core context (llvmpipe included) before the application exists.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SLIM-VTK");
  QApplication::setApplicationName("slim-studio");
  QApplication::setApplicationVersion("0.1.0");

  QCommandLineParser parser;
  parser.setApplicationDescription("SLIM Studio: open, fit and view SLIM implicit surfaces");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("files", "SLIM trees, meshes or point clouds to open", "[FILE...]");
  QCommandLineOption state("state", "Load a state file (JSON) after the files.", "STATE");
  QCommandLineOption screenshot("screenshot", "Write the view to OUT.png and exit.", "OUT");
  QCommandLineOption size(
    "size", "Screenshot or benchmark size (default 800x600).", "WxH", "800x600");
  QCommandLineOption bench(
    "bench", "Render N frames of the view at --size, print the mean, exit.", "N");
  parser.addOptions({ state, screenshot, size, bench });
  parser.process(app);
  int width = 0;
  int height = 0;
  const QStringList wh = parser.value(size).split('x');
  if (wh.size() != 2 || (width = wh[0].toInt()) < 16 || (height = wh[1].toInt()) < 16 ||
    width > 16384 || height > 16384)
  {
    std::cerr << "slim-studio: --size: must be WxH with 16 <= W, H <= 16384, got "
              << parser.value(size).toStdString() << "\n";
    return 1;
  }

  slimqt::MainWindow window;
  window.show();
  int status = 0;
  QTimer::singleShot(0,
    &window,
    [&]()
    {
      bool ok = true;
      for (const QString& file : parser.positionalArguments())
      {
        ok = window.OpenFile(file) != nullptr && ok;
      }
      if (parser.isSet(state))
      {
        ok = window.LoadState(parser.value(state)) && ok;
      }
      if (parser.isSet(bench))
      {
        const int frames = parser.value(bench).toInt();
        if (!ok || frames < 1)
        {
          std::cerr << "slim-studio: --bench: needs N >= 1 and files that open\n";
          status = 1;
          app.quit();
          return;
        }
        window.GetActiveView()->GetWidget()->setFixedSize(width, height);
        QApplication::processEvents();
        const int* got = window.GetActiveView()->GetRenderWindow()->GetSize();
        const double ms = BenchFrames(window, frames);
        const slimqt::FrameStats& stats = window.GetActiveView()->GetLastStats();
        std::printf("slim-studio bench: %dx%d view, %d frames: %.2f ms per frame (%.1f fps), "
                    "%lld nodes drawn\n",
          got[0],
          got[1],
          frames,
          ms,
          1000.0 / ms,
          stats.DrawnNodes);
        app.quit();
        return;
      }
      if (parser.isSet(screenshot))
      {
        ok = ok && window.SaveScreenshot(parser.value(screenshot), width, height);
        if (!ok)
        {
          std::cerr << "slim-studio: "
                    << window.GetMessages()->Last(slimqt::MessagesPanel::Error).toStdString()
                    << "\n";
        }
        status = ok ? 0 : 1;
        app.quit();
        return;
      }
      window.ShowHelpOnFirstRun();
    });
  const int rc = app.exec();
  return status != 0 ? status : rc;
}
