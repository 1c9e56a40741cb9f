// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMNormalEstimation
 * @brief   Consistently oriented, outward unit normals for a point cloud (input of the SLIM fit).
 *
 * The SLIM fit (Ohtake, Belyaev, Alexa, "Sparse Low-degree Implicits", SGP 2005) needs
 * oriented normals: each local quadric is fitted against them and their sign decides
 * inside and outside. This filter produces them from points alone, or re-orients
 * normals that are given but whose signs are unreliable. Passes (after Hoppe, DeRose,
 * Duchamp, McDonald, Stuetzle, "Surface reconstruction from unorganized points",
 * SIGGRAPH 1992):
 *
 * 1. Points with a non-finite coordinate are removed.
 * 2. The k nearest neighbours of every point (nanoflann k-d tree, threaded).
 * 3. PCA (threaded): the tangent-plane normal is the eigenvector of the smallest
 *    eigenvalue of the covariance of the point and its neighbours. A neighbourhood
 *    that is collinear or coincident has no plane; such a point later takes the
 *    oriented normal of its nearest neighbour that has one.
 * 4. Connected components of the symmetric kNN graph.
 * 5. Orientation by propagation along a minimum spanning tree of that graph (Prim's
 *    algorithm, edge weight 1 - |a_ij|, the sign of a_ij deciding a flip), seeded per
 *    component at the point of largest z, whose normal is made to point to +z. With
 *    PropagationCriterion NormalDot, a_ij = n_i . n_j (Hoppe et al.). With MirroredDot
 *    (the default), a_ij = m_i . n_j, where m_i is n_i mirrored in the plane that bisects
 *    the segment p_i p_j: on a circular arc, and across a symmetric crease, m_i is
 *    exactly n_j, so strong curvature and sharp edges no longer look like orientation
 *    changes (on tangent neighbours the two agree). On the shared models this raised the
 *    sign agreement of estimated with mesh normals from 0.35 to 1.0 (fandisk), 0.92 to
 *    0.999 (feline), 0.79 to 0.94 (a 10k Lucy); it was lower on some sparse meshes
 *    (teapot 0.80 to 0.60): see SLIMPointCloudBenchmark.
 * 6. Global check, per component: with an area per point a_i = r_i^2 (r_i the distance
 *    to its k-th neighbour), the closure |sum a_i n_i| / sum a_i is 0 for a closed
 *    surface. When it is below ClosureTolerance and OutwardCheck is on, the sign of the
 *    flux sum a_i (p_i - c) . n_i (3 x the enclosed volume, Gauss) decides: the
 *    component is flipped when it is negative. Otherwise, with KeepExistingNormals,
 *    the majority of the given normals decides; otherwise the seed of step 5 stands.
 *
 * With KeepExistingNormals the input's point normals (active normals, else an array
 * named `Normals`) keep their directions and only get the sign of the oriented PCA
 * normal of step 5/6 (propagation runs on the PCA normals, which change smoothly across
 * sharp edges, where given normals may jump by 90 degrees and carry no sign
 * information). A given normal that is zero or not finite is replaced by the estimate.
 *
 * Normal policy (NormalSource), where the normals come from:
 * - Estimate (the default): the passes above.
 * - FromInput: the input's point normals (active normals, else an array named `Normals`;
 *   an error without them), normalised, their signs checked per ReorientInputNormals
 *   against a consistent outward orientation: the mesh's (below) when the input has
 *   polygons that can be oriented, else the passes above with KeepExistingNormals. With
 *   Detect, when at most 10% disagree the input is trusted; when at least 90% disagree
 *   and the reference is known to point outward (a closed mesh, or a component the outward
 *   check decided) they are consistently inward and all flipped; in between they count as
 *   unoriented (e.g. from PCA) and are re-oriented, with a warning, provided that lowers
 *   the share of nearly opposite normals among each point's 8 nearest neighbours;
 *   otherwise the reference is what went wrong (thin or sparse parts) and they are kept,
 *   with a warning. Always re-orients, Never takes them as they are.
 * - FromMesh: the area-weighted vertex normals of the input's polygons after
 *   vtkSLIMOrientMesh (consistent faces, closed components turned outward with
 *   OutwardCheck; an error without polygons). Vertices on non-manifold edges, or whose
 *   area vector vanishes, get the PCA normal, signed like the normals of their faces'
 *   other vertices. When the faces cannot be oriented (a non-orientable surface) the
 *   normals are estimated, with a warning.
 * - Auto: FromInput when the input has normals, else FromMesh when it has polygons, else
 *   Estimate (with a warning).
 * KeepExistingNormals applies to Estimate only.
 *
 * Output: a vtkPolyData with the kept points (double precision), their point data
 * passed, a unit, double `Normals` array set as the active normals, and one vertex cell
 * per point. Points with a non-finite coordinate or without a usable normal are removed,
 * with a warning. The result does not depend on the number of threads.
 *
 * @warning The orientation is a heuristic. Thin sheets closer together than the
 * neighbourhood size, and samplings too sparse for k neighbours to lie on one sheet,
 * mix up the two sides; raise the sampling density or lower NumberOfNeighbors.
 * @warning An open surface (a single range scan) has no inside: its overall sign comes
 * from the seed rule (+z at the top) or, with KeepExistingNormals, from the given
 * normals.
 * @warning Thread safety: RequestData uses vtkSMPTools for passes 2 and 3; the filter
 * itself is not meant to be shared between threads.
 *
 * @sa vtkSLIMOrientMesh, vtkSLIMPointCloudReader, vtkSLIMTree,
 * VTK:Filters/Points/vtkPCANormalEstimation (PCA, no consistent orientation)
 */
