// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMPointCloudReader's normal policy is a vtkSLIMNormalEstimation it holds: its own
// has the reader's defaults; it can be replaced and shared, nullptr is refused; changing
// the policy's settings re-executes the read (and nothing else does); the policy's figures
// are the estimator's; the estimator keeps nothing of the file nor of the reader after a
// read. Files (spheres with outward, inward or no normals) are written by the test.
#include "slimPointCloudTestHelpers.h"

#include "vtkCallbackCommand.h"
#include "vtkSmartPointer.h"
#include "vtkTestUtilities.h"

#include <filesystem>
#include <sstream>

namespace
{
using slimpc::Expect;

constexpr int NumPoints = 1500;

// A Fibonacci sphere of radius 1 around (0.2, -0.1, 0.3): "x y z" or "x y z nx ny nz"
// with the normals times `sign` (+1 outward, -1 inward).
void WriteSphere(const std::string& path, bool withNormals, double sign)
{
  std::ostringstream s;
  s.precision(17);
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < NumPoints; ++i)
  {
    const double z = 1.0 - 2.0 * (i + 0.5) / NumPoints, r = std::sqrt(1.0 - z * z);
    const double n[3] = { r * std::cos(golden * i), r * std::sin(golden * i), z };
    s << n[0] + 0.2 << " " << n[1] - 0.1 << " " << n[2] + 0.3;
    if (withNormals)
    {
      s << " " << sign * n[0] << " " << sign * n[1] << " " << sign * n[2];
    }
    s << "\n";
  }
  slimpc::WriteText(path, s.str());
}

std::string SourceLabel(vtkPolyData* output)
{
  auto* a =
    vtkStringArray::SafeDownCast(output->GetFieldData()->GetAbstractArray("SLIMNormalSource"));
  return a && a->GetNumberOfValues() == 1 ? a->GetValue(0) : std::string("(none)");
}

// Counts the executions of a reader (its StartEvent).
struct ExecutionCounter
{
  vtkNew<vtkCallbackCommand> Command;
  int Count = 0;
  explicit ExecutionCounter(vtkObject* reader)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* self, void*)
      { ++static_cast<ExecutionCounter*>(self)->Count; });
    reader->AddObserver(vtkCommand::StartEvent, this->Command);
  }
};
} // namespace

