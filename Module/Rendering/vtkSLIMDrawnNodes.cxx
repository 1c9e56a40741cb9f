// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMDrawnNodes.h"

#include "vtkIdList.h"
#include "vtkOpenGLIndexBufferObject.h"
#include "vtkSLIMFrameGeometry.h"
#include "vtkSLIMNodeBuffers.h"
#include "vtkSLIMTreeCut.h"
#include "vtkTimerLog.h"

//------------------------------------------------------------------------------
vtkSLIMDrawnNodes::vtkSLIMDrawnNodes() = default;

//------------------------------------------------------------------------------
vtkSLIMDrawnNodes::~vtkSLIMDrawnNodes() = default;

//------------------------------------------------------------------------------
void vtkSLIMDrawnNodes::SetNodeIds(vtkIdList* ids)
{
  this->UseNodeIds = ids != nullptr;
  this->NodeIds.clear();
  for (vtkIdType i = 0; ids && i < ids->GetNumberOfIds(); ++i)
  {
    this->NodeIds.push_back(static_cast<unsigned int>(ids->GetId(i)));
  }
}

//------------------------------------------------------------------------------
size_t vtkSLIMDrawnNodes::Select(vtkSLIMTreeCut* cut,
  bool viewDependent,
  vtkPolyData* tree,
  const vtkSLIMNodeBuffers& nodes,
  const vtkSLIMFrameGeometry& frame,
  vtkOpenGLIndexBufferObject* ibo)
{
  const std::vector<unsigned int>* ids = nullptr;
  std::vector<unsigned int> valid;
  size_t ignored = 0;
  bool sameCut = false; // the tree cut kept its last result (and that was uploaded)
  if (this->UseNodeIds)
  {
    valid.reserve(this->NodeIds.size());
    for (unsigned int id : this->NodeIds)
    {
      if (static_cast<vtkIdType>(id) < nodes.GetNumberOfNodes())
      {
        valid.push_back(id);
      }
    }
    ignored = this->NodeIds.size() - valid.size();
    ids = &valid;
    this->Culled = 0;
    this->Visited = 0;
    this->CutMilliseconds = 0.0;
  }
  else
  {
    const double start = vtkTimerLog::GetUniversalTime();
    cut->SetTree(tree);
    if (viewDependent)
    {
      double modelToClip[16];
      frame.ModelToClip(modelToClip);
      double eye[3];
      for (int k = 0; k < 3; ++k)
      {
        eye[k] = frame.EyeMC[k] + frame.Shift[k];
      }
      cut->SetView(modelToClip, frame.ViewportSize[1], eye, frame.Parallel);
    }
    else
    {
      cut->ClearView();
    }
    const vtkMTimeType cutBefore = cut->GetCutTime();
    cut->Update();
    // A cut kept from the last frame (nothing changed) keeps its time and statistics.
    if (cut->GetCutTime() != cutBefore)
    {
      this->CutMilliseconds = 1000.0 * (vtkTimerLog::GetUniversalTime() - start);
    }
    sameCut = cut->GetCutTime() != 0 && cut->GetCutTime() == cutBefore &&
      this->UploadedCut == cut->GetCutTime();
    this->Culled = cut->GetNumberOfCulledNodes();
    this->Visited = cut->GetNumberOfVisitedNodes();
    ids = &cut->GetCut();
  }
  // Upload the indices only when they changed.
  if (!this->UploadValid || (!sameCut && *ids != this->Uploaded))
  {
    this->Uploaded = *ids;
    nodes.ComputeBounds(*ids, this->SphereBounds, this->CenterBounds, this->MaxRadius);
    this->SmoothCount = ids->size();
    std::vector<unsigned int> ordered; // smooth nodes first, for trees with sharp nodes
    if (nodes.HasSharpNodes())
    {
      ordered = *ids;
      this->SmoothCount = nodes.SmoothNodesFirst(ordered);
    }
    if (!ids->empty())
    {
      ibo->Upload(ordered.empty() ? *ids : ordered, vtkOpenGLBufferObject::ElementArrayBuffer);
    }
    ibo->IndexCount = ids->size();
    this->UploadValid = true;
  }
  this->UploadedCut = this->UseNodeIds ? 0 : cut->GetCutTime();
  return ignored;
}
