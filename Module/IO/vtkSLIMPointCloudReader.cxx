// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMPointCloudReader.h"

#include "vtkSLIMDisjointSets.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSLIMNormalEstimation.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkSTLReader.h"
#include "vtkStaticPointLocator.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

vtkStandardNewMacro(vtkSLIMPointCloudReader);

namespace
{
// A scalar of type T from bytes already in host order (no alignment needed).
template <typename T>
double LoadAs(const unsigned char* bytes)
{
  T x;
  std::memcpy(&x, bytes, sizeof(T));
  return static_cast<double>(x);
}

//------------------------------------------------------------------------------
// What a parser hands over: points, optional per-point normals, polygons.
struct RawData
{
  std::vector<double> Points;  // xyz
  std::vector<double> Normals; // xyz per point, or empty
  std::vector<vtkIdType> FaceOffsets{ 0 };
  std::vector<vtkIdType> FaceIds;
  vtkIdType DegenerateFaces = 0;  // faces with fewer than 3 distinct vertices, skipped
  std::string Error;              // non-empty: the file is unusable
  std::vector<std::string> Notes; // things worth a warning

  vtkIdType NumberOfPoints() const { return static_cast<vtkIdType>(this->Points.size() / 3); }
  vtkIdType NumberOfFaces() const { return static_cast<vtkIdType>(this->FaceOffsets.size()) - 1; }
  bool HasNormals() const { return !this->Normals.empty(); }
  void AddFace(const vtkIdType* ids, size_t n)
  {
    // Drop repeated consecutive vertices (collapsed edges); need 3 distinct.
    const size_t start = this->FaceIds.size();
    for (size_t i = 0; i < n; ++i)
    {
      if (this->FaceIds.size() == start || this->FaceIds.back() != ids[i])
      {
        this->FaceIds.push_back(ids[i]);
      }
    }
    while (this->FaceIds.size() > start + 1 && this->FaceIds.back() == this->FaceIds[start])
    {
      this->FaceIds.pop_back();
    }
    if (this->FaceIds.size() - start < 3)
    {
      this->FaceIds.resize(start);
      ++this->DegenerateFaces;
      return;
    }
    this->FaceOffsets.push_back(static_cast<vtkIdType>(this->FaceIds.size()));
  }
  // Range check of all face indices against the final point count.
  bool CheckFaces()
  {
    const vtkIdType n = this->NumberOfPoints();
    for (const vtkIdType id : this->FaceIds)
    {
      if (id < 0 || id >= n)
      {
        this->Error = "a face refers to vertex " + std::to_string(id) + ", but there are " +
          std::to_string(n) + " vertices";
        return false;
      }
    }
    return true;
  }
};

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string Extension(const char* fileName)
{
  return fileName ? Lower(std::filesystem::path(fileName).extension().string()) : std::string();
}

bool Slurp(const std::string& path, std::string& data, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    error = "cannot open the file";
    return false;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size < 0)
  {
    error = "cannot read the file";
    return false;
  }
  data.resize(static_cast<size_t>(size));
  if (size > 0 && !in.read(&data[0], size))
  {
    error = "cannot read the file";
    return false;
  }
  return true;
}

// A number spanning exactly [b, e).
bool ParseDouble(const char* b, const char* e, double& v)
{
  if (b < e && *b == '+')
  {
    ++b;
  }
  if (b == e)
  {
    return false;
  }
  const auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e;
}

bool ParseDouble(std::string_view s, double& v)
{
  return ParseDouble(s.data(), s.data() + s.size(), v);
}

// A whole number that fits a vtkIdType.
bool ParseIndex(std::string_view s, long long& v)
{
  const char* b = s.data();
  const char* e = b + s.size();
  if (b < e && *b == '+')
  {
    ++b;
  }
  if (b == e)
  {
    return false;
  }
  const auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e;
}

bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

// Lines of a text buffer, with their numbers (1-based).
class Lines
{
public:
  explicit Lines(const std::string& text)
    : Text(text)
  {
  }
  bool Next(std::string_view& line)
  {
    if (this->Pos >= this->Text.size())
    {
      return false;
    }
    size_t end = this->Text.find('\n', this->Pos);
    if (end == std::string::npos)
    {
      end = this->Text.size();
    }
    line = std::string_view(this->Text).substr(this->Pos, end - this->Pos);
    this->Pos = end + 1;
    ++this->Number;
    return true;
  }
  size_t LineNumber() const { return this->Number; }

private:
  const std::string& Text;
  size_t Pos = 0;
  size_t Number = 0;
};

// Whitespace-separated tokens of a line, up to a comment character (0: none).
void Tokenize(std::string_view line,
  std::vector<std::string_view>& tokens,
  char comment = 0,
  bool commaIsSpace = false)
{
  tokens.clear();
  size_t i = 0;
  const size_t n = line.size();
  auto space = [&](char c) { return IsSpace(c) || (commaIsSpace && c == ','); };
  while (i < n)
  {
    while (i < n && space(line[i]))
    {
      ++i;
    }
    if (i >= n || (comment && line[i] == comment))
    {
      return;
    }
    const size_t start = i;
    while (i < n && !space(line[i]) && !(comment && line[i] == comment))
    {
      ++i;
    }
    tokens.push_back(line.substr(start, i - start));
  }
}

std::string AtLine(size_t line)
{
  return "line " + std::to_string(line) + ": ";
}

bool HasNul(const std::string& data)
{
  return data.find('\0') != std::string::npos;
}

//------------------------------------------------------------------------------
// XYZ / NPTS / PWN: `x y z [nx ny nz]` per line; '#' starts a comment.
RawData ReadXYZ(const std::string& data)
{
  RawData raw;
  if (HasNul(data))
  {
    raw.Error = "binary data in a text point file";
    return raw;
  }
  Lines lines(data);
  std::string_view line;
  std::vector<std::string_view> tok;
  size_t columns = 0;
  while (lines.Next(line))
  {
    Tokenize(line, tok, '#', true);
    if (tok.empty())
    {
      continue;
    }
    if (columns == 0)
    {
      if (tok.size() != 3 && tok.size() != 6)
      {
        raw.Error = AtLine(lines.LineNumber()) + std::to_string(tok.size()) +
          " values; expected 3 (x y z) or 6 (x y z nx ny nz)";
        return raw;
      }
      columns = tok.size();
    }
    else if (tok.size() != columns)
    {
      raw.Error = AtLine(lines.LineNumber()) + std::to_string(tok.size()) + " values; expected " +
        std::to_string(columns) + " as on the first data line";
      return raw;
    }
    double v[6];
    for (size_t c = 0; c < columns; ++c)
    {
      if (!ParseDouble(tok[c], v[c]))
      {
        raw.Error = AtLine(lines.LineNumber()) + "'" + std::string(tok[c]) + "' is not a number";
        return raw;
      }
    }
    raw.Points.insert(raw.Points.end(), v, v + 3);
    if (columns == 6)
    {
      raw.Normals.insert(raw.Normals.end(), v + 3, v + 6);
    }
  }
  return raw;
}

