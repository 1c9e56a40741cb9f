// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMTree.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSLIMSharpFunction.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

vtkStandardNewMacro(vtkSLIMTree);

namespace
{
vtkDataArray* GetArray(vtkPolyData* tree, const char* name)
{
  return tree ? tree->GetPointData()->GetArray(name) : nullptr;
}

std::string CheckArray(vtkPolyData* tree, const char* name, int comps, vtkIdType n);

vtkDataArray* GetFieldArray(vtkPolyData* tree, const char* name)
{
  return tree ? tree->GetFieldData()->GetArray(name) : nullptr;
}

// A SharpKind value as a valid kind code, else the one-line problem naming node i.
bool KindValue(vtkDataArray* kind, vtkIdType i, int& value, std::string& problem)
{
  const double k = kind->GetComponent(i, 0);
  if (!(k >= 0 && k <= 15) || k != std::floor(k) || !vtkSLIMSharp::IsValidKind(static_cast<int>(k)))
  {
    std::ostringstream s;
    s << "node " << i << ": SharpKind " << k << " is not a valid kind code";
    problem = s.str();
    return false;
  }
  value = static_cast<int>(k);
  return true;
}

// The optional sharp arrays (compact layout, vtkSLIMTree.h): both or neither, sizes, valid
// kinds, one finite row per sharp node.
std::string CheckSharpArrays(vtkPolyData* tree, vtkIdType n)
{
  const char* name = vtkSLIMTree::SharpCoefficientsArrayName();
  if (GetArray(tree, name) && GetFieldArray(tree, name))
  {
    return std::string("both a point-data and a field-data array '") + name + "'";
  }
  if (GetArray(tree, name))
  {
    return std::string("point-data array '") + name +
      "' is the dense per-node layout of older files: read the file with vtkSLIMReader or call "
      "vtkSLIMTree::CompactSharpArrays";
  }
  vtkDataArray* kind = GetArray(tree, vtkSLIMTree::SharpKindArrayName());
  vtkDataArray* extra = GetFieldArray(tree, name);
  if (!kind && !extra)
  {
    return std::string();
  }
  std::string problem = CheckArray(tree, vtkSLIMTree::SharpKindArrayName(), 1, n);
  if (problem.empty() && !extra)
  {
    problem = std::string("missing field-data array '") + name + "'";
  }
  if (!problem.empty())
  {
    return problem + " (the sharp arrays come together)";
  }
  vtkIdType sharp = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    int k = 0;
    if (!KindValue(kind, i, k, problem))
    {
      return problem;
    }
    sharp += k != 0 ? 1 : 0;
  }
  std::ostringstream s;
  if (extra->GetNumberOfComponents() != vtkSLIMSharp::NumberOfExtraCoefficients)
  {
    s << "field-data array '" << name << "' has " << extra->GetNumberOfComponents()
      << " components, expected " << vtkSLIMSharp::NumberOfExtraCoefficients;
    return s.str();
  }
  if (extra->GetNumberOfTuples() != sharp)
  {
    s << "field-data array '" << name << "' has " << extra->GetNumberOfTuples()
      << " tuples, expected " << sharp << " (one per node with SharpKind != 0)";
    return s.str();
  }
  for (vtkIdType r = 0; r < sharp; ++r)
  {
    for (int c = 0; c < vtkSLIMSharp::NumberOfExtraCoefficients; ++c)
    {
      if (!std::isfinite(extra->GetComponent(r, c)))
      {
        s << "sharp row " << r << ": sharp coefficient " << c << " is not finite";
        return s.str();
      }
    }
  }
  return std::string();
}

std::string CheckArray(vtkPolyData* tree, const char* name, int comps, vtkIdType n)
{
  vtkDataArray* a = GetArray(tree, name);
  std::ostringstream s;
  if (!a)
  {
    s << "missing point-data array '" << name << "'";
  }
  else if (a->GetNumberOfComponents() != comps)
  {
    s << "array '" << name << "' has " << a->GetNumberOfComponents() << " components, expected "
      << comps;
  }
  else if (a->GetNumberOfTuples() != n)
  {
    s << "array '" << name << "' has " << a->GetNumberOfTuples() << " tuples, expected " << n
      << " (one per node)";
  }
  return s.str();
}

