// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMPointCloudReader on bad input written by this test: missing, truncated, garbage,
// out-of-range and empty files in every format, and impossible normal sources. Each must
// give an error naming the problem, an error code and an empty output (never a crash).
#include "slimPointCloudTestHelpers.h"

#include "vtkErrorCode.h"
#include "vtkTestUtilities.h"

#include <filesystem>

namespace
{
using slimpc::Expect;

void ExpectFailure(const std::string& path,
  const std::string& fragment,
  int source = vtkSLIMNormalEstimation::NORMALS_AUTO)
{
  slimpc::Read r(path, source);
  const std::string message = r.Observer->GetErrorMessage();
  const std::string name = std::filesystem::path(path).filename().string();
  Expect(r.Observer->GetError(), name + ": an error");
  Expect(message.find(fragment) != std::string::npos,
    name + ": the error says '" + fragment + "': " + message);
  Expect(r.Output->GetNumberOfPoints() == 0 && r.Output->GetNumberOfCells() == 0,
    name + ": empty output");
  Expect(r.Reader->GetErrorCode() != vtkErrorCode::NoError, name + ": an error code");
}

const std::string PlyHeader = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                              "property float y\nproperty float z\n";
} // namespace

int TestSLIMPointCloudReaderBadInput(int argc, char* argv[])
{
  char* temp =
    vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", "Testing/Temporary");
  const std::string dir = std::string(temp) + "/SLIMPointCloudReaderBadInput";
  delete[] temp;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  auto file = [&](const std::string& name, const std::string& text)
  {
    slimpc::WriteText(dir + "/" + name, text);
    return dir + "/" + name;
  };

  // No file, a folder, an unknown extension.
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    vtkNew<vtkSLIMPointCloudReader> reader;
    reader->AddObserver(vtkCommand::ErrorEvent, observer);
    reader->Update();
    Expect(observer->GetErrorMessage().find("No FileName") != std::string::npos &&
        reader->GetErrorCode() == vtkErrorCode::NoFileNameError,
      "no file name");
  }
  ExpectFailure(dir + "/missing.ply", "no such file");
  std::filesystem::create_directories(dir + "/folder.xyz", ec);
  ExpectFailure(dir + "/folder.xyz", "no such file");
  ExpectFailure(file("points.txt", "0 0 0\n"), "unknown extension");

  // PLY.
  ExpectFailure(file("truncated_ascii.ply",
                  PlyHeader +
                    "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                    "0 0 0\n1 0 0\n0 1 0\n3 0 1"),
    "face 0: unexpected end of file");
  ExpectFailure(file("short_ascii.ply", PlyHeader + "end_header\n0 0 0\n1 0"), "truncated");
  {
    std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\n"
                    "property float y\nproperty float z\nend_header\n";
    s.append(100, '\0');
    ExpectFailure(file("truncated_binary.ply", s), "truncated");
    std::string f = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                    "property float y\nproperty float z\nelement face 2\n"
                    "property list uchar int vertex_indices\nend_header\n";
    f.append(36, '\0');
    f += '\3';
    f.append(12, '\0'); // face 0 complete
    f += '\3';
    f.append(4, '\0'); // face 1 cut after its first index
    ExpectFailure(file("truncated_faces.ply", f), "face 1: unexpected end of file");
  }
  ExpectFailure(file("garbage_value.ply", PlyHeader + "end_header\n0 0 0\n1 2 abc\n0 1 0\n"),
    "'abc' is not a number");
  ExpectFailure(file("no_magic.ply", "\x01\x02garbage\x00\xff"), "not a PLY file");
  ExpectFailure(file("no_end_header.ply", PlyHeader), "end_header");
  ExpectFailure(
    file("bad_format.ply", "ply\nformat binary_middle_endian 1.0\nelement vertex 0\nend_header\n"),
    "unknown format");
  ExpectFailure(file("huge_count.ply",
                  "ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\n"
                  "property float y\nproperty float z\nend_header\n0 0 0\n"),
    "more than the rest of the file");
  ExpectFailure(file("out_of_range.ply",
                  "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                  "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
    "refers to vertex 7");
  ExpectFailure(file("no_xyz.ply",
                  "ply\nformat ascii 1.0\nelement vertex 1\nproperty float u\nend_header\n0\n"),
    "no x, y, z");
  ExpectFailure(file("zero_points.ply",
                  "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                  "property float z\nend_header\n"),
    "no points");

  // OFF.
  ExpectFailure(
    file("truncated.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "truncated: 1 of 2 faces");
  ExpectFailure(file("not.off", "COFFEE\n3 1 0\n"), "not an OFF file");
  ExpectFailure(file("bad_counts.off", "OFF\nthree 1 0\n"), "bad counts");
  ExpectFailure(
    file("out_of_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), "refers to vertex 3");
  ExpectFailure(file("huge.off", "OFF\n4000000000 1 0\n0 0 0\n"), "do not fit in the file");

  // OBJ.
  ExpectFailure(file("bad_vertex.obj", "v 1 2 3\nv 1 x 3\n"), "line 2: bad 'v' line");
  ExpectFailure(
    file("out_of_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "refers to vertex 8");
  ExpectFailure(
    file("bad_corner.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 three\n"), "bad face corner");
  ExpectFailure(file("binary.obj", std::string("v 0 0 0\n\0\x01\x02", 11)), "binary data");
  ExpectFailure(file("comments.obj", "# nothing\ng group\n"), "no points");

  // XYZ / NPTS.
  ExpectFailure(
    file("garbage.xyz", "0 0 0 0 0 1\n1 0 zero 0 0 1\n"), "line 2: 'zero' is not a number");
  ExpectFailure(file("columns.npts", "0 0 0 0 0 1\n1 0 0\n"), "line 2: 3 values; expected 6");
  ExpectFailure(file("four.xyz", "0 0 0 1\n"), "expected 3 (x y z) or 6");
  ExpectFailure(file("empty.xyz", ""), "no points");
  ExpectFailure(file("nan.xyz", "nan 0 0\n0 inf 0\n"), "no usable points");

  // STL.
  {
    std::string s(80, ' ');
    const uint32_t count = 10; // announces 10 triangles, holds 2
    s.append(reinterpret_cast<const char*>(&count), 4);
    s.append(100, '\0');
    ExpectFailure(file("truncated.stl", s), "not a complete binary STL");
  }
  ExpectFailure(
    file("broken_ascii.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\n"),
    "ascii STL");
  ExpectFailure(file("tiny.stl", "abc"), "too short");

  // Normal sources the file cannot serve.
  const std::string plain = file("plain.xyz", "0 0 0\n1 0 0\n0 1 0\n1 1 0.1\n");
  ExpectFailure(plain, "has no normals", vtkSLIMNormalEstimation::NORMALS_FROM_INPUT);
  ExpectFailure(plain, "has no faces", vtkSLIMNormalEstimation::NORMALS_FROM_MESH);

  // The same reader recovers after an error.
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    vtkNew<vtkSLIMPointCloudReader> reader;
    reader->AddObserver(vtkCommand::ErrorEvent, observer);
    reader->SetFileName((dir + "/garbage.xyz").c_str());
    reader->Update();
    const std::string good =
      file("good.xyz", "0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n1 1 0 0 0 1\n");
    reader->SetFileName(good.c_str());
    reader->Update();
    Expect(reader->GetOutput()->GetNumberOfPoints() == 4 &&
        reader->GetErrorCode() == vtkErrorCode::NoError,
      "a good file after a bad one");
  }

  return slimtest::ExitCode();
}
