// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlimQtFileLoader.h
 * @brief Reads one file for the pipeline: SLIM trees (.slim2t, .slim2, .vtp) through
 * vtkSLIMReader; meshes (.ply, .obj, .off, .stl with faces) and point clouds (.xyz, .npts,
 * .pwn, face-less .ply/.obj/.off) through vtkSLIMPointCloudReader, which gives them the
 * oriented normals the Fit SLIM filter needs. File > Open, drag and drop, the command line
 * and state files all come here.
 */
#ifndef SlimQtFileLoader_h
#define SlimQtFileLoader_h

#include "SlimQtPipeline.h"
#include "slimQtExport.h"

#include <QString>
#include <QStringList>

namespace slimqt
{
struct SLIMQT_EXPORT LoadResult
{
  vtkSmartPointer<vtkPolyData> Output; ///< nullptr on failure
  ItemKind Kind = ItemKind::Tree;
  QString Error; ///< one line, when Output is nullptr
};

/** Reads `path`; never throws, never returns an empty output as a success. */
SLIMQT_EXPORT LoadResult LoadFile(const QString& path);

/** File dialog filter of every readable extension. */
SLIMQT_EXPORT QString FileDialogFilter();
/** Whether the extension is one LoadFile knows. */
SLIMQT_EXPORT bool IsSupportedFile(const QString& path);
} // namespace slimqt

#endif