// The one-component value of `a` at node i as an integer in [lo, hi]: false, with the
// problem ("node 3: Level 1e+300 is not an integer in [0, 9]") in `problem`, for a
// non-finite, fractional or out-of-range value. Checked on the double, before any cast.
bool IntegerValue(vtkDataArray* a,
  vtkIdType i,
  vtkIdType lo,
  vtkIdType hi,
  vtkIdType& value,
  std::string& problem)
{
  const double v = a->GetComponent(i, 0);
  if (!std::isfinite(v) || v != std::floor(v) || v < static_cast<double>(lo) ||
    v > static_cast<double>(hi))
  {
    std::ostringstream s;
    s << "node " << i << ": " << a->GetName() << " " << v << " is not an integer in [" << lo << ", "
      << hi << "]";
    problem = s.str();
    return false;
  }
  value = static_cast<vtkIdType>(v);
  return true;
}
} // namespace

//------------------------------------------------------------------------------
std::string vtkSLIMTree::CheckSharp(vtkPolyData* tree)
{
  return tree ? CheckSharpArrays(tree, tree->GetNumberOfPoints()) : "no tree (null vtkPolyData)";
}

//------------------------------------------------------------------------------
std::string vtkSLIMTree::CheckSchemaVersion(vtkPolyData* tree)
{
  if (!tree)
  {
    return "no tree (null vtkPolyData)";
  }
  vtkDataArray* version = GetFieldArray(tree, SchemaVersionArrayName());
  if (!version)
  {
    return std::string();
  }
  std::ostringstream s;
  if (version->GetNumberOfComponents() != 1 || version->GetNumberOfTuples() != 1)
  {
    s << "field data '" << SchemaVersionArrayName() << "' has " << version->GetNumberOfTuples()
      << " tuples of " << version->GetNumberOfComponents() << " components, expected one value";
    return s.str();
  }
  const double v = version->GetComponent(0, 0);
  if (!(v >= 1) || v != std::floor(v))
  {
    s << "schema version " << v << " is not a version number (1 to " << GetSchemaVersion() << ")";
    return s.str();
  }
  if (v > GetSchemaVersion())
  {
    s << "schema version " << v << " is newer than this build reads (up to " << GetSchemaVersion()
      << "): written by a newer SLIM-VTK";
    return s.str();
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkSLIMTree::Check(vtkPolyData* tree)
{
  if (!tree)
  {
    return "no tree (null vtkPolyData)";
  }
  const vtkIdType n = tree->GetNumberOfPoints();
  if (n < 1)
  {
    return "the tree has no nodes";
  }
  std::string versionProblem = CheckSchemaVersion(tree);
  if (!versionProblem.empty())
  {
    return versionProblem;
  }
  for (const char* name : { RadiusArrayName(),
         ParentArrayName(),
         LevelArrayName(),
         FirstChildArrayName(),
         ChildCountArrayName(),
         ErrorArrayName() })
  {
    std::string problem = CheckArray(tree, name, 1, n);
    if (!problem.empty())
    {
      return problem;
    }
  }
  std::string problem = CheckArray(tree, CoefficientsArrayName(), 10, n);
  if (!problem.empty())
  {
    return problem;
  }
  problem = CheckSharpArrays(tree, n);
  if (!problem.empty())
  {
    return problem;
  }
  if (tree->GetNumberOfVerts() != n)
  {
    std::ostringstream s;
    s << "the tree has " << tree->GetNumberOfVerts() << " vertex cells, expected " << n
      << " (one per node)";
    return s.str();
  }

  vtkDataArray* radius = GetArray(tree, RadiusArrayName());
  vtkDataArray* coeffs = GetArray(tree, CoefficientsArrayName());
  vtkDataArray* parent = GetArray(tree, ParentArrayName());
  vtkDataArray* level = GetArray(tree, LevelArrayName());
  vtkDataArray* first = GetArray(tree, FirstChildArrayName());
  vtkDataArray* count = GetArray(tree, ChildCountArrayName());
  vtkDataArray* error = GetArray(tree, ErrorArrayName());

  // Parent, Level, FirstChild and ChildCount as integers, each checked in range first.
  std::vector<vtkIdType> parents(static_cast<size_t>(n)), levels(static_cast<size_t>(n));
  std::vector<vtkIdType> firsts(static_cast<size_t>(n)), counts(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!IntegerValue(parent, i, -1, n - 1, parents[i], problem) ||
      !IntegerValue(level, i, 0, n - 1, levels[i], problem) ||
      !IntegerValue(first, i, -1, n, firsts[i], problem) ||
      !IntegerValue(count, i, 0, n, counts[i], problem))
    {
      return problem;
    }
  }

  std::vector<vtkIdType> children(static_cast<size_t>(n), 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    std::ostringstream s;
    s << "node " << i << ": ";
    double p[3];
    tree->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      s << "centre is not finite";
      return s.str();
    }
    const double r = radius->GetComponent(i, 0);
    if (!std::isfinite(r) || !(r > 0.0))
    {
      s << "radius " << r << " is not a positive finite number";
      return s.str();
    }
    for (int c = 0; c < 10; ++c)
    {
      if (!std::isfinite(coeffs->GetComponent(i, c)))
      {
        s << "coefficient a" << c << " is not finite";
        return s.str();
      }
    }
    if (!std::isfinite(error->GetComponent(i, 0)))
    {
      s << "error is not finite";
      return s.str();
    }
    const vtkIdType pid = parents[i];
    const vtkIdType lev = levels[i];
    if (pid >= i)
    {
      s << "parent " << pid << " does not come before the node (breadth-first order "
        << "required; this also rules out cycles)";
      return s.str();
    }
    if (pid == -1)
    {
      if (lev != 0)
      {
        s << "root has level " << lev << ", expected 0";
        return s.str();
      }
    }
    else
    {
      const vtkIdType plev = levels[pid];
      if (lev != plev + 1)
      {
        s << "level " << lev << " is not its parent's level " << plev << " + 1";
        return s.str();
      }
      ++children[pid];
    }
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    std::ostringstream s;
    s << "node " << i << ": ";
    const vtkIdType fc = firsts[i];
    const vtkIdType cc = counts[i];
    if (cc != children[i])
    {
      s << "ChildCount " << cc << " but " << children[i] << " nodes name it as parent";
      return s.str();
    }
    if (cc == 0)
    {
      if (fc != -1)
      {
        s << "leaf has FirstChild " << fc << ", expected -1";
        return s.str();
      }
      continue;
    }
    if (fc <= i || fc + cc > n)
    {
      s << "child range [" << fc << ", " << fc + cc << ") is outside (" << i << ", " << n << "]";
      return s.str();
    }
    for (vtkIdType c = fc; c < fc + cc; ++c)
    {
      if (parents[c] != i)
      {
        s << "child " << c << " in its child range has parent " << parents[c];
        return s.str();
      }
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
vtkIdType vtkSLIMTree::GetNumberOfNodes(vtkPolyData* tree)
{
  return tree ? tree->GetNumberOfPoints() : 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkSLIMTree::GetNumberOfLeaves(vtkPolyData* tree)
{
  vtkDataArray* count = GetArray(tree, ChildCountArrayName());
  if (!count)
  {
    return 0;
  }
  vtkIdType leaves = 0;
  for (vtkIdType i = 0; i < count->GetNumberOfTuples(); ++i)
  {
    leaves += count->GetComponent(i, 0) == 0 ? 1 : 0;
  }
  return leaves;
}

//------------------------------------------------------------------------------
vtkIdType vtkSLIMTree::GetNumberOfRoots(vtkPolyData* tree)
{
  vtkDataArray* parent = GetArray(tree, ParentArrayName());
  if (!parent)
  {
    return 0;
  }
  vtkIdType roots = 0;
  for (vtkIdType i = 0; i < parent->GetNumberOfTuples(); ++i)
  {
    roots += parent->GetComponent(i, 0) < 0 ? 1 : 0;
  }
  return roots;
}

//------------------------------------------------------------------------------
int vtkSLIMTree::GetMaximumLevel(vtkPolyData* tree)
{
  vtkDataArray* level = GetArray(tree, LevelArrayName());
  if (!level || level->GetNumberOfTuples() == 0)
  {
    return -1;
  }
  return static_cast<int>(level->GetRange(0)[1]);
}

//------------------------------------------------------------------------------
bool vtkSLIMTree::IsOriented(vtkPolyData* tree)
{
  vtkDataArray* a = tree ? tree->GetFieldData()->GetArray(OrientedArrayName()) : nullptr;
  return a && a->GetNumberOfTuples() > 0 && a->GetComponent(0, 0) != 0;
}

//------------------------------------------------------------------------------
void vtkSLIMTree::GetLeaves(vtkPolyData* tree, vtkIdList* ids)
{
  ids->Reset();
  vtkDataArray* count = GetArray(tree, ChildCountArrayName());
  if (!count)
  {
    return;
  }
  for (vtkIdType i = 0; i < count->GetNumberOfTuples(); ++i)
  {
    if (count->GetComponent(i, 0) == 0)
    {
      ids->InsertNextId(i);
    }
  }
}

//------------------------------------------------------------------------------
void vtkSLIMTree::GetSurfaceBounds(vtkPolyData* tree, double bounds[6])
{
  vtkMath::UninitializeBounds(bounds);
  if (!tree || tree->GetNumberOfPoints() == 0)
  {
    return;
  }
  const vtkIdType n = tree->GetNumberOfPoints();
  vtkDataArray* radius = tree->GetPointData()->GetArray(RadiusArrayName());
  vtkDataArray* children = tree->GetPointData()->GetArray(ChildCountArrayName());
  if (!radius || radius->GetNumberOfTuples() != n)
  {
    tree->GetPoints()->GetBounds(bounds);
    return;
  }
  if (children && children->GetNumberOfTuples() != n)
  {
    children = nullptr;
  }
  double b[6] = {
    VTK_DOUBLE_MAX, VTK_DOUBLE_MIN, VTK_DOUBLE_MAX, VTK_DOUBLE_MIN, VTK_DOUBLE_MAX, VTK_DOUBLE_MIN
  };
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (children && children->GetComponent(i, 0) != 0)
    {
      continue;
    }
    double p[3];
    tree->GetPoint(i, p);
    const double r = radius->GetComponent(i, 0);
    for (int k = 0; k < 3; ++k)
    {
      b[2 * k] = std::min(b[2 * k], p[k] - r);
      b[2 * k + 1] = std::max(b[2 * k + 1], p[k] + r);
    }
  }
  std::copy(b, b + 6, bounds);
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> vtkSLIMTree::FromNodes(const std::vector<vtkSLIMNode>& nodes,
  bool oriented,
  std::string* why,
  std::vector<vtkIdType>* newIds)
{
  const vtkIdType n = static_cast<vtkIdType>(nodes.size());
  auto fail = [why](const std::string& msg) -> vtkSmartPointer<vtkPolyData>
  {
    if (why)
    {
      *why = msg;
    }
    return nullptr;
  };
  if (n == 0)
  {
    return fail("no nodes");
  }
  // Children lists in input order (CSR).
  std::vector<vtkIdType> offsets(static_cast<size_t>(n) + 1, 0);
  std::vector<vtkIdType> roots;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const vtkIdType p = nodes[i].Parent;
    if (p == -1)
    {
      roots.push_back(i);
    }
    else if (p < 0 || p >= n || p == i)
    {
      std::ostringstream s;
      s << "node " << i << ": parent " << p << " is not another node id or -1";
      return fail(s.str());
    }
    else
    {
      ++offsets[p + 1];
    }
  }
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  std::vector<vtkIdType> childList(static_cast<size_t>(offsets[n]));
  {
    std::vector<vtkIdType> fill(offsets.begin(), offsets.end() - 1);
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (nodes[i].Parent >= 0)
      {
        childList[fill[nodes[i].Parent]++] = i;
      }
    }
  }
  // Breadth-first order; nodes not reached from a root sit on a cycle.
  std::vector<vtkIdType> order;
  order.reserve(static_cast<size_t>(n));
  order.insert(order.end(), roots.begin(), roots.end());
  for (size_t k = 0; k < order.size(); ++k)
  {
    const vtkIdType i = order[k];
    order.insert(order.end(), childList.begin() + offsets[i], childList.begin() + offsets[i + 1]);
  }
  if (static_cast<vtkIdType>(order.size()) != n)
  {
    std::vector<char> reached(static_cast<size_t>(n), 0);
    for (vtkIdType i : order)
    {
      reached[i] = 1;
    }
    vtkIdType bad = 0;
    while (reached[bad])
    {
      ++bad;
    }
    std::ostringstream s;
    s << "node " << bad << " is on a parent cycle (not reachable from any root)";
    return fail(s.str());
  }
  std::vector<vtkIdType> newId(static_cast<size_t>(n));
  for (vtkIdType k = 0; k < n; ++k)
  {
    newId[order[k]] = k;
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  auto makeDouble = [n](const char* name, int comps)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(comps);
    a->SetNumberOfTuples(n);
    return vtkSmartPointer<vtkDoubleArray>(a);
  };
  auto radius = makeDouble(RadiusArrayName(), 1);
  auto coeffs = makeDouble(CoefficientsArrayName(), 10);
  auto error = makeDouble(ErrorArrayName(), 1);
  vtkNew<vtkIdTypeArray> parent;
  parent->SetName(ParentArrayName());
  parent->SetNumberOfTuples(n);
  vtkNew<vtkIdTypeArray> firstChild;
  firstChild->SetName(FirstChildArrayName());
  firstChild->SetNumberOfTuples(n);
  vtkNew<vtkIntArray> childCount;
  childCount->SetName(ChildCountArrayName());
  childCount->SetNumberOfTuples(n);
  vtkNew<vtkIntArray> level;
  level->SetName(LevelArrayName());
  level->SetNumberOfTuples(n);

  for (vtkIdType k = 0; k < n; ++k)
  {
    const vtkSLIMNode& node = nodes[order[k]];
    const vtkIdType i = order[k];
    points->SetPoint(k, node.Center);
    radius->SetValue(k, node.Radius);
    coeffs->SetTypedTuple(k, node.Coefficients);
    error->SetValue(k, node.Error);
    const vtkIdType p = node.Parent >= 0 ? newId[node.Parent] : -1;
    parent->SetValue(k, p);
    level->SetValue(k, p >= 0 ? level->GetValue(p) + 1 : 0);
    const vtkIdType nc = offsets[i + 1] - offsets[i];
    childCount->SetValue(k, static_cast<int>(nc));
    firstChild->SetValue(k, nc > 0 ? newId[childList[offsets[i]]] : -1);
  }

  vtkNew<vtkCellArray> verts;
  {
    vtkNew<vtkIdTypeArray> conn;
    conn->SetNumberOfTuples(n);
    std::iota(conn->GetPointer(0), conn->GetPointer(0) + n, vtkIdType(0));
    vtkNew<vtkIdTypeArray> offs;
    offs->SetNumberOfTuples(n + 1);
    std::iota(offs->GetPointer(0), offs->GetPointer(0) + n + 1, vtkIdType(0));
    verts->SetData(offs, conn);
  }

  auto tree = vtkSmartPointer<vtkPolyData>::New();
  tree->SetPoints(points);
  tree->SetVerts(verts);
  vtkPointData* pd = tree->GetPointData();
  pd->AddArray(radius);
  pd->AddArray(coeffs);
  pd->AddArray(parent);
  pd->AddArray(level);
  pd->AddArray(firstChild);
  pd->AddArray(childCount);
  pd->AddArray(error);
  if (std::any_of(
        nodes.begin(), nodes.end(), [](const vtkSLIMNode& node) { return node.Kind != 0; }))
  {
    // Compact layout: a kind per node, a row of extra quadrics per sharp node only.
    vtkNew<vtkIntArray> kind;
    kind->SetName(SharpKindArrayName());
    kind->SetNumberOfTuples(n);
    vtkNew<vtkDoubleArray> extra;
    extra->SetName(SharpCoefficientsArrayName());
    extra->SetNumberOfComponents(vtkSLIMSharp::NumberOfExtraCoefficients);
    for (vtkIdType k = 0; k < n; ++k)
    {
      const vtkSLIMNode& node = nodes[order[k]];
      kind->SetValue(k, node.Kind);
      if (node.Kind != 0)
      {
        extra->InsertNextTypedTuple(node.Extra);
      }
    }
    extra->Squeeze();
    pd->AddArray(kind);
    tree->GetFieldData()->AddArray(extra);
  }
  vtkNew<vtkIntArray> version;
  version->SetName(SchemaVersionArrayName());
  version->InsertNextValue(GetSchemaVersion());
  tree->GetFieldData()->AddArray(version);
  vtkNew<vtkIntArray> orientedFlag;
  orientedFlag->SetName(OrientedArrayName());
  orientedFlag->InsertNextValue(oriented ? 1 : 0);
  tree->GetFieldData()->AddArray(orientedFlag);
  if (newIds)
  {
    *newIds = std::move(newId);
  }
  return tree;
}

//------------------------------------------------------------------------------
std::vector<vtkSLIMNode> vtkSLIMTree::ToNodes(vtkPolyData* tree)
{
  std::vector<vtkSLIMNode> nodes;
  vtkDataArray* radius = GetArray(tree, RadiusArrayName());
  vtkDataArray* coeffs = GetArray(tree, CoefficientsArrayName());
  vtkDataArray* parent = GetArray(tree, ParentArrayName());
  vtkDataArray* error = GetArray(tree, ErrorArrayName());
  vtkDataArray* kind = GetArray(tree, SharpKindArrayName());
  vtkDataArray* extra = GetSharpCoefficients(tree);
  const std::vector<vtkIdType> rows = GetSharpRows(tree);
  if (!radius || !coeffs || !parent)
  {
    return nodes;
  }
  const vtkIdType n = tree->GetNumberOfPoints();
  nodes.resize(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    vtkSLIMNode& node = nodes[i];
    tree->GetPoint(i, node.Center);
    node.Radius = radius->GetComponent(i, 0);
    coeffs->GetTuple(i, node.Coefficients);
    node.Parent = static_cast<vtkIdType>(parent->GetComponent(i, 0));
    node.Error = error ? error->GetComponent(i, 0) : 0.0;
    if (!rows.empty() && rows[i] >= 0)
    {
      node.Kind = static_cast<int>(kind->GetComponent(i, 0));
      extra->GetTuple(rows[i], node.Extra);
    }
  }
  return nodes;
}

//------------------------------------------------------------------------------
vtkIdType vtkSLIMTree::GetNumberOfSharpNodes(vtkPolyData* tree)
{
  vtkDataArray* extra = GetSharpCoefficients(tree);
  return GetArray(tree, SharpKindArrayName()) && extra ? extra->GetNumberOfTuples() : 0;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkSLIMTree::GetSharpCoefficients(vtkPolyData* tree)
{
  return GetFieldArray(tree, SharpCoefficientsArrayName());
}

//------------------------------------------------------------------------------
std::vector<vtkIdType> vtkSLIMTree::GetSharpRows(vtkPolyData* tree)
{
  std::vector<vtkIdType> rows;
  vtkDataArray* kind = GetArray(tree, SharpKindArrayName());
  vtkDataArray* extra = GetSharpCoefficients(tree);
  if (!kind || !extra || extra->GetNumberOfComponents() != vtkSLIMSharp::NumberOfExtraCoefficients)
  {
    return rows;
  }
  const vtkIdType n = kind->GetNumberOfTuples();
  rows.resize(static_cast<size_t>(n));
  vtkIdType row = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    rows[i] = kind->GetComponent(i, 0) != 0 ? row++ : -1;
  }
  if (row != extra->GetNumberOfTuples())
  {
    rows.clear(); // not the compact layout (CheckSharp says why)
  }
  return rows;
}

//------------------------------------------------------------------------------
std::string vtkSLIMTree::CompactSharpArrays(vtkPolyData* tree)
{
  const char* name = SharpCoefficientsArrayName();
  vtkDataArray* dense = GetArray(tree, name);
  if (!dense)
  {
    return std::string();
  }
  if (GetFieldArray(tree, name))
  {
    return std::string("both a point-data and a field-data array '") + name + "'";
  }
  const vtkIdType n = tree->GetNumberOfPoints();
  std::string problem = CheckArray(tree, SharpKindArrayName(), 1, n);
  if (problem.empty())
  {
    problem = CheckArray(tree, name, vtkSLIMSharp::NumberOfExtraCoefficients, n);
  }
  if (!problem.empty())
  {
    return problem + " (the dense sharp arrays come together)";
  }
  vtkDataArray* kind = GetArray(tree, SharpKindArrayName());
  vtkNew<vtkDoubleArray> extra;
  extra->SetName(name);
  extra->SetNumberOfComponents(vtkSLIMSharp::NumberOfExtraCoefficients);
  std::vector<double> tuple(vtkSLIMSharp::NumberOfExtraCoefficients);
  for (vtkIdType i = 0; i < n; ++i)
  {
    int k = 0;
    if (!KindValue(kind, i, k, problem))
    {
      return problem;
    }
    if (k != 0)
    {
      dense->GetTuple(i, tuple.data());
      extra->InsertNextTypedTuple(tuple.data());
    }
  }
  extra->Squeeze();
  tree->GetPointData()->RemoveArray(name);
  tree->GetFieldData()->AddArray(extra);
  vtkNew<vtkIntArray> version;
  version->SetName(SchemaVersionArrayName());
  version->InsertNextValue(GetSchemaVersion());
  tree->GetFieldData()->AddArray(version); // replaces the older version's array
  return std::string();
}

//------------------------------------------------------------------------------
void vtkSLIMTree::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SchemaVersion: " << GetSchemaVersion() << "\n";
}