#ifndef vtkSLIMNormalEstimation_h
#define vtkSLIMNormalEstimation_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkSLIMCoreModule.h" // For export macro

class VTKSLIMCORE_EXPORT vtkSLIMNormalEstimation : public vtkPolyDataAlgorithm
{
public:
  static vtkSLIMNormalEstimation* New();
  vtkTypeMacro(vtkSLIMNormalEstimation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Where the normals come from (see the class description). */
  enum NormalSources
  {
    NORMALS_AUTO = 0,
    NORMALS_FROM_INPUT = 1,
    NORMALS_FROM_MESH = 2,
    NORMALS_ESTIMATE = 3
  };

  /** What to do with the signs of the input's normals (NormalSource FromInput). */
  enum InputNormalsOrientations
  {
    REORIENT_DETECT = 0,
    REORIENT_NEVER = 1,
    REORIENT_ALWAYS = 2
  };

  ///@{
  /** Normal policy. Default Estimate. */
  vtkSetClampMacro(NormalSource, int, NORMALS_AUTO, NORMALS_ESTIMATE);
  vtkGetMacro(NormalSource, int);
  void SetNormalSourceToAuto() { this->SetNormalSource(NORMALS_AUTO); }
  void SetNormalSourceToFromInput() { this->SetNormalSource(NORMALS_FROM_INPUT); }
  void SetNormalSourceToFromMesh() { this->SetNormalSource(NORMALS_FROM_MESH); }
  void SetNormalSourceToEstimate() { this->SetNormalSource(NORMALS_ESTIMATE); }
  static const char* GetNormalSourceAsString(int source);
  ///@}

  ///@{
  /** Sign handling of the input's normals. Default Detect. */
  vtkSetClampMacro(ReorientInputNormals, int, REORIENT_DETECT, REORIENT_ALWAYS);
  vtkGetMacro(ReorientInputNormals, int);
  void SetReorientInputNormalsToDetect() { this->SetReorientInputNormals(REORIENT_DETECT); }
  void SetReorientInputNormalsToNever() { this->SetReorientInputNormals(REORIENT_NEVER); }
  void SetReorientInputNormalsToAlways() { this->SetReorientInputNormals(REORIENT_ALWAYS); }
  ///@}

  ///@{
  /**
   * Number of nearest neighbours (besides the point itself) used for PCA and for the
   * orientation graph. Default 16; clamped to [3, 128], and to the number of points
   * minus one.
   */
  vtkSetClampMacro(NumberOfNeighbors, int, 3, 128);
  vtkGetMacro(NumberOfNeighbors, int);
  ///@}

  ///@{
  /**
   * Keep the directions of the input's normals and only orient them (see the class
   * description). It is an error when the input has no 3-component point normals.
   * Default off: normals are estimated and input normals are ignored.
   */
  vtkSetMacro(KeepExistingNormals, bool);
  vtkGetMacro(KeepExistingNormals, bool);
  vtkBooleanMacro(KeepExistingNormals, bool);
  ///@}

  ///@{
  /**
   * Orient the normals consistently (passes 4 to 6). Off: the PCA normals are returned
   * with arbitrary signs (or the given normals unchanged, with KeepExistingNormals).
   * Default on.
   */
  vtkSetMacro(ConsistentOrientation, bool);
  vtkGetMacro(ConsistentOrientation, bool);
  vtkBooleanMacro(ConsistentOrientation, bool);
  ///@}

  ///@{
  /**
   * Make closed components point outward by the sign of their flux (pass 6). Off: the
   * seed rule, or the majority of the given normals, decides every component. Default on.
   */
  vtkSetMacro(OutwardCheck, bool);
  vtkGetMacro(OutwardCheck, bool);
  vtkBooleanMacro(OutwardCheck, bool);
  ///@}

  /** Orientation agreement of two neighbours (see the class description). */
  enum PropagationCriteria
  {
    PROPAGATE_NORMAL_DOT = 0,
    PROPAGATE_MIRRORED_DOT = 1
  };

  ///@{
  /** Orientation agreement used in pass 5. Default MirroredDot. */
  vtkSetClampMacro(PropagationCriterion, int, PROPAGATE_NORMAL_DOT, PROPAGATE_MIRRORED_DOT);
  vtkGetMacro(PropagationCriterion, int);
  void SetPropagationCriterionToNormalDot() { this->SetPropagationCriterion(PROPAGATE_NORMAL_DOT); }
  void SetPropagationCriterionToMirroredDot()
  {
    this->SetPropagationCriterion(PROPAGATE_MIRRORED_DOT);
  }
  ///@}

  ///@{
  /**
   * Largest closure |sum a_i n_i| / sum a_i for which a component counts as closed for
   * the outward check. 0 is an exactly closed surface; a sphere with a missing cap of
   * half-angle t has (1 - cos t) / 2. Default 0.25.
   */
  vtkSetClampMacro(ClosureTolerance, double, 0.0, 1.0);
  vtkGetMacro(ClosureTolerance, double);
  ///@}

  ///@{
  /**
   * Figures of the last execution: points removed (non-finite coordinates, or no normal
   * could be found), output normals whose sign differs from the given one (with
   * KeepExistingNormals; else from the raw PCA sign), connected components, components
   * whose sign the outward check decided, and components it flipped.
   */
  vtkGetMacro(NumberOfRemovedPoints, vtkIdType);
  vtkGetMacro(NumberOfFlippedNormals, vtkIdType);
  vtkGetMacro(NumberOfComponents, vtkIdType);
  vtkGetMacro(NumberOfClosedComponents, vtkIdType);
  vtkGetMacro(NumberOfComponentsFlippedOutward, vtkIdType);
  ///@}

  ///@{
  /**
   * Figures of the normal policy's last execution: the source used (FromInput, FromMesh or
   * Estimate), whether the input's normals were re-oriented, whether normals were turned
   * outward (input normals flipped, or mesh components reversed for FromMesh), the
   * fraction of input normals whose sign disagreed with the reference (-1 when not
   * checked), mesh vertices that got an estimated normal, and the edge counts of the
   * input's polygons before repairs (0 when they were not analysed: Estimate, or input
   * normals with ReorientInputNormals Never).
   */
  vtkGetMacro(UsedNormalSource, int);
  vtkGetMacro(InputNormalsReoriented, bool);
  vtkGetMacro(NormalsFlippedOutward, bool);
  vtkGetMacro(InputNormalsDisagreement, double);
  vtkGetMacro(NumberOfEstimatedPoints, vtkIdType);
  vtkGetMacro(NumberOfBoundaryEdges, vtkIdType);
  vtkGetMacro(NumberOfNonManifoldEdges, vtkIdType);
  vtkGetMacro(NumberOfInconsistentEdges, vtkIdType);
  ///@}

protected:
  vtkSLIMNormalEstimation() = default;
  ~vtkSLIMNormalEstimation() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int NumberOfNeighbors = 16;
  bool KeepExistingNormals = false;
  bool ConsistentOrientation = true;
  bool OutwardCheck = true;
  int PropagationCriterion = PROPAGATE_MIRRORED_DOT;
  double ClosureTolerance = 0.25;
  int NormalSource = NORMALS_ESTIMATE;
  int ReorientInputNormals = REORIENT_DETECT;

  vtkIdType NumberOfRemovedPoints = 0;
  vtkIdType NumberOfFlippedNormals = 0;
  vtkIdType NumberOfComponents = 0;
  vtkIdType NumberOfClosedComponents = 0;
  vtkIdType NumberOfComponentsFlippedOutward = 0;
  int UsedNormalSource = NORMALS_ESTIMATE;
  bool InputNormalsReoriented = false;
  bool NormalsFlippedOutward = false;
  double InputNormalsDisagreement = -1.0;
  vtkIdType NumberOfEstimatedPoints = 0;
  vtkIdType NumberOfBoundaryEdges = 0;
  vtkIdType NumberOfNonManifoldEdges = 0;
  vtkIdType NumberOfInconsistentEdges = 0;

private:
  vtkSLIMNormalEstimation(const vtkSLIMNormalEstimation&) = delete;
  void operator=(const vtkSLIMNormalEstimation&) = delete;
};

#endif
