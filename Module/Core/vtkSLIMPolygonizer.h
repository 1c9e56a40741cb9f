// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMPolygonizer
 * @brief   Watertight triangle mesh of a SLIM surface: sparse marching cubes of the cells
 *          the surface crosses, gated as the mapper gates its blend.
 *
 * Input port 0 is a SLIM tree (vtkPolyData, vtkSLIMTree schema), as vtkSLIMMapper and
 * vtkSLIMRayCaster take it; the output is a vtkPolyData of triangles with float points
 * and unit float point normals `Normals` (the active normals), the normalized blended
 * gradient sum w_i grad f_i / sum w_i at each vertex (the normal the mapper shades with).
 * Node selection and blend radius are those of the internal vtkSLIMImplicitFunction
 * (GetImplicitFunction()); by default the leaves, blended with 1.5 R.
 *
 * Resolution (ResolutionMode): NumberOfCellsAcrossDiagonal cells across the diagonal
 * of the box of the selected nodes' support spheres (radius R; for the leaves that is
 * vtkSLIMTree::GetSurfaceBounds()), an absolute VoxelSize, or a RelativeVoxelSize times
 * that diagonal. The grid is cubic, anchored at the box of the blend spheres.
 *
 * Algorithm (every pass but the merge and the trace's bookkeeping is threaded with
 * vtkSMPTools):
 *  1. Blocks: the grid is cut into blocks of 8^3 cells; the blocks whose box meets the blend
 * sphere of some selected node are listed (sorted, unique). F is defined only there (the weight
 * sum is 0 elsewhere); the list bounds the memory (see below).
 *  2. Cells. With the gate (the default), the cells the surface crosses are traced: each
 *     node's own zero set near its centre (Newton steps on its function, sharp nodes
 *     included) is moved onto F = 0 by two steps along the blended gradient; the cell
 *     there starts the trace, which grows wave by wave through the faces of crossed cells
 *     where F changes sign, so only the corners of the crossed cells and their neighbours
 *     are sampled (seeds within a cell of the cells traced so far are skipped). A sheet
 *     of F with no node's own surface on it is never reached; the gate would remove it
 *     anyway. Without the gate, every cell of the listed blocks is sampled (F at each
 *     block's 9^3 points), which keeps those sheets. Either way, VTK's marching cubes case
 *     table (vtkMarchingCubesTriangleCases, the table of vtkMarchingCubes) runs on every
 *     cell with a corner inside some blend sphere. A corner outside every blend sphere
 *     takes the value of the nearest node's function (as vtkSLIMImplicitFunction's
 *     OUTSIDE_NEAREST_NODE), so a coarse cell that reaches out of the thin shell of
 *     supports still closes the surface. A triangle corner is named by its global grid
 *     edge (point index and axis, one 64-bit key), so neighbouring cells name their
 *     shared edges alike and compute them from the same samples.
 *  3. Merge: the edge keys are sorted and made unique (a sparse edge-vertex table), which
 *     gives shared vertices between cells: the mesh has no duplicated vertex and no crack,
 *     by construction rather than by a tolerance-based point merge afterwards.
 *     (vtkFlyingEdges3D per block followed by vtkStaticCleanPolyData would need a merge
 *     tolerance; one vtkFlyingEdges3D over a vtkImageData of the box is the dense sampling
 *     this avoids.)
 *  4. Vertices: the nodes whose blend sphere holds a vertex come from the node list of
 *     its edge's block (with the gate: the traced route gathers, once per sampled block,
 *     the nodes whose sphere meets the block, and its samples scan that short list
 *     instead of querying the spatial index), else from one index query; from them,
 *     Newton steps along the edge on the exact derivative of F (kept in the edge's
 *     bracket, regula falsi with the Illinois rule otherwise) until a step is below 1e-3
 *     voxel, the normal, and the proximity gate. Only vertices where the blend
 *     is defined (some blend sphere holds them) and that pass the gate are drawn;
 *     triangles with another vertex are dropped, with the vertices only they used.
 *
 * Sharp nodes (edge and corner functions, vtkSLIMSharpFunction.h) are evaluated with their
 * combined function everywhere: samples, Newton steps, normals (the gradient of the active
 * function, so creases stay crisp in the normals) and the gate (vtkSLIMSharp::IntersectRay).
 *
 * Proximity gate (ProximityGate, on by default): the mapper draws a pixel only where its
 * first pass hits some node's own zero set inside that node's support sphere, and its
 * second pass blends, with the weights at that hit P, the own hits of the nodes whose
 * blend sphere holds P, each only within ProximityFactor x R of P (vtkSLIMMapper's blend
 * pass, slimRootNear with the gate slimProximity * R; ProximityFactor is 1 by default
 * there and here). The polygonizer runs those two passes for the ray along the vertex
 * normal n (facing hits only for an oriented tree): a vertex x passes when x lies in some
 * node's support sphere, some node has its own zero set inside its support sphere within
 * ProximityFactor x R of x along n (the hit P nearest x), and the blend of hits around P
 * comes back to within half that reach of x. Where the surface is fitted, every vertex
 * passes. The gate removes the sheets where F crosses 0 away from the nodes' own
 * surfaces: near the rim of the supports, two quadrics extrapolated beyond their data
 * blend to 0 where neither has its own surface, and the mapper draws nothing there.
 *
 * Memory: before anything is allocated, an upper bound of the block list (the sum over
 * the nodes of the blocks their sphere's box covers) and then, from the listed blocks,
 * an estimate of the mesh (8^2 x 3 triangles per block, with their keys and vertices)
 * are compared with MaximumMemory; above it the filter refuses with one error line. The
 * trace also stops and refuses if the blocks it touched and the cells it found pass it.
 *
 * Progress is reported while the blocks are processed (UpdateProgress), and an abort
 * request (SetAbortExecute) stops the execution with an empty output.
 *
 * @warning An empty or invalid tree, no selected node, or a resolution beyond the
 * limits (more than 2^20 cells along an axis, or the memory estimate above
 * MaximumMemory) is reported with one vtkErrorMacro; the output is then empty and
 * GetErrorMessage() returns the same line (empty after a successful run).
 *
 * @sa vtkSLIMImplicitFunction vtkSLIMMapper vtkSLIMRayCaster vtkMarchingCubes
 */
#ifndef vtkSLIMPolygonizer_h
#define vtkSLIMPolygonizer_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkSLIMCoreModule.h" // For export macro

#include <string> // for std::string

class vtkSLIMImplicitFunction;

class VTKSLIMCORE_EXPORT vtkSLIMPolygonizer : public vtkPolyDataAlgorithm
{
public:
  static vtkSLIMPolygonizer* New();
  vtkTypeMacro(vtkSLIMPolygonizer, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** How the voxel size is given. */
  enum ResolutionModes
  {
    CELLS_ACROSS_DIAGONAL = 0, ///< NumberOfCellsAcrossDiagonal
    VOXEL_SIZE = 1,            ///< VoxelSize, absolute
    RELATIVE_VOXEL_SIZE = 2    ///< RelativeVoxelSize x the diagonal
  };

  ///@{
  /** Resolution mode, CELLS_ACROSS_DIAGONAL by default. The setters below select it. */
  vtkSetClampMacro(ResolutionMode, int, CELLS_ACROSS_DIAGONAL, RELATIVE_VOXEL_SIZE);
  vtkGetMacro(ResolutionMode, int);
  ///@}

  ///@{
  /**
   * Cells across the diagonal (at least 1; default 128). Setting it selects
   * CELLS_ACROSS_DIAGONAL.
   */
  void SetNumberOfCellsAcrossDiagonal(double cells);
  vtkGetMacro(NumberOfCellsAcrossDiagonal, double);
  ///@}

  ///@{
  /** Absolute voxel size (> 0). Setting it selects VOXEL_SIZE. Default 0 (unset). */
  void SetVoxelSize(double size);
  vtkGetMacro(VoxelSize, double);
  ///@}

  ///@{
  /** Voxel size over the diagonal (> 0). Setting it selects RELATIVE_VOXEL_SIZE. */
  void SetRelativeVoxelSize(double fraction);
  vtkGetMacro(RelativeVoxelSize, double);
  ///@}

  ///@{
  /** The proximity gate (see the class description). On by default. */
  vtkSetMacro(ProximityGate, bool);
  vtkGetMacro(ProximityGate, bool);
  vtkBooleanMacro(ProximityGate, bool);
  ///@}

  ///@{
  /** Gate distance in units of R, as vtkSLIMMapper::ProximityFactor. Default 1. */
  vtkSetClampMacro(ProximityFactor, double, 0.0, 100.0);
  vtkGetMacro(ProximityFactor, double);
  ///@}

  ///@{
  /** Memory the execution may use, in MiB (see the class description). Default 4096. */
  vtkSetClampMacro(MaximumMemory, double, 1.0, 1e9);
  vtkGetMacro(MaximumMemory, double);
  ///@}

  ///@{
  /** The implicit function (node selection, blend radius). Never null. */
  virtual void SetImplicitFunction(vtkSLIMImplicitFunction*);
  vtkGetObjectMacro(ImplicitFunction, vtkSLIMImplicitFunction);
  ///@}

  ///@{
  /**
   * Figures of the last execution: voxel size, grid cells along x, y, z, blocks
   * sampled (listed without the gate, touched by the trace with it), grid points
   * evaluated, triangles dropped by the gate, the memory estimate
   * (bytes) the execution was checked against.
   */
  vtkGetMacro(LastVoxelSize, double);
  vtkGetVector3Macro(LastGridCells, vtkIdType);
  vtkGetMacro(LastNumberOfBlocks, vtkIdType);
  vtkGetMacro(LastNumberOfSamples, vtkIdType);
  vtkGetMacro(LastNumberOfGatedTriangles, vtkIdType);
  vtkGetMacro(LastMemoryEstimate, double);
  ///@}

  /** The error of the last execution (one line), empty when it succeeded. */
  const char* GetErrorMessage() const { return this->ErrorMessage.c_str(); }

  /** Includes the implicit function's modification time. */
  vtkMTimeType GetMTime() override;

protected:
  vtkSLIMPolygonizer();
  ~vtkSLIMPolygonizer() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int ResolutionMode = CELLS_ACROSS_DIAGONAL;
  double NumberOfCellsAcrossDiagonal = 128.0;
  double VoxelSize = 0.0;
  double RelativeVoxelSize = 1.0 / 128.0;
  bool ProximityGate = true;
  double ProximityFactor = 1.0;
  double MaximumMemory = 4096.0;
  vtkSLIMImplicitFunction* ImplicitFunction = nullptr;

  double LastVoxelSize = 0.0;
  vtkIdType LastGridCells[3] = { 0, 0, 0 };
  vtkIdType LastNumberOfBlocks = 0;
  vtkIdType LastNumberOfSamples = 0;
  vtkIdType LastNumberOfGatedTriangles = 0;
  double LastMemoryEstimate = 0.0;
  std::string ErrorMessage;

private:
  vtkSLIMPolygonizer(const vtkSLIMPolygonizer&) = delete;
  void operator=(const vtkSLIMPolygonizer&) = delete;

  /// Record `message` as the error of this execution and report it.
  void Fail(const std::string& message);
};

#endif
