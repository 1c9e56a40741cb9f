// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMReader.h"

#include "vtkByteSwap.h"
#include "vtkCommand.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMVTKMessage.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkXMLPolyDataReader.h"

#include <vtksys/SystemTools.hxx> // for FileExists, FileIsDirectory

#include <nanoflann.hpp> // for the k-d tree over internal ball centres (.slim2)

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkSLIMReader);

namespace
{
//------------------------------------------------------------------------------
// A little-endian binary file read front to back, with its size known up front so
// that every count can be checked against the bytes left before anything is allocated.
class BinaryInput
{
public:
  std::string Open(const std::string& path)
  {
    this->Stream.open(path, std::ios::binary);
    if (!this->Stream)
    {
      return std::string("cannot be opened (") + std::strerror(errno) + ")";
    }
    this->Stream.seekg(0, std::ios::end);
    const std::streamoff end = this->Stream.tellg();
    this->Stream.seekg(0, std::ios::beg);
    if (end < 0 || !this->Stream)
    {
      return "cannot determine the file size";
    }
    this->Size = static_cast<uint64_t>(end);
    return std::string();
  }

  uint64_t GetSize() const { return this->Size; }
  uint64_t GetRemaining() const { return this->Size - this->Position; }

  bool ReadInt32(int32_t& value)
  {
    if (!this->ReadRaw(&value, 4))
    {
      return false;
    }
    vtkByteSwap::Swap4LE(&value);
    return true;
  }

  bool ReadFloats(float* values, size_t count)
  {
    if (!this->ReadRaw(values, 4 * count))
    {
      return false;
    }
    vtkByteSwap::Swap4LERange(values, count);
    return true;
  }

private:
  bool ReadRaw(void* data, uint64_t bytes)
  {
    if (bytes > this->GetRemaining())
    {
      return false;
    }
    this->Stream.read(static_cast<char*>(data), static_cast<std::streamsize>(bytes));
    if (!this->Stream)
    {
      return false;
    }
    this->Position += bytes;
    return true;
  }

