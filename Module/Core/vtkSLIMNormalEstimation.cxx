// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMNormalEstimation.h"

#include "vtkSLIMNormalEstimationPasses.h"
#include "vtkSLIMOrientMesh.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

vtkStandardNewMacro(vtkSLIMNormalEstimation);

namespace
{
namespace passes = vtkSLIMNormalEstimationPasses;
using passes::Dot;

// v made unit; zero (and false) when it cannot be.
bool UnitInPlace(double* v)
{
  if (passes::Normalized(v, v))
  {
    return true;
  }
  v[0] = v[1] = v[2] = 0.0;
  return false;
}

// x (xyz) as double precision vtkPoints.
vtkSmartPointer<vtkPoints> ToPoints(const std::vector<double>& x)
{
  const vtkIdType np = static_cast<vtkIdType>(x.size() / 3);
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    points->SetPoint(i, &x[3 * i]);
  }
  return points;
}

// The estimation passes on x, with given normals to orient (KeepExistingNormals) or none;
// the normals are zero where they gave none.
passes::Result EstimateOn(const std::vector<double>& x,
  const std::vector<double>* given,
  const passes::Options& options)
{
  if (!given)
  {
    return passes::Estimate(x, nullptr, nullptr, options);
  }
  const size_t n = x.size() / 3;
  std::vector<double> unit(3 * n, 0.0);
  std::vector<char> valid(n, 0);
  for (size_t i = 0; i < n; ++i)
  {
    valid[i] = passes::Normalized(&(*given)[3 * i], &unit[3 * i]) ? 1 : 0;
  }
  return passes::Estimate(x, &unit, &valid, options);
}

// Fraction of (point, one of its 8 nearest neighbours) pairs whose normals are nearly
// opposite, for each normal field: a measure of local sign consistency. Thin sheets add
// the same share to every correctly oriented field.
std::vector<double> LocalFlipRates(const std::vector<double>& x,
  const std::vector<const std::vector<double>*>& fields)
{
  const vtkIdType np = static_cast<vtkIdType>(x.size() / 3);
  const int k = static_cast<int>(std::min<vtkIdType>(8, np - 1));
  std::vector<double> rates(fields.size(), 0.0);
  if (k < 1)
  {
    return rates;
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(ToPoints(x));
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  std::vector<std::vector<vtkIdType>> flips(fields.size(), std::vector<vtkIdType>(np, 0));
  // FindClosestNPoints is thread safe once the locator is built.
  vtkSMPThreadLocalObject<vtkIdList> localIds;
  vtkSMPTools::For(0,
    np,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkIdList* ids = localIds.Local();
      for (vtkIdType i = begin; i < end; ++i)
      {
        locator->FindClosestNPoints(k + 1, &x[3 * i], ids);
        for (size_t f = 0; f < fields.size(); ++f)
        {
          const double* ni = &(*fields[f])[3 * i];
          for (vtkIdType m = 0; m < ids->GetNumberOfIds(); ++m)
          {
            const vtkIdType j = ids->GetId(m);
            flips[f][i] += (j != i && Dot(ni, &(*fields[f])[3 * j]) < -0.5) ? 1 : 0;
          }
        }
      }
    });
  for (size_t f = 0; f < fields.size(); ++f)
  {
    rates[f] =
      static_cast<double>(std::accumulate(flips[f].begin(), flips[f].end(), vtkIdType(0))) /
      (static_cast<double>(np) * k);
  }
  return rates;
}

// PASS 1: the input's points with finite coordinates, their given normals (raw tuples, or
// none) and the polygons on them (renumbered; those using another point dropped).
struct FiniteInput
{
  std::vector<double> X;
  std::vector<vtkIdType> InputId;
  std::vector<double> Given;
  vtkNew<vtkCellArray> Polys;

