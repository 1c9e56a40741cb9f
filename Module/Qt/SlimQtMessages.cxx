// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimQtMessages.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <QDateTime>
#include <QLabel>
#include <QMetaObject>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QThread>
#include <QVBoxLayout>

#include <iostream>

namespace slimqt
{
MessagesPanel::MessagesPanel(QWidget* parent)
  : QWidget(parent)
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* top = new QHBoxLayout();
  this->Summary = new QLabel(this);
  auto* clear = new QPushButton(tr("Clear"), this);
  top->addWidget(this->Summary, 1);
  top->addWidget(clear);
  layout->addLayout(top);
  this->Log = new QPlainTextEdit(this);
  this->Log->setReadOnly(true);
  this->Log->setMaximumBlockCount(5000);
  this->Log->setObjectName("MessagesLog");
  layout->addWidget(this->Log);
  connect(clear, &QPushButton::clicked, this, &MessagesPanel::Clear);
  this->Clear();
}

void MessagesPanel::Post(int level, const QString& text)
{
  if (QThread::currentThread() == this->thread())
  {
    this->Add(level, text);
    return;
  }
  QPointer<MessagesPanel> self(this);
  QMetaObject::invokeMethod(
    this,
    [self, level, text]()
    {
      if (self)
      {
        self->Add(level, text);
      }
    },
    Qt::QueuedConnection);
}

void MessagesPanel::Add(int level, const QString& text)
{
  level = std::max(0, std::min(2, level));
  static const char* names[] = { "info", "warning", "error" };
  static const char* colours[] = { "#444444", "#a06000", "#c00000" };
  const QString line = text.trimmed();
  this->Log->appendHtml(QStringLiteral("<span style=\"color:%1\">%2 <b>%3</b>: %4</span>")
                          .arg(colours[level],
                            QTime::currentTime().toString("HH:mm:ss"),
                            names[level],
                            line.toHtmlEscaped().replace('\n', "<br>")));
  ++this->Counts[level];
  this->LastText[level] = line;
  this->Summary->setText(
    tr("%1 errors, %2 warnings").arg(this->Counts[Error]).arg(this->Counts[Warning]));
  emit this->messageAdded(level, line);
}

QString MessagesPanel::Text() const
{
  return this->Log->toPlainText();
}

QString MessagesPanel::Last(int level) const
{
  for (int l = 2; l >= level; --l)
  {
    if (!this->LastText[l].isEmpty())
    {
      return this->LastText[l];
    }
  }
  return QString();
}

void MessagesPanel::Clear()
{
  this->Log->clear();
  for (int i = 0; i < 3; ++i)
  {
    this->Counts[i] = 0;
    this->LastText[i].clear();
  }
  this->Summary->setText(tr("no messages"));
}

vtkStandardNewMacro(OutputWindow);

void OutputWindow::Install(MessagesPanel* panel)
{
  vtkNew<OutputWindow> window;
  window->SetPanel(panel);
  vtkOutputWindow::SetInstance(window);
}

void OutputWindow::DisplayText(const char* text)
{
  std::cerr << text;
  if (this->Panel)
  {
    this->Panel->Post(MessagesPanel::Info, QString::fromUtf8(text));
  }
}

void OutputWindow::DisplayErrorText(const char* text)
{
  std::cerr << text;
  if (this->Panel)
  {
    this->Panel->Post(MessagesPanel::Error, QString::fromUtf8(text));
  }
}

void OutputWindow::DisplayWarningText(const char* text)
{
  std::cerr << text;
  if (this->Panel)
  {
    this->Panel->Post(MessagesPanel::Warning, QString::fromUtf8(text));
  }
}

void OutputWindow::DisplayGenericWarningText(const char* text)
{
  this->DisplayWarningText(text);
}
} // namespace slimqt
