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
    o["visible"] = item->Visible;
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
    pipeline->SetVisible(item, o["visible"].toBool(true));
    byId[o["id"].toInt()] = item;
    if (o["id"].toInt() == root["selected"].toInt())
    {
      selected = item->Id;
    }
  }
  window->GetViews()->LoadState(root["views"].toObject());
  window->Select(pipeline->FindItem(selected));
  return true;
}
} // namespace slimqt
