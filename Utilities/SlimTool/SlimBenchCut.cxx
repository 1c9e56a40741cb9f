// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim bench`: the LOD cut (see SlimBenchCut.h).
#include "SlimBenchCut.h"
#include "SlimOptions.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSLIMMapper.h"
#include "vtkSLIMTreeCut.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <sstream>

namespace slim
{
namespace bench
{
void AddCutOptions(CLI::App* cmd, CutOptions& cut, bool pixelThreshold)
{
  if (pixelThreshold)
  {
    cmd
      ->add_option("--pixel-threshold",
        cut.PixelThreshold,
        "LOD threshold in pixels (default: the mapper's default)")
      ->check(slim::Range(0.0, 1e6));
  }
  cmd
    ->add_option("--lod-cut",
      cut.LodCut,
      "LOD cut: radius (SCREEN_RADIUS, the paper's) or error (SCREEN_ERROR: the "
      "radius cut where the nodes' projected fit error is also small)")
    ->check(CLI::IsMember({ "radius", "error" }))
    ->capture_default_str();
  cmd
    ->add_option("--error-pixel-threshold",
      cut.ErrorPixelThreshold,
      "--lod-cut error: largest projected node error in pixels (default: the mapper's)")
    ->check(slim::Range(0.0, 1e6));
}

void ConfigureCut(vtkSLIMMapper* mapper, Cut which, const CutOptions& lod)
{
  mapper->AdaptPixelThresholdOff();
  if (which == Cut::Leaves)
  {
    mapper->GetTreeCut()->SetModeToLeaves();
    return;
  }
  if (lod.LodCut == "error")
  {
    mapper->GetTreeCut()->SetModeToScreenError();
  }
  else
  {
    mapper->GetTreeCut()->SetModeToScreenRadius();
  }
  mapper->GetTreeCut()->SetPixelThreshold(LodPixelThreshold(lod));
  if (lod.ErrorPixelThreshold > 0.0)
  {
    mapper->GetTreeCut()->SetErrorPixelThreshold(lod.ErrorPixelThreshold);
  }
}

double LodPixelThreshold(const CutOptions& lod)
{
  return lod.PixelThreshold > 0 ? lod.PixelThreshold
                                : vtkNew<vtkSLIMTreeCut>()->GetPixelThreshold();
}

std::string DescribeCut(const CutOptions& lod)
{
  const double pixelThreshold = LodPixelThreshold(lod);
  std::ostringstream s;
  if (lod.LodCut == "error")
  {
    const double e = lod.ErrorPixelThreshold > 0.0
      ? lod.ErrorPixelThreshold
      : vtkNew<vtkSLIMTreeCut>()->GetErrorPixelThreshold();
    s << "SCREEN_ERROR at PixelThreshold " << pixelThreshold << " px, ErrorPixelThreshold " << e
      << " px";
  }
  else
  {
    s << "SCREEN_RADIUS at PixelThreshold " << pixelThreshold << " px";
  }
  return s.str();
}

bool MapperCutNodes(vtkPolyData* tree,
  vtkSLIMMapper* mapper,
  const double modelToClip[16],
  int viewportHeight,
  const double eye[3],
  bool parallel,
  std::vector<unsigned int>& nodes)
{
  if (mapper->GetUsesNodeIds())
  {
    return false;
  }
  vtkNew<vtkSLIMTreeCut> cut;
  cut->SetTree(tree);
  vtkSLIMTreeCut* settings = mapper->GetTreeCut();
  cut->SetMode(settings->GetMode());
  cut->SetLevel(settings->GetLevel());
  cut->SetErrorThreshold(settings->GetErrorThreshold());
  cut->SetPixelThreshold(settings->GetPixelThreshold());
  cut->SetErrorPixelThreshold(settings->GetErrorPixelThreshold());
  cut->SetFrustumCulling(settings->GetFrustumCulling());
  cut->SetCullRadiusFactor(std::max(1.0, mapper->GetBlendRadiusFactor()));
  cut->SetView(modelToClip, viewportHeight, eye, parallel);
  cut->Update();
  nodes = cut->GetCut();
  return true;
}
}
}
