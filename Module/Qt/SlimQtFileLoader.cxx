// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimQtFileLoader.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkSLIMPointCloudReader.h"
#include "vtkSLIMReader.h"
#include "vtkSLIMTree.h"

#include <QFileInfo>

#include <exception>

namespace slimqt
{
namespace
{
const QStringList TreeExtensions = { "slim2t", "slim2", "vtp" };
const QStringList PointExtensions = { "ply", "obj", "off", "stl", "xyz", "npts", "pwn" };

/** Keeps the last error a VTK object reports (it also reaches the output window). */
class ErrorCatcher
{
public:
  explicit ErrorCatcher(vtkObject* object)
    : Object(object)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long, void* clientData, void* callData)
      {
        auto* self = static_cast<ErrorCatcher*>(clientData);
        if (callData && self->Message.isEmpty())
        {
          self->Message = QString::fromUtf8(static_cast<const char*>(callData)).trimmed();
        }
      });
    this->Tag = object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  }
  ~ErrorCatcher() { this->Object->RemoveObserver(this->Tag); }
  ErrorCatcher(const ErrorCatcher&) = delete;
  ErrorCatcher& operator=(const ErrorCatcher&) = delete;

  QString Message;

private:
  vtkObject* Object;
  vtkNew<vtkCallbackCommand> Callback;
  unsigned long Tag = 0;
};

/** VTK's error text ends "...: message"; keep the message after the class and address. */
QString ShortError(const QString& text)
{
  const int at = text.lastIndexOf(QStringLiteral("): "));
  QString line = at >= 0 ? text.mid(at + 3) : text;
  return line.simplified();
}

LoadResult Read(vtkAlgorithm* reader, const QString& path)
{
  LoadResult result;
  ErrorCatcher errors(reader);
  try
  {
    reader->Update();
  }
  catch (const std::exception& e)
  {
    result.Error = path + ": " + QString::fromUtf8(e.what());
    return result;
  }
  auto* output = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!errors.Message.isEmpty() || !output || output->GetNumberOfPoints() == 0)
  {
    result.Error = path + ": " +
      (errors.Message.isEmpty() ? QStringLiteral("no points read") : ShortError(errors.Message));
    return result;
  }
  result.Output = vtkSmartPointer<vtkPolyData>::New();
  result.Output->ShallowCopy(output);
  return result;
}
} // namespace

bool IsSupportedFile(const QString& path)
{
  const QString ext = QFileInfo(path).suffix().toLower();
  return TreeExtensions.contains(ext) || PointExtensions.contains(ext);
}

QString FileDialogFilter()
{
  QStringList all;
  for (const QString& e : TreeExtensions + PointExtensions)
  {
    all << "*." + e;
  }
  return QStringLiteral("Supported files (%1);;SLIM trees (*.slim2t *.slim2 *.vtp);;"
                        "Meshes and point clouds (*.ply *.obj *.off *.stl *.xyz *.npts *.pwn);;"
                        "All files (*)")
    .arg(all.join(' '));
}

LoadResult LoadFile(const QString& path)
{
  LoadResult result;
  const QFileInfo info(path);
  const QString ext = info.suffix().toLower();
  if (!info.exists())
  {
    result.Error = path + ": no such file";
    return result;
  }
  if (!info.isFile() || !info.isReadable())
  {
    result.Error = path + ": not a readable file";
    return result;
  }
  const QByteArray name = path.toLocal8Bit();
  if (TreeExtensions.contains(ext))
  {
    vtkNew<vtkSLIMReader> reader;
    reader->SetFileName(name.constData());
    result = Read(reader, path);
    if (result.Output)
    {
      const std::string problem = vtkSLIMTree::Check(result.Output);
      if (!problem.empty())
      {
        result.Output = nullptr;
        result.Error = path + ": not a SLIM tree: " + QString::fromStdString(problem);
      }
      result.Kind = ItemKind::Tree;
    }
    return result;
  }
  if (PointExtensions.contains(ext))
  {
    vtkNew<vtkSLIMPointCloudReader> reader;
    reader->SetFileName(name.constData());
    reader->KeepFacesOn();
    result = Read(reader, path);
    if (result.Output)
    {
      result.Kind = result.Output->GetNumberOfPolys() > 0 ? ItemKind::Mesh : ItemKind::PointCloud;
    }
    return result;
  }
  result.Error =
    path + ": unknown file type '." + ext + "' (" + FileDialogFilter().section(';', 0, 0) + ")";
  return result;
}
} // namespace slimqt
