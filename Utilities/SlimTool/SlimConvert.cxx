// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim convert IN OUT`: converts a SLIM tree between .slim2t, .slim2 and .vtp.
#include "SlimCommands.h"
#include "SlimMessages.h"
#include "SlimTreeFile.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSLIMReader.h"
#include "vtkSLIMTree.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace
{
struct ConvertOptions
{
  std::string Input;
  std::string Output;
  std::string InputFormat = "auto";
  std::string OutputFormat = "auto";
  std::string Orientation = "default";
};

int Convert(const ConvertOptions& opt)
{
  const int inFormat = slim::ParseTreeFormat(opt.InputFormat);
  const int outFormat = slim::ParseTreeFormat(opt.OutputFormat);
  const int orientation = slim::ParseOrientation(opt.Orientation);
  if (inFormat < 0 || outFormat < 0)
  {
    return slim::Fail("unknown format '" + (inFormat < 0 ? opt.InputFormat : opt.OutputFormat) +
      "' (use auto, slim2t, slim2 or vtp)");
  }
  if (orientation < 0)
  {
    return slim::Fail("unknown orientation '" + opt.Orientation +
      "' (use default, from-file, oriented or unoriented)");
  }
  std::string why;
  if (!slim::CheckOutputPath("", opt.Output, why))
  {
    return slim::Fail(why);
  }
  vtkNew<vtkSLIMReader> reader;
  reader->SetFormat(inFormat);
  reader->SetOrientation(orientation);
  if (!slim::ReadTree(reader, opt.Input, why))
  {
    return slim::Fail(why);
  }
  vtkPolyData* tree = reader->GetOutput();
  if (!slim::WriteTree(tree, opt.Output, outFormat, why))
  {
    return slim::Fail(why);
  }
  const int written = outFormat != vtkSLIMReader::FORMAT_AUTO
    ? outFormat
    : vtkSLIMReader::GetFormatFromFileName(opt.Output.c_str());
  std::cout << opt.Input << " (" << vtkSLIMReader::GetFormatAsString(reader->GetFormatRead())
            << ", " << reader->GetNumberOfNodes() << " nodes, " << reader->GetNumberOfLeaves()
            << " leaves, " << (vtkSLIMTree::IsOriented(tree) ? "oriented" : "unoriented") << ") -> "
            << opt.Output << " (" << vtkSLIMReader::GetFormatAsString(written) << ")\n";
  if (written == vtkSLIMReader::FORMAT_SLIM2)
  {
    std::cout << "note: .slim2 stores no parents and no errors; a reader rebuilds the "
                 "hierarchy from the ball geometry\n";
  }
  return 0;
}
} // namespace

slim::Command slim::AddConvertCommand(CLI::App& app)
{
  auto opt = std::make_shared<ConvertOptions>();
  CLI::App* cmd = app.add_subcommand(
    "convert", "Convert a SLIM tree between .slim2t, .slim2 and .vtp (format from the extensions)");
  cmd->add_option("IN", opt->Input, "The tree to read")->required();
  cmd->add_option("OUT", opt->Output, "The file to write (replaced only once complete)")
    ->required();
  cmd->add_option("--from", opt->InputFormat, "Format of IN: auto, slim2t, slim2 or vtp");
  cmd->add_option("--to", opt->OutputFormat, "Format of OUT: auto, slim2t, slim2 or vtp");
  cmd->add_option("--orientation",
    opt->Orientation,
    "Oriented flag of the tree: default (.slim2t oriented, others as the file says), "
    "from-file, oriented or unoriented");
  return [opt]() { return Convert(*opt); };
}
