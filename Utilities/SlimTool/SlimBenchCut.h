// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim bench`: the LOD cut. Every cut/LOD setting the bench gives a vtkSLIMMapper, every
// read of the mapper's cut defaults and the one vtkSLIMTreeCut (the mapper's cut computed
// on the CPU, for the billboard figures) are here (SlimBenchCut.cxx) and nowhere else, so
// that a change of the mapper's LOD API touches this pair of files only.
#ifndef SlimBenchCut_h
#define SlimBenchCut_h

#include <string>
#include <vector>

class vtkPolyData;
class vtkSLIMMapper;

namespace CLI
{
class App;
}

namespace slim
{
namespace bench
{
/// The LOD cut that `table` and `lod` measure against the leaves.
struct CutOptions
{
  std::string LodCut = "radius";    // radius: SCREEN_RADIUS, error: SCREEN_ERROR
  double PixelThreshold = 0.0;      // 0: the mapper's default
  double ErrorPixelThreshold = 0.0; // 0: the mapper's default
};

/// What a mapper of the bench draws: the leaves, or the LOD cut of a CutOptions.
enum class Cut
{
  Leaves,
  Lod
};

/// --lod-cut and --error-pixel-threshold on `cmd`, and --pixel-threshold if `pixelThreshold`.
void AddCutOptions(CLI::App* cmd, CutOptions& cut, bool pixelThreshold);

/// The one place where the bench configures a vtkSLIMMapper's cut: fixed thresholds
/// (AdaptPixelThreshold off: the timed frames are still ones), then the leaves, or the LOD
/// cut of `lod` (its thresholds that are 0 left at the mapper's).
void ConfigureCut(vtkSLIMMapper* mapper, Cut which, const CutOptions& lod = CutOptions());

/// The PixelThreshold of the LOD cut of `lod`: its own, else the mapper's default.
double LodPixelThreshold(const CutOptions& lod);

/// One line that names the LOD cut, e.g. "SCREEN_RADIUS at PixelThreshold 2 px".
std::string DescribeCut(const CutOptions& lod);

/// The nodes that `mapper`'s cut draws for a view (the arguments of
/// vtkSLIMTreeCut::SetView), computed by a vtkSLIMTreeCut of `tree` with the settings of
/// the mapper's tree cut; false when the mapper draws node ids of its own (no tree cut).
bool MapperCutNodes(vtkPolyData* tree,
  vtkSLIMMapper* mapper,
  const double modelToClip[16],
  int viewportHeight,
  const double eye[3],
  bool parallel,
  std::vector<unsigned int>& nodes);
}
}

#endif
