// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimTreeFile.h"
#include "SlimMessages.h"

#include "vtkSLIMFitter.h"
#include "vtkSLIMPointCloudReader.h"
#include "vtkSLIMReader.h"
#include "vtkSLIMWriter.h"

#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSLIMTree.h"
#include "vtkSmartPointer.h"

#include <chrono>
#include <iostream>

int slim::ParseTreeFormat(const std::string& name)
{
  for (int f = vtkSLIMReader::FORMAT_AUTO; f <= vtkSLIMReader::FORMAT_VTP; ++f)
  {
    if (name == vtkSLIMReader::GetFormatAsString(f))
    {
      return f;
    }
  }
  return -1;
}

int slim::ParseOrientation(const std::string& name)
{
  const char* names[] = { "default", "from-file", "oriented", "unoriented" };
  for (int o = 0; o < 4; ++o)
  {
    if (name == names[o])
    {
      return o;
    }
  }
  return -1;
}

bool slim::ReadTree(vtkSLIMReader* reader, const std::string& path, std::string& why)
{
  vtkNew<slim::MessageCatcher> quiet;
  const unsigned long e = reader->AddObserver(vtkCommand::ErrorEvent, quiet);
  const unsigned long w = reader->AddObserver(vtkCommand::WarningEvent, quiet);
  reader->SetFileName(path.c_str());
  reader->Update();
  reader->RemoveObserver(e);
  reader->RemoveObserver(w);
  why = reader->GetErrorMessage();
  return why.empty();
}

bool slim::WriteTree(vtkPolyData* tree, const std::string& path, int format, std::string& why)
{
  vtkNew<vtkSLIMWriter> writer;
  vtkNew<slim::MessageCatcher> quiet;
  quiet->Watch(writer);
  writer->SetInputData(tree);
  writer->SetFileName(path.c_str());
  writer->SetFormat(format);
  const bool ok = writer->Write() != 0;
  why = writer->GetErrorMessage();
  if (!ok && why.empty())
  {
    why = path + ": the write failed";
  }
  return ok && why.empty();
}

bool slim::LoadTreeOrFit(const std::string& path,
  double tolerance,
  LoadedSurface& out,
  std::string& why,
  const FitChoices& fit)
{
  out = LoadedSurface();
  const int format = vtkSLIMReader::GetFormatFromFileName(path.c_str());
  // Errors as one line, not VTK's log (the reader's and the fitter's).
  vtkNew<slim::MessageCatcher> messages;
  vtkSmartPointer<vtkPolyData> cloud;
  if (format != vtkSLIMReader::FORMAT_AUTO)
  {
    vtkNew<vtkSLIMReader> reader;
    std::string readWhy;
    if (slim::ReadTree(reader, path, readWhy))
    {
      out.Tree = reader->GetOutput();
      return true;
    }
    // Only a .vtp that parsed but is not a tree may hold points to fit; a damaged one
    // keeps the reader's reason.
    if (format != vtkSLIMReader::FORMAT_VTP ||
      readWhy.find("not a valid SLIM tree") == std::string::npos)
    {
      why = readWhy;
      return false;
    }
    // A .vtp that is not a tree: oriented points to fit (as `slim fit` takes them), unless
    // it carries a tree's arrays (a damaged tree: the reader's reason, not "no normals").
    std::string xmlWhy;
    cloud = vtkSLIMReader::ReadXMLPolyData(path.c_str(), xmlWhy);
    vtkPointData* pd = cloud ? cloud->GetPointData() : nullptr;
    if (!pd || pd->GetAbstractArray(vtkSLIMTree::RadiusArrayName()) ||
      pd->GetAbstractArray(vtkSLIMTree::CoefficientsArrayName()))
    {
      why = readWhy;
      return false;
    }
    if (cloud->GetNumberOfPoints() == 0 || (!pd->GetArray("Normals") && !pd->GetNormals()))
    {
      why = readWhy + "; nor oriented points (no points or no 'Normals' point array)";
      return false;
    }
  }
  else
  {
    vtkNew<vtkSLIMPointCloudReader> points;
    messages->Watch(points);
    points->SetFileName(path.c_str());
    points->KeepFacesOn(); // as `slim fit`: the fitter samples a mesh's faces
    points->Update();
    cloud = points->GetOutput();
    if (!messages->Error.empty())
    {
      why = slim::AboutFile(path, messages->Error);
      return false;
    }
  }
  if (!cloud || cloud->GetNumberOfPoints() == 0)
  {
    why = "cannot read '" + path + "' as a SLIM tree, a mesh or a point cloud";
    return false;
  }
  vtkNew<vtkSLIMFitter> fitter;
  messages->Watch(fitter);
  fitter->SetInputData(cloud);
  fitter->SetTolerance(tolerance);
  if (fit.Sharp >= 0)
  {
    fitter->SetSharpFeatures(fit.Sharp != 0);
  }
  fitter->SetSampleFaces(fit.SampleFaces);
  fitter->ComputeBlendedErrorOff();
  const auto start = std::chrono::steady_clock::now();
  fitter->Update();
  out.FitSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.FittedPoints = fitter->GetNumberOfFittedPoints();
  out.Tree = fitter->GetOutput();
  if (!messages->Error.empty() || !out.Tree || out.Tree->GetNumberOfPoints() == 0)
  {
    why = messages->Error.empty() ? "fitting '" + path + "' gave no tree"
                                  : slim::AboutFile(path, messages->Error);
    out.Tree = nullptr;
    return false;
  }
  return true;
}
