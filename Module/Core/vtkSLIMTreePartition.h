// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMTreePartition
 * @brief   Splits a SLIM tree into spatial pieces with ghost nodes, for distributed rendering.
 *
 * Compute() gives each leaf a weight (BalanceMode: 1 per leaf; its support's area R^2; or
 * the fragments vtkSLIMMapper's billboards of it cover under a perspective camera at
 * ViewPoint: the projected areas r^2 / (d^2 - r^2) of its support sphere (pass 1, r = R) and
 * of its blend sphere (pass 2, r = GhostRadiusFactor R), each left out where the mapper
 * culls it as facing away, for an oriented tree), cuts the tree into subtrees ("units") of at
 * most 1/(16 N) of its leaves and of its weight each (1/(64 N) when weighted; a node with more
 * is replaced by its children), then bisects space recursively, so that each of the N pieces
 * gets a box of space and the units whose leaf centroid lies in it. The boxes tile space (the
 * outer ones reach to infinity).
 *
 * BALANCE_LEAVES: a k-d split along the longest extent of the units' leaf centroids, at the
 * plane between two units that best divides the leaf count in the ratio of the pieces on
 * either side. Weighted modes: the plane (any axis, either share of an odd count) that best
 * balances both the leaves and the weight each side holds, its ghosts included (the larger of
 * the two misses); the first two bisections are searched over all such choices, each whole
 * partition measured with its ghosts, and from a view point the boxes may lie in a frame
 * whose third axis is the view direction (GetRegionFrame()), whichever balances better: the
 * leaves a piece draws and the fragments it shades are then balanced both.
 *
 * ExtractPiece() returns a valid tree for one piece: its own units' nodes, plus, as ghosts,
 * every leaf of another piece whose blend sphere (GhostRadiusFactor x its support radius)
 * reaches into the piece's box grown by a margin (1e-3 of the surface's diagonal, so that a
 * renderer that clips to the box grown by that margin never cuts a gap between pieces), plus the
 * ancestors that connect those to their roots. With GhostRadiusFactor at least the mapper's
 * BlendRadiusFactor, every leaf that can take part in the blend at a point of the box, or whose
 * quadric can be the nearest hit there, is in the piece: with the LEAVES cut, the piece's surface
 * inside its box is the whole tree's, node for node. (Coarser cuts are exact for the nodes the
 * piece holds; an internal node of another piece none of whose leaves reaches the box is left out.)
 * Outside its box a piece's blend lacks neighbours: a renderer clips each piece's surface to its
 * box (vtkSLIMRegionClip in the ParaView plugin) before depth compositing.
 *
 * The piece carries point arrays `SLIMGhost` (unsigned char: OWNED, GHOST, or ANCESTOR for a
 * node above the units, kept only to connect the tree), `SLIMOriginalId` (vtkIdType, the node
 * in the whole tree), every other point array of the input, and field arrays
 * `SLIMRegionBounds` (6 doubles: the box, +-VTK_DOUBLE_MAX for the open sides),
 * `SLIMRegionFrame` (9 doubles: the rows of the frame the box is in, see GetRegionFrame()),
 * `SLIMRegionMargin` (double: the margin), `SLIMPiece`
 * and `SLIMNumberOfPieces` (int) and `SLIMGhostRadiusFactor` (double).
 *
 * @sa vtkSLIMTree vtkSLIMMapper
 */
#ifndef vtkSLIMTreePartition_h
#define vtkSLIMTreePartition_h

#include "vtkObject.h"
#include "vtkSLIMCoreModule.h" // For export macro
#include "vtkSmartPointer.h"   // For ExtractPiece's return

#include <array>  // for the region boxes
#include <string> // for the error message
#include <vector> // for ivars

class vtkPolyData;
struct vtkSLIMNode;