  std::ifstream Stream;
  uint64_t Size = 0;
  uint64_t Position = 0;
};

//------------------------------------------------------------------------------
// What a file gave, before it becomes a vtkSLIMTree.
struct FileContents
{
  std::vector<vtkSLIMNode> Nodes;
  std::vector<int> Block; // .slim2: block index of each node (2i leaf, 2i+1 internal)
  int Degree = 0;
  vtkIdType ChildlessInternal = 0;
  vtkIdType Unparented = 0;
  vtkIdType OutsideParent = 0;         // nodes whose sphere is not inside their parent's
  vtkIdType LargerErrorThanParent = 0; // nodes whose Error exceeds their parent's
  std::vector<std::string> Warnings;
};

// Reads `count` records of `recordFloats` floats and hands each to `record(i, values)`,
// which returns "" or a problem. Reads in batches of about 256 KiB.
template<typename Record>
std::string ReadRecords(BinaryInput& in, uint64_t count, size_t recordFloats, Record&& record)
{
  const uint64_t batch = std::max<uint64_t>(1, 65536 / recordFloats);
  std::vector<float> buffer(static_cast<size_t>(std::min(batch, count)) * recordFloats);
  for (uint64_t first = 0; first < count; first += batch)
  {
    const uint64_t n = std::min(batch, count - first);
    if (!in.ReadFloats(buffer.data(), static_cast<size_t>(n) * recordFloats))
    {
      return "read error (the file changed while being read?)";
    }
    for (uint64_t k = 0; k < n; ++k)
    {
      std::string problem = record(first + k, buffer.data() + k * recordFloats);
      if (!problem.empty())
      {
        return problem;
      }
    }
  }
  return std::string();
}

std::string Slim2tFieldName(size_t index)
{
  static const char* names[15] = {
    "cx", "cy", "cz", "a0", "a1", "a2", "a3", "a4", "a5", "a6", "a7", "a8", "a9", "R", "parent"
  };
  return index < 15 ? std::string(names[index]) : "user[" + std::to_string(index - 15) + "]";
}

//------------------------------------------------------------------------------
std::string ReadSlim2t(BinaryInput& in, FileContents& out)
{
  const uint64_t size = in.GetSize();
  std::ostringstream s;
  if (size < 12)
  {
    s << "the file has " << size << " bytes, fewer than the 12-byte .slim2t header (degree, N, U)";
    return s.str();
  }
  int32_t degree = 0, n = 0, u = 0;
  in.ReadInt32(degree);
  in.ReadInt32(n);
  in.ReadInt32(u);
  out.Degree = degree;
  if (degree == 1 || degree == -1 || degree == 3 || degree == -3)
  {
    s << "degree " << degree << ": only quadratic .slim2t files (degree +2 or -2) are defined";
    return s.str();
  }
  if (degree != 2 && degree != -2)
  {
    s << "the header's degree field is " << degree << ", not +2 or -2: not a .slim2t file";
    return s.str();
  }
  if (n < 1)
  {
    s << "the header gives N = " << n << " nodes; a tree needs at least 1";
    return s.str();
  }
  if (u < 0)
  {
    s << "the header gives U = " << u << " user values per record; U must be >= 0";
    return s.str();
  }
  // 12 + 4 N (15 + U) bytes, checked by division so that nothing overflows.
  const uint64_t recordFloats = 15 + static_cast<uint64_t>(u);
  const uint64_t recordBytes = 4 * recordFloats;
  const uint64_t body = size - 12;
  if (body % recordBytes != 0 || body / recordBytes != static_cast<uint64_t>(n))
  {
    s.precision(0);
    s << std::fixed << "the file has " << size << " bytes, but its header (N = " << n
      << " records of 15 + U = " << recordFloats
      << " floats) needs 12 + 4*N*(15+U) = " << 12.0 + static_cast<double>(recordBytes) * n
      << " bytes: truncated file or not a .slim2t";
    return s.str();
  }

  out.Nodes.resize(static_cast<size_t>(n));
  std::string problem = ReadRecords(in,
    static_cast<uint64_t>(n),
    static_cast<size_t>(recordFloats),
    [&](uint64_t i, const float* v) -> std::string
    {
      std::ostringstream r;
      r << "record " << i << " (0-based): ";
      for (size_t f = 0; f < recordFloats; ++f)
      {
        if (!std::isfinite(v[f]))
        {
          r << "value " << f << " (" << Slim2tFieldName(f) << ") is not finite";
          return r.str();
        }
      }
      vtkSLIMNode& node = out.Nodes[i];
      std::copy(v, v + 3, node.Center);
      std::copy(v + 3, v + 13, node.Coefficients);
      node.Radius = v[13];
      if (!(node.Radius > 0.0))
      {
        r << "radius R = " << node.Radius << " is not positive";
        return r.str();
      }
      const double parent = v[14];
      if (parent == -1.0)
      {
        node.Parent = -1;
      }
      else if (i == 0)
      {
        r << "parent field " << parent << ": the first record must be a root (-1), since "
          << "parents must come before their children";
        return r.str();
      }
      else if (parent != std::floor(parent) || parent < 1.0 || parent > static_cast<double>(i))
      {
        r << "parent field " << parent << " is neither -1 (root) nor a 1-based record id in [1, "
          << i << "] (parents must come before their children, which also rules out cycles)";
        return r.str();
      }
      else
      {
        node.Parent = static_cast<vtkIdType>(parent) - 1;
      }
      node.Error = u > 0 ? v[15] : 0.0;
      return std::string();
    });
  if (!problem.empty())
  {
    return problem;
  }

  // Warnings of sec. 2.3 of the formats note: usable but suspicious data.
  if (u == 0)
  {
    out.Warnings.emplace_back(
      "no user values (U = 0): every Error is 0, so error-based LOD is unavailable");
  }
  else if (u > 1)
  {
    out.Warnings.push_back("U = " + std::to_string(u) +
      " user values per record: only user[0] (the fitting error) is kept");
  }
  // Children outside their parent's sphere and errors that grow downwards are allowed
  // (docs/data-model.md: the schema does not require nesting; the tree cut bounds whole
  // subtrees, and the fitter's support balls overlap by design): counted, not warned.
  for (size_t i = 0; i < out.Nodes.size(); ++i)
  {
    const vtkSLIMNode& node = out.Nodes[i];
    if (node.Parent < 0)
    {
      continue;
    }
    const vtkSLIMNode& parent = out.Nodes[static_cast<size_t>(node.Parent)];
    const double d = std::sqrt(vtkMath::Distance2BetweenPoints(node.Center, parent.Center));
    // float32 rounding of centres and radii: allow a relative 1e-5 of the parent radius.
    if (d + node.Radius > parent.Radius * (1.0 + 1e-5))
    {
      ++out.OutsideParent;
    }
    if (u > 0 && parent.Error < node.Error)
    {
      ++out.LargerErrorThanParent;
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
// The k-d tree of the internal ball centres of one .slim2 level.
struct CentreCloud
{
  const std::vector<vtkSLIMNode>* Nodes = nullptr;
  const std::vector<vtkIdType>* Ids = nullptr;
  size_t kdtree_get_point_count() const { return this->Ids->size(); }
  double kdtree_get_pt(size_t i, size_t dim) const
  {
    return (*this->Nodes)[static_cast<size_t>((*this->Ids)[i])].Center[dim];
  }
  template<class BBox>
  bool kdtree_get_bbox(BBox&) const
  {
    return false;
  }
};
using CentreTree =
  nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, CentreCloud>,
    CentreCloud,
    3,
    size_t>;

// Gives every ball of level i >= 1 its parent: the internal ball P of level i-1 whose
// support contains its centre (|c - c_P| < R_P) with the smallest |c - c_P| / R_P, ties
// to the first in the file. Balls without one stay roots.
void BuildSlim2Hierarchy(FileContents& out)
{
  std::vector<vtkSLIMNode>& nodes = out.Nodes;
  const int levels = out.Block.empty() ? 0 : out.Block.back() / 2 + 1;
  std::vector<std::vector<vtkIdType>> balls(static_cast<size_t>(levels));
  std::vector<std::vector<vtkIdType>> internal(static_cast<size_t>(levels));
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    const int block = out.Block[i];
    balls[static_cast<size_t>(block / 2)].push_back(static_cast<vtkIdType>(i));
    if (block % 2 == 1)
    {
      internal[static_cast<size_t>(block / 2)].push_back(static_cast<vtkIdType>(i));
    }
  }
  for (int level = 1; level < levels; ++level)
  {
    const std::vector<vtkIdType>& candidates = internal[static_cast<size_t>(level - 1)];
    const std::vector<vtkIdType>& queries = balls[static_cast<size_t>(level)];
    if (candidates.empty() || queries.empty())
    {
      continue;
    }
    double maxRadius = 0.0;
    for (vtkIdType c : candidates)
    {
      maxRadius = std::max(maxRadius, nodes[static_cast<size_t>(c)].Radius);
    }
    CentreCloud cloud;
    cloud.Nodes = &nodes;
    cloud.Ids = &candidates;
    CentreTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    vtkSMPThreadLocal<std::vector<std::pair<size_t, double>>> matchesTL;
    vtkSMPTools::For(0,
      static_cast<vtkIdType>(queries.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        std::vector<std::pair<size_t, double>>& matches = matchesTL.Local();
        for (vtkIdType q = begin; q < end; ++q)
        {
          vtkSLIMNode& node = nodes[static_cast<size_t>(queries[q])];
          matches.clear();
          tree.radiusSearch(
            node.Center, maxRadius * maxRadius, matches, nanoflann::SearchParams(32, 0, false));
          size_t best = candidates.size();
          double bestRatio = 0.0;
          for (const auto& m : matches)
          {
            const double r = nodes[static_cast<size_t>(candidates[m.first])].Radius;
            const double ratio = m.second / (r * r); // (|c - c_P| / R_P)^2
            if (ratio < 1.0 &&
              (best == candidates.size() || ratio < bestRatio ||
                (ratio == bestRatio && m.first < best)))
            {
              best = m.first;
              bestRatio = ratio;
            }
          }
          node.Parent = best < candidates.size() ? candidates[best] : -1;
        }
      });
  }

  std::vector<vtkIdType> children(nodes.size(), 0);
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    if (nodes[i].Parent >= 0)
    {
      ++children[static_cast<size_t>(nodes[i].Parent)];
    }
    else if (out.Block[i] >= 2)
    {
      ++out.Unparented;
    }
  }
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    out.ChildlessInternal += (out.Block[i] % 2 == 1 && children[i] == 0) ? 1 : 0;
  }
  if (out.Unparented > 0)
  {
    out.Warnings.push_back(std::to_string(out.Unparented) +
      " ball(s) of level >= 1 lie in no internal ball of the level above; they are roots");
  }
  if (out.ChildlessInternal > 0)
  {
    out.Warnings.push_back(std::to_string(out.ChildlessInternal) +
      " internal ball(s) contain no ball of the next level; they are childless nodes");
  }
}

//------------------------------------------------------------------------------
std::string ReadSlim2(BinaryInput& in, FileContents& out)
{
  const uint64_t size = in.GetSize();
  std::ostringstream s;
  if (size < 8)
  {
    s << "the file has " << size << " bytes, fewer than the 8-byte .slim2 header (degree, L)";
    return s.str();
  }
  int32_t degree = 0, levels = 0;
  in.ReadInt32(degree);
  in.ReadInt32(levels);
  out.Degree = degree;
  size_t recordFloats = 0;
  size_t coefficientOffset = 0; // where the file's coefficients go in a0..a9
  size_t coefficients = 0;
  if (degree == 2 || degree == -2)
  {
    recordFloats = 14;
    coefficients = 10;
  }
  else if (degree == 1 || degree == -1)
  {
    recordFloats = 8; // centre, x y z 1, R: a linear function is a quadric with a0..a5 = 0
    coefficientOffset = 6;
    coefficients = 4;
  }
  else if (degree == 3 || degree == -3)
  {
    return "cubic .slim2 files (degree 3) are not supported: SLIM-VTK trees hold quadrics";
  }
  else
  {
    s << "the header's degree field is " << degree << ", not +-1 or +-2: not a .slim2 file";
    return s.str();
  }
  if (levels < 1)
  {
    s << "the header gives L = " << levels << " levels; at least 1 is needed";
    return s.str();
  }
  if (static_cast<uint64_t>(levels) * 8 > size - 8)
  {
    s << "the header gives L = " << levels << " levels, whose 2L block counts alone need "
      << 8 + 8 * static_cast<uint64_t>(levels) << " bytes, but the file has " << size
      << ": truncated file or not a .slim2";
    return s.str();
  }
  const int blocks = 2 * levels;
  for (int k = 0; k < blocks; ++k)
  {
    std::ostringstream b;
    b << "block " << k << " (level " << k / 2 << ", " << (k % 2 ? "internal" : "leaf")
      << " balls): ";
    int32_t m = 0;
    if (!in.ReadInt32(m))
    {
      return b.str() + "the file ends before its count";
    }
    if (m < 0)
    {
      b << "negative count " << m;
      return b.str();
    }
    const uint64_t bytes = 4 * recordFloats * static_cast<uint64_t>(m);
    const uint64_t countsLeft = 4 * static_cast<uint64_t>(blocks - k - 1);
    if (bytes + countsLeft > in.GetRemaining())
    {
      b << m << " balls need " << bytes << " bytes (+" << countsLeft
        << " for the remaining counts) but only " << in.GetRemaining()
        << " remain: truncated file or wrong counts";
      return b.str();
    }
    const size_t first = out.Nodes.size();
    out.Nodes.resize(first + static_cast<size_t>(m));
    out.Block.resize(first + static_cast<size_t>(m), k);
    std::string problem = ReadRecords(in,
      static_cast<uint64_t>(m),
      recordFloats,
      [&](uint64_t i, const float* v) -> std::string
      {
        std::ostringstream r;
        r << b.str() << "record " << i << ": ";
        for (size_t f = 0; f < recordFloats; ++f)
        {
          if (!std::isfinite(v[f]))
          {
            r << "value " << f << " is not finite";
            return r.str();
          }
        }
        vtkSLIMNode& node = out.Nodes[first + i];
        std::copy(v, v + 3, node.Center);
        std::copy(v + 3, v + 3 + coefficients, node.Coefficients + coefficientOffset);
        node.Radius = v[recordFloats - 1];
        if (!(node.Radius > 0.0))
        {
          r << "radius R = " << node.Radius << " is not positive";
          return r.str();
        }
        return std::string();
      });
    if (!problem.empty())
    {
      return problem;
    }
  }
  if (in.GetRemaining() > 0)
  {
    s << in.GetRemaining() << " bytes follow the last block: wrong counts or not a .slim2 file";
    return s.str();
  }
  if (out.Nodes.empty())
  {
    return "every block is empty: the file has no balls";
  }
  BuildSlim2Hierarchy(out);
  return std::string();
}

//------------------------------------------------------------------------------
// Collects the errors and warnings an inner reader reports, instead of printing them.
class MessageCollector : public vtkCommand
{
public:
  static MessageCollector* New() { return new MessageCollector; }
  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    const std::string text = slimio::VTKMessageText(static_cast<const char*>(callData));
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(text);
  }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};
} // namespace

