// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMPointCloudReader
 * @brief   Points with outward unit normals (the SLIM fit's input) from meshes and point files.
 *
 * The SLIM fit (Ohtake, Belyaev, Alexa, "Sparse Low-degree Implicits", SGP 2005) takes
 * points with consistently oriented, outward normals. This reader produces them from
 * real files, chosen by extension (case-insensitive):
 *
 * - `.ply`: ascii, binary little or big endian; element `vertex` (x, y, z of any scalar
 *   type, optional nx, ny, nz), `face` (`vertex_indices` or `vertex_index`) or
 *   `tristrips` (-1 separated); other elements and properties are skipped.
 * - `.obj`: `v`, `vn`, `f` with corners v, v/vt, v//vn or v/vt/vn, negative (relative)
 *   indices, polygons; other statements are ignored.
 * - `.off`: ascii OFF, COFF, NOFF, STOFF (NOFF: nx ny nz after x y z), comments.
 * - `.stl`: binary or ascii (VTK's vtkSTLReader, after checking a binary file's size).
 * - `.xyz`, `.npts`, `.pwn`: text, one point a line, `x y z nx ny nz` or `x y z`; `#`
 *   starts a comment.
 *
 * Normals: the reader runs its normal policy, a vtkSLIMNormalEstimation (whose class
 * description has the details; its input's normals are the file's, its polygons the
 * file's faces), on the file's points. The reader's own (SetNormalEstimation replaces it)
 * has NormalSource Auto and the estimator's other defaults:
 * - Auto: from the file when it has them, else the mesh's vertex normals when it has
 *   faces, else estimated (with a warning).
 * - FromInput: the file's normals (an error if there are none), their signs checked per
 *   ReorientInputNormals.
 * - FromMesh: area-weighted vertex normals of the faces after vtkSLIMOrientMesh (an
 *   error without faces).
 * - Estimate: the estimator's passes on the points, whatever the file holds.
 *
 * Meshes: exactly coincident vertices are merged and vertices used by no face dropped
 * before that. vtkSLIMOrientMesh classifies the edges (boundary, manifold, non-manifold;
 * inconsistent when both faces of a manifold edge run it the same way), re-orients
 * inconsistent faces and turns closed components with a negative signed volume outward
 * (the estimator's OutwardCheck); when the faces cannot be oriented (a non-orientable
 * mesh) the normals are estimated for all points. Vertices on non-manifold edges, or whose
 * area vector vanishes, get an estimated normal oriented like their faces' other vertices.
 *
 * File normals: normalised; the signs are checked against a consistent outward
 * orientation (the mesh's, or the estimator's with KeepExistingNormals). With
 * ReorientInputNormals Detect, when at most 10% disagree the file is trusted; when at
 * least 90% disagree they are consistently inward and all flipped (OutwardCheck, and for
 * meshes only when closed); in between they count as unoriented (e.g. from PCA) and are
 * re-oriented, with a warning, provided that lowers the share of nearly opposite normals
 * among each point's 8 nearest neighbours; otherwise the reference is what went wrong
 * (thin or sparse parts) and the file's normals are kept, with a warning. Always
 * re-orients, Never takes them as they are. The policy's figures of the last read (the
 * source used, re-oriented or flipped file normals, their disagreement, estimated mesh
 * vertices, edge counts) are the estimator's: `reader->GetNormalEstimation()`.
 *
 * Output: a vtkPolyData with double points, a unit double `Normals` point array (the
 * active normals), one vertex cell per point (with KeepFaces, the file's faces instead),
 * and a field-data string `SLIMNormalSource` ("file", "file (re-oriented)", "file
 * (flipped outward)", "mesh", "mesh (partly estimated)", "estimated"). Points with a
 * non-finite coordinate or a zero / non-finite normal are removed, with their count in a
 * warning. The policy's warnings and errors are the reader's, prefixed by the file name.
 *
 * Bad input (missing or unreadable file, unknown extension, truncated data, garbage,
 * indices out of range, no points) gives a vtkErrorMacro, an error code
 * (vtkErrorCode) and an empty output, never a crash.
 *
 * @warning PLY, OBJ, OFF and the text formats have their own parsers (private to the
 * module): VTK 9.1's vtkPLYReader and vtkOBJReader and OpenMesh 9.0's readers crashed,
 * hung or silently took damaged files of the project's fuzz corpus; the measured failure
 * of each is stated at the top of its parser.
 * @warning Normal estimation and the orientation check are heuristics (see
 * vtkSLIMNormalEstimation); files with good normals and the estimator's NormalSource
 * FromInput and ReorientInputNormals Never bypass them.
 *
 * @sa vtkSLIMNormalEstimation, vtkSLIMOrientMesh
 */
#ifndef vtkSLIMPointCloudReader_h
#define vtkSLIMPointCloudReader_h

#include "vtkAbstractPolyDataReader.h"
#include "vtkSLIMIOModule.h" // For export macro

class vtkSLIMNormalEstimation;

class VTKSLIMIO_EXPORT vtkSLIMPointCloudReader : public vtkAbstractPolyDataReader
{
public:
  static vtkSLIMPointCloudReader* New();
  vtkTypeMacro(vtkSLIMPointCloudReader, vtkAbstractPolyDataReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The normal policy, run on the file's points at each read (its input is set for the
   * read and removed after it; its warnings and errors are relayed as the reader's). The
   * reader creates its own, with NormalSource Auto; one may be shared by several readers.
   * Its settings are part of the reader's: changing them re-executes the read. nullptr is
   * refused (an error; the current one is kept).
   */
  void SetNormalEstimation(vtkSLIMNormalEstimation* estimation);
  vtkGetObjectMacro(NormalEstimation, vtkSLIMNormalEstimation);
  ///@}

  /** The reader's MTime, or its normal policy's when later. */
  vtkMTimeType GetMTime() override;

  ///@{
  /**
   * Output the file's faces (after the clean-up, on the output's points, in the file's
   * orientation; faces using a removed point dropped) instead of the vertex cells: a mesh
   * with oriented vertex normals, e.g. to render it. Point files have no faces. Default off.
   */
  vtkSetMacro(KeepFaces, bool);
  vtkGetMacro(KeepFaces, bool);
  vtkBooleanMacro(KeepFaces, bool);
  ///@}

  /** Whether the extension of `fileName` is one this reader handles. */
  static bool CanReadFile(VTK_FILEPATH const char* fileName);

  ///@{
  /**
   * Figures of the last read (those of the normal policy are its own, see
   * GetNormalEstimation). Removed points had a non-finite coordinate or normal; merged
   * points coincided exactly with another mesh vertex; unused vertices belonged to no face;
   * faces are those of the file, after the clean-up.
   */
  vtkGetMacro(NumberOfRemovedPoints, vtkIdType);
  vtkGetMacro(NumberOfMergedPoints, vtkIdType);
  vtkGetMacro(NumberOfUnusedVertices, vtkIdType);
  vtkGetMacro(NumberOfFaces, vtkIdType);
  ///@}

protected:
  vtkSLIMPointCloudReader();
  ~vtkSLIMPointCloudReader() override;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkSLIMNormalEstimation* NormalEstimation = nullptr;
  bool KeepFaces = false;

  vtkIdType NumberOfRemovedPoints = 0;
  vtkIdType NumberOfMergedPoints = 0;
  vtkIdType NumberOfUnusedVertices = 0;
  vtkIdType NumberOfFaces = 0;

private:
  void ResetFigures();

  vtkSLIMPointCloudReader(const vtkSLIMPointCloudReader&) = delete;
  void operator=(const vtkSLIMPointCloudReader&) = delete;
};

#endif
