// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimQtViewLayout.h"

#include "vtkCamera.h"

#include <QJsonArray>
#include <QSplitter>
#include <QVBoxLayout>

#include <algorithm>

namespace slimqt
{
ViewLayout::ViewLayout(Pipeline* pipeline, QWidget* parent)
  : QWidget(parent)
  , ThePipeline(pipeline)
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  this->Root = this->NewView();
  layout->addWidget(this->Root);
  this->SetActiveView(this->Views.front());
}

RenderView* ViewLayout::NewView()
{
  auto* view = new RenderView(this->ThePipeline, this);
  this->Views.push_back(view);
  connect(view, &RenderView::activated, this, &ViewLayout::SetActiveView);
  connect(view,
    &RenderView::cameraChanged,
    this,
    [this, view]()
    {
      if (!this->Linked)
      {
        return;
      }
      for (RenderView* other : this->Views)
      {
        if (other != view)
        {
          other->RenderLater();
        }
      }
    });
  connect(view,
    &QObject::destroyed,
    this,
    [this, view]()
    {
      this->Views.erase(
        std::remove(this->Views.begin(), this->Views.end(), view), this->Views.end());
    });
  emit this->viewAdded(view);
  return view;
}

ViewLayout::~ViewLayout()
{
  // The views are child widgets, which ~QWidget would delete after this object's members
  // are gone, and their destroyed() connections edit Views: delete them here, while Views
  // is alive (the sanitizer run found the use after free).
  for (RenderView* view : this->Views)
  {
    disconnect(view, nullptr, this, nullptr);
  }
  this->Views.clear();
  this->Active = nullptr;
  delete this->Root;
  this->Root = nullptr;
}

void ViewLayout::SetActiveView(RenderView* view)
{
  if (this->Active == view)
  {
    return;
  }
  this->Active = view;
  for (RenderView* v : this->Views)
  {
    v->SetHighlighted(v == view && this->Views.size() > 1);
  }
  // The eye column shows and toggles this view's visibility.
  this->ThePipeline->SetActiveView(view);
  emit this->activeViewChanged(view);
}

RenderView* ViewLayout::Split(Qt::Orientation orientation)
{
  RenderView* old = this->Active;
  QWidget* parent = old->parentWidget();
  auto* splitter = new QSplitter(orientation);
  auto* parentSplitter = qobject_cast<QSplitter*>(parent);
  const int at = parentSplitter ? parentSplitter->indexOf(old) : -1;
  const QList<int> sizes = parentSplitter ? parentSplitter->sizes() : QList<int>();
  RenderView* view = this->NewView();
  // The new view starts with the old one's camera, look and visibility.
  view->LoadState(old->SaveState());
  for (PipelineItem* item : this->ThePipeline->Items())
  {
    view->SetItemVisible(item, old->IsItemVisible(item));
  }
  splitter->addWidget(old);
  splitter->addWidget(view);
  if (parentSplitter)
  {
    parentSplitter->insertWidget(at, splitter);
    parentSplitter->setSizes(sizes);
  }
  else
  {
    this->layout()->addWidget(splitter);
    this->Root = splitter;
  }
  splitter->setSizes({ 1000, 1000 });
  if (this->Linked)
  {
    view->SetSharedCamera(old->GetCamera());
  }
  old->show();
  view->show();
  this->SetActiveView(view);
  return view;
}

void ViewLayout::CloseActiveView()
{
  if (this->Views.size() < 2)
  {
    return;
  }
  RenderView* view = this->Active;
  auto* splitter = qobject_cast<QSplitter*>(view->parentWidget());
  this->Views.erase(std::remove(this->Views.begin(), this->Views.end(), view), this->Views.end());
  this->Active = nullptr;
  view->hide();
  view->deleteLater();
  if (splitter && splitter->count() == 2)
  {
    // The remaining sibling takes the splitter's place.
    QWidget* sibling = splitter->widget(splitter->indexOf(view) == 0 ? 1 : 0);
    auto* outer = qobject_cast<QSplitter*>(splitter->parentWidget());
    if (outer)
    {
      const QList<int> sizes = outer->sizes();
      outer->insertWidget(outer->indexOf(splitter), sibling);
      outer->setSizes(sizes);
    }
    else
    {
      this->layout()->addWidget(sibling);
      this->Root = sibling;
    }
    splitter->hide();
    splitter->deleteLater();
  }
  this->SetActiveView(this->Views.front());
}

