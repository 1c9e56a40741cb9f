// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Reading and writing SLIM tree files for the `slim` subcommands: vtkSLIMReader and
// vtkSLIMWriter with their errors turned into one-line reasons (not VTK's multi-line
// "ERROR: In ..." output) and their warnings printed as "slim: warning: ...".
#ifndef SlimTreeFile_h
#define SlimTreeFile_h

#include "vtkSmartPointer.h" // for LoadedSurface
#include "vtkType.h"         // for vtkIdType

#include <string>

class vtkPolyData;
class vtkSLIMReader;

namespace slim
{
/// vtkSLIMReader::FORMAT_* for "auto", "slim2t", "slim2", "vtp"; -1 for anything else.
int ParseTreeFormat(const std::string& name);

/// vtkSLIMReader::ORIENTATION_* for "default", "from-file", "oriented", "unoriented"; -1
/// for anything else.
int ParseOrientation(const std::string& name);

/// Runs `reader` (already configured) on `path`; false with the reason in `why`.
bool ReadTree(vtkSLIMReader* reader, const std::string& path, std::string& why);

/// What LoadTreeOrFit() gives: the tree, and for a fitted file the points and the seconds.
struct LoadedSurface
{
  vtkSmartPointer<vtkPolyData> Tree;
  vtkIdType FittedPoints = 0; ///< 0 when the file held a tree
  double FitSeconds = 0.0;
};

/// How LoadTreeOrFit() fits a mesh or a point cloud: vtkSLIMFitter's SharpFeatures (1 on,
/// 0 off, -1 the fitter's default) and SampleFaces (a mesh's faces sampled too, not only its
/// vertices).
struct FitChoices
{
  int Sharp = -1;
  bool SampleFaces = true;
};

/// The SLIM tree in `path` (.slim2t, .slim2, a .vtp tree), or the tree vtkSLIMFitter fits at
/// `tolerance` to the mesh or point cloud it holds (vtkSLIMPointCloudReader, or a .vtp of
/// points with a 'Normals' array, as `slim fit` takes them); false with the reason in `why`
/// (a damaged .vtp tree keeps the reader's reason). `fit` chooses the fitter's options
/// (FitChoices).
bool LoadTreeOrFit(const std::string& path,
  double tolerance,
  LoadedSurface& out,
  std::string& why,
  const FitChoices& fit = FitChoices());

/// Writes `tree` to `path` in `format` (vtkSLIMWriter::FORMAT_*); false with the reason.
bool WriteTree(vtkPolyData* tree, const std::string& path, int format, std::string& why);
}

#endif