int TestSLIMPointCloudReaderPolicy(int argc, char* argv[])
{
  char* temp =
    vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", "Testing/Temporary");
  const std::string dir = std::string(temp) + "/SLIMPointCloudReaderPolicy";
  delete[] temp;
  std::filesystem::create_directories(dir);
  const std::string inward = dir + "/inward.xyz", plain = dir + "/plain.xyz";
  WriteSphere(inward, true, -1.0);
  WriteSphere(plain, false, 1.0);

  // The reader's own policy: the reader's historical defaults.
  auto reader = vtkSmartPointer<vtkSLIMPointCloudReader>::New();
  vtkSLIMNormalEstimation* own = reader->GetNormalEstimation();
  Expect(own && own->GetNormalSource() == vtkSLIMNormalEstimation::NORMALS_AUTO &&
      own->GetReorientInputNormals() == vtkSLIMNormalEstimation::REORIENT_DETECT &&
      own->GetOutwardCheck() && own->GetNumberOfNeighbors() == 16,
    "own policy: Auto, Detect, OutwardCheck on, 16 neighbours");

  // nullptr is refused with an error; the policy and the MTime stay.
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    reader->AddObserver(vtkCommand::ErrorEvent, observer);
    const vtkMTimeType before = reader->GetMTime();
    reader->SetNormalEstimation(nullptr);
    Expect(observer->GetError() &&
        observer->GetErrorMessage().find("nullptr refused") != std::string::npos,
      "SetNormalEstimation(nullptr): an error");
    Expect(reader->GetNormalEstimation() == own && reader->GetMTime() == before,
      "SetNormalEstimation(nullptr): the policy is kept, the reader not modified");
    reader->RemoveObserver(observer);
  }

  // The figures come from the estimator: inward normals of a closed cloud, flipped.
  ExecutionCounter runs(reader);
  vtkNew<vtkTest::ErrorObserver> warnings;
  reader->AddObserver(vtkCommand::WarningEvent, warnings);
  reader->SetFileName(inward.c_str());
  reader->Update();
  Expect(runs.Count == 1, "first Update reads");
  Expect(reader->GetOutput()->GetNumberOfPoints() == NumPoints &&
      SourceLabel(reader->GetOutput()) == "file (flipped outward)",
    "inward normals: " + SourceLabel(reader->GetOutput()));
  Expect(own->GetUsedNormalSource() == vtkSLIMNormalEstimation::NORMALS_FROM_INPUT &&
      own->GetNormalsFlippedOutward() && !own->GetInputNormalsReoriented() &&
      own->GetInputNormalsDisagreement() > 0.9,
    "the estimator's figures: file normals, flipped outward, disagreement " +
      std::to_string(own->GetInputNormalsDisagreement()));
  Expect(reader->GetNumberOfRemovedPoints() == own->GetNumberOfRemovedPoints() &&
      reader->GetNumberOfFaces() == 0,
    "the reader's own figures");
  Expect(own->GetNumberOfInputConnections(0) == 0 && own->GetOutput()->GetNumberOfPoints() == 0,
    "the estimator keeps nothing of the file after the read");
  reader->Update();
  Expect(runs.Count == 1, "a second Update without changes does not re-read");

  // Changing the policy's settings modifies the reader: the next Update re-reads with them.
  {
    const vtkMTimeType before = reader->GetMTime();
    own->SetNormalSourceToEstimate();
    Expect(reader->GetMTime() > before, "a policy setting modifies the reader's MTime");
    reader->Update();
    Expect(runs.Count == 2 && SourceLabel(reader->GetOutput()) == "estimated" &&
        own->GetUsedNormalSource() == vtkSLIMNormalEstimation::NORMALS_ESTIMATE &&
        own->GetInputNormalsDisagreement() == -1.0,
      "re-read with the new policy: " + SourceLabel(reader->GetOutput()));
    own->SetReorientInputNormalsToNever();
    own->SetNormalSourceToFromInput();
    reader->Update();
    Expect(runs.Count == 3 && SourceLabel(reader->GetOutput()) == "file" &&
        !own->GetNormalsFlippedOutward(),
      "FromInput, Never: the inward normals as they are: " + SourceLabel(reader->GetOutput()));
  }

  // Replaced: the reader uses (and references) the new one, no longer its own.
  vtkSmartPointer<vtkSLIMNormalEstimation> previous = own;
  vtkNew<vtkSLIMNormalEstimation> shared;
  shared->SetNormalSourceToAuto();
  shared->GetExecutive(); // its pipeline (which references it) made before counting
  const int references = shared->GetReferenceCount();
  {
    const vtkMTimeType before = reader->GetMTime();
    reader->SetNormalEstimation(shared);
    Expect(reader->GetNormalEstimation() == shared &&
        shared->GetReferenceCount() == references + 1 && reader->GetMTime() > before,
      "SetNormalEstimation: held, the reader modified");
    reader->Update();
    Expect(runs.Count == 4 && SourceLabel(reader->GetOutput()) == "file (flipped outward)" &&
        shared->GetNormalsFlippedOutward(),
      "the new policy's read");
    const vtkMTimeType after = reader->GetMTime();
    previous->SetNumberOfNeighbors(8);
    Expect(reader->GetMTime() == after, "the replaced policy no longer modifies the reader");
  }

  // Shared by two readers: each read runs it; both follow its settings; a read of one
  // leaves the other's output alone, and the other's warnings are not relayed as the
  // first's.
  {
    vtkNew<vtkSLIMPointCloudReader> second;
    second->SetNormalEstimation(shared);
    vtkNew<vtkTest::ErrorObserver> secondWarnings;
    second->AddObserver(vtkCommand::WarningEvent, secondWarnings);
    second->SetFileName(plain.c_str());
    warnings->Clear();
    second->Update();
    Expect(SourceLabel(second->GetOutput()) == "estimated" &&
        shared->GetUsedNormalSource() == vtkSLIMNormalEstimation::NORMALS_ESTIMATE,
      "shared: the second reader estimates the plain points");
    Expect(secondWarnings->GetWarning() &&
        secondWarnings->GetWarningMessage().find("plain.xyz") != std::string::npos &&
        !warnings->GetWarning(),
      "shared: the policy's warning is the second reader's only");
    Expect(reader->GetOutput()->GetNumberOfPoints() == NumPoints &&
        SourceLabel(reader->GetOutput()) == "file (flipped outward)",
      "shared: the first reader's output is unchanged");
    const vtkMTimeType first = reader->GetMTime(), other = second->GetMTime();
    shared->SetNormalSourceToEstimate();
    Expect(reader->GetMTime() > first && second->GetMTime() > other,
      "shared: a setting modifies both readers");
    reader->Update();
    Expect(SourceLabel(reader->GetOutput()) == "estimated", "shared: the first reader re-reads");
  }
  Expect(shared->GetReferenceCount() == references + 1,
    "the second reader released the shared policy: " + std::to_string(shared->GetReferenceCount()));
  reader = nullptr;
  Expect(shared->GetReferenceCount() == references,
    "the reader released the shared policy: " + std::to_string(shared->GetReferenceCount()));
  return slimtest::ExitCode();
}
