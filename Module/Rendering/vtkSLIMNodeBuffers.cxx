// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMNodeBuffers.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMTreeDataCache.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cmath>
#include <sstream>

// The float copies of a tree's node data that the mapper uploads, shifted to the tree's
// centre. Mappers of one tree (the levels of AddLevelsToLODProp3D, several views) share
// one set, and so also their GPU buffers: the render window's VBO cache is keyed by array.
struct vtkSLIMNodeBuffers::NodeArrays
{
  vtkSmartPointer<vtkFloatArray> Centers, Radii, CoefA, CoefB, CoefC, Levels;
  vtkSmartPointer<vtkFloatArray> Zeros; // the colouring values when not colouring
  // Trees with sharp nodes only (vtkSLIMSharp.glsl): per node its row in SharpCoefficients
  // or -1; per sharp node six RGBA texels (f1: A, B, (C, kind, 0); f2: A, B, (C, 0, 0)).
  vtkSmartPointer<vtkFloatArray> SharpIndex, SharpCoefficients;
  double Shift[3] = { 0.0, 0.0, 0.0 };
  float MaxLevel = 0.0f;

  static std::shared_ptr<NodeArrays> Build(vtkPolyData* tree,
    vtkDataArray* radius,
    vtkDataArray* coeffs,
    vtkDataArray* levels)
  {
    const vtkIdType n = tree->GetNumberOfPoints();
    auto arrays = std::make_shared<NodeArrays>();
    double bounds[6];
    tree->GetPoints()->GetBounds(bounds);
    for (int k = 0; k < 3; ++k)
    {
      arrays->Shift[k] = 0.5 * (bounds[2 * k] + bounds[2 * k + 1]);
    }
    auto make = [n](int comps)
    {
      auto a = vtkSmartPointer<vtkFloatArray>::New();
      a->SetNumberOfComponents(comps);
      a->SetNumberOfTuples(n);
      return a;
    };
    arrays->Centers = make(3);
    arrays->Radii = make(1);
    arrays->CoefA = make(4);
    arrays->CoefB = make(4);
    arrays->CoefC = make(2);
    arrays->Levels = make(1);
    arrays->Zeros = make(1);
    arrays->Zeros->Fill(0.0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      tree->GetPoint(i, p);
      for (int k = 0; k < 3; ++k)
      {
        arrays->Centers->SetTypedComponent(i, k, static_cast<float>(p[k] - arrays->Shift[k]));
      }
      arrays->Radii->SetValue(i, static_cast<float>(radius->GetComponent(i, 0)));
      double a[10];
      coeffs->GetTuple(i, a);
      for (int k = 0; k < 4; ++k)
      {
        arrays->CoefA->SetTypedComponent(i, k, static_cast<float>(a[k]));
        arrays->CoefB->SetTypedComponent(i, k, static_cast<float>(a[4 + k]));
      }
      arrays->CoefC->SetTypedComponent(i, 0, static_cast<float>(a[8]));
      arrays->CoefC->SetTypedComponent(i, 1, static_cast<float>(a[9]));
      arrays->Levels->SetValue(i, levels ? static_cast<float>(levels->GetComponent(i, 0)) : 0.0f);
    }
    arrays->MaxLevel = static_cast<float>(arrays->Levels->GetRange(0)[1]);
    BuildSharp(tree, *arrays);
    return arrays;
  }

