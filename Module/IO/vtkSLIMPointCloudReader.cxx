// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMPointCloudReader.h"

#include "vtkSLIMNormalEstimation.h"
#include "vtkSLIMPointCloudParsers.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSLIMPointCloudReader);

namespace
{
namespace parsers = vtkSLIMPointCloudParsers;

const char* const InputIdName = "vtkSLIMInputId";

// Re-issues the normal policy's warnings as the reader's, "'file': message.", and keeps
// its first error (both without VTK's "In file, line" header and the object's name).
class PolicyRelay : public vtkCommand
{
public:
  static PolicyRelay* New() { return new PolicyRelay; }
  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    std::string text = callData ? static_cast<const char*>(callData) : "";
    const size_t eol = text.find('\n');
    if ((text.compare(0, 10, "ERROR: In ") == 0 || text.compare(0, 12, "Warning: In ") == 0) &&
      eol != std::string::npos)
    {
      text.erase(0, eol + 1); // "ERROR: In file, line N"
    }
    const size_t colon = text.find("): ");
    if (colon != std::string::npos)
    {
      text.erase(0, colon + 3); // "vtkSLIMNormalEstimation (0x...): "
    }
    while (!text.empty() &&
      (std::isspace(static_cast<unsigned char>(text.back())) || text.back() == '.'))
    {
      text.pop_back();
    }
    if (!text.empty())
    {
      text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
    }
    if (event == vtkCommand::ErrorEvent)
    {
      this->Error = this->Error.empty() ? text : this->Error;
    }
    else
    {
      vtkWarningWithObjectMacro(this->Reader, "'" << this->Path << "': " << text << ".");
    }
  }
  vtkObject* Reader = nullptr;
  std::string Path;
  std::string Error;
};

// Points, file normals (active) and polygons as the normal policy's input; with an id
// array naming each point's index when the faces are to be kept.
vtkSmartPointer<vtkPolyData> ToPolyData(const parsers::RawData& raw, bool withIds)
{
  const vtkIdType np = raw.NumberOfPoints();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    points->SetPoint(i, &raw.Points[3 * i]);
  }
  data->SetPoints(points);
  if (raw.HasNormals())
  {
    vtkNew<vtkDoubleArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(np);
    for (vtkIdType i = 0; i < np; ++i)
    {
      normals->SetTypedTuple(i, &raw.Normals[3 * i]);
    }
    data->GetPointData()->SetNormals(normals);
  }
  if (withIds)
  {
    vtkNew<vtkIdTypeArray> ids;
    ids->SetName(InputIdName);
    ids->SetNumberOfTuples(np);
    for (vtkIdType i = 0; i < np; ++i)
    {
      ids->SetValue(i, i);
    }
    data->GetPointData()->AddArray(ids);
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(raw.NumberOfFaces(), static_cast<vtkIdType>(raw.FaceIds.size()));
  for (vtkIdType f = 0; f < raw.NumberOfFaces(); ++f)
  {
    polys->InsertNextCell(
      raw.FaceOffsets[f + 1] - raw.FaceOffsets[f], raw.FaceIds.data() + raw.FaceOffsets[f]);
  }
  data->SetPolys(polys);
  return data;
}

// The file's faces on the output's points (those using a removed point are dropped), in
// place of the vertex cells.
void FacesInsteadOfVertices(const parsers::RawData& raw, vtkPolyData* output)
{
  vtkDataArray* inputIds = output->GetPointData()->GetArray(InputIdName);
  std::vector<vtkIdType> outputId(raw.NumberOfPoints(), -1);
  for (vtkIdType i = 0; inputIds && i < output->GetNumberOfPoints(); ++i)
  {
    outputId[static_cast<vtkIdType>(inputIds->GetTuple1(i))] = i;
  }
  output->GetPointData()->RemoveArray(InputIdName);
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> ids;
  for (vtkIdType f = 0; f < raw.NumberOfFaces(); ++f)
  {
    ids.clear();
    for (vtkIdType c = raw.FaceOffsets[f]; c < raw.FaceOffsets[f + 1]; ++c)
    {
      ids.push_back(outputId[raw.FaceIds[c]]);
    }
    if (std::find(ids.begin(), ids.end(), -1) == ids.end())
    {
      polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
  }
  output->SetVerts(nullptr);
  output->SetPolys(polys);
}
} // namespace

