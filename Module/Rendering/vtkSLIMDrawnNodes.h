// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMDrawnNodes
 * @brief   The nodes a vtkSLIMMapper frame draws, as an uploaded index list.
 *
 * Each frame draws either a cut of the tree (vtkSLIMTreeCut, for the frame's view) or
 * explicit node ids. Select() chooses them; only when they changed are they uploaded to
 * the index buffer, and then the box of their spheres (for the resolve rectangle) and of
 * their centres with their largest radius (for the quad draws' bound) is recomputed. A cut
 * that its tree cut kept (same settings, view and tree) is not even compared.
 *
 * @sa vtkSLIMMapper vtkSLIMTreeCut
 */
#ifndef vtkSLIMDrawnNodes_h
#define vtkSLIMDrawnNodes_h

#include "vtkSLIMRenderingModule.h" // For export macro
#include "vtkType.h"                // for vtkIdType

#include <cstddef> // for size_t
#include <vector>  // for std::vector

class vtkIdList;
class vtkOpenGLIndexBufferObject;
class vtkPolyData;
class vtkSLIMFrameGeometry;
class vtkSLIMNodeBuffers;
class vtkSLIMTreeCut;

class VTKSLIMRENDERING_EXPORT vtkSLIMDrawnNodes
{
public:
  vtkSLIMDrawnNodes();
  ~vtkSLIMDrawnNodes();

  ///@{
  /** Explicit ids drawn instead of the cut; nullptr goes back to the cut. */
  void SetNodeIds(vtkIdList* ids);
  bool GetUsesNodeIds() const { return this->UseNodeIds; }
  size_t GetNumberOfNodeIds() const { return this->NodeIds.size(); }
  ///@}

  /**
   * Choose the frame's nodes of `tree` (its buffers `nodes`): the explicit ids that are in
   * the tree, or the cut of `cut` for `frame` (`viewDependent`: the cut needs the view,
   * for culling or a screen mode), and upload them into `ibo` if they changed. Returns the
   * number of ids given that are not in the tree (0 with a cut).
   */
  size_t Select(vtkSLIMTreeCut* cut,
    bool viewDependent,
    vtkPolyData* tree,
    const vtkSLIMNodeBuffers& nodes,
    const vtkSLIMFrameGeometry& frame,
    vtkOpenGLIndexBufferObject* ibo);

  /** The next Select() uploads whatever it chooses (new buffers, released resources). */
  void Invalidate() { this->UploadValid = false; }

  /** Number of nodes uploaded. */
  size_t GetCount() const { return this->Uploaded.size(); }
  /** Of them, the smooth nodes: the first ones in the index buffer (all without sharp). */
  size_t GetNumberOfSmoothNodes() const { return this->SmoothCount; }
  /** Of the last cut computed: CPU time (ms) and statistics; 0 with explicit ids. */
  double GetCutTime() const { return this->CutMilliseconds; }
  vtkIdType GetNumberOfCulledNodes() const { return this->Culled; }
  vtkIdType GetNumberOfVisitedNodes() const { return this->Visited; }

  /** Of the uploaded nodes (shifted model coordinates). */
  double SphereBounds[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  double CenterBounds[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  double MaxRadius = 0.0;

private:
  vtkSLIMDrawnNodes(const vtkSLIMDrawnNodes&) = delete;
  void operator=(const vtkSLIMDrawnNodes&) = delete;

  bool UseNodeIds = false;
  std::vector<unsigned int> NodeIds;
  std::vector<unsigned int> Uploaded; // what the index buffer holds (before the partition)
  size_t SmoothCount = 0;
  bool UploadValid = false;
  unsigned long UploadedCut = 0; // the tree cut's CutTime of the uploaded indices (0: none)
  double CutMilliseconds = 0.0;
  vtkIdType Culled = 0;
  vtkIdType Visited = 0;
};

#endif
