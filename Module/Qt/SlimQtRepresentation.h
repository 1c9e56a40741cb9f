// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlimQtRepresentation.h
 * @brief How one view shows one pipeline item: an actor with a vtkSLIMMapper for SLIM
 * trees, VTK's vtkPolyDataMapper for meshes and point clouds. Each view has its own (GL
 * resources belong to a view's context).
 */
#ifndef SlimQtRepresentation_h
#define SlimQtRepresentation_h

#include "SlimQtPipeline.h"
#include "slimQtExport.h"

#include "vtkActor.h"
#include "vtkSmartPointer.h"

class vtkRenderer;
class vtkSLIMMapper;

namespace slimqt
{
class SLIMQT_EXPORT Representation
{
public:
  Representation(vtkRenderer* renderer, PipelineItem* item);
  ~Representation();
  Representation(const Representation&) = delete;
  Representation& operator=(const Representation&) = delete;

  /** Takes the item's output and display settings, and this view's visibility. */
  void Update();
  /** Visibility in this representation's view (shown once the item has an output). */
  void SetVisible(bool visible);
  bool GetVisible() const { return this->Visible; }
  vtkActor* GetActor() const { return this->Actor; }
  /** The SLIM mapper, or nullptr for a mesh or point cloud. */
  vtkSLIMMapper* GetSLIMMapper() const;
  PipelineItem* GetItem() const { return this->Item; }

private:
  vtkRenderer* Renderer;
  PipelineItem* Item;
  vtkSmartPointer<vtkActor> Actor;
  vtkPolyData* Input = nullptr;
  bool Tree = false;
  bool Visible = true;
};
} // namespace slimqt

#endif
