// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMWriter: lossless .slim2t and .vtp round trips, .slim2 write-read giving the same
// node set, the degree sign rule, the authors' files written back, and failures that
// leave an existing file intact (invalid tree, a value beyond float32 in mid-write, a
// missing folder, a folder as destination).
#include "vtkSLIMReader.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMWriter.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "slimIOTestHelpers.h"
#include "slimTestUtilities.h"

#include <vtksys/Directory.hxx>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using slimtest::Expect;

// A tree whose values are all float32 numbers (so .slim2t holds them exactly): two roots,
// three levels, several children per node, non-trivial errors.
vtkSmartPointer<vtkPolyData> MakeTree(bool oriented)
{
  std::vector<vtkSLIMNode> nodes;
  auto add = [&nodes](vtkIdType parent, float x, float y, float z, float r, float err)
  {
    vtkSLIMNode node;
    node.Center[0] = x;
    node.Center[1] = y;
    node.Center[2] = z;
    node.Radius = r;
    for (int k = 0; k < 10; ++k)
    {
      node.Coefficients[k] =
        static_cast<float>(0.1f * (k + 1) * (x - 2 * y + 0.37f * z) - 0.05f * k);
    }
    node.Parent = parent;
    node.Error = err;
    nodes.push_back(node);
    return static_cast<vtkIdType>(nodes.size() - 1);
  };
  const vtkIdType root = add(-1, 0.125f, -0.3f, 0.7f, 4.0f, 3.5f);
  for (int i = 0; i < 3; ++i)
  {
    const vtkIdType child = add(root, 0.9f * i - 0.9f, 0.1f, 0.2f, 1.7f, 0.3f / (i + 1));
    for (int j = 0; j < 2 + i; ++j)
    {
      add(child, 0.9f * i - 0.9f + 0.2f * j, 0.1f - 0.05f * j, 0.2f, 0.4f + 0.1f * j, 0.0f);
    }
  }
  const vtkIdType second = add(-1, 10.0f, 0, 0, 1.0f, 0.01f);
  add(second, 10.25f, 0, 0, 0.5f, 0.0f);
  std::string why;
  return vtkSLIMTree::FromNodes(nodes, oriented, &why);
}

// Reads `path`; the reader's warnings (e.g. moai written as .slim2t: children whose
// spheres stick out of their parents') are collected, not printed.
vtkSmartPointer<vtkPolyData> Read(const std::string& path)
{
  vtkNew<vtkSLIMReader> reader;
  vtkNew<slimiotest::Messages> messages;
  messages->Observe(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

bool Write(vtkPolyData* tree, const std::string& path, slimiotest::Messages* messages = nullptr)
{
  vtkNew<vtkSLIMWriter> writer;
  if (messages)
  {
    messages->Observe(writer);
  }
  writer->SetInputData(tree);
  writer->SetFileName(path.c_str());
  return writer->Write() != 0;
}

// Every schema array and every point identical.
std::string Difference(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints())
  {
    return "node counts differ";
  }
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
    {
      return "centre of node " + std::to_string(i);
    }
  }
  for (const char* name :
    { "Radius", "Coefficients", "Parent", "Level", "FirstChild", "ChildCount", "Error" })
  {
    vtkDataArray* x = a->GetPointData()->GetArray(name);
    vtkDataArray* y = b->GetPointData()->GetArray(name);
    for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < x->GetNumberOfComponents(); ++c)
      {
        if (x->GetComponent(i, c) != y->GetComponent(i, c))
        {
          return std::string(name) + " of node " + std::to_string(i);
        }
      }
    }
  }
  if (vtkSLIMTree::IsOriented(a) != vtkSLIMTree::IsOriented(b))
  {
    return "oriented flag";
  }
  return std::string();
}

