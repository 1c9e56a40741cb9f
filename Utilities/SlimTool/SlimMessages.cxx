// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimMessages.h"

#include "vtkObject.h"
#include "vtksys/SystemTools.hxx"

#include <iostream>
#include <unistd.h>

void slim::MessageCatcher::Execute(vtkObject*, unsigned long event, void* callData)
{
  if (!callData)
  {
    return;
  }
  const std::string text = OneLine(static_cast<const char*>(callData));
  if (event == vtkCommand::ErrorEvent)
  {
    if (this->Error.empty())
    {
      this->Error = text;
    }
  }
  else if (event == vtkCommand::WarningEvent)
  {
    std::cerr << "slim: warning: " << text << std::endl;
  }
}

void slim::MessageCatcher::Watch(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this);
  object->AddObserver(vtkCommand::WarningEvent, this);
}

std::string slim::MessageCatcher::OneLine(std::string text)
{
  const size_t eol = text.find('\n');
  if ((text.compare(0, 10, "ERROR: In ") == 0 || text.compare(0, 12, "Warning: In ") == 0) &&
    eol != std::string::npos)
  {
    text = text.substr(eol + 1);
  }
  const size_t colon = text.find("): ");
  if (colon != std::string::npos)
  {
    text = text.substr(colon + 3);
  }
  for (char& c : text)
  {
    c = (c == '\n') ? ' ' : c;
  }
  while (!text.empty() && text.back() == ' ')
  {
    text.pop_back();
  }
  return text;
}

std::string slim::AboutFile(const std::string& path, const std::string& what)
{
  for (const std::string& prefix : { "'" + path + "': ", path + ": " })
  {
    if (what.compare(0, prefix.size(), prefix) == 0)
    {
      return path + ": " + what.substr(prefix.size());
    }
  }
  return path + ": " + what;
}

bool slim::CheckOutputPath(const std::string& option, const std::string& path, std::string& why)
{
  const std::string name = option.empty() ? path : option + " " + path;
  if (vtksys::SystemTools::FileIsDirectory(path))
  {
    why = name + ": is a folder";
    return false;
  }
  std::string dir = vtksys::SystemTools::GetFilenamePath(path);
  if (dir.empty())
  {
    dir = ".";
  }
  if (!vtksys::SystemTools::FileIsDirectory(dir))
  {
    why = name + ": the folder " + dir +
      (vtksys::SystemTools::FileExists(dir) ? " is not a folder" : " does not exist");
    return false;
  }
  if (access(dir.c_str(), W_OK) != 0)
  {
    why = name + ": the folder " + dir + " is not writable";
    return false;
  }
  return true;
}
