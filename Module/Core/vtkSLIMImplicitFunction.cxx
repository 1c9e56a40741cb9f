// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMImplicitFunction.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkIdList.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSLIMBlendAccumulator.h"
#include "vtkSLIMPolygonizerPasses.h"
#include "vtkSLIMQuadric.h"
#include "vtkSLIMSupportIndex.h"
#include "vtkSLIMSurfaceSides.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMTreeCut.h"
#include "vtkSMPTools.h"
#include "vtkTimeStamp.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <mutex>
#include <vector>

vtkStandardNewMacro(vtkSLIMImplicitFunction);
vtkCxxSetObjectMacro(vtkSLIMImplicitFunction, Tree, vtkPolyData);
vtkCxxSetObjectMacro(vtkSLIMImplicitFunction, NodeIds, vtkIdList);

namespace
{
using Terms = vtkSLIMBlendAccumulator::Terms;
using Sides = vtkSLIMSurfaceSides;

/// Memory the side classification of OUTSIDE_CLASSIFIED may use (bytes).
constexpr double SidesBudget = 1024.0 * 1024.0 * 1024.0;

bool IsSide(int code)
{
  return code == Sides::Inside || code == Sides::Outside;
}
bool IsRing(int code)
{
  return code == Sides::RingInside || code == Sides::RingOutside;
}
/// +1 on the outside, -1 on the inside.
double SignOf(int code)
{
  return code > 0 ? 1.0 : -1.0;
}

/// Sorted unique ids, dropping those outside [0, n); returns the number dropped and the
/// first of them.
vtkIdType CleanIds(std::vector<vtkIdType>& ids, vtkIdType n, vtkIdType& firstBad)
{
  vtkIdType bad = 0;
  firstBad = -1;
  std::vector<vtkIdType> kept;
  kept.reserve(ids.size());
  for (vtkIdType id : ids)
  {
    if (id < 0 || id >= n)
    {
      if (bad++ == 0)
      {
        firstBad = id;
      }
      continue;
    }
    kept.push_back(id);
  }
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  ids.swap(kept);
  return bad;
}
} // namespace

//------------------------------------------------------------------------------
struct vtkSLIMImplicitFunction::vtkInternals
{
  std::mutex BuildMutex;
  std::atomic<vtkMTimeType> BuildTime{ 0 };
  vtkTimeStamp BuildStamp;
  vtkSLIMSupportIndex Index;
  vtkSLIMSurfaceSides Sides; ///< OUTSIDE_CLASSIFIED
};