  // The sharp node arrays, when the tree has sharp nodes (both arrays, checked by Build).
  static void BuildSharp(vtkPolyData* tree, NodeArrays& arrays)
  {
    const vtkIdType sharp = vtkSLIMTree::GetNumberOfSharpNodes(tree);
    vtkDataArray* kinds = tree->GetPointData()->GetArray(vtkSLIMTree::SharpKindArrayName());
    vtkDataArray* extra = vtkSLIMTree::GetSharpCoefficients(tree);
    const std::vector<vtkIdType> rows = vtkSLIMTree::GetSharpRows(tree);
    if (sharp == 0 || rows.empty())
    {
      return;
    }
    const vtkIdType n = tree->GetNumberOfPoints();
    arrays.SharpIndex = vtkSmartPointer<vtkFloatArray>::New();
    arrays.SharpIndex->SetNumberOfTuples(n);
    arrays.SharpCoefficients = vtkSmartPointer<vtkFloatArray>::New();
    arrays.SharpCoefficients->SetNumberOfComponents(4);
    arrays.SharpCoefficients->SetNumberOfTuples(6 * sharp);
    float* out = arrays.SharpCoefficients->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const vtkIdType row = rows[i];
      arrays.SharpIndex->SetValue(i, static_cast<float>(row));
      if (row < 0)
      {
        continue;
      }
      const int kind = static_cast<int>(kinds->GetComponent(i, 0));
      float* texels = out + 24 * row;
      for (int f = 0; f < 2; ++f)
      {
        // Function f + 1: A (4), B (4), C (2) in three texels, as coefA, coefB, coefC.
        float* t = texels + 12 * f;
        for (int k = 0; k < 10; ++k)
        {
          t[k] = static_cast<float>(extra->GetComponent(row, 10 * f + k));
        }
        t[10] = f == 0 ? static_cast<float>(kind) : 0.0f;
        t[11] = 0.0f;
      }
    }
  }

  // The arrays of `tree` as it is now (its MTime): those another mapper built, while one
  // still holds them, or new ones.
  static std::shared_ptr<const NodeArrays> Get(vtkPolyData* tree,
    vtkDataArray* radius,
    vtkDataArray* coeffs,
    vtkDataArray* levels)
  {
    static vtkSLIMTreeDataCache<NodeArrays> cache;
    return cache.Get(tree, 0.0, [&] { return Build(tree, radius, coeffs, levels); });
  }
};

//------------------------------------------------------------------------------
vtkSLIMNodeBuffers::vtkSLIMNodeBuffers() = default;

//------------------------------------------------------------------------------
vtkSLIMNodeBuffers::~vtkSLIMNodeBuffers() = default;

//------------------------------------------------------------------------------
bool vtkSLIMNodeBuffers::Build(vtkPolyData* tree,
  vtkDataArray* scalars,
  int component,
  vtkOpenGLVertexBufferObjectGroup* vbos,
  vtkRenderer* ren,
  std::string& error)
{
  this->Reset();
  const vtkIdType n = tree ? tree->GetNumberOfPoints() : 0;
  vtkPointData* pd = tree ? tree->GetPointData() : nullptr;
  vtkDataArray* radius = pd ? pd->GetArray(vtkSLIMTree::RadiusArrayName()) : nullptr;
  vtkDataArray* coeffs = pd ? pd->GetArray(vtkSLIMTree::CoefficientsArrayName()) : nullptr;
  vtkDataArray* levels = pd ? pd->GetArray(vtkSLIMTree::LevelArrayName()) : nullptr;
  std::ostringstream why;
  if (n == 0 || !radius || !coeffs || coeffs->GetNumberOfComponents() != 10 ||
    radius->GetNumberOfTuples() != n || coeffs->GetNumberOfTuples() != n)
  {
    why << "The input is not a SLIM tree (needs point arrays '" << vtkSLIMTree::RadiusArrayName()
        << "' and '" << vtkSLIMTree::CoefficientsArrayName()
        << "' with 10 components; see vtkSLIMTree).";
    error = why.str();
    return false;
  }
  // Sharp nodes (docs/sharp-features.md) with bad arrays would be drawn with wrong creases.
  const std::string sharpProblem = vtkSLIMTree::CheckSharp(tree);
  if (!sharpProblem.empty())
  {
    error = "The tree's sharp node arrays are not valid: " + sharpProblem + ".";
    return false;
  }
  if (n > (vtkIdType(1) << 24))
  {
    // Node ids travel as floats through pass 1.
    why << "Trees of more than 2^24 nodes are not supported (" << n << " nodes).";
    error = why.str();
    return false;
  }

  this->Nodes = NodeArrays::Get(tree, radius, coeffs, levels);
  vbos->CacheDataArray("vertexMC", this->Nodes->Centers, ren, VTK_FLOAT);
  vbos->CacheDataArray("radiusMC", this->Nodes->Radii, ren, VTK_FLOAT);
  vbos->CacheDataArray("coefA", this->Nodes->CoefA, ren, VTK_FLOAT);
  vbos->CacheDataArray("coefB", this->Nodes->CoefB, ren, VTK_FLOAT);
  vbos->CacheDataArray("coefC", this->Nodes->CoefC, ren, VTK_FLOAT);
  // Per-node colouring values (the shared zeros when not colouring by scalars).
  if (scalars)
  {
    this->NodeScalars = vtkSmartPointer<vtkFloatArray>::New();
    this->NodeScalars->SetNumberOfTuples(n);
    const int comps = scalars->GetNumberOfComponents();
    for (vtkIdType i = 0; i < n; ++i)
    {
      double v = 0.0;
      if (component >= 0 || comps == 1)
      {
        v = scalars->GetComponent(i, std::max(component, 0));
      }
      else
      {
        for (int k = 0; k < comps; ++k)
        {
          const double c = scalars->GetComponent(i, k);
          v += c * c;
        }
        v = std::sqrt(v);
      }
      this->NodeScalars->SetValue(i, static_cast<float>(v));
    }
  }
  else
  {
    this->NodeScalars = this->Nodes->Zeros;
  }
  vbos->CacheDataArray("scalarMC", this->NodeScalars, ren, VTK_FLOAT);
  vbos->BuildAllVBOs(ren);
  this->NumberOfNodes = n;
  return true;
}