// The nodes as sorted (centre, a0..a9, R) tuples in float32.
std::vector<std::array<float, 14>> NodeSet(vtkPolyData* tree)
{
  std::vector<std::array<float, 14>> set;
  vtkDataArray* coeffs = tree->GetPointData()->GetArray("Coefficients");
  vtkDataArray* radius = tree->GetPointData()->GetArray("Radius");
  for (vtkIdType i = 0; i < tree->GetNumberOfPoints(); ++i)
  {
    std::array<float, 14> v;
    double p[3];
    tree->GetPoint(i, p);
    for (int k = 0; k < 3; ++k)
    {
      v[k] = static_cast<float>(p[k]);
    }
    for (int k = 0; k < 10; ++k)
    {
      v[3 + k] = static_cast<float>(coeffs->GetComponent(i, k));
    }
    v[13] = static_cast<float>(radius->GetComponent(i, 0));
    set.push_back(v);
  }
  std::sort(set.begin(), set.end());
  return set;
}

int HeaderDegree(const std::string& path)
{
  const std::string bytes = slimiotest::ReadFile(path);
  return bytes.size() >= 4
    ? static_cast<int>(static_cast<unsigned char>(bytes[0]) |
        (static_cast<unsigned char>(bytes[1]) << 8) | (static_cast<unsigned char>(bytes[2]) << 16) |
        (static_cast<unsigned char>(bytes[3]) << 24))
    : 0;
}

int CountFiles(const std::string& dir)
{
  vtksys::Directory d;
  d.Load(dir);
  return static_cast<int>(d.GetNumberOfFiles()) - 2; // . and ..
}

void TestRoundTrips(const std::string& dir)
{
  vtkSmartPointer<vtkPolyData> tree = MakeTree(true);
  Expect(vtkSLIMTree::Check(tree).empty(), "test tree is valid");

  // .slim2t: read-write-read lossless, and a second write gives the same bytes.
  Expect(Write(tree, dir + "/a.slim2t"), "write a.slim2t");
  vtkSmartPointer<vtkPolyData> a = Read(dir + "/a.slim2t");
  Expect(Difference(tree, a).empty(), ".slim2t round trip differs: " + Difference(tree, a));
  Expect(Write(a, dir + "/b.slim2t"), "write b.slim2t");
  Expect(slimiotest::ReadFile(dir + "/a.slim2t") == slimiotest::ReadFile(dir + "/b.slim2t"),
    ".slim2t write-read-write gives identical bytes");
  Expect(slimiotest::ReadFile(dir + "/a.slim2t").size() == 12 + 64 * 15,
    ".slim2t size 12 + 64 N (U = 1)");
  Expect(HeaderDegree(dir + "/a.slim2t") == 2, "oriented tree -> degree +2");

  // .vtp: everything identical, extra arrays and field data kept.
  Expect(Write(a, dir + "/a.vtp"), "write a.vtp");
  vtkSmartPointer<vtkPolyData> v = Read(dir + "/a.vtp");
  Expect(Difference(a, v).empty(), ".vtp round trip differs: " + Difference(a, v));
  vtkDataArray* degree = v->GetFieldData()->GetArray(vtkSLIMReader::FileDegreeArrayName());
  Expect(degree && degree->GetComponent(0, 0) == 2, ".vtp keeps SLIMFileDegree");
  const std::string vtpBytes = slimiotest::ReadFile(dir + "/a.vtp");
  Expect(vtpBytes.find("format=\"appended\"") != std::string::npos &&
      vtpBytes.find("encoding=\"raw\"") != std::string::npos &&
      vtpBytes.find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos,
    ".vtp is binary appended and zlib-compressed");

  // .slim2: the same node set (parents are rebuilt from the geometry).
  Expect(Write(tree, dir + "/a.slim2"), "write a.slim2");
  vtkSmartPointer<vtkPolyData> s = Read(dir + "/a.slim2");
  Expect(vtkSLIMTree::Check(s).empty(), ".slim2 read back is a valid tree");
  Expect(NodeSet(s) == NodeSet(tree), ".slim2 write-read gives the same node set");
  Expect(vtkSLIMTree::GetNumberOfRoots(s) == 2 && vtkSLIMTree::GetNumberOfLeaves(s) == 10 &&
      vtkSLIMTree::GetMaximumLevel(s) == 2,
    ".slim2: this tree's children lie in their parents, so the hierarchy comes back");
  Expect(Difference(tree, s) == "Error of node 0",
    ".slim2 keeps order and structure here and drops only the errors: " + Difference(tree, s));
  Expect(Write(s, dir + "/b.slim2") &&
      slimiotest::ReadFile(dir + "/b.slim2").size() ==
        slimiotest::ReadFile(dir + "/a.slim2").size(),
    ".slim2 written again has the same size");
  Expect(NodeSet(Read(dir + "/b.slim2")) == NodeSet(tree), ".slim2 twice: same node set");

  // Degree signs: unoriented -> -2 everywhere; oriented but from a -2 file -> -2 in .slim2t
  // and +2 in .slim2.
  vtkSmartPointer<vtkPolyData> u = MakeTree(false);
  Expect(Write(u, dir + "/u.slim2t") && HeaderDegree(dir + "/u.slim2t") == -2,
    "unoriented -> .slim2t degree -2");
  Expect(Write(u, dir + "/u.slim2") && HeaderDegree(dir + "/u.slim2") == -2,
    "unoriented -> .slim2 degree -2");
  vtkNew<vtkIntArray> fileDegree;
  fileDegree->SetName(vtkSLIMReader::FileDegreeArrayName());
  fileDegree->InsertNextValue(-2);
  tree->GetFieldData()->AddArray(fileDegree);
  Expect(Write(tree, dir + "/n.slim2t") && HeaderDegree(dir + "/n.slim2t") == -2,
    "oriented tree from a -2 file -> .slim2t degree -2");
  Expect(Write(tree, dir + "/n.slim2") && HeaderDegree(dir + "/n.slim2") == 2,
    "oriented tree -> .slim2 degree +2");
  Expect(vtkSLIMTree::IsOriented(Read(dir + "/n.slim2t")), "-2 .slim2t read as oriented");
}

