// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMReader on generated files: one case per kind of bad input (each must give one
// error naming the file and the problem, and an empty output), the warnings of sec. 2.3
// of the formats note, linear .slim2, a forced format, and reuse after a failure.
#include "vtkSLIMReader.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMWriter.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "slimIOTestHelpers.h"
#include "slimTestUtilities.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using slimiotest::F32s;
using slimiotest::I32;
using slimtest::Expect;

using Record = std::vector<float>;

// A valid 3-node .slim2t tree: a unit-sphere root of radius 2 and two plane leaves.
std::vector<Record> GoodRecords()
{
  return {
    { 0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, -1, 2.0f, -1, 1.0f },
    { 0.5f, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0.5f, 1, 0 },
    { -0.5f, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0.5f, 1, 0 },
  };
}

std::string Slim2t(int degree, int n, int u, const std::vector<Record>& records)
{
  std::string s = I32(degree) + I32(n) + I32(u);
  for (const Record& r : records)
  {
    s += F32s(r);
  }
  return s;
}

std::string Slim2t(const std::vector<Record>& records)
{
  return Slim2t(-2, static_cast<int>(records.size()), 1, records);
}

// A ball record of .slim2 (centre, a0..a9, R).
Record Ball(float x, float r)
{
  return { x, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, r };
}

// A valid .slim2 with 2 levels: level 0 one leaf and one internal ball; level 1 two
// leaves inside the internal ball.
std::string Slim2(int degree, const std::vector<std::vector<Record>>& blocks)
{
  std::string s = I32(degree) + I32(static_cast<int>(blocks.size() / 2));
  for (const auto& block : blocks)
  {
    s += I32(static_cast<int>(block.size()));
    for (const Record& r : block)
    {
      s += F32s(r);
    }
  }
  return s;
}

std::vector<std::vector<Record>> GoodBlocks()
{
  return { { Ball(5, 1) }, { Ball(0, 2) }, { Ball(0.5f, 0.5f), Ball(-0.5f, 0.5f) }, {} };
}

struct Fixture
{
  std::string Dir;
  vtkNew<vtkSLIMReader> Reader;
  vtkNew<slimiotest::Messages> Messages;

  Fixture() { this->Messages->Observe(this->Reader); }

  // Reads `path`; returns the output.
  vtkPolyData* Read(const std::string& path, int format = vtkSLIMReader::FORMAT_AUTO)
  {
    this->Messages->Clear();
    this->Reader->SetFileName(path.c_str());
    this->Reader->SetFormat(format);
    this->Reader->Update();
    return this->Reader->GetOutput();
  }

  // `bytes` written to `name` must be refused with an error containing `fragment`.
  void ExpectBad(const std::string& name,
    const std::string& bytes,
    const std::string& fragment,
    int format = vtkSLIMReader::FORMAT_AUTO)
  {
    const std::string path = this->Dir + "/" + name;
    slimiotest::WriteFile(path, bytes);
    this->ExpectBadPath(path, fragment, format);
  }

  void ExpectBadPath(const std::string& path,
    const std::string& fragment,
    int format = vtkSLIMReader::FORMAT_AUTO)
  {
    vtkPolyData* out = this->Read(path, format);
    const std::string what = path + " (" + fragment + ")";
    Expect(this->Messages->Errors.size() == 1,
      what + ": exactly one error, got " + std::to_string(this->Messages->Errors.size()) + ": " +
        this->Messages->All());
    Expect(slimiotest::Messages::AnyContains(this->Messages->Errors, fragment),
      what + ": the error names the problem: " + this->Messages->All());
    Expect(slimiotest::Messages::AnyContains(this->Messages->Errors, path),
      what + ": the error names the file");
    const std::string message = this->Reader->GetErrorMessage();
    Expect(
      message.find(fragment) != std::string::npos && message.compare(0, path.size(), path) == 0,
      what + ": GetErrorMessage() is 'file: problem', got '" + message + "'");
    Expect(out->GetNumberOfPoints() == 0 && out->GetPointData()->GetNumberOfArrays() == 0,
      what + ": empty output");
    Expect(this->Reader->GetErrorCode() != vtkErrorCode::NoError, what + ": error code");
    Expect(this->Reader->GetNumberOfNodes() == 0, what + ": no nodes reported");
  }