namespace
{
// "" or the first NumberOfComponents attribute of the XML part of a .vtp (before its
// appended data) that is not a positive integer. VTK 9.1's XML reader throws on a negative
// one and leaks the array it was making (found by the sanitizer run): refused before.
std::string BadComponentCount(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  const std::string key = "NumberOfComponents=\"";
  std::string line;
  while (std::getline(in, line, '>'))
  {
    if (line.find("<AppendedData") != std::string::npos)
    {
      break;
    }
    for (size_t at = line.find(key); at != std::string::npos; at = line.find(key, at + 1))
    {
      const size_t begin = at + key.size();
      const std::string value = line.substr(begin, line.find('"', begin) - begin);
      const bool digits = !value.empty() && value.size() < 10 &&
        std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; });
      if (!digits || std::stol(value) < 1)
      {
        return "NumberOfComponents=\"" + value + "\" is not a positive integer";
      }
    }
  }
  return std::string();
}
} // namespace

//------------------------------------------------------------------------------
vtkSLIMReader::vtkSLIMReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkSLIMReader::~vtkSLIMReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkSLIMReader::GetFormatAsString(int format)
{
  switch (format)
  {
    case FORMAT_AUTO:
      return "auto";
    case FORMAT_SLIM2T:
      return "slim2t";
    case FORMAT_SLIM2:
      return "slim2";
    case FORMAT_VTP:
      return "vtp";
    default:
      return nullptr;
  }
}