//------------------------------------------------------------------------------
vtkSLIMPointCloudReader::vtkSLIMPointCloudReader()
{
  this->SetNumberOfInputPorts(0);
  this->NormalEstimation = vtkSLIMNormalEstimation::New();
  this->NormalEstimation->SetNormalSourceToAuto();
}

//------------------------------------------------------------------------------
vtkSLIMPointCloudReader::~vtkSLIMPointCloudReader()
{
  this->NormalEstimation->Delete();
}

//------------------------------------------------------------------------------
void vtkSLIMPointCloudReader::SetNormalEstimation(vtkSLIMNormalEstimation* estimation)
{
  if (!estimation)
  {
    vtkErrorMacro("SetNormalEstimation: nullptr refused (the reader keeps its normal policy).");
    return;
  }
  vtkSetObjectBodyMacro(NormalEstimation, vtkSLIMNormalEstimation, estimation);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkSLIMPointCloudReader::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->NormalEstimation->GetMTime());
}

//------------------------------------------------------------------------------
bool vtkSLIMPointCloudReader::CanReadFile(const char* fileName)
{
  const std::string ext = parsers::Extension(fileName);
  return ext == ".ply" || ext == ".obj" || ext == ".off" || ext == ".stl" || ext == ".xyz" ||
    ext == ".npts" || ext == ".pwn";
}

//------------------------------------------------------------------------------
void vtkSLIMPointCloudReader::ResetFigures()
{
  this->NumberOfRemovedPoints = 0;
  this->NumberOfMergedPoints = 0;
  this->NumberOfUnusedVertices = 0;
  this->NumberOfFaces = 0;
}

