// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimQtPipeline.h"

#include "vtkPointData.h"
#include "vtkSLIMTree.h"

#include <QFont>
#include <QIcon>
#include <QStyle>

#include <algorithm>

namespace slimqt
{
bool PipelineItem::IsTree() const
{
  return this->Output && this->Output->GetPointData()->GetArray(vtkSLIMTree::RadiusArrayName()) &&
    this->Output->GetPointData()->GetArray(vtkSLIMTree::CoefficientsArrayName());
}

QString KindName(ItemKind kind)
{
  switch (kind)
  {
    case ItemKind::Tree:
      return QStringLiteral("SLIM tree");
    case ItemKind::Mesh:
      return QStringLiteral("mesh");
    case ItemKind::PointCloud:
      return QStringLiteral("point cloud");
    case ItemKind::FitFilter:
      return QStringLiteral("Fit SLIM");
    case ItemKind::Polygonize:
      return QStringLiteral("Polygonize");
  }
  return QString();
}

Pipeline::Pipeline(QObject* parent)
  : QAbstractItemModel(parent)
{
}

Pipeline::~Pipeline() = default;

std::vector<std::unique_ptr<PipelineItem>>& Pipeline::Siblings(PipelineItem* parent)
{
  return parent ? parent->Children : this->Roots;
}

const std::vector<std::unique_ptr<PipelineItem>>& Pipeline::Siblings(PipelineItem* parent) const
{
  return parent ? parent->Children : this->Roots;
}

int Pipeline::RowOf(PipelineItem* item) const
{
  const auto& siblings = this->Siblings(item->Parent);
  for (size_t i = 0; i < siblings.size(); ++i)
  {
    if (siblings[i].get() == item)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

PipelineItem* Pipeline::AddItem(const QString& name,
  ItemKind kind,
  vtkPolyData* output,
  PipelineItem* parent,
  const QString& fileName)
{
  auto item = std::make_unique<PipelineItem>();
  item->Id = this->NextId++;
  item->Name = name;
  item->Kind = kind;
  item->FileName = fileName;
  item->Output = output;
  item->Parent = parent;
  if (kind == ItemKind::FitFilter)
  {
    item->Fit = FitSettings::Defaults();
  }
  PipelineItem* raw = item.get();
  auto& siblings = this->Siblings(parent);
  const int row = static_cast<int>(siblings.size());
  this->beginInsertRows(parent ? this->IndexOf(parent) : QModelIndex(), row, row);
  siblings.push_back(std::move(item));
  this->endInsertRows();
  // The views show it in the active view only; a filter's input is hidden once the filter
  // shows something (ParaView's habit, FilterController).
  emit this->itemAdded(raw);
  return raw;
}

void Pipeline::EmitRemoved(PipelineItem* item)
{
  for (auto& child : item->Children)
  {
    this->EmitRemoved(child.get());
  }
  emit this->itemRemoved(item);
}

void Pipeline::RemoveItem(PipelineItem* item)
{
  if (!item)
  {
    return;
  }
  this->EmitRemoved(item);
  const int row = this->RowOf(item);
  auto& siblings = this->Siblings(item->Parent);
  this->beginRemoveRows(item->Parent ? this->IndexOf(item->Parent) : QModelIndex(), row, row);
  siblings.erase(siblings.begin() + row);
  this->endRemoveRows();
}

void Pipeline::Clear()
{
  while (!this->Roots.empty())
  {
    this->RemoveItem(this->Roots.back().get());
  }
}

void Pipeline::SetOutput(PipelineItem* item, vtkPolyData* output)
{
  item->Output = output;
  const QModelIndex index = this->IndexOf(item);
  emit this->dataChanged(index, index);
  emit this->itemChanged(item);
}

void Pipeline::SetDisplay(PipelineItem* item, const DisplaySettings& display)
{
  item->Display = display;
  emit this->itemChanged(item);
}

void Pipeline::SetFit(PipelineItem* item, const FitSettings& fit)
{
  item->Fit = fit;
}

void Pipeline::SetVisible(PipelineItem* item, bool visible)
{
  if (this->ActiveView)
  {
    this->ActiveView->SetItemVisible(item, visible);
  }
}

bool Pipeline::IsVisible(PipelineItem* item) const
{
  return !this->ActiveView || this->ActiveView->IsItemVisible(item);
}

void Pipeline::SetActiveView(ItemVisibility* view)
{
  if (this->ActiveView == view)
  {
    return;
  }
  this->ActiveView = view;
  for (PipelineItem* item : this->Items())
  {
    const QModelIndex index = this->IndexOf(item);
    emit this->dataChanged(index, index, { Qt::CheckStateRole });
  }
}

void Pipeline::AddView(ItemVisibility* view)
{
  this->Views.push_back(view);
}

void Pipeline::RemoveView(ItemVisibility* view)
{
  this->Views.erase(std::remove(this->Views.begin(), this->Views.end(), view), this->Views.end());
  if (this->ActiveView == view)
  {
    this->SetActiveView(nullptr);
  }
}

void Pipeline::SetVisibleWhereShown(PipelineItem* item, bool visible, PipelineItem* shown)
{
  for (ItemVisibility* view : this->Views)
  {
    if (view->IsItemVisible(shown))
    {
      view->SetItemVisible(item, visible);
    }
  }
}

void Pipeline::NotifyVisibilityChanged(ItemVisibility* view, PipelineItem* item)
{
  if (view == this->ActiveView)
  {
    const QModelIndex index = this->IndexOf(item);
    emit this->dataChanged(index, index, { Qt::CheckStateRole });
  }
  emit this->visibilityChanged(view, item);
}

void Pipeline::Rename(PipelineItem* item, const QString& name)
{
  if (name.trimmed().isEmpty() || name == item->Name)
  {
    return;
  }
  item->Name = name.trimmed();
  const QModelIndex index = this->IndexOf(item);
  emit this->dataChanged(index, index, { Qt::DisplayRole });
  emit this->itemChanged(item);
}

std::vector<PipelineItem*> Pipeline::Items() const
{
  std::vector<PipelineItem*> all;
  std::vector<PipelineItem*> stack;
  for (auto it = this->Roots.rbegin(); it != this->Roots.rend(); ++it)
  {
    stack.push_back(it->get());
  }
  while (!stack.empty())
  {
    PipelineItem* item = stack.back();
    stack.pop_back();
    all.push_back(item);
    for (auto it = item->Children.rbegin(); it != item->Children.rend(); ++it)
    {
      stack.push_back(it->get());
    }
  }
  return all;
}

PipelineItem* Pipeline::FindItem(int id) const
{
  for (PipelineItem* item : this->Items())
  {
    if (item->Id == id)
    {
      return item;
    }
  }
  return nullptr;
}

PipelineItem* Pipeline::ItemFromIndex(const QModelIndex& index) const
{
  return index.isValid() ? static_cast<PipelineItem*>(index.internalPointer()) : nullptr;
}

QModelIndex Pipeline::IndexOf(PipelineItem* item) const
{
  if (!item)
  {
    return QModelIndex();
  }
  return this->createIndex(this->RowOf(item), 0, item);
}

QModelIndex Pipeline::index(int row, int column, const QModelIndex& parent) const
{
  const auto& siblings = this->Siblings(this->ItemFromIndex(parent));
  if (row < 0 || row >= static_cast<int>(siblings.size()) || column != 0)
  {
    return QModelIndex();
  }
  return this->createIndex(row, column, siblings[row].get());
}

QModelIndex Pipeline::parent(const QModelIndex& child) const
{
  PipelineItem* item = this->ItemFromIndex(child);
  return item ? this->IndexOf(item->Parent) : QModelIndex();
}

int Pipeline::rowCount(const QModelIndex& parent) const
{
  if (parent.column() > 0)
  {
    return 0;
  }
  return static_cast<int>(this->Siblings(this->ItemFromIndex(parent)).size());
}

int Pipeline::columnCount(const QModelIndex&) const
{
  return 1;
}

QVariant Pipeline::data(const QModelIndex& index, int role) const
{
  PipelineItem* item = this->ItemFromIndex(index);
  if (!item)
  {
    return QVariant();
  }
  switch (role)
  {
    case Qt::DisplayRole:
    case Qt::EditRole:
      return item->Name;
    case Qt::CheckStateRole:
      return this->IsVisible(item) ? Qt::Checked : Qt::Unchecked;
    case Qt::ToolTipRole:
      return KindName(item->Kind) + (item->FileName.isEmpty() ? QString() : ": " + item->FileName) +
        (item->HasOutput() ? QString() : QStringLiteral(" (not applied)"));
    case Qt::FontRole:
      if (!item->HasOutput())
      {
        QFont font;
        font.setItalic(true);
        return font;
      }
      return QVariant();
    default:
      return QVariant();
  }
}

bool Pipeline::setData(const QModelIndex& index, const QVariant& value, int role)
{
  PipelineItem* item = this->ItemFromIndex(index);
  if (!item)
  {
    return false;
  }
  if (role == Qt::CheckStateRole)
  {
    this->SetVisible(item, value.toInt() == Qt::Checked);
    return true;
  }
  if (role == Qt::EditRole)
  {
    this->Rename(item, value.toString());
    return true;
  }
  return false;
}

Qt::ItemFlags Pipeline::flags(const QModelIndex& index) const
{
  if (!index.isValid())
  {
    return Qt::NoItemFlags;
  }
  return Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable | Qt::ItemIsEditable;
}

QVariant Pipeline::headerData(int section, Qt::Orientation o, int role) const
{
  if (section == 0 && o == Qt::Horizontal && role == Qt::DisplayRole)
  {
    return QStringLiteral("Pipeline");
  }
  return QVariant();
}
} // namespace slimqt