  // `bytes` must be read into a valid tree of `nodes` nodes; warnings must contain each
  // of `warnings` (and there must be no other).
  vtkPolyData* ExpectGood(const std::string& name,
    const std::string& bytes,
    vtkIdType nodes,
    const std::vector<std::string>& warnings = {},
    int format = vtkSLIMReader::FORMAT_AUTO)
  {
    const std::string path = this->Dir + "/" + name;
    slimiotest::WriteFile(path, bytes);
    vtkPolyData* out = this->Read(path, format);
    Expect(this->Messages->Errors.empty(), name + ": no error: " + this->Messages->All());
    Expect(this->Reader->GetErrorMessage().empty(), name + ": empty GetErrorMessage()");
    Expect(vtkSLIMTree::Check(out).empty(), name + ": valid tree: " + vtkSLIMTree::Check(out));
    Expect(out->GetNumberOfPoints() == nodes,
      name + ": " + std::to_string(nodes) + " nodes, got " +
        std::to_string(out->GetNumberOfPoints()));
    Expect(this->Messages->Warnings.size() == warnings.size(),
      name + ": " + std::to_string(warnings.size()) + " warning(s): " + this->Messages->All());
    for (const std::string& w : warnings)
    {
      Expect(slimiotest::Messages::AnyContains(this->Messages->Warnings, w),
        name + ": a warning mentions '" + w + "': " + this->Messages->All());
    }
    return out;
  }
};

