// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMTree
 * @brief   Schema, validation and construction of SLIM trees stored in vtkPolyData.
 *
 * A SLIM tree (Ohtake, Belyaev, Alexa, "Sparse Low-degree Implicits", SGP 2005) is a
 * vtkPolyData with one point and one vertex cell per node; the point is the centre of
 * the node's support sphere. Point-data arrays:
 *
 * | array          | comp. | type      | meaning                                   |
 * |----------------|-------|-----------|-------------------------------------------|
 * | `Radius`       | 1     | double    | support radius R > 0                      |
 * | `Coefficients` | 10    | double    | a0..a9 of f (below), local to the centre  |
 * | `Parent`       | 1     | vtkIdType | parent node id, -1 for a root             |
 * | `Level`        | 1     | int       | depth, 0 for roots                        |
 * | `FirstChild`   | 1     | vtkIdType | id of the first child, -1 for a leaf      |
 * | `ChildCount`   | 1     | int       | number of children (contiguous ids)       |
 * | `Error`        | 1     | double    | fitting error of the node (0 if unknown)  |
 *
 * with f = a0x^2+a1y^2+a2z^2+a3xy+a4yz+a5zx+a6x+a7y+a8z+a9.
 *
 * Optional, both or neither (sharp nodes, vtkSLIMSharpFunction.h; written only when some
 * node is sharp), in a compact layout: a kind per node, extra quadrics for sharp nodes only.
 *
 * | array               | where      | comp. | type   | tuples and meaning                 |
 * |---------------------|------------|-------|--------|------------------------------------|
 * | `SharpKind`         | point data | 1     | int    | per node; 0: one quadric; else     |
 * |                     |            |       |        | min/max of 2 or 3                  |
 * | `SharpCoefficients` | field data | 20    | double | one per sharp node, in node order: |
 * |                     |            |       |        | the second and third quadrics      |
 *
 * The k-th node with SharpKind != 0 owns row k of SharpCoefficients (GetSharpRows()). Files
 * of the older dense layout (SharpCoefficients as a 20-component point-data array, zeros for
 * smooth nodes) are converted by CompactSharpArrays() (vtkSLIMReader does it).
 *
 * Field data: `SLIMSchemaVersion` (int, currently 2) and `SLIMOriented` (int, 1 when the
 * gradients are consistently outward). Version 1 held SharpCoefficients dense, in point
 * data (read and converted); version 2 holds it compact, as above. A tree whose version is
 * newer than GetSchemaVersion() is refused, naming both versions (a newer SLIM-VTK wrote it).
 *
 * Order: breadth first. Roots come first, then level by level, and the children of a
 * node are contiguous and follow their parents' order; therefore every parent id is
 * smaller than its children's ids (which rules out cycles), a level is a contiguous id
 * range, and an LOD cut is a top-down walk over child ranges.
 *
 * @sa vtkSLIMNode vtkSLIMQuadric
 */
#ifndef vtkSLIMTree_h
#define vtkSLIMTree_h

#include "vtkObject.h"
#include "vtkSLIMCoreModule.h" // For export macro
#include "vtkSLIMNode.h"       // for vtkSLIMNode
#include "vtkSmartPointer.h"   // for return value

#include <string> // for std::string
#include <vector> // for std::vector

class vtkDataArray;
class vtkIdList;
class vtkPolyData;