//------------------------------------------------------------------------------
int vtkSLIMPointCloudReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->SetErrorCode(vtkErrorCode::NoError);
  this->ResetFigures();
  const std::string path = this->FileName ? this->FileName : "";
  auto fail = [&](unsigned long code, const std::string& why)
  {
    vtkErrorMacro(<< (path.empty() ? "" : "'" + path + "': ") << why << ".");
    this->SetErrorCode(code);
    return 1;
  };

  // 1. The file, parsed.
  if (path.empty())
  {
    return fail(vtkErrorCode::NoFileNameError, "No FileName set");
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) || std::filesystem::is_directory(path, ec))
  {
    return fail(vtkErrorCode::FileNotFoundError, "no such file");
  }
  const std::string ext = parsers::Extension(this->FileName);
  if (!CanReadFile(this->FileName))
  {
    return fail(vtkErrorCode::UnrecognizedFileTypeError,
      "unknown extension '" + ext + "' (supported: .ply .obj .off .stl .xyz .npts .pwn)");
  }
  std::string data, why;
  if (!parsers::Slurp(path, data, why))
  {
    return fail(vtkErrorCode::CannotOpenFileError, why);
  }
  parsers::RawData raw = ext == ".ply" ? parsers::ReadPLY(data)
    : ext == ".obj"                    ? parsers::ReadOBJ(data)
    : ext == ".off"                    ? parsers::ReadOFF(data)
    : ext == ".stl"                    ? parsers::ReadSTL(path, data)
                                       : parsers::ReadXYZ(data);
  data.clear();
  data.shrink_to_fit();
  if (raw.Error.empty() && raw.NumberOfPoints() == 0)
  {
    raw.Error = "no points";
  }
  if (!raw.Error.empty())
  {
    return fail(vtkErrorCode::FileFormatError, raw.Error);
  }
  for (const std::string& note : raw.Notes)
  {
    vtkWarningMacro("'" << path << "': " << note << ".");
  }

  // 2. Clean up: faces on non-finite points, exact duplicates and unused mesh vertices.
  const parsers::CleanUpReport clean = parsers::CleanUp(raw);
  this->NumberOfMergedPoints = clean.Merged;
  this->NumberOfUnusedVertices = clean.Unused;
  this->NumberOfFaces = raw.NumberOfFaces();
  if (raw.NumberOfPoints() == clean.NonFinite)
  {
    return fail(vtkErrorCode::FileFormatError,
      "no usable points (" + std::to_string(clean.NonFinite) + " with non-finite coordinates)");
  }
  if (raw.DegenerateFaces > 0)
  {
    vtkWarningMacro("'" << path << "': skipped " << raw.DegenerateFaces
                        << " faces with fewer than 3 distinct vertices.");
  }

  // 3. Normals: the policy of vtkSLIMNormalEstimation, its messages relayed as ours.
  const bool isMesh = raw.NumberOfFaces() > 0;
  vtkSLIMNormalEstimation* policy = this->NormalEstimation;
  if (policy->GetNormalSource() == vtkSLIMNormalEstimation::NORMALS_FROM_INPUT && !raw.HasNormals())
  {
    return fail(
      vtkErrorCode::FileFormatError, "NormalSource is FromInput but the file has no normals");
  }
  if (policy->GetNormalSource() == vtkSLIMNormalEstimation::NORMALS_FROM_MESH && !isMesh)
  {
    return fail(
      vtkErrorCode::FileFormatError, "NormalSource is FromMesh but the file has no faces");
  }
  // The policy's input is set for this read and removed after it (its output emptied), so
  // that it holds nothing of the file; being changed here, inside RequestData, it does
  // not make the reader's next Update re-execute.
  policy->SetInputData(ToPolyData(raw, this->KeepFaces && isMesh));
  vtkNew<PolicyRelay> relay;
  relay->Reader = this;
  relay->Path = path;
  const unsigned long warnings = policy->AddObserver(vtkCommand::WarningEvent, relay);
  const unsigned long errors = policy->AddObserver(vtkCommand::ErrorEvent, relay);
  policy->Update();
  policy->RemoveObserver(warnings);
  policy->RemoveObserver(errors);
  vtkNew<vtkPolyData> normals;
  normals->ShallowCopy(policy->GetOutput());
  policy->SetInputData(nullptr);
  policy->GetOutput()->ReleaseData();
  this->NumberOfRemovedPoints = policy->GetNumberOfRemovedPoints();
  if (!relay->Error.empty() || normals->GetNumberOfPoints() == 0)
  {
    return fail(vtkErrorCode::FileFormatError,
      relay->Error.empty() ? "no point has a usable normal" : relay->Error);
  }

  // 4. Output: the points with their unit normals, and where they came from.
  output->ShallowCopy(normals);
  if (this->KeepFaces && isMesh)
  {
    FacesInsteadOfVertices(raw, output);
  }
  const char* label = "estimated";
  if (policy->GetUsedNormalSource() == vtkSLIMNormalEstimation::NORMALS_FROM_INPUT)
  {
    label = policy->GetInputNormalsReoriented() ? "file (re-oriented)"
      : policy->GetNormalsFlippedOutward()      ? "file (flipped outward)"
                                                : "file";
  }
  else if (policy->GetUsedNormalSource() == vtkSLIMNormalEstimation::NORMALS_FROM_MESH)
  {
    label = policy->GetNumberOfEstimatedPoints() > 0 ? "mesh (partly estimated)" : "mesh";
  }
  vtkNew<vtkStringArray> sourceArray;
  sourceArray->SetName("SLIMNormalSource");
  sourceArray->InsertNextValue(label);
  output->GetFieldData()->AddArray(sourceArray);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSLIMPointCloudReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NormalEstimation: " << this->NormalEstimation << "\n";
  this->NormalEstimation->PrintSelf(os, indent.GetNextIndent());
  os << indent << "KeepFaces: " << (this->KeepFaces ? "On" : "Off") << "\n";
  os << indent << "NumberOfRemovedPoints: " << this->NumberOfRemovedPoints << "\n";
  os << indent << "NumberOfMergedPoints: " << this->NumberOfMergedPoints << "\n";
  os << indent << "NumberOfUnusedVertices: " << this->NumberOfUnusedVertices << "\n";
  os << indent << "NumberOfFaces: " << this->NumberOfFaces << "\n";
}
