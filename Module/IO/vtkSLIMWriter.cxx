// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMWriter.h"

#include "vtkByteSwap.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSLIMReader.h" // for the format names and the extra array names
#include "vtkSLIMTree.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx> // for GetFilenamePath, FileIsDirectory

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

#ifdef _WIN32
#include <process.h> // for _getpid
#define slim_getpid _getpid
#else
#include <sys/stat.h> // for stat, fchmod
#include <unistd.h>   // for getpid, fsync
#define slim_getpid getpid
#endif

vtkStandardNewMacro(vtkSLIMWriter);

namespace
{
//------------------------------------------------------------------------------
// A file written under a temporary name in the destination folder and renamed over the
// destination by Commit(); destroyed without Commit(), it removes the temporary file.
class AtomicFile
{
public:
  ~AtomicFile() { this->Abort(); }

  std::string Open(const std::string& target)
  {
    this->Target = target;
    std::string dir = vtksys::SystemTools::GetFilenamePath(target);
    if (dir.empty())
    {
      dir = ".";
    }
    if (!vtksys::SystemTools::FileIsDirectory(dir))
    {
      return "the folder '" + dir + "' does not exist";
    }
    if (vtksys::SystemTools::FileIsDirectory(target))
    {
      return "is a directory";
    }
    static std::atomic<unsigned> counter{ 0 };
    const std::string name = vtksys::SystemTools::GetFilenameName(target);
    for (int attempt = 0; attempt < 100; ++attempt)
    {
      std::ostringstream temp;
      temp << dir << "/." << name << "." << slim_getpid() << "." << counter++ << ".tmp";
      // "x": fail if it exists; the file gets the usual 0666 & ~umask permissions.
      this->File = std::fopen(temp.str().c_str(), "wbx");
      if (this->File)
      {
        this->TempName = temp.str();
#ifndef _WIN32
        struct stat st;
        if (::stat(target.c_str(), &st) == 0)
        {
          ::fchmod(::fileno(this->File), st.st_mode & 07777); // keep the old file's mode
        }
#endif
        return std::string();
      }
      if (errno != EEXIST)
      {
        return "cannot create a temporary file in '" + dir + "' (" + std::strerror(errno) + ")";
      }
    }
    return "cannot find an unused temporary file name in '" + dir + "'";
  }

  bool Write(const void* data, size_t bytes)
  {
    return this->File && std::fwrite(data, 1, bytes, this->File) == bytes;
  }

  std::string Commit()
  {
    if (!this->File)
    {
      return "no open file";
    }
    bool ok = std::fflush(this->File) == 0 && !std::ferror(this->File);
#ifndef _WIN32
    ok = ok && ::fsync(::fileno(this->File)) == 0;
#endif
    const int err = errno;
    ok = std::fclose(this->File) == 0 && ok;
    this->File = nullptr;
    if (!ok)
    {
      this->Abort();
      return std::string("writing the temporary file failed (") + std::strerror(err) + ")";
    }
    if (std::rename(this->TempName.c_str(), this->Target.c_str()) != 0)
    {
      const std::string why = std::strerror(errno);
      this->Abort();
      return "cannot rename the temporary file over the destination (" + why + ")";
    }
    this->TempName.clear();
    return std::string();
  }

  void Abort()
  {
    if (this->File)
    {
      std::fclose(this->File);
      this->File = nullptr;
    }
    if (!this->TempName.empty())
    {
      std::remove(this->TempName.c_str());
      this->TempName.clear();
    }
  }

private:
  std::string Target;
  std::string TempName;
  std::FILE* File = nullptr;
};

//------------------------------------------------------------------------------
// Little-endian records, buffered; a value that does not fit in float32 is an error.
class RecordWriter
{
public:
  explicit RecordWriter(AtomicFile& file)
    : File(file)
  {
    this->Buffer.reserve(Capacity);
  }

  bool Int(int32_t value)
  {
    vtkByteSwap::Swap4LE(&value);
    return this->Flush() && this->File.Write(&value, 4);
  }