void TestAuthorsFiles(const std::string& dir)
{
  const std::string pai = slimtest::SharedFile("data/slim/pai.slim2t");
  const std::string moai = slimtest::SharedFile("data/slim/moai_0.02.slim2");
  if (pai.empty() || moai.empty())
  {
    return;
  }
  // pai: the reader's breadth-first order is mesh2slim's, and the -2 is kept, so the
  // file is written back byte for byte.
  vtkSmartPointer<vtkPolyData> tree = Read(pai);
  Expect(Write(tree, dir + "/pai.slim2t"), "write pai.slim2t");
  Expect(slimiotest::ReadFile(dir + "/pai.slim2t") == slimiotest::ReadFile(pai),
    "pai.slim2t read and written back is byte-identical");
  vtkSmartPointer<vtkPolyData> again = Read(dir + "/pai.slim2t");
  Expect(Difference(tree, again).empty(), "pai read-write-read: " + Difference(tree, again));

  // moai: .slim2 -> .slim2 keeps the blocks, the node set and the tree counts.
  vtkSmartPointer<vtkPolyData> m = Read(moai);
  Expect(Write(m, dir + "/moai.slim2"), "write moai.slim2");
  Expect(slimiotest::ReadFile(dir + "/moai.slim2").size() == 389136, "moai.slim2: 389,136 bytes");
  vtkSmartPointer<vtkPolyData> m2 = Read(dir + "/moai.slim2");
  Expect(NodeSet(m2) == NodeSet(m), "moai .slim2 write-read: same node set");
  Expect(vtkSLIMTree::GetNumberOfNodes(m2) == 6948 && vtkSLIMTree::GetNumberOfLeaves(m2) == 5421,
    "moai .slim2 write-read: 6,948 nodes, 5,421 leaves");
  // moai -> .slim2t -> read: the tree itself is kept.
  Expect(Write(m, dir + "/moai.slim2t"), "write moai.slim2t");
  vtkSmartPointer<vtkPolyData> m3 = Read(dir + "/moai.slim2t");
  Expect(Difference(m, m3).empty(), "moai via .slim2t: " + Difference(m, m3));
}

