// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMImplicitFunction
 * @brief   The partition-of-unity blend of a SLIM tree's node polynomials, as a
 *          vtkImplicitFunction.
 *
 * A SLIM surface (Ohtake, Belyaev, Alexa, "Sparse Low-degree Implicits", SGP 2005) is the
 * zero set of
 *
 *   F(x) = sum_i w_i(x) f_i(x - c_i) / sum_i w_i(x),
 *   w_i(x) = vtkSLIMQuadric::BSplineWeight(|x - c_i|, s_i),  s_i = BlendRadiusFactor * R_i,
 *
 * over a set of nodes of the tree (vtkSLIMTree schema): the leaves (default), a level cut,
 * an error cut or explicit ids (NodeSelection). f_i is the node quadric in coordinates
 * local to its centre c_i, R_i its support radius; the blend radius s_i = 1.5 R_i is the
 * one the authors' renderers use (Kanai et al. 2006), and the weight is the quadratic
 * B-spline that reaches 0 continuously at s_i (the GPU mapper uses the same kernel).
 * F < 0 inside, F > 0 outside.
 *
 * Two gradients are available:
 * - EvaluateGradient() / EvaluateWithGradient(): the exact gradient of F, including the
 *   terms of grad w_i: (sum w_i grad f_i + sum f_i grad w_i - F sum grad w_i) / sum w_i.
 * - Evaluate(): the "blended gradient" sum w_i grad f_i / sum w_i, the normal the paper
 *   shades with (and the GPU mapper computes); it agrees with the exact gradient on the
 *   surface up to the f_i grad w_i terms, which vanish where every f_i vanishes.
 *
 * Outside every support (sum w_i = 0) F is defined as follows (OutsideMode):
 * - OUTSIDE_NEAREST_NODE (default): the polynomial of a nearest node, f_j(x - c_j), and
 *   its gradient. j is the node whose centre is nearest to the centre of the cell of x in
 *   a coarse grid over the support bounds (about 8 cells per node, at most 2^21; points
 *   beyond the bounds use the nearest boundary cell), so the lookup is one memory access
 *   (an exact nearest search degenerates deep inside a closed surface, where many
 *   centres are almost equidistant). Deep inside a closed surface (beyond the inner edge
 *   of the support shell) this value is negative and outside it is positive, so marching
 *   cubes over a vtkSampleFunction of the bounding box finds no spurious sheets at the
 *   support boundaries. F is discontinuous across the boundary of the union of supports
 *   (and between cells outside it), but keeps its sign there wherever the surface is
 *   well covered. Far from the surface a quadric of negative curvature can change sign;
 *   use OUTSIDE_CONSTANT where only the supports matter.
 * - OUTSIDE_CONSTANT: OutsideValue and a zero gradient (OutsideValue is also the value
 *   when no node is selected).
 * - OUTSIDE_CLASSIFIED: for the plain VTK route (vtkSampleFunction and vtkFlyingEdges3D
 *   or vtkContourFilter over the bounding box of a real scan; the other modes make stray
 *   sheets there: the nearest node's polynomial jumps between the grid's cells, a
 *   constant has one sign on both sides, and near the rim of the supports two quadrics
 *   extrapolated beyond their data can blend to 0 where the mapper draws nothing).
 *   BuildIndex() runs vtkSLIMPolygonizer's traced, gated route at a voxel size tied to
 *   the support radii (half their 5th percentile, within 1/1024 and 1/64 of the diagonal
 *   of the blend spheres' box; GetClassificationVoxelSize()) and keeps the cells that hold
 *   a triangle the proximity gate keeps ("crossed"); with their 26 neighbours (the
 *   "ring") they form a band. The cells off the band are flooded through their faces
 *   from the border of the box (outside); those the flood cannot reach are enclosed
 *   (inside); each ring cell takes the side of a nearest classified cell (vtkSLIMSurfaceSides:
 *   sparse, blocks of 8^3 cells, a code per cell only in the blocks of the band). Then
 *   F is the blend in the crossed cells (the nearest node's polynomial where no blend
 *   sphere holds x, as the polygonizer samples), the blend in the ring where it has the
 *   ring cell's side, and elsewhere the nearest node's polynomial where it has the
 *   side's sign, else +|OutsideValue| outside and -|OutsideValue| inside (with a zero
 *   gradient). Every sign change of F thus lies in the band, within a cell of the gated
 *   surface: the contour has the gated surface's pieces wherever the sampling resolves
 *   them (no stray sheet at any sampling), its vertices are as accurate as the blend's
 *   where the sampling is finer than the classification voxel, and the nearest node's
 *   polynomial keeps them close to the surface at coarser samplings. The build costs
 *   about one polygonizer run at that voxel size (0.5 s for the 9,871 leaves of the
 *   fitted dragon on 2 cores), and memory in proportion to the surface
 *   (docs/polygonizer.md gives the figures). Built lazily from vtkSampleFunction's
 *   threads, it runs on one thread (call BuildIndex() first to use all). An open
 *   surface (the gate keeps a surface with holes) encloses nothing: the contour is then
 *   a thin closed shell around it. Evaluate() returns true only where F is the blend.
 *
 * The evaluation uses a static index over the support spheres: a hashed uniform grid per
 * radius class (the nodes of one class have blend radii within a factor 2, and the cell
 * size is that class's largest blend radius), holding in each cell the nodes whose
 * support sphere meets the cell; nodes are stored in Z order. A point query looks up one
 * cell per class and tests only the nodes listed there. A bounding-volume hierarchy over
 * the same spheres serves the ray queries of vtkSLIMRayCaster, and the nearest-node map
 * the outside value. Nothing is allocated per evaluation. (The index is the private class
 * vtkSLIMSupportIndex; docs/spatial-search.md says why it is an own one.)
 *
 * @warning Evaluate() and EvaluateWithGradient() are const and thread
 * safe once the index is built: call BuildIndex() (or any non-const Evaluate* method once
 * from a single thread) after changing the tree or the selection. The non-const
 * EvaluateFunction()/EvaluateGradient() check the modification time and rebuild the index
 * when needed; that rebuild is serialized by a mutex, so vtkSampleFunction may call them
 * from vtkSMPTools threads directly. Do not modify the tree while evaluating.
 *
 * @warning An invalid tree (vtkSLIMTree::Check()) is reported with vtkErrorMacro and
 * selects no node; F is then OutsideValue everywhere.
 *
 * @sa vtkSLIMTree vtkSLIMQuadric vtkSLIMRayCaster
 */
#ifndef vtkSLIMImplicitFunction_h
#define vtkSLIMImplicitFunction_h

#include "vtkImplicitFunction.h"
#include "vtkSLIMCoreModule.h" // For export macro

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

class vtkIdList;
class vtkPolyData;
class vtkSLIMSupportIndex;
struct vtkSLIMBlendAccumulator;

class VTKSLIMCORE_EXPORT vtkSLIMImplicitFunction : public vtkImplicitFunction
{
public:
  static vtkSLIMImplicitFunction* New();
  vtkTypeMacro(vtkSLIMImplicitFunction, vtkImplicitFunction);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The SLIM tree (vtkSLIMTree schema). The function keeps a reference. */
  void SetTree(vtkPolyData* tree);
  vtkGetObjectMacro(Tree, vtkPolyData);
  ///@}

  /** Which nodes of the tree are blended. */
  enum NodeSelectionModes
  {
    LEAVES = 0,          ///< every node without children
    LEVEL = 1,           ///< the nodes of level Level and the leaves above it
    ERROR_THRESHOLD = 2, ///< top-down cut: the first node with Error < ErrorThreshold, or a leaf
    NODE_IDS = 3         ///< the ids in NodeIds
  };

  ///@{
  /** Node selection mode, LEAVES by default. */
  vtkSetClampMacro(NodeSelection, int, LEAVES, NODE_IDS);
  vtkGetMacro(NodeSelection, int);
  void SetNodeSelectionToLeaves() { this->SetNodeSelection(LEAVES); }
  void SetNodeSelectionToLevel() { this->SetNodeSelection(LEVEL); }
  void SetNodeSelectionToErrorThreshold() { this->SetNodeSelection(ERROR_THRESHOLD); }
  void SetNodeSelectionToNodeIds() { this->SetNodeSelection(NODE_IDS); }
  const char* GetNodeSelectionAsString();
  ///@}

  ///@{
  /**
   * LEVEL: the nodes at this level plus the leaves shallower than it, which is a complete
   * cut of the tree (every leaf has exactly one selected ancestor or is selected). A level
   * below 0 selects the roots; one beyond the deepest level selects the leaves. Default 0.
   */
  vtkSetMacro(Level, int);
  vtkGetMacro(Level, int);
  ///@}

  ///@{
  /**
   * ERROR_THRESHOLD: walk down from every root and stop at the first node whose Error is
   * below the threshold, or at a leaf (so any threshold gives a complete cut). Default 1e-5
   * (the authors' viewer default).
   */
  vtkSetMacro(ErrorThreshold, double);
  vtkGetMacro(ErrorThreshold, double);
  ///@}

  ///@{
  /**
   * NODE_IDS: the tree node ids to blend. Ids outside the tree are reported and skipped;
   * duplicates count once. The list is referenced, and its changes are tracked.
   */
  void SetNodeIds(vtkIdList* ids);
  vtkGetObjectMacro(NodeIds, vtkIdList);
  ///@}

  ///@{
  /** Blend radius s = BlendRadiusFactor * R. Default 1.5 (the authors' value). */
  vtkSetClampMacro(BlendRadiusFactor, double, 1e-6, 1e6);
  vtkGetMacro(BlendRadiusFactor, double);
  ///@}

  /** Value of F outside every support; see the class description. */
  enum OutsideModes
  {
    OUTSIDE_NEAREST_NODE = 0,
    OUTSIDE_CONSTANT = 1,
    OUTSIDE_CLASSIFIED = 2
  };

  ///@{
  /** Outside behaviour, OUTSIDE_NEAREST_NODE by default. */
  vtkSetClampMacro(OutsideMode, int, OUTSIDE_NEAREST_NODE, OUTSIDE_CLASSIFIED);
  vtkGetMacro(OutsideMode, int);
  void SetOutsideModeToNearestNode() { this->SetOutsideMode(OUTSIDE_NEAREST_NODE); }
  void SetOutsideModeToConstant() { this->SetOutsideMode(OUTSIDE_CONSTANT); }
  void SetOutsideModeToClassified() { this->SetOutsideMode(OUTSIDE_CLASSIFIED); }
  ///@}

  ///@{
  /** Value for OUTSIDE_CONSTANT, and when no node is selected. Default 1. */
  vtkSetMacro(OutsideValue, double);
  vtkGetMacro(OutsideValue, double);
  ///@}

  using Superclass::EvaluateFunction;
  /** F(x); rebuilds the index if the tree or the settings changed. */
  double EvaluateFunction(double x[3]) override;

  /**
   * F at each tuple of `input` (3 components) into `output` (resized to one component,
   * one tuple per point), in parallel with vtkSMPTools.
   */
  void EvaluateFunction(vtkDataArray* input, vtkDataArray* output) override;

  /** The exact gradient of F (see the class description). */
  void EvaluateGradient(double x[3], double g[3]) override;

  /**
   * F(x), the blended gradient sum w_i grad f_i / sum w_i and the weight sum. Returns true
   * when x lies in some support (weightSum > 0); otherwise value and gradient follow
   * OutsideMode and weightSum is 0. Thread safe after BuildIndex().
   */
  bool Evaluate(const double x[3],
    double& value,
    double blendedGradient[3],
    double& weightSum) const;

  /** F(x) and its exact gradient. Thread safe after BuildIndex(). */
  void EvaluateWithGradient(const double x[3], double& value, double gradient[3]) const;

  /**
   * Select the nodes and build the spatial index now, if the tree or the settings changed
   * since the last build. Call from one thread before using the const methods.
   */
  void BuildIndex();

  ///@{
  /** The selected nodes (tree ids, ascending). Builds the index if needed. */
  vtkIdType GetNumberOfSelectedNodes();
  void GetSelectedNodeIds(vtkIdList* ids);
  ///@}

  /**
   * Bounding box of the union of the selected support spheres (blend radius). Returns
   * false, and an empty box (1, -1, ...), when no node is selected. Builds the index if
   * needed.
   */
  bool GetSupportBounds(double bounds[6]);

  /**
   * OUTSIDE_CLASSIFIED: the voxel size of the side classification (see the class
   * description); sample finer than this. 0 in the other modes or when it failed.
   * Builds the index if needed.
   */
  double GetClassificationVoxelSize();

  /** OUTSIDE_CLASSIFIED: bytes the side classification holds (0 otherwise). */
  double GetClassificationMemorySize();

  /** Whether the tree declares its gradients consistently outward (SLIMOriented). */
  bool GetTreeOriented();

  /** Includes the tree's and the NodeIds' modification times. */
  vtkMTimeType GetMTime() override;

protected:
  vtkSLIMImplicitFunction();
  ~vtkSLIMImplicitFunction() override;

  vtkPolyData* Tree = nullptr;
  int NodeSelection = LEAVES;
  int Level = 0;
  double ErrorThreshold = 1e-5;
  vtkIdList* NodeIds = nullptr;
  double BlendRadiusFactor = 1.5;
  int OutsideMode = OUTSIDE_NEAREST_NODE;
  double OutsideValue = 1.0;

private:
  vtkSLIMImplicitFunction(const vtkSLIMImplicitFunction&) = delete;
  void operator=(const vtkSLIMImplicitFunction&) = delete;

  void EnsureIndex();
  void SelectNodes(std::vector<vtkIdType>& ids);
  /// OUTSIDE_CLASSIFIED: the code of x (vtkSLIMSurfaceSides::Code); Crossed otherwise.
  int SideCode(const double x[3]) const;
  /// F where the side of `code` holds: the nearest node's polynomial where it has that
  /// side's sign, else +|OutsideValue| or -|OutsideValue| with a zero gradient.
  void SideValue(int code, const double x[3], double& value, double gradient[3]) const;
  /// F where the blend `acc` at x (side `code`) does not hold: value and gradient, and
  /// true; false, with `value` the blend, where it holds (the caller adds the gradient).
  bool OffBlend(int code,
    const double x[3],
    const vtkSLIMBlendAccumulator& acc,
    double& value,
    double gradient[3]) const;
  /// Value and gradient where x lies in no support (OutsideMode).
  void EvaluateOutside(const double x[3], double& value, double gradient[3]) const;

  // The ray caster marches rays through the index (built by BuildIndex()); the
  // polygonizer visits the nodes around a point for its proximity gate.
  friend class vtkSLIMRayCaster;
  friend class vtkSLIMPolygonizer;
  const vtkSLIMSupportIndex& GetSupportIndex() const;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
