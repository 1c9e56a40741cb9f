// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMFitter
 * @brief   Fit a SLIM tree (sparse low-degree implicit) to oriented points.
 *
 * Input: a vtkPolyData whose points carry unit outward normals in a 3-component point
 * array named `Normals` (or the active normals). Output: a SLIM tree in the schema of
 * vtkSLIMTree (one root; breadth-first; every node with its own fit, so that interior
 * nodes serve as level of detail).
 *
 * The construction follows Ohtake, Belyaev, Alexa, "Sparse Low-degree Implicit
 * Surfaces with Applications to High Quality Rendering, Feature Extraction, and
 * Smoothing" (SGP 2005) and their multi-level partition of unity (MPU, SIGGRAPH 2003):
 *
 * 0. A mesh (an input with polygons or strips) is sampled on its faces too, not only at
 *    its vertices (SampleFaces, default on; vtkSLIMFitterFaces.h): large flat faces
 *    between few vertices would otherwise be unconstrained, and the fit bulges there.
 * 1. An adaptive octree over the bounding cube of the points (the bounding box made
 *    cubic and enlarged by BoundingBoxPadding on each side).
 * 2. Every cell gets a support ball centred at the cell centre with radius
 *    R = SupportFactor x cell diagonal. If the ball holds fewer than MinimumPoints
 *    points (FaceSampledMinimumPoints on coarse meshes' face samples), R grows
 *    to the distance of the MinimumPoints-th nearest point (at most 25 times): growing
 *    to exactly that radius, rather than in 1.5x steps, keeps the leaves at the
 *    sampling resolution as small, hence as accurate, as N_min allows.
 *    Cells are kept only where they hold points; balls holding more than
 *    MaximumFitPoints points are fitted to an even subset (errors still use all).
 * 3. A local polynomial is fitted by weighted least squares to the points within the
 *    blend radius 1.5 R (the radius over which vtkSLIMImplicitFunction and the renderer
 *    blend a node), with the renderer's weights w_i =
 *    vtkSLIMQuadric::BSplineWeight(|p_i - c|, 1.5 R). It minimises
 *    sum_i w_i (f(p_i)^2 + NormalWeight |P_i grad f(p_i)|^2), P_i = I - n_i n_i^T the
 *    projection on the tangent plane (the gradient must follow the normal), subject to
 *    sum_i w_i grad f(p_i) . n_i = sum_i w_i (mean normal derivative 1: f grows
 *    outward, f < 0 inside, |grad f| ~ 1 on the points). The objective is homogeneous,
 *    so a surface a quadric represents exactly (sphere, ellipsoid, cylinder) is fitted
 *    exactly: no position is traded for a unit gradient. The fit runs in a local frame
 *    (centred, scaled by the points' weighted RMS distance, rotated so that z is the
 *    mean normal), with a small rotation-invariant ridge (Regularization, on the
 *    Frobenius norm of the quadratic part) that picks the flattest quadric where planar
 *    data leave it free; the result is expressed in the schema's coordinates (local to
 *    the centre, unscaled, the authors' monomial order).
 * 4. Degree ("low-degree"): with DegreePolicy Adaptive a linear fit is kept where its
 *    error is within the tolerance (or below the quadric's), else the quadric;
 *    Linear and Quadratic force one. Where the ball's data are one oriented sheet
 *    (strong mean normal, at least MinimumPoints points), a quadric with a second sheet
 *    inside R (two roots along the normal through a grid of tangent-plane points) counts
 *    as failing the tolerance: it would render a spurious surface where there are no
 *    data, so the cell takes the plane or is refined (this removed the "dust" around the
 *    bunny's and armadillo's thin parts for about 26% more nodes on the bunny).
 * 5. The node error is the largest Taubin distance |f(p)| / |grad f(p)| over the points
 *    of the support ball |p - c| <= R (a point where grad f opposes the normal counts
 *    as an error of 1.5 R). A cell is subdivided into its octants that contain points
 *    while its error exceeds Tolerance x the bounding-box diagonal and its depth is
 *    below MaximumDepth.
 *    With StopAtDataResolution (default on) a cell whose ball had to grow is a leaf:
 *    its children would only refit the same points. Every node keeps its own fit, and
 *    its Error array entry is that error (input units).
 * 5b. Sharp features (SharpFeatures, default on; with DegreePolicy ADAPTIVE): a cell whose
 *    smooth fit misses the tolerance and whose normals form two or three clusters more than
 *    SharpAngle apart gets MPU's edge or corner function instead, a plane or quadric per cluster
 * combined by max (convex edges, both sides of a thin wall) or min (concave edges), when the
 *    normals show a real crease (not a scan's noise or a rounded ridge) and that is clearly
 *    more accurate (a cell that subdivides anyway: within the tolerance)
 *    (vtkSLIMFitterSharp.h, vtkSLIMSharpFunction.h,
 *    docs/sharp-features.md). Such nodes carry the tree's `SharpKind` and
 *    `SharpCoefficients` arrays (vtkSLIMTree).
 * 6. Optionally (ComputeBlendedError, default on) the blend of the leaves, exactly as
 *    rendered (leaves, 1.5 R, B-spline weights), is evaluated at every input point, and
 *    the RMS and largest Taubin distance are reported by GetBlendedRMSError() and
 *    GetBlendedMaximumError().
 *
 * Unlike the authors' mesh2slim (one leaf per triangle, binary merges), the tree is
 * sparse: a leaf covers many points wherever a plane or a quadric is accurate enough.
 * Measured with the 1e-3 default: the Stanford bunny (`bunny.ply`, 34,834 points after
 * merging duplicates, mesh vertex normals) gives 18,600 nodes and 13,211 leaves with an
 * RMS blended error of 2.9e-4 of the diagonal and a largest one of 3.9e-3 from its
 * vertices alone (`slim fit --no-face-samples`, 2026-12-17); with its faces sampled (1,680
 * samples on its crease triangles) 19,072 nodes and 13,525 leaves, RMS 2.7e-4, largest
 * 2.7e-3 over all 36,514 points; a 1,000,000 point bumpy sphere about 4,500 nodes.
 *
 * @warning Tolerance is the target of each local fit (step 5), not a bound on the
 * blended surface's error: the blend of overlapping leaves, and leaves left at the
 * sampling resolution where no fit meets the tolerance, can lie farther from the points
 * (the bunny above: largest blended error 2.7 to 3.9 x the tolerance). GetBlendedMaximumError()
 * reports the largest distance actually reached. Where the data cannot be fitted to the tolerance
 * (scan noise, parts thinner than the ball at the sampling resolution, e.g. ears and
 * fingers) the leaves sit at the sampling resolution and there hold a few points each.
 *
 * @warning The octree is processed level by level, the cells of a level in parallel
 * with vtkSMPTools; every cell's result depends on that cell alone and nodes are
 * numbered serially, so the output is bit-identical for any number of threads and any
 * SMP backend.
 *
 * @warning Bad input (no points, no or wrongly sized normals, non-finite coordinates,
 * zero normals, a degenerate bounding box, too few points, far points) is reported with
 * vtkErrorMacro and yields an empty output. An aborted execution (SetAbortExecute)
 * yields an empty output too.
 *
 * @warning Too few points: the input must hold at least GetMinimumNumberOfInputPoints()
 * = max(MinimumPoints, 10) points. 10 is the number of coefficients of a quadric, and a
 * support ball is meant to hold MinimumPoints points: with fewer (the default
 * MinimumPoints is 15) the fit would be a single node through a handful of points,
 * which is no surface (2 to 5 points used to give such 1-node trees silently).
 *
 * @warning Far points: a damaged coordinate (1e30, 1e38) is finite, but it makes the
 * bounding box, hence the octree and the unit of Tolerance, meaningless (a 1e38 point
 * made a 10-node tree whose error was 1.5 diagonals). So when the bounding-box diagonal
 * exceeds 1e6 times the diagonal of the box of the 1st to 99th percentiles of the
 * coordinates (per axis), the input is refused with an error naming the count of far
 * points (farther than 1000 such diagonals from that box) and the first of them. They
 * are refused, not dropped: the fitter trusts its input as it trusts the normals, and
 * silently removing points would fit another surface than the one given; at 1e6 the
 * bulk of the points would lie inside one default tolerance anyway. The percentiles
 * only leave out points when there are more than about 100, and only far points that
 * are fewer than about 1% of them.
 *
 * @warning Normals must be consistently oriented (outward). The fit trusts them: f < 0
 * inside follows from them.
 *
 * @warning A child's ball is not always inside its parent's (grown balls), and a child
 * can have a larger error than its parent (its smaller ball may hold fewer, harder
 * points); the tree format allows both (readers of .slim2t warn).
 *
 * @sa vtkSLIMTree vtkSLIMQuadric vtkSLIMNode
 */
#ifndef vtkSLIMFitter_h
#define vtkSLIMFitter_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkSLIMCoreModule.h" // For export macro

#include <string> // for std::string

class VTKSLIMCORE_EXPORT vtkSLIMFitter : public vtkPolyDataAlgorithm
{
public:
  static vtkSLIMFitter* New();
  vtkTypeMacro(vtkSLIMFitter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Polynomial degrees the fitter may use for a node. */
  enum DegreePolicies
  {
    ADAPTIVE = 0, ///< linear where accurate enough, else quadratic (SLIM's "low degree")
    LINEAR = 1,   ///< planes only
    QUADRATIC = 2 ///< quadrics only
  };

  ///@{
  /**
   * Approximation tolerance epsilon, relative to the diagonal of the points' bounding
   * box: a node is subdivided while its error exceeds Tolerance x diagonal. Default
   * 1e-3 (the order of the paper's models); 1e-4 for close fits of smooth data.
   */
  vtkSetClampMacro(Tolerance, double, 1e-9, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /** Deepest octree level (the root is level 0). Default 12, at most 20. */
  vtkSetClampMacro(MaximumDepth, int, 0, 20);
  vtkGetMacro(MaximumDepth, int);
  ///@}

  ///@{
  /**
   * N_min: a support ball grows (1.5x steps) until it holds at least this many points.
   * Default 15. The input must hold at least max(MinimumPoints, 10) points.
   */
  vtkSetClampMacro(MinimumPoints, int, 1, 100000);
  vtkGetMacro(MinimumPoints, int);
  ///@}

  ///@{
  /**
   * N_min of the fit of a coarse mesh, used instead of MinimumPoints when the face samples
   * (SampleFaces) beyond the one every crease face gets are at least a quarter of the
   * fitted points. Default 8. Such samples lie exactly on the mesh's faces, with no scan
   * noise for 15 points to average, and on coarse CAD meshes balls grown to 15 of them
   * span small steps of the part (both treads and the riser in one ball, which neither a
   * quadric nor a sharp node fits). Dense meshes keep MinimumPoints: their triangles are
   * smaller than the spacing and get no sample but the crease faces' one. Measured
   * (2026-12-17, docs/sharp-features.md, "Featuretype's q99"): 54-80% of the fitted points
   * on block, casting and featuretype; 0-9% on fandisk, counter, bunny.ply and
   * xyzrgb_dragon.obj, whose trees are unchanged. 8 takes casting's rendered q99 (default
   * blend, 512x512) from 0.42% to 0.13% of the diagonal and featuretype's from 0.76% to
   * 0.50%, for 7-12% more nodes and the same fit time; 10 and 6 did worse on one of them.
   * The fit's value is UsedMinimumPoints.
   */
  vtkSetClampMacro(FaceSampledMinimumPoints, int, 1, 100000);
  vtkGetMacro(FaceSampledMinimumPoints, int);
  ///@}

  /**
   * The fewest input points the fitter takes: max(MinimumPoints, 10), 10 being the
   * number of coefficients of a quadric. Fewer give an error and an empty output.
   */
  vtkIdType GetMinimumNumberOfInputPoints() const;

  ///@{
  /**
   * Largest number of points a node's polynomial is fitted to: a ball holding more
   * (coarse levels of large inputs) is fitted to an evenly strided subset of them, with
   * weights scaled to match; its error is still measured on every point. Default 4096.
   */
  vtkSetClampMacro(MaximumFitPoints, vtkIdType, 64, VTK_ID_MAX);
  vtkGetMacro(MaximumFitPoints, vtkIdType);
  ///@}

  ///@{
  /**
   * alpha: the initial support radius of a cell is alpha x the cell's diagonal. It must
   * exceed 1/2 for the balls to cover their cells. Default 0.75, as in MPU.
   */
  vtkSetClampMacro(SupportFactor, double, 0.5, 4.0);
  vtkGetMacro(SupportFactor, double);
  ///@}

  ///@{
  /** Degrees the fitter may use (see DegreePolicies). Default ADAPTIVE. */
  vtkSetClampMacro(DegreePolicy, int, ADAPTIVE, QUADRATIC);
  vtkGetMacro(DegreePolicy, int);
  void SetDegreePolicyToAdaptive() { this->SetDegreePolicy(ADAPTIVE); }
  void SetDegreePolicyToLinear() { this->SetDegreePolicy(LINEAR); }
  void SetDegreePolicyToQuadratic() { this->SetDegreePolicy(QUADRATIC); }
  const char* GetDegreePolicyAsString();
  ///@}

  ///@{
  /**
   * Weight of the normal term |P grad f(p)|^2 (the gradient's component across the
   * normal) against the value term f(p)^2, both in the node's frame scaled to unit RMS
   * radius. Larger values follow the normals more closely, smaller ones the positions.
   * Default 0.1.
   */
  vtkSetClampMacro(NormalWeight, double, 1e-6, 1e3);
  vtkGetMacro(NormalWeight, double);
  ///@}

  ///@{
  /**
   * Ridge on the Frobenius norm of a quadric's second-order part, relative to the sum
   * of the weights, in the node's frame. It only matters where the data leave a
   * direction undetermined (planar patches). Default 1e-6.
   */
  vtkSetClampMacro(Regularization, double, 0.0, 1.0);
  vtkGetMacro(Regularization, double);
  ///@}

  ///@{
  /**
   * Padding of the bounding cube on each side, relative to its largest extent.
   * Default 0.05.
   */
  vtkSetClampMacro(BoundingBoxPadding, double, 0.0, 1.0);
  vtkGetMacro(BoundingBoxPadding, double);
  ///@}

  ///@{
  /**
   * Make a cell a leaf when its support ball had to grow to hold MinimumPoints points
   * (its children would refit the same points at a finer level). Default on. Off is
   * MPU's rule, subdividing until the error or MaximumDepth stops it: slightly more
   * accurate at the sampling resolution, but with long chains of single children that
   * share nearly the same ball (e.g. 4.6 times more nodes than leaves on a scan).
   */
  vtkSetMacro(StopAtDataResolution, bool);
  vtkGetMacro(StopAtDataResolution, bool);
  vtkBooleanMacro(StopAtDataResolution, bool);
  ///@}

  ///@{
  /**
   * Fit sharp edges, corners and thin walls with min/max combinations of two or three
   * functions (step 5b of the class description), with DegreePolicy ADAPTIVE only (the
   * forced policies keep every node one plane or one quadric). Default on: the GPU
   * mapper, the CPU reference (vtkSLIMRayCaster), vtkSLIMImplicitFunction,
   * vtkSLIMPolygonizer and the .vtp format evaluate and hold sharp nodes. The authors'
   * formats (.slim2t, .slim2) cannot hold them: turn it off (SharpFeaturesOff(), `slim fit
   * --no-sharp`) for a tree meant for them, or for the smooth fits of before
   * (docs/sharp-features.md).
   */
  vtkSetMacro(SharpFeatures, bool);
  vtkGetMacro(SharpFeatures, bool);
  vtkBooleanMacro(SharpFeatures, bool);
  ///@}

  ///@{
  /**
   * Crease angle in degrees: normals of a cell must form clusters at least this far
   * apart for a sharp fit. Default 25.
   */
  vtkSetClampMacro(SharpAngle, double, 1.0, 179.0);
  vtkGetMacro(SharpAngle, double);
  ///@}

  ///@{
  /**
   * Preview the sharp attempt of a large cell that subdivides anyway (more than 512
   * points in its support): such a cell keeps a sharp fit only where it meets the
   * tolerance, which the coarse levels' cells almost never do, so the attempt first runs
   * on an even subset of 256 of its points and goes on to every point only when that
   * passes. Default on: 8-19% less CPU time for `slim fit` on the shared CAD parts and
   * scans, with the same accuracy (docs/sharp-features.md, "Fit time"); off is the
   * attempt on every point, as before, for comparison (TestSLIMFitterFaceSamples).
   */
  vtkSetMacro(SharpPreview, bool);
  vtkGetMacro(SharpPreview, bool);
  vtkBooleanMacro(SharpPreview, bool);
  ///@}

  ///@{
  /**
   * Fit points on a mesh's faces too, not only its vertices (step 0 of the class
   * description): when the input has polygons or strips, about 2 area /
   * FaceSampleSpacing^2 points are added inside each triangle (vtkPolyDataPointSampler,
   * random mode with its own seed: area-weighted and the same at every run), with the
   * interpolated vertex normals on smooth triangles and the face normal on crease
   * triangles (a corner normal more than SharpAngle from the face normal); smooth
   * triangles under FaceSampleSpacing^2 / 2 (dense scans) get none (vtkSLIMFitterFaces.h).
   * Default on; inputs without faces (point clouds, vertex cells) are unaffected. The
   * errors and the tolerance report count those points too.
   */
  vtkSetMacro(SampleFaces, bool);
  vtkGetMacro(SampleFaces, bool);
  vtkBooleanMacro(SampleFaces, bool);
  ///@}

  ///@{
  /**
   * Spacing of the face samples relative to the bounding-box diagonal; 0 (the default)
   * takes 0.5 sqrt(Tolerance), 1.6% of the diagonal at the default tolerance 1e-3. The
   * square root follows the leaves: where the curvature kappa sets a leaf's error, its
   * radius is about sqrt(2 Tolerance / kappa). The factor 0.5 was chosen by measurement
   * (TestSLIMFitterFaceSamples, 2026-12-17: 1, 1.5 and 2 times this spacing gave block's
   * q99 distance 0.39%, 0.57% and 0.79% of the diagonal for about 8, 4.6 and 3.3 times its
   * vertices' point count).
   */
  vtkSetClampMacro(FaceSampleSpacing, double, 0.0, 1.0);
  vtkGetMacro(FaceSampleSpacing, double);
  ///@}

  ///@{
  /**
   * Most face samples: when the spacing would give more, it grows until it does not
   * (deterministically; checked on the faces' area before sampling, so that a tiny
   * spacing cannot exhaust memory). The random sampler gives every crease triangle at
   * least one point: where those alone exceed the bound, no face samples are added.
   * Default 1,000,000.
   */
  vtkSetClampMacro(MaximumFaceSamples, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaximumFaceSamples, vtkIdType);
  ///@}

  ///@{
  /**
   * Evaluate the rendered blend of the leaves at every input point after the fit and
   * record its RMS and largest Taubin distance. Default on.
   */
  vtkSetMacro(ComputeBlendedError, bool);
  vtkGetMacro(ComputeBlendedError, bool);
  vtkBooleanMacro(ComputeBlendedError, bool);
  ///@}

  ///@{
  /**
   * Results of the last execution. Errors are Taubin distances |F| / |grad F| of the
   * leaves' blend F at the input points, in input units (0 unless
   * ComputeBlendedError); BlendedUncoveredPoints counts points no leaf covers (expected
   * 0). The bounding-box diagonal is the unit of Tolerance.
   */
  vtkGetMacro(BlendedRMSError, double);
  vtkGetMacro(BlendedMaximumError, double);
  vtkGetMacro(BlendedUncoveredPoints, vtkIdType);
  vtkGetMacro(BlendedPointsAboveTolerance, vtkIdType);
  vtkGetVector3Macro(BlendedWorstPoint, double);
  ///@}

  ///@{
  /**
   * Where and why the blend misses the tolerance: the number of input points whose
   * blended distance exceeds Tolerance x diagonal, the point of the largest one, and a
   * one-line diagnosis from the leaves over it (empty before an execution).
   */
  const char* GetBlendedWorstPointCause() const { return this->BlendedWorstPointCause.c_str(); }
  vtkGetMacro(BoundingBoxDiagonal, double);
  ///@}

  ///@{
  /**
   * Face samples of the last execution (SampleFaces): how many points were added to the
   * input's, the spacing used (input units; larger than asked when MaximumFaceSamples
   * bound it), and how many faces were sampled with their face normal. All points fitted:
   * the input's plus the face samples.
   */
  vtkGetMacro(NumberOfFaceSamples, vtkIdType);
  vtkGetMacro(UsedFaceSampleSpacing, double);
  vtkGetMacro(NumberOfCreaseFaces, vtkIdType);
  vtkGetMacro(NumberOfFittedPoints, vtkIdType);
  ///@}

  /**
   * N_min of the last execution: FaceSampledMinimumPoints where the mesh was coarse (see
   * there), else MinimumPoints (0 before an execution).
   */
  vtkGetMacro(UsedMinimumPoints, int);

  ///@{
  /** Sizes of the last tree. */
  vtkGetMacro(NumberOfNodes, vtkIdType);
  vtkGetMacro(NumberOfLeaves, vtkIdType);
  vtkGetMacro(NumberOfLinearLeaves, vtkIdType);
  vtkGetMacro(NumberOfSharpNodes, vtkIdType);
  vtkGetMacro(NumberOfSharpLeaves, vtkIdType);
  vtkGetMacro(Depth, int);
  ///@}

protected:
  vtkSLIMFitter();
  ~vtkSLIMFitter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Tolerance = 1e-3;
  int MaximumDepth = 12;
  int MinimumPoints = 15;
  int FaceSampledMinimumPoints = 8;
  vtkIdType MaximumFitPoints = 4096;
  double SupportFactor = 0.75;
  int DegreePolicy = ADAPTIVE;
  double NormalWeight = 0.1;
  double Regularization = 1e-6;
  double BoundingBoxPadding = 0.05;
  bool StopAtDataResolution = true;
  bool ComputeBlendedError = true;
  bool SharpFeatures = true;
  double SharpAngle = 25.0;
  bool SharpPreview = true;
  bool SampleFaces = true;
  double FaceSampleSpacing = 0.0;
  vtkIdType MaximumFaceSamples = 1000000;

  double BlendedRMSError = 0.0;
  double BlendedMaximumError = 0.0;
  vtkIdType BlendedUncoveredPoints = 0;
  vtkIdType BlendedPointsAboveTolerance = 0;
  double BlendedWorstPoint[3] = { 0, 0, 0 };
  std::string BlendedWorstPointCause;
  double BoundingBoxDiagonal = 0.0;
  vtkIdType NumberOfFaceSamples = 0;
  double UsedFaceSampleSpacing = 0.0;
  vtkIdType NumberOfCreaseFaces = 0;
  vtkIdType NumberOfFittedPoints = 0;
  int UsedMinimumPoints = 0;
  vtkIdType NumberOfNodes = 0;
  vtkIdType NumberOfLeaves = 0;
  vtkIdType NumberOfLinearLeaves = 0;
  vtkIdType NumberOfSharpNodes = 0;
  vtkIdType NumberOfSharpLeaves = 0;
  int Depth = 0;

private:
  vtkSLIMFitter(const vtkSLIMFitter&) = delete;
  void operator=(const vtkSLIMFitter&) = delete;

  void ResetResults();
};

#endif