class VTKSLIMCORE_EXPORT vtkSLIMTree : public vtkObject
{
public:
  static vtkSLIMTree* New();
  vtkTypeMacro(vtkSLIMTree, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Names of the schema's arrays. */
  static const char* RadiusArrayName() { return "Radius"; }
  static const char* CoefficientsArrayName() { return "Coefficients"; }
  static const char* ParentArrayName() { return "Parent"; }
  static const char* LevelArrayName() { return "Level"; }
  static const char* FirstChildArrayName() { return "FirstChild"; }
  static const char* ChildCountArrayName() { return "ChildCount"; }
  static const char* ErrorArrayName() { return "Error"; }
  static const char* SharpKindArrayName() { return "SharpKind"; }
  static const char* SharpCoefficientsArrayName() { return "SharpCoefficients"; }
  static const char* SchemaVersionArrayName() { return "SLIMSchemaVersion"; }
  static const char* OrientedArrayName() { return "SLIMOriented"; }
  static int GetSchemaVersion() { return 2; }
  ///@}

  /**
   * Check that `tree` follows the schema: arrays present with the right sizes, finite
   * values, R > 0, parents before children (so no cycles), levels and child ranges
   * consistent, one vertex cell per node. Returns an empty string when valid, else the
   * first problem found, naming the node.
   */
  static std::string Check(vtkPolyData* tree);
  static bool IsValid(vtkPolyData* tree) { return Check(tree).empty(); }
  /**
   * The part of Check() about the optional sharp arrays alone (both or neither, a kind per
   * node, valid kinds, one finite coefficient row per sharp node, no dense point-data
   * SharpCoefficients left), for readers of a tree that need only them.
   */
  static std::string CheckSharp(vtkPolyData* tree);
  /**
   * The part of Check() about the optional `SLIMSchemaVersion` field (absent: read as
   * version 1): one integer from 1 to GetSchemaVersion(). Readers call it before they
   * convert an older layout, so a newer file is refused rather than misread.
   */
  static std::string CheckSchemaVersion(vtkPolyData* tree);

  ///@{
  /**
   * The compact sharp layout. GetSharpCoefficients(): the field-data array of the sharp
   * nodes' extra quadrics (nullptr when absent). GetSharpRows(): per node its row in it, -1
   * for a smooth node, in one pass; empty when the tree has no sharp arrays or they do not
   * match (CheckSharp() says why).
   */
  static vtkDataArray* GetSharpCoefficients(vtkPolyData* tree);
  VTK_WRAPEXCLUDE
  static std::vector<vtkIdType> GetSharpRows(vtkPolyData* tree);
  ///@}

  /**
   * Convert the dense layout of older files (a 20-component point-data SharpCoefficients,
   * one tuple per node) to the compact one in place, and mark the tree with the current
   * schema version; nothing to do without it. Returns an empty string on success, else the
   * one-line problem (the tree is then left unchanged).
   */
  static std::string CompactSharpArrays(vtkPolyData* tree);

  ///@{
  /** Counts over a valid tree (0 for nullptr). */
  static vtkIdType GetNumberOfNodes(vtkPolyData* tree);
  static vtkIdType GetNumberOfLeaves(vtkPolyData* tree);
  static vtkIdType GetNumberOfRoots(vtkPolyData* tree);
  static int GetMaximumLevel(vtkPolyData* tree);
  static bool IsOriented(vtkPolyData* tree);
  /** Number of sharp nodes (SharpKind != 0); 0 without the sharp arrays. */
  static vtkIdType GetNumberOfSharpNodes(vtkPolyData* tree);
  ///@}

  /** Ids of the leaves (nodes without children), in id order. */
  static void GetLeaves(vtkPolyData* tree, vtkIdList* ids);

  /**
   * The bounds of the surface: the box of the leaves' support spheres (the surface lies
   * in them; coarse nodes reach far beyond it, a root's support spans the whole model and
   * more). Every node counts as a leaf without a ChildCount array; the points' bounds
   * without a Radius array; uninitialized bounds for an empty or null tree.
   */
  static void GetSurfaceBounds(vtkPolyData* tree, double bounds[6]);

  /**
   * Build a schema-conforming tree from nodes whose Parent fields index `nodes` (-1 for
   * roots), in any order. Nodes are reordered breadth first (roots in input order,
   * children in input order); `newIds`, if given, receives the output id of each input
   * node. Returns nullptr and the reason in `why` for a parent out of range or a cycle.
   */
  VTK_WRAPEXCLUDE
  static vtkSmartPointer<vtkPolyData> FromNodes(const std::vector<vtkSLIMNode>& nodes,
    bool oriented,
    std::string* why = nullptr,
    std::vector<vtkIdType>* newIds = nullptr);

  /** The nodes of a valid tree, Parent fields as output ids. */
  VTK_WRAPEXCLUDE
  static std::vector<vtkSLIMNode> ToNodes(vtkPolyData* tree);

protected:
  vtkSLIMTree() = default;
  ~vtkSLIMTree() override = default;

private:
  vtkSLIMTree(const vtkSLIMTree&) = delete;
  void operator=(const vtkSLIMTree&) = delete;
};

#endif
