// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlimQtStateFile.h
 * @brief State files (JSON, QJsonDocument): the pipeline (sources by file name, filters
 * with their parameters), every item's display properties and visibility, the views'
 * layout, cameras, backgrounds and links. Loading re-reads the files and re-runs the
 * filters, so the same image comes back.
 */
#ifndef SlimQtStateFile_h
#define SlimQtStateFile_h

#include "slimQtExport.h"

#include <QString>

namespace slimqt
{
class MainWindow;

class SLIMQT_EXPORT StateFile
{
public:
  static constexpr int Version = 1;
  static bool Save(MainWindow* window, const QString& path, QString* error);
  /** Replaces the window's pipeline and views; on error the pipeline is left empty. */
  static bool Load(MainWindow* window, const QString& path, QString* error);
};
} // namespace slimqt

#endif
