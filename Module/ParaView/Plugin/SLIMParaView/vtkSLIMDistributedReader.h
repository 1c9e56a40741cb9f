// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMDistributedReader
 * @brief   Reads a SLIM tree (.slim2t, .slim2, .vtp) and gives each rank its spatial piece.
 *
 * vtkSLIMReader reads the file on every rank; on a request for piece p of N (ParaView's
 * pvserver or pvbatch on N ranks), vtkSLIMTreePartition splits the tree into N boxes of
 * space balanced by leaf count and by the leaves' weight (BalanceMode: by default their
 * support area; with BALANCE_VIEW_FOOTPRINT their projected area seen from BalanceViewPoint,
 * which a client sets to the camera position so that the fragments each rank shades are
 * balanced too; setting it again re-partitions, ghosts included) and the output is piece p: its own
 * subtrees plus, as ghosts, the leaves of other pieces whose blend spheres (GhostRadiusFactor x
 * support radius) reach into its box (see vtkSLIMTreePartition for the arrays it adds). With one
 * piece, or Distribute off (piece 0 gets the whole tree, the others an empty output), the output is
 * the tree as read. The partition is kept while the file, the piece count, the factor and the
 * balance stay.
 *
 * A file that cannot be read fails the request with vtkSLIMReader's one-line message.
 *
 * @sa vtkSLIMReader vtkSLIMTreePartition vtkSLIMCompositeMapper
 */
#ifndef vtkSLIMDistributedReader_h
#define vtkSLIMDistributedReader_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkSLIMParaViewModule.h" // For export macro

#include <string> // for the cache key

class vtkPolyData;
class vtkSLIMReader;
class vtkSLIMTreePartition;

class VTKSLIMPARAVIEW_EXPORT vtkSLIMDistributedReader : public vtkPolyDataAlgorithm
{
public:
  static vtkSLIMDistributedReader* New();
  vtkTypeMacro(vtkSLIMDistributedReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The file to read. */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /** vtkSLIMReader's orientation policy (ORIENTATION_DEFAULT...). */
  vtkSetClampMacro(Orientation, int, 0, 3);
  vtkGetMacro(Orientation, int);
  ///@}

  ///@{
  /** Partition the tree among the requested pieces (default on). */
  vtkSetMacro(Distribute, bool);
  vtkGetMacro(Distribute, bool);
  vtkBooleanMacro(Distribute, bool);
  ///@}

  ///@{
  /**
   * Ghost reach in support radii (default 1.5); draw the pieces with a BlendRadiusFactor no
   * larger (vtkSLIMCompositeMapper warns otherwise).
   */
  vtkSetClampMacro(GhostRadiusFactor, double, 1.0, 10.0);
  vtkGetMacro(GhostRadiusFactor, double);
  ///@}

  ///@{
  /**
   * vtkSLIMTreePartition's BalanceMode (default BALANCE_SUPPORT_AREA) and, for
   * BALANCE_VIEW_FOOTPRINT, the camera position it weighs the leaves from.
   */
  vtkSetClampMacro(BalanceMode, int, 0, 2);
  vtkGetMacro(BalanceMode, int);
  vtkSetVector3Macro(BalanceViewPoint, double);
  vtkGetVector3Macro(BalanceViewPoint, double);
  ///@}

  /** Nodes of the whole tree and of the last piece, and the piece's ghosts. */
  vtkGetMacro(NumberOfTreeNodes, vtkIdType);
  vtkGetMacro(NumberOfPieceNodes, vtkIdType);
  vtkGetMacro(NumberOfGhostNodes, vtkIdType);

  /** Whether a file name has one of the extensions this reader reads. */
  static int CanReadFile(const char* fileName);

protected:
  vtkSLIMDistributedReader();
  ~vtkSLIMDistributedReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  int Orientation = 0;
  bool Distribute = true;
  double GhostRadiusFactor = 1.5;
  int BalanceMode = 1;
  double BalanceViewPoint[3] = { 0.0, 0.0, 0.0 };
  vtkIdType NumberOfTreeNodes = 0;
  vtkIdType NumberOfPieceNodes = 0;
  vtkIdType NumberOfGhostNodes = 0;

private:
  vtkSLIMDistributedReader(const vtkSLIMDistributedReader&) = delete;
  void operator=(const vtkSLIMDistributedReader&) = delete;

  vtkSLIMReader* Reader;
  vtkSLIMTreePartition* Partition;
  std::string PartitionKey; // what the partition was computed for
};

#endif
