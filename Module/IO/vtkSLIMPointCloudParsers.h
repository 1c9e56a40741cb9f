// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to SLIM::IO (not installed, not wrapped): the file parsers behind
// vtkSLIMPointCloudReader and the clean-up of what they read.
//
// Each parser takes the whole file and hands over a RawData: points, optional per-point
// normals and polygons, or an Error naming what is wrong and where. The own parsers exist
// because the library readers failed on the project's damaged-file corpus
// (Testing/Cli/fuzz_inputs.py, the 400 cases of ctest Cli-FitDamagedFiles); the failure
// that rules each library reader out is stated at the top of its parser. STL goes through
// VTK's vtkSTLReader.
#ifndef vtkSLIMPointCloudParsers_h
#define vtkSLIMPointCloudParsers_h

#include "vtkType.h" // for vtkIdType

#include <cstddef>     // for size_t
#include <string>      // for std::string
#include <string_view> // for std::string_view
#include <vector>      // for std::vector

namespace vtkSLIMPointCloudParsers
{
/** What a parser hands over: points, optional per-point normals, polygons. */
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
  /** Appends a face without repeated consecutive vertices; fewer than 3 left: skipped. */
  void AddFace(const vtkIdType* ids, size_t n);
  /** Range check of all face indices against the point count (sets Error). */
  bool CheckFaces();
};

/** Lower-case extension of a file name, with the dot ("" for none). */
std::string Extension(const char* fileName);

/** The whole file; false with `error` set when it cannot be read. */
bool Slurp(const std::string& path, std::string& data, std::string& error);

///@{
/** The parsers, by format. STL needs the path: vtkSTLReader reads the file itself. */
RawData ReadXYZ(const std::string& data);
RawData ReadOFF(const std::string& data);
RawData ReadOBJ(const std::string& data);
RawData ReadPLY(const std::string& data);
RawData ReadSTL(const std::string& path, const std::string& data);
///@}

/** What CleanUp did. */
struct CleanUpReport
{
  vtkIdType NonFinite = 0; // points with a non-finite coordinate
  vtkIdType Merged = 0;    // mesh vertices that coincided exactly with an earlier one
  vtkIdType Unused = 0;    // mesh vertices used by no face
};

/**
 * Meshes: faces using a point with a non-finite coordinate are dropped, exactly
 * coincident vertices merged (the first represents them; file normals of merged ones are
 * summed) and vertices used by no face dropped, all by one renumbering that keeps the
 * file order. Points with a non-finite coordinate stay, unused, in their place: the
 * normal policy removes and counts them (as it does for point clouds, which CleanUp leaves
 * alone).
 */
CleanUpReport CleanUp(RawData& raw);

/** Helpers shared by the text parsers. */
namespace Text
{
bool IsSpace(char c);
bool HasNul(const std::string& data);
/** A number spanning exactly [b, e) (a leading '+' allowed). */
bool ParseDouble(const char* b, const char* e, double& v);
bool ParseDouble(std::string_view s, double& v);
/** A whole number that fits a long long. */
bool ParseIndex(std::string_view s, long long& v);
/** "line N: " */
std::string AtLine(size_t line);
/** Whitespace-separated tokens of a line, up to a comment character (0: none). */
void Tokenize(std::string_view line,
  std::vector<std::string_view>& tokens,
  char comment = 0,
  bool commaIsSpace = false);

/** Lines of a text buffer, with their numbers (1-based). */
class Lines
{
public:
  explicit Lines(const std::string& text)
    : Text(text)
  {
  }
  bool Next(std::string_view& line);
  size_t LineNumber() const { return this->Number; }

private:
  const std::string& Text;
  size_t Pos = 0;
  size_t Number = 0;
};
} // namespace Text
} // namespace vtkSLIMPointCloudParsers

#endif
// VTK-HeaderTest-Exclude: vtkSLIMPointCloudParsers.h
