// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// slim-studio: the SLIM Studio desktop application (see docs/studio.md).
//   slim-studio [FILE...] [--state STATE.json] [--screenshot OUT.png [--size WxH]]
// Files are opened as with File > Open; --screenshot renders the view once the files are
// open, writes the image and exits (0 when written).
#include "SlimQtMainWindow.h"
#include "SlimQtMessages.h"

#include "QVTKOpenGLNativeWidget.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>

#include <iostream>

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
  QCommandLineOption size("size", "Screenshot size (default 800x600).", "WxH", "800x600");
  parser.addOptions({ state, screenshot, size });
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
