// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The parsers of the text formats, the STL front end and the clean-up of what they read
// (PLY: vtkSLIMPLYParser.cxx). Private to SLIM::IO.
#include "vtkSLIMPointCloudParsers.h"

#include "vtkByteSwap.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSLIMVTKMessage.h"
#include "vtkSTLReader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <tuple>

namespace vtkSLIMPointCloudParsers
{
using namespace Text;

//------------------------------------------------------------------------------
void RawData::AddFace(const vtkIdType* ids, size_t n)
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

//------------------------------------------------------------------------------
bool RawData::CheckFaces()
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

namespace
{
std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}
} // namespace

//------------------------------------------------------------------------------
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

namespace Text
{
namespace
{
// A number of type T spanning exactly [b, e) (a leading '+' allowed).
template<typename T>
bool ParseNumber(const char* b, const char* e, T& v)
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
} // namespace

//------------------------------------------------------------------------------
bool ParseDouble(const char* b, const char* e, double& v)
{
  return ParseNumber(b, e, v);
}

//------------------------------------------------------------------------------
bool ParseDouble(std::string_view s, double& v)
{
  return ParseDouble(s.data(), s.data() + s.size(), v);
}

//------------------------------------------------------------------------------
bool ParseIndex(std::string_view s, long long& v)
{
  return ParseNumber(s.data(), s.data() + s.size(), v);
}

//------------------------------------------------------------------------------
bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

//------------------------------------------------------------------------------
bool Lines::Next(std::string_view& line)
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

//------------------------------------------------------------------------------
void Tokenize(std::string_view line,
  std::vector<std::string_view>& tokens,
  char comment,
  bool commaIsSpace)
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

//------------------------------------------------------------------------------
std::string AtLine(size_t line)
{
  return "line " + std::to_string(line) + ": ";
}

//------------------------------------------------------------------------------
bool HasNul(const std::string& data)
{
  return data.find('\0') != std::string::npos;
}
} // namespace Text