//------------------------------------------------------------------------------
int vtkSLIMReader::GetFormatFromFileName(const char* fileName)
{
  if (!fileName)
  {
    return FORMAT_AUTO;
  }
  const std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(fileName));
  if (ext == ".slim2t")
  {
    return FORMAT_SLIM2T;
  }
  if (ext == ".slim2")
  {
    return FORMAT_SLIM2;
  }
  if (ext == ".vtp")
  {
    return FORMAT_VTP;
  }
  return FORMAT_AUTO;
}

//------------------------------------------------------------------------------
void vtkSLIMReader::ResetResults()
{
  this->FormatRead = FORMAT_AUTO;
  this->FileDegree = 0;
  this->NumberOfNodes = 0;
  this->NumberOfLeaves = 0;
  this->NumberOfRoots = 0;
  this->NumberOfLevels = 0;
  this->NumberOfChildlessInternalNodes = 0;
  this->NumberOfUnparentedNodes = 0;
  this->NumberOfNodesOutsideParent = 0;
  this->NumberOfNodesWithLargerErrorThanParent = 0;
  this->ErrorMessage.clear();
  this->SetErrorCode(vtkErrorCode::NoError);
}

//------------------------------------------------------------------------------
int vtkSLIMReader::Fail(vtkPolyData* output, const std::string& problem)
{
  const unsigned long code = this->GetErrorCode() == vtkErrorCode::NoError
    ? static_cast<unsigned long>(vtkErrorCode::FileFormatError)
    : this->GetErrorCode();
  this->ResetResults();
  this->SetErrorCode(code);
  this->ErrorMessage =
    (this->FileName && *this->FileName) ? std::string(this->FileName) + ": " + problem : problem;
  vtkErrorMacro(<< this->ErrorMessage);
  output->Initialize();
  // The error is reported above; returning 1 keeps the executive from adding a second,
  // less useful one. Callers test GetErrorCode() or GetErrorMessage().
  return 1;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> vtkSLIMReader::ReadXMLPolyData(const char* path,
  std::string& why,
  std::vector<std::string>* warnings)
{
  why.clear();
  const std::string name = path ? path : "";
  vtkNew<vtkXMLPolyDataReader> xml;
  try
  {
    if (name.empty() || !xml->CanReadFile(name.c_str()))
    {
      why = "not a VTK XML PolyData (.vtp) file";
      return nullptr;
    }
    const std::string components = BadComponentCount(name);
    if (!components.empty())
    {
      why = "cannot be read as VTK XML PolyData: " + components;
      return nullptr;
    }
    // Errors of the reader, of its XML parser and of its executive are collected and
    // reported as one error.
    vtkNew<MessageCollector> messages;
    xml->AddObserver(vtkCommand::ErrorEvent, messages);
    xml->AddObserver(vtkCommand::WarningEvent, messages);
    xml->SetReaderErrorObserver(messages);
    xml->SetParserErrorObserver(messages);
    xml->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, messages);
    xml->SetFileName(name.c_str());
    xml->Update();
    if (!messages->Errors.empty() || xml->GetErrorCode() != vtkErrorCode::NoError)
    {
      why = "cannot be read as VTK XML PolyData: " +
        (messages->Errors.empty() ? std::string(vtkErrorCode::GetStringFromErrorCode(
                                      static_cast<unsigned long>(xml->GetErrorCode())))
                                  : messages->Errors.front());
      return nullptr;
    }
    if (warnings)
    {
      *warnings = messages->Warnings;
    }
  }
  catch (const std::exception& e)
  {
    // VTK 9.1's XML reader throws on some damaged headers (std::length_error for
    // NumberOfComponents="-1").
    why = std::string("cannot be read as VTK XML PolyData: the reader failed (") + e.what() + ")";
    return nullptr;
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->ShallowCopy(xml->GetOutput());
  return data;
}

//------------------------------------------------------------------------------
int vtkSLIMReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  // Nothing thrown below (by VTK's XML reader on a damaged header, by an allocation)
  // leaves this reader: it becomes an error like any other.
  try
  {
    return this->ReadFile(output);
  }
  catch (const std::exception& e)
  {
    return this->Fail(output, std::string("read failed: ") + e.what());
  }
  catch (...)
  {
    return this->Fail(output, "read failed: unknown exception");
  }
}

