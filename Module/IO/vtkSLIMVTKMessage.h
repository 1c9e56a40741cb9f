// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkSLIMVTKMessage.h
 * @brief   The text of a VTK error or warning event without VTK's header (private).
 *
 * vtkErrorMacro's event data is "ERROR: In FILE, line N\nClass (0x...): message\n\n"; the
 * IO classes pass on only "message", on one line, in their own one-line errors.
 */
#ifndef vtkSLIMVTKMessage_h
#define vtkSLIMVTKMessage_h

#include <cctype> // for std::isspace
#include <string> // for std::string

namespace slimio
{
inline std::string VTKMessageText(const char* callData)
{
  std::string text = callData ? callData : "";
  if (text.compare(0, 10, "ERROR: In ") == 0 || text.compare(0, 12, "Warning: In ") == 0)
  {
    const size_t eol = text.find('\n');
    text = eol == std::string::npos ? std::string() : text.substr(eol + 1);
  }
  const size_t colon = text.find("): ");
  if (colon != std::string::npos && colon < text.find('\n'))
  {
    text = text.substr(colon + 3);
  }
  for (char& c : text)
  {
    c = c == '\n' || c == '\r' ? ' ' : c;
  }
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
  {
    text.pop_back();
  }
  return text;
}
} // namespace slimio

#endif
