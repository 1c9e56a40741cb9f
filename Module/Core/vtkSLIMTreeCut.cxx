// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMTreeCut.h"

#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMTreeDataCache.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

vtkStandardNewMacro(vtkSLIMTreeCut);

namespace
{
// Below this many nodes the walk stays on one thread.
constexpr vtkIdType ParallelWalkThreshold = 20000;
// The serial part of a parallel walk stops at a frontier of about this many subtrees.
constexpr size_t FrontierSize = 256;

// The per-node data a cut walks, read once from a tree. Cuts of one tree (the mappers of
// vtkSLIMMapper::AddLevelsToLODProp3D, several views) share it (GetTreeData).
struct TreeData
{
  std::vector<double> Center; // 3 per node
  std::vector<double> Radius;
  std::vector<vtkIdType> FirstChild;
  std::vector<int> ChildCount;
  std::vector<int> Level;
  std::vector<double> Error;
  std::vector<double> SubtreeCenter; // sphere bounding the node's subtree (culling radii)
  std::vector<double> SubtreeRadius;
  std::vector<vtkIdType> Roots;
  double CullFactor = 0.0;

  bool Build(vtkPolyData* tree, double cullFactor)
  {
    const vtkIdType n = tree ? tree->GetNumberOfPoints() : 0;
    vtkPointData* pd = tree ? tree->GetPointData() : nullptr;
    vtkDataArray* radius = pd ? pd->GetArray(vtkSLIMTree::RadiusArrayName()) : nullptr;
    vtkDataArray* first = pd ? pd->GetArray(vtkSLIMTree::FirstChildArrayName()) : nullptr;
    vtkDataArray* count = pd ? pd->GetArray(vtkSLIMTree::ChildCountArrayName()) : nullptr;
    vtkDataArray* parent = pd ? pd->GetArray(vtkSLIMTree::ParentArrayName()) : nullptr;
    vtkDataArray* level = pd ? pd->GetArray(vtkSLIMTree::LevelArrayName()) : nullptr;
    vtkDataArray* error = pd ? pd->GetArray(vtkSLIMTree::ErrorArrayName()) : nullptr;
    this->Center.clear();
    this->Roots.clear();
    if (n == 0 || !radius || !first || !count || !parent)
    {
      return false;
    }
    this->Center.resize(3 * n);
    this->Radius.resize(n);
    this->FirstChild.resize(n);
    this->ChildCount.resize(n);
    this->Level.resize(n);
    this->Error.resize(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      tree->GetPoint(i, &this->Center[3 * i]);
      this->Radius[i] = radius->GetComponent(i, 0);
      this->FirstChild[i] = static_cast<vtkIdType>(first->GetComponent(i, 0));
      this->ChildCount[i] = static_cast<int>(count->GetComponent(i, 0));
      this->Level[i] = level ? static_cast<int>(level->GetComponent(i, 0)) : 0;
      this->Error[i] = error ? error->GetComponent(i, 0) : 0.0;
      if (parent->GetComponent(i, 0) < 0)
      {
        this->Roots.push_back(i);
      }
    }
    // Children come after their parents (breadth-first schema): one backward sweep.
    this->SubtreeCenter = this->Center;
    this->SubtreeRadius.resize(n);
    for (vtkIdType i = n - 1; i >= 0; --i)
    {
      double r = cullFactor * this->Radius[i];
      const double* c = &this->Center[3 * i];
      for (vtkIdType k = 0; k < this->ChildCount[i]; ++k)
      {
        const vtkIdType child = this->FirstChild[i] + k;
        const double* cc = &this->SubtreeCenter[3 * child];
        const double d = std::sqrt((c[0] - cc[0]) * (c[0] - cc[0]) +
          (c[1] - cc[1]) * (c[1] - cc[1]) + (c[2] - cc[2]) * (c[2] - cc[2]));
        r = std::max(r, d + this->SubtreeRadius[child]);
      }
      this->SubtreeRadius[i] = r;
    }
    this->CullFactor = cullFactor;
    return true;
  }
};

// The data of `tree` as it is now (its MTime) for `cullFactor`: what another cut built,
// while one still holds it, or a new build (nullptr when the tree lacks the arrays).
std::shared_ptr<const TreeData> GetTreeData(vtkPolyData* tree, double cullFactor)
{
  static vtkSLIMTreeDataCache<TreeData> cache;
  return cache.Get(tree,
    cullFactor,
    [&]
    {
      auto data = std::make_shared<TreeData>();
      return data->Build(tree, cullFactor) ? data : nullptr;
    });
}
} // namespace