//------------------------------------------------------------------------------
void vtkSLIMNodeBuffers::Reset()
{
  this->NumberOfNodes = 0;
  this->LevelTexture = nullptr;
  this->LevelBuffer = nullptr;
  this->RadiusTexture = nullptr;
  this->RadiusBuffer = nullptr;
  for (int k = 0; k < 2; ++k)
  {
    this->SharpTextures[k] = nullptr;
    this->SharpBuffers[k] = nullptr;
  }
}

//------------------------------------------------------------------------------
void vtkSLIMNodeBuffers::ReleaseGraphicsResources(vtkWindow* win)
{
  if (this->LevelTexture)
  {
    this->LevelTexture->ReleaseGraphicsResources(win);
    this->LevelBuffer->ReleaseGraphicsResources();
  }
  if (this->RadiusTexture)
  {
    this->RadiusTexture->ReleaseGraphicsResources(win);
    this->RadiusBuffer->ReleaseGraphicsResources();
  }
  for (int k = 0; k < 2; ++k)
  {
    if (this->SharpTextures[k])
    {
      this->SharpTextures[k]->ReleaseGraphicsResources(win);
      this->SharpBuffers[k]->ReleaseGraphicsResources();
    }
    this->SharpTextures[k] = nullptr;
    this->SharpBuffers[k] = nullptr;
  }
  this->LevelTexture = nullptr;
  this->LevelBuffer = nullptr;
  this->RadiusTexture = nullptr;
  this->RadiusBuffer = nullptr;
}

//------------------------------------------------------------------------------
bool vtkSLIMNodeBuffers::HasSharpNodes() const
{
  return this->Nodes && this->Nodes->SharpIndex;
}

//------------------------------------------------------------------------------
bool vtkSLIMNodeBuffers::GetSharpTextures(vtkOpenGLRenderWindow* win,
  vtkTextureObject*& index,
  vtkTextureObject*& coefficients)
{
  if (!this->HasSharpNodes())
  {
    return false;
  }
  vtkFloatArray* arrays[2] = { this->Nodes->SharpIndex, this->Nodes->SharpCoefficients };
  for (int k = 0; k < 2 && !this->SharpTextures[k]; ++k)
  {
    const int comps = arrays[k]->GetNumberOfComponents();
    const vtkIdType tuples = arrays[k]->GetNumberOfTuples();
    this->SharpBuffers[k] = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->SharpBuffers[k]->SetType(vtkOpenGLBufferObject::TextureBuffer);
    this->SharpBuffers[k]->Upload(arrays[k]->GetPointer(0),
      static_cast<size_t>(comps * tuples),
      vtkOpenGLBufferObject::TextureBuffer);
    this->SharpTextures[k] = vtkSmartPointer<vtkTextureObject>::New();
    this->SharpTextures[k]->SetContext(win);
    this->SharpTextures[k]->CreateTextureBuffer(
      static_cast<unsigned int>(tuples), comps, VTK_FLOAT, this->SharpBuffers[k]);
  }
  index = this->SharpTextures[0];
  coefficients = this->SharpTextures[1];
  return true;
}

