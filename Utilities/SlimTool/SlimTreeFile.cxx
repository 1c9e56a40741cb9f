// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimTreeFile.h"

#include "vtkSLIMReader.h"
#include "vtkSLIMWriter.h"

#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <iostream>

namespace
{
// Swallows VTK's error and warning output of one object; warnings go to stderr as one
// line each, errors are taken from the object's GetErrorMessage().
class QuietObserver : public vtkCommand
{
public:
  static QuietObserver* New() { return new QuietObserver; }
  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    if (event != vtkCommand::WarningEvent || !callData)
    {
      return;
    }
    std::string text = static_cast<const char*>(callData);
    // "Warning: In file, line N\nClass (0x...): message\n\n" -> "message"
    const size_t eol = text.find('\n');
    if (text.compare(0, 12, "Warning: In ") == 0 && eol != std::string::npos)
    {
      text = text.substr(eol + 1);
    }
    const size_t colon = text.find("): ");
    if (colon != std::string::npos)
    {
      text = text.substr(colon + 3);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    {
      text.pop_back();
    }
    std::cerr << "slim: warning: " << text << std::endl;
  }
};
} // namespace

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
  vtkNew<QuietObserver> quiet;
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
  vtkNew<QuietObserver> quiet;
  writer->AddObserver(vtkCommand::ErrorEvent, quiet);
  writer->AddObserver(vtkCommand::WarningEvent, quiet);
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
