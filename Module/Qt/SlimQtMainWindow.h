// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlimQtMainWindow.h
 * @brief SLIM Studio's main window: the pipeline browser, properties, information and
 * messages docks around the render views, with the menus, toolbar and shortcuts. Every way
 * of opening a file (File > Open, recent files, drag and drop, the command line, state
 * files) goes through OpenFile().
 */
#ifndef SlimQtMainWindow_h
#define SlimQtMainWindow_h

#include "SlimQtPipeline.h"
#include "slimQtExport.h"

#include <QMainWindow>
#include <QStringList>

class QAction;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QTreeView;

namespace slimqt
{
class FilterController;
class InfoPanel;
class MessagesPanel;
class PropertiesPanel;
class RenderView;
class ViewLayout;

class SLIMQT_EXPORT MainWindow : public QMainWindow
{
  Q_OBJECT
public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /** Opens a file as a new source; nullptr (and a message) if it cannot be read. */
  PipelineItem* OpenFile(const QString& path);
  /** Adds a Fit SLIM filter (not applied) under `input`, selects it; nullptr if `input`
   * is not a mesh or point cloud. */
  PipelineItem* AddFitFilter(PipelineItem* input);
  /** Adds a Polygonize filter (vtkSLIMPolygonizer, not applied) under a SLIM tree. */
  PipelineItem* AddPolygonizeFilter(PipelineItem* input);
  void Select(PipelineItem* item);
  PipelineItem* GetSelectedItem() const;
  void DeleteItem(PipelineItem* item);
  /** Cancels the running filter (the pipeline stays as it was before its Apply). */
  void CancelFilter();
  bool IsFilterRunning() const;
  /** Blocks until the running filter is done and its result is in the pipeline. */
  void WaitForFilter();

  bool SaveScreenshot(const QString& path, int width, int height);
  bool SaveState(const QString& path);
  bool LoadState(const QString& path);
  /** Runs a filter's Apply synchronously (state loading). */
  bool ApplyNow(PipelineItem* item);

  Pipeline* GetPipeline() const { return this->ThePipeline; }
  PropertiesPanel* GetProperties() const { return this->Properties; }
  InfoPanel* GetInfo() const { return this->Info; }
  MessagesPanel* GetMessages() const { return this->Messages; }
  ViewLayout* GetViews() const { return this->Views; }
  RenderView* GetActiveView() const;
  QTreeView* GetBrowser() const { return this->Browser; }
  QStringList GetRecentFiles() const;
  /** The About box's text (VTK, Qt and the OpenGL renderer). */
  QString AboutText() const;
  /** Shows the getting-started help unless it was shown before (QSettings). */
  void ShowHelpOnFirstRun();

signals:
  void filterProgress(double fraction);
  void filterFinished(bool ok);

protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

private:
  void CreateDocks();
  void CreateActions();
  void OnApply(PipelineItem* item,
    const DisplaySettings& display,
    const FitSettings& fit,
    const PolygonizeSettings& poly);
  void OnFilterStarted(PipelineItem* item, const QString& what);
  void OnFilterProgress(double fraction);
  void OnFilterFinished(PipelineItem* item, bool ok, const QString& summary);
  void OnSelectionChanged();
  void AddRecentFile(const QString& path);
  void UpdateRecentMenu();
  void OpenDialog();
  void ScreenshotDialog();
  void BackgroundDialog();
  void ShowHelp();
  void ShowAbout();
  void ConnectView(RenderView* view);

  Pipeline* ThePipeline;
  ViewLayout* Views;
  QTreeView* Browser = nullptr;
  PropertiesPanel* Properties = nullptr;
  InfoPanel* Info = nullptr;
  MessagesPanel* Messages = nullptr;
  FilterController* Filters = nullptr;
  QProgressBar* Progress = nullptr;
  QPushButton* CancelButton = nullptr;
  QMenu* RecentMenu = nullptr;
  QAction* PickAction = nullptr;
  QAction* ParallelAction = nullptr;
  QAction* AxesAction = nullptr;
  QAction* LinkAction = nullptr;
};
} // namespace slimqt

#endif