void TestSlim2t(Fixture& f)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::string good = Slim2t(GoodRecords());

  f.ExpectBad("short.slim2t", std::string("\x02\x00\x00", 3), "fewer than the 12-byte");
  f.ExpectBad("empty.slim2t", std::string(), "fewer than the 12-byte");
  f.ExpectBad("text.slim2t", "This is a text file, not a SLIM tree at all.\n", "not a .slim2t");
  f.ExpectBad("cubic.slim2t", Slim2t(3, 3, 1, GoodRecords()), "only quadratic");
  f.ExpectBad("linear.slim2t", Slim2t(-1, 3, 1, GoodRecords()), "only quadratic");
  f.ExpectBad("zero.slim2t", Slim2t(2, 0, 1, {}), "at least 1");
  f.ExpectBad("negativeN.slim2t", Slim2t(2, -5, 1, GoodRecords()), "at least 1");
  f.ExpectBad("negativeU.slim2t", Slim2t(2, 3, -1, GoodRecords()), "U must be >= 0");
  f.ExpectBad("truncated.slim2t", good.substr(0, good.size() - 10), "truncated");
  f.ExpectBad("extra.slim2t", good + "xx", "needs 12 + 4*N*(15+U)");
  f.ExpectBad("countTooLarge.slim2t", Slim2t(-2, 4, 1, GoodRecords()), "needs 12 + 4*N*(15+U)");
  f.ExpectBad("countTooSmall.slim2t", Slim2t(-2, 2, 1, GoodRecords()), "needs 12 + 4*N*(15+U)");
  f.ExpectBad("wrongU.slim2t", Slim2t(-2, 3, 2, GoodRecords()), "needs 12 + 4*N*(15+U)");
  {
    // Absurd counts in a 100-byte file: refused from the size, quickly, with no allocation.
    std::string absurd = I32(2) + I32(std::numeric_limits<int32_t>::max()) + I32(1);
    absurd.resize(100, '\0');
    const auto start = std::chrono::steady_clock::now();
    f.ExpectBad("absurdN.slim2t", absurd, "needs 12 + 4*N*(15+U)");
    std::string absurdU = I32(2) + I32(1) + I32(std::numeric_limits<int32_t>::max());
    absurdU.resize(100, '\0');
    f.ExpectBad("absurdU.slim2t", absurdU, "needs 12 + 4*N*(15+U)");
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Expect(seconds < 0.5, "absurd counts are refused at once (" + std::to_string(seconds) + " s)");
  }
  auto with = [](size_t record, size_t field, float value)
  {
    std::vector<Record> r = GoodRecords();
    r[record][field] = value;
    return Slim2t(r);
  };
  f.ExpectBad("nan.slim2t", with(1, 5, nan), "value 5 (a2) is not finite");
  f.ExpectBad("inf.slim2t", with(0, 0, inf), "value 0 (cx) is not finite");
  f.ExpectBad("infError.slim2t", with(2, 15, -inf), "user[0]) is not finite");
  f.ExpectBad("zeroRadius.slim2t", with(2, 13, 0.0f), "radius R = 0 is not positive");
  f.ExpectBad("negativeRadius.slim2t", with(1, 13, -1.0f), "is not positive");
  f.ExpectBad("forwardParent.slim2t", with(1, 14, 3.0f), "parents must come before");
  f.ExpectBad("selfParent.slim2t", with(1, 14, 2.0f), "parents must come before");
  {
    // A cycle 0 -> 1 -> 0 needs a forward reference, which the range rule refuses.
    std::vector<Record> r = GoodRecords();
    r[0][14] = 2.0f;
    r[1][14] = 1.0f;
    f.ExpectBad("cycle.slim2t", Slim2t(r), "record 0 (0-based): parent field 2");
  }
  f.ExpectBad("zeroParent.slim2t", with(1, 14, 0.0f), "is neither -1 (root) nor");
  f.ExpectBad("fractionalParent.slim2t", with(2, 14, 1.5f), "parent field 1.5");
  f.ExpectBad("negativeParent.slim2t", with(2, 14, -2.0f), "parent field -2");

  // Valid files with warnings (sec. 2.3).
  {
    std::vector<Record> r = GoodRecords();
    for (Record& rec : r)
    {
      rec.pop_back();
    }
    vtkPolyData* out = f.ExpectGood("noUser.slim2t", Slim2t(2, 3, 0, r), 3, { "U = 0" });
    Expect(out->GetPointData()->GetArray("Error")->GetRange()[1] == 0.0, "U = 0: errors 0");
  }
  {
    std::vector<Record> r = GoodRecords();
    for (Record& rec : r)
    {
      rec.push_back(7.0f);
    }
    f.ExpectGood("twoUser.slim2t", Slim2t(2, 3, 2, r), 3, { "only user[0]" });
  }
  // Nesting is not required (docs/data-model.md): counted, no warning.
  f.ExpectGood("outside.slim2t", with(1, 0, 1.8f), 3);
  Expect(f.Reader->GetNumberOfNodesOutsideParent() == 1 &&
      f.Reader->GetNumberOfNodesWithLargerErrorThanParent() == 0,
    "outside.slim2t: one node outside its parent, counted");
  f.ExpectGood("inverted.slim2t", with(2, 15, 5.0f), 3);
  Expect(f.Reader->GetNumberOfNodesWithLargerErrorThanParent() == 1 &&
      f.Reader->GetNumberOfNodesOutsideParent() == 0,
    "inverted.slim2t: one node with a larger error than its parent, counted");
  {
    // Several roots, each record with parent -1 is one; U = 1 errors kept.
    std::vector<Record> r = GoodRecords();
    r.push_back({ 9, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0.5f, -1, 0.25f });
    vtkPolyData* out = f.ExpectGood("twoRoots.slim2t", Slim2t(r), 4);
    Expect(vtkSLIMTree::GetNumberOfRoots(out) == 2, "two roots");
    Expect(out->GetPointData()->GetArray("Error")->GetComponent(1, 0) == 0.25,
      "second root (id 1) keeps its error");
  }
  // A forced format reads any name; good after bad clears the error.
  f.ExpectGood("tree.bin", good, 3, {}, vtkSLIMReader::FORMAT_SLIM2T);
  Expect(f.Reader->GetErrorCode() == vtkErrorCode::NoError, "error code cleared");
}