  // Appends one float; returns false when `value` is outside float32's range.
  bool Float(double value)
  {
    if (!(std::fabs(value) <= static_cast<double>(std::numeric_limits<float>::max())))
    {
      return false;
    }
    this->Buffer.push_back(static_cast<float>(value));
    return this->Buffer.size() < Capacity || this->Flush();
  }

  bool Flush()
  {
    if (this->Buffer.empty())
    {
      return true;
    }
    vtkByteSwap::Swap4LERange(this->Buffer.data(), this->Buffer.size());
    const bool ok = this->File.Write(this->Buffer.data(), 4 * this->Buffer.size());
    this->Buffer.clear();
    this->Failed = this->Failed || !ok;
    return ok;
  }

  bool Failed = false;

private:
  static constexpr size_t Capacity = 65536;
  AtomicFile& File;
  std::vector<float> Buffer;
};

struct TreeArrays
{
  explicit TreeArrays(vtkPolyData* tree)
    : Tree(tree)
  {
    vtkPointData* pd = tree->GetPointData();
    this->Radius = pd->GetArray(vtkSLIMTree::RadiusArrayName());
    this->Coefficients = pd->GetArray(vtkSLIMTree::CoefficientsArrayName());
    this->Parent = pd->GetArray(vtkSLIMTree::ParentArrayName());
    this->Level = pd->GetArray(vtkSLIMTree::LevelArrayName());
    this->ChildCount = pd->GetArray(vtkSLIMTree::ChildCountArrayName());
    this->Error = pd->GetArray(vtkSLIMTree::ErrorArrayName());
  }
  vtkPolyData* Tree;
  vtkDataArray* Radius;
  vtkDataArray* Coefficients;
  vtkDataArray* Parent;
  vtkDataArray* Level;
  vtkDataArray* ChildCount;
  vtkDataArray* Error;
};

// Centre, a0..a9, R of node i.
bool WriteBall(RecordWriter& out, const TreeArrays& a, vtkIdType i, std::string& field)
{
  double c[3];
  a.Tree->GetPoint(i, c);
  for (int k = 0; k < 3; ++k)
  {
    if (!out.Float(c[k]))
    {
      field = "centre";
      return false;
    }
  }
  for (int k = 0; k < 10; ++k)
  {
    if (!out.Float(a.Coefficients->GetComponent(i, k)))
    {
      field = "coefficient a" + std::to_string(k);
      return false;
    }
  }
  if (!out.Float(a.Radius->GetComponent(i, 0)))
  {
    field = "radius";
    return false;
  }
  return true;
}

std::string OutOfRange(vtkIdType node, const std::string& field)
{
  return "node " + std::to_string(node) + ": " + field + " is outside the float32 range";
}

//------------------------------------------------------------------------------
std::string WriteSlim2t(vtkPolyData* tree, bool negativeDegree, AtomicFile& file)
{
  const vtkIdType n = tree->GetNumberOfPoints();
  const TreeArrays a(tree);
  RecordWriter out(file);
  out.Int(negativeDegree ? -2 : 2);
  out.Int(static_cast<int32_t>(n));
  out.Int(1);
  std::string field;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!WriteBall(out, a, i, field))
    {
      return OutOfRange(i, field);
    }
    const vtkIdType parent = static_cast<vtkIdType>(a.Parent->GetComponent(i, 0));
    out.Float(parent < 0 ? -1.0 : static_cast<double>(parent + 1)); // exact up to 2^24
    if (!out.Float(a.Error->GetComponent(i, 0)))
    {
      return OutOfRange(i, "error");
    }
    if (out.Failed)
    {
      break;
    }
  }
  out.Flush();
  return out.Failed
    ? std::string("writing the temporary file failed (") + std::strerror(errno) + ")"
    : std::string();
}

