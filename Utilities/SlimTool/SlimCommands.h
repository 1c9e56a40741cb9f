// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Subcommands of the `slim` tool. Each Add<Name>Command registers its options on the
// app and returns a callback run when that subcommand is chosen; the callback returns
// the process exit status.
#ifndef SlimCommands_h
#define SlimCommands_h

#include <functional>
#include <string>

namespace CLI
{
class App;
}

namespace slim
{
using Command = std::function<int()>;

Command AddInfoCommand(CLI::App& app);
Command AddConvertCommand(CLI::App& app);
Command AddFitCommand(CLI::App& app);
Command AddRenderCommand(CLI::App& app);
Command AddBenchCommand(CLI::App& app);
Command AddCompareCommand(CLI::App& app);

// Polygonization (vtkSLIMPolygonizer).
Command AddPolygonizeCommand(CLI::App& app);

/// Print "slim: <message>" on stderr and return the failure exit status.
int Fail(const std::string& message);
}

#endif
