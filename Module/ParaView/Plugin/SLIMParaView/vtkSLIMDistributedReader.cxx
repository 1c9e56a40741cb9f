// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMDistributedReader.h"

#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSLIMReader.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMTreePartition.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <sstream>

vtkStandardNewMacro(vtkSLIMDistributedReader);

//------------------------------------------------------------------------------
vtkSLIMDistributedReader::vtkSLIMDistributedReader()
  : Reader(vtkSLIMReader::New())
  , Partition(vtkSLIMTreePartition::New())
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkSLIMDistributedReader::~vtkSLIMDistributedReader()
{
  this->SetFileName(nullptr);
  this->Reader->Delete();
  this->Partition->Delete();
}

//------------------------------------------------------------------------------
int vtkSLIMDistributedReader::CanReadFile(const char* fileName)
{
  return fileName && vtkSLIMReader::GetFormatFromFileName(fileName) != vtkSLIMReader::FORMAT_AUTO;
}

//------------------------------------------------------------------------------
int vtkSLIMDistributedReader::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  outputVector->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSLIMDistributedReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  const int piece = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
    : 0;
  const int pieces = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    : 1;
  this->NumberOfTreeNodes = this->NumberOfPieceNodes = this->NumberOfGhostNodes = 0;
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("no file name");
    return 0;
  }
  this->Reader->SetFileName(this->FileName);
  this->Reader->SetOrientation(this->Orientation);
  this->Reader->Update();
  vtkPolyData* tree = this->Reader->GetOutput();
  if (!this->Reader->GetErrorMessage().empty())
  {
    vtkErrorMacro(<< this->Reader->GetErrorMessage());
    return 0;
  }
  this->NumberOfTreeNodes = vtkSLIMTree::GetNumberOfNodes(tree);
  if (pieces <= 1 || !this->Distribute)
  {
    if (piece == 0)
    {
      output->ShallowCopy(tree);
      this->NumberOfPieceNodes = this->NumberOfTreeNodes;
    }
    return 1;
  }

  std::ostringstream key;
  key << this->FileName << '\n'
      << this->Reader->GetMTime() << ' ' << tree->GetMTime() << ' ' << pieces << ' '
      << this->GhostRadiusFactor << ' ' << this->BalanceMode;
  if (this->BalanceMode == vtkSLIMTreePartition::BALANCE_VIEW_FOOTPRINT)
  {
    key << ' ' << this->BalanceViewPoint[0] << ' ' << this->BalanceViewPoint[1] << ' '
        << this->BalanceViewPoint[2];
  }
  if (key.str() != this->PartitionKey)
  {
    this->PartitionKey.clear();
    this->Partition->SetNumberOfPieces(pieces);
    this->Partition->SetGhostRadiusFactor(this->GhostRadiusFactor);
    this->Partition->SetBalanceMode(this->BalanceMode);
    this->Partition->SetViewPoint(this->BalanceViewPoint);
    if (!this->Partition->Compute(tree))
    {
      vtkErrorMacro(<< this->FileName << ": cannot partition into " << pieces
                    << " pieces: " << this->Partition->GetErrorMessage());
      return 0;
    }
    this->PartitionKey = key.str();
  }
  vtkSmartPointer<vtkPolyData> part = this->Partition->ExtractPiece(tree, piece);
  if (!part)
  {
    vtkErrorMacro(<< this->FileName << ": cannot extract piece " << piece << " of " << pieces);
    return 0;
  }
  output->ShallowCopy(part);
  this->NumberOfPieceNodes = part->GetNumberOfPoints();
  if (vtkDataArray* ghosts = part->GetPointData()->GetArray(vtkSLIMTreePartition::GhostArrayName()))
  {
    for (vtkIdType i = 0; i < ghosts->GetNumberOfTuples(); ++i)
    {
      this->NumberOfGhostNodes += ghosts->GetComponent(i, 0) == vtkSLIMTreePartition::GHOST;
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkSLIMDistributedReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Orientation: " << this->Orientation << "\n";
  os << indent << "Distribute: " << this->Distribute << "\n";
  os << indent << "GhostRadiusFactor: " << this->GhostRadiusFactor << "\n";
  os << indent << "BalanceMode: " << this->BalanceMode << "\n";
  os << indent << "BalanceViewPoint: " << this->BalanceViewPoint[0] << " "
     << this->BalanceViewPoint[1] << " " << this->BalanceViewPoint[2] << "\n";
}
