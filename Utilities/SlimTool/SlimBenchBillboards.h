// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim bench render`: billboard tightness, the fragments the mapper's billboards shade
// against the projected areas of the spheres they must cover (SlimBenchBillboards.cxx holds
// the C++ billboard bound, the projected areas and the llvmpipe block count, and nothing
// else).
#ifndef SlimBenchBillboards_h
#define SlimBenchBillboards_h

#include "vtkType.h" // for vtkIdType

class vtkPolyData;
class vtkRenderer;
class vtkSLIMMapper;

namespace slim
{
namespace bench
{
struct Coverage
{
  vtkIdType CutNodes = 0;          // nodes of the cut (what the mapper draws)
  vtkIdType Emitted[2] = { 0, 0 }; // per pass, after the billboard shader's back-facing test
  double Area[2] = { 0.0, 0.0 };   // per pass: projected sphere areas, pixels
  double Rect[2] = { 0.0, 0.0 };   // per pass: pixel centres inside the billboards
  double Blocks[2] = { 0.0, 0.0 }; // per pass: llvmpipe's count for those billboards
};

/// The mapper's cut for the view of `renderer` in a `size` image (same tree cut, same
/// settings), and the summed projected areas of the spheres its billboards must cover: R
/// in pass 1, the blend radius in pass 2. Nodes that the billboard shader skips as wholly
/// back-facing (oriented trees; the same bound as vtkSLIMBillboardGS.glsl) are left out.
Coverage ComputeCoverage(vtkPolyData* tree,
  vtkSLIMMapper* mapper,
  vtkRenderer* renderer,
  const int size[2]);
}
}

#endif