void TestFailures(const std::string& dir)
{
  const std::string target = dir + "/keep.slim2t";
  vtkSmartPointer<vtkPolyData> tree = MakeTree(true);
  Expect(Write(tree, target), "write keep.slim2t");
  const std::string before = slimiotest::ReadFile(target);
  vtksys::SystemTools::MakeDirectory(dir + "/sub.vtp");
  const int files = CountFiles(dir);
  vtkNew<slimiotest::Messages> messages;

  auto expectFailure = [&](vtkPolyData* input, const std::string& path, const std::string& fragment)
  {
    messages->Clear();
    vtkNew<vtkSLIMWriter> writer;
    messages->Observe(writer);
    writer->SetInputData(input);
    writer->SetFileName(path.c_str());
    const bool ok = writer->Write() != 0;
    Expect(!ok, path + ": Write() fails (" + fragment + ")");
    Expect(messages->Errors.size() == 1 &&
        slimiotest::Messages::AnyContains(messages->Errors, fragment) &&
        slimiotest::Messages::AnyContains(messages->Errors, path),
      path + ": one error naming the file and '" + fragment + "': " + messages->All());
    Expect(writer->GetErrorMessage().find(fragment) != std::string::npos,
      path + ": GetErrorMessage(): " + writer->GetErrorMessage());
    Expect(slimiotest::ReadFile(target) == before, path + ": the existing file is intact");
    Expect(CountFiles(dir) == files, path + ": no temporary file left behind");
  };

  // An invalid tree is refused before anything is written.
  vtkNew<vtkPolyData> invalid;
  invalid->DeepCopy(tree);
  vtkDoubleArray::SafeDownCast(invalid->GetPointData()->GetArray("Radius"))->SetValue(3, 0.0);
  expectFailure(invalid, target, "not a valid SLIM tree (node 3: radius 0");
  vtkNew<vtkPolyData> empty;
  expectFailure(empty, target, "the tree has no nodes");
  // A value beyond float32 fails in mid-write, after the temporary file was started.
  vtkNew<vtkPolyData> huge;
  huge->DeepCopy(tree);
  vtkDoubleArray::SafeDownCast(huge->GetPointData()->GetArray("Coefficients"))
    ->SetComponent(12, 4, 1e300);
  expectFailure(huge, target, "node 12: coefficient a4 is outside the float32 range");
  expectFailure(huge, dir + "/keep.slim2", "node 12: coefficient a4 is outside the float32 range");
  huge->GetPointData()->GetArray("Error")->SetComponent(13, 0, -1e39);
  vtkDoubleArray::SafeDownCast(huge->GetPointData()->GetArray("Coefficients"))
    ->SetComponent(12, 4, 1.0);
  expectFailure(huge, target, "node 13: error is outside the float32 range");
  // No folder, a folder as destination, an unknown extension, no file name.
  expectFailure(tree, dir + "/no/such/folder/x.slim2t", "does not exist");
  expectFailure(tree, dir + "/sub.vtp", "is a directory");
  expectFailure(tree, dir + "/x.obj", "unknown extension '.obj'");
  expectFailure(tree, "", "no file name given");

  vtkNew<vtkSLIMWriter> writer;
  writer->SetFileName("x.slim2");
  writer->SetFormatToVTP();
  std::ostringstream printed;
  writer->Print(printed);
  Expect(printed.str().find("FileName: x.slim2") != std::string::npos &&
      printed.str().find("Format: vtp") != std::string::npos,
    "PrintSelf lists the settings");
}
} // namespace

int TestSLIMWriter(int argc, char* argv[])
{
  const std::string dir = slimiotest::TempDir(argc, argv, "TestSLIMWriter");
  TestRoundTrips(dir);
  TestAuthorsFiles(dir);
  TestFailures(dir);
  return slimtest::ExitCode();
}
