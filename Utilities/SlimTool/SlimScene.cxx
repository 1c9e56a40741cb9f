// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimScene.h"

#include "vtkSLIMRayCaster.h"

#include "vtkActor.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>

vtkSmartPointer<vtkSLIMRayCaster> slim::NewReferenceCaster(vtkPolyData* tree,
  vtkRenderer* renderer,
  vtkActor* actor,
  const int size[2])
{
  auto caster = vtkSmartPointer<vtkSLIMRayCaster>::New();
  caster->SetInputData(tree);
  caster->SetImageSize(size[0], size[1]);
  caster->SetRenderer(renderer);
  caster->SetCamera(renderer->GetActiveCamera());
  caster->SetProperty(actor->GetProperty());
  return caster;
}

vtkSmartPointer<vtkImageData> slim::GrabFrame(vtkRenderWindow* win)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  return grab->GetOutput();
}

//------------------------------------------------------------------------------
std::vector<double> slim::DistancesToMesh(vtkPolyData* mesh, const std::vector<float>& points)
{
  // Built before the threads start: the cells' table (vtkPolyData::GetCell) and the
  // locator; the queries then only read them.
  if (mesh->NeedToBuildCells())
  {
    mesh->BuildCells();
  }
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  const vtkIdType n = static_cast<vtkIdType>(points.size() / 3);
  std::vector<double> d(n);
  vtkSMPThreadLocalObject<vtkGenericCell> cells;
  // vtkStaticCellLocator's queries with a caller's vtkGenericCell are thread safe.
  vtkSMPTools::For(0,
    n,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkGenericCell* cell = cells.Local();
      for (vtkIdType i = begin; i < end; ++i)
      {
        double x[3] = { points[3 * i], points[3 * i + 1], points[3 * i + 2] };
        double closest[3], dist2;
        vtkIdType cellId;
        int subId;
        locator->FindClosestPoint(x, closest, cell, cellId, subId, dist2);
        d[i] = std::sqrt(dist2);
      }
    });
  std::sort(d.begin(), d.end());
  return d;
}
