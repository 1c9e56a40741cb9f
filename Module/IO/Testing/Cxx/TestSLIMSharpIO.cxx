// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Sharp nodes (SharpKind, SharpCoefficients) through the files: a .vtp round trip keeps
// them exactly (a fitted sharp tree evaluates identically); a file of the older dense
// layout (a SharpCoefficients row per node) is read into the compact one; .slim2t and
// .slim2, which hold one polynomial per ball, refuse them with a message and write nothing;
// a tree with a bad kind code or damaged compact rows is invalid, with one line, and is
// neither written nor read.
#include "vtkSLIMFitter.h"
#include "vtkSLIMImplicitFunction.h"
#include "vtkSLIMReader.h"
#include "vtkSLIMSharpFunction.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMWriter.h"

#include "slimCubeCloud.h"
#include "slimIOTestHelpers.h"
#include "slimTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataWriter.h"

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace
{
using slimtest::Expect;

vtkSmartPointer<vtkPolyData> SharpTree()
{
  std::vector<vtkSLIMNode> nodes(3);
  for (int i = 0; i < 3; ++i)
  {
    nodes[i].Center[0] = 0.1 * i;
    nodes[i].Radius = 1.0 / (i + 1);
    nodes[i].Parent = i == 0 ? -1 : 0;
    nodes[i].Coefficients[6] = 1.0;
    nodes[i].Coefficients[9] = -0.3 + 0.01 * i;
  }
  nodes[1].Kind = vtkSLIMSharp::MakeKind(2, true, false);
  nodes[1].Extra[7] = 1.0;
  nodes[1].Extra[9] = 1.0 / 3.0;
  nodes[2].Kind = vtkSLIMSharp::MakeKind(3, false, true);
  for (int c = 0; c < 20; ++c)
  {
    nodes[2].Extra[c] = 0.125 * c - 1.0 / 7.0;
  }
  return vtkSLIMTree::FromNodes(nodes, true);
}

bool Exists(const std::string& path)
{
  std::ifstream f(path);
  return f.good();
}

vtkSmartPointer<vtkPolyData> Read(const std::string& path, std::string* error = nullptr)
{
  vtkNew<vtkSLIMReader> reader;
  vtkNew<slimiotest::Messages> messages;
  messages->Observe(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  if (error)
  {
    *error = reader->GetErrorMessage();
  }
  auto tree = vtkSmartPointer<vtkPolyData>::New();
  tree->ShallowCopy(reader->GetOutput());
  return tree;
}

// Written as is, whatever its arrays (vtkSLIMWriter refuses invalid trees).
void WriteRaw(vtkPolyData* tree, const std::string& path)
{
  vtkNew<vtkXMLPolyDataWriter> xml;
  xml->SetInputData(tree);
  xml->SetFileName(path.c_str());
  Expect(xml->Write() == 1, "raw write of " + path);
}

// The tree's SLIMSchemaVersion field set to `version`.
void SetSchemaVersion(vtkPolyData* tree, double version)
{
  vtkNew<vtkDoubleArray> value;
  value->SetName(vtkSLIMTree::SchemaVersionArrayName());
  value->InsertNextValue(version);
  tree->GetFieldData()->AddArray(value); // replaces the array of the same name
}

// The tree's SLIMSchemaVersion, -1 when absent.
double SchemaVersion(vtkPolyData* tree)
{
  vtkDataArray* value = tree->GetFieldData()->GetArray(vtkSLIMTree::SchemaVersionArrayName());
  return value && value->GetNumberOfTuples() == 1 ? value->GetComponent(0, 0) : -1.0;
}

// The older dense layout of `tree`: SharpCoefficients as a point-data row per node.
vtkSmartPointer<vtkPolyData> Dense(vtkPolyData* tree)
{
  auto dense = vtkSmartPointer<vtkPolyData>::New();
  dense->DeepCopy(tree);
  const std::vector<vtkSLIMNode> nodes = vtkSLIMTree::ToNodes(tree);
  vtkNew<vtkDoubleArray> rows;
  rows->SetName(vtkSLIMTree::SharpCoefficientsArrayName());
  rows->SetNumberOfComponents(20);
  for (const vtkSLIMNode& node : nodes)
  {
    rows->InsertNextTypedTuple(node.Extra);
  }
  dense->GetFieldData()->RemoveArray(vtkSLIMTree::SharpCoefficientsArrayName());
  dense->GetPointData()->AddArray(rows);
  SetSchemaVersion(dense, 1); // as the builds of the dense layout wrote it
  return dense;
}

// A SharpCoefficients array one component short: `tuples` rows of 19 zeros.
vtkSmartPointer<vtkDoubleArray> Narrow(vtkIdType tuples)
{
  auto narrow = vtkSmartPointer<vtkDoubleArray>::New();
  narrow->SetName(vtkSLIMTree::SharpCoefficientsArrayName());
  narrow->SetNumberOfComponents(19);
  narrow->SetNumberOfTuples(tuples);
  narrow->Fill(0.0);
  return narrow;
}

// Points near every leaf (inside and outside, on both sides of creases) where the
// evaluations of two trees differ.
int Mismatches(vtkPolyData* a, vtkPolyData* b)
{
  vtkNew<vtkSLIMImplicitFunction> fa, fb;
  fa->SetTree(a);
  fb->SetTree(b);
  vtkNew<vtkIdList> leaves;
  vtkSLIMTree::GetLeaves(a, leaves);
  vtkDataArray* radius = a->GetPointData()->GetArray(vtkSLIMTree::RadiusArrayName());
  int differ = 0;
  for (vtkIdType k = 0; k < leaves->GetNumberOfIds(); ++k)
  {
    const vtkIdType i = leaves->GetId(k);
    const double r = radius->GetComponent(i, 0);
    for (int d = 0; d < 6; ++d)
    {
      double x[3];
      a->GetPoint(i, x);
      x[d / 2] += (d % 2 ? 0.4 : -0.4) * r;
      differ += fa->EvaluateFunction(x) != fb->EvaluateFunction(x);
    }
  }
  return differ;
}

bool SameNodes(vtkPolyData* ta, vtkPolyData* tb)
{
  const auto a = vtkSLIMTree::ToNodes(ta);
  const auto b = vtkSLIMTree::ToNodes(tb);
  bool same = a.size() == b.size();
  for (size_t i = 0; same && i < a.size(); ++i)
  {
    same = a[i].Kind == b[i].Kind;
    for (int c = 0; same && c < 20; ++c)
    {
      same = a[i].Extra[c] == b[i].Extra[c];
    }
    for (int c = 0; same && c < 10; ++c)
    {
      same = a[i].Coefficients[c] == b[i].Coefficients[c];
    }
  }
  return same;
}

bool OneLine(const std::string& message, const std::string& part)
{
  return message.find(part) != std::string::npos && message.find('\n') == std::string::npos;
}

// A fitted sharp tree (a cube): compact in memory and in the .vtp, read back identical;
// its dense form read as the compact one; damaged compact rows refused with one line.
void CheckFittedLayouts(const std::string& dir)
{
  vtkNew<vtkSLIMFitter> fitter;
  fitter->SetInputData(slimtest::CubeCloud(24));
  fitter->SetComputeBlendedError(false);
  fitter->Update();
  vtkPolyData* tree = fitter->GetOutput();
  const vtkIdType n = tree->GetNumberOfPoints();
  const vtkIdType sharp = vtkSLIMTree::GetNumberOfSharpNodes(tree);
  std::cout << "fitted cube: " << n << " nodes, " << sharp << " sharp\n";
  if (!Expect(sharp > 0 && sharp < n && vtkSLIMTree::IsValid(tree),
        "the fitted cube has sharp and smooth nodes: " + vtkSLIMTree::Check(tree)))
  {
    return;
  }
  vtkDataArray* rows = vtkSLIMTree::GetSharpCoefficients(tree);
  Expect(rows && rows->GetNumberOfTuples() == sharp && rows->GetNumberOfComponents() == 20 &&
      !tree->GetPointData()->GetArray(vtkSLIMTree::SharpCoefficientsArrayName()),
    "compact in memory: one field-data row per sharp node, no point-data rows");
  const std::vector<vtkIdType> index = vtkSLIMTree::GetSharpRows(tree);
  vtkIdType next = 0;
  bool ordered = static_cast<vtkIdType>(index.size()) == n;
  for (vtkIdType i = 0; ordered && i < n; ++i)
  {
    const bool isSharp =
      tree->GetPointData()->GetArray(vtkSLIMTree::SharpKindArrayName())->GetComponent(i, 0) != 0;
    ordered = index[i] == (isSharp ? next++ : -1);
  }
  Expect(ordered && next == sharp, "GetSharpRows: the k-th sharp node owns row k, -1 elsewhere");

  const std::string compact = dir + "/cube.vtp";
  vtkNew<vtkSLIMWriter> writer;
  writer->SetInputData(tree);
  writer->SetFileName(compact.c_str());
  Expect(writer->Write() == 1, "write the fitted cube");
  auto back = Read(compact);
  Expect(vtkSLIMTree::IsValid(back) && vtkSLIMTree::GetNumberOfSharpNodes(back) == sharp &&
      SameNodes(tree, back),
    "compact .vtp round trip: the same nodes, kinds and rows");
  const int roundTrip = Mismatches(tree, back);
  Expect(roundTrip == 0, "compact .vtp round trip: identical evaluation");

  // The older dense layout: refused in memory with one line, read from a file as compact.
  auto dense = Dense(tree);
  Expect(OneLine(vtkSLIMTree::Check(dense), "dense per-node layout"),
    "dense layout in memory: Check names it: " + vtkSLIMTree::Check(dense));
  const std::string old = dir + "/cube-dense.vtp";
  WriteRaw(dense, old);
  auto converted = Read(old);
  Expect(vtkSLIMTree::IsValid(converted) && SameNodes(tree, converted) &&
      !converted->GetPointData()->GetArray(vtkSLIMTree::SharpCoefficientsArrayName()),
    "dense .vtp read as compact: " + vtkSLIMTree::Check(converted));
  Expect(Mismatches(tree, converted) == 0, "dense .vtp: identical evaluation");
  Expect(SchemaVersion(converted) == vtkSLIMTree::GetSchemaVersion(),
    "dense .vtp (version 1) read as the current version: " +
      std::to_string(SchemaVersion(converted)));
  Expect(SchemaVersion(tree) == vtkSLIMTree::GetSchemaVersion(), "fitted tree: current version");
  std::ifstream a(compact, std::ios::binary | std::ios::ate),
    b(old, std::ios::binary | std::ios::ate);
  std::cout << "cube .vtp bytes: compact " << a.tellg() << ", dense " << b.tellg() << "\n";
  // A dense array of the wrong width cannot be converted: the reader says so.
  auto narrowDense = Dense(tree);
  narrowDense->GetPointData()->AddArray(Narrow(n)); // replaces the array of the same name
  WriteRaw(narrowDense, dir + "/cube-dense-narrow.vtp");
  std::string error;
  auto refused = Read(dir + "/cube-dense-narrow.vtp", &error);
  Expect(refused->GetNumberOfPoints() == 0 && OneLine(error, "components, expected 20"),
    "dense rows of the wrong width refused on reading: " + error);

  // A newer schema (or no version number) is refused in memory and on reading, before a dense
  // layout is converted: a newer SLIM-VTK may store the arrays differently.
  const int newer = vtkSLIMTree::GetSchemaVersion() + 1;
  struct BadVersion
  {
    vtkSmartPointer<vtkPolyData> Tree;
    double Version;
    const char* Expect;
  };
  for (const BadVersion& bad : { BadVersion{ tree, double(newer), "newer than this build" },
         BadVersion{ dense, double(newer), "newer than this build" },
         BadVersion{ tree, 0.0, "not a version number" },
         BadVersion{ tree, 1.5, "not a version number" } })
  {
    auto marked = vtkSmartPointer<vtkPolyData>::New();
    marked->DeepCopy(bad.Tree);
    SetSchemaVersion(marked, bad.Version);
    const std::string what = "schema version " + std::to_string(bad.Version);
    Expect(OneLine(vtkSLIMTree::Check(marked), bad.Expect),
      what + ": Check refuses it: " + vtkSLIMTree::Check(marked));
    const std::string path = dir + "/cube-version.vtp";
    WriteRaw(marked, path);
    std::string versionError;
    auto read = Read(path, &versionError);
    Expect(read->GetNumberOfPoints() == 0 && OneLine(versionError, bad.Expect),
      what + ": the reader refuses it: " + versionError);
  }

  // Damaged compact rows: each refused by Check and by the reader, with one line.
  struct Damage
  {
    const char* What;
    const char* Expect;
  };
  const Damage damages[] = { { "a row too few", "tuples, expected" },
    { "a row too many", "tuples, expected" },
    { "19 components", "components, expected 20" },
    { "a NaN", "is not finite" },
    { "an infinity", "is not finite" },
    { "a sharp node made smooth", "tuples, expected" },
    { "no field-data rows", "missing field-data array" },
    { "both layouts", "both a point-data and a field-data array" } };
  int k = 0;
  for (const Damage& d : damages)
  {
    vtkNew<vtkPolyData> bad;
    bad->DeepCopy(tree);
    vtkDataArray* r = vtkSLIMTree::GetSharpCoefficients(bad);
    const std::string which = d.What;
    if (which == "a row too few")
    {
      r->SetNumberOfTuples(sharp - 1);
    }
    else if (which == "a row too many")
    {
      r->InsertNextTuple(0, r);
    }
    else if (which == "19 components")
    {
      bad->GetFieldData()->AddArray(Narrow(sharp)); // replaces the array of the same name
    }
    else if (which == "a NaN" || which == "an infinity")
    {
      r->SetComponent(sharp / 2, 7, which == "a NaN" ? std::nan("") : HUGE_VAL);
    }
    else if (which == "a sharp node made smooth")
    {
      vtkDataArray* kinds = bad->GetPointData()->GetArray(vtkSLIMTree::SharpKindArrayName());
      vtkIdType i = 0;
      while (kinds->GetComponent(i, 0) == 0)
      {
        ++i;
      }
      kinds->SetComponent(i, 0, 0);
    }
    else if (which == "no field-data rows")
    {
      bad->GetFieldData()->RemoveArray(vtkSLIMTree::SharpCoefficientsArrayName());
    }
    else
    {
      bad->GetPointData()->AddArray(
        Dense(tree)->GetPointData()->GetArray(vtkSLIMTree::SharpCoefficientsArrayName()));
    }
    const std::string problem = vtkSLIMTree::Check(bad);
    std::cout << d.What << ": " << problem << "\n";
    Expect(OneLine(problem, d.Expect), std::string(d.What) + ": Check names it in one line");
    vtkNew<vtkSLIMWriter> w;
    vtkNew<slimiotest::Messages> messages;
    messages->Observe(w);
    w->SetInputData(bad);
    const std::string path = dir + "/damaged-" + std::to_string(k++) + ".vtp";
    w->SetFileName(path.c_str());
    Expect(w->Write() == 0 && !Exists(path), std::string(d.What) + ": the writer refuses it");
    WriteRaw(bad, path);
    auto read = Read(path, &error);
    Expect(read->GetNumberOfPoints() == 0 && OneLine(error, d.Expect),
      std::string(d.What) + ": the reader refuses the file: " + error);
  }
}
} // namespace

int TestSLIMSharpIO(int argc, char* argv[])
{
  const std::string dir = slimiotest::TempDir(argc, argv, "TestSLIMSharpIO");
  auto tree = SharpTree();
  Expect(vtkSLIMTree::IsValid(tree), "sharp tree valid: " + vtkSLIMTree::Check(tree));
  Expect(vtkSLIMTree::GetNumberOfSharpNodes(tree) == 2, "two sharp nodes");

  // .vtp: lossless.
  const std::string vtp = dir + "/sharp.vtp";
  vtkNew<vtkSLIMWriter> writer;
  writer->SetInputData(tree);
  writer->SetFileName(vtp.c_str());
  Expect(writer->Write() == 1, "write .vtp");
  vtkNew<vtkSLIMReader> reader;
  reader->SetFileName(vtp.c_str());
  reader->Update();
  vtkPolyData* back = reader->GetOutput();
  Expect(vtkSLIMTree::IsValid(back), "read back valid: " + vtkSLIMTree::Check(back));
  Expect(SameNodes(tree, back), ".vtp round trip keeps kinds and every coefficient exactly");

  // The authors' formats: refused, nothing written.
  for (const char* ext : { ".slim2t", ".slim2" })
  {
    const std::string path = dir + "/sharp" + ext;
    vtkNew<vtkSLIMWriter> w;
    vtkNew<slimiotest::Messages> messages;
    messages->Observe(w);
    w->SetInputData(tree);
    w->SetFileName(path.c_str());
    const int ok = w->Write();
    const std::string message = w->GetErrorMessage();
    std::cout << ext << ": " << message << "\n";
    Expect(ok == 0 && message.find("2 sharp nodes") != std::string::npos &&
        message.find(".vtp") != std::string::npos,
      std::string(ext) + ": refused with a message naming the sharp nodes and .vtp");
    Expect(!Exists(path), std::string(ext) + ": nothing written");
  }

  // A bad kind code in a .vtp is refused on reading.
  vtkNew<vtkPolyData> bad;
  bad->DeepCopy(tree);
  vtkIntArray::SafeDownCast(bad->GetPointData()->GetArray(vtkSLIMTree::SharpKindArrayName()))
    ->SetValue(1, 3);
  Expect(vtkSLIMTree::Check(bad).find("SharpKind") != std::string::npos, "bad kind: Check");
  vtkNew<vtkSLIMWriter> badWriter;
  vtkNew<slimiotest::Messages> badMessages;
  badMessages->Observe(badWriter);
  badWriter->SetInputData(bad);
  badWriter->SetFileName((dir + "/bad-kind.vtp").c_str());
  Expect(
    badWriter->Write() == 0 && badWriter->GetErrorMessage().find("SharpKind") != std::string::npos,
    "bad kind: the writer refuses the tree");
  // Only one of the two arrays: refused too.
  vtkNew<vtkPolyData> half;
  half->DeepCopy(tree);
  half->GetFieldData()->RemoveArray(vtkSLIMTree::SharpCoefficientsArrayName());
  Expect(!vtkSLIMTree::IsValid(half), "one sharp array without the other: invalid");
  vtkNew<vtkPolyData> rowsOnly;
  rowsOnly->DeepCopy(tree);
  rowsOnly->GetPointData()->RemoveArray(vtkSLIMTree::SharpKindArrayName());
  Expect(vtkSLIMTree::Check(rowsOnly).find("SharpKind") != std::string::npos,
    "sharp rows without SharpKind: invalid, naming SharpKind");

  CheckFittedLayouts(dir);
  return slimtest::ExitCode();
}
