// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlimQtInfoPanel.h
 * @brief The information panel: counts of the selected item (points, nodes, leaves,
 * levels, bounds, memory), the active view's live frame statistics (nodes drawn and
 * culled, frame rate, milliseconds per pass) and the last pick.
 */
#ifndef SlimQtInfoPanel_h
#define SlimQtInfoPanel_h

#include "SlimQtRenderView.h"
#include "slimQtExport.h"

#include <QWidget>

class QTextBrowser;
class QCheckBox;

namespace slimqt
{
class SLIMQT_EXPORT InfoPanel : public QWidget
{
  Q_OBJECT
public:
  explicit InfoPanel(QWidget* parent = nullptr);

  void SetItem(PipelineItem* item);
  void ShowStats(const FrameStats& stats);
  void ShowPick(const PickResult& pick);
  QString ItemText() const;
  QString StatsText() const;
  QString PickText() const;
  QCheckBox* MeasurePasses = nullptr;

private:
  void Refresh();
  QTextBrowser* View = nullptr;
  QString ItemText_;
  QString StatsText_;
  QString PickText_;
};
} // namespace slimqt

#endif
