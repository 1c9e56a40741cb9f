// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlimQtPipeline.h
 * @brief The pipeline: sources (opened files) and filters (Fit SLIM, Polygonize), a tree model for
 * the pipeline browser (name, eye toggle as the check state, rename by editing).
 *
 * Visibility is per view, as in ParaView: each view (an ItemVisibility) keeps it for its
 * own representations, and the eye column shows and toggles the active view's.
 *
 * Each item holds its output (a vtkPolyData: a SLIM tree, a mesh or a point cloud), its
 * applied display settings and, for filters, its applied parameters. Views listen to
 * itemChanged/itemAdded/itemRemoved and keep one representation per item.
 */
#ifndef SlimQtPipeline_h
#define SlimQtPipeline_h

#include "SlimQtSettings.h"
#include "slimQtExport.h"

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <QAbstractItemModel>
#include <QString>

#include <memory>
#include <vector>

namespace slimqt
{
enum class ItemKind
{
  Tree,       ///< a SLIM tree (vtkSLIMTree schema), drawn by vtkSLIMMapper
  Mesh,       ///< polygons, drawn by vtkPolyDataMapper
  PointCloud, ///< vertices only, drawn by vtkPolyDataMapper
  FitFilter,  ///< vtkSLIMFitter on its parent's output (a tree once applied)
  Polygonize  ///< vtkSLIMPolygonizer on its parent tree (a mesh once applied)
};

/** One source or filter. */
struct SLIMQT_EXPORT PipelineItem
{
  int Id = 0;
  QString Name;
  ItemKind Kind = ItemKind::Tree;
  QString FileName; ///< sources read from a file
  vtkSmartPointer<vtkPolyData> Output;
  DisplaySettings Display;
  FitSettings Fit;
  PolygonizeSettings Poly;
  PipelineItem* Parent = nullptr;
  std::vector<std::unique_ptr<PipelineItem>> Children;

  /** Whether its output is a SLIM tree (drawn with vtkSLIMMapper). */
  bool IsTree() const;
  bool IsFilter() const
  {
    return this->Kind == ItemKind::FitFilter || this->Kind == ItemKind::Polygonize;
  }
  /** Whether the filter has been applied at least once (sources: always). */
  bool HasOutput() const { return this->Output != nullptr; }
};

QString SLIMQT_EXPORT KindName(ItemKind kind);

/** A view's visibility of the items (RenderView); the pipeline's eye column shows one. */
class SLIMQT_EXPORT ItemVisibility
{
public:
  virtual ~ItemVisibility() = default;
  virtual bool IsItemVisible(PipelineItem* item) const = 0;
  virtual void SetItemVisible(PipelineItem* item, bool visible) = 0;
};

class SLIMQT_EXPORT Pipeline : public QAbstractItemModel
{
  Q_OBJECT
public:
  explicit Pipeline(QObject* parent = nullptr);
  ~Pipeline() override;

  /** A new item under `parent` (nullptr: a source at the top); returns it. */
  PipelineItem* AddItem(const QString& name,
    ItemKind kind,
    vtkPolyData* output,
    PipelineItem* parent = nullptr,
    const QString& fileName = QString());
  /** Removes the item and its children. */
  void RemoveItem(PipelineItem* item);
  void Clear();

  /** Replaces an item's output (a filter applied) and tells the views. */
  void SetOutput(PipelineItem* item, vtkPolyData* output);
  void SetDisplay(PipelineItem* item, const DisplaySettings& display);
  void SetFit(PipelineItem* item, const FitSettings& fit);
  /** Visibility in the active view (the eye column); without one, visible. */
  void SetVisible(PipelineItem* item, bool visible);
  bool IsVisible(PipelineItem* item) const;
  /** The view whose visibility the eye column shows and toggles (nullptr: none). */
  void SetActiveView(ItemVisibility* view);
  ItemVisibility* GetActiveView() const { return this->ActiveView; }
  /** Views register themselves (RenderView's constructor and destructor). */
  void AddView(ItemVisibility* view);
  void RemoveView(ItemVisibility* view);
  /** In every view that shows `shown`, shows or hides `item` (a filter's input). */
  void SetVisibleWhereShown(PipelineItem* item, bool visible, PipelineItem* shown);
  /** A view tells that its visibility of `item` changed (the eye column follows). */
  void NotifyVisibilityChanged(ItemVisibility* view, PipelineItem* item);
  void Rename(PipelineItem* item, const QString& name);

  /** Every item, depth first (parents before children). */
  std::vector<PipelineItem*> Items() const;
  PipelineItem* FindItem(int id) const;
  PipelineItem* ItemFromIndex(const QModelIndex& index) const;
  QModelIndex IndexOf(PipelineItem* item) const;

  // QAbstractItemModel
  QModelIndex index(int row, int column, const QModelIndex& parent = QModelIndex()) const override;
  QModelIndex parent(const QModelIndex& child) const override;
  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  QVariant headerData(int section, Qt::Orientation o, int role) const override;

signals:
  void itemAdded(slimqt::PipelineItem* item);
  /** Emitted before the item is deleted. */
  void itemRemoved(slimqt::PipelineItem* item);
  /** Output, display or name changed. */
  void itemChanged(slimqt::PipelineItem* item);
  /** The item's visibility in `view` changed. */
  void visibilityChanged(slimqt::ItemVisibility* view, slimqt::PipelineItem* item);

private:
  std::vector<std::unique_ptr<PipelineItem>>& Siblings(PipelineItem* parent);
  const std::vector<std::unique_ptr<PipelineItem>>& Siblings(PipelineItem* parent) const;
  int RowOf(PipelineItem* item) const;
  void EmitRemoved(PipelineItem* item);

  std::vector<std::unique_ptr<PipelineItem>> Roots;
  int NextId = 1;
  ItemVisibility* ActiveView = nullptr;
  std::vector<ItemVisibility*> Views;
};
} // namespace slimqt

#endif