//------------------------------------------------------------------------------
// OFF (ascii): [ST][C][N]OFF, counts, vertex lines, face lines `n i1 .. in [colour]`.
RawData ReadOFF(const std::string& data)
{
  RawData raw;
  if (HasNul(data))
  {
    raw.Error = "binary data (binary OFF is not supported)";
    return raw;
  }
  Lines lines(data);
  std::string_view line;
  std::vector<std::string_view> tok;
  auto nextTokens = [&]()
  {
    while (lines.Next(line))
    {
      Tokenize(line, tok, '#');
      if (!tok.empty())
      {
        return true;
      }
    }
    return false;
  };
  if (!nextTokens())
  {
    raw.Error = "empty file";
    return raw;
  }
  std::string keyword(tok[0]);
  bool hasNormals = false;
  {
    std::string k = keyword;
    if (k.rfind("ST", 0) == 0)
    {
      k.erase(0, 2);
    }
    if (!k.empty() && k[0] == 'C')
    {
      k.erase(0, 1);
    }
    if (!k.empty() && k[0] == 'N')
    {
      hasNormals = true;
      k.erase(0, 1);
    }
    if (k != "OFF")
    {
      raw.Error = "not an OFF file (first keyword '" + keyword.substr(0, 20) +
        "'; supported: OFF, COFF, NOFF, STOFF and combinations)";
      return raw;
    }
  }
  std::vector<std::string_view> counts(tok.begin() + 1, tok.end());
  if (!counts.empty() && counts[0] == "BINARY")
  {
    raw.Error = "binary OFF is not supported";
    return raw;
  }
  if (counts.empty())
  {
    if (!nextTokens())
    {
      raw.Error = "truncated: no vertex and face counts";
      return raw;
    }
    counts = tok;
  }
  long long nv = 0, nf = 0;
  if (counts.size() < 2 || !ParseIndex(counts[0], nv) || !ParseIndex(counts[1], nf) || nv < 0 ||
    nf < 0)
  {
    raw.Error = AtLine(lines.LineNumber()) + "bad counts (expected 'vertices faces edges')";
    return raw;
  }
  // Each vertex line takes at least 6 bytes, each face line at least 8.
  if (static_cast<double>(nv) * 6 + static_cast<double>(nf) * 8 > data.size() + 16.0)
  {
    raw.Error = "the counts (" + std::to_string(nv) + " vertices, " + std::to_string(nf) +
      " faces) do not fit in the file: truncated or garbage";
    return raw;
  }
  const size_t need = hasNormals ? 6 : 3;
  raw.Points.reserve(3 * nv);
  if (hasNormals)
  {
    raw.Normals.reserve(3 * nv);
  }
  for (long long i = 0; i < nv; ++i)
  {
    if (!nextTokens())
    {
      raw.Error = "truncated: " + std::to_string(i) + " of " + std::to_string(nv) + " vertices";
      return raw;
    }
    double v[6];
    if (tok.size() < need)
    {
      raw.Error = AtLine(lines.LineNumber()) + "a vertex needs " + std::to_string(need) + " values";
      return raw;
    }
    for (size_t c = 0; c < need; ++c)
    {
      if (!ParseDouble(tok[c], v[c]))
      {
        raw.Error = AtLine(lines.LineNumber()) + "'" + std::string(tok[c]) + "' is not a number";
        return raw;
      }
    }
    raw.Points.insert(raw.Points.end(), v, v + 3);
    if (hasNormals)
    {
      raw.Normals.insert(raw.Normals.end(), v + 3, v + 6);
    }
  }
  std::vector<vtkIdType> ids;
  for (long long f = 0; f < nf; ++f)
  {
    if (!nextTokens())
    {
      raw.Error = "truncated: " + std::to_string(f) + " of " + std::to_string(nf) + " faces";
      return raw;
    }
    long long n = 0;
    if (!ParseIndex(tok[0], n) || n < 0 || static_cast<size_t>(n) + 1 > tok.size())
    {
      raw.Error = AtLine(lines.LineNumber()) + "bad face (expected 'n i1 ... in')";
      return raw;
    }
    ids.resize(n);
    for (long long c = 0; c < n; ++c)
    {
      long long id = 0;
      if (!ParseIndex(tok[c + 1], id))
      {
        raw.Error =
          AtLine(lines.LineNumber()) + "'" + std::string(tok[c + 1]) + "' is not an index";
        return raw;
      }
      ids[c] = static_cast<vtkIdType>(id);
    }
    raw.AddFace(ids.data(), ids.size());
  }
  raw.CheckFaces();
  return raw;
}

