// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMWriter
 * @brief   Writes a SLIM tree as `.slim2t`, `.slim2` or `.vtp`.
 *
 * The input is a vtkPolyData in the schema of vtkSLIMTree; it is checked with
 * vtkSLIMTree::Check() first and an invalid tree is refused. Formats (see
 * docs/data-model.md and vtkSLIMReader):
 *
 * - `.slim2t`: degree +2 when the tree is oriented, -2 when it is not or when its
 *   field-data array `SLIMFileDegree` says it came from a file with a negative degree
 *   (so a read-write round trip keeps the file's flag); U = 1 with user[0] = `Error`;
 *   records in the tree's breadth-first order (parents first) with 1-based parent ids
 *   stored as float32. Trees of more than 2^24 nodes are refused, since float32 parent
 *   ids are not exact beyond.
 * - `.slim2`: per-level blocks of leaf and internal balls. The block of a node is taken
 *   from the point-data array `SLIM2Block` when present (trees read from `.slim2`),
 *   else from its depth (`Level`) and whether it has children. Parents and errors are
 *   not stored: the format has no field for them. The degree sign is the oriented flag.
 * - `.vtp`: vtkXMLPolyDataWriter, binary appended data, zlib-compressed; every array is
 *   kept.
 *
 * Values are written as float32; a finite value outside float32's range is an error.
 * The file is written to a temporary file in the destination folder and renamed over
 * the destination only once complete, so a failed write never damages an existing
 * file. Failures give a vtkErrorMacro naming the file and the problem, ErrorCode set,
 * Write() returning 0, and GetErrorMessage().
 *
 * @warning The files are written little-endian (swapped on big-endian hosts).
 *
 * @sa vtkSLIMReader vtkSLIMTree
 */
#ifndef vtkSLIMWriter_h
#define vtkSLIMWriter_h

#include "vtkSLIMIOModule.h" // For export macro
#include "vtkWriter.h"

#include <string> // for std::string

class vtkPolyData;

class VTKSLIMIO_EXPORT vtkSLIMWriter : public vtkWriter
{
public:
  static vtkSLIMWriter* New();
  vtkTypeMacro(vtkSLIMWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** File formats, as in vtkSLIMReader. FORMAT_AUTO picks one from the extension. */
  enum FormatType
  {
    FORMAT_AUTO = 0,
    FORMAT_SLIM2T = 1,
    FORMAT_SLIM2 = 2,
    FORMAT_VTP = 3
  };

  ///@{
  /** The file to write. */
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

  /** Largest tree `.slim2t` can hold: 2^24 nodes (float32 parent ids are exact up to it). */
  static vtkIdType GetMaximumSlim2tNodes() { return vtkIdType(1) << 24; }

  /** The input tree. */
  vtkPolyData* GetInput();

  /** The error of the last Write() ("file: problem"), empty when it succeeded. */
  std::string GetErrorMessage() const { return this->ErrorMessage; }

protected:
  vtkSLIMWriter();
  ~vtkSLIMWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  int Format = FORMAT_AUTO;
  std::string ErrorMessage;

private:
  vtkSLIMWriter(const vtkSLIMWriter&) = delete;
  void operator=(const vtkSLIMWriter&) = delete;

  void Fail(const std::string& problem, unsigned long errorCode);
};

#endif