//------------------------------------------------------------------------------
int vtkSLIMReader::ReadFile(vtkPolyData* output)
{
  this->ResetResults();
  if (!this->FileName || !*this->FileName)
  {
    return this->Fail(output, "no file name given (SetFileName)");
  }
  const std::string path = this->FileName;
  int format = this->Format;
  if (format == FORMAT_AUTO)
  {
    format = GetFormatFromFileName(path.c_str());
    if (format == FORMAT_AUTO)
    {
      return this->Fail(output,
        "unknown extension '" + vtksys::SystemTools::GetFilenameLastExtension(path) +
          "': expected .slim2t, .slim2 or .vtp (or set the format explicitly)");
    }
  }
  if (!vtksys::SystemTools::FileExists(path))
  {
    this->SetErrorCode(vtkErrorCode::FileNotFoundError);
    return this->Fail(output, "no such file");
  }
  if (vtksys::SystemTools::FileIsDirectory(path))
  {
    return this->Fail(output, "is a directory, not a file");
  }

  vtkSmartPointer<vtkPolyData> tree;
  std::vector<std::string> warnings;
  FileContents contents;
  if (format == FORMAT_VTP)
  {
    std::string problem;
    vtkSmartPointer<vtkPolyData> xml = ReadXMLPolyData(path.c_str(), problem, &warnings);
    if (!xml)
    {
      return this->Fail(output, problem);
    }
    // Files of the dense sharp layout (one SharpCoefficients row per node) are read compact;
    // a file of a newer schema is refused before anything is converted.
    problem = vtkSLIMTree::CheckSchemaVersion(xml);
    if (problem.empty())
    {
      problem = vtkSLIMTree::CompactSharpArrays(xml);
    }
    if (problem.empty())
    {
      problem = vtkSLIMTree::Check(xml);
    }
    if (!problem.empty())
    {
      return this->Fail(output, "not a valid SLIM tree: " + problem);
    }
    tree = xml;
    if (this->Orientation == ORIENTATION_ORIENTED || this->Orientation == ORIENTATION_UNORIENTED)
    {
      vtkNew<vtkFieldData> fieldData;
      fieldData->ShallowCopy(tree->GetFieldData());
      vtkNew<vtkIntArray> oriented;
      oriented->SetName(vtkSLIMTree::OrientedArrayName());
      oriented->InsertNextValue(this->Orientation == ORIENTATION_ORIENTED ? 1 : 0);
      fieldData->AddArray(oriented);
      tree->SetFieldData(fieldData);
    }
  }
  else
  {
    BinaryInput in;
    std::string problem = in.Open(path);
    if (problem.empty())
    {
      problem = format == FORMAT_SLIM2T ? ReadSlim2t(in, contents) : ReadSlim2(in, contents);
    }
    if (!problem.empty())
    {
      return this->Fail(output, problem);
    }
    this->FileDegree = contents.Degree;
    bool oriented = contents.Degree > 0;
    if (this->Orientation == ORIENTATION_ORIENTED)
    {
      oriented = true;
    }
    else if (this->Orientation == ORIENTATION_UNORIENTED)
    {
      oriented = false;
    }
    else if (this->Orientation == ORIENTATION_DEFAULT && format == FORMAT_SLIM2T)
    {
      oriented = true; // mesh2slim always writes -2 (sec. 2.5 of the formats note)
    }
    std::string why;
    std::vector<vtkIdType> newIds;
    tree = vtkSLIMTree::FromNodes(contents.Nodes, oriented, &why, &newIds);
    if (!tree)
    {
      return this->Fail(output, "cannot build the tree: " + why);
    }
    vtkNew<vtkIntArray> degree;
    degree->SetName(FileDegreeArrayName());
    degree->InsertNextValue(contents.Degree);
    tree->GetFieldData()->AddArray(degree);
    if (format == FORMAT_SLIM2)
    {
      vtkNew<vtkIntArray> block;
      block->SetName(Slim2BlockArrayName());
      block->SetNumberOfTuples(static_cast<vtkIdType>(contents.Block.size()));
      for (size_t i = 0; i < contents.Block.size(); ++i)
      {
        block->SetValue(newIds[i], contents.Block[i]);
      }
      tree->GetPointData()->AddArray(block);
    }
    warnings = contents.Warnings;
  }

  for (const std::string& warning : warnings)
  {
    vtkWarningMacro(<< path << ": " << warning);
  }
  output->ShallowCopy(tree);
  this->FormatRead = format;
  this->NumberOfNodes = vtkSLIMTree::GetNumberOfNodes(output);
  this->NumberOfLeaves = vtkSLIMTree::GetNumberOfLeaves(output);
  this->NumberOfRoots = vtkSLIMTree::GetNumberOfRoots(output);
  this->NumberOfLevels = vtkSLIMTree::GetMaximumLevel(output) + 1;
  this->NumberOfChildlessInternalNodes = contents.ChildlessInternal;
  this->NumberOfUnparentedNodes = contents.Unparented;
  this->NumberOfNodesOutsideParent = contents.OutsideParent;
  this->NumberOfNodesWithLargerErrorThanParent = contents.LargerErrorThanParent;
  return 1;
}