//------------------------------------------------------------------------------
std::string WriteSlim2(vtkPolyData* tree, bool oriented, AtomicFile& file, std::string& warning)
{
  const vtkIdType n = tree->GetNumberOfPoints();
  const TreeArrays a(tree);
  // Block of each node: from SLIM2Block when it is usable, else depth and children.
  std::vector<int> block(static_cast<size_t>(n));
  vtkDataArray* given = tree->GetPointData()->GetArray(vtkSLIMReader::Slim2BlockArrayName());
  bool useGiven = given && given->GetNumberOfComponents() == 1 && given->GetNumberOfTuples() == n;
  for (vtkIdType i = 0; useGiven && i < n; ++i)
  {
    const double b = given->GetComponent(i, 0);
    useGiven = b >= 0 && b < (1 << 30) && b == std::floor(b);
    block[i] = static_cast<int>(b);
  }
  if (given && !useGiven)
  {
    warning = std::string("the point-data array '") + vtkSLIMReader::Slim2BlockArrayName() +
      "' is not one valid block index per node; blocks are taken from the tree levels";
  }
  if (!useGiven)
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      block[i] = 2 * static_cast<int>(a.Level->GetComponent(i, 0)) +
        (a.ChildCount->GetComponent(i, 0) > 0 ? 1 : 0);
    }
  }
  int maxBlock = 0;
  for (int b : block)
  {
    maxBlock = std::max(maxBlock, b);
  }
  const int levels = maxBlock / 2 + 1;
  // Counting sort of the node ids by block (ids keep their order within a block).
  std::vector<vtkIdType> offsets(static_cast<size_t>(2 * levels) + 1, 0);
  for (int b : block)
  {
    ++offsets[static_cast<size_t>(b) + 1];
  }
  for (size_t k = 1; k < offsets.size(); ++k)
  {
    offsets[k] += offsets[k - 1];
  }
  std::vector<vtkIdType> order(static_cast<size_t>(n));
  {
    std::vector<vtkIdType> fill(offsets.begin(), offsets.end() - 1);
    for (vtkIdType i = 0; i < n; ++i)
    {
      order[static_cast<size_t>(fill[static_cast<size_t>(block[i])]++)] = i;
    }
  }

  RecordWriter out(file);
  out.Int(oriented ? 2 : -2);
  out.Int(levels);
  std::string field;
  for (int k = 0; k < 2 * levels && !out.Failed; ++k)
  {
    out.Int(static_cast<int32_t>(offsets[k + 1] - offsets[k]));
    for (vtkIdType j = offsets[k]; j < offsets[k + 1] && !out.Failed; ++j)
    {
      if (!WriteBall(out, a, order[static_cast<size_t>(j)], field))
      {
        return OutOfRange(order[static_cast<size_t>(j)], field);
      }
    }
  }
  out.Flush();
  return out.Failed
    ? std::string("writing the temporary file failed (") + std::strerror(errno) + ")"
    : std::string();
}

//------------------------------------------------------------------------------
std::string WriteVTP(vtkPolyData* tree, AtomicFile& file)
{
  vtkNew<vtkXMLPolyDataWriter> xml;
  xml->SetInputData(tree);
  xml->SetDataModeToAppended();
  xml->EncodeAppendedDataOff();
  xml->SetCompressorTypeToZLib();
  xml->WriteToOutputStringOn();
  if (!xml->Write())
  {
    return std::string("vtkXMLPolyDataWriter failed (") +
      vtkErrorCode::GetStringFromErrorCode(static_cast<unsigned long>(xml->GetErrorCode())) + ")";
  }
  const std::string bytes = xml->GetOutputString();
  if (!file.Write(bytes.data(), bytes.size()))
  {
    return std::string("writing the temporary file failed (") + std::strerror(errno) + ")";
  }
  return std::string();
}
} // namespace

//------------------------------------------------------------------------------
vtkSLIMWriter::vtkSLIMWriter() = default;

//------------------------------------------------------------------------------
vtkSLIMWriter::~vtkSLIMWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
vtkPolyData* vtkSLIMWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

