// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimQtInfoPanel.h"

#include "vtkPointData.h"
#include "vtkSLIMTree.h"

#include <QCheckBox>
#include <QFileInfo>
#include <QScrollBar>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace slimqt
{
InfoPanel::InfoPanel(QWidget* parent)
  : QWidget(parent)
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  this->View = new QTextBrowser(this);
  this->View->setObjectName("InformationText");
  this->View->setLineWrapMode(QTextEdit::NoWrap);
  layout->addWidget(this->View, 1);
  this->MeasurePasses = new QCheckBox(tr("Time each pass (waits for the GPU)"), this);
  layout->addWidget(this->MeasurePasses);
  this->PickText_ = tr("View > Pick (P), then click a surface.");
  this->SetItem(nullptr);
}

void InfoPanel::Refresh()
{
  auto section = [](const QString& title, const QString& text)
  {
    return QStringLiteral("<p><b>%1</b><br>%2</p>")
      .arg(title, text.toHtmlEscaped().replace('\n', QStringLiteral("<br>")));
  };
  const int scroll = this->View->verticalScrollBar()->value();
  this->View->setHtml(section(tr("Data"), this->ItemText_) +
    section(tr("Frame"), this->StatsText_) + section(tr("Pick"), this->PickText_));
  this->View->verticalScrollBar()->setValue(scroll);
}

void InfoPanel::SetItem(PipelineItem* item)
{
  if (!item)
  {
    this->ItemText_ = tr("Nothing selected.");
    this->Refresh();
    return;
  }
  QStringList lines;
  lines << tr("%1 (%2)").arg(item->Name, KindName(item->Kind));
  if (!item->FileName.isEmpty())
  {
    lines << tr("file: %1").arg(QFileInfo(item->FileName).fileName());
  }
  vtkPolyData* data = item->Output;
  if (!data)
  {
    lines << tr("not applied yet: press Apply");
    this->ItemText_ = lines.join('\n');
    this->Refresh();
    return;
  }
  if (item->IsTree())
  {
    lines << tr("nodes: %1").arg(vtkSLIMTree::GetNumberOfNodes(data));
    lines << tr("leaves: %1").arg(vtkSLIMTree::GetNumberOfLeaves(data));
    lines << tr("levels: %1").arg(vtkSLIMTree::GetMaximumLevel(data) + 1);
    lines << tr("oriented: %1").arg(vtkSLIMTree::IsOriented(data) ? tr("yes") : tr("no"));
  }
  else
  {
    lines << tr("points: %1").arg(data->GetNumberOfPoints());
    lines << tr("faces: %1").arg(data->GetNumberOfPolys());
  }
  double b[6];
  data->GetBounds(b);
  lines << tr("bounds: [%1, %2] x [%3, %4] x [%5, %6]")
             .arg(b[0], 0, 'g', 4)
             .arg(b[1], 0, 'g', 4)
             .arg(b[2], 0, 'g', 4)
             .arg(b[3], 0, 'g', 4)
             .arg(b[4], 0, 'g', 4)
             .arg(b[5], 0, 'g', 4);
  lines << tr("memory: %1 MiB").arg(data->GetActualMemorySize() / 1024.0, 0, 'f', 2);
  QStringList arrays;
  for (int i = 0; i < data->GetPointData()->GetNumberOfArrays(); ++i)
  {
    if (const char* name = data->GetPointData()->GetArrayName(i))
    {
      arrays << QString::fromUtf8(name);
    }
  }
  lines << tr("arrays: %1").arg(arrays.join(", "));
  this->ItemText_ = lines.join('\n');
  this->Refresh();
}

void InfoPanel::ShowStats(const FrameStats& s)
{
  QStringList lines;
  lines << tr("nodes drawn: %1, culled: %2").arg(s.DrawnNodes).arg(s.CulledNodes);
  const double fps = s.FrameSeconds > 0 ? 1.0 / s.FrameSeconds : 0.0;
  lines << tr("frame: %1 ms (%2 fps)").arg(s.FrameSeconds * 1000.0, 0, 'f', 1).arg(fps, 0, 'f', 1);
  if (s.PixelThreshold > 0)
  {
    lines << tr("pixel threshold used: %1").arg(s.PixelThreshold, 0, 'g', 3);
  }
  if (s.PassMs[0] >= 0)
  {
    lines << tr("passes: hit %1 ms, blend %2 ms, resolve %3 ms")
               .arg(s.PassMs[0], 0, 'f', 2)
               .arg(s.PassMs[1], 0, 'f', 2)
               .arg(s.PassMs[2], 0, 'f', 2);
  }
  this->StatsText_ = lines.join('\n');
  this->Refresh();
}

void InfoPanel::ShowPick(const PickResult& pick)
{
  this->PickText_ = pick.Text;
  this->Refresh();
}

QString InfoPanel::ItemText() const
{
  return this->ItemText_;
}

QString InfoPanel::StatsText() const
{
  return this->StatsText_;
}

QString InfoPanel::PickText() const
{
  return this->PickText_;
}
} // namespace slimqt
