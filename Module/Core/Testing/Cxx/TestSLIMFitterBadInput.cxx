// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMFitter on bad input: a clear error and an empty output, never a crash; the
// filter recovers on good input; an abort gives an empty output.
#include "vtkSLIMFitter.h"

#include "slimFitTestShapes.h"
#include "slimTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

namespace
{
using slimtest::Expect;

void ExpectError(vtkPolyData* input, const std::string& fragment, const std::string& what)
{
  vtkNew<vtkSLIMFitter> fitter;
  vtkNew<vtkTest::ErrorObserver> errors;
  fitter->AddObserver(vtkCommand::ErrorEvent, errors);
  fitter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  fitter->SetInputData(input);
  fitter->Update();
  Expect(errors->GetError(), what + ": an error is reported");
  Expect(errors->GetErrorMessage().find(fragment) != std::string::npos,
    what + ": the message names the problem ('" + fragment +
      "'), got: " + errors->GetErrorMessage());
  Expect(fitter->GetOutput()->GetNumberOfPoints() == 0, what + ": empty output");
}

vtkSmartPointer<vtkPolyData> Cloud(int n)
{
  return slimfittest::Shape::MakeSphere().Cloud(n, 1);
}
} // namespace

int TestSLIMFitterBadInput(int, char*[])
{
  {
    vtkNew<vtkPolyData> empty;
    ExpectError(empty, "no points", "zero points");
  }
  {
    auto c = Cloud(500);
    c->GetPointData()->RemoveArray("Normals");
    ExpectError(c, "Normals", "no normals");
  }
  {
    auto c = Cloud(500);
    c->GetPointData()->RemoveArray("Normals");
    vtkNew<vtkFloatArray> two;
    two->SetName("Normals");
    two->SetNumberOfComponents(2);
    two->SetNumberOfTuples(500);
    two->FillValue(1.0f);
    c->GetPointData()->AddArray(two);
    ExpectError(c, "components", "2-component normals");
  }
  {
    auto c = Cloud(500);
    c->GetPoints()->SetPoint(17, std::numeric_limits<double>::quiet_NaN(), 0, 0);
    ExpectError(c, "Point 17", "NaN coordinate");
  }
  {
    auto c = Cloud(500);
    c->GetPointData()->GetArray("Normals")->SetTuple3(
      3, 0, std::numeric_limits<double>::infinity(), 0);
    ExpectError(c, "point 3", "infinite normal");
  }
  {
    auto c = Cloud(500);
    c->GetPointData()->GetArray("Normals")->SetTuple3(4, 0, 0, 0);
    ExpectError(c, "point 4", "zero normal");
  }
  {
    auto c = Cloud(50);
    for (vtkIdType i = 0; i < 50; ++i)
    {
      c->GetPoints()->SetPoint(i, 1, 2, 3);
    }
    ExpectError(c, "degenerate", "coincident points");
  }

  // Too few points: fewer than max(MinimumPoints, 10) are refused (2 to 5 points used to
  // give 1-node trees without a word); exactly that many are fitted.
  for (int minimumPoints : { 15, 1 })
  {
    const int required = std::max(minimumPoints, 10);
    for (int n : { 2, 3, 5, required - 1, required })
    {
      auto c = Cloud(n);
      vtkNew<vtkSLIMFitter> fitter;
      vtkNew<vtkTest::ErrorObserver> errors;
      fitter->AddObserver(vtkCommand::ErrorEvent, errors);
      fitter->SetMinimumPoints(minimumPoints);
      fitter->SetInputData(c);
      fitter->Update();
      const std::string what =
        std::to_string(n) + " points, MinimumPoints " + std::to_string(minimumPoints);
      Expect(fitter->GetMinimumNumberOfInputPoints() == required, what + ": minimum reported");
      if (n < required)
      {
        Expect(errors->GetError() &&
            errors->GetErrorMessage().find("The input has " + std::to_string(n) +
              " point(s); fitting needs at least " + std::to_string(required)) != std::string::npos,
          what + ": refused, got: " + errors->GetErrorMessage());
        Expect(fitter->GetOutput()->GetNumberOfPoints() == 0, what + ": empty output");
      }
      else
      {
        Expect(!errors->GetError() && vtkSLIMTree::IsValid(fitter->GetOutput()),
          what + ": a valid tree: " + vtkSLIMTree::Check(fitter->GetOutput()));
        Expect(fitter->GetBlendedUncoveredPoints() == 0 &&
            fitter->GetBlendedMaximumError() < 1e-6 * fitter->GetBoundingBoxDiagonal(),
          what + ": fitted exactly");
      }
    }
  }

  // Far points: one damaged but finite coordinate (1e30, 1e38), or a few, dominate the
  // bounding box: refused with their count. A point 10 times the sphere away is kept.
  for (double far : { 1e30, 1e38, -1e30 })
  {
    for (vtkIdType count : { 1, 5 })
    {
      auto c = Cloud(2000);
      for (vtkIdType i = 0; i < count; ++i)
      {
        c->GetPoints()->SetPoint(17 + i, far, 0, 0);
      }
      std::ostringstream what;
      what << count << " point(s) at x = " << far;
      ExpectError(c, std::to_string(count) + " far point(s) (first: point 17)", what.str());
    }
  }
  {
    auto c = Cloud(2000);
    c->GetPoints()->SetPoint(17, 10, 0, 0);
    vtkNew<vtkSLIMFitter> fitter;
    vtkNew<vtkTest::ErrorObserver> errors;
    fitter->AddObserver(vtkCommand::ErrorEvent, errors);
    fitter->SetInputData(c);
    fitter->Update();
    Expect(!errors->GetError() && vtkSLIMTree::IsValid(fitter->GetOutput()),
      "a point at x = 10 is not a far point: " + errors->GetErrorMessage());
  }

  // The same filter: bad input, then good input (recovers), normals as the active
  // normals with another name and unnormalized (accepted).
  {
    vtkNew<vtkSLIMFitter> fitter;
    vtkNew<vtkTest::ErrorObserver> errors;
    fitter->AddObserver(vtkCommand::ErrorEvent, errors);
    fitter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
    vtkNew<vtkPolyData> empty;
    fitter->SetInputData(empty);
    fitter->Update();
    Expect(errors->GetError() && fitter->GetOutput()->GetNumberOfPoints() == 0, "first: error");
    errors->Clear();
    auto c = Cloud(2000);
    vtkSmartPointer<vtkDataArray> n = c->GetPointData()->GetArray("Normals");
    c->GetPointData()->RemoveArray("Normals");
    vtkNew<vtkDoubleArray> scaled;
    scaled->SetName("N");
    scaled->SetNumberOfComponents(3);
    scaled->SetNumberOfTuples(n->GetNumberOfTuples());
    for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
    {
      const double* t = n->GetTuple3(i);
      scaled->SetTuple3(i, 3 * t[0], 3 * t[1], 3 * t[2]);
    }
    c->GetPointData()->SetNormals(scaled);
    fitter->SetInputData(c);
    fitter->Update();
    Expect(!errors->GetError(), "second: no error");
    Expect(vtkSLIMTree::IsValid(fitter->GetOutput()), "second: valid tree");
    Expect(fitter->GetBlendedMaximumError() < 1e-6 * fitter->GetBoundingBoxDiagonal(),
      "second: the sphere fitted");
    // PrintSelf covers the settings and the results.
    fitter->SetDegreePolicyToLinear();
    std::ostringstream printed;
    fitter->Print(printed);
    for (const char* field : { "Tolerance: 0.001",
           "MaximumDepth: 12",
           "MinimumPoints: 15",
           "MaximumFitPoints: 4096",
           "SupportFactor: 0.75",
           "DegreePolicy: Linear",
           "NormalWeight: 0.1",
           "Regularization: 1e-06",
           "BoundingBoxPadding: 0.05",
           "StopAtDataResolution: On",
           "ComputeBlendedError: On",
           "NumberOfNodes: 1",
           "NumberOfLeaves: 1",
           "Depth: 0",
           "BlendedRMSError: ",
           "BoundingBoxDiagonal: " })
    {
      Expect(printed.str().find(field) != std::string::npos,
        std::string("PrintSelf prints '") + field + "'");
    }
  }

  // Abort from a progress observer: empty output, and the next update works again.
  {
    vtkNew<vtkSLIMFitter> fitter;
    fitter->SetInputData(slimfittest::Shape::MakeTorus().Cloud(20000, 2));
    fitter->SetTolerance(1e-4);
    int reports = 0;
    vtkNew<vtkCallbackCommand> abort;
    abort->SetClientData(&reports);
    abort->SetCallback(
      [](vtkObject* caller, unsigned long, void* data, void*)
      {
        int* count = static_cast<int*>(data);
        if (++*count == 3)
        {
          static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
        }
      });
    const unsigned long tag = fitter->AddObserver(vtkCommand::ProgressEvent, abort);
    vtkNew<vtkTest::ErrorObserver> warnings;
    fitter->AddObserver(vtkCommand::WarningEvent, warnings);
    fitter->Update();
    Expect(reports >= 3, "abort: progress was reported");
    Expect(warnings->GetWarning(), "abort: a warning says so");
    Expect(fitter->GetOutput()->GetNumberOfPoints() == 0, "abort: empty output");
    fitter->RemoveObserver(tag);
    fitter->Modified();
    fitter->Update();
    Expect(fitter->GetOutput()->GetNumberOfPoints() > 100, "after the abort: a full fit");
  }
  return slimtest::ExitCode();
}