void TestSlim2(Fixture& f)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::string good = Slim2(2, GoodBlocks());

  f.ExpectBad("short.slim2", I32(2), "fewer than the 8-byte");
  f.ExpectBad("text.slim2", "This is a text file, not a SLIM file.\n", "not a .slim2 file");
  f.ExpectBad(
    "cubic.slim2", Slim2(3, GoodBlocks()), "cubic .slim2 files (degree 3) are not supported");
  f.ExpectBad("zeroLevels.slim2", I32(2) + I32(0), "at least 1 is needed");
  {
    std::string absurd = I32(2) + I32(std::numeric_limits<int32_t>::max());
    absurd.resize(100, '\0');
    f.ExpectBad("absurdL.slim2", absurd, "block counts alone need");
  }
  {
    std::string absurd = I32(2) + I32(1) + I32(std::numeric_limits<int32_t>::max()) + I32(0);
    absurd.resize(100, '\0');
    f.ExpectBad("absurdM.slim2", absurd, "block 0 (level 0, leaf balls): 2147483647 balls need");
  }
  f.ExpectBad("negativeCount.slim2", I32(2) + I32(1) + I32(-3) + I32(0), "negative count -3");
  f.ExpectBad(
    "truncated.slim2", good.substr(0, good.size() - 30), "truncated file or wrong counts");
  f.ExpectBad("trailing.slim2", good + I32(0), "bytes follow the last block");
  f.ExpectBad("noBalls.slim2", Slim2(2, { {}, {}, {}, {} }), "the file has no balls");
  {
    auto blocks = GoodBlocks();
    blocks[2][1][7] = nan;
    f.ExpectBad("nan.slim2", Slim2(2, blocks), "block 2 (level 1, leaf balls): record 1: value 7");
  }
  {
    auto blocks = GoodBlocks();
    blocks[1][0][13] = -2.0f;
    f.ExpectBad("negativeRadius.slim2", Slim2(2, blocks), "not positive");
  }

  // Good files: hierarchy, orientation, unparented and childless balls, linear degree.
  {
    vtkPolyData* out = f.ExpectGood("good.slim2", good, 4);
    Expect(vtkSLIMTree::GetNumberOfRoots(out) == 2 && vtkSLIMTree::GetNumberOfLeaves(out) == 3,
      "good.slim2: 2 roots, 3 leaves");
    Expect(vtkSLIMTree::IsOriented(out), "good.slim2: degree +2 is oriented");
  }
  {
    vtkPolyData* out = f.ExpectGood("unoriented.slim2", Slim2(-2, GoodBlocks()), 4);
    Expect(!vtkSLIMTree::IsOriented(out), "degree -2 .slim2 is unoriented");
    f.Reader->SetOrientationToOriented();
    f.Reader->Update();
    Expect(vtkSLIMTree::IsOriented(f.Reader->GetOutput()), "orientation override");
    f.Reader->SetOrientationToDefault();
  }
  {
    auto blocks = GoodBlocks();
    blocks[2].push_back(Ball(30, 0.5f)); // outside every internal ball
    blocks[1].push_back(Ball(-20, 2));   // contains nothing
    f.ExpectGood("orphans.slim2", Slim2(2, blocks), 6, { "they are roots", "childless nodes" });
    Expect(f.Reader->GetNumberOfUnparentedNodes() == 1, "1 unparented ball");
    Expect(f.Reader->GetNumberOfChildlessInternalNodes() == 1, "1 childless internal ball");
    Expect(f.Reader->GetNumberOfRoots() == 4, "3 level-0 balls + 1 unparented root");
  }
  {
    // Linear: centre, x y z 1, R -> a6..a9.
    std::string s =
      I32(1) + I32(1) + I32(1) + F32s({ 1, 2, 3, 0.6f, 0.8f, 0, -0.5f, 0.75f }) + I32(0);
    vtkPolyData* out = f.ExpectGood("linear.slim2", s, 1);
    vtkDataArray* c = out->GetPointData()->GetArray("Coefficients");
    double a[10];
    c->GetTuple(0, a);
    Expect(a[0] == 0 && a[5] == 0 && a[6] == 0.6f && a[7] == 0.8f && a[8] == 0 && a[9] == -0.5 &&
        out->GetPointData()->GetArray("Radius")->GetComponent(0, 0) == 0.75,
      "linear .slim2 coefficients go to a6..a9");
  }
}

