// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// How the `slim` subcommands fail: one line "slim: <file or option>: <what>" on stderr and
// exit status 1 (slim::Fail). MessageCatcher turns VTK's multi-line, coloured error and
// warning output of an object into that form; CheckOutputPath refuses an output file whose
// folder is missing or read-only before any work is done.
#ifndef SlimMessages_h
#define SlimMessages_h

#include "vtkCommand.h"

#include <string>

namespace slim
{
/// Keeps the first VTK error of the objects it watches as one line ("message", without
/// VTK's "ERROR: In file, line" header and "Class (0x...): " prefix) and prints their
/// warnings as "slim: warning: ..." on stderr. Nothing reaches VTK's log.
class MessageCatcher : public vtkCommand
{
public:
  static MessageCatcher* New() { return new MessageCatcher; }
  void Execute(vtkObject*, unsigned long event, void* callData) override;

  /// Observes the ErrorEvent and WarningEvent of `object`.
  void Watch(vtkObject* object);

  /// The first error caught, one line; empty if none.
  std::string Error;

  /// VTK's event text as one line: "ERROR: In file, line N\nClass (0x...): message\n\n"
  /// -> "message".
  static std::string OneLine(std::string text);
};

/// `what` as "<path>: <what>": a leading "'path': " or "path: " is kept once, unquoted.
std::string AboutFile(const std::string& path, const std::string& what);

/// Whether `path` can be written as an output file (its folder exists and is writable and
/// it is not a folder itself); false with "<option> <path>: the folder <dir> does not
/// exist" (or "... is not writable", "<option> <path>: is a folder") in `why`. `option` is
/// the option that named it ("-o"), or empty for a positional argument.
bool CheckOutputPath(const std::string& option, const std::string& path, std::string& why);
}

#endif
