// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim bench` and the executables of Utilities/Benchmarks: the machine's description and
// the figures' formatting (SlimBenchFormat.cxx; standard C++ only, no VTK).
#ifndef SlimBenchFormat_h
#define SlimBenchFormat_h

#include <iosfwd>
#include <string>
#include <vector>

namespace slim
{
namespace bench
{
/// The "model name" of /proc/cpuinfo, else "unknown CPU".
std::string CpuModel();
/// The 1, 5 and 15 minute load averages of /proc/loadavg, else "n/a".
std::string LoadAverage();
/// `value` with `digits` decimals, "-" when not finite.
std::string Fixed(double value, int digits);
/// 1234567 -> "1,234,567".
std::string Grouped(long long value);
/// A Markdown table printed with aligned columns (also valid Markdown).
void PrintTable(std::ostream& os,
  const std::vector<std::string>& header,
  const std::vector<std::vector<std::string>>& rows);
/// "WxH" -> out, false unless both are positive.
bool ParseSize(const std::string& text, int out[2]);
}
}

#endif
