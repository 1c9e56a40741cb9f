// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMReader
 * @brief   Reads a SLIM tree from the authors' `.slim2t` / `.slim2` files or from `.vtp`.
 *
 * The output is a vtkPolyData in the schema of vtkSLIMTree (one point and one vertex
 * per node, breadth-first order, `Radius`, `Coefficients`, `Parent`, ... arrays), built
 * with vtkSLIMTree::FromNodes(). The formats are those of Ohtake et al.'s SLIM (SGP 2005)
 * as read by Kanai et al.'s GPU viewer (2006); see docs/data-model.md:
 *
 * - `.slim2t` (mesh2slim): a header (degree, N, U) and N records of 15 + U float32
 *   (centre, a0..a9, R, 1-based parent id as a float, user values). Every record whose
 *   parent is -1 is a root. Only quadratic files (degree +-2) are defined. user[0] is
 *   the fitting error (`Error`).
 * - `.slim2` (Ohtake-style per-level lists): for each level i a block of leaf balls
 *   and a block of internal balls, no parents and no errors (`Error` = 0). Quadratic
 *   and linear (promoted to a quadric: a6..a9) files are read; cubic ones are refused.
 *   The hierarchy is rebuilt as a tree: every ball of level i >= 1 gets as its only
 *   parent the internal ball P of level i-1 whose support contains its centre
 *   (|c - c_P| < R_P) with the smallest |c - c_P| / R_P (ties: the first in the file).
 *   Balls of level 0 and balls no internal ball of the previous level contains are
 *   roots. No ball is dropped, so every LOD cut covers what the leaf balls cover (see
 *   docs/data-model.md). The block each ball came from is kept in the point-data array
 *   `SLIM2Block` (2i: leaf of level i, 2i+1: internal) so that vtkSLIMWriter can write
 *   the same blocks back.
 * - `.vtp`: read with vtkXMLPolyDataReader (through ReadXMLPolyData()) and accepted only
 *   if vtkSLIMTree::Check() passes.
 *
 * The header's degree is kept in the field-data array `SLIMFileDegree` (e.g. -2), so
 * that a `.slim2t` round trip preserves its orientation flag. The flag of `.slim2t`
 * files is unreliable (mesh2slim always writes -2 although its gradients point
 * outward), so by default `.slim2t` is read as oriented and `.slim2` as the file says;
 * SetOrientation() overrides this.
 *
 * Bad input (missing or truncated file, wrong header, counts that do not match the file
 * size, non-finite values, R <= 0, zero nodes, forward or cyclic parents, a `.vtp` that is
 * not a valid tree) gives one vtkErrorMacro naming the file and the problem, an empty
 * output, ErrorCode set, and GetErrorMessage() returns the same text. Sizes are checked
 * against the file length before anything is allocated. Suspicious but usable data
 * (no error values, a child not inside its parent, a parent error below its child's,
 * childless internal balls, unparented balls) give a vtkWarningMacro. Nothing thrown while
 * reading (VTK 9.1's XML reader throws std::length_error on some damaged headers) leaves
 * RequestData: it is caught and reported as such an error.
 *
 * @warning The byte order of `.slim2t` / `.slim2` is little-endian; values are swapped on
 * big-endian hosts.
 * @warning Not thread safe: use one reader per thread.
 *
 * @sa vtkSLIMWriter vtkSLIMTree
 */
#ifndef vtkSLIMReader_h
#define vtkSLIMReader_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkSLIMIOModule.h" // For export macro

#include "vtkSmartPointer.h" // for the return value of ReadXMLPolyData

#include <string> // for std::string
#include <vector> // for ReadXMLPolyData's warnings

class VTKSLIMIO_EXPORT vtkSLIMReader : public vtkPolyDataAlgorithm
{
public:
  static vtkSLIMReader* New();
  vtkTypeMacro(vtkSLIMReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** File formats. FORMAT_AUTO picks one from the file name's extension. */
  enum FormatType
  {
    FORMAT_AUTO = 0,
    FORMAT_SLIM2T = 1,
    FORMAT_SLIM2 = 2,
    FORMAT_VTP = 3
  };

  /**
   * How the output's `SLIMOriented` flag is set. ORIENTATION_DEFAULT means oriented for
   * `.slim2t` (its flag is unreliable), the header's sign for `.slim2`, and the file's
   * field data for `.vtp`.
   */
  enum OrientationType
  {
    ORIENTATION_DEFAULT = 0,
    ORIENTATION_FROM_FILE = 1,
    ORIENTATION_ORIENTED = 2,
    ORIENTATION_UNORIENTED = 3
  };

  ///@{
  /** The file to read. */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /** The format; default FORMAT_AUTO (from the extension `.slim2t`, `.slim2`, `.vtp`). */
  vtkSetClampMacro(Format, int, FORMAT_AUTO, FORMAT_VTP);
  vtkGetMacro(Format, int);
  void SetFormatToAuto() { this->SetFormat(FORMAT_AUTO); }
  void SetFormatToSLIM2T() { this->SetFormat(FORMAT_SLIM2T); }
  void SetFormatToSLIM2() { this->SetFormat(FORMAT_SLIM2); }
  void SetFormatToVTP() { this->SetFormat(FORMAT_VTP); }
  ///@}

  ///@{
  /** Orientation policy; default ORIENTATION_DEFAULT. */
  vtkSetClampMacro(Orientation, int, ORIENTATION_DEFAULT, ORIENTATION_UNORIENTED);
  vtkGetMacro(Orientation, int);
  void SetOrientationToDefault() { this->SetOrientation(ORIENTATION_DEFAULT); }
  void SetOrientationToFromFile() { this->SetOrientation(ORIENTATION_FROM_FILE); }
  void SetOrientationToOriented() { this->SetOrientation(ORIENTATION_ORIENTED); }
  void SetOrientationToUnoriented() { this->SetOrientation(ORIENTATION_UNORIENTED); }
  ///@}

  /** "auto", "slim2t", "slim2", "vtp" (nullptr for other values). */
  static const char* GetFormatAsString(int format);

  /** The format the extension of `fileName` names (case-insensitive), else FORMAT_AUTO. */
  static int GetFormatFromFileName(const char* fileName);

  ///@{
  /** Field- and point-data arrays this reader adds beyond the vtkSLIMTree schema. */
  static const char* FileDegreeArrayName() { return "SLIMFileDegree"; }
  static const char* Slim2BlockArrayName() { return "SLIM2Block"; }
  ///@}

  ///@{
  /**
   * Results of the last Update(): the format read (FORMAT_AUTO when the read failed),
   * the header's degree field (0 for `.vtp` and on failure), and counts over the output.
   * NumberOfLevels is the maximum depth + 1. NumberOfLeaves counts every node without
   * children; for `.slim2`, NumberOfChildlessInternalNodes says how many of those were
   * internal balls, and NumberOfUnparentedNodes how many balls of level >= 1 had no
   * containing internal ball and became roots. For `.slim2t`,
   * NumberOfNodesOutsideParent counts the nodes whose sphere is not inside their parent's
   * and NumberOfNodesWithLargerErrorThanParent those whose Error exceeds their parent's:
   * both are allowed (the schema does not require nesting, see docs/data-model.md; the
   * fitter's support balls overlap by design), so they are reported, not warned about.
   */
  vtkGetMacro(FormatRead, int);
  vtkGetMacro(FileDegree, int);
  vtkGetMacro(NumberOfNodes, vtkIdType);
  vtkGetMacro(NumberOfLeaves, vtkIdType);
  vtkGetMacro(NumberOfRoots, vtkIdType);
  vtkGetMacro(NumberOfLevels, int);
  vtkGetMacro(NumberOfChildlessInternalNodes, vtkIdType);
  vtkGetMacro(NumberOfUnparentedNodes, vtkIdType);
  vtkGetMacro(NumberOfNodesOutsideParent, vtkIdType);
  vtkGetMacro(NumberOfNodesWithLargerErrorThanParent, vtkIdType);
  ///@}

  /**
   * Reads any VTK XML PolyData file (a SLIM tree or not, e.g. a point cloud) with
   * vtkXMLPolyDataReader: its output, or nullptr with the one-line problem (without the
   * file name) in `why`. The reader's errors are collected instead of printed, its
   * warnings go to `warnings` when given, and whatever it throws is caught. Use it rather
   * than vtkXMLPolyDataReader on files from outside.
   */
  static vtkSmartPointer<vtkPolyData> ReadXMLPolyData(const char* path,
    std::string& why,
    std::vector<std::string>* warnings = nullptr);

  /** The error of the last Update() ("file: problem"), empty when it succeeded. */
  std::string GetErrorMessage() const { return this->ErrorMessage; }

protected:
  vtkSLIMReader();
  ~vtkSLIMReader() override;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;
  int Format = FORMAT_AUTO;
  int Orientation = ORIENTATION_DEFAULT;

  int FormatRead = FORMAT_AUTO;
  int FileDegree = 0;
  vtkIdType NumberOfNodes = 0;
  vtkIdType NumberOfLeaves = 0;
  vtkIdType NumberOfRoots = 0;
  int NumberOfLevels = 0;
  vtkIdType NumberOfChildlessInternalNodes = 0;
  vtkIdType NumberOfUnparentedNodes = 0;
  vtkIdType NumberOfNodesOutsideParent = 0;
  vtkIdType NumberOfNodesWithLargerErrorThanParent = 0;
  std::string ErrorMessage;

private:
  vtkSLIMReader(const vtkSLIMReader&) = delete;
  void operator=(const vtkSLIMReader&) = delete;

  void ResetResults();
  int ReadFile(vtkPolyData* output); // RequestData's work; RequestData catches what it throws
  int Fail(vtkPolyData* output, const std::string& problem);
};

#endif
