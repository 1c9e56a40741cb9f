// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// PLY: ascii and binary (either byte order); elements vertex, face, tristrips (others
// skipped). Part of vtkSLIMPointCloudParsers (private to SLIM::IO).
//
// Own parser: on the 100 PLY cases of the damaged corpus (Testing/Cli/fuzz_inputs.py, seed
// of ctest Cli-FitDamagedFiles) VTK 9.1's vtkPLYReader crashed the process on 62 (51
// SIGSEGV, 11 SIGABRT: truncated or garbled ascii) and OpenMesh 9.0's reader on 7 (SIGSEGV),
// with 2 more hanging (case0028, a file this parser reads, over 60 s). Both ignore
// `tristrips` (the intact igea.ply gave no faces of 268686), OpenMesh duplicates
// non-manifold vertices (the intact bunny_res4.ply: 453 -> 798 vertices), and both round
// ascii values to float.
#include "vtkSLIMPointCloudParsers.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace
{
using namespace vtkSLIMPointCloudParsers::Text;

// A scalar of type T from bytes already in host order (no alignment needed).
template<typename T>
double LoadAs(const unsigned char* bytes)
{
  T x;
  std::memcpy(&x, bytes, sizeof(T));
  return static_cast<double>(x);
}

struct PlyType
{
  int Size = 0;
  char Kind = 0; // 'i' signed, 'u' unsigned, 'f' floating
};

bool PlyTypeOf(std::string_view name, PlyType& t)
{
  static const struct
  {
    const char* Name;
    int Size;
    char Kind;
  } types[] = { { "char", 1, 'i' },
    { "int8", 1, 'i' },
    { "uchar", 1, 'u' },
    { "uint8", 1, 'u' },
    { "short", 2, 'i' },
    { "int16", 2, 'i' },
    { "ushort", 2, 'u' },
    { "uint16", 2, 'u' },
    { "int", 4, 'i' },
    { "int32", 4, 'i' },
    { "uint", 4, 'u' },
    { "uint32", 4, 'u' },
    { "float", 4, 'f' },
    { "float32", 4, 'f' },
    { "double", 8, 'f' },
    { "float64", 8, 'f' } };
  for (const auto& entry : types)
  {
    if (name == entry.Name)
    {
      t.Size = entry.Size;
      t.Kind = entry.Kind;
      return true;
    }
  }
  return false;
}

struct PlyProperty
{
  std::string Name;
  bool IsList = false;
  PlyType Count;
  PlyType Value;
};

struct PlyElement
{
  std::string Name;
  uint64_t Count = 0;
  std::vector<PlyProperty> Properties;
};

class PlyBody
{
public:
  enum Format
  {
    Ascii,
    BinaryLittleEndian,
    BinaryBigEndian
  };
  PlyBody(const char* begin, const char* end, Format format)
    : P(begin)
    , End(end)
    , Fmt(format)
  {
    const uint16_t one = 1;
    const bool hostLittle = *reinterpret_cast<const unsigned char*>(&one) == 1;
    this->Swap = format != Ascii && ((format == BinaryLittleEndian) != hostLittle);
  }
  size_t Remaining() const { return static_cast<size_t>(this->End - this->P); }
  Format GetFormat() const { return this->Fmt; }

  // One value; false with Error set at the end of the data or on garbage.
  bool Read(const PlyType& t, double& v)
  {
    if (this->Fmt == Ascii)
    {
      while (this->P < this->End && IsSpace(*this->P))
      {
        ++this->P;
      }
      const char* start = this->P;
      while (this->P < this->End && !IsSpace(*this->P))
      {
        ++this->P;
      }
      if (start == this->P)
      {
        this->Error = "unexpected end of file";
        return false;
      }
      if (!ParseDouble(start, this->P, v))
      {
        this->Error =
          "'" + std::string(start, std::min<size_t>(this->P - start, 20)) + "' is not a number";
        return false;
      }
      return true;
    }
    if (this->Remaining() < static_cast<size_t>(t.Size))
    {
      this->Error = "unexpected end of file";
      return false;
    }
    unsigned char b[8];
    std::memcpy(b, this->P, t.Size);
    this->P += t.Size;
    if (this->Swap)
    {
      std::reverse(b, b + t.Size);
    }
    switch (t.Kind * 16 + t.Size)
    {
      case 'i' * 16 + 1:
        v = LoadAs<int8_t>(b);
        break;
      case 'u' * 16 + 1:
        v = LoadAs<uint8_t>(b);
        break;
      case 'i' * 16 + 2:
        v = LoadAs<int16_t>(b);
        break;
      case 'u' * 16 + 2:
        v = LoadAs<uint16_t>(b);
        break;
      case 'i' * 16 + 4:
        v = LoadAs<int32_t>(b);
        break;
      case 'u' * 16 + 4:
        v = LoadAs<uint32_t>(b);
        break;
      case 'f' * 16 + 4:
        v = LoadAs<float>(b);
        break;
      default:
        v = LoadAs<double>(b);
        break;
    }
    return true;
  }

  std::string Error;

private:
  const char* P;
  const char* End;
  Format Fmt;
  bool Swap = false;
};
} // namespace

