// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMRayCaster.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSLIMBlendAccumulator.h"
#include "vtkSLIMImplicitFunction.h"
#include "vtkSLIMPhongShading.h"
#include "vtkSLIMQuadric.h"
#include "vtkSLIMSupportIndex.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkSLIMRayCaster);
vtkCxxSetObjectMacro(vtkSLIMRayCaster, Camera, vtkCamera);
vtkCxxSetObjectMacro(vtkSLIMRayCaster, Renderer, vtkRenderer);
vtkCxxSetObjectMacro(vtkSLIMRayCaster, Property, vtkProperty);

namespace
{
inline unsigned char ToByte(double c)
{
  // GL's conversion of a clamped float to an 8-bit normalized integer: round(c * 255).
  return static_cast<unsigned char>(std::floor(std::min(1.0, std::max(0.0, c)) * 255.0 + 0.5));
}

constexpr double Infinity = std::numeric_limits<double>::infinity();
using Terms = vtkSLIMBlendAccumulator::Terms;
using NodeIndex = vtkSLIMSupportIndex::Index;

/// A support crossed by a ray, and its node polynomial on the ray: Q0 t^2 + Q1 t + Q2.
struct RaySupport
{
  double T0;      ///< entry into the blend sphere
  double T1;      ///< exit
  double Q[3][3]; ///< the ray polynomial of each function (sharp nodes: up to three)
  int Count;      ///< functions of the node (1, or 2-3 for sharp nodes)
  NodeIndex Node; ///< index in vtkSLIMSupportIndex::GetNodes()
};

/// Per-thread scratch storage of IntersectRay(): reused, so that no ray allocates.
struct RayWorkspace
{
  std::vector<RaySupport> Supports;
  std::vector<unsigned int> Active;
  std::vector<int> Stack;
};

struct RayHit
{
  double T = 0.0; ///< ray parameter of the hit
  double Position[3] = { 0, 0, 0 };
  double Gradient[3] = { 0, 0, 0 }; ///< blended gradient at the hit (not normalized)
  double WeightSum = 0.0;
  int NumberOfEvaluations = 0; ///< evaluations of F spent on this ray
};

/**
 * First zero crossing of F (the blend of the nodes in `index`) along origin + t direction
 * (direction of unit length) for t in [tMin, tMax]. The ray is clipped to the union of the
 * support spheres; each interval of that union is marched with a step of stepFactor times
 * the smallest support radius R among the supports containing the current point (never
 * across the entry of a new support). On a step, F is a weighted mean of the node
 * quadratics q_i(t) of the supports that meet it, so min q_i > 0 (or max q_i < 0) over
 * the step, computed exactly, proves that F keeps its sign there and the step is skipped
 * without evaluating F. Otherwise F is evaluated at the ends; a sign change is narrowed by
 * bisection toward the first crossing, and a step without one is split (to 1/16 of a
 * step) where the bounds allow a hidden pair of crossings, so grazing rays and thin
 * features are not stepped over. The bracket is refined by the Illinois variant of
 * regula falsi until it is shorter than tolerance. With plusToMinusOnly only crossings
 * from F > 0 to F <= 0 (entering the solid) count. Samples never straddle a gap between
 * supports, so there are no false hits where the weight sum is 0. Returns whether a hit
 * was found. Thread safe (the index is const).
 */
bool IntersectRay(const vtkSLIMSupportIndex& index,
  const double origin[3],
  const double direction[3],
  double tMin,
  double tMax,
  double stepFactor,
  double tolerance,
  bool plusToMinusOnly,
  RayWorkspace& ws,
  RayHit& hit)
{
  const std::vector<vtkSLIMBlendNode>& nodes = index.GetNodes();
  hit.NumberOfEvaluations = 0;
  if (nodes.empty() || !(tMax > tMin) || !(stepFactor > 0.0))
  {
    return false;
  }
  const double* o = origin;
  const double* dir = direction;

  // PASS 1: the supports the ray crosses, clipped to [tMin, tMax], in entry order, each
  // with its node polynomial restricted to the ray.
  ws.Supports.clear();
  index.ForEachSphereOnRay(o,
    dir,
    tMin,
    tMax,
    ws.Stack,
    [&](NodeIndex idx, double t0, double t1, const double oc[3])
    {
      RaySupport s;
      s.T0 = t0;
      s.T1 = t1;
      s.Node = idx;
      // A sharp node's min/max lies within the range of its functions on the ray.
      const vtkSLIMBlendNode& node = nodes[idx];
      s.Count = node.Sharp ? vtkSLIMSharp::Count(static_cast<int>(node.Sharp[0])) : 1;
      for (int f = 0; f < s.Count; ++f)
      {
        const double* a = vtkSLIMSharp::Function(node.A, node.Sharp ? node.Sharp + 1 : nullptr, f);
        vtkSLIMQuadric::RayPolynomial(a, oc, dir, s.Q[f][0], s.Q[f][1], s.Q[f][2]);
      }
      ws.Supports.push_back(s);
    });
  if (ws.Supports.empty())
  {
    return false;
  }
  std::sort(ws.Supports.begin(),
    ws.Supports.end(),
    [](const RaySupport& a, const RaySupport& b)
    { return a.T0 < b.T0 || (a.T0 == b.T0 && a.Node < b.Node); });

  const std::vector<RaySupport>& S = ws.Supports;
  std::vector<unsigned int>& active = ws.Active;
  // F on the ray from the active supports, which include every support that meets the
  // current step. NaN where no support contains the point (cannot happen inside an
  // interval of the union, but keeps a rounding corner from faking a crossing).
  auto eval = [&](double t, double& w, double* grad) -> double
  {
    ++hit.NumberOfEvaluations;
    const double x[3] = { o[0] + t * dir[0], o[1] + t * dir[1], o[2] + t * dir[2] };
    vtkSLIMBlendAccumulator acc;
    if (grad)
    {
      for (unsigned int a : active)
      {
        acc.Add<Terms::Blended>(nodes[S[a].Node], x);
      }
      if (acc.Inside())
      {
        acc.BlendedGradient(grad);
      }
      else
      {
        grad[0] = grad[1] = grad[2] = 0.0;
      }
    }
    else
    {
      for (unsigned int a : active)
      {
        acc.Add<Terms::Value>(nodes[S[a].Node], x);
      }
    }
    w = acc.W;
    return acc.Inside() ? acc.Value() : std::numeric_limits<double>::quiet_NaN();
  };
  auto value = [&](double t)
  {
    double w;
    return eval(t, w, nullptr);
  };
  // Range of the node quadratics over [a, b] (each over its part of it): F, their
  // weighted mean, lies in [lo, hi].
  auto bound = [&](double a, double b, double& lo, double& hi)
  {
    lo = Infinity;
    hi = -Infinity;
    for (unsigned int k : active)
    {
      const RaySupport& s = S[k];
      const double a1 = std::max(a, s.T0), b1 = std::min(b, s.T1);
      if (!(b1 > a1))
      {
        continue;
      }
      for (int f = 0; f < s.Count; ++f)
      {
        const double* Q = s.Q[f];
        auto q = [Q](double t) { return (Q[0] * t + Q[1]) * t + Q[2]; };
        const double qa = q(a1), qb = q(b1);
        lo = std::min(lo, std::min(qa, qb));
        hi = std::max(hi, std::max(qa, qb));
        if (Q[0] != 0.0)
        {
          const double tv = -0.5 * Q[1] / Q[0];
          if (tv > a1 && tv < b1)
          {
            const double qv = q(tv);
            lo = std::min(lo, qv);
            hi = std::max(hi, qv);
          }
        }
      }
    }
  };
  auto crosses = [plusToMinusOnly](double f0, double f1)
  { return (f0 > 0.0 && f1 <= 0.0) || (!plusToMinusOnly && f0 < 0.0 && f1 >= 0.0); };
  // Bracket of the first crossing in [a, b] with known end values, or false. A sign
  // change is narrowed toward its first half; without one, both halves are searched
  // where the bounds allow a hidden pair, down to `depth` levels.
  struct Bracket
  {
    double A, FA, B, FB;
  };
  // (a generic lambda that receives itself: recursion without std::function's allocation)
  auto search =
    [&](auto& self, double a, double fa, double b, double fb, int depth, Bracket& out) -> bool
  {
    double lo, hi;
    bound(a, b, lo, hi);
    if (lo > 0.0 || hi < 0.0)
    {
      return false;
    }
    const bool change = crosses(fa, fb);
    if (depth == 0 || b - a <= tolerance)
    {
      out = Bracket{ a, fa, b, fb };
      return change;
    }
    const double m = 0.5 * (a + b);
    const double fm = value(m);
    if (change && crosses(fa, fm))
    {
      if (!self(self, a, fa, m, fm, depth - 1, out))
      {
        out = Bracket{ a, fa, m, fm };
      }
      return true;
    }
    if (self(self, a, fa, m, fm, depth - 1, out))
    {
      return true; // a pair of crossings hidden in the first half
    }
    if (self(self, m, fm, b, fb, depth - 1, out))
    {
      return true;
    }
    if (change)
    {
      out = Bracket{ m, fm, b, fb }; // F(m) has the sign of F(a): the change is in [m, b]
      return true;
    }
    return false;
  };
  constexpr int SplitDepth = 4; // steps are split down to 1/16

  const size_t n = S.size();
  size_t next = 0;
  double segEnd = -Infinity;
  auto admit = [&](double t)
  {
    while (next < n && S[next].T0 <= t)
    {
      active.push_back(static_cast<unsigned int>(next));
      segEnd = std::max(segEnd, S[next].T1);
      ++next;
    }
  };
  // Drop the supports that end at or before t; return the smallest R of the others.
  auto prune = [&](double t)
  {
    double rMin = Infinity;
    size_t keep = 0;
    for (size_t k = 0; k < active.size(); ++k)
    {
      const RaySupport& s = S[active[k]];
      if (s.T1 > t)
      {
        active[keep++] = active[k];
        rMin = std::min(rMin, index.GetRadius(s.Node));
      }
    }
    active.resize(keep);
    return rMin;
  };

  while (next < n)
  {
    // A new interval of the union of supports starts at S[next].T0.
    active.clear();
    segEnd = -Infinity;
    double tPrev = S[next].T0 + 1e-6 * (S[next].T1 - S[next].T0);
    admit(tPrev);
    double rPrev = prune(tPrev);
    double fPrev = 0.0;
    bool known = false; // whether fPrev holds F(tPrev)
    while (tPrev < segEnd)
    {
      const double h = stepFactor * (rPrev < Infinity ? rPrev : (segEnd - tPrev));
      double tNext = tPrev + h;
      bool last = false;
      if (next < n && S[next].T0 < std::min(tNext, segEnd))
      {
        tNext = std::max(S[next].T0, tPrev + 1e-9 * h); // do not step over a new support
      }
      else if (tNext >= segEnd)
      {
        tNext = segEnd - 1e-6 * (segEnd - tPrev); // the last sample of this interval
        last = true;
      }
      if (!(tNext > tPrev))
      {
        break;
      }
      admit(tNext);
      double lo, hi;
      bound(tPrev, tNext, lo, hi);
      if (lo > 0.0 || hi < 0.0)
      {
        // F keeps one sign on the step: nothing to find, nothing to evaluate.
        known = false;
        fPrev = lo > 0.0 ? 1.0 : -1.0;
      }
      else
      {
        if (!known)
        {
          fPrev = value(tPrev);
        }
        const double fNext = value(tNext);
        Bracket br;
        if (search(search, tPrev, fPrev, tNext, fNext, SplitDepth, br))
        {
          // Illinois regula falsi on the bracket; F is continuous there (every point lies
          // inside an open support ball, so the weight sum is positive).
          double a = br.A, fa = br.FA, b = br.B, fb = br.FB;
          double t = b;
          double ft = fb;
          int side = 0;
          for (int iter = 0; iter < 200 && ft != 0.0 && (b - a) > tolerance; ++iter)
          {
            double c = (fa * b - fb * a) / (fa - fb);
            if (!(c > a && c < b))
            {
              c = 0.5 * (a + b);
            }
            const double fc = value(c);
            if (std::isnan(fc))
            {
              break;
            }
            t = c;
            ft = fc;
            if (fc == 0.0)
            {
              break;
            }
            if ((fc > 0.0) == (fb > 0.0))
            {
              b = c;
              fb = fc;
              if (side == -1)
              {
                fa *= 0.5;
              }
              side = -1;
            }
            else
            {
              a = c;
              fa = fc;
              if (side == 1)
              {
                fb *= 0.5;
              }
              side = 1;
            }
          }
          if (ft != 0.0 && (b - a) <= tolerance)
          {
            t = 0.5 * (a + b);
          }
          double w;
          eval(t, w, hit.Gradient);
          hit.T = t;
          hit.WeightSum = w;
          for (int k = 0; k < 3; ++k)
          {
            hit.Position[k] = o[k] + t * dir[k];
          }
          return true;
        }
        fPrev = fNext;
        known = true;
      }
      if (last)
      {
        break;
      }
      tPrev = tNext;
      rPrev = prune(tPrev);
    }
    // Continue with the next interval of the union.
    while (next < n && S[next].T0 < segEnd)
    {
      ++next;
    }
  }
  return false;
}
} // namespace