void ViewLayout::SetCamerasLinked(bool linked)
{
  this->Linked = linked;
  vtkCamera* shared = this->Active->GetCamera();
  for (RenderView* view : this->Views)
  {
    if (linked && view != this->Active)
    {
      view->SetSharedCamera(shared);
    }
    else if (!linked)
    {
      view->SetSharedCamera(nullptr);
    }
  }
  this->RenderAll();
}

void ViewLayout::RenderAll()
{
  for (RenderView* view : this->Views)
  {
    view->RenderLater();
  }
}

QJsonObject ViewLayout::SaveNode(QWidget* node) const
{
  QJsonObject o;
  if (auto* splitter = qobject_cast<QSplitter*>(node))
  {
    o["split"] = splitter->orientation() == Qt::Horizontal ? "horizontal" : "vertical";
    QJsonArray children;
    for (int i = 0; i < splitter->count(); ++i)
    {
      children.append(this->SaveNode(splitter->widget(i)));
    }
    o["children"] = children;
    QJsonArray sizes;
    for (int s : splitter->sizes())
    {
      sizes.append(s);
    }
    o["sizes"] = sizes;
  }
  else
  {
    auto it = std::find(this->Views.begin(), this->Views.end(), node);
    o["view"] = static_cast<int>(it - this->Views.begin());
  }
  return o;
}

QJsonObject ViewLayout::SaveState() const
{
  QJsonObject o;
  o["layout"] = this->SaveNode(this->Root);
  QJsonArray views;
  for (RenderView* view : this->Views)
  {
    views.append(view->SaveState());
  }
  o["views"] = views;
  o["linkedCameras"] = this->Linked;
  o["active"] = static_cast<int>(
    std::find(this->Views.begin(), this->Views.end(), this->Active) - this->Views.begin());
  return o;
}

void ViewLayout::Reset()
{
  this->Linked = false;
  this->Active = nullptr;
  this->ThePipeline->SetActiveView(nullptr);
  std::vector<RenderView*> old = this->Views;
  this->Views.clear();
  QWidget* root = this->Root;
  this->Root = nullptr;
  if (root)
  {
    root->hide();
    root->setParent(nullptr);
    root->deleteLater();
  }
  for (RenderView* view : old)
  {
    disconnect(view, nullptr, this, nullptr);
  }
}

QWidget* ViewLayout::LoadNode(const QJsonObject& node, const QJsonArray& views)
{
  if (node.contains("split"))
  {
    auto* splitter =
      new QSplitter(node["split"].toString() == "horizontal" ? Qt::Horizontal : Qt::Vertical);
    for (const QJsonValue& child : node["children"].toArray())
    {
      splitter->addWidget(this->LoadNode(child.toObject(), views));
    }
    QList<int> sizes;
    for (const QJsonValue& s : node["sizes"].toArray())
    {
      sizes << s.toInt();
    }
    if (sizes.size() == splitter->count())
    {
      splitter->setSizes(sizes);
    }
    return splitter;
  }
  RenderView* view = this->NewView();
  const int index = node["view"].toInt();
  view->LoadState(views[index].toObject());
  view->setProperty("slimSavedIndex", index);
  return view;
}

void ViewLayout::LoadState(const QJsonObject& state)
{
  this->Reset();
  const QJsonArray views = state["views"].toArray();
  QJsonObject layout = state["layout"].toObject();
  if (views.isEmpty())
  {
    layout = QJsonObject{ { "view", 0 } };
  }
  this->Root = this->LoadNode(layout, views.isEmpty() ? QJsonArray{ QJsonObject() } : views);
  this->layout()->addWidget(this->Root);
  this->Root->show();
  // Back to the saved order (the layout named the views by their index in it).
  std::stable_sort(this->Views.begin(),
    this->Views.end(),
    [](RenderView* a, RenderView* b)
    { return a->property("slimSavedIndex").toInt() < b->property("slimSavedIndex").toInt(); });
  const int active = state["active"].toInt(0);
  this->SetActiveView(this->Views[std::min<size_t>(active, this->Views.size() - 1)]);
  if (state["linkedCameras"].toBool(false))
  {
    this->SetCamerasLinked(true);
  }
  this->RenderAll();
}
} // namespace slimqt
