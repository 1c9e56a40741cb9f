// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMReader on the authors' files: pai.slim2t (mesh2slim tree) and moai_0.02.slim2
// (per-level lists): counts, the first records against the formats note (sec. 5) and
// against the raw bytes, the orientation policy, and the .slim2 parent rule checked by
// brute force.
#include "vtkSLIMReader.h"
#include "vtkSLIMTree.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "slimIOTestHelpers.h"
#include "slimTestUtilities.h"

#include <cmath>
#include <string>
#include <vector>

namespace
{
using slimtest::Expect;

// Values printed with 7 significant digits in the formats note: equal to within half a
// unit of the 7th digit.
bool Near7(double value, double printed)
{
  return std::fabs(value - printed) <= 5e-7 * std::fabs(printed) + 1e-12;
}

// Node `id` of `tree` holds exactly the floats of a record (centre, a0..a9, R) that
// starts at byte `offset` of the file, and matches the note's printed values.
void CheckRecord(vtkPolyData* tree,
  vtkIdType id,
  const std::string& bytes,
  size_t offset,
  const std::vector<double>& printed,
  const std::string& what)
{
  double c[3];
  tree->GetPoint(id, c);
  std::vector<double> values(c, c + 3);
  vtkDataArray* coeffs = tree->GetPointData()->GetArray("Coefficients");
  for (int k = 0; k < 10; ++k)
  {
    values.push_back(coeffs->GetComponent(id, k));
  }
  values.push_back(tree->GetPointData()->GetArray("Radius")->GetComponent(id, 0));
  for (size_t k = 0; k < 14; ++k)
  {
    const float raw = slimiotest::ReadF32(bytes, offset + 4 * k);
    Expect(values[k] == static_cast<double>(raw),
      what + " value " + std::to_string(k) + " is the file's float exactly");
    Expect(Near7(values[k], printed[k]),
      what + " value " + std::to_string(k) + " = " + std::to_string(values[k]) +
        " matches the formats note's " + std::to_string(printed[k]));
  }
}

void TestPai(const std::string& path)
{
  vtkNew<slimiotest::Messages> messages;
  vtkNew<vtkSLIMReader> reader;
  messages->Observe(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* tree = reader->GetOutput();
  Expect(messages->Errors.empty() && messages->Warnings.empty(),
    "pai: no errors or warnings: " + messages->All());
  Expect(vtkSLIMTree::Check(tree).empty(), "pai: valid tree: " + vtkSLIMTree::Check(tree));
  Expect(reader->GetFormatRead() == vtkSLIMReader::FORMAT_SLIM2T, "pai: format slim2t");
  Expect(reader->GetNumberOfNodes() == 49367, "pai: 49,367 nodes");
  Expect(reader->GetNumberOfLeaves() == 24684, "pai: 24,684 leaves");
  Expect(reader->GetNumberOfRoots() == 1, "pai: 1 root");
  Expect(reader->GetNumberOfLevels() == 19, "pai: max depth 18 (19 levels)");
  Expect(vtkSLIMTree::GetMaximumLevel(tree) == 18, "pai: vtkSLIMTree max level 18");
  Expect(reader->GetFileDegree() == -2, "pai: degree -2 in the header");
  vtkDataArray* degree = tree->GetFieldData()->GetArray(vtkSLIMReader::FileDegreeArrayName());
  Expect(degree && degree->GetComponent(0, 0) == -2, "pai: SLIMFileDegree = -2");
  Expect(vtkSLIMTree::IsOriented(tree), "pai: oriented by default despite -2");

  const std::string bytes = slimiotest::ReadFile(path);
  // sec. 5.2: record 0 is the root (id 0), record 1 its first child (id 1).
  CheckRecord(tree,
    0,
    bytes,
    12,
    { -0.2498249,
      0.07905994,
      0.8858758,
      0.02809941,
      0.1432131,
      0.1486459,
      -0.01373908,
      -0.1894221,
      -0.004849117,
      -0.02711217,
      0.02798571,
      0.03057181,
      -0.5510166,
      8.354589 },
    "pai record 0");
  CheckRecord(tree,
    1,
    bytes,
    12 + 64,
    { -1.514126,
      -0.07212196,
      0.3627189,
      0.0613056,
      0.1390581,
      0.1379052,
      -0.0567604,
      -0.1914753,
      0.04592838,
      -0.1150428,
      0.02468815,
      -0.09329236,
      -0.5600983,
      6.977997 },
    "pai record 1");
  vtkPointData* pd = tree->GetPointData();
  vtkDataArray* parent = pd->GetArray("Parent");
  vtkDataArray* error = pd->GetArray("Error");
  vtkDataArray* coeffs = pd->GetArray("Coefficients");
  vtkDataArray* count = pd->GetArray("ChildCount");
  Expect(parent->GetComponent(0, 0) == -1 && parent->GetComponent(1, 0) == 0,
    "pai: root has parent -1, record 1 has parent 0");
  Expect(error->GetComponent(0, 0) == static_cast<double>(slimiotest::ReadF32(bytes, 12 + 60)),
    "pai: Error of the root is user[0] exactly");
  Expect(Near7(error->GetComponent(0, 0), 20867.28) && Near7(error->GetComponent(1, 0), 6184.858),
    "pai: errors 20867.28 and 6184.858");
  // Leaves are planes with f(0) = 0 and error 0 (sec. 5.4); binary tree.
  vtkIdType planes = 0, binary = 0;
  for (vtkIdType i = 0; i < tree->GetNumberOfPoints(); ++i)
  {
    const int cc = static_cast<int>(count->GetComponent(i, 0));
    if (cc == 0)
    {
      // f(c) is 0 up to the fit's rounding (|a9| <= 2.7e-15 in the file).
      bool plane =
        std::fabs(coeffs->GetComponent(i, 9)) < 1e-12 && error->GetComponent(i, 0) == 0.0;
      for (int k = 0; k < 6; ++k)
      {
        plane = plane && coeffs->GetComponent(i, k) == 0.0;
      }
      const double grad[3] = {
        coeffs->GetComponent(i, 6), coeffs->GetComponent(i, 7), coeffs->GetComponent(i, 8)
      };
      const double g = vtkMath::Norm(grad);
      planes += (plane && std::fabs(g - 1.0) < 1e-5) ? 1 : 0;
    }
    binary += (cc == 0 || cc == 2) ? 1 : 0;
  }
  Expect(planes == 24684,
    "pai: every leaf is a unit-gradient plane through its centre (" + std::to_string(planes) + ")");
  Expect(binary == 49367, "pai: every internal node has 2 children");

  reader->SetOrientationToFromFile();
  reader->Update();
  Expect(!vtkSLIMTree::IsOriented(reader->GetOutput()), "pai: FromFile gives unoriented");
  reader->SetOrientationToUnoriented();
  reader->Update();
  Expect(!vtkSLIMTree::IsOriented(reader->GetOutput()), "pai: Unoriented override");
}

void TestMoai(const std::string& path)
{
  vtkNew<slimiotest::Messages> messages;
  vtkNew<vtkSLIMReader> reader;
  messages->Observe(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* tree = reader->GetOutput();
  Expect(messages->Errors.empty() && messages->Warnings.empty(),
    "moai: no errors or warnings: " + messages->All());
  Expect(vtkSLIMTree::Check(tree).empty(), "moai: valid tree: " + vtkSLIMTree::Check(tree));
  Expect(reader->GetFormatRead() == vtkSLIMReader::FORMAT_SLIM2, "moai: format slim2");
  Expect(reader->GetNumberOfNodes() == 6948,
    "moai: 6,948 nodes, got " + std::to_string(reader->GetNumberOfNodes()));
  Expect(reader->GetNumberOfLeaves() == 5421,
    "moai: 5,421 leaves, got " + std::to_string(reader->GetNumberOfLeaves()));
  Expect(reader->GetNumberOfChildlessInternalNodes() == 0, "moai: no childless internal ball");
  Expect(reader->GetNumberOfUnparentedNodes() == 0, "moai: every ball of level >= 1 has a parent");
  Expect(reader->GetNumberOfRoots() == 51 + 359, "moai: the 410 balls of level 0 are the roots");
  Expect(reader->GetNumberOfLevels() == 5, "moai: 5 levels");
  Expect(reader->GetFileDegree() == 2, "moai: degree +2");
  Expect(vtkSLIMTree::IsOriented(tree), "moai: oriented (from the file)");

  const std::string bytes = slimiotest::ReadFile(path);
  // sec. 5.3: records 0 and 1 of block 0 (leaves of level 0) are roots 0 and 1.
  CheckRecord(tree,
    0,
    bytes,
    12,
    { 3.483541,
      6.210568,
      0.4206722,
      2.420688e-05,
      0.01601236,
      0.01775645,
      0.00109895,
      0.003529564,
      0.0007342391,
      0.9992889,
      -0.03343396,
      -0.01746249,
      -0.0001010272,
      1.280519 },
    "moai record 0");
  CheckRecord(tree,
    1,
    bytes,
    12 + 56,
    { 0.6406406,
      -0.7694643,
      -5.146616,
      -0.01058974,
      0.001288956,
      -2.579367e-05,
      0.01641259,
      0.0009644633,
      -0.001058896,
      0.05738564,
      0.008905322,
      -0.9983125,
      -0.001209466,
      1.174862 },
    "moai record 1");

  // Block sizes of sec. 5.1, recovered from SLIM2Block.
  vtkPointData* pd = tree->GetPointData();
  vtkDataArray* block = pd->GetArray(vtkSLIMReader::Slim2BlockArrayName());
  if (!Expect(block != nullptr, "moai: SLIM2Block array"))
  {
    return;
  }
  const int expected[10] = { 51, 359, 659, 648, 2561, 499, 2067, 21, 83, 0 };
  int sizes[10] = { 0 };
  const vtkIdType n = tree->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    ++sizes[static_cast<int>(block->GetComponent(i, 0))];
  }
  for (int k = 0; k < 10; ++k)
  {
    Expect(sizes[k] == expected[k],
      "moai: block " + std::to_string(k) + " has " + std::to_string(expected[k]) + " balls, got " +
        std::to_string(sizes[k]));
  }

  // The parent rule, by brute force: a ball of level i >= 1 has as parent the internal
  // ball of level i-1 that contains its centre with the smallest |c - c_P| / R_P.
  vtkDataArray* parent = pd->GetArray("Parent");
  vtkDataArray* level = pd->GetArray("Level");
  vtkDataArray* radius = pd->GetArray("Radius");
  vtkIdType wrong = 0, leafBallsWithChildren = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const int b = static_cast<int>(block->GetComponent(i, 0));
    const vtkIdType p = static_cast<vtkIdType>(parent->GetComponent(i, 0));
    if (b % 2 == 0 && pd->GetArray("ChildCount")->GetComponent(i, 0) != 0)
    {
      ++leafBallsWithChildren;
    }
    if (level->GetComponent(i, 0) != b / 2)
    {
      ++wrong;
      continue;
    }
    if (b < 2)
    {
      wrong += p == -1 ? 0 : 1;
      continue;
    }
    double c[3], cp[3];
    tree->GetPoint(i, c);
    vtkIdType best = -1;
    double bestRatio = 0;
    for (vtkIdType j = 0; j < n; ++j)
    {
      if (static_cast<int>(block->GetComponent(j, 0)) != b / 2 * 2 - 1)
      {
        continue;
      }
      tree->GetPoint(j, cp);
      const double ratio =
        std::sqrt(vtkMath::Distance2BetweenPoints(c, cp)) / radius->GetComponent(j, 0);
      if (ratio < 1.0 && (best < 0 || ratio < bestRatio))
      {
        best = j;
        bestRatio = ratio;
      }
    }
    double pc[3];
    if (p >= 0)
    {
      tree->GetPoint(p, pc);
    }
    const double parentRatio =
      p >= 0 ? std::sqrt(vtkMath::Distance2BetweenPoints(c, pc)) / radius->GetComponent(p, 0) : -1;
    // Equal ratios are ties, which the reader breaks by file order.
    wrong += (best >= 0 && p >= 0 && parentRatio == bestRatio &&
               static_cast<int>(block->GetComponent(p, 0)) == b / 2 * 2 - 1)
      ? 0
      : 1;
  }
  Expect(wrong == 0, "moai: " + std::to_string(wrong) + " balls break the parent rule");
  Expect(leafBallsWithChildren == 0, "moai: leaf balls have no children");
}
} // namespace

int TestSLIMReader(int, char*[])
{
  const std::string pai = slimtest::SharedFile("data/slim/pai.slim2t");
  const std::string moai = slimtest::SharedFile("data/slim/moai_0.02.slim2");
  if (pai.empty() || moai.empty())
  {
    return slimtest::SkipReturnCode;
  }
  TestPai(pai);
  TestMoai(moai);
  return slimtest::ExitCode();
}
