// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMOrientMesh
 * @brief   Consistently oriented, outward polygons and area-weighted vertex normals of a mesh.
 *
 * The SLIM fit takes points with outward normals; a mesh gives them through its faces when
 * the faces agree on their orientation. This filter makes them agree and reports what it
 * found. Passes:
 *
 * 1. Edge classification: every edge of the polygons is a boundary edge (one face), a
 *    manifold edge (two faces; inconsistent when both faces run it the same way) or a
 *    non-manifold edge (more than two).
 * 2. Consistent orientation: when some edge is inconsistent, a traversal across the
 *    manifold edges decides which faces to reverse. A contradiction means the surface is
 *    not orientable (a Moebius strip): the faces are passed unchanged, without normals,
 *    Orientable is off and a warning says so.
 * 3. Outward orientation (OutwardCheck): a component (faces connected through edges) that
 *    is closed, that is without a boundary edge or with |sum of area vectors| / area below
 *    ClosureTolerance, and has a negative signed volume is reversed.
 * 4. Vertex normals: the sum of the area vectors (Newell) of a vertex's faces, normalised.
 *    A vertex on a non-manifold edge, or whose area vector vanishes (or that no face
 *    uses), gets a zero normal: it has no reliable direction (vtkSLIMNormalEstimation
 *    replaces those by estimates).
 *
 * Output: the input's points and point data, its polygons (in input order, some reversed)
 * and a unit double `Normals` point array set as the active normals. Vertices, lines and
 * strips are not passed. The input's points are used in double precision.
 *
 * @warning Faces are compared by their vertex ids: coincident vertices with different ids
 * are different vertices (merge them first, e.g. vtkStaticCleanPolyData with tolerance 0).
 * @warning The closed test uses the signed volume about the component's vertex centroid,
 * which needs a closed, or nearly closed, surface to mean inside and outside.
 *
 * @sa vtkSLIMNormalEstimation, vtkSLIMPointCloudReader,
 * VTK:Filters/Core/vtkPolyDataNormals (Consistency, AutoOrientNormals; splits at sharp edges)
 */
#ifndef vtkSLIMOrientMesh_h
#define vtkSLIMOrientMesh_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkSLIMCoreModule.h" // For export macro

class VTKSLIMCORE_EXPORT vtkSLIMOrientMesh : public vtkPolyDataAlgorithm
{
public:
  static vtkSLIMOrientMesh* New();
  vtkTypeMacro(vtkSLIMOrientMesh, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Reverse closed components with a negative signed volume (pass 3). Default on. */
  vtkSetMacro(OutwardCheck, bool);
  vtkGetMacro(OutwardCheck, bool);
  vtkBooleanMacro(OutwardCheck, bool);
  ///@}

  ///@{
  /**
   * Largest |sum of area vectors| / area for which a component with boundary edges still
   * counts as closed (small holes). Default 0.05.
   */
  vtkSetClampMacro(ClosureTolerance, double, 0.0, 1.0);
  vtkGetMacro(ClosureTolerance, double);
  ///@}

  ///@{
  /**
   * Figures of the last execution: edges by kind (before any reversal), faces reversed
   * by pass 2, components, closed components, components reversed by pass 3, vertices
   * with a zero normal, and whether the faces could be oriented consistently.
   */
  vtkGetMacro(NumberOfBoundaryEdges, vtkIdType);
  vtkGetMacro(NumberOfNonManifoldEdges, vtkIdType);
  vtkGetMacro(NumberOfInconsistentEdges, vtkIdType);
  vtkGetMacro(NumberOfReorientedFaces, vtkIdType);
  vtkGetMacro(NumberOfComponents, vtkIdType);
  vtkGetMacro(NumberOfClosedComponents, vtkIdType);
  vtkGetMacro(NumberOfComponentsFlippedOutward, vtkIdType);
  vtkGetMacro(NumberOfUnreliableVertices, vtkIdType);
  vtkGetMacro(Orientable, bool);
  ///@}

protected:
  vtkSLIMOrientMesh() = default;
  ~vtkSLIMOrientMesh() override = default;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  bool OutwardCheck = true;
  double ClosureTolerance = 0.05;

  vtkIdType NumberOfBoundaryEdges = 0;
  vtkIdType NumberOfNonManifoldEdges = 0;
  vtkIdType NumberOfInconsistentEdges = 0;
  vtkIdType NumberOfReorientedFaces = 0;
  vtkIdType NumberOfComponents = 0;
  vtkIdType NumberOfClosedComponents = 0;
  vtkIdType NumberOfComponentsFlippedOutward = 0;
  vtkIdType NumberOfUnreliableVertices = 0;
  bool Orientable = true;

private:
  vtkSLIMOrientMesh(const vtkSLIMOrientMesh&) = delete;
  void operator=(const vtkSLIMOrientMesh&) = delete;
};

#endif