//------------------------------------------------------------------------------
vtkSLIMRayCaster::vtkSLIMRayCaster()
{
  this->ImplicitFunction = vtkSLIMImplicitFunction::New();
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkSLIMRayCaster::~vtkSLIMRayCaster()
{
  this->SetCamera(nullptr);
  this->SetRenderer(nullptr);
  this->SetProperty(nullptr);
  if (this->ImplicitFunction)
  {
    this->ImplicitFunction->Delete();
  }
}

//------------------------------------------------------------------------------
void vtkSLIMRayCaster::SetImplicitFunction(vtkSLIMImplicitFunction* f)
{
  if (!f)
  {
    vtkErrorMacro(
      "SetImplicitFunction: the implicit function cannot be null; kept the current one");
    return;
  }
  if (f == this->ImplicitFunction)
  {
    return;
  }
  f->Register(this);
  this->ImplicitFunction->UnRegister(this);
  this->ImplicitFunction = f;
  this->Modified();
}

//------------------------------------------------------------------------------
vtkProperty* vtkSLIMRayCaster::GetProperty()
{
  if (!this->Property)
  {
    this->Property = vtkProperty::New();
  }
  return this->Property;
}

//------------------------------------------------------------------------------
void vtkSLIMRayCaster::SetNodeSelection(int mode)
{
  this->ImplicitFunction->SetNodeSelection(mode);
}
int vtkSLIMRayCaster::GetNodeSelection()
{
  return this->ImplicitFunction->GetNodeSelection();
}
void vtkSLIMRayCaster::SetLevel(int level)
{
  this->ImplicitFunction->SetLevel(level);
}
int vtkSLIMRayCaster::GetLevel()
{
  return this->ImplicitFunction->GetLevel();
}
void vtkSLIMRayCaster::SetErrorThreshold(double threshold)
{
  this->ImplicitFunction->SetErrorThreshold(threshold);
}
double vtkSLIMRayCaster::GetErrorThreshold()
{
  return this->ImplicitFunction->GetErrorThreshold();
}
void vtkSLIMRayCaster::SetNodeIds(vtkIdList* ids)
{
  this->ImplicitFunction->SetNodeIds(ids);
}
void vtkSLIMRayCaster::SetBlendRadiusFactor(double factor)
{
  this->ImplicitFunction->SetBlendRadiusFactor(factor);
}
double vtkSLIMRayCaster::GetBlendRadiusFactor()
{
  return this->ImplicitFunction->GetBlendRadiusFactor();
}

//------------------------------------------------------------------------------
vtkMTimeType vtkSLIMRayCaster::GetMTime()
{
  vtkMTimeType t = std::max(this->Superclass::GetMTime(), this->ImplicitFunction->GetMTime());
  for (vtkObject* o : { static_cast<vtkObject*>(this->Camera),
         static_cast<vtkObject*>(this->Property),
         static_cast<vtkObject*>(this->Renderer) })
  {
    if (o)
    {
      t = std::max(t, o->GetMTime());
    }
  }
  if (this->Renderer)
  {
    vtkLightCollection* lights = this->Renderer->GetLights();
    t = std::max(t, lights->GetMTime());
    vtkCollectionSimpleIterator it;
    lights->InitTraversal(it);
    while (vtkLight* l = lights->GetNextLight(it))
    {
      t = std::max(t, l->GetMTime());
    }
    if (!this->Camera && this->Renderer->GetActiveCamera())
    {
      t = std::max(t, this->Renderer->GetActiveCamera()->GetMTime());
    }
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkSLIMRayCaster::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkSLIMRayCaster::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int w = std::max(1, this->ImageSize[0]);
  const int h = std::max(1, this->ImageSize[1]);
  const int extent[6] = { 0, w - 1, 0, h - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double spacing[3] = { 1, 1, 1 }, origin[3] = { 0, 0, 0 };
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 3);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSLIMRayCaster::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  this->LastNumberOfHits = 0;
  this->LastNumberOfEvaluations = 0;
  vtkPolyData* tree = vtkPolyData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  const int w = std::max(1, this->ImageSize[0]);
  const int h = std::max(1, this->ImageSize[1]);
  const vtkIdType numPixels = static_cast<vtkIdType>(w) * h;

  // PASS 1: the image with no hit.
  output->SetExtent(0, w - 1, 0, h - 1, 0, 0);
  output->SetSpacing(1, 1, 1);
  output->SetOrigin(0, 0, 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  vtkNew<vtkFloatArray> depth;
  depth->SetName("Depth");
  depth->SetNumberOfTuples(numPixels);
  depth->FillValue(nan);
  vtkNew<vtkFloatArray> position;
  position->SetName("Position");
  position->SetNumberOfComponents(3);
  position->SetNumberOfTuples(numPixels);
  position->FillValue(nan);
  vtkNew<vtkFloatArray> normal;
  normal->SetName("Normal");
  normal->SetNumberOfComponents(3);
  normal->SetNumberOfTuples(numPixels);
  normal->FillValue(0.0f);
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetName("Mask");
  mask->SetNumberOfTuples(numPixels);
  mask->FillValue(0);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(numPixels);
  double background[3] = { this->Background[0], this->Background[1], this->Background[2] };
  if (this->Renderer)
  {
    this->Renderer->GetBackground(background);
  }
  const unsigned char bg[3] = {
    ToByte(background[0]), ToByte(background[1]), ToByte(background[2])
  };
  for (int c = 0; c < 3; ++c)
  {
    colors->FillComponent(c, bg[c]);
  }
  vtkPointData* pd = output->GetPointData();
  pd->Initialize();
  pd->SetScalars(colors);
  pd->AddArray(depth);
  pd->AddArray(position);
  pd->AddArray(normal);
  pd->AddArray(mask);

  if (!tree)
  {
    vtkErrorMacro("No input SLIM tree");
    return 1;
  }
  vtkSLIMImplicitFunction* f = this->ImplicitFunction;
  f->SetTree(tree);
  f->BuildIndex();
  double bounds[6];
  if (!f->GetSupportBounds(bounds))
  {
    vtkErrorMacro("No node of the input tree is selected (empty or invalid tree): nothing to cast");
    return 1;
  }
  const double diag = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));

  // PASS 2: camera matrices.
  vtkSmartPointer<vtkCamera> camera = this->Camera;
  if (!camera && this->Renderer)
  {
    camera = this->Renderer->GetActiveCamera();
  }
  if (!camera)
  {
    // Frame the supports from +z, as vtkRenderer::ResetCamera does with a 30 degree angle.
    camera = vtkSmartPointer<vtkCamera>::New();
    const double centre[3] = {
      0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])
    };
    const double radius = 0.5 * diag;
    const double distance = radius / std::sin(vtkMath::RadiansFromDegrees(15.0));
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0], centre[1], centre[2] + distance);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(30.0);
    camera->SetClippingRange(
      std::max(1e-3 * radius, distance - 1.01 * radius), distance + 1.01 * radius);
  }
  const double aspect = static_cast<double>(w) / h;
  vtkNew<vtkMatrix4x4> inverse;
  inverse->DeepCopy(camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  if (inverse->Determinant() == 0.0)
  {
    vtkErrorMacro("The camera's projection is degenerate");
    return 1;
  }
  inverse->Invert();
  const bool parallel = camera->GetParallelProjection() != 0;
  double eye[3];
  camera->GetPosition(eye);
  vtkMatrix4x4* mv = camera->GetModelViewTransformMatrix();
  // Normal matrix: inverse transpose of the model-view's 3x3 (vtkOpenGLCamera).
  double normalMatrix[3][3];
  {
    double a[3][3];
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        a[r][c] = mv->GetElement(r, c);
      }
    }
    double inv[3][3];
    vtkMath::Invert3x3(a, inv);
    vtkMath::Transpose3x3(inv, normalMatrix);
  }

  // PASS 3: lights and material.
  vtkSLIMPhongShading shading;
  shading.Configure(this->Renderer, this->GetProperty(), camera, normalMatrix, mv);
  this->LastLightComplexity = shading.GetLightComplexity();

  // PASS 4: one ray per pixel, rows in parallel.
  const bool oriented = f->GetTreeOriented();
  const vtkSLIMSupportIndex& index = f->GetSupportIndex();
  const double tolerance = this->RelativeTolerance * diag;
  const double stepFactor = this->StepFactor;
  vtkSMPThreadLocal<RayWorkspace> workspaces;
  vtkSMPThreadLocal<vtkIdType> hits(0);
  vtkSMPThreadLocal<vtkIdType> evaluations(0);
  float* depthPtr = depth->GetPointer(0);
  float* positionPtr = position->GetPointer(0);
  float* normalPtr = normal->GetPointer(0);
  unsigned char* maskPtr = mask->GetPointer(0);
  unsigned char* colorPtr = colors->GetPointer(0);
  vtkSMPTools::For(0,
    h,
    1,
    [&](vtkIdType rowBegin, vtkIdType rowEnd)
    {
      RayWorkspace& ws = workspaces.Local();
      vtkIdType& localHits = hits.Local();
      vtkIdType& localEvals = evaluations.Local();
      RayHit hit;
      for (vtkIdType j = rowBegin; j < rowEnd; ++j)
      {
        for (int i = 0; i < w; ++i)
        {
          const double ndc[2] = { (i + 0.5) / w * 2.0 - 1.0, (j + 0.5) / h * 2.0 - 1.0 };
          double p0[4] = { ndc[0], ndc[1], -1.0, 1.0 }, p1[4] = { ndc[0], ndc[1], 1.0, 1.0 };
          double n0[4], n1[4];
          inverse->MultiplyPoint(p0, n0);
          inverse->MultiplyPoint(p1, n1);
          double origin[3], dir[3];
          for (int c = 0; c < 3; ++c)
          {
            origin[c] = n0[c] / n0[3];
            dir[c] = n1[c] / n1[3] - origin[c];
          }
          const double length = vtkMath::Normalize(dir);
          if (!(length > 0.0))
          {
            continue;
          }
          const bool found =
            IntersectRay(index, origin, dir, 0.0, length, stepFactor, tolerance, oriented, ws, hit);
          localEvals += hit.NumberOfEvaluations;
          if (!found)
          {
            continue;
          }
          ++localHits;
          const vtkIdType pixel = j * w + i;
          double nw[3] = { hit.Gradient[0], hit.Gradient[1], hit.Gradient[2] };
          if (!(vtkMath::Normalize(nw) > 0.0))
          {
            nw[0] = -dir[0];
            nw[1] = -dir[1];
            nw[2] = -dir[2];
          }
          depthPtr[pixel] = static_cast<float>(
            parallel ? hit.T : std::sqrt(vtkMath::Distance2BetweenPoints(hit.Position, eye)));
          for (int c = 0; c < 3; ++c)
          {
            positionPtr[3 * pixel + c] = static_cast<float>(hit.Position[c]);
            normalPtr[3 * pixel + c] = static_cast<float>(nw[c]);
          }
          maskPtr[pixel] = 1;
          // Two-sided lighting: the shading normal faces the eye.
          double ns[3] = { nw[0], nw[1], nw[2] };
          if (vtkMath::Dot(ns, dir) > 0.0)
          {
            ns[0] = -ns[0];
            ns[1] = -ns[1];
            ns[2] = -ns[2];
          }
          double nvc[3];
          for (int r = 0; r < 3; ++r)
          {
            nvc[r] = vtkMath::Dot(normalMatrix[r], ns);
          }
          vtkMath::Normalize(nvc);
          const double hp[4] = { hit.Position[0], hit.Position[1], hit.Position[2], 1.0 };
          double pvc[4];
          mv->MultiplyPoint(hp, pvc);
          double rgb[3];
          shading.Shade(nvc, pvc, rgb);
          for (int c = 0; c < 3; ++c)
          {
            colorPtr[3 * pixel + c] = ToByte(rgb[c]);
          }
        }
      }
    });
  for (vtkIdType n : hits)
  {
    this->LastNumberOfHits += n;
  }
  for (vtkIdType n : evaluations)
  {
    this->LastNumberOfEvaluations += n;
  }
  timer->StopTimer();
  this->LastRenderTime = timer->GetElapsedTime();
  return 1;
}

//------------------------------------------------------------------------------
void vtkSLIMRayCaster::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "Renderer: " << this->Renderer << "\n";
  os << indent << "Property: " << this->Property << "\n";
  os << indent << "Background: (" << this->Background[0] << ", " << this->Background[1] << ", "
     << this->Background[2] << ")\n";
  os << indent << "StepFactor: " << this->StepFactor << "\n";
  os << indent << "RelativeTolerance: " << this->RelativeTolerance << "\n";
  os << indent << "LastRenderTime: " << this->LastRenderTime << "\n";
  os << indent << "LastNumberOfHits: " << this->LastNumberOfHits << "\n";
  os << indent << "LastNumberOfEvaluations: " << this->LastNumberOfEvaluations << "\n";
  os << indent << "LastLightComplexity: " << this->LastLightComplexity << "\n";
  os << indent << "ImplicitFunction:\n";
  this->ImplicitFunction->PrintSelf(os, indent.GetNextIndent());
}