//------------------------------------------------------------------------------
struct vtkSLIMTreeCut::vtkInternals
{
  vtkSmartPointer<vtkPolyData> Tree;
  vtkMTimeType BuildTime = 0;
  std::shared_ptr<const TreeData> Data; // the tree's node data (shared, see GetTreeData)

  // View (frame state, not settings: ViewTime, not the MTime).
  vtkTimeStamp ViewTime;
  double ThresholdScale = 1.0;
  bool HasView = false;
  bool Parallel = false;
  double ViewMatrix[16]; // SetView's arguments, to tell a new view from the same one
  int ViewHeight = 0;
  double Planes[6][4];
  double Row1Norm = 1.0; // |clip y / model length|
  double Row3[4] = { 0, 0, 0, 1 };
  double Row3Norm = 0.0;
  double HalfHeight = 1.0;

  bool Outside(const double* c, double r) const
  {
    for (const auto& p : this->Planes)
    {
      if (p[0] * c[0] + p[1] * c[1] + p[2] * c[2] + p[3] < -r)
      {
        return true;
      }
    }
    return false;
  }

  // Projected support radius in pixels (infinite when the sphere reaches the eye plane).
  double ProjectedRadius(vtkIdType i) const
  {
    return this->ProjectedLength(i, this->Data->Radius[i]);
  }

  // A length at node i's centre in pixels, as the node's support radius is projected
  // (infinite when its support sphere reaches the eye plane).
  double ProjectedLength(vtkIdType i, double length) const
  {
    const double* c = &this->Data->Center[3 * i];
    const double r = this->Data->Radius[i];
    const double w =
      this->Row3[0] * c[0] + this->Row3[1] * c[1] + this->Row3[2] * c[2] + this->Row3[3];
    if (!this->Parallel && w <= r * this->Row3Norm)
    {
      return std::numeric_limits<double>::infinity();
    }
    return length * this->Row1Norm / (this->Parallel ? 1.0 : w) * this->HalfHeight;
  }
};

//------------------------------------------------------------------------------
vtkSLIMTreeCut::vtkSLIMTreeCut()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkSLIMTreeCut::~vtkSLIMTreeCut() = default;