  void Read(vtkPointSet* input, vtkDataArray* given, vtkCellArray* polys)
  {
    const vtkIdType numInput = input->GetNumberOfPoints();
    std::vector<vtkIdType> finiteId(numInput, -1);
    this->InputId.reserve(numInput);
    this->X.reserve(3 * numInput);
    for (vtkIdType i = 0; i < numInput; ++i)
    {
      double p[3];
      input->GetPoint(i, p);
      if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
      {
        finiteId[i] = static_cast<vtkIdType>(this->InputId.size());
        this->InputId.push_back(i);
        this->X.insert(this->X.end(), p, p + 3);
      }
    }
    const vtkIdType n = static_cast<vtkIdType>(this->InputId.size());
    if (given)
    {
      this->Given.resize(3 * n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        given->GetTuple(this->InputId[i], &this->Given[3 * i]);
      }
    }
    if (!polys)
    {
      return;
    }
    std::vector<vtkIdType> ids;
    vtkIdType npts;
    const vtkIdType* pts;
    for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
    {
      ids.resize(npts);
      bool finite = true;
      for (vtkIdType c = 0; c < npts && finite; ++c)
      {
        ids[c] = finiteId[pts[c]];
        finite = ids[c] >= 0;
      }
      if (finite)
      {
        this->Polys->InsertNextCell(npts, ids.data());
      }
    }
  }
};

