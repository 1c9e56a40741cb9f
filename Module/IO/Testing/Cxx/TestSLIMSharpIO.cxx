// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Sharp nodes (SharpKind, SharpCoefficients) through the files: a .vtp round trip keeps
// them exactly; .slim2t and .slim2, which hold one polynomial per ball, refuse them with a
// message and write nothing; a tree with a bad kind code is invalid and not written.
#include "vtkSLIMReader.h"
#include "vtkSLIMSharpFunction.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMWriter.h"

#include "slimIOTestHelpers.h"
#include "slimTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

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
  const auto a = vtkSLIMTree::ToNodes(tree);
  const auto b = vtkSLIMTree::ToNodes(back);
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
  Expect(same, ".vtp round trip keeps kinds and every coefficient exactly");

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
  half->GetPointData()->RemoveArray(vtkSLIMTree::SharpCoefficientsArrayName());
  Expect(!vtkSLIMTree::IsValid(half), "one sharp array without the other: invalid");
  return slimtest::ExitCode();
}
