// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim`: fit, inspect, convert, render and benchmark SLIM surfaces.
#include "SlimCommands.h"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <map>

int slim::Fail(const std::string& message)
{
  std::cerr << "slim: " << message << std::endl;
  return 1;
}

namespace
{
/// CLI11's parse errors as the tool's other bad input: one line "slim: <what>" on stderr
/// and exit status 1; --help and --version (CLI11's "errors" with status 0) print as usual.
int ParseFailure(const CLI::App& app, const CLI::ParseError& e)
{
  if (e.get_exit_code() == 0)
  {
    return app.exit(e);
  }
  std::string what = e.what();
  for (char& c : what)
  {
    c = c == '\n' ? ' ' : c;
  }
  while (!what.empty() && what.back() == ' ')
  {
    what.pop_back();
  }
  return slim::Fail(what);
}
}

int main(int argc, char* argv[])
{
  CLI::App app{ "SLIM-VTK " SLIM_VERSION
                ": sparse low-degree implicit surfaces, ray cast on the GPU with VTK" };
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("slim ") + SLIM_VERSION);

  std::map<const CLI::App*, slim::Command> commands;
  auto add = [&](slim::Command (*adder)(CLI::App&))
  {
    const size_t before = app.get_subcommands({}).size();
    slim::Command cmd = adder(app);
    commands[app.get_subcommands({})[before]] = std::move(cmd);
  };
  add(&slim::AddInfoCommand);
  add(&slim::AddConvertCommand);
  add(&slim::AddFitCommand);
  add(&slim::AddRenderCommand);
  add(&slim::AddBenchCommand);
  add(&slim::AddCompareCommand);
  // Polygonization.
  add(&slim::AddPolygonizeCommand);

  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    return ParseFailure(app, e);
  }
  // Last resort: whatever a command lets through (an allocation failure, an exception
  // thrown inside VTK) is one line and exit 1, never an abort.
  try
  {
    for (auto& entry : commands)
    {
      if (entry.first->parsed())
      {
        return entry.second();
      }
    }
  }
  catch (const std::exception& e)
  {
    return slim::Fail(e.what());
  }
  catch (...)
  {
    return slim::Fail("unknown exception");
  }
  return slim::Fail("no subcommand");
}
