// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim bench`: the machine's description and the figures' formatting (see SlimBenchFormat.h).
#include "SlimBenchFormat.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace slim
{
namespace bench
{
std::string CpuModel()
{
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
  {
    if (line.rfind("model name", 0) == 0)
    {
      const size_t colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  }
  return "unknown CPU";
}

std::string LoadAverage()
{
  std::ifstream in("/proc/loadavg");
  double a = 0, b = 0, c = 0;
  if (!(in >> a >> b >> c))
  {
    return "n/a";
  }
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << a << " " << b << " " << c;
  return s.str();
}

std::string Fixed(double value, int digits)
{
  if (!std::isfinite(value))
  {
    return "-";
  }
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << value;
  return s.str();
}

std::string Grouped(long long value)
{
  std::string digits = std::to_string(value < 0 ? -value : value);
  std::string out;
  for (size_t i = 0; i < digits.size(); ++i)
  {
    if (i > 0 && (digits.size() - i) % 3 == 0)
    {
      out += ',';
    }
    out += digits[i];
  }
  return value < 0 ? "-" + out : out;
}

void PrintTable(std::ostream& os,
  const std::vector<std::string>& header,
  const std::vector<std::vector<std::string>>& rows)
{
  std::vector<size_t> width(header.size(), 3);
  for (size_t c = 0; c < header.size(); ++c)
  {
    width[c] = std::max(width[c], header[c].size());
    for (const auto& row : rows)
    {
      width[c] = std::max(width[c], c < row.size() ? row[c].size() : 0);
    }
  }
  auto line = [&](const std::vector<std::string>& cells, bool left)
  {
    os << "|";
    for (size_t c = 0; c < header.size(); ++c)
    {
      const std::string cell = c < cells.size() ? cells[c] : "";
      os << " " << (left || c == 0 ? std::left : std::right) << std::setw(int(width[c])) << cell
         << " |";
    }
    os << std::right << "\n";
  };
  line(header, true);
  os << "|";
  for (size_t c = 0; c < header.size(); ++c)
  {
    // Markdown alignment: the first column left, the figures right.
    os << (c == 0 ? ":" : "-") << std::string(width[c], '-') << (c == 0 ? "-" : ":") << "|";
  }
  os << "\n";
  for (const auto& row : rows)
  {
    line(row, false);
  }
}

bool ParseSize(const std::string& text, int out[2])
{
  char extra = 0;
  char s = 0;
  return std::sscanf(text.c_str(), "%d%c%d%c", &out[0], &s, &out[1], &extra) == 3 &&
    (s == 'x' || s == 'X') && out[0] > 0 && out[1] > 0;
}
}
}