class VTKSLIMCORE_EXPORT vtkSLIMTreePartition : public vtkObject
{
public:
  static vtkSLIMTreePartition* New();
  vtkTypeMacro(vtkSLIMTreePartition, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Values of the `SLIMGhost` array. */
  enum GhostTypes
  {
    OWNED = 0,
    GHOST = 1,
    ANCESTOR = 2
  };

  static const char* GhostArrayName() { return "SLIMGhost"; }
  static const char* OriginalIdArrayName() { return "SLIMOriginalId"; }
  static const char* RegionBoundsArrayName() { return "SLIMRegionBounds"; }
  static const char* RegionMarginArrayName() { return "SLIMRegionMargin"; }
  static const char* RegionFrameArrayName() { return "SLIMRegionFrame"; }
  static const char* PieceArrayName() { return "SLIMPiece"; }
  static const char* NumberOfPiecesArrayName() { return "SLIMNumberOfPieces"; }
  static const char* GhostRadiusFactorArrayName() { return "SLIMGhostRadiusFactor"; }

  ///@{
  /** Number of pieces (default 1). */
  vtkSetClampMacro(NumberOfPieces, int, 1, 65536);
  vtkGetMacro(NumberOfPieces, int);
  ///@}

  /** How Compute() weighs the leaves it balances (see the class comment). */
  enum BalanceModes
  {
    BALANCE_LEAVES = 0,
    BALANCE_SUPPORT_AREA = 1,
    BALANCE_VIEW_FOOTPRINT = 2
  };

  ///@{
  /** The weight of a leaf (BalanceModes, default BALANCE_LEAVES). */
  vtkSetClampMacro(BalanceMode, int, BALANCE_LEAVES, BALANCE_VIEW_FOOTPRINT);
  vtkGetMacro(BalanceMode, int);
  ///@}

  ///@{
  /**
   * The camera position BALANCE_VIEW_FOOTPRINT weighs the leaves from (default the origin).
   * Leaves nearer it than a 1000th of the surface's diagonal weigh as at that distance.
   */
  vtkSetVector3Macro(ViewPoint, double);
  vtkGetVector3Macro(ViewPoint, double);
  ///@}

  ///@{
  /**
   * Reach of a node for the ghost test, in support radii (default 1.5, vtkSLIMMapper's
   * default BlendRadiusFactor; it must be at least the BlendRadiusFactor the pieces are
   * drawn with).
   */
  vtkSetClampMacro(GhostRadiusFactor, double, 1.0, 10.0);
  vtkGetMacro(GhostRadiusFactor, double);
  ///@}

  /**
   * Partition a tree. Returns false, with the reason in GetErrorMessage(), for an invalid
   * tree (vtkSLIMTree::Check) or more pieces than leaves.
   */
  bool Compute(vtkPolyData* tree);

  /** The error of the last Compute(), empty when it succeeded. */
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

  /**
   * The box of a piece after Compute() (xmin, xmax, ymin, ymax, zmin, zmax), in the
   * coordinates of the region frame.
   */
  void GetRegionBounds(int piece, double bounds[6]) const;

  /**
   * The frame the boxes are in after Compute(): three orthonormal rows (u, v, w); a point p
   * has box coordinates (u.p, v.p, w.p). The identity but for BALANCE_VIEW_FOOTPRINT, which
   * also tries the frame whose w is the view direction (planes splitting the screen) and
   * keeps the better balanced.
   */
  void GetRegionFrame(double frame[9]) const;

  /** Leaves a piece owns after Compute(). */
  vtkIdType GetNumberOfOwnedLeaves(int piece) const;

  /** The weight (BalanceMode) of the leaves a piece owns after Compute(). */
  double GetOwnedWeight(int piece) const;

  ///@{
  /**
   * The leaves a piece holds after Compute(), its ghost leaves included (what it draws with
   * the LEAVES cut), and their weight: the weighted modes balance these.
   */
  vtkIdType GetNumberOfHeldLeaves(int piece) const;
  double GetHeldWeight(int piece) const;
  ///@}

  /** The piece that owns a node, -1 for a node above the units (after Compute()). */
  int GetOwner(vtkIdType node) const;

  /**
   * The tree of one piece of the last Compute() (see the class comment); `tree` must be the
   * tree given to Compute(). nullptr for a piece out of range or before Compute().
   */
  vtkSmartPointer<vtkPolyData> ExtractPiece(vtkPolyData* tree, int piece) const;

protected:
  vtkSLIMTreePartition();
  ~vtkSLIMTreePartition() override;

  int NumberOfPieces = 1;
  double GhostRadiusFactor = 1.5;
  int BalanceMode = BALANCE_LEAVES;
  double ViewPoint[3] = { 0.0, 0.0, 0.0 };

private:
  vtkSLIMTreePartition(const vtkSLIMTreePartition&) = delete;
  void operator=(const vtkSLIMTreePartition&) = delete;

  double LeafWeight(const vtkSLIMNode& node, bool oriented) const; // BalanceMode's

  std::string ErrorMessage;
  std::vector<int> Owner;                   // per node: owning piece, -1 above the units
  std::vector<std::array<double, 6>> Boxes; // per piece
  std::vector<vtkIdType> OwnedLeaves;       // per piece
  std::vector<double> OwnedWeight;          // per piece
  std::vector<vtkIdType> HeldLeaves;        // per piece, ghosts included
  std::vector<double> HeldWeight;           // per piece, ghosts included
  vtkIdType NumberOfNodes = 0;
  double Margin = 0.0;   // the ghost test's and the clip's growth of the boxes
  double NearView = 0.0; // BALANCE_VIEW_FOOTPRINT's least distance
  std::array<double, 9> Frame = { 1, 0, 0, 0, 1, 0, 0, 0, 1 }; // rows: the boxes' axes
};

#endif