//------------------------------------------------------------------------------
int vtkSLIMWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
void vtkSLIMWriter::Fail(const std::string& problem, unsigned long errorCode)
{
  this->ErrorMessage =
    (this->FileName && *this->FileName) ? std::string(this->FileName) + ": " + problem : problem;
  vtkErrorMacro(<< this->ErrorMessage);
  this->SetErrorCode(errorCode);
}

//------------------------------------------------------------------------------
void vtkSLIMWriter::WriteData()
{
  this->ErrorMessage.clear();
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    this->Fail("no file name given (SetFileName)", vtkErrorCode::NoFileNameError);
    return;
  }
  const std::string path = this->FileName;
  int format = this->Format;
  if (format == FORMAT_AUTO)
  {
    format = vtkSLIMReader::GetFormatFromFileName(path.c_str());
    if (format == FORMAT_AUTO)
    {
      this->Fail("unknown extension '" + vtksys::SystemTools::GetFilenameLastExtension(path) +
          "': expected .slim2t, .slim2 or .vtp (or set the format explicitly)",
        vtkErrorCode::UnknownError);
      return;
    }
  }
  vtkPolyData* tree = this->GetInput();
  const std::string problem = vtkSLIMTree::Check(tree);
  if (!problem.empty())
  {
    this->Fail("the input is not a valid SLIM tree (" + problem + "); nothing written",
      vtkErrorCode::UnknownError);
    return;
  }
  const vtkIdType n = tree->GetNumberOfPoints();
  const vtkIdType sharp = vtkSLIMTree::GetNumberOfSharpNodes(tree);
  if (format != FORMAT_VTP && sharp > 0)
  {
    // The authors' formats hold one polynomial per ball: writing only the first function
    // of an edge or corner node would lose its crease silently.
    this->Fail("the tree has " + std::to_string(sharp) + " sharp nodes (edge and corner " +
        "functions), which ." + (format == FORMAT_SLIM2T ? "slim2t" : "slim2") +
        " cannot hold: write .vtp instead; nothing written",
      vtkErrorCode::UnknownError);
    return;
  }
  if (format == FORMAT_SLIM2T && n > GetMaximumSlim2tNodes())
  {
    this->Fail("the tree has " + std::to_string(n) +
        " nodes; .slim2t stores parent ids as float32, exact only up to 2^24 = 16777216 "
        "nodes: write .vtp instead",
      vtkErrorCode::UnknownError);
    return;
  }
  if (format == FORMAT_SLIM2 && n > std::numeric_limits<int32_t>::max())
  {
    this->Fail(
      "the tree has more nodes than .slim2's int32 counts can hold", vtkErrorCode::UnknownError);
    return;
  }

  AtomicFile file;
  std::string why = file.Open(path);
  if (!why.empty())
  {
    this->Fail(why, vtkErrorCode::CannotOpenFileError);
    return;
  }
  const bool oriented = vtkSLIMTree::IsOriented(tree);
  std::string warning;
  if (format == FORMAT_SLIM2T)
  {
    vtkDataArray* degree = tree->GetFieldData()->GetArray(vtkSLIMReader::FileDegreeArrayName());
    const bool fileNegative =
      degree && degree->GetNumberOfTuples() > 0 && degree->GetComponent(0, 0) < 0;
    why = WriteSlim2t(tree, fileNegative || !oriented, file);
  }
  else if (format == FORMAT_SLIM2)
  {
    why = WriteSlim2(tree, oriented, file, warning);
  }
  else
  {
    why = WriteVTP(tree, file);
  }
  if (why.empty())
  {
    why = file.Commit();
  }
  if (!why.empty())
  {
    file.Abort();
    this->Fail(why + "; the destination is unchanged", vtkErrorCode::UnknownError);
    return;
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< path << ": " << warning);
  }
}

//------------------------------------------------------------------------------
void vtkSLIMWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Format: " << vtkSLIMReader::GetFormatAsString(this->Format) << "\n";
  os << indent << "ErrorMessage: " << (this->ErrorMessage.empty() ? "(none)" : this->ErrorMessage)
     << "\n";
}