// The output: the points whose normal can be made unit, with their point data (but
// normals), the unit normals as the active `Normals` and a vertex cell each. Returns the
// number of points kept.
vtkIdType AssembleOutput(vtkPointSet* input,
  const FiniteInput& finite,
  std::vector<double>& normals,
  vtkPolyData* output)
{
  const vtkIdType n = static_cast<vtkIdType>(finite.InputId.size());
  vtkPointData* inPD = input->GetPointData();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->Allocate(n);
  vtkNew<vtkDoubleArray> outNormals;
  outNormals->SetName("Normals");
  outNormals->SetNumberOfComponents(3);
  outNormals->Allocate(3 * n);
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyNormalsOff();
  outPD->CopyFieldOff("Normals");
  outPD->CopyAllocate(inPD, n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double* normal = &normals[3 * i];
    if (UnitInPlace(normal))
    {
      outPD->CopyData(inPD, finite.InputId[i], points->InsertNextPoint(&finite.X[3 * i]));
      outNormals->InsertNextTypedTuple(normal);
    }
  }
  const vtkIdType numKept = points->GetNumberOfPoints();
  if (numKept == 0)
  {
    output->Initialize();
    return 0;
  }
  outPD->SetNormals(outNormals);
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(numKept, numKept);
  for (vtkIdType i = 0; i < numKept; ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  return numKept;
}

// The normal policy for the sources FromInput and FromMesh (and Estimate when the mesh
// cannot serve); its figures go to the filter's.
class NormalPolicy
{
public:
  NormalPolicy(vtkSLIMNormalEstimation* self, const passes::Options& options)
    : Self(self)
    , Options(options)
  {
  }

  // Normals indexed like x (zero where there is none).
  std::vector<double> Run(int source,
    int reorient,
    const std::vector<double>& x,
    const std::vector<double>& given,
    vtkCellArray* polys);

  int UsedSource = vtkSLIMNormalEstimation::NORMALS_ESTIMATE;
  bool InputNormalsReoriented = false;
  bool NormalsFlippedOutward = false;
  double InputNormalsDisagreement = -1.0;
  vtkIdType EstimatedPoints = 0;
  vtkIdType FlippedNormals = 0;
  vtkIdType BoundaryEdges = 0;
  vtkIdType NonManifoldEdges = 0;
  vtkIdType InconsistentEdges = 0;
  passes::Result Estimation; // when the normals were estimated

private:
  struct MeshNormals
  {
    bool Usable = false; // the faces could be oriented
    bool Closed = false; // and every component is closed
    std::vector<double> Normals;
  };
  MeshNormals OrientMesh(const std::vector<double>& x, vtkCellArray* polys, bool forMesh);
  std::vector<double> OrientInput(const std::vector<double>& x,
    const std::vector<double>& given,
    int reorient,
    const MeshNormals& mesh);

  vtkSLIMNormalEstimation* Self;
  passes::Options Options;
};

//------------------------------------------------------------------------------
std::vector<double> NormalPolicy::Run(int source,
  int reorient,
  const std::vector<double>& x,
  const std::vector<double>& given,
  vtkCellArray* polys)
{
  // Mesh normals: needed for the mesh source, and as the reference for input normals.
  MeshNormals mesh;
  if (polys->GetNumberOfCells() > 0 &&
    !(source == vtkSLIMNormalEstimation::NORMALS_FROM_INPUT &&
      reorient == vtkSLIMNormalEstimation::REORIENT_NEVER))
  {
    mesh = this->OrientMesh(x, polys, source == vtkSLIMNormalEstimation::NORMALS_FROM_MESH);
  }
  if (source == vtkSLIMNormalEstimation::NORMALS_FROM_MESH && mesh.Usable)
  {
    this->UsedSource = source;
    return std::move(mesh.Normals);
  }
  if (source == vtkSLIMNormalEstimation::NORMALS_FROM_INPUT)
  {
    this->UsedSource = source;
    return this->OrientInput(x, given, reorient, mesh);
  }
  vtkWarningWithObjectMacro(this->Self,
    << (source == vtkSLIMNormalEstimation::NORMALS_FROM_MESH ? "No usable mesh normals"
                                                             : "No normals in the input")
    << "; estimating them from the points (k = " << this->Options.NumberOfNeighbors << ").");
  this->Estimation = EstimateOn(x, nullptr, this->Options);
  return std::move(this->Estimation.Normals);
}

//------------------------------------------------------------------------------
NormalPolicy::MeshNormals NormalPolicy::OrientMesh(const std::vector<double>& x,
  vtkCellArray* polys,
  bool forMesh)
{
  const vtkIdType np = static_cast<vtkIdType>(x.size() / 3);
  vtkNew<vtkPolyData> input;
  input->SetPoints(ToPoints(x));
  input->SetPolys(polys);
  vtkNew<vtkSLIMOrientMesh> orient;
  orient->SetOutwardCheck(this->Options.OutwardCheck);
  vtkNew<vtkCallbackCommand> quiet; // its warning is this policy's
  orient->AddObserver(vtkCommand::WarningEvent, quiet);
  orient->SetInputData(input);
  orient->Update();
  vtkPolyData* oriented = orient->GetOutput();
  this->BoundaryEdges = orient->GetNumberOfBoundaryEdges();
  this->NonManifoldEdges = orient->GetNumberOfNonManifoldEdges();
  this->InconsistentEdges = orient->GetNumberOfInconsistentEdges();
  MeshNormals mesh;
  if (!orient->GetOrientable())
  {
    vtkWarningWithObjectMacro(this->Self,
      "The faces cannot be oriented consistently ("
        << orient->GetNumberOfInconsistentEdges()
        << " inconsistent edges, a non-orientable surface); estimating the normals from the "
           "points instead.");
    return mesh;
  }
  mesh.Usable = true;
  mesh.Closed = orient->GetNumberOfClosedComponents() == orient->GetNumberOfComponents();
  if (orient->GetNumberOfReorientedFaces() > 0)
  {
    vtkWarningWithObjectMacro(this->Self,
      << orient->GetNumberOfInconsistentEdges()
      << " edges had inconsistently oriented faces; reversed "
      << orient->GetNumberOfReorientedFaces() << " faces.");
  }
  if (orient->GetNumberOfComponentsFlippedOutward() > 0)
  {
    this->NormalsFlippedOutward = forMesh;
    vtkDebugWithObjectMacro(this->Self,
      "turned " << orient->GetNumberOfComponentsFlippedOutward() << " closed components outward");
  }
  mesh.Normals.resize(3 * np);
  vtkDataArray* vertexNormals = oriented->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < np; ++i)
  {
    vertexNormals->GetTuple(i, &mesh.Normals[3 * i]);
  }
  const vtkIdType numUnreliable = orient->GetNumberOfUnreliableVertices();
  if (numUnreliable == 0)
  {
    return mesh;
  }
  // Vertices without a reliable normal (zero): PCA normals, signed like the reliable
  // normals of the same faces.
  passes::Options outward = this->Options;
  outward.OutwardCheck = true;
  const std::vector<double> estimate = EstimateOn(x, nullptr, outward).Normals;
  std::vector<double> vote(3 * np, 0.0);
  vtkCellArray* faces = oriented->GetPolys();
  vtkIdType n;
  const vtkIdType* ids;
  for (faces->InitTraversal(); faces->GetNextCell(n, ids);)
  {
    double sum[3] = { 0.0, 0.0, 0.0 };
    for (vtkIdType c = 0; c < n; ++c)
    {
      for (int d = 0; d < 3; ++d)
      {
        sum[d] += mesh.Normals[3 * ids[c] + d];
      }
    }
    for (vtkIdType c = 0; c < n; ++c)
    {
      for (int d = 0; d < 3; ++d)
      {
        vote[3 * ids[c] + d] += sum[d];
      }
    }
  }
  for (vtkIdType i = 0; i < np; ++i)
  {
    double* normal = &mesh.Normals[3 * i];
    if (normal[0] == 0.0 && normal[1] == 0.0 && normal[2] == 0.0)
    {
      const double s = Dot(&estimate[3 * i], &vote[3 * i]) < 0.0 ? -1.0 : 1.0;
      for (int d = 0; d < 3; ++d)
      {
        normal[d] = s * estimate[3 * i + d];
      }
    }
  }
  if (forMesh)
  {
    this->EstimatedPoints = numUnreliable;
    vtkWarningWithObjectMacro(this->Self,
      << numUnreliable << " vertices (" << orient->GetNumberOfNonManifoldEdges()
      << " non-manifold edges, or zero area) got estimated normals.");
  }
  return mesh;
}

