// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file slimIOTestHelpers.h
 * @brief Helpers of the SLIM::IO tests (header only, tests only): a collector for VTK
 * error and warning events, a per-test temporary folder and writers of little-endian
 * binary files. Checks: slimtest::Expect (slimTestUtilities.h).
 */
#ifndef slimIOTestHelpers_h
#define slimIOTestHelpers_h

#include "vtkCommand.h"
#include "vtkObject.h"
#include "vtkTestUtilities.h"

#include <vtksys/SystemTools.hxx>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace slimiotest
{
/// Collects the ErrorEvent / WarningEvent texts of the objects it observes, so that
/// expected errors are checked instead of printed (the test harness fails on "ERROR: ").
class Messages : public vtkCommand
{
public:
  static Messages* New() { return new Messages; }
  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    const std::string text = callData ? static_cast<const char*>(callData) : "";
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(text);
  }
  void Observe(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }
  static bool AnyContains(const std::vector<std::string>& texts, const std::string& fragment)
  {
    for (const std::string& t : texts)
    {
      if (t.find(fragment) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }
  std::string All() const
  {
    std::string all;
    for (const std::string& t : this->Errors)
    {
      all += "[error] " + t;
    }
    for (const std::string& t : this->Warnings)
    {
      all += "[warning] " + t;
    }
    return all;
  }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

/// `<-T folder>/<name>`, created empty (the -T argument or VTK_TEMP_DIR, else ".").
inline std::string TempDir(int argc, char* argv[], const std::string& name)
{
  char* base = vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", ".");
  const std::string dir = std::string(base) + "/" + name;
  delete[] base;
  vtksys::SystemTools::RemoveADirectory(dir);
  vtksys::SystemTools::MakeDirectory(dir);
  return dir;
}

/// Little-endian bytes of an int32 / float32 (the hosts we build on are little-endian;
/// vtkByteSwap is what the reader uses, so the tests state the bytes independently).
inline std::string I32(int32_t v)
{
  unsigned char b[4];
  const uint32_t u = static_cast<uint32_t>(v);
  for (int k = 0; k < 4; ++k)
  {
    b[k] = static_cast<unsigned char>((u >> (8 * k)) & 0xffu);
  }
  return std::string(reinterpret_cast<char*>(b), 4);
}

inline std::string F32(float v)
{
  uint32_t u;
  std::memcpy(&u, &v, 4);
  return I32(static_cast<int32_t>(u));
}

inline std::string F32s(const std::vector<float>& values)
{
  std::string s;
  for (float v : values)
  {
    s += F32(v);
  }
  return s;
}

inline float ReadF32(const std::string& bytes, size_t offset)
{
  uint32_t u = 0;
  for (int k = 0; k < 4; ++k)
  {
    u |= static_cast<uint32_t>(static_cast<unsigned char>(bytes[offset + k])) << (8 * k);
  }
  float v;
  std::memcpy(&v, &u, 4);
  return v;
}

inline void WriteFile(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string ReadFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
} // namespace slimiotest

#endif