namespace
{
// The first `count` tokens (3: x y z; 6: and nx ny nz) appended to raw's points (and
// normals); false with raw.Error set when one is not a number.
bool AppendVertex(const std::vector<std::string_view>& tok,
  size_t count,
  size_t lineNumber,
  RawData& raw)
{
  double v[6];
  for (size_t c = 0; c < count; ++c)
  {
    if (!ParseDouble(tok[c], v[c]))
    {
      raw.Error = AtLine(lineNumber) + "'" + std::string(tok[c]) + "' is not a number";
      return false;
    }
  }
  raw.Points.insert(raw.Points.end(), v, v + 3);
  if (count == 6)
  {
    raw.Normals.insert(raw.Normals.end(), v + 3, v + 6);
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
// XYZ / NPTS / PWN: `x y z [nx ny nz]` per line; '#' starts a comment.
// Own parser: no library reader reads these with normals (VTK's vtkSimplePointsReader reads
// x y z only; OpenMesh has no point formats).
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
    if (!AppendVertex(tok, columns, lines.LineNumber(), raw))
    {
      return raw;
    }
  }
  return raw;
}

//------------------------------------------------------------------------------
// OFF (ascii): [ST][C][N]OFF, counts, vertex lines, face lines `n i1 .. in [colour]`.
// Own parser: VTK 9.1 has no OFF reader, and OpenMesh 9.0's (IO::read_mesh) failed on the
// damaged corpus: of its 100 OFF cases it hung on 3 (case0054, a vertex line short of a
// value: over 60 s and 8 GB) and took 89 that are damaged (binary garbage or a broken face
// line gave all 2132 vertices and no faces, without an error); on the intact dino.off it
// added 18 vertices (non-manifold vertices duplicated for its halfedge mesh) and it rounds
// coordinates to float.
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
    if (tok.size() < need)
    {
      raw.Error = AtLine(lines.LineNumber()) + "a vertex needs " + std::to_string(need) + " values";
      return raw;
    }
    if (!AppendVertex(tok, need, lines.LineNumber(), raw))
    {
      return raw;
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
// Own parser: on the 100 OBJ cases of the damaged corpus VTK 9.1's vtkOBJReader crashed on
// 4 (SIGSEGV case0127, case0243, case0311; SIGABRT case0247) and took 23 damaged files (a
// garbled `v` line read as some value, no error); on the intact spot.obj it splits vertices
// at texture seams (2930 -> 17568 points). OpenMesh 9.0 took 48 damaged files (binary
// garbage) and duplicated non-manifold vertices on 16 (case0023: 2930 -> 3098). Both round
// coordinates to float (lucy_10k.obj has 16 significant digits).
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
// STL through vtkSTLReader, after checking that a binary file is complete (VTK's reader
// silently returns part of a truncated one).
RawData ReadSTL(const std::string& path, const std::string& data)
{
  RawData raw;
  bool binary = false;
  if (data.size() >= 84)
  {
    uint32_t count = 0;
    std::memcpy(&count, data.data() + 80, 4);
    vtkByteSwap::Swap4LE(&count); // little endian by definition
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
  // The reader's own messages, without VTK's header; the executive's ("Algorithm ...
  // returned failure for request: <vtkInformation dump>") only when the reader said nothing.
  std::string messages;
  std::string pipelineMessage;
  vtkNew<vtkCallbackCommand> collect;
  collect->SetClientData(&messages);
  collect->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* call)
    {
      auto* text = static_cast<std::string*>(client);
      *text += (text->empty() ? "" : "; ") + slimio::VTKMessageText(static_cast<const char*>(call));
    });
  vtkNew<vtkCallbackCommand> pipeline;
  pipeline->SetClientData(&pipelineMessage);
  pipeline->SetCallback([](vtkObject*, unsigned long, void* client, void*)
    { *static_cast<std::string*>(client) = "the reader failed"; });
  reader->AddObserver(vtkCommand::ErrorEvent, collect);
  reader->AddObserver(vtkCommand::WarningEvent, collect);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, pipeline);
  reader->Update();
  if (messages.empty())
  {
    messages = pipelineMessage;
  }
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
CleanUpReport CleanUp(RawData& raw)
{
  CleanUpReport report;
  const vtkIdType numRead = raw.NumberOfPoints();
  std::vector<char> finite(numRead, 1);
  for (vtkIdType i = 0; i < numRead; ++i)
  {
    const double* p = &raw.Points[3 * i];
    if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
    {
      finite[i] = 0;
      ++report.NonFinite;
    }
  }
  if (raw.NumberOfFaces() == 0)
  {
    return report;
  }
  // Faces touching a non-finite point go.
  RawData kept;
  for (vtkIdType f = 0; f < raw.NumberOfFaces(); ++f)
  {
    const vtkIdType b = raw.FaceOffsets[f], e = raw.FaceOffsets[f + 1];
    if (std::all_of(raw.FaceIds.begin() + b,
          raw.FaceIds.begin() + e,
          [&](vtkIdType id) { return finite[id]; }))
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
    if (finite[i])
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
    report.Merged += same ? 1 : 0;
  }
  // Representatives used by a face survive, and the non-finite points, in file order.
  std::vector<char> used(numRead, 0);
  for (vtkIdType& id : raw.FaceIds)
  {
    id = representative[id];
    used[id] = 1;
  }
  std::vector<vtkIdType> newId(numRead, -1);
  vtkIdType next = 0;
  for (vtkIdType i = 0; i < numRead; ++i)
  {
    newId[i] = (used[i] || !finite[i]) ? next++ : -1;
    report.Unused += (representative[i] == i && !used[i]) ? 1 : 0;
  }
  // Faces again, renumbered (merging can collapse some).
  RawData renumbered;
  std::vector<vtkIdType> ids;
  for (vtkIdType f = 0; f < raw.NumberOfFaces(); ++f)
  {
    ids.clear();
    for (vtkIdType k = raw.FaceOffsets[f]; k < raw.FaceOffsets[f + 1]; ++k)
    {
      ids.push_back(newId[raw.FaceIds[k]]);
    }
    renumbered.AddFace(ids.data(), ids.size());
  }
  raw.DegenerateFaces += renumbered.DegenerateFaces;
  raw.FaceOffsets.swap(renumbered.FaceOffsets);
  raw.FaceIds.swap(renumbered.FaceIds);
  // File normals of merged duplicates are summed (as unit vectors).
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
      const double length = vtkMath::Normalize(n);
      if (length > 0.0 && std::isfinite(length))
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
  return report;
}
} // namespace vtkSLIMPointCloudParsers