//------------------------------------------------------------------------------
void vtkSLIMReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Format: " << GetFormatAsString(this->Format) << "\n";
  static const char* orientations[] = { "Default", "FromFile", "Oriented", "Unoriented" };
  os << indent << "Orientation: " << orientations[this->Orientation] << "\n";
  os << indent << "FormatRead: " << GetFormatAsString(this->FormatRead) << "\n";
  os << indent << "FileDegree: " << this->FileDegree << "\n";
  os << indent << "NumberOfNodes: " << this->NumberOfNodes << "\n";
  os << indent << "NumberOfLeaves: " << this->NumberOfLeaves << "\n";
  os << indent << "NumberOfRoots: " << this->NumberOfRoots << "\n";
  os << indent << "NumberOfNodesOutsideParent: " << this->NumberOfNodesOutsideParent << "\n";
  os << indent
     << "NumberOfNodesWithLargerErrorThanParent: " << this->NumberOfNodesWithLargerErrorThanParent
     << "\n";
  os << indent << "NumberOfLevels: " << this->NumberOfLevels << "\n";
  os << indent << "NumberOfChildlessInternalNodes: " << this->NumberOfChildlessInternalNodes
     << "\n";
  os << indent << "NumberOfUnparentedNodes: " << this->NumberOfUnparentedNodes << "\n";
  os << indent << "ErrorMessage: " << (this->ErrorMessage.empty() ? "(none)" : this->ErrorMessage)
     << "\n";
}
