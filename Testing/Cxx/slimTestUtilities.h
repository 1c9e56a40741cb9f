// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file slimTestUtilities.h
 * @brief Small helpers for SLIM's C++ tests (header only, tests only): the one check and
 * exit-code helper (Expect, ExitCode) and the paths of the data files tests read
 * (DataFile: the repository's Data/; SharedFile: ../shared).
 *
 *   slimtest::Expect(tree != nullptr, "the reader gives a tree");
 *   ...
 *   return slimtest::ExitCode();
 *
 * Each test runs in its own process (ctest), so one failure count per process is one per
 * test.
 */
#ifndef slimTestUtilities_h
#define slimTestUtilities_h

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

namespace slimtest
{
/// Checks that failed so far in this process.
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

/// With true, Expect also prints "ok: <what>" on stdout for every check that passes.
inline bool& Verbose()
{
  static bool verbose = false;
  return verbose;
}

/// Counts a failed check and prints "FAILED: <what>" on stderr. Returns `condition`.
inline bool Expect(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << std::endl;
    ++Failures();
  }
  else if (Verbose())
  {
    std::cout << "ok: " << what << "\n";
  }
  return condition;
}

/// The test's exit status: 0 when every check passed, else 1 (after printing how many
/// failed).
inline int ExitCode()
{
  if (Failures() == 0)
  {
    return 0;
  }
  std::cerr << Failures() << " check(s) failed\n";
  return 1;
}

/// Exit status ctest reports as "skipped" (VTK_SKIP_RETURN_CODE).
constexpr int SkipReturnCode = 125;

/// Path of a file in the repository's Data/ folder (env SLIM_DATA_DIR, set by ctest), or ""
/// after printing why when it is missing: Data/ is part of the repository, so a test that
/// needs it fails rather than skips.
inline std::string DataFile(const std::string& name)
{
  const char* dir = std::getenv("SLIM_DATA_DIR");
  if (!dir || !*dir)
  {
    std::cerr << "FAILED: SLIM_DATA_DIR is not set (run the test through ctest)\n";
    return std::string();
  }
  const std::string path = std::string(dir) + "/" + name;
  std::ifstream probe(path, std::ios::binary);
  if (!probe.good())
  {
    std::cerr << "FAILED: " << path << " is missing (Data/generate.py writes it)\n";
    return std::string();
  }
  return path;
}

/// ../shared beside the checkout, as configured (env SLIM_SHARED_DIR); "" when absent.
inline std::string SharedDir()
{
  const char* dir = std::getenv("SLIM_SHARED_DIR");
  if (!dir || !*dir)
  {
    return std::string();
  }
  std::ifstream probe(std::string(dir) + "/README.md");
  return probe.good() ? std::string(dir) : std::string();
}

/// Path of a file under the shared folder (e.g. "data/slim/pai.slim2t"), or "" if the
/// folder or the file is missing; prints why, so the caller can skip.
inline std::string SharedFile(const std::string& relative)
{
  const std::string dir = SharedDir();
  if (dir.empty())
  {
    std::cout << "SKIP: ../shared is not present (SLIM_SHARED_DIR unset or missing)\n";
    return std::string();
  }
  const std::string path = dir + "/" + relative;
  std::ifstream probe(path, std::ios::binary);
  if (!probe.good())
  {
    std::cout << "SKIP: " << path << " is missing\n";
    return std::string();
  }
  return path;
}
} // namespace slimtest

#endif