//------------------------------------------------------------------------------
size_t vtkSLIMNodeBuffers::SmoothNodesFirst(std::vector<unsigned int>& ids) const
{
  if (!this->HasSharpNodes())
  {
    return ids.size();
  }
  const float* row = this->Nodes->SharpIndex->GetPointer(0);
  const auto sharp = std::stable_partition(
    ids.begin(), ids.end(), [row](unsigned int id) { return row[id] < 0.0f; });
  return static_cast<size_t>(sharp - ids.begin());
}

//------------------------------------------------------------------------------
namespace
{
// A buffer texture of one float per node, from `values` (created once).
vtkTextureObject* NodeFloatTexture(vtkOpenGLRenderWindow* win,
  vtkFloatArray* values,
  vtkSmartPointer<vtkOpenGLBufferObject>& buffer,
  vtkSmartPointer<vtkTextureObject>& texture)
{
  if (!texture && values)
  {
    buffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    buffer->SetType(vtkOpenGLBufferObject::TextureBuffer);
    buffer->Upload(values->GetPointer(0),
      static_cast<size_t>(values->GetNumberOfTuples()),
      vtkOpenGLBufferObject::TextureBuffer);
    texture = vtkSmartPointer<vtkTextureObject>::New();
    texture->SetContext(win);
    texture->CreateTextureBuffer(
      static_cast<unsigned int>(values->GetNumberOfTuples()), 1, VTK_FLOAT, buffer);
  }
  return texture;
}
} // namespace

vtkTextureObject* vtkSLIMNodeBuffers::GetLevelTexture(vtkOpenGLRenderWindow* win)
{
  return NodeFloatTexture(
    win, this->Nodes ? this->Nodes->Levels.Get() : nullptr, this->LevelBuffer, this->LevelTexture);
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkSLIMNodeBuffers::GetRadiusTexture(vtkOpenGLRenderWindow* win)
{
  return NodeFloatTexture(
    win, this->Nodes ? this->Nodes->Radii.Get() : nullptr, this->RadiusBuffer, this->RadiusTexture);
}

//------------------------------------------------------------------------------
void vtkSLIMNodeBuffers::ComputeBounds(const std::vector<unsigned int>& ids,
  double sphereBounds[6],
  double centerBounds[6],
  double& maxRadius) const
{
  for (int k = 0; k < 3; ++k)
  {
    sphereBounds[2 * k] = centerBounds[2 * k] = VTK_DOUBLE_MAX;
    sphereBounds[2 * k + 1] = centerBounds[2 * k + 1] = -VTK_DOUBLE_MAX;
  }
  maxRadius = 0.0;
  if (!this->Nodes)
  {
    return;
  }
  for (unsigned int id : ids)
  {
    const float* c = this->Nodes->Centers->GetPointer(3 * static_cast<vtkIdType>(id));
    const double r = this->Nodes->Radii->GetValue(id);
    maxRadius = std::max(maxRadius, r);
    for (int k = 0; k < 3; ++k)
    {
      sphereBounds[2 * k] = std::min(sphereBounds[2 * k], c[k] - r);
      sphereBounds[2 * k + 1] = std::max(sphereBounds[2 * k + 1], c[k] + r);
      centerBounds[2 * k] = std::min(centerBounds[2 * k], static_cast<double>(c[k]));
      centerBounds[2 * k + 1] = std::max(centerBounds[2 * k + 1], static_cast<double>(c[k]));
    }
  }
}

//------------------------------------------------------------------------------
const double* vtkSLIMNodeBuffers::GetShift() const
{
  static const double zero[3] = { 0.0, 0.0, 0.0 };
  return this->Nodes ? this->Nodes->Shift : zero;
}

//------------------------------------------------------------------------------
float vtkSLIMNodeBuffers::GetMaximumLevel() const
{
  return this->Nodes ? this->Nodes->MaxLevel : 0.0f;
}