//------------------------------------------------------------------------------
void vtkSLIMTreeCut::SetTree(vtkPolyData* tree)
{
  if (this->Internals->Tree != tree)
  {
    this->Internals->Tree = tree;
    this->Internals->BuildTime = 0;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkPolyData* vtkSLIMTreeCut::GetTree()
{
  return this->Internals->Tree;
}

//------------------------------------------------------------------------------
void vtkSLIMTreeCut::SetView(const double m[16],
  int viewportHeight,
  const double* /*eye*/,
  bool parallel)
{
  auto& in = *this->Internals;
  if (in.HasView && in.Parallel == parallel && in.ViewHeight == viewportHeight &&
    std::equal(m, m + 16, in.ViewMatrix))
  {
    return; // the same view: the cut stays valid
  }
  in.HasView = true;
  in.Parallel = parallel;
  std::copy(m, m + 16, in.ViewMatrix);
  in.ViewHeight = viewportHeight;
  in.ViewTime.Modified();
  const double* row0 = m;
  const double* row1 = m + 4;
  const double* row2 = m + 8;
  const double* row3 = m + 12;
  // Gribb-Hartmann: left, right, bottom, top, near, far.
  const double signs[6] = { 1, -1, 1, -1, 1, -1 };
  const double* rows[6] = { row0, row0, row1, row1, row2, row2 };
  for (int p = 0; p < 6; ++p)
  {
    double norm = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      in.Planes[p][k] = row3[k] + signs[p] * rows[p][k];
    }
    norm = std::sqrt(in.Planes[p][0] * in.Planes[p][0] + in.Planes[p][1] * in.Planes[p][1] +
      in.Planes[p][2] * in.Planes[p][2]);
    if (norm > 0.0)
    {
      for (int k = 0; k < 4; ++k)
      {
        in.Planes[p][k] /= norm;
      }
    }
  }
  in.Row1Norm = std::sqrt(row1[0] * row1[0] + row1[1] * row1[1] + row1[2] * row1[2]);
  std::copy(row3, row3 + 4, in.Row3);
  in.Row3Norm = std::sqrt(row3[0] * row3[0] + row3[1] * row3[1] + row3[2] * row3[2]);
  in.HalfHeight = 0.5 * std::max(viewportHeight, 1);
}

//------------------------------------------------------------------------------
void vtkSLIMTreeCut::ClearView()
{
  if (this->Internals->HasView)
  {
    this->Internals->HasView = false;
    this->Internals->ViewTime.Modified();
  }
}

//------------------------------------------------------------------------------
void vtkSLIMTreeCut::SetThresholdScale(double scale)
{
  scale = std::max(scale, 1.0);
  if (scale != this->Internals->ThresholdScale)
  {
    this->Internals->ThresholdScale = scale;
    this->Internals->ViewTime.Modified();
  }
}

//------------------------------------------------------------------------------
double vtkSLIMTreeCut::GetThresholdScale() const
{
  return this->Internals->ThresholdScale;
}

//------------------------------------------------------------------------------
vtkIdType vtkSLIMTreeCut::Update()
{
  auto& in = *this->Internals;
  // Nothing changed since the last cut (same settings, view and tree): it stands.
  if (in.Tree && this->CutTime > this->GetMTime() && this->CutTime > in.ViewTime &&
    this->CutTime > in.Tree->GetMTime())
  {
    return static_cast<vtkIdType>(this->Cut.size());
  }
  // From here on the cut is computed (an empty one too): CutTime says so to callers that
  // compare it, such as the mapper's upload.
  this->Cut.clear();
  this->NumberOfCulledNodes = 0;
  this->NumberOfVisitedNodes = 0;
  this->CutTime.Modified();
  if (!in.Tree)
  {
    return 0;
  }
  if (!in.Data || in.BuildTime < in.Tree->GetMTime() ||
    in.Data->CullFactor != this->CullRadiusFactor)
  {
    in.Data = GetTreeData(in.Tree, this->CullRadiusFactor);
    if (!in.Data)
    {
      vtkErrorMacro("The tree lacks the vtkSLIMTree arrays (Radius, Parent, FirstChild, "
                    "ChildCount).");
      return 0;
    }
    in.BuildTime = in.Tree->GetMTime();
  }
  const TreeData& d = *in.Data;
  const bool cull = this->FrustumCulling && in.HasView;
  const bool screen = this->Mode == SCREEN_RADIUS || this->Mode == SCREEN_ERROR;
  const int mode = (screen && !in.HasView) ? LEAVES : this->Mode;
  const double pixelThreshold = this->PixelThreshold * in.ThresholdScale;
  const double errorPixelThreshold = this->ErrorPixelThreshold * in.ThresholdScale;

  // The walk over one subtree; returns via the output vector and counters.
  auto stops = [&](vtkIdType i)
  {
    if (d.ChildCount[i] == 0)
    {
      return true;
    }
    switch (mode)
    {
      case LEVEL:
        return d.Level[i] >= this->Level;
      case ERROR_THRESHOLD:
        return d.Error[i] < this->ErrorThreshold;
      case SCREEN_RADIUS:
        return in.ProjectedRadius(i) <= pixelThreshold;
      case SCREEN_ERROR:
        // Unknown errors (0 or less) leave the radius rule alone.
        return in.ProjectedRadius(i) <= pixelThreshold &&
          (d.Error[i] <= 0.0 || in.ProjectedLength(i, d.Error[i]) <= errorPixelThreshold);
      default:
        return false;
    }
  };
  struct Result
  {
    std::vector<unsigned int> Cut;
    vtkIdType Culled = 0;
    vtkIdType Visited = 0;
  };
  auto walk = [&](vtkIdType start, Result& out)
  {
    std::vector<vtkIdType> stack(1, start);
    while (!stack.empty())
    {
      const vtkIdType i = stack.back();
      stack.pop_back();
      ++out.Visited;
      if (cull && in.Outside(&d.SubtreeCenter[3 * i], d.SubtreeRadius[i]))
      {
        ++out.Culled;
        continue;
      }
      if (stops(i))
      {
        if (cull && in.Outside(&d.Center[3 * i], this->CullRadiusFactor * d.Radius[i]))
        {
          ++out.Culled;
        }
        else
        {
          out.Cut.push_back(static_cast<unsigned int>(i));
        }
        continue;
      }
      // Reverse push: children are popped in id order.
      for (vtkIdType k = d.ChildCount[i] - 1; k >= 0; --k)
      {
        stack.push_back(d.FirstChild[i] + k);
      }
    }
  };

  const vtkIdType n = static_cast<vtkIdType>(d.Radius.size());
  if (n < ParallelWalkThreshold)
  {
    Result all;
    for (vtkIdType root : d.Roots)
    {
      walk(root, all);
    }
    this->Cut = std::move(all.Cut);
    this->NumberOfCulledNodes = all.Culled;
    this->NumberOfVisitedNodes = all.Visited;
    return static_cast<vtkIdType>(this->Cut.size());
  }

  // Parallel: expand breadth first to a frontier of subtrees (nodes that stop or are culled
  // on the way are handled as singleton subtrees, keeping the tree order), then walk the
  // frontier's subtrees on all threads and concatenate in frontier order.
  std::vector<vtkIdType> frontier(d.Roots.begin(), d.Roots.end());
  while (frontier.size() < FrontierSize)
  {
    std::vector<vtkIdType> next;
    bool expanded = false;
    for (vtkIdType i : frontier)
    {
      const bool culled = cull && in.Outside(&d.SubtreeCenter[3 * i], d.SubtreeRadius[i]);
      if (culled || stops(i))
      {
        next.push_back(i);
        continue;
      }
      expanded = true;
      ++this->NumberOfVisitedNodes;
      for (vtkIdType k = 0; k < d.ChildCount[i]; ++k)
      {
        next.push_back(d.FirstChild[i] + k);
      }
    }
    frontier.swap(next);
    if (!expanded)
    {
      break;
    }
  }
  std::vector<Result> results(frontier.size());
  vtkSMPTools::For(0,
    static_cast<vtkIdType>(frontier.size()),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType f = b; f < e; ++f)
      {
        walk(frontier[f], results[f]);
      }
    });
  size_t total = 0;
  for (const Result& r : results)
  {
    total += r.Cut.size();
  }
  this->Cut.reserve(total);
  for (const Result& r : results)
  {
    this->Cut.insert(this->Cut.end(), r.Cut.begin(), r.Cut.end());
    this->NumberOfCulledNodes += r.Culled;
    this->NumberOfVisitedNodes += r.Visited;
  }
  return static_cast<vtkIdType>(this->Cut.size());
}

