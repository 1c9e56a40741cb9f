// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The one check of the `slim` tool's numeric options: a CLI11 validator that reads the
// value as a number and refuses NaN, infinities and values out of the option's interval,
// with one message style: "--tolerance: must be a finite number in (0, 1], got nan"
// (SlimMain.cxx prints it as one line prefixed "slim: " and exits 1).
#ifndef SlimOptions_h
#define SlimOptions_h

#include "SlimBenchFormat.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>

namespace slim
{
/// A number (an integer if `integer`) in the interval from `lo` to `hi`, each end closed
/// unless `loOpen` / `hiOpen`; an infinite end is no bound. NaN and infinities never pass.
inline CLI::Validator NumberIn(double lo,
  double hi,
  bool loOpen = false,
  bool hiOpen = false,
  bool integer = false)
{
  std::ostringstream want;
  want.precision(12);
  want << "must be " << (integer ? "an integer" : "a finite number");
  if (std::isfinite(lo) && std::isfinite(hi))
  {
    want << " in " << (loOpen ? "(" : "[") << lo << ", " << hi << (hiOpen ? ")" : "]");
  }
  else if (std::isfinite(lo))
  {
    want << (loOpen ? " > " : " >= ") << lo;
  }
  else if (std::isfinite(hi))
  {
    want << (hiOpen ? " < " : " <= ") << hi;
  }
  const std::string description = want.str();
  return CLI::Validator(
    [=](std::string& text) -> std::string
    {
      const char* begin = text.c_str();
      char* end = nullptr;
      const double value = std::strtod(begin, &end);
      const bool number = end != begin && *end == '\0';
      const bool inside = number && std::isfinite(value) && (loOpen ? value > lo : value >= lo) &&
        (hiOpen ? value < hi : value <= hi) && (!integer || value == std::floor(value));
      return inside ? std::string() : description + ", got " + text;
    },
    description);
}

constexpr double Unbounded = std::numeric_limits<double>::infinity();

/// Any finite number.
inline CLI::Validator Finite()
{
  return NumberIn(-Unbounded, Unbounded);
}

/// A finite number > 0.
inline CLI::Validator Positive()
{
  return NumberIn(0.0, Unbounded, true);
}

/// A finite number >= 0.
inline CLI::Validator NonNegative()
{
  return NumberIn(0.0, Unbounded);
}

/// A finite number in [lo, hi].
inline CLI::Validator Range(double lo, double hi)
{
  return NumberIn(lo, hi);
}

/// An integer in [lo, hi].
inline CLI::Validator IntegerRange(double lo, double hi)
{
  return NumberIn(lo, hi, false, false, true);
}

/// An image size WxH (bench::ParseSize), both positive.
inline CLI::Validator ImageSize()
{
  const std::string description = "must be WxH with W and H > 0 (e.g. 512x512)";
  return CLI::Validator(
    [=](std::string& text) -> std::string
    {
      int size[2];
      return bench::ParseSize(text, size) ? std::string() : description + ", got " + text;
    },
    description);
}

/// A fit tolerance, relative to the bounding-box diagonal: (0, 1].
inline CLI::Validator Tolerance()
{
  return NumberIn(0.0, 1.0, true);
}
}

#endif
