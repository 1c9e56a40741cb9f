// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Figures for vtkSLIMPointCloudReader and vtkSLIMNormalEstimation on big inputs (not a
// test): for each file, the read time with the default policy, the normal source used,
// the counts, and the time of a forced estimation with its agreement with the default
// normals.
//
//   SLIMPointCloudBenchmark [file...]     (default: every model in $SLIM_SHARED_DIR/data/models)
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSLIMNormalEstimation.h"
#include "vtkSLIMPointCloudReader.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace
{
struct Result
{
  vtkSmartPointer<vtkPolyData> Output;
  double Seconds = 0.0;
};

Result ReadOnce(const std::string& path, int source)
{
  vtkNew<vtkSLIMPointCloudReader> reader;
  reader->SetFileName(path.c_str());
  reader->GetNormalEstimation()->SetNormalSource(source);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  reader->Update();
  timer->StopTimer();
  Result r;
  r.Output = reader->GetOutput();
  r.Seconds = timer->GetElapsedTime();
  return r;
}

std::string SourceOf(vtkPolyData* pd)
{
  auto* a = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("SLIMNormalSource"));
  return a && a->GetNumberOfValues() ? a->GetValue(0) : std::string("-");
}
} // namespace

int main(int argc, char* argv[])
{
  vtkObject::GlobalWarningDisplayOff();
  std::vector<std::string> files(argv + 1, argv + argc);
  if (files.empty())
  {
    const char* shared = std::getenv("SLIM_SHARED_DIR");
    const std::filesystem::path models =
      std::filesystem::path(shared ? shared : "../shared") / "data" / "models";
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(models, ec))
    {
      if (vtkSLIMPointCloudReader::CanReadFile(entry.path().string().c_str()))
      {
        files.push_back(entry.path().string());
      }
    }
    std::sort(files.begin(), files.end());
  }
  std::cout << std::left << std::setw(26) << "file" << std::right << std::setw(9) << "points"
            << std::setw(9) << "read s"
            << "  " << std::left << std::setw(24) << "normals" << std::right << std::setw(11)
            << "estimate s" << std::setw(12) << "same sign"
            << "\n";
  for (const std::string& path : files)
  {
    const Result auto_ = ReadOnce(path, vtkSLIMNormalEstimation::NORMALS_AUTO);
    const Result estimate = ReadOnce(path, vtkSLIMNormalEstimation::NORMALS_ESTIMATE);
    vtkDataArray* a = auto_.Output->GetPointData()->GetNormals();
    vtkDataArray* b = estimate.Output->GetPointData()->GetNormals();
    double same = -1.0;
    if (a && b && a->GetNumberOfTuples() == b->GetNumberOfTuples() && a->GetNumberOfTuples() > 0)
    {
      vtkIdType agree = 0;
      for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
      {
        double n[3], m[3];
        a->GetTuple(i, n);
        b->GetTuple(i, m);
        agree += n[0] * m[0] + n[1] * m[1] + n[2] * m[2] > 0.0 ? 1 : 0;
      }
      same = static_cast<double>(agree) / a->GetNumberOfTuples();
    }
    std::cout << std::left << std::setw(26) << std::filesystem::path(path).filename().string()
              << std::right << std::setw(9) << auto_.Output->GetNumberOfPoints() << std::setw(9)
              << std::fixed << std::setprecision(3) << auto_.Seconds << "  " << std::left
              << std::setw(24) << SourceOf(auto_.Output) << std::right << std::setw(11)
              << estimate.Seconds << std::setw(12) << std::setprecision(4) << same << "\n";
  }
  return 0;
}