//------------------------------------------------------------------------------
void vtkSLIMTreeCut::GetCutIds(vtkIdList* ids) const
{
  ids->SetNumberOfIds(static_cast<vtkIdType>(this->Cut.size()));
  for (size_t i = 0; i < this->Cut.size(); ++i)
  {
    ids->SetId(static_cast<vtkIdType>(i), this->Cut[i]);
  }
}

//------------------------------------------------------------------------------
void vtkSLIMTreeCut::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* modes[] = {
    "Leaves", "Level", "ErrorThreshold", "ScreenRadius", "ScreenError"
  };
  os << indent << "Mode: " << modes[this->Mode] << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "ErrorThreshold: " << this->ErrorThreshold << "\n";
  os << indent << "PixelThreshold: " << this->PixelThreshold << "\n";
  os << indent << "ErrorPixelThreshold: " << this->ErrorPixelThreshold << "\n";
  os << indent << "ThresholdScale: " << this->Internals->ThresholdScale << "\n";
  os << indent << "FrustumCulling: " << (this->FrustumCulling ? "On" : "Off") << "\n";
  os << indent << "CullRadiusFactor: " << this->CullRadiusFactor << "\n";
  os << indent << "View: " << (this->Internals->HasView ? "set" : "none") << "\n";
  os << indent << "Cut: " << this->Cut.size() << " nodes, " << this->NumberOfCulledNodes
     << " culled, " << this->NumberOfVisitedNodes << " visited\n";
}