namespace vtkSLIMPointCloudParsers
{
//------------------------------------------------------------------------------
RawData ReadPLY(const std::string& data)
{
  RawData raw;
  // Header.
  if (data.compare(0, 3, "ply") != 0 || data.size() < 4 || (data[3] != '\n' && data[3] != '\r'))
  {
    raw.Error = "not a PLY file (no 'ply' magic line)";
    return raw;
  }
  const size_t headerEnd = data.find("end_header");
  if (headerEnd == std::string::npos)
  {
    raw.Error = "no 'end_header': truncated or not a PLY file";
    return raw;
  }
  size_t bodyStart = data.find('\n', headerEnd);
  bodyStart = bodyStart == std::string::npos ? data.size() : bodyStart + 1;
  const std::string header = data.substr(0, headerEnd);
  Lines lines(header);
  std::string_view line;
  std::vector<std::string_view> tok;
  std::vector<PlyElement> elements;
  int format = -1;
  lines.Next(line); // "ply"
  while (lines.Next(line))
  {
    Tokenize(line, tok);
    if (tok.empty() || tok[0] == "comment" || tok[0] == "obj_info")
    {
      continue;
    }
    const std::string where = "header " + AtLine(lines.LineNumber());
    if (tok[0] == "format" && tok.size() >= 2)
    {
      format = tok[1] == "ascii"           ? PlyBody::Ascii
        : tok[1] == "binary_little_endian" ? PlyBody::BinaryLittleEndian
        : tok[1] == "binary_big_endian"    ? PlyBody::BinaryBigEndian
                                           : -2;
      if (format == -2)
      {
        raw.Error = where + "unknown format '" + std::string(tok[1]) + "'";
        return raw;
      }
    }
    else if (tok[0] == "element" && tok.size() == 3)
    {
      long long count = 0;
      if (!ParseIndex(tok[2], count) || count < 0)
      {
        raw.Error = where + "bad element count '" + std::string(tok[2]) + "'";
        return raw;
      }
      elements.push_back(PlyElement{ std::string(tok[1]), static_cast<uint64_t>(count), {} });
    }
    else if (tok[0] == "property" && !elements.empty())
    {
      PlyProperty p;
      bool ok = false;
      if (tok.size() == 5 && tok[1] == "list")
      {
        p.IsList = true;
        p.Name = std::string(tok[4]);
        ok = PlyTypeOf(tok[2], p.Count) && p.Count.Kind != 'f' && PlyTypeOf(tok[3], p.Value);
      }
      else if (tok.size() == 3)
      {
        p.Name = std::string(tok[2]);
        ok = PlyTypeOf(tok[1], p.Value);
      }
      if (!ok)
      {
        raw.Error = where + "bad property '" + std::string(line.substr(0, 60)) + "'";
        return raw;
      }
      elements.back().Properties.push_back(p);
    }
    else
    {
      raw.Error = where + "unexpected '" + std::string(line.substr(0, 60)) + "'";
      return raw;
    }
  }
  if (format < 0)
  {
    raw.Error = "the header has no 'format' line";
    return raw;
  }

  // Body.
  PlyBody body(
    data.data() + bodyStart, data.data() + data.size(), static_cast<PlyBody::Format>(format));
  bool sawVertex = false;
  std::vector<double> values;
  std::vector<vtkIdType> ids;
  for (const PlyElement& e : elements)
  {
    if (e.Properties.empty() || e.Count == 0)
    {
      sawVertex = sawVertex || e.Name == "vertex";
      continue;
    }
    // Refuse counts the rest of the file cannot hold (before allocating anything).
    double minBytes = 0.0;
    for (const PlyProperty& p : e.Properties)
    {
      minBytes += body.GetFormat() == PlyBody::Ascii ? 2.0 : (p.IsList ? p.Count : p.Value).Size;
    }
    if (static_cast<double>(e.Count) * minBytes > body.Remaining() + 1.0)
    {
      raw.Error = "element '" + e.Name + "' has " + std::to_string(e.Count) +
        " entries, more than the rest of the file can hold: truncated or garbage";
      return raw;
    }
    const bool isVertex = e.Name == "vertex";
    const bool isFace = e.Name == "face";
    const bool isStrips = e.Name == "tristrips";
    int slot[6] = { -1, -1, -1, -1, -1, -1 }; // x y z nx ny nz
    int indexList = -1;
    static const char* names[6] = { "x", "y", "z", "nx", "ny", "nz" };
    for (int k = 0; k < static_cast<int>(e.Properties.size()); ++k)
    {
      const PlyProperty& p = e.Properties[k];
      for (int c = 0; isVertex && !p.IsList && c < 6; ++c)
      {
        slot[c] = p.Name == names[c] ? k : slot[c];
      }
      if ((isFace || isStrips) && p.IsList &&
        (p.Name == "vertex_indices" || p.Name == "vertex_index"))
      {
        indexList = k;
      }
    }
    if (isVertex)
    {
      if (sawVertex)
      {
        raw.Error = "more than one 'vertex' element";
        return raw;
      }
      sawVertex = true;
      if (slot[0] < 0 || slot[1] < 0 || slot[2] < 0)
      {
        raw.Error = "the 'vertex' element has no x, y, z properties";
        return raw;
      }
      const bool normals = slot[3] >= 0 && slot[4] >= 0 && slot[5] >= 0;
      if (!normals && (slot[3] >= 0 || slot[4] >= 0 || slot[5] >= 0))
      {
        raw.Notes.push_back("incomplete nx, ny, nz properties: ignored");
      }
      raw.Points.reserve(3 * e.Count);
      if (normals)
      {
        raw.Normals.reserve(3 * e.Count);
      }
      values.resize(e.Properties.size());
      for (uint64_t r = 0; r < e.Count; ++r)
      {
        for (size_t k = 0; k < e.Properties.size(); ++k)
        {
          const PlyProperty& p = e.Properties[k];
          double count = 0.0;
          if (!p.IsList)
          {
            if (!body.Read(p.Value, values[k]))
            {
              raw.Error = "vertex " + std::to_string(r) + ": " + body.Error;
              return raw;
            }
            continue;
          }
          if (!body.Read(p.Count, count) || count < 0 || count != std::floor(count) ||
            count > static_cast<double>(body.Remaining()))
          {
            raw.Error = "vertex " + std::to_string(r) + ": bad list";
            return raw;
          }
          double skip;
          for (long long c = 0; c < static_cast<long long>(count); ++c)
          {
            if (!body.Read(p.Value, skip))
            {
              raw.Error = "vertex " + std::to_string(r) + ": " + body.Error;
              return raw;
            }
          }
        }
        for (int c = 0; c < 3; ++c)
        {
          raw.Points.push_back(values[slot[c]]);
        }
        for (int c = 3; normals && c < 6; ++c)
        {
          raw.Normals.push_back(values[slot[c]]);
        }
      }
      continue;
    }
    // Face, tristrips or an element to skip.
    for (uint64_t r = 0; r < e.Count; ++r)
    {
      for (int k = 0; k < static_cast<int>(e.Properties.size()); ++k)
      {
        const PlyProperty& p = e.Properties[k];
        double v = 0.0;
        if (!p.IsList)
        {
          if (!body.Read(p.Value, v))
          {
            raw.Error = e.Name + " " + std::to_string(r) + ": " + body.Error;
            return raw;
          }
          continue;
        }
        double count = 0.0;
        if (!body.Read(p.Count, count) || count < 0 || count != std::floor(count) ||
          count > static_cast<double>(body.Remaining()))
        {
          raw.Error = e.Name + " " + std::to_string(r) + ": bad list length";
          return raw;
        }
        const bool keep = k == indexList;
        ids.clear();
        for (long long c = 0; c < static_cast<long long>(count); ++c)
        {
          if (!body.Read(p.Value, v))
          {
            raw.Error = e.Name + " " + std::to_string(r) + ": " + body.Error;
            return raw;
          }
          if (keep)
          {
            if (v != std::floor(v) || std::fabs(v) > 9e15)
            {
              raw.Error = e.Name + " " + std::to_string(r) + ": bad vertex index";
              return raw;
            }
            ids.push_back(static_cast<vtkIdType>(v));
          }
        }
        if (keep && isFace)
        {
          raw.AddFace(ids.data(), ids.size());
        }
        else if (keep && isStrips)
        {
          // Triangle strips, -1 restarts a strip; every other triangle is reversed.
          size_t start = 0;
          for (size_t i = 0; i <= ids.size(); ++i)
          {
            if (i < ids.size() && ids[i] >= 0)
            {
              if (i - start >= 2)
              {
                const bool odd = ((i - start) % 2) == 1;
                const vtkIdType tri[3] = {
                  odd ? ids[i - 1] : ids[i - 2], odd ? ids[i - 2] : ids[i - 1], ids[i]
                };
                if (tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2])
                {
                  raw.AddFace(tri, 3);
                }
              }
              continue;
            }
            if (i < ids.size() && ids[i] != -1)
            {
              raw.Error = "tristrips: bad index " + std::to_string(ids[i]);
              return raw;
            }
            start = i + 1;
          }
        }
      }
    }
  }
  if (!sawVertex)
  {
    raw.Error = "no 'vertex' element";
    return raw;
  }
  raw.CheckFaces();
  return raw;
}
} // namespace vtkSLIMPointCloudParsers