//------------------------------------------------------------------------------
// OBJ: v, vn, f; everything else (vt, g, o, s, usemtl, mtllib, l, p) is ignored.
RawData ReadOBJ(const std::string& data)
{
  RawData raw;
  if (HasNul(data))
  {
    raw.Error = "binary data in an OBJ file";
    return raw;
  }
  Lines lines(data);
  std::string_view line;
  std::vector<std::string_view> tok;
  std::vector<double> vn;
  std::vector<vtkIdType> cornerNormal; // per face corner, -1 if none
  std::vector<vtkIdType> ids;
  while (lines.Next(line))
  {
    Tokenize(line, tok, '#');
    if (tok.empty())
    {
      continue;
    }
    const std::string_view key = tok[0];
    if (key == "v" || key == "vn")
    {
      double v[3];
      if (tok.size() < 4 || !ParseDouble(tok[1], v[0]) || !ParseDouble(tok[2], v[1]) ||
        !ParseDouble(tok[3], v[2]))
      {
        raw.Error =
          AtLine(lines.LineNumber()) + "bad '" + std::string(key) + "' line (expected 3 numbers)";
        return raw;
      }
      std::vector<double>& target = key == "v" ? raw.Points : vn;
      target.insert(target.end(), v, v + 3);
    }
    else if (key == "f")
    {
      if (tok.size() < 4)
      {
        ++raw.DegenerateFaces;
        continue;
      }
      ids.clear();
      const long long nvSoFar = static_cast<long long>(raw.Points.size() / 3);
      const long long nnSoFar = static_cast<long long>(vn.size() / 3);
      for (size_t c = 1; c < tok.size(); ++c)
      {
        const std::string_view corner = tok[c];
        const size_t slash = corner.find('/');
        long long v = 0;
        if (!ParseIndex(corner.substr(0, slash), v) || v == 0)
        {
          raw.Error = AtLine(lines.LineNumber()) + "bad face corner '" + std::string(corner) + "'";
          return raw;
        }
        v = v > 0 ? v - 1 : nvSoFar + v; // negative: relative to the vertices so far
        long long n = -1;
        const size_t slash2 = slash == std::string_view::npos ? slash : corner.find('/', slash + 1);
        if (slash2 != std::string_view::npos && slash2 + 1 < corner.size())
        {
          if (!ParseIndex(corner.substr(slash2 + 1), n) || n == 0)
          {
            raw.Error =
              AtLine(lines.LineNumber()) + "bad normal index in '" + std::string(corner) + "'";
            return raw;
          }
          n = n > 0 ? n - 1 : nnSoFar + n;
          if (n < 0 || n >= nnSoFar)
          {
            raw.Error = AtLine(lines.LineNumber()) + "normal index out of range in '" +
              std::string(corner) + "'";
            return raw;
          }
        }
        ids.push_back(static_cast<vtkIdType>(v));
        cornerNormal.push_back(static_cast<vtkIdType>(n));
      }
      const vtkIdType before = raw.NumberOfFaces();
      raw.AddFace(ids.data(), ids.size());
      if (raw.NumberOfFaces() == before) // skipped
      {
        cornerNormal.resize(cornerNormal.size() - ids.size());
      }
      else if (raw.FaceIds.size() - raw.FaceOffsets[before] != ids.size())
      {
        // Collapsed corners were removed from the face: keep normals in step.
        std::vector<vtkIdType> kept;
        const size_t base = cornerNormal.size() - ids.size();
        size_t j = 0;
        for (vtkIdType k = raw.FaceOffsets[before]; k < raw.FaceOffsets[before + 1]; ++k)
        {
          while (ids[j] != raw.FaceIds[k])
          {
            ++j;
          }
          kept.push_back(cornerNormal[base + j]);
          ++j;
        }
        cornerNormal.resize(base);
        cornerNormal.insert(cornerNormal.end(), kept.begin(), kept.end());
      }
    }
  }
  if (!raw.CheckFaces())
  {
    return raw;
  }
  // Vertex normals: the mean of the vn its corners refer to; or, without such references,
  // vn by index when there are as many as vertices.
  const vtkIdType np = raw.NumberOfPoints();
  const vtkIdType nvn = static_cast<vtkIdType>(vn.size() / 3);
  const bool referenced =
    std::any_of(cornerNormal.begin(), cornerNormal.end(), [](vtkIdType n) { return n >= 0; });
  if (referenced)
  {
    std::vector<double> sum(3 * np, 0.0);
    std::vector<char> has(np, 0);
    bool complete = true;
    std::vector<char> used(np, 0);
    for (size_t c = 0; c < raw.FaceIds.size(); ++c)
    {
      const vtkIdType v = raw.FaceIds[c];
      used[v] = 1;
      const vtkIdType n = cornerNormal[c];
      if (n < 0)
      {
        complete = false;
        continue;
      }
      const double* d = &vn[3 * n];
      const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      for (int k = 0; k < 3 && len > 0.0; ++k)
      {
        sum[3 * v + k] += d[k] / len;
      }
      has[v] = 1;
    }
    for (vtkIdType v = 0; v < np && complete; ++v)
    {
      complete = !used[v] || has[v];
    }
    if (complete)
    {
      raw.Normals = std::move(sum);
    }
    else
    {
      raw.Notes.push_back("some face corners have no normal index: the file's vn are ignored");
    }
  }
  else if (nvn > 0 && nvn == np)
  {
    raw.Normals = std::move(vn);
  }
  else if (nvn > 0)
  {
    raw.Notes.push_back("the " + std::to_string(nvn) + " vn do not match the " +
      std::to_string(np) + " vertices and faces do not refer to them: ignored");
  }
  return raw;
}

//------------------------------------------------------------------------------
// PLY: ascii and binary; elements vertex, face, tristrips (others skipped).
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

//------------------------------------------------------------------------------
// STL through vtkSTLReader, after checking that a binary file is complete (VTK's reader
// silently returns part of a truncated one).
RawData ReadSTL(const std::string& path, const std::string& data)
{
  RawData raw;
  bool binary = false;
  if (data.size() >= 84)
  {
    uint32_t count = 0;
    std::memcpy(&count, data.data() + 80, 4); // little endian by definition
    const uint16_t one = 1;
    if (*reinterpret_cast<const unsigned char*>(&one) != 1)
    {
      count = ((count & 0xffu) << 24) | ((count & 0xff00u) << 8) | ((count >> 8) & 0xff00u) |
        (count >> 24);
    }
    const double expected = 84.0 + 50.0 * count;
    size_t first = data.find_first_not_of(" \t\r\n");
    const bool solid = first != std::string::npos && data.compare(first, 5, "solid") == 0 &&
      !HasNul(data.substr(0, std::min<size_t>(data.size(), 4096)));
    if (static_cast<double>(data.size()) == expected)
    {
      binary = true;
    }
    else if (!solid)
    {
      raw.Error = "not an ascii STL ('solid' missing) and not a complete binary STL (" +
        std::to_string(data.size()) + " bytes; the header announces " + std::to_string(count) +
        " triangles, " + std::to_string(static_cast<long long>(expected)) + " bytes)";
      return raw;
    }
  }
  else if (data.compare(0, 5, "solid") != 0)
  {
    raw.Error = "too short for an STL file";
    return raw;
  }
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(path.c_str());
  std::string messages;
  vtkNew<vtkCallbackCommand> collect;
  collect->SetClientData(&messages);
  collect->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* call)
    {
      auto* text = static_cast<std::string*>(client);
      *text += (text->empty() ? "" : "; ") + std::string(static_cast<const char*>(call));
    });
  reader->AddObserver(vtkCommand::ErrorEvent, collect);
  reader->AddObserver(vtkCommand::WarningEvent, collect);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, collect);
  reader->Update();
  vtkPolyData* mesh = reader->GetOutput();
  if (!messages.empty() || mesh->GetNumberOfPoints() == 0)
  {
    raw.Error = std::string(binary ? "binary" : "ascii") +
      " STL: " + (messages.empty() ? std::string("no triangles") : messages);
    return raw;
  }
  const vtkIdType np = mesh->GetNumberOfPoints();
  raw.Points.resize(3 * np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    mesh->GetPoint(i, &raw.Points[3 * i]);
  }
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType n;
  const vtkIdType* pts;
  for (polys->InitTraversal(); polys->GetNextCell(n, pts);)
  {
    raw.AddFace(pts, static_cast<size_t>(n));
  }
  raw.CheckFaces();
  return raw;
}

