// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlimQtViewLayout.h
 * @brief The render views of the window, split horizontally and vertically (nested
 * QSplitters), the active one (the last clicked), and camera linking: linked views share
 * one vtkCamera and the others re-render when one moves.
 */
#ifndef SlimQtViewLayout_h
#define SlimQtViewLayout_h

#include "SlimQtRenderView.h"
#include "slimQtExport.h"

#include <QJsonObject>
#include <QWidget>

#include <vector>

class QSplitter;

namespace slimqt
{
class SLIMQT_EXPORT ViewLayout : public QWidget
{
  Q_OBJECT
public:
  explicit ViewLayout(Pipeline* pipeline, QWidget* parent = nullptr);
  ~ViewLayout() override;

  RenderView* GetActiveView() const { return this->Active; }
  const std::vector<RenderView*>& GetViews() const { return this->Views; }
  /** Splits the active view: Qt::Horizontal puts the new view at its right. */
  RenderView* Split(Qt::Orientation orientation);
  /** Closes the active view (never the last). */
  void CloseActiveView();
  void SetActiveView(RenderView* view);
  void SetCamerasLinked(bool linked);
  bool GetCamerasLinked() const { return this->Linked; }
  void RenderAll();

  QJsonObject SaveState() const;
  /** Rebuilds the layout and the views' states. */
  void LoadState(const QJsonObject& state);

signals:
  void activeViewChanged(slimqt::RenderView* view);
  void viewAdded(slimqt::RenderView* view);

private:
  RenderView* NewView();
  QJsonObject SaveNode(QWidget* node) const;
  QWidget* LoadNode(const QJsonObject& node, const QJsonArray& views);
  void Reset();

  Pipeline* ThePipeline;
  QWidget* Root = nullptr;
  std::vector<RenderView*> Views;
  RenderView* Active = nullptr;
  bool Linked = false;
};
} // namespace slimqt

#endif
