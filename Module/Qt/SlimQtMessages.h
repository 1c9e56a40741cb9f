// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlimQtMessages.h
 * @brief The messages panel and the vtkOutputWindow that feeds it: every VTK warning and
 * error (from any thread: a fit's errors come from its worker) and the application's own
 * messages, with their level, in the GUI thread.
 */
#ifndef SlimQtMessages_h
#define SlimQtMessages_h

#include "slimQtExport.h"

#include "vtkOutputWindow.h"

#include <QPointer>
#include <QWidget>

class QPlainTextEdit;
class QLabel;

namespace slimqt
{
class SLIMQT_EXPORT MessagesPanel : public QWidget
{
  Q_OBJECT
public:
  enum Level
  {
    Info = 0,
    Warning = 1,
    Error = 2
  };
  explicit MessagesPanel(QWidget* parent = nullptr);

  /** Thread safe: from another thread the message is queued to the GUI thread. */
  void Post(int level, const QString& text);
  int Count(int level) const { return this->Counts[level]; }
  QString Text() const;
  /** The last message of `level` or above. */
  QString Last(int level) const;
  void Clear();

signals:
  void messageAdded(int level, const QString& text);

private:
  void Add(int level, const QString& text);
  QPlainTextEdit* Log = nullptr;
  QLabel* Summary = nullptr;
  int Counts[3] = { 0, 0, 0 };
  QString LastText[3];
};

/**
 * Forwards VTK's output (vtkOutputWindow::SetInstance) to a MessagesPanel, and still to
 * stderr so that logs keep it.
 */
class SLIMQT_EXPORT OutputWindow : public vtkOutputWindow
{
public:
  static OutputWindow* New();
  vtkTypeMacro(OutputWindow, vtkOutputWindow);
  void SetPanel(MessagesPanel* panel) { this->Panel = panel; }
  void DisplayText(const char* text) override;
  void DisplayErrorText(const char* text) override;
  void DisplayWarningText(const char* text) override;
  void DisplayGenericWarningText(const char* text) override;
  /** Installs a new instance feeding `panel` as VTK's output window. */
  static void Install(MessagesPanel* panel);

protected:
  OutputWindow() = default;

private:
  QPointer<MessagesPanel> Panel;
};
} // namespace slimqt

#endif
