// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMMapper's LOD settings live in its vtkSLIMTreeCut (no OpenGL needed):
//  - a mapper has a cut, with the cut's defaults (one PixelThreshold, 2 px);
//  - changing the cut changes the mapper's MTime; setting a view on it does not;
//  - mappers can share one cut; nullptr is refused and the cut kept;
//  - explicit node ids replace the cut until nullptr brings it back.
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkSLIMMapper.h"
#include "vtkSLIMTreeCut.h"

#include "slimTestUtilities.h"

#include <iostream>
#include <string>

namespace
{
using slimtest::Expect;
} // namespace

int TestSLIMMapperSettings(int, char*[])
{
  vtkNew<vtkSLIMMapper> mapper;
  vtkNew<vtkSLIMTreeCut> defaults;
  vtkSLIMTreeCut* cut = mapper->GetTreeCut();
  Expect(cut != nullptr, "a mapper has a tree cut");
  Expect(cut->GetMode() == vtkSLIMTreeCut::LEAVES, "the mapper draws the leaves by default");
  Expect(cut->GetPixelThreshold() == 2.0 && defaults->GetPixelThreshold() == 2.0,
    "one default PixelThreshold (2 px) for the mapper and the cut");

  vtkMTimeType before = mapper->GetMTime();
  cut->SetModeToScreenRadius();
  Expect(mapper->GetMTime() > before, "a new cut mode modifies the mapper");
  before = mapper->GetMTime();
  cut->SetPixelThreshold(3.0);
  Expect(mapper->GetMTime() > before, "a new pixel threshold modifies the mapper");
  before = mapper->GetMTime();
  const double m[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  const double eye[3] = { 0, 0, 1 };
  cut->SetView(m, 100, eye, false);
  cut->SetThresholdScale(3.0);
  Expect(mapper->GetMTime() == before, "a view and an interactive scale do not modify the mapper");

  vtkNew<vtkSLIMMapper> other;
  vtkNew<vtkSLIMTreeCut> shared;
  shared->SetModeToLevel();
  shared->SetLevel(2);
  before = other->GetMTime();
  other->SetTreeCut(shared);
  mapper->SetTreeCut(shared);
  Expect(other->GetTreeCut() == shared.Get() && mapper->GetTreeCut() == shared.Get(),
    "two mappers share a cut");
  Expect(other->GetMTime() > before, "a new cut modifies the mapper");
  before = mapper->GetMTime();
  shared->SetLevel(3);
  Expect(mapper->GetMTime() > before && other->GetMTime() > before,
    "a shared cut's change modifies both mappers");
  vtkObject::GlobalWarningDisplayOff();
  mapper->SetTreeCut(nullptr);
  vtkObject::GlobalWarningDisplayOn();
  Expect(mapper->GetTreeCut() == shared.Get(), "SetTreeCut(nullptr) keeps the cut");

  Expect(!mapper->GetUsesNodeIds(), "no node ids by default");
  vtkNew<vtkIdList> ids;
  ids->InsertNextId(0);
  before = mapper->GetMTime();
  mapper->SetNodeIds(ids);
  Expect(mapper->GetUsesNodeIds() && mapper->GetMTime() > before, "node ids replace the cut");
  mapper->SetNodeIds(nullptr);
  Expect(!mapper->GetUsesNodeIds(), "nullptr brings the cut back");

  if (slimtest::Failures() == 0)
  {
    std::cout << "vtkSLIMMapper settings: all checks passed\n";
  }
  return slimtest::ExitCode();
}
