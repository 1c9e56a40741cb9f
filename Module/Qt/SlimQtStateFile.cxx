// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimQtStateFile.h"

#include "SlimQtMainWindow.h"
#include "SlimQtViewLayout.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <map>
#include <utility>
#include <vector>

namespace slimqt
{
namespace
{
QString KindKey(ItemKind kind)
{
  switch (kind)
  {
    case ItemKind::FitFilter:
      return QStringLiteral("FitSLIM");
    case ItemKind::Polygonize:
      return QStringLiteral("Polygonize");
    default:
      return QStringLiteral("File");
  }
}
} // namespace

bool StateFile::Save(MainWindow* window, const QString& path, QString* error)
{
  QJsonArray items;
  for (PipelineItem* item : window->GetPipeline()->Items())
  {
    QJsonObject o;
    o["id"] = item->Id;
    o["parent"] = item->Parent ? item->Parent->Id : 0;
    o["type"] = KindKey(item->Kind);
    o["name"] = item->Name;
    // Visibility per view (in the order of the views' states); "visible", the active
    // view's, is what older files had, one for every view.
    o["visible"] = window->GetPipeline()->IsVisible(item);
    QJsonArray visibleIn;
    for (RenderView* view : window->GetViews()->GetViews())
    {
      visibleIn.append(view->IsItemVisible(item));
    }
    o["visibleInViews"] = visibleIn;
    o["applied"] = item->HasOutput();
    if (!item->FileName.isEmpty())
    {
      o["fileName"] = item->FileName;
    }
    if (item->Kind == ItemKind::FitFilter)
    {
      o["fit"] = item->Fit.ToJson();
    }
    if (item->Kind == ItemKind::Polygonize)
    {
      o["polygonize"] = item->Poly.ToJson();
    }
    o["display"] = item->Display.ToJson();
    items.append(o);
  }
  QJsonObject root;
  root["application"] = "slim-studio";
  root["version"] = Version;
  root["pipeline"] = items;
  root["views"] = window->GetViews()->SaveState();
  PipelineItem* selected = window->GetSelectedItem();
  root["selected"] = selected ? selected->Id : 0;

  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
  {
    *error = file.errorString();
    return false;
  }
  file.write(QJsonDocument(root).toJson(QJsonDocument::Indented));
  if (!file.commit())
  {
    *error = file.errorString();
    return false;
  }
  return true;
}

bool StateFile::Load(MainWindow* window, const QString& path, QString* error)
{
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
  {
    *error = file.errorString();
    return false;
  }
  QJsonParseError parse;
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parse);
  if (doc.isNull() || !doc.isObject())
  {
    *error = QStringLiteral("not JSON: %1 at offset %2").arg(parse.errorString()).arg(parse.offset);
    return false;
  }
  const QJsonObject root = doc.object();
  if (root["application"].toString() != "slim-studio" || root["version"].toInt() != Version)
  {
    *error = QStringLiteral("not a slim-studio state file of version %1").arg(Version);
    return false;
  }
  Pipeline* pipeline = window->GetPipeline();
  pipeline->Clear();
  std::map<int, PipelineItem*> byId; // saved id -> new item (parents come first)
  std::vector<std::pair<PipelineItem*, QJsonObject>> loaded;
  int selected = 0;
  for (const QJsonValue& value : root["pipeline"].toArray())
  {
    const QJsonObject o = value.toObject();
    const QString type = o["type"].toString();
    PipelineItem* item = nullptr;
    if (type == "File")
    {
      item = window->OpenFile(o["fileName"].toString());
      if (!item)
      {
        *error = QStringLiteral("cannot read %1").arg(o["fileName"].toString());
        pipeline->Clear();
        return false;
      }
    }
    else if (type == "FitSLIM" || type == "Polygonize")
    {
      auto parent = byId.find(o["parent"].toInt());
      const bool fit = type == "FitSLIM";
      item = parent == byId.end() ? nullptr
                                  : (fit ? window->AddFitFilter(parent->second)
                                         : window->AddPolygonizeFilter(parent->second));
      if (!item)
      {
        *error = QStringLiteral("%1 without a suitable input").arg(type);
        pipeline->Clear();
        return false;
      }
      item->Fit = FitSettings::FromJson(o["fit"].toObject());
      item->Poly = PolygonizeSettings::FromJson(o["polygonize"].toObject());
      if (o["applied"].toBool() && !window->ApplyNow(item))
      {
        *error = QStringLiteral("%1 of %2 failed").arg(type, item->Parent->Name);
        pipeline->Clear();
        return false;
      }
    }
    else
    {
      *error = QStringLiteral("unknown pipeline item type '%1'").arg(type);
      pipeline->Clear();
      return false;
    }
    pipeline->Rename(item, o["name"].toString(item->Name));
    pipeline->SetDisplay(item, DisplaySettings::FromJson(o["display"].toObject()));
    loaded.emplace_back(item, o);
    byId[o["id"].toInt()] = item;
    if (o["id"].toInt() == root["selected"].toInt())
    {
      selected = item->Id;
    }
  }
  window->GetViews()->LoadState(root["views"].toObject());
  const std::vector<RenderView*>& views = window->GetViews()->GetViews();
  for (const auto& entry : loaded)
  {
    const QJsonArray visibleIn = entry.second["visibleInViews"].toArray();
    const bool visible = entry.second["visible"].toBool(true);
    for (size_t v = 0; v < views.size(); ++v)
    {
      views[v]->SetItemVisible(entry.first,
        visibleIn.size() == static_cast<int>(views.size()) ? visibleIn[static_cast<int>(v)].toBool()
                                                           : visible);
    }
  }
  window->Select(pipeline->FindItem(selected));
  return true;
}
} // namespace slimqt
