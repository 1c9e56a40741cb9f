// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlimQtRenderView.h
 * @brief One 3D view: a QVTKOpenGLNativeWidget showing every pipeline item (one
 * Representation each), with the camera tools (reset, the six axis views, parallel or
 * perspective), orientation axes, background, a colour legend, picking, screenshots and
 * the per-frame statistics of its SLIM mappers.
 */
#ifndef SlimQtRenderView_h
#define SlimQtRenderView_h

#include "SlimQtPipeline.h"
#include "slimQtExport.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <QJsonObject>
#include <QPointer>
#include <QWidget>

#include <map>
#include <memory>
#include <vector>

class QVTKOpenGLNativeWidget;
class vtkCamera;
class vtkGenericOpenGLRenderWindow;
class vtkImageData;
class vtkObject;
class vtkOrientationMarkerWidget;
class vtkRenderer;
class vtkScalarBarActor;

namespace slimqt
{
class Representation;

/** What the last frame of a view drew. */
struct SLIMQT_EXPORT FrameStats
{
  long long DrawnNodes = 0;
  long long CulledNodes = 0;
  long long VisitedNodes = 0;
  double FrameSeconds = 0.0;               ///< the renderer's last render time
  double PixelThreshold = 0.0;             ///< largest effective radius threshold (interactive LOD)
  double PassMs[3] = { -1.0, -1.0, -1.0 }; ///< per pass, with pass timing on
};

/** What a pick found. */
struct SLIMQT_EXPORT PickResult
{
  bool Hit = false;
  double Position[3] = { 0, 0, 0 };
  PipelineItem* Item = nullptr;
  long long NodeId = -1; ///< SLIM trees: the node hit first at that pixel
  QString Text;          ///< position, node id and the node's arrays, one per line
};

/** A view; it keeps its own visibility of each item (ParaView's per-view visibility). */
class SLIMQT_EXPORT RenderView
  : public QWidget
  , public ItemVisibility
{
  Q_OBJECT
public:
  explicit RenderView(Pipeline* pipeline, QWidget* parent = nullptr);
  ~RenderView() override;

  QVTKOpenGLNativeWidget* GetWidget() const { return this->Widget; }
  vtkRenderer* GetRenderer() const { return this->Renderer; }
  vtkGenericOpenGLRenderWindow* GetRenderWindow() const { return this->Window; }
  Representation* GetRepresentation(PipelineItem* item) const;

  /** Whether `item` shows in this view (items added later: only in the active view). */
  bool IsItemVisible(PipelineItem* item) const override;
  void SetItemVisible(PipelineItem* item, bool visible) override;
  /** The items shown in this view (with an output), in pipeline order. */
  std::vector<PipelineItem*> GetVisibleItems() const;
  /** A highlighted frame around the view (the active one among several). */
  void SetHighlighted(bool on);

  void ResetCamera();
  /** 0..5: looking down +X, -X, +Y, -Y, +Z, -Z (ParaView's buttons). */
  void SetAxisView(int axis);
  void SetParallelProjection(bool on);
  bool GetParallelProjection() const;
  void SetOrientationAxesVisible(bool on);
  bool GetOrientationAxesVisible() const;
  void SetBackground(const double rgb[3]);
  void GetBackground(double rgb[3]) const;
  /** GL query timers per pass of every SLIM mapper (they wait for the GPU). */
  void SetMeasurePasses(bool on);
  /** Shares `camera` (linked views) or, with nullptr, goes back to an own copy. */
  void SetSharedCamera(vtkCamera* camera);
  vtkCamera* GetCamera() const;

  /** Renders now. */
  void Render();
  /** Renders at the next event loop turn (several requests, one render). */
  void RenderLater();
  /** The view's image as it is now (RGB). */
  vtkSmartPointer<vtkImageData> Grab();
  /** The view rendered at width x height (RGB), then back at its own size. */
  vtkSmartPointer<vtkImageData> Screenshot(int width, int height);
  PickResult Pick(int x, int y);
  const FrameStats& GetLastStats() const { return this->Stats; }

  QJsonObject SaveState() const;
  void LoadState(const QJsonObject& state);

  /** Which item's colour legend shows (the selected one). */
  void SetLegendItem(PipelineItem* item);

signals:
  void frameRendered(const slimqt::FrameStats& stats);
  /** The camera moved by interaction or by one of the camera tools. */
  void cameraChanged();
  /** A left click without drag with picking on, at view pixel coordinates. */
  void picked(const slimqt::PickResult& result);
  void activated(slimqt::RenderView* view);

public slots:
  void SetPickingEnabled(bool on) { this->PickingEnabled = on; }

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void AddItem(PipelineItem* item, bool visible);
  void RemoveItem(PipelineItem* item);
  void UpdateItem(PipelineItem* item);
  void UpdateLegend();
  void CollectStats();
  void InitializeOrientationAxes();

  QPointer<Pipeline> ThePipeline; ///< may go before the view (the window's children)
  QVTKOpenGLNativeWidget* Widget;
  vtkNew<vtkGenericOpenGLRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkScalarBarActor> Legend;
  vtkSmartPointer<vtkOrientationMarkerWidget> Axes;
  bool AxesVisible = true;
  std::map<PipelineItem*, std::unique_ptr<Representation>> Representations;
  PipelineItem* LegendItem = nullptr;
  FrameStats Stats;
  bool MeasurePasses = false;
  bool RenderPending = false;
  bool PickingEnabled = false;
  QPoint PressPosition;
  bool Pressed = false;
};
} // namespace slimqt

#endif