void TestOther(Fixture& f, int argc, char* argv[])
{
  (void)argc;
  (void)argv;
  f.ExpectBadPath(f.Dir + "/missing.slim2t", "no such file");
  f.ExpectBadPath(f.Dir, "unknown extension");
  const std::string folder = f.Dir + "/folder.slim2t";
  vtksys::SystemTools::MakeDirectory(folder);
  f.ExpectBadPath(folder, "is a directory");
  f.ExpectBad("tree.txt", Slim2t(GoodRecords()), "unknown extension '.txt'");
  f.ExpectBadPath("", "no file name given");

  // .vtp: not XML, XML that is not a SLIM tree, and a truncated file.
  f.ExpectBad("text.vtp", "not xml at all\n", "not a VTK XML PolyData");
  // A hand-written ASCII PolyData with one point and no SLIM arrays.
  f.ExpectBad("point.vtp",
    "<?xml version=\"1.0\"?>\n"
    "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    "  <PolyData>\n"
    "    <Piece NumberOfPoints=\"1\" NumberOfVerts=\"0\" NumberOfLines=\"0\"\n"
    "           NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
    "      <Points>\n"
    "        <DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 "
    "0</DataArray>\n"
    "      </Points>\n"
    "    </Piece>\n"
    "  </PolyData>\n"
    "</VTKFile>\n",
    "not a valid SLIM tree: missing point-data array 'Radius'");
  // A valid tree as .vtp (written by vtkSLIMWriter), read back, then truncated.
  const std::string good = f.Dir + "/good.slim2t";
  slimiotest::WriteFile(good, Slim2t(GoodRecords()));
  f.Read(good);
  vtkNew<vtkSLIMWriter> writer;
  writer->SetInputData(f.Reader->GetOutput());
  writer->SetFileName((f.Dir + "/tree.vtp").c_str());
  Expect(writer->Write() == 1, "write tree.vtp");
  {
    vtkPolyData* out = f.ExpectGood("tree2.vtp", slimiotest::ReadFile(f.Dir + "/tree.vtp"), 3);
    Expect(vtkSLIMTree::IsOriented(out), ".vtp keeps SLIMOriented");
  }
  const std::string vtp = slimiotest::ReadFile(f.Dir + "/tree.vtp");
  f.ExpectBad("truncated.vtp", vtp.substr(0, vtp.size() / 2), "cannot be read as VTK XML PolyData");
  // NumberOfComponents="-1" makes VTK 9.1's XML reader throw std::length_error (and leak):
  // refused before it reads, an error of this reader, not an abort.
  std::string negative = vtp;
  const std::string radius = "Name=\"Radius\"";
  const size_t at = negative.find(radius);
  Expect(at != std::string::npos, "tree.vtp has a Radius array header");
  if (at != std::string::npos)
  {
    negative.insert(at + radius.size(), " NumberOfComponents=\"-1\"");
    f.ExpectBad(
      "negativeComponents.vtp", negative, "NumberOfComponents=\"-1\" is not a positive integer");
    std::string why;
    Expect(!vtkSLIMReader::ReadXMLPolyData((f.Dir + "/negativeComponents.vtp").c_str(), why) &&
        why.find("cannot be read as VTK XML PolyData") == 0,
      "ReadXMLPolyData refuses negativeComponents.vtp: " + why);
  }
  std::string why;
  Expect(vtkSLIMReader::ReadXMLPolyData((f.Dir + "/tree.vtp").c_str(), why) && why.empty(),
    "ReadXMLPolyData reads tree.vtp: " + why);
}
} // namespace

int TestSLIMReaderBadInput(int argc, char* argv[])
{
  Fixture f;
  f.Dir = slimiotest::TempDir(argc, argv, "TestSLIMReaderBadInput");
  TestSlim2t(f);
  TestSlim2(f);
  TestOther(f, argc, argv);
  std::ostringstream printed;
  f.Reader->Print(printed);
  Expect(printed.str().find("NumberOfChildlessInternalNodes") != std::string::npos &&
      printed.str().find("Orientation: Default") != std::string::npos,
    "PrintSelf lists the settings and results");
  return slimtest::ExitCode();
}