//------------------------------------------------------------------------------
std::vector<double> NormalPolicy::OrientInput(const std::vector<double>& x,
  const std::vector<double>& given,
  int reorient,
  const MeshNormals& mesh)
{
  const vtkIdType np = static_cast<vtkIdType>(x.size() / 3);
  std::vector<double> normals = given;
  std::vector<char> valid(np, 0);
  for (vtkIdType i = 0; i < np; ++i)
  {
    valid[i] = UnitInPlace(&normals[3 * i]) ? 1 : 0;
  }
  if (reorient == vtkSLIMNormalEstimation::REORIENT_NEVER)
  {
    return normals;
  }
  // The reference: the mesh's orientation, or the estimator's for the given normals.
  std::vector<double> reference;
  bool referenceOutward = false; // whether "outward" was decided, not guessed
  if (mesh.Usable)
  {
    reference = mesh.Normals;
    referenceOutward = mesh.Closed && this->Options.OutwardCheck;
  }
  else
  {
    passes::Result estimate = EstimateOn(x, &normals, this->Options);
    reference = std::move(estimate.Normals);
    referenceOutward = estimate.ClosedComponents > 0;
  }
  vtkIdType compared = 0, disagree = 0;
  for (vtkIdType i = 0; i < np; ++i)
  {
    const double d = Dot(&normals[3 * i], &reference[3 * i]);
    if (valid[i] && d != 0.0)
    {
      ++compared;
      disagree += d < 0.0 ? 1 : 0;
    }
  }
  const double f = compared ? static_cast<double>(disagree) / compared : 0.0;
  this->InputNormalsDisagreement = f;
  const bool always = reorient == vtkSLIMNormalEstimation::REORIENT_ALWAYS;
  if (!always && f >= 0.9 && referenceOutward)
  {
    for (double& v : normals)
    {
      v = -v;
    }
    this->NormalsFlippedOutward = true;
    this->FlippedNormals = std::accumulate(valid.begin(), valid.end(), vtkIdType(0));
    vtkWarningWithObjectMacro(this->Self,
      "The input normals point inward (" << disagree << " of " << compared
                                         << "); flipped all of them.");
    return normals;
  }
  if (!always && !(f > 0.1 && f < 0.9))
  {
    return normals;
  }
  std::vector<double> reoriented = normals;
  vtkIdType flipped = 0;
  for (vtkIdType i = 0; i < np; ++i)
  {
    if (Dot(&normals[3 * i], &reference[3 * i]) < 0.0)
    {
      ++flipped;
      for (int d = 0; d < 3; ++d)
      {
        reoriented[3 * i + d] = -normals[3 * i + d];
      }
    }
  }
  // Unoriented normals flip sign between neighbours; a reference that went wrong in some
  // region (thin parts, sparse sampling) makes things worse instead. Re-orient only when
  // that improves the local consistency.
  const std::vector<double> rates =
    always ? std::vector<double>{ 1.0, 0.0 } : LocalFlipRates(x, { &normals, &reoriented });
  if (!(rates[1] < rates[0]))
  {
    vtkWarningWithObjectMacro(this->Self,
      << disagree << " of " << compared
      << " input normals disagree with the estimated orientation, but they are locally more "
         "consistent ("
      << rates[0] << " vs " << rates[1] << " opposite neighbour pairs); kept them as they are.");
    return normals;
  }
  this->InputNormalsReoriented = true;
  this->FlippedNormals = flipped;
  if (!always)
  {
    vtkWarningWithObjectMacro(this->Self,
      "The input normals are not consistently oriented ("
        << disagree << " of " << compared
        << " disagree with a consistent outward orientation); re-oriented them.");
  }
  return reoriented;
}
} // namespace