//------------------------------------------------------------------------------
// Mesh processing: merging, edge classification, repair, outward orientation and
// area-weighted vertex normals.
struct MeshReport
{
  vtkIdType BoundaryEdges = 0;
  vtkIdType NonManifoldEdges = 0;
  vtkIdType InconsistentEdges = 0;
  vtkIdType ReorientedFaces = 0;
  vtkIdType FlippedComponents = 0;
  vtkIdType Components = 0;
  vtkIdType ClosedComponents = 0;
  bool Orientable = true;
};

void Sub(const double* a, const double* b, double* out)
{
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
}

// Newell's area vector of a polygon (twice its area along its normal).
void AreaVector(const std::vector<double>& x, const vtkIdType* ids, vtkIdType n, double out[3])
{
  out[0] = out[1] = out[2] = 0.0;
  const double* o = &x[3 * ids[0]];
  for (vtkIdType i = 1; i + 1 < n; ++i)
  {
    double a[3], b[3];
    Sub(&x[3 * ids[i]], o, a);
    Sub(&x[3 * ids[i + 1]], o, b);
    out[0] += a[1] * b[2] - a[2] * b[1];
    out[1] += a[2] * b[0] - a[0] * b[2];
    out[2] += a[0] * b[1] - a[1] * b[0];
  }
}


// Analyse and repair the faces in place; vertexNormals (unit or zero) and the vertices
// on non-manifold edges (unreliable) come back.
MeshReport ProcessMesh(RawData& raw,
  bool flipInward,
  std::vector<double>& vertexNormals,
  std::vector<char>& unreliable)
{
  MeshReport report;
  const vtkIdType nf = raw.NumberOfFaces();
  const vtkIdType np = raw.NumberOfPoints();
  struct EdgeUse
  {
    vtkIdType A, B; // A < B
    vtkIdType Face;
    bool Forward; // the face runs A -> B
    bool operator<(const EdgeUse& o) const
    {
      return std::tie(this->A, this->B, this->Face) < std::tie(o.A, o.B, o.Face);
    }
  };
  std::vector<EdgeUse> uses;
  uses.reserve(raw.FaceIds.size());
  for (vtkIdType f = 0; f < nf; ++f)
  {
    const vtkIdType b = raw.FaceOffsets[f], e = raw.FaceOffsets[f + 1];
    for (vtkIdType k = b; k < e; ++k)
    {
      const vtkIdType u = raw.FaceIds[k];
      const vtkIdType v = raw.FaceIds[k + 1 < e ? k + 1 : b];
      uses.push_back(EdgeUse{ std::min(u, v), std::max(u, v), f, u < v });
    }
  }
  std::sort(uses.begin(), uses.end());

  // Classify; manifold edges give face adjacency with the "same direction" parity.
  struct Link
  {
    vtkIdType Other;
    bool Same; // both faces run the edge the same way (inconsistent)
  };
  std::vector<std::vector<Link>> links(nf);
  unreliable.assign(np, 0);
  vtkSLIMDisjointSets faceSets(nf);
  std::vector<char> boundaryFace(nf, 0);
  for (size_t i = 0; i < uses.size();)
  {
    size_t j = i;
    while (j < uses.size() && uses[j].A == uses[i].A && uses[j].B == uses[i].B)
    {
      ++j;
    }
    const size_t count = j - i;
    for (size_t m = i + 1; m < j; ++m)
    {
      faceSets.Union(uses[i].Face, uses[m].Face);
    }
    if (count == 1)
    {
      ++report.BoundaryEdges;
      boundaryFace[uses[i].Face] = 1;
    }
    else if (count == 2)
    {
      const bool same = uses[i].Forward == uses[i + 1].Forward;
      report.InconsistentEdges += same ? 1 : 0;
      if (uses[i].Face != uses[i + 1].Face)
      {
        links[uses[i].Face].push_back(Link{ uses[i + 1].Face, same });
        links[uses[i + 1].Face].push_back(Link{ uses[i].Face, same });
      }
    }
    else
    {
      ++report.NonManifoldEdges;
      unreliable[uses[i].A] = 1;
      unreliable[uses[i].B] = 1;
    }
    i = j;
  }

  // Consistent orientation: a traversal across manifold edges decides which faces to
  // reverse; a contradiction means the surface is not orientable (as a Moebius strip).
  if (report.InconsistentEdges > 0)
  {
    std::vector<signed char> flip(nf, -1);
    std::vector<vtkIdType> stack;
    for (vtkIdType s = 0; s < nf && report.Orientable; ++s)
    {
      if (flip[s] >= 0)
      {
        continue;
      }
      flip[s] = 0;
      stack.push_back(s);
      while (!stack.empty() && report.Orientable)
      {
        const vtkIdType f = stack.back();
        stack.pop_back();
        for (const Link& l : links[f])
        {
          const signed char want = static_cast<signed char>(flip[f] ^ (l.Same ? 1 : 0));
          if (flip[l.Other] < 0)
          {
            flip[l.Other] = want;
            stack.push_back(l.Other);
          }
          else if (flip[l.Other] != want)
          {
            report.Orientable = false;
          }
        }
      }
    }
    if (!report.Orientable)
    {
      return report;
    }
    for (vtkIdType f = 0; f < nf; ++f)
    {
      if (flip[f] == 1)
      {
        std::reverse(
          raw.FaceIds.begin() + raw.FaceOffsets[f], raw.FaceIds.begin() + raw.FaceOffsets[f + 1]);
        ++report.ReorientedFaces;
      }
    }
  }

  // Components (faces sharing an edge): closed ones with a negative volume are reversed.
  std::vector<vtkIdType> label(nf, -1), rootLabel(nf, -1);
  for (vtkIdType f = 0; f < nf; ++f)
  {
    const vtkIdType r = faceSets.Find(f);
    if (rootLabel[r] < 0)
    {
      rootLabel[r] = report.Components++;
    }
    label[f] = rootLabel[r];
  }
  const vtkIdType nc = report.Components;
  std::vector<double> centre(3 * nc, 0.0), areaSum(3 * nc, 0.0), area(nc, 0.0), volume(nc, 0.0);
  std::vector<vtkIdType> corners(nc, 0);
  std::vector<char> open(nc, 0);
  for (vtkIdType f = 0; f < nf; ++f)
  {
    const vtkIdType c = label[f];
    open[c] |= boundaryFace[f];
    for (vtkIdType k = raw.FaceOffsets[f]; k < raw.FaceOffsets[f + 1]; ++k)
    {
      for (int d = 0; d < 3; ++d)
      {
        centre[3 * c + d] += raw.Points[3 * raw.FaceIds[k] + d];
      }
      ++corners[c];
    }
  }
  for (vtkIdType c = 0; c < nc; ++c)
  {
    for (int d = 0; d < 3; ++d)
    {
      centre[3 * c + d] /= std::max<vtkIdType>(1, corners[c]);
    }
  }
  for (vtkIdType f = 0; f < nf; ++f)
  {
    const vtkIdType c = label[f];
    const vtkIdType* ids = raw.FaceIds.data() + raw.FaceOffsets[f];
    const vtkIdType n = raw.FaceOffsets[f + 1] - raw.FaceOffsets[f];
    double a[3];
    AreaVector(raw.Points, ids, n, a);
    for (int d = 0; d < 3; ++d)
    {
      areaSum[3 * c + d] += a[d];
    }
    area[c] += std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    double o[3];
    Sub(&raw.Points[3 * ids[0]], &centre[3 * c], o);
    volume[c] += (o[0] * a[0] + o[1] * a[1] + o[2] * a[2]) / 6.0; // fan tetrahedra
  }
  std::vector<char> flipComponent(nc, 0);
  for (vtkIdType c = 0; c < nc; ++c)
  {
    const double closure = area[c] > 0.0
      ? std::sqrt(areaSum[3 * c] * areaSum[3 * c] + areaSum[3 * c + 1] * areaSum[3 * c + 1] +
          areaSum[3 * c + 2] * areaSum[3 * c + 2]) /
        area[c]
      : 1.0;
    const bool closed = !open[c] || closure < 0.05;
    report.ClosedComponents += closed ? 1 : 0;
    if (flipInward && closed && volume[c] < 0.0)
    {
      flipComponent[c] = 1;
      ++report.FlippedComponents;
    }
  }
  for (vtkIdType f = 0; f < nf && report.FlippedComponents > 0; ++f)
  {
    if (flipComponent[label[f]])
    {
      std::reverse(
        raw.FaceIds.begin() + raw.FaceOffsets[f], raw.FaceIds.begin() + raw.FaceOffsets[f + 1]);
    }
  }

  // Area-weighted vertex normals.
  vertexNormals.assign(3 * np, 0.0);
  for (vtkIdType f = 0; f < nf; ++f)
  {
    const vtkIdType* ids = raw.FaceIds.data() + raw.FaceOffsets[f];
    const vtkIdType n = raw.FaceOffsets[f + 1] - raw.FaceOffsets[f];
    double a[3];
    AreaVector(raw.Points, ids, n, a);
    for (vtkIdType k = 0; k < n; ++k)
    {
      for (int d = 0; d < 3; ++d)
      {
        vertexNormals[3 * ids[k] + d] += a[d];
      }
    }
  }
  for (vtkIdType i = 0; i < np; ++i)
  {
    double* v = &vertexNormals[3 * i];
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len > 0.0 && std::isfinite(len))
    {
      v[0] /= len;
      v[1] /= len;
      v[2] /= len;
    }
    else
    {
      v[0] = v[1] = v[2] = 0.0;
      unreliable[i] = 1;
    }
  }
  return report;
}

