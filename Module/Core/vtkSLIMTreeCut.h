// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMTreeCut
 * @brief   A complete cut of a SLIM tree for one view: level of detail and frustum culling.
 *
 * A cut is a set of nodes that holds exactly one node of every root-to-leaf path, so it
 * covers the surface once. Modes:
 *  - LEAVES: the leaves;
 *  - LEVEL: the nodes of level Level and the leaves above it;
 *  - ERROR_THRESHOLD: top down, the first node of each path whose `Error` is below
 *    ErrorThreshold (or a leaf), as the authors' viewer does;
 *  - SCREEN_RADIUS: top down, the first node of each path whose projected support radius
 *    is at most PixelThreshold pixels (or a leaf), the paper's LOD.
 *  - SCREEN_ERROR: SCREEN_RADIUS guarded by the fit: a node stops the descent only if,
 *    besides its radius, its `Error` projected at its centre is at most
 *    ErrorPixelThreshold pixels, so poorly fitted coarse nodes (few points, sharp detail)
 *    are refined. Never coarser than SCREEN_RADIUS at the same PixelThreshold. A node whose
 *    Error is 0 or less (unknown, as in .slim2 files) stops by its radius alone. Errors
 *    must be distances (vtkSLIMFitter's are); the authors' .slim2t user values are not
 *    always, and pai.slim2t's do not guard its cut.
 *
 * With a view (SetView()), nodes whose sphere of radius CullRadiusFactor x R lies outside
 * the view frustum are culled: they are neither drawn nor descended into (a subtree is
 * skipped when the sphere bounding all its nodes is outside, so children that stick out of
 * their parent, as in .slim2 trees, are handled). With CullRadiusFactor at least the
 * renderer's blend radius factor, culling removes only nodes that could not touch a pixel.
 *
 * The walk touches only the nodes above the cut, and large walks are split over threads
 * (vtkSMPTools) per subtree; the result is in tree order whatever the thread count.
 *
 * @sa vtkSLIMMapper vtkSLIMTree
 */
#ifndef vtkSLIMTreeCut_h
#define vtkSLIMTreeCut_h

#include "vtkObject.h"
#include "vtkSLIMCoreModule.h" // For export macro
#include "vtkTimeStamp.h"      // for vtkTimeStamp

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

class vtkIdList;
class vtkPolyData;

class VTKSLIMCORE_EXPORT vtkSLIMTreeCut : public vtkObject
{
public:
  static vtkSLIMTreeCut* New();
  vtkTypeMacro(vtkSLIMTreeCut, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    LEAVES = 0,
    LEVEL = 1,
    ERROR_THRESHOLD = 2,
    SCREEN_RADIUS = 3,
    SCREEN_ERROR = 4
  };

  /** The tree (vtkSLIMTree schema). Per-tree data is rebuilt when it changes. */
  void SetTree(vtkPolyData* tree);
  vtkPolyData* GetTree();

  ///@{
  /** How to cut (default LEAVES). */
  vtkSetClampMacro(Mode, int, LEAVES, SCREEN_ERROR);
  vtkGetMacro(Mode, int);
  void SetModeToLeaves() { this->SetMode(LEAVES); }
  void SetModeToLevel() { this->SetMode(LEVEL); }
  void SetModeToErrorThreshold() { this->SetMode(ERROR_THRESHOLD); }
  void SetModeToScreenRadius() { this->SetMode(SCREEN_RADIUS); }
  void SetModeToScreenError() { this->SetMode(SCREEN_ERROR); }
  ///@}

  ///@{
  /** LEVEL: the depth of the cut (default 0). */
  vtkSetClampMacro(Level, int, 0, VTK_INT_MAX);
  vtkGetMacro(Level, int);
  ///@}

  ///@{
  /** ERROR_THRESHOLD: stop at nodes whose Error is below this (default 1e-5). */
  vtkSetMacro(ErrorThreshold, double);
  vtkGetMacro(ErrorThreshold, double);
  ///@}

  ///@{
  /** SCREEN_RADIUS, SCREEN_ERROR: stop at nodes whose projected support radius is at most
   * this (px, default 2). */
  vtkSetClampMacro(PixelThreshold, double, 0.0, 1e6);
  vtkGetMacro(PixelThreshold, double);
  ///@}

  ///@{
  /** SCREEN_ERROR: stop only at nodes whose projected Error is at most this (px, default
   * 0.1). */
  vtkSetClampMacro(ErrorPixelThreshold, double, 0.0, 1e6);
  vtkGetMacro(ErrorPixelThreshold, double);
  ///@}

  ///@{
  /** Frustum culling when a view is set (default on). */
  vtkSetMacro(FrustumCulling, bool);
  vtkGetMacro(FrustumCulling, bool);
  vtkBooleanMacro(FrustumCulling, bool);
  ///@}

  ///@{
  /** Radius of the culled spheres in units of R (default 1.5, the blend radius). */
  vtkSetClampMacro(CullRadiusFactor, double, 1.0, 10.0);
  vtkGetMacro(CullRadiusFactor, double);
  ///@}

  /**
   * The view: `modelToClip` maps the tree's coordinates to clip coordinates (row-major
   * 4x4, i.e. projection x view x model), `viewportHeight` in pixels, `eye` the eye in the
   * tree's coordinates (not needed: the matrix determines it; kept for callers that have
   * it). Without a view, no culling and SCREEN_RADIUS and SCREEN_ERROR behave as LEAVES.
   * The same arguments as the last call change nothing (the cut is kept). The view is
   * not a setting: it does not change the MTime (a mapper's MTime includes its cut's).
   */
  void SetView(const double modelToClip[16],
    int viewportHeight,
    const double eye[3],
    bool parallel);
  void ClearView();

  ///@{
  /**
   * SCREEN_RADIUS, SCREEN_ERROR: the factor (at least 1, default 1) by which an
   * interactive frame coarsens both screen thresholds: the cut uses PixelThreshold x scale
   * and ErrorPixelThreshold x scale. vtkSLIMMapper raises it while the renderer asks for
   * speed (see vtkSLIMMapper::SetAdaptPixelThreshold). Like the view, it is frame state,
   * not a setting: it does not change the MTime.
   */
  void SetThresholdScale(double scale);
  double GetThresholdScale() const;
  ///@}

  /**
   * Compute the cut; returns the number of nodes in it. When neither the settings, the
   * view (SetView() with the same arguments changes nothing) nor the tree changed since
   * the last cut, that cut is kept and nothing is computed (see GetCutTime()).
   */
  vtkIdType Update();

  /** When the cut was last computed (not merely kept by Update()). */
  vtkMTimeType GetCutTime() const { return this->CutTime.GetMTime(); }

  ///@{
  /** The last cut, in tree order. */
  const std::vector<unsigned int>& GetCut() const { return this->Cut; }
  void GetCutIds(vtkIdList* ids) const;
  vtkGetMacro(NumberOfCulledNodes, vtkIdType);
  vtkGetMacro(NumberOfVisitedNodes, vtkIdType);
  ///@}

protected:
  vtkSLIMTreeCut();
  ~vtkSLIMTreeCut() override;

  int Mode = LEAVES;
  int Level = 0;
  double ErrorThreshold = 1e-5;
  double PixelThreshold = 2.0;
  double ErrorPixelThreshold = 0.1;
  bool FrustumCulling = true;
  double CullRadiusFactor = 1.5;
  std::vector<unsigned int> Cut;
  vtkTimeStamp CutTime;
  vtkIdType NumberOfCulledNodes = 0;
  vtkIdType NumberOfVisitedNodes = 0;

private:
  vtkSLIMTreeCut(const vtkSLIMTreeCut&) = delete;
  void operator=(const vtkSLIMTreeCut&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