//------------------------------------------------------------------------------
int vtkSLIMNormalEstimation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

//------------------------------------------------------------------------------
const char* vtkSLIMNormalEstimation::GetNormalSourceAsString(int source)
{
  switch (source)
  {
    case NORMALS_AUTO:
      return "Auto";
    case NORMALS_FROM_INPUT:
      return "FromInput";
    case NORMALS_FROM_MESH:
      return "FromMesh";
    case NORMALS_ESTIMATE:
      return "Estimate";
    default:
      return "Unknown";
  }
}

//------------------------------------------------------------------------------
int vtkSLIMNormalEstimation::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfRemovedPoints = 0;
  this->NumberOfFlippedNormals = 0;
  this->NumberOfComponents = 0;
  this->NumberOfClosedComponents = 0;
  this->NumberOfComponentsFlippedOutward = 0;
  this->UsedNormalSource = NORMALS_ESTIMATE;
  this->InputNormalsReoriented = false;
  this->NormalsFlippedOutward = false;
  this->InputNormalsDisagreement = -1.0;
  this->NumberOfEstimatedPoints = 0;
  this->NumberOfBoundaryEdges = 0;
  this->NumberOfNonManifoldEdges = 0;
  this->NumberOfInconsistentEdges = 0;
  output->Initialize();
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The input has no points.");
    return 1;
  }

  // The source, and what it needs.
  vtkPointData* inPD = input->GetPointData();
  vtkDataArray* given = inPD->GetNormals() ? inPD->GetNormals() : inPD->GetArray("Normals");
  given = given && given->GetNumberOfComponents() == 3 ? given : nullptr;
  vtkPolyData* inputMesh = vtkPolyData::SafeDownCast(input);
  const bool hasPolys = inputMesh && inputMesh->GetNumberOfPolys() > 0;
  int source = this->NormalSource;
  if (source == NORMALS_AUTO)
  {
    source = given ? NORMALS_FROM_INPUT : hasPolys ? NORMALS_FROM_MESH : NORMALS_ESTIMATE;
  }
  const bool keepGiven = this->NormalSource == NORMALS_ESTIMATE && this->KeepExistingNormals;
  if ((keepGiven || source == NORMALS_FROM_INPUT) && !given)
  {
    vtkErrorMacro(<< (keepGiven ? "KeepExistingNormals is on" : "NormalSource is FromInput")
                  << " but the input has no 3-component point normals (active normals or an "
                     "array named 'Normals').");
    return 1;
  }
  if (source == NORMALS_FROM_MESH && !hasPolys)
  {
    vtkErrorMacro("NormalSource is FromMesh but the input has no polygons.");
    return 1;
  }

  // PASS 1: points with finite coordinates (and their given normals and polygons).
  const vtkIdType numInput = input->GetNumberOfPoints();
  FiniteInput finite;
  finite.Read(input, given, hasPolys ? inputMesh->GetPolys() : nullptr);
  const vtkIdType n = static_cast<vtkIdType>(finite.InputId.size());
  if (n < 3 && source == NORMALS_ESTIMATE)
  {
    vtkErrorMacro("Normal estimation needs at least 3 points with finite coordinates; the input "
                  "has "
      << n << " of " << numInput << ".");
    return 1;
  }
  if (static_cast<uint64_t>(n) > std::numeric_limits<uint32_t>::max())
  {
    vtkErrorMacro("Too many points (" << n << "); at most 2^32 - 1 are supported.");
    return 1;
  }
  const std::vector<double>& x = finite.X;

  // The normals, by source.
  passes::Options options;
  options.NumberOfNeighbors = this->NumberOfNeighbors;
  options.ConsistentOrientation = this->ConsistentOrientation;
  options.OutwardCheck = this->OutwardCheck;
  options.MirroredDot = this->PropagationCriterion == PROPAGATE_MIRRORED_DOT;
  options.ClosureTolerance = this->ClosureTolerance;
  options.Owner = this;
  NormalPolicy policy(this, options);
  std::vector<double> normals;
  if (this->NormalSource == NORMALS_ESTIMATE)
  {
    policy.Estimation = EstimateOn(x, keepGiven ? &finite.Given : nullptr, options);
    normals = std::move(policy.Estimation.Normals);
  }
  else
  {
    normals = policy.Run(source, this->ReorientInputNormals, x, finite.Given, finite.Polys);
  }
  this->UsedNormalSource = policy.UsedSource;
  this->InputNormalsReoriented = policy.InputNormalsReoriented;
  this->NormalsFlippedOutward = policy.NormalsFlippedOutward;
  this->InputNormalsDisagreement = policy.InputNormalsDisagreement;
  this->NumberOfEstimatedPoints = policy.EstimatedPoints;
  this->NumberOfBoundaryEdges = policy.BoundaryEdges;
  this->NumberOfNonManifoldEdges = policy.NonManifoldEdges;
  this->NumberOfInconsistentEdges = policy.InconsistentEdges;
  const bool estimated = this->UsedNormalSource == NORMALS_ESTIMATE;
  this->NumberOfFlippedNormals =
    estimated ? policy.Estimation.FlippedNormals : policy.FlippedNormals;
  this->NumberOfComponents = estimated ? policy.Estimation.Components : 0;
  this->NumberOfClosedComponents = estimated ? policy.Estimation.ClosedComponents : 0;
  this->NumberOfComponentsFlippedOutward =
    estimated ? policy.Estimation.ComponentsFlippedOutward : 0;

  // Output: the points with a usable normal.
  const vtkIdType numKept = AssembleOutput(input, finite, normals, output);
  this->NumberOfRemovedPoints = numInput - numKept;
  if (this->NumberOfRemovedPoints > 0)
  {
    vtkWarningMacro("Removed " << this->NumberOfRemovedPoints << " of " << numInput
                               << " points: " << (numInput - n) << " with non-finite coordinates, "
                               << (n - numKept) << " without a usable normal.");
  }
  if (numKept == 0)
  {
    vtkErrorMacro("No point has a usable normal.");
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkSLIMNormalEstimation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NormalSource: " << GetNormalSourceAsString(this->NormalSource) << "\n";
  os << indent << "ReorientInputNormals: "
     << (this->ReorientInputNormals == REORIENT_DETECT
            ? "Detect"
            : (this->ReorientInputNormals == REORIENT_NEVER ? "Never" : "Always"))
     << "\n";
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "KeepExistingNormals: " << (this->KeepExistingNormals ? "On" : "Off") << "\n";
  os << indent << "ConsistentOrientation: " << (this->ConsistentOrientation ? "On" : "Off") << "\n";
  os << indent << "OutwardCheck: " << (this->OutwardCheck ? "On" : "Off") << "\n";
  os << indent << "PropagationCriterion: "
     << (this->PropagationCriterion == PROPAGATE_NORMAL_DOT ? "NormalDot" : "MirroredDot") << "\n";
  os << indent << "ClosureTolerance: " << this->ClosureTolerance << "\n";
  os << indent << "NumberOfRemovedPoints: " << this->NumberOfRemovedPoints << "\n";
  os << indent << "NumberOfFlippedNormals: " << this->NumberOfFlippedNormals << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "NumberOfClosedComponents: " << this->NumberOfClosedComponents << "\n";
  os << indent << "NumberOfComponentsFlippedOutward: " << this->NumberOfComponentsFlippedOutward
     << "\n";
  os << indent << "UsedNormalSource: " << GetNormalSourceAsString(this->UsedNormalSource) << "\n";
  os << indent << "InputNormalsReoriented: " << (this->InputNormalsReoriented ? "On" : "Off")
     << "\n";
  os << indent << "NormalsFlippedOutward: " << (this->NormalsFlippedOutward ? "On" : "Off") << "\n";
  os << indent << "InputNormalsDisagreement: " << this->InputNormalsDisagreement << "\n";
  os << indent << "NumberOfEstimatedPoints: " << this->NumberOfEstimatedPoints << "\n";
  os << indent << "NumberOfBoundaryEdges: " << this->NumberOfBoundaryEdges << "\n";
  os << indent << "NumberOfNonManifoldEdges: " << this->NumberOfNonManifoldEdges << "\n";
  os << indent << "NumberOfInconsistentEdges: " << this->NumberOfInconsistentEdges << "\n";
}