// Points (and given normals, if any) as a vtkPolyData with an id array, for the filter.
vtkSmartPointer<vtkPolyData> MakeCloud(const std::vector<double>& x, const std::vector<double>* n)
{
  const vtkIdType np = static_cast<vtkIdType>(x.size() / 3);
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("vtkSLIMInputId");
  ids->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    points->SetPoint(i, &x[3 * i]);
    ids->SetValue(i, i);
  }
  cloud->SetPoints(points);
  cloud->GetPointData()->AddArray(ids);
  if (n)
  {
    vtkNew<vtkDoubleArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(np);
    for (vtkIdType i = 0; i < np; ++i)
    {
      normals->SetTypedTuple(i, &(*n)[3 * i]);
    }
    cloud->GetPointData()->SetNormals(normals);
  }
  return cloud;
}

// Normals from vtkSLIMNormalEstimation, indexed like x (zero where it gave none).
std::vector<double> Estimate(const std::vector<double>& x,
  const std::vector<double>* given,
  int k,
  bool outward,
  vtkIdType* closedComponents = nullptr)
{
  vtkNew<vtkSLIMNormalEstimation> estimator;
  estimator->SetNumberOfNeighbors(k);
  estimator->SetKeepExistingNormals(given != nullptr);
  estimator->SetOutwardCheck(outward);
  vtkNew<vtkCallbackCommand> quiet; // its warnings are summarised by the reader
  estimator->AddObserver(vtkCommand::WarningEvent, quiet);
  estimator->SetInputData(MakeCloud(x, given));
  estimator->Update();
  vtkPolyData* out = estimator->GetOutput();
  std::vector<double> result(x.size(), 0.0);
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  vtkDataArray* ids = out->GetPointData()->GetArray("vtkSLIMInputId");
  for (vtkIdType i = 0; normals && ids && i < out->GetNumberOfPoints(); ++i)
  {
    normals->GetTuple(i, &result[3 * static_cast<vtkIdType>(ids->GetTuple1(i))]);
  }
  if (closedComponents)
  {
    *closedComponents = estimator->GetNumberOfClosedComponents();
  }
  return result;
}

double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Fraction of (point, one of its 8 nearest neighbours) pairs whose normals are nearly
// opposite, for each normal field: a measure of local sign consistency. Thin sheets add
// the same share to every correctly oriented field.
std::vector<double> LocalFlipRates(const std::vector<double>& x,
  const std::vector<const std::vector<double>*>& fields)
{
  const vtkIdType np = static_cast<vtkIdType>(x.size() / 3);
  const int k = static_cast<int>(std::min<vtkIdType>(8, np - 1));
  std::vector<double> rates(fields.size(), 0.0);
  if (k < 1)
  {
    return rates;
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(MakeCloud(x, nullptr)->GetPoints());
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  std::vector<std::vector<vtkIdType>> flips(fields.size(), std::vector<vtkIdType>(np, 0));
  // FindClosestNPoints is thread safe once the locator is built.
  vtkSMPThreadLocalObject<vtkIdList> localIds;
  vtkSMPTools::For(0,
    np,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkIdList* ids = localIds.Local();
      for (vtkIdType i = begin; i < end; ++i)
      {
        locator->FindClosestNPoints(k + 1, &x[3 * i], ids);
        for (size_t f = 0; f < fields.size(); ++f)
        {
          const double* ni = &(*fields[f])[3 * i];
          for (vtkIdType m = 0; m < ids->GetNumberOfIds(); ++m)
          {
            const vtkIdType j = ids->GetId(m);
            flips[f][i] += (j != i && Dot(ni, &(*fields[f])[3 * j]) < -0.5) ? 1 : 0;
          }
        }
      }
    });
  for (size_t f = 0; f < fields.size(); ++f)
  {
    rates[f] =
      static_cast<double>(std::accumulate(flips[f].begin(), flips[f].end(), vtkIdType(0))) /
      (static_cast<double>(np) * k);
  }
  return rates;
}