//------------------------------------------------------------------------------
vtkSLIMImplicitFunction::vtkSLIMImplicitFunction()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkSLIMImplicitFunction::~vtkSLIMImplicitFunction()
{
  this->SetTree(nullptr);
  this->SetNodeIds(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkSLIMImplicitFunction::GetNodeSelectionAsString()
{
  switch (this->NodeSelection)
  {
    case LEVEL:
      return "Level";
    case ERROR_THRESHOLD:
      return "ErrorThreshold";
    case NODE_IDS:
      return "NodeIds";
    default:
      return "Leaves";
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkSLIMImplicitFunction::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Tree)
  {
    t = std::max(t, this->Tree->GetMTime());
  }
  if (this->NodeIds && this->NodeSelection == NODE_IDS)
  {
    t = std::max(t, this->NodeIds->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::SelectNodes(std::vector<vtkIdType>& ids)
{
  ids.clear();
  if (!this->Tree)
  {
    return;
  }
  const std::string problem = vtkSLIMTree::Check(this->Tree);
  if (!problem.empty())
  {
    vtkErrorMacro("Invalid SLIM tree, no node selected: " << problem);
    return;
  }
  const vtkIdType n = this->Tree->GetNumberOfPoints();
  switch (this->NodeSelection)
  {
    case NODE_IDS:
    {
      if (!this->NodeIds || this->NodeIds->GetNumberOfIds() == 0)
      {
        vtkWarningMacro("NodeSelection is NodeIds but no ids are set: no node selected");
        return;
      }
      ids.assign(this->NodeIds->begin(), this->NodeIds->end());
      vtkIdType firstBad = -1;
      const vtkIdType bad = CleanIds(ids, n, firstBad);
      if (bad > 0)
      {
        vtkErrorMacro(<< bad << " node id(s) outside the tree [0, " << n << ") skipped, first "
                      << firstBad);
      }
      break;
    }
    default: // LEAVES, LEVEL, ERROR_THRESHOLD: the same cuts as the renderer's.
    {
      vtkNew<vtkSLIMTreeCut> cut;
      cut->SetTree(this->Tree);
      cut->SetMode(this->NodeSelection == LEVEL    ? vtkSLIMTreeCut::LEVEL
          : this->NodeSelection == ERROR_THRESHOLD ? vtkSLIMTreeCut::ERROR_THRESHOLD
                                                   : vtkSLIMTreeCut::LEAVES);
      cut->SetLevel(std::max(this->Level, 0));
      cut->SetErrorThreshold(this->ErrorThreshold);
      cut->Update();
      ids.assign(cut->GetCut().begin(), cut->GetCut().end());
      std::sort(ids.begin(), ids.end());
      break;
    }
  }
  if (ids.size() >= static_cast<size_t>(std::numeric_limits<vtkSLIMSupportIndex::Index>::max()))
  {
    vtkErrorMacro(<< ids.size() << " selected nodes: more than this index supports");
    ids.clear();
  }
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::EnsureIndex()
{
  vtkInternals& I = *this->Internals;
  if (this->GetMTime() <= I.BuildTime.load(std::memory_order_acquire))
  {
    return;
  }
  std::lock_guard<std::mutex> lock(I.BuildMutex);
  if (this->GetMTime() <= I.BuildTime.load(std::memory_order_acquire))
  {
    return;
  }
  std::vector<vtkIdType> ids;
  this->SelectNodes(ids);
  I.Index.Build(ids, this->Tree, this->BlendRadiusFactor);
  I.Sides.Clear();
  if (this->OutsideMode == OUTSIDE_CLASSIFIED && !I.Index.GetNodes().empty())
  {
    // Built lazily from a vtkSMPTools thread (vtkSampleFunction), the trace runs on this
    // thread alone: see vtkSLIMPolygonizerPasses::SerialScope.
    const vtkSLIMPolygonizerPasses::SerialScope serial(vtkSMPTools::IsParallelScope());
    std::string error;
    const double h = vtkSLIMSurfaceSides::ChooseVoxelSize(I.Index, SidesBudget);
    if (!I.Sides.Build(I.Index, vtkSLIMTree::IsOriented(this->Tree), h, SidesBudget, error))
    {
      vtkErrorMacro("OUTSIDE_CLASSIFIED: " << error << "; F is the nearest-node mode's");
    }
  }
  I.BuildStamp.Modified();
  I.BuildTime.store(I.BuildStamp.GetMTime(), std::memory_order_release);
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::BuildIndex()
{
  this->EnsureIndex();
}

//------------------------------------------------------------------------------
vtkIdType vtkSLIMImplicitFunction::GetNumberOfSelectedNodes()
{
  this->EnsureIndex();
  return static_cast<vtkIdType>(this->Internals->Index.GetTreeIds().size());
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::GetSelectedNodeIds(vtkIdList* ids)
{
  if (!ids)
  {
    return;
  }
  this->EnsureIndex();
  std::vector<vtkIdType> sorted(this->Internals->Index.GetTreeIds());
  std::sort(sorted.begin(), sorted.end());
  ids->SetNumberOfIds(static_cast<vtkIdType>(sorted.size()));
  std::copy(sorted.begin(), sorted.end(), ids->begin());
}

//------------------------------------------------------------------------------
bool vtkSLIMImplicitFunction::GetSupportBounds(double bounds[6])
{
  this->EnsureIndex();
  const vtkSLIMSupportIndex& index = this->Internals->Index;
  std::copy(index.GetBounds(), index.GetBounds() + 6, bounds);
  return !index.GetNodes().empty();
}

//------------------------------------------------------------------------------
bool vtkSLIMImplicitFunction::GetTreeOriented()
{
  return this->Tree && vtkSLIMTree::IsOriented(this->Tree);
}

//------------------------------------------------------------------------------
double vtkSLIMImplicitFunction::GetClassificationVoxelSize()
{
  this->EnsureIndex();
  const vtkSLIMSurfaceSides& sides = this->Internals->Sides;
  return sides.IsBuilt() ? sides.GetVoxelSize() : 0.0;
}

//------------------------------------------------------------------------------
double vtkSLIMImplicitFunction::GetClassificationMemorySize()
{
  this->EnsureIndex();
  const vtkSLIMSurfaceSides& sides = this->Internals->Sides;
  return sides.IsBuilt() ? sides.GetMemorySize() : 0.0;
}

//------------------------------------------------------------------------------
int vtkSLIMImplicitFunction::SideCode(const double x[3]) const
{
  // Without a classification (another mode, or its build failed) F is the blend, and
  // the nearest node's polynomial outside the supports.
  const vtkSLIMSurfaceSides& sides = this->Internals->Sides;
  return this->OutsideMode == OUTSIDE_CLASSIFIED && sides.IsBuilt() ? sides.Find(x)
                                                                    : vtkSLIMSurfaceSides::Crossed;
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::SideValue(int code,
  const double x[3],
  double& value,
  double gradient[3]) const
{
  // The nearest node's polynomial where it has the side's sign: a contour edge between
  // a side sample and a blend sample (or two side samples, when the sampling is coarser
  // than the classification) then finds its vertex near the surface.
  this->EvaluateOutside(x, value, gradient);
  if (!(value * SignOf(code) > 0.0))
  {
    value = SignOf(code) * std::abs(this->OutsideValue);
    gradient[0] = gradient[1] = gradient[2] = 0.0;
  }
}

//------------------------------------------------------------------------------
bool vtkSLIMImplicitFunction::OffBlend(int code,
  const double x[3],
  const vtkSLIMBlendAccumulator& acc,
  double& value,
  double gradient[3]) const
{
  if (acc.Inside())
  {
    value = acc.Value();
    if (!IsRing(code) || value * SignOf(code) > 0.0)
    {
      return false;
    }
  }
  if (code != Sides::Crossed)
  {
    this->SideValue(code, x, value, gradient);
  }
  else
  {
    this->EvaluateOutside(x, value, gradient);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkSLIMImplicitFunction::Evaluate(const double x[3],
  double& value,
  double blendedGradient[3],
  double& weightSum) const
{
  weightSum = 0.0;
  const int code = this->SideCode(x);
  vtkSLIMBlendAccumulator acc;
  if (!IsSide(code))
  {
    this->Internals->Index.Accumulate<Terms::Blended>(x, acc);
  }
  if (this->OffBlend(code, x, acc, value, blendedGradient))
  {
    return false;
  }
  weightSum = acc.W;
  acc.BlendedGradient(blendedGradient);
  return true;
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::EvaluateOutside(const double x[3],
  double& value,
  double gradient[3]) const
{
  const vtkSLIMSupportIndex& index = this->Internals->Index;
  // OUTSIDE_CLASSIFIED comes here only in crossed cells (or when the classification
  // failed): there the polygonizer also extrapolates the nearest node's polynomial.
  const vtkSLIMSupportIndex::Index j =
    this->OutsideMode != OUTSIDE_CONSTANT ? index.FindNearest(x) : vtkSLIMSupportIndex::NoNode;
  if (j == vtkSLIMSupportIndex::NoNode)
  {
    value = this->OutsideValue;
    gradient[0] = gradient[1] = gradient[2] = 0.0;
    return;
  }
  const vtkSLIMBlendNode& sp = index.GetNodes()[j];
  const double y[3] = { x[0] - sp.C[0], x[1] - sp.C[1], x[2] - sp.C[2] };
  if (sp.Sharp)
  {
    value = vtkSLIMSharp::EvaluateWithGradient(
      static_cast<int>(sp.Sharp[0]), sp.A, sp.Sharp + 1, y, gradient);
    return;
  }
  value = vtkSLIMQuadric::Evaluate(sp.A, y);
  vtkSLIMQuadric::Gradient(sp.A, y, gradient);
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::EvaluateWithGradient(const double x[3],
  double& value,
  double gradient[3]) const
{
  const int code = this->SideCode(x);
  vtkSLIMBlendAccumulator acc;
  if (!IsSide(code))
  {
    this->Internals->Index.Accumulate<Terms::Exact>(x, acc);
  }
  if (!this->OffBlend(code, x, acc, value, gradient))
  {
    acc.ExactGradient(value, gradient);
  }
}

//------------------------------------------------------------------------------
double vtkSLIMImplicitFunction::EvaluateFunction(double x[3])
{
  this->EnsureIndex();
  const int code = this->SideCode(x);
  vtkSLIMBlendAccumulator acc;
  if (!IsSide(code))
  {
    this->Internals->Index.Accumulate<Terms::Value>(x, acc);
  }
  double value, g[3];
  this->OffBlend(code, x, acc, value, g);
  return value;
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::EvaluateGradient(double x[3], double g[3])
{
  this->EnsureIndex();
  double value;
  this->EvaluateWithGradient(x, value, g);
}

namespace
{
struct BatchWorker
{
  template<typename InArray, typename OutArray>
  void operator()(InArray* input, OutArray* output, const vtkSLIMImplicitFunction* self) const
  {
    const vtkIdType n = input->GetNumberOfTuples();
    vtkSMPTools::For(0,
      n,
      [&](vtkIdType begin, vtkIdType end)
      {
        const auto in = vtk::DataArrayTupleRange<3>(input, begin, end);
        auto out = vtk::DataArrayValueRange<1>(output, begin, end);
        auto o = out.begin();
        for (const auto tuple : in)
        {
          const double x[3] = { static_cast<double>(tuple[0]),
            static_cast<double>(tuple[1]),
            static_cast<double>(tuple[2]) };
          double value, g[3], w;
          self->Evaluate(x, value, g, w);
          *o++ = value;
        }
      });
  }
};
} // namespace

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::EvaluateFunction(vtkDataArray* input, vtkDataArray* output)
{
  if (!input || !output)
  {
    vtkErrorMacro("EvaluateFunction: null input or output array");
    return;
  }
  if (input->GetNumberOfComponents() != 3)
  {
    vtkErrorMacro("EvaluateFunction: the input has " << input->GetNumberOfComponents()
                                                     << " components, expected 3");
    return;
  }
  this->EnsureIndex();
  output->SetNumberOfComponents(1);
  output->SetNumberOfTuples(input->GetNumberOfTuples());
  BatchWorker worker;
  using Dispatcher =
    vtkArrayDispatch::Dispatch2ByValueType<vtkArrayDispatch::Reals, vtkArrayDispatch::Reals>;
  if (!Dispatcher::Execute(input, output, worker, this))
  {
    worker(input, output, this);
  }
}

//------------------------------------------------------------------------------
const vtkSLIMSupportIndex& vtkSLIMImplicitFunction::GetSupportIndex() const
{
  return this->Internals->Index;
}

//------------------------------------------------------------------------------
void vtkSLIMImplicitFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tree: " << this->Tree << "\n";
  os << indent << "NodeSelection: " << this->GetNodeSelectionAsString() << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "ErrorThreshold: " << this->ErrorThreshold << "\n";
  os << indent << "NodeIds: " << this->NodeIds;
  if (this->NodeIds)
  {
    os << " (" << this->NodeIds->GetNumberOfIds() << " ids)";
  }
  os << "\n";
  os << indent << "BlendRadiusFactor: " << this->BlendRadiusFactor << "\n";
  os << indent << "OutsideMode: "
     << (this->OutsideMode == OUTSIDE_CONSTANT
            ? "Constant"
            : (this->OutsideMode == OUTSIDE_CLASSIFIED ? "Classified" : "NearestNode"))
     << "\n";
  os << indent << "OutsideValue: " << this->OutsideValue << "\n";
  const vtkInternals& I = *this->Internals;
  os << indent << "Index: " << I.Index.GetTreeIds().size() << " selected nodes, "
     << I.Index.GetNumberOfRadiusClasses() << " radius classes, " << I.Index.GetNumberOfBVHNodes()
     << " BVH nodes" << (I.BuildTime.load() ? "" : " (not built)") << "\n";
  if (I.Sides.IsBuilt())
  {
    os << indent << "Classification: voxel " << I.Sides.GetVoxelSize() << ", "
       << I.Sides.GetNumberOfCrossedCells() << " crossed cells, " << I.Sides.GetNumberOfBandBlocks()
       << " band blocks, " << I.Sides.GetMemorySize() << " bytes\n";
  }
}