bool UnitInPlace(double* v)
{
  const double len = std::sqrt(Dot(v, v));
  if (!(len > 0.0) || !std::isfinite(len))
  {
    v[0] = v[1] = v[2] = 0.0;
    return false;
  }
  v[0] /= len;
  v[1] /= len;
  v[2] /= len;
  return true;
}
} // namespace

//------------------------------------------------------------------------------
vtkSLIMPointCloudReader::vtkSLIMPointCloudReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
const char* vtkSLIMPointCloudReader::GetNormalSourceAsString(int source)
{
  switch (source)
  {
    case NORMALS_AUTO:
      return "Auto";
    case NORMALS_FROM_FILE:
      return "File";
    case NORMALS_FROM_MESH:
      return "MeshVertexNormals";
    case NORMALS_ESTIMATE:
      return "Estimate";
    default:
      return "Unknown";
  }
}

//------------------------------------------------------------------------------
bool vtkSLIMPointCloudReader::CanReadFile(const char* fileName)
{
  const std::string ext = Extension(fileName);
  return ext == ".ply" || ext == ".obj" || ext == ".off" || ext == ".stl" || ext == ".xyz" ||
    ext == ".npts" || ext == ".pwn";
}

//------------------------------------------------------------------------------
int vtkSLIMPointCloudReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->SetErrorCode(vtkErrorCode::NoError);
  this->UsedNormalSource = NORMALS_AUTO;
  this->FileNormalsReoriented = false;
  this->NormalsFlippedOutward = false;
  this->FileNormalsDisagreement = -1.0;
  this->NumberOfRemovedPoints = 0;
  this->NumberOfMergedPoints = 0;
  this->NumberOfUnusedVertices = 0;
  this->NumberOfEstimatedPoints = 0;
  this->NumberOfFaces = 0;
  this->NumberOfBoundaryEdges = 0;
  this->NumberOfNonManifoldEdges = 0;
  this->NumberOfInconsistentEdges = 0;

  // 1. The file.
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 1;
  }
  const std::string path = this->FileName;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) || std::filesystem::is_directory(path, ec))
  {
    vtkErrorMacro("'" << path << "': no such file.");
    this->SetErrorCode(vtkErrorCode::FileNotFoundError);
    return 1;
  }
  const std::string ext = Extension(this->FileName);
  if (!CanReadFile(this->FileName))
  {
    vtkErrorMacro("'" << path << "': unknown extension '" << ext
                      << "' (supported: .ply .obj .off .stl .xyz .npts .pwn).");
    this->SetErrorCode(vtkErrorCode::UnrecognizedFileTypeError);
    return 1;
  }
  std::string data, why;
  if (!Slurp(path, data, why))
  {
    vtkErrorMacro("'" << path << "': " << why << ".");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return 1;
  }
  RawData raw = ext == ".ply" ? ReadPLY(data)
    : ext == ".obj"           ? ReadOBJ(data)
    : ext == ".off"           ? ReadOFF(data)
    : ext == ".stl"           ? ReadSTL(path, data)
                              : ReadXYZ(data);
  data.clear();
  data.shrink_to_fit();
  if (raw.Error.empty() && raw.NumberOfPoints() == 0)
  {
    raw.Error = "no points";
  }
  if (!raw.Error.empty())
  {
    vtkErrorMacro("'" << path << "': " << raw.Error << ".");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  for (const std::string& note : raw.Notes)
  {
    vtkWarningMacro("'" << path << "': " << note << ".");
  }

  // 2. Clean up: non-finite points (and their faces), exact duplicates and unused
  // vertices of meshes, all by one renumbering.
  const vtkIdType numRead = raw.NumberOfPoints();
  const bool isMesh = raw.NumberOfFaces() > 0;
  std::vector<vtkIdType> newId(numRead, 0);
  vtkIdType nonFinite = 0;
  for (vtkIdType i = 0; i < numRead; ++i)
  {
    const double* p = &raw.Points[3 * i];
    if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
    {
      newId[i] = -1;
      ++nonFinite;
    }
  }
  if (isMesh)
  {
    // Faces touching a removed point go.
    RawData kept;
    for (vtkIdType f = 0; f < raw.NumberOfFaces(); ++f)
    {
      const vtkIdType b = raw.FaceOffsets[f], e = raw.FaceOffsets[f + 1];
      if (std::all_of(raw.FaceIds.begin() + b,
            raw.FaceIds.begin() + e,
            [&](vtkIdType id) { return newId[id] >= 0; }))
      {
        kept.AddFace(raw.FaceIds.data() + b, static_cast<size_t>(e - b));
      }
    }
    raw.FaceOffsets.swap(kept.FaceOffsets);
    raw.FaceIds.swap(kept.FaceIds);
    // Exact duplicates: sort by coordinates, the first of each run represents it.
    std::vector<vtkIdType> order;
    for (vtkIdType i = 0; i < numRead; ++i)
    {
      if (newId[i] >= 0)
      {
        order.push_back(i);
      }
    }
    auto coords = [&](vtkIdType i)
    { return std::tie(raw.Points[3 * i], raw.Points[3 * i + 1], raw.Points[3 * i + 2]); };
    std::stable_sort(
      order.begin(), order.end(), [&](vtkIdType a, vtkIdType b) { return coords(a) < coords(b); });
    std::vector<vtkIdType> representative(numRead, -1);
    for (size_t k = 0; k < order.size(); ++k)
    {
      const bool same = k > 0 && coords(order[k]) == coords(order[k - 1]);
      representative[order[k]] = same ? representative[order[k - 1]] : order[k];
      this->NumberOfMergedPoints += same ? 1 : 0;
    }
    // Representatives used by a face survive, in file order.
    std::vector<char> used(numRead, 0);
    for (vtkIdType& id : raw.FaceIds)
    {
      id = representative[id];
      used[id] = 1;
    }
    vtkIdType next = 0;
    for (vtkIdType i = 0; i < numRead; ++i)
    {
      newId[i] = used[i] ? next++ : -1;
    }
    for (vtkIdType i = 0; i < numRead; ++i)
    {
      if (representative[i] >= 0 && representative[i] == i && !used[i])
      {
        ++this->NumberOfUnusedVertices;
      }
    }
    // Faces again, renumbered (merging can collapse some).
    RawData renumbered;
    for (vtkIdType f = 0; f < raw.NumberOfFaces(); ++f)
    {
      std::vector<vtkIdType> ids;
      for (vtkIdType k = raw.FaceOffsets[f]; k < raw.FaceOffsets[f + 1]; ++k)
      {
        ids.push_back(newId[raw.FaceIds[k]]);
      }
      renumbered.AddFace(ids.data(), ids.size());
    }
    raw.DegenerateFaces += renumbered.DegenerateFaces;
    raw.FaceOffsets.swap(renumbered.FaceOffsets);
    raw.FaceIds.swap(renumbered.FaceIds);
    // File normals of merged duplicates are averaged.
    std::vector<double> points(3 * next), normals(raw.HasNormals() ? 3 * next : 0, 0.0);
    for (vtkIdType i = 0; i < numRead; ++i)
    {
      if (newId[i] >= 0)
      {
        std::copy_n(&raw.Points[3 * i], 3, &points[3 * newId[i]]);
      }
      if (raw.HasNormals() && representative[i] >= 0 && newId[representative[i]] >= 0)
      {
        double n[3] = { raw.Normals[3 * i], raw.Normals[3 * i + 1], raw.Normals[3 * i + 2] };
        if (UnitInPlace(n))
        {
          for (int d = 0; d < 3; ++d)
          {
            normals[3 * newId[representative[i]] + d] += n[d];
          }
        }
      }
    }
    raw.Points.swap(points);
    raw.Normals.swap(normals);
  }
  else if (nonFinite > 0)
  {
    std::vector<double> points, normals;
    for (vtkIdType i = 0; i < numRead; ++i)
    {
      if (newId[i] >= 0)
      {
        points.insert(points.end(), &raw.Points[3 * i], &raw.Points[3 * i] + 3);
        if (raw.HasNormals())
        {
          normals.insert(normals.end(), &raw.Normals[3 * i], &raw.Normals[3 * i] + 3);
        }
      }
    }
    raw.Points.swap(points);
    raw.Normals.swap(normals);
  }
  this->NumberOfFaces = raw.NumberOfFaces();
  const vtkIdType np = raw.NumberOfPoints();
  if (np == 0)
  {
    vtkErrorMacro(
      "'" << path << "': no usable points (" << nonFinite << " with non-finite coordinates).");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  if (raw.DegenerateFaces > 0)
  {
    vtkWarningMacro("'" << path << "': skipped " << raw.DegenerateFaces
                        << " faces with fewer than 3 distinct vertices.");
  }

  // 3. Normals.
  int source = this->NormalSource;
  if (source == NORMALS_AUTO)
  {
    source = raw.HasNormals() ? NORMALS_FROM_FILE : isMesh ? NORMALS_FROM_MESH : NORMALS_ESTIMATE;
  }
  if (source == NORMALS_FROM_FILE && !raw.HasNormals())
  {
    vtkErrorMacro("'" << path << "': NormalSource is File but the file has no normals.");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  if (source == NORMALS_FROM_MESH && !isMesh)
  {
    vtkErrorMacro("'" << path << "': NormalSource is MeshVertexNormals but the file has no faces.");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  const int k = this->NumberOfNeighbors;
  std::string label;
  std::vector<double> normals;

  // Mesh normals: needed for the mesh source, and as the reference for file normals.
  std::vector<double> meshNormals;
  bool meshUsable = false;
  bool meshClosed = false;
  if (isMesh && source != NORMALS_ESTIMATE &&
    !(source == NORMALS_FROM_FILE && this->ReorientFileNormals == REORIENT_NEVER))
  {
    std::vector<char> unreliable;
    const MeshReport report = ProcessMesh(raw, this->FlipInwardNormals, meshNormals, unreliable);
    this->NumberOfBoundaryEdges = report.BoundaryEdges;
    this->NumberOfNonManifoldEdges = report.NonManifoldEdges;
    this->NumberOfInconsistentEdges = report.InconsistentEdges;
    meshClosed = report.ClosedComponents == report.Components;
    if (!report.Orientable)
    {
      vtkWarningMacro("'" << path << "': the faces cannot be oriented consistently ("
                          << report.InconsistentEdges
                          << " inconsistent edges, a non-orientable surface); estimating "
                             "the normals from the points instead.");
    }
    else
    {
      meshUsable = true;
      if (report.ReorientedFaces > 0)
      {
        vtkWarningMacro("'" << path << "': " << report.InconsistentEdges
                            << " edges had inconsistently oriented faces; reversed "
                            << report.ReorientedFaces << " faces.");
      }
      if (report.FlippedComponents > 0)
      {
        this->NormalsFlippedOutward = source == NORMALS_FROM_MESH;
        vtkDebugMacro("turned " << report.FlippedComponents << " closed components outward");
      }
      const vtkIdType numUnreliable = std::accumulate(unreliable.begin(),
        unreliable.end(),
        vtkIdType(0),
        [](vtkIdType s, char c) { return s + (c ? 1 : 0); });
      if (numUnreliable > 0)
      {
        // PCA normals, signed like the reliable normals of the same faces.
        const std::vector<double> estimate = Estimate(raw.Points, nullptr, k, true);
        std::vector<double> vote(3 * np, 0.0);
        for (vtkIdType f = 0; f < raw.NumberOfFaces(); ++f)
        {
          double sum[3] = { 0.0, 0.0, 0.0 };
          for (vtkIdType c = raw.FaceOffsets[f]; c < raw.FaceOffsets[f + 1]; ++c)
          {
            const vtkIdType v = raw.FaceIds[c];
            for (int d = 0; d < 3 && !unreliable[v]; ++d)
            {
              sum[d] += meshNormals[3 * v + d];
            }
          }
          for (vtkIdType c = raw.FaceOffsets[f]; c < raw.FaceOffsets[f + 1]; ++c)
          {
            for (int d = 0; d < 3; ++d)
            {
              vote[3 * raw.FaceIds[c] + d] += sum[d];
            }
          }
        }
        for (vtkIdType i = 0; i < np; ++i)
        {
          if (unreliable[i])
          {
            const double s = Dot(&estimate[3 * i], &vote[3 * i]) < 0.0 ? -1.0 : 1.0;
            for (int d = 0; d < 3; ++d)
            {
              meshNormals[3 * i + d] = s * estimate[3 * i + d];
            }
          }
        }
        if (source == NORMALS_FROM_MESH)
        {
          this->NumberOfEstimatedPoints = numUnreliable;
          vtkWarningMacro("'" << path << "': " << numUnreliable << " vertices ("
                              << report.NonManifoldEdges
                              << " non-manifold edges, or zero area) got estimated normals.");
        }
      }
    }
  }

  if (source == NORMALS_FROM_MESH && meshUsable)
  {
    normals = meshNormals;
    label = this->NumberOfEstimatedPoints > 0 ? "mesh (partly estimated)" : "mesh";
  }
  else if (source == NORMALS_FROM_FILE)
  {
    normals = raw.Normals;
    std::vector<char> valid(np, 0);
    for (vtkIdType i = 0; i < np; ++i)
    {
      valid[i] = UnitInPlace(&normals[3 * i]) ? 1 : 0;
    }
    label = "file";
    if (this->ReorientFileNormals != REORIENT_NEVER)
    {
      // The reference: the mesh's orientation, or the estimator's for the given normals.
      std::vector<double> reference;
      bool referenceOutward = false; // whether "outward" was decided, not guessed
      if (meshUsable)
      {
        reference = meshNormals;
        referenceOutward = meshClosed && this->FlipInwardNormals;
      }
      else
      {
        vtkIdType closed = 0;
        reference = Estimate(raw.Points, &normals, k, this->FlipInwardNormals, &closed);
        referenceOutward = closed > 0;
      }
      vtkIdType compared = 0, disagree = 0;
      for (vtkIdType i = 0; i < np; ++i)
      {
        const double d = Dot(&normals[3 * i], &reference[3 * i]);
        if (valid[i] && d != 0.0)
        {
          ++compared;
          disagree += d < 0.0 ? 1 : 0;
        }
      }
      const double f = compared ? static_cast<double>(disagree) / compared : 0.0;
      this->FileNormalsDisagreement = f;
      const bool always = this->ReorientFileNormals == REORIENT_ALWAYS;
      std::vector<double> reoriented;
      if (!always && f >= 0.9 && referenceOutward)
      {
        for (double& v : normals)
        {
          v = -v;
        }
        this->NormalsFlippedOutward = true;
        label = "file (flipped outward)";
        vtkWarningMacro("'" << path << "': the file's normals point inward (" << disagree << " of "
                            << compared << "); flipped all of them.");
      }
      else if (always || (f > 0.1 && f < 0.9))
      {
        reoriented = normals;
        for (vtkIdType i = 0; i < np; ++i)
        {
          if (Dot(&normals[3 * i], &reference[3 * i]) < 0.0)
          {
            for (int d = 0; d < 3; ++d)
            {
              reoriented[3 * i + d] = -normals[3 * i + d];
            }
          }
        }
        // Unoriented normals flip sign between neighbours; a reference that went wrong in
        // some region (thin parts, sparse sampling) makes things worse instead. Re-orient
        // only when that improves the local consistency.
        const std::vector<double> rates = always
          ? std::vector<double>{ 1.0, 0.0 }
          : LocalFlipRates(raw.Points, { &normals, &reoriented });
        if (!(rates[1] < rates[0]))
        {
          vtkWarningMacro("'" << path << "': " << disagree << " of " << compared
                              << " file normals disagree with the estimated orientation, but "
                                 "they are locally more consistent ("
                              << rates[0] << " vs " << rates[1]
                              << " opposite neighbour pairs); kept them as they are.");
          reoriented.clear();
        }
      }
      if (!reoriented.empty())
      {
        normals.swap(reoriented);
        this->FileNormalsReoriented = true;
        label = "file (re-oriented)";
        if (!always)
        {
          vtkWarningMacro("'" << path << "': the file's normals are not consistently oriented ("
                              << disagree << " of " << compared
                              << " disagree with a consistent outward orientation); "
                                 "re-oriented them.");
        }
      }
    }
  }
  else
  {
    if (this->NormalSource == NORMALS_AUTO || (source == NORMALS_FROM_MESH && !meshUsable))
    {
      vtkWarningMacro("'" << path
                          << "': " << (isMesh ? "no usable mesh normals" : "no normals in the file")
                          << "; estimating them from the points (k = " << k << ").");
    }
    normals = Estimate(raw.Points, nullptr, k, this->FlipInwardNormals);
    source = NORMALS_ESTIMATE;
    label = "estimated";
  }
  this->UsedNormalSource = source;

  // 4. Output: points with a unit normal.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> outNormals;
  outNormals->SetName("Normals");
  outNormals->SetNumberOfComponents(3);
  points->Allocate(np);
  outNormals->Allocate(3 * np);
  vtkIdType badNormals = 0;
  for (vtkIdType i = 0; i < np; ++i)
  {
    double* n = &normals[3 * i];
    if (!UnitInPlace(n))
    {
      ++badNormals;
      continue;
    }
    points->InsertNextPoint(&raw.Points[3 * i]);
    outNormals->InsertNextTypedTuple(n);
  }
  this->NumberOfRemovedPoints = nonFinite + badNormals;
  if (this->NumberOfRemovedPoints > 0)
  {
    vtkWarningMacro("'" << path << "': removed " << this->NumberOfRemovedPoints << " of " << numRead
                        << " points (" << nonFinite << " with non-finite coordinates, "
                        << badNormals << " with a zero or non-finite normal).");
  }
  const vtkIdType numOut = points->GetNumberOfPoints();
  if (numOut == 0)
  {
    vtkErrorMacro("'" << path << "': no point has a usable normal.");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(numOut, numOut);
  for (vtkIdType i = 0; i < numOut; ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  output->GetPointData()->SetNormals(outNormals);
  vtkNew<vtkStringArray> sourceArray;
  sourceArray->SetName("SLIMNormalSource");
  sourceArray->InsertNextValue(label);
  output->GetFieldData()->AddArray(sourceArray);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSLIMPointCloudReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NormalSource: " << GetNormalSourceAsString(this->NormalSource) << "\n";
  os << indent << "ReorientFileNormals: "
     << (this->ReorientFileNormals == REORIENT_DETECT
            ? "Detect"
            : (this->ReorientFileNormals == REORIENT_NEVER ? "Never" : "Always"))
     << "\n";
  os << indent << "FlipInwardNormals: " << (this->FlipInwardNormals ? "On" : "Off") << "\n";
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "UsedNormalSource: " << GetNormalSourceAsString(this->UsedNormalSource) << "\n";
  os << indent << "FileNormalsReoriented: " << (this->FileNormalsReoriented ? "On" : "Off") << "\n";
  os << indent << "NormalsFlippedOutward: " << (this->NormalsFlippedOutward ? "On" : "Off") << "\n";
  os << indent << "FileNormalsDisagreement: " << this->FileNormalsDisagreement << "\n";
  os << indent << "NumberOfRemovedPoints: " << this->NumberOfRemovedPoints << "\n";
  os << indent << "NumberOfMergedPoints: " << this->NumberOfMergedPoints << "\n";
  os << indent << "NumberOfUnusedVertices: " << this->NumberOfUnusedVertices << "\n";
  os << indent << "NumberOfEstimatedPoints: " << this->NumberOfEstimatedPoints << "\n";
  os << indent << "NumberOfFaces: " << this->NumberOfFaces << "\n";
  os << indent << "NumberOfBoundaryEdges: " << this->NumberOfBoundaryEdges << "\n";
  os << indent << "NumberOfNonManifoldEdges: " << this->NumberOfNonManifoldEdges << "\n";
  os << indent << "NumberOfInconsistentEdges: " << this->NumberOfInconsistentEdges << "\n";
}
