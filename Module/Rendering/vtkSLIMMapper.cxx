// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
//
// The mapper's frame, after Kanai et al. (2006): RenderPieceDraw computes the frame's
// geometry (vtkSLIMFrameGeometry) and cut (vtkSLIMTreeCut), then runs the passes, each in
// a method of its own and a fragment shader of its own:
//   1. RenderNearestHitPass  glsl/vtkSLIMNearestHitFS.glsl   into HIT (vtkSLIMRenderTargets)
//   2. RenderBlendPass       glsl/vtkSLIMBlendFS.glsl        into the ACCUM_* targets
//      RenderPeelPass        glsl/vtkSLIMRefineFS.glsl       (function blend: passes 1 and 2
//                            and vtkSLIMNearestHitFS (SLIM_PEEL), again behind rejected hits)
//      RenderRefinePass      glsl/vtkSLIMRefineFS.glsl       (function blend, optional)
//   3. RenderResolvePass     glsl/vtkSLIMResolve*.glsl       into the bound framebuffer
// Passes 1 and 2 draw every node of the cut as a billboard (glsl/vtkSLIMBillboardVS.glsl,
// and glsl/vtkSLIMBillboardGS.glsl for nodes too large for a point sprite).
//
// Why this file is longer than the project's 900 lines: it is one class, the
// vtkOpenGLPolyDataMapper subclass, and holds only what must be its methods: the pipeline
// and buffer overrides, the shader-variant and uniform overrides that the base calls back
// (a program per pass: nine helpers, and for trees with sharp nodes a sharp twin of each
// billboard helper that draws the sharp nodes), the passes and the frame that orders them.
// Every part that stands alone is a class of its own: vtkSLIMFrameGeometry (matrices, rays,
// bounds; pure math), vtkSLIMRenderTargets (textures and FBOs), vtkSLIMNodeBuffers (node
// arrays, VBOs, level texture), vtkSLIMDrawnNodes (the cut or ids, index upload),
// vtkSLIMShaderSources (the GLSL programs), vtkSLIMPeelMask (where the peels draw),
// vtkSLIMColorTable, vtkSLIMSurfaceBuffers (the surface read back) and vtkSLIMPassTimers
// (GPU timing).
#include "vtkSLIMMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkHardwareSelector.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkLODProp3D.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLIndexBufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSLIMColorTable.h"
#include "vtkSLIMDrawnNodes.h"
#include "vtkSLIMFrameGeometry.h"
#include "vtkSLIMNodeBuffers.h"
#include "vtkSLIMPassTimers.h"
#include "vtkSLIMPeelMask.h"
#include "vtkSLIMRenderTargets.h"
#include "vtkSLIMShaderSources.h"
#include "vtkSLIMSurfaceBuffers.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMTreeCut.h"
#include "vtkScalarsToColors.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

vtkStandardNewMacro(vtkSLIMMapper);

namespace
{
// Upload `m` so that GLSL sees `m` (vtkShaderProgram copies rows into a column-major
// uniform, i.e. uploads the transpose).
void SetMatrix(vtkShaderProgram* program, const char* name, const vtkMatrix4x4* m)
{
  vtkNew<vtkMatrix4x4> t;
  vtkMatrix4x4::Transpose(m, t);
  program->SetUniformMatrix(name, t);
}

void SetMatrix(vtkShaderProgram* program, const char* name, vtkMatrix3x3* m)
{
  vtkNew<vtkMatrix3x3> t;
  vtkMatrix3x3::Transpose(m, t);
  program->SetUniformMatrix(name, t);
}

void SetMatrix(vtkShaderProgram* program, const char* name, const double m[3][3])
{
  vtkNew<vtkMatrix3x3> t;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      t->SetElement(c, r, m[r][c]);
    }
  }
  program->SetUniformMatrix(name, t);
}

const float Zero[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
// Function blend: how many times pass 1 and the blend run again behind the hits that the
// blend rejected (RenderPeelPass), and how far behind each rejected hit the next ray
// starts, x its reach (ProximityFactor times the nodes' weighted support radius).
// Measured on pai and fitted scans (docs/accuracy.md).
constexpr int FunctionBlendPeels = 2;
constexpr float FunctionBlendPeelStep = 0.5f;
// Where the rejected hit lies inside the blended surface (the sum of the node polynomials
// negative there), the surface is in front of it: a peel instead takes the point this
// many reaches in front as the hit and blends there (pai's grazing rays along its
// silhouettes; 0.25 measured best among 0.1-1, docs/accuracy.md).
constexpr float FunctionBlendInsideStep = 0.25f;
// The blend of hits' gate (HitsBlendGate): its peels, and the step behind a rejected hit,
// x the reach of the node hit (ProximityFactor times its support radius).
constexpr int HitsBlendPeels = 2;
constexpr float HitsBlendPeelStep = 0.5f;
} // namespace

//------------------------------------------------------------------------------
struct vtkSLIMMapper::vtkInternals
{
  // Passes 1 and 2 draw each node as a point sprite (NearestHitBO, BlendBO) or, when its
  // square would exceed the largest point size, as a quad (the *QuadBO programs).
  vtkOpenGLHelper NearestHitBO;                    // pass 1
  vtkOpenGLHelper NearestHitQuadBO;                // pass 1, large nodes
  vtkOpenGLHelper PeelBO;                          // pass 1 of the function blend's peel
  vtkOpenGLHelper PeelQuadBO;                      // the same, large nodes
  vtkOpenGLHelper BlendBO;                         // pass 2
  vtkOpenGLHelper BlendQuadBO;                     // pass 2, large nodes
  vtkOpenGLHelper PeelBlendBO;                     // pass 2 of the peel (culled, SLIM_PEEL_CULL)
  vtkOpenGLHelper PeelBlendQuadBO;                 // the same, large nodes
  vtkOpenGLHelper ResolveBO;                       // pass 3
  std::unique_ptr<vtkOpenGLQuadHelper> RefineQuad; // refinement (function blend)
  // Trees with sharp nodes: the eight billboard helpers above draw the smooth nodes with the
  // smooth programs, these the sharp nodes with the SLIM_SHARP programs, in the same order
  // (SplitSharpNodes off: the helpers above draw every node with the sharp programs).
  vtkOpenGLHelper SharpBOs[8];

  // The billboard helper `bo` is, or draws the sharp nodes of, Billboards()[k].
  std::vector<vtkOpenGLHelper*> Billboards()
  {
    return { &this->NearestHitBO,
      &this->NearestHitQuadBO,
      &this->PeelBO,
      &this->PeelQuadBO,
      &this->BlendBO,
      &this->BlendQuadBO,
      &this->PeelBlendBO,
      &this->PeelBlendQuadBO };
  }
  int BillboardIndex(const vtkOpenGLHelper* bo) const
  {
    const vtkOpenGLHelper* const billboards[8] = { &this->NearestHitBO,
      &this->NearestHitQuadBO,
      &this->PeelBO,
      &this->PeelQuadBO,
      &this->BlendBO,
      &this->BlendQuadBO,
      &this->PeelBlendBO,
      &this->PeelBlendQuadBO };
    for (int k = 0; k < 8; ++k)
    {
      if (bo == billboards[k] || bo == &this->SharpBOs[k])
      {
        return k;
      }
    }
    return -1;
  }
  bool IsSharpVariant(const vtkOpenGLHelper* bo) const
  {
    return bo >= this->SharpBOs && bo < this->SharpBOs + 8;
  }
  vtkOpenGLHelper& SharpVariant(const vtkOpenGLHelper* bo)
  {
    return this->SharpBOs[this->BillboardIndex(bo)];
  }
  bool IsBillboardPass(const vtkOpenGLHelper* bo) const { return this->BillboardIndex(bo) >= 0; }
  bool IsPeelPass(const vtkOpenGLHelper* bo) const
  {
    const int k = this->BillboardIndex(bo);
    return k == 2 || k == 3;
  }
  bool IsBlendPass(const vtkOpenGLHelper* bo) const { return this->BillboardIndex(bo) >= 4; }
  // A peel's draws (pass 1 and the blend), which cull by the peel mask.
  bool IsCullPass(const vtkOpenGLHelper* bo) const
  {
    const int k = this->BillboardIndex(bo);
    return k == 2 || k == 3 || k >= 6;
  }
  bool IsQuadPass(const vtkOpenGLHelper* bo) const { return this->BillboardIndex(bo) % 2 == 1; }
  std::vector<vtkOpenGLHelper*> Helpers()
  {
    std::vector<vtkOpenGLHelper*> all = this->Billboards();
    for (vtkOpenGLHelper& bo : this->SharpBOs)
    {
      all.push_back(&bo);
    }
    all.push_back(&this->ResolveBO);
    return all;
  }

  vtkSLIMRenderTargets Targets;
  vtkTextureObject* ResolveHit = nullptr; // what the resolve reads: HIT or REFINED_HIT
  int PeelStage = 1;                      // the peel's pass-1 draw (vtkSLIMNearestHitFS)
  // Where a peel draws (vtkSLIMPeelMask), and what the last frame's peels drew
  // (MeasurePasses: primitives past clipping, -1 when not counted).
  vtkSLIMPeelMask PeelMask;
  unsigned int PeelQuery = 0;
  vtkIdType PeelPrimitives = -1;
  vtkSLIMNodeBuffers Nodes;
  vtkSLIMFrameGeometry Frame;
  vtkSLIMPassTimers Timers;

  // Scalar colouring (ScalarVisibility): the source of the node values, and the lookup
  // table sampled into a texture.
  vtkDataArray* ScalarSource = nullptr;
  vtkMTimeType ScalarSourceTime = 0;
  int ScalarComponent = -1; // -1: magnitude
  bool BuiltWithScalars = false;
  vtkSLIMColorTable ColorTable;

  float ResolveRect[4] = { -1.0f, -1.0f, 1.0f, 1.0f }; // their screen bound, NDC
  bool TreeOriented = true;
  vtkPolyData* BuiltInput = nullptr;
  vtkTimeStamp BuildTime;
  vtkPolyData* BoundsInput = nullptr; // bounds cache of GetBounds()
  vtkTimeStamp BoundsTime;

  // The drawn subset: a cut of the tree, or explicit ids.
  vtkSmartPointer<vtkSLIMTreeCut> Cut;
  vtkSLIMDrawnNodes Drawn;
  bool WarnedIds = false;

  float ImplementationPointSize = 1.0f; // GL_POINT_SIZE_RANGE's maximum
  float PointSizeMargin = 1.0f / 64.0f; // pixels added to every point sprite
  float MaxPointSize = 1.0f;            // largest point sprite drawn this frame
  vtkOpenGLRenderWindow* PointSizeWindow = nullptr;
  bool DrawQuads[2] = { true, true };               // this frame needs the quad draws
  std::map<const vtkOpenGLHelper*, int> ShaderKeys; // variant each billboard program has
  vtkOpenGLRenderWindow* LastWindow = nullptr;      // the context of the last frame
  bool LastFrameEmpty = false; // the last frame drew no node (its targets are stale)

  // The depth display mode's range: the distances the frame's blended surface spans.
  double DepthDisplayRange[2] = { 0.0, 1.0 };

  /** The blended surface of the targets as they are now (the frame's passes 1 and 2). */
  void ReadSurface(vtkOpenGLRenderWindow* win,
    double proximity,
    bool refinedHits,
    double hitsGate,
    vtkImageData* buffers) const
  {
    const int w = this->Targets.GetWidth();
    const int h = this->Targets.GetHeight();
    const size_t n = static_cast<size_t>(w) * h;
    const int oc = this->Targets.GetOffsetComponents();
    std::vector<float> hit(2 * n), gradient(4 * n), offset(oc * n), curvature(oc == 4 ? 4 * n : 0);
    win->MakeCurrent();
    vtkOpenGLFramebufferObject* accum = this->Targets.Get(vtkSLIMRenderTargets::ACCUM_FBO);
    this->Targets.Read(win, this->Targets.FramebufferOf(this->ResolveHit), 0, 2, hit.data());
    this->Targets.Read(win, accum, 0, 4, gradient.data());
    this->Targets.Read(win, accum, 1, oc, offset.data());
    if (oc == 4)
    {
      this->Targets.Read(win, accum, 2, 4, curvature.data());
    }
    vtkSLIMSurfaceBuffers::Reconstruct(this->Frame,
      w,
      h,
      hit.data(),
      gradient.data(),
      offset.data(),
      oc,
      oc == 4 ? curvature.data() : nullptr,
      proximity,
      buffers,
      oc == 4 && refinedHits,
      oc == 4 ? 0.0 : hitsGate);
  }

  /** DepthDisplayRange from the frame's surface (the clipping range where nothing is hit). */
  void UpdateDepthDisplayRange(vtkOpenGLRenderWindow* win,
    double proximity,
    bool refinedHits,
    double hitsGate)
  {
    vtkNew<vtkImageData> surface;
    this->ReadSurface(win, proximity, refinedHits, hitsGate, surface);
    vtkNew<vtkMatrix4x4> worldToView;
    vtkMatrix4x4::Invert(this->Frame.VCWC, worldToView);
    vtkDataArray* position = surface->GetPointData()->GetArray("Position");
    vtkDataArray* mask = surface->GetPointData()->GetArray("Mask");
    double range[2] = { VTK_DOUBLE_MAX, 0.0 };
    for (vtkIdType i = 0; i < mask->GetNumberOfTuples(); ++i)
    {
      if (mask->GetComponent(i, 0) != 0)
      {
        double p[4] = { 0.0, 0.0, 0.0, 1.0 };
        position->GetTuple(i, p);
        worldToView->MultiplyPoint(p, p);
        const double d = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        range[0] = std::min(range[0], d);
        range[1] = std::max(range[1], d);
      }
    }
    const bool hit = range[0] <= range[1];
    this->DepthDisplayRange[0] = hit ? range[0] : this->Frame.DepthRange[0];
    this->DepthDisplayRange[1] = hit ? range[1] : this->Frame.DepthRange[1];
  }

  vtkInternals()
    : Cut(vtkSmartPointer<vtkSLIMTreeCut>::New())
  {
    for (vtkOpenGLHelper* bo : this->Helpers())
    {
      bo->PrimitiveType = vtkOpenGLPolyDataMapper::PrimitiveTris;
    }
  }
};

//------------------------------------------------------------------------------
vtkSLIMMapper::vtkSLIMMapper()
  : Internals(new vtkInternals)
{
  // Scalars of the tree (radius, error...) are not colours.
  this->ScalarVisibilityOff();
  for (vtkOpenGLHelper* bo : this->Internals->Helpers())
  {
    this->PrimitiveInfo[bo].LastLightComplexity = -1;
    this->PrimitiveInfo[bo].LastLightCount = 0;
  }
}

//------------------------------------------------------------------------------
vtkSLIMMapper::~vtkSLIMMapper()
{
  // The base destructor only releases its own objects; the FBOs and textures release
  // themselves when deleted (their own resource callbacks).
  for (vtkOpenGLHelper* bo : this->Internals->Helpers())
  {
    this->PrimitiveInfo.erase(bo);
  }
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::ReleaseGraphicsResources(vtkWindow* win)
{
  // Called twice per release (the resource callback bounces): idempotent.
  auto& in = *this->Internals;
  for (vtkOpenGLHelper* bo : in.Helpers())
  {
    bo->ReleaseGraphicsResources(win);
  }
  in.PointSizeWindow = nullptr;
  in.Targets.Release(win);
  in.ResolveHit = nullptr;
  if (in.RefineQuad)
  {
    in.RefineQuad->ReleaseGraphicsResources(win);
  }
  in.RefineQuad.reset();
  in.PeelMask.ReleaseGraphicsResources(win);
  in.ColorTable.ReleaseGraphicsResources(win);
  in.Nodes.ReleaseGraphicsResources(win);
  in.LastWindow = nullptr;
  in.LastFrameEmpty = false;
  if (win)
  {
    static_cast<vtkOpenGLRenderWindow*>(win)->MakeCurrent();
    in.Timers.ReleaseGraphicsResources();
    if (in.PeelQuery)
    {
      glDeleteQueries(1, &in.PeelQuery);
    }
  }
  in.PeelQuery = 0;
  in.Drawn.Invalidate();
  in.BuildTime = vtkTimeStamp();
  in.BuiltInput = nullptr;
  this->Superclass::ReleaseGraphicsResources(win);
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::SetTreeCut(vtkSLIMTreeCut* cut)
{
  if (!cut)
  {
    vtkErrorMacro("SetTreeCut(nullptr): a mapper needs a tree cut; it keeps its own.");
    return;
  }
  if (cut != this->Internals->Cut)
  {
    this->Internals->Cut = cut;
    this->Internals->Drawn.Invalidate();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkSLIMTreeCut* vtkSLIMMapper::GetTreeCut()
{
  return this->Internals->Cut;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkSLIMMapper::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Internals->Cut->GetMTime());
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::SetNodeIds(vtkIdList* ids)
{
  auto& in = *this->Internals;
  if (!ids && !in.Drawn.GetUsesNodeIds())
  {
    return;
  }
  in.Drawn.SetNodeIds(ids);
  in.WarnedIds = false;
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkSLIMMapper::GetUsesNodeIds() const
{
  return this->Internals->Drawn.GetUsesNodeIds();
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::ComputeBounds()
{
  // The leaves' supports, not the nodes' centres or coarse supports.
  vtkSLIMTree::GetSurfaceBounds(this->GetInput(), this->Bounds);
}

//------------------------------------------------------------------------------
double* vtkSLIMMapper::GetBounds()
{
  if (!this->GetInput())
  {
    vtkMath::UninitializeBounds(this->Bounds);
    return this->Bounds;
  }
  if (!this->Static)
  {
    this->Update();
  }
  // The renderer asks several times a frame (culling, clipping range): a pass over the
  // nodes only when the input changed.
  vtkPolyData* input = this->GetInput();
  auto& in = *this->Internals;
  if (input != in.BoundsInput || in.BoundsTime < input->GetMTime())
  {
    this->ComputeBounds();
    in.BoundsInput = input;
    in.BoundsTime.Modified();
  }
  return this->Bounds;
}

//------------------------------------------------------------------------------
bool vtkSLIMMapper::GetNeedToRebuildBufferObjects(vtkRenderer*, vtkActor*)
{
  // Only a new input (not a new node subset or option) means new node buffers.
  const auto& in = *this->Internals;
  if (in.BuiltInput != this->CurrentInput || in.BuildTime < this->CurrentInput->GetMTime() ||
    in.Nodes.GetNumberOfNodes() == 0)
  {
    return true;
  }
  // The per-node colouring values: another array, component, or the array changed.
  int component = -1;
  vtkDataArray* source = this->ColoringArray(component);
  return source != in.ScalarSource || component != in.ScalarComponent ||
    (source && source->GetMTime() != in.ScalarSourceTime) ||
    (source != nullptr) != in.BuiltWithScalars;
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor*)
{
  auto& in = *this->Internals;
  vtkPolyData* poly = this->CurrentInput;
  in.BuiltInput = poly;
  in.BuildTime.Modified();
  in.Drawn.Invalidate();
  in.ScalarSource = this->ColoringArray(in.ScalarComponent);
  in.ScalarSourceTime = in.ScalarSource ? in.ScalarSource->GetMTime() : 0;
  in.BuiltWithScalars = in.ScalarSource != nullptr;
  std::string error;
  if (!in.Nodes.Build(poly, in.ScalarSource, in.ScalarComponent, this->VBOs, ren, error))
  {
    vtkErrorMacro(<< error);
    return;
  }
  in.TreeOriented = true;
  if (vtkDataArray* flag = poly->GetFieldData()->GetArray(vtkSLIMTree::OrientedArrayName()))
  {
    in.TreeOriented = flag->GetNumberOfTuples() > 0 && flag->GetComponent(0, 0) != 0;
  }
  if (!poly->GetPointData()->GetArray(vtkSLIMTree::ChildCountArrayName()))
  {
    vtkWarningMacro("The tree has no '" << vtkSLIMTree::ChildCountArrayName()
                                        << "' array: every node is drawn as a leaf.");
  }
  this->VBOBuildTime.Modified();
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::UpdateFrameGeometry(vtkRenderer* ren, vtkActor* act, const int viewport[4])
{
  vtkMatrix4x4* wcvcT;
  vtkMatrix3x3* normT;
  vtkMatrix4x4* vcdcT;
  vtkMatrix4x4* wcdcT;
  vtkCamera* camera = ren->GetActiveCamera();
  static_cast<vtkOpenGLCamera*>(camera)->GetKeyMatrices(ren, wcvcT, normT, vcdcT, wcdcT);
  // The key matrices are stored transposed (for OpenGL).
  vtkNew<vtkMatrix4x4> wcvc;
  vtkNew<vtkMatrix4x4> vcdc;
  vtkMatrix4x4::Transpose(wcvcT, wcvc);
  vtkMatrix4x4::Transpose(vcdcT, vcdc);
  vtkNew<vtkMatrix4x4> mcwc;
  if (!act->GetIsIdentity())
  {
    act->GetMatrix(mcwc);
  }
  const int origin[2] = { viewport[0], viewport[1] };
  const int size[2] = { viewport[2], viewport[3] };
  this->Internals->Frame.Compute(wcvc,
    vcdc,
    act->GetIsIdentity() ? nullptr : mcwc.Get(),
    this->Internals->Nodes.GetShift(),
    origin,
    size,
    camera->GetParallelProjection() != 0,
    camera->GetClippingRange());
}

//------------------------------------------------------------------------------
bool vtkSLIMMapper::UsesFunctionBlend()
{
  const auto& in = *this->Internals;
  const bool oriented = this->Orientation >= 0 ? this->Orientation != 0 : in.TreeOriented;
  return this->BlendMode == BLEND_FUNCTIONS && oriented && this->DisplayMode != SUPPORT_SPHERES &&
    this->DisplayMode != BILLBOARDS;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkSLIMMapper::ColoringArray(int& component)
{
  component = -1;
  vtkPolyData* input = this->GetInput();
  if (!this->ScalarVisibility || !input)
  {
    return nullptr;
  }
  int cellFlag = 0;
  vtkDataArray* array = vtkArrayDownCast<vtkDataArray>(vtkAbstractMapper::GetAbstractScalars(
    input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag));
  // One point and one vertex cell per node: either association gives a value per node.
  const vtkIdType n = input->GetNumberOfPoints();
  if (!array || cellFlag == 2 || array->GetNumberOfTuples() != n)
  {
    return nullptr;
  }
  vtkScalarsToColors* lut = this->GetLookupTable();
  if (array->GetNumberOfComponents() == 1)
  {
    component = 0;
  }
  else if (lut->GetVectorMode() == vtkScalarsToColors::COMPONENT)
  {
    component =
      std::min(std::max(lut->GetVectorComponent(), 0), array->GetNumberOfComponents() - 1);
  }
  return array;
}

//------------------------------------------------------------------------------
bool vtkSLIMMapper::UsesScalarColors()
{
  int component = -1;
  return this->DisplayMode == SHADED && this->ColoringArray(component) != nullptr;
}

//------------------------------------------------------------------------------
int vtkSLIMMapper::ShaderKey(const vtkOpenGLHelper* bo)
{
  return this->BillboardGeometry() + (this->UsesFunctionBlend() ? 4 : 0) +
    (this->UsesScalarColors() ? 8 : 0) + (this->UsesSharpProgram(bo) ? 16 : 0);
}

//------------------------------------------------------------------------------
bool vtkSLIMMapper::UsesSharpProgram(const vtkOpenGLHelper* bo)
{
  auto& in = *this->Internals;
  return in.Nodes.HasSharpNodes() && (in.IsSharpVariant(bo) || !this->SplitSharpNodes);
}

//------------------------------------------------------------------------------
double vtkSLIMMapper::HitsGate()
{
  return this->UsesFunctionBlend() || this->BillboardGeometry() != 0 ? 0.0 : this->HitsBlendGate;
}

//------------------------------------------------------------------------------
int vtkSLIMMapper::BillboardGeometry() const
{
  return this->DisplayMode == SUPPORT_SPHERES ? 1 : (this->DisplayMode == BILLBOARDS ? 2 : 0);
}

//------------------------------------------------------------------------------
int vtkSLIMMapper::ResolveShaderKey()
{
  return (this->UsesFunctionBlend() ? 1 : 0) + (this->UsesScalarColors() ? 2 : 0);
}

//------------------------------------------------------------------------------
bool vtkSLIMMapper::GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO,
  vtkRenderer* ren,
  vtkActor* act)
{
  // The base first, always: it also updates its light-complexity bookkeeping, which the
  // resolve's lighting code is generated from.
  const bool base = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act);
  // The compiled-in variants also depend on the tree (oriented or not).
  auto& keys = this->Internals->ShaderKeys;
  const bool billboards = this->Internals->IsBillboardPass(&cellBO);
  if (billboards || &cellBO == &this->Internals->ResolveBO)
  {
    const int key = billboards ? this->ShaderKey(&cellBO) : this->ResolveShaderKey();
    auto it = keys.find(&cellBO);
    if (it == keys.end() || it->second != key)
    {
      return true;
    }
  }
  return base;
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::GetShaderTemplate(std::map<vtkShader::Type, vtkShader*> shaders,
  vtkRenderer* ren,
  vtkActor* act)
{
  auto& in = *this->Internals;
  if (in.IsBillboardPass(this->LastBoundBO))
  {
    in.ShaderKeys[this->LastBoundBO] = this->ShaderKey(this->LastBoundBO);
    std::string vs, gs, fs;
    vtkSLIMShaderSources::Billboard(in.IsBlendPass(this->LastBoundBO),
      in.IsQuadPass(this->LastBoundBO),
      this->BillboardGeometry(),
      this->UsesFunctionBlend(),
      this->UsesScalarColors(),
      this->UsesSharpProgram(this->LastBoundBO),
      in.IsPeelPass(this->LastBoundBO),
      in.IsCullPass(this->LastBoundBO),
      vs,
      gs,
      fs);
    shaders[vtkShader::Vertex]->SetSource(vs);
    shaders[vtkShader::Geometry]->SetSource(gs);
    shaders[vtkShader::Fragment]->SetSource(fs);
    return;
  }
  // Resolve: VTK's polydata fragment template (its colour, lighting and picking code)
  // over an attribute-less rectangle (the screen bound of the drawn spheres).
  this->Superclass::GetShaderTemplate(shaders, ren, act);
  if (this->LastBoundBO == &in.ResolveBO)
  {
    shaders[vtkShader::Vertex]->SetSource(vtkSLIMShaderSources::ResolveVertex());
    shaders[vtkShader::Geometry]->SetSource("");
  }
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders,
  vtkRenderer* ren,
  vtkActor* act)
{
  auto& in = *this->Internals;
  if (in.IsBillboardPass(this->LastBoundBO))
  {
    // Complete shaders of their own: no base replacements (render passes would inject
    // extra outputs into these multi-target passes).
    return;
  }
  if (this->LastBoundBO == &in.ResolveBO)
  {
    // Pre-empt the base replacements of these tags: the surface point, normal and depth
    // come from the accumulation targets.
    in.ShaderKeys[this->LastBoundBO] = this->ResolveShaderKey();
    std::string fs = shaders[vtkShader::Fragment]->GetSource();
    vtkSLIMShaderSources::ResolveFragment(fs, this->UsesFunctionBlend(), this->UsesScalarColors());
    shaders[vtkShader::Fragment]->SetSource(fs);
  }
  this->Superclass::ReplaceShaderValues(shaders, ren, act);
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::ReplaceShaderPicking(std::map<vtkShader::Type, vtkShader*> shaders,
  vtkRenderer* ren,
  vtkActor* act)
{
  const int pass = this->LastSelectionState;
  const bool idPass = pass == vtkHardwareSelector::POINT_ID_LOW24 ||
    pass == vtkHardwareSelector::POINT_ID_HIGH24 || pass == vtkHardwareSelector::CELL_ID_LOW24 ||
    pass == vtkHardwareSelector::CELL_ID_HIGH24;
  if (this->LastBoundBO != &this->Internals->ResolveBO || !idPass)
  {
    this->Superclass::ReplaceShaderPicking(shaders, ren, act);
    return;
  }
  // Point and cell ids are the id of the node hit first (pass 1 keeps it), encoded as
  // vtkHardwareSelector reads them: the low 24 bits in RGB, then the high bits.
  const bool low =
    pass == vtkHardwareSelector::POINT_ID_LOW24 || pass == vtkHardwareSelector::CELL_ID_LOW24;
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  vtkSLIMShaderSources::PickingIds(vs, fs, low);
  shaders[vtkShader::Vertex]->SetSource(vs);
  shaders[vtkShader::Fragment]->SetSource(fs);
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::SetMapperShaderParameters(vtkOpenGLHelper& cellBO,
  vtkRenderer* ren,
  vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
  auto& in = *this->Internals;
  vtkShaderProgram* program = cellBO.Program;
  if (in.IsBillboardPass(&cellBO))
  {
    const bool blend = in.IsBlendPass(&cellBO);
    // The function blend sums every node whose blend sphere holds P, facing or not: its
    // billboards are not culled as back-facing (its fragment code ignores orientation).
    int oriented = this->Orientation >= 0 ? this->Orientation : (in.TreeOriented ? 1 : 0);
    if (blend && this->UsesFunctionBlend())
    {
      oriented = 0;
    }
    program->SetUniformi("slimOriented", oriented);
    program->SetUniformi("slimGeometry", this->BillboardGeometry());
    const float size[2] = { static_cast<float>(in.Frame.ViewportSize[0]),
      static_cast<float>(in.Frame.ViewportSize[1]) };
    program->SetUniform2f("slimViewportSize", size);
    program->SetUniformf("slimMaxPointSize", in.MaxPointSize);
    program->SetUniformf("slimPointSizeMargin", in.PointSizeMargin);
    program->SetUniformf("slimRadiusScale",
      static_cast<float>(in.Frame.RadiusScale * (blend ? this->BlendRadiusFactor : 1.0)));
    // Back-facing culling must bound every hit a pass can use: within R in pass 1, within
    // the proximity gate around a point of the blend sphere in pass 2.
    program->SetUniformf("slimSupportFactor",
      static_cast<float>(blend ? this->BlendRadiusFactor + this->ProximityFactor : 1.0));
    program->SetUniform3f("slimEyeMC", in.Frame.EyeMC);
    program->SetUniform3f("slimViewDirMC", in.Frame.ViewDirMC);
    // The depth bound: pass 1's hits lie in the sphere R; a pass-2 fragment counts only
    // where the pixel's pass-1 hit P (the depth it is tested against) lies in the blend
    // sphere, so nothing nearer than that sphere's front can pass.
    program->SetUniformf("slimDepthRadiusScale",
      static_cast<float>(in.Frame.RadiusScale * (blend ? this->BlendRadiusFactor : 1.0)));
    SetMatrix(program, "slimRayOrigin", in.Frame.RayOrigin);
    SetMatrix(program, "slimRayDirection", in.Frame.RayDirection);
    if (blend)
    {
      program->SetUniformf("slimBlendFactor", static_cast<float>(this->BlendRadiusFactor));
      program->SetUniformf("slimProximity", static_cast<float>(this->ProximityFactor));
      program->SetUniformi("slimWeightExponent", this->WeightExponent);
    }
  }
  else if (&cellBO == &in.ResolveBO)
  {
    program->SetUniformi("slimDisplayMode", this->DisplayMode);
    program->SetUniformf("slimMaxLevel", in.Nodes.GetMaximumLevel());
    program->SetUniform2i("slimViewportOrigin", in.Frame.ViewportOrigin);
    program->SetUniform4f("slimResolveRect", in.ResolveRect);
    program->SetUniformf("slimReachFactor", static_cast<float>(this->ProximityFactor));
    program->SetUniformi("slimRefinedHits", this->RefinedHits() ? 1 : 0);
    program->SetUniformf("slimHitsGate", static_cast<float>(this->HitsGate()));
    const double* scalarRange = in.ColorTable.GetRange();
    const float colorRange[2] = { static_cast<float>(scalarRange[0]),
      static_cast<float>(scalarRange[1]) };
    program->SetUniform2f("slimScalarRange", colorRange);
    // The depth mode maps the distances its surface spans (not the clipping range, which
    // frames the root's sphere and the hidden side too).
    const double* depthRange =
      this->DisplayMode == DEPTH ? in.DepthDisplayRange : in.Frame.DepthRange;
    const float range[2] = { static_cast<float>(depthRange[0]), static_cast<float>(depthRange[1]) };
    program->SetUniform2f("slimDepthRange", range);
    SetMatrix(program, "slimRayOrigin", in.Frame.RayOrigin);
    SetMatrix(program, "slimRayDirection", in.Frame.RayDirection);
    SetMatrix(program, "slimMCVCMatrix", in.Frame.MCVC);
    SetMatrix(program, "slimGradientMatrix", in.Frame.GradientToVC);
  }
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::SetCameraShaderParameters(vtkOpenGLHelper& cellBO,
  vtkRenderer* ren,
  vtkActor* act)
{
  auto& in = *this->Internals;
  vtkShaderProgram* program = cellBO.Program;
  if (&cellBO == &in.ResolveBO)
  {
    // normalMatrix, cameraParallel, ... for VTK's lighting code.
    this->Superclass::SetCameraShaderParameters(cellBO, ren, act);
    SetMatrix(program, "VCDCMatrix", in.Frame.VCDC);
    return;
  }
  if (!in.IsBillboardPass(&cellBO))
  {
    this->Superclass::SetCameraShaderParameters(cellBO, ren, act);
    return;
  }
  SetMatrix(program, "MCVCMatrix", in.Frame.MCVC);
  SetMatrix(program, "VCMCMatrix", in.Frame.VCMC);
  SetMatrix(program, "VCDCMatrix", in.Frame.VCDC);
  SetMatrix(program, "DCVCMatrix", in.Frame.DCVC);
  SetMatrix(program, "MCDCMatrix", in.Frame.MCDC);
  program->SetUniformi("cameraParallel", in.Frame.Parallel ? 1 : 0);
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::RenderPieceDraw(vtkRenderer* ren, vtkActor* act)
{
  auto& in = *this->Internals;
  this->NumberOfDrawnNodes = 0;
  if (in.Nodes.GetNumberOfNodes() == 0)
  {
    return;
  }
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkOpenGLState* ostate = renWin->GetState();

  int vp[4];
  ostate->vtkglGetIntegerv(GL_VIEWPORT, vp);
  vp[2] = std::max(vp[2], 1);
  vp[3] = std::max(vp[3], 1);
  this->UpdateFrameGeometry(ren, act, vp);
  if (!this->UpdateCut(act))
  {
    in.LastFrameEmpty = true;
    return;
  }

  in.Frame.ResolveRect(in.Drawn.SphereBounds, in.ResolveRect);
  if (this->DisplayMode == BILLBOARDS)
  {
    // The point-sprite squares reach beyond the spheres' bound.
    std::fill(in.ResolveRect, in.ResolveRect + 2, -1.0f);
    std::fill(in.ResolveRect + 2, in.ResolveRect + 4, 1.0f);
  }
  const int offsetComponents = this->UsesFunctionBlend() ? 4 : (this->UsesScalarColors() ? 2 : 1);
  if (!in.Targets.Prepare(renWin, vp[2], vp[3], offsetComponents))
  {
    vtkErrorMacro("Could not allocate the float render targets for a "
      << vp[2] << "x" << vp[3] << " viewport (beyond this context's limits or memory).");
    return;
  }
  if (in.PointSizeWindow != renWin)
  {
    GLfloat range[2] = { 1.0f, 1.0f };
    glGetFloatv(GL_POINT_SIZE_RANGE, range);
    GLfloat granularity = 0.0f;
    glGetFloatv(GL_POINT_SIZE_GRANULARITY, &granularity);
    in.PointSizeMargin = std::max(1.0f / 64.0f, 0.5f * std::min(granularity, 1.0f));
    in.ImplementationPointSize = std::max(1.0f, std::min(range[1], 8192.0f));
    in.PointSizeWindow = renWin;
  }
  in.MaxPointSize = this->MaximumPointSpriteSize > 0.0
    ? std::min(in.ImplementationPointSize, static_cast<float>(this->MaximumPointSpriteSize))
    : in.ImplementationPointSize;
  const vtkSLIMDrawnNodes& drawn = in.Drawn;
  in.DrawQuads[0] =
    in.Frame.MayNeedQuads(1.0, drawn.MaxRadius, drawn.CenterBounds, in.MaxPointSize);
  in.DrawQuads[1] = in.Frame.MayNeedQuads(
    this->BlendRadiusFactor, drawn.MaxRadius, drawn.CenterBounds, in.MaxPointSize);

  // Billboards and the resolve rectangle are never to be culled by the actor's face
  // culling (restored on return).
  vtkOpenGLState::ScopedglEnableDisable cullSaver(ostate, GL_CULL_FACE);
  ostate->vtkglDisable(GL_CULL_FACE);
  in.Timers.BeginFrame(this->MeasurePasses);
  // Measured frames count what the peels draw (GetPeelPrimitives).
  in.PeelPrimitives = -1;
  if (this->MeasurePasses && GLEW_ARB_pipeline_statistics_query)
  {
    if (!in.PeelQuery)
    {
      glGenQueries(1, &in.PeelQuery);
    }
    in.PeelPrimitives = 0;
  }
  bool ready = true;
  {
    // Passes 1 and 2 draw into the mapper's own targets, over the whole target.
    vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
    vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglScissor scissorBoxSaver(ostate); // the refine quads set it
    vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthTestSaver(ostate, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(ostate);
    vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(ostate);
    vtkOpenGLState::ScopedglDepthMask depthMaskSaver(ostate);
    vtkOpenGLState::ScopedglColorMask colorMaskSaver(ostate);
    ostate->vtkglViewport(0, 0, vp[2], vp[3]);
    ostate->vtkglDisable(GL_SCISSOR_TEST);
    ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    // Point sprites take their size from the vertex shader (state not tracked by
    // vtkOpenGLState: restored below).
    const GLboolean programPointSize = glIsEnabled(GL_PROGRAM_POINT_SIZE);
    glEnable(GL_PROGRAM_POINT_SIZE);

    // The function blend's peel and refinement write REFINED_HIT (PrepareRefinement binds
    // its framebuffer when it creates it: the bindings are restored).
    const bool functions = this->UsesFunctionBlend();
    const bool gated = this->HitsGate() > 0.0; // the blend of hits' gate and its peel
    bool peel = (functions && FunctionBlendPeels > 0) || (gated && HitsBlendPeels > 0);
    if (functions || gated)
    {
      ostate->PushFramebufferBindings();
      ready = in.Targets.PrepareRefinement(renWin);
      if (ready)
      {
        in.Targets.Get(vtkSLIMRenderTargets::REFINE_FBO)->Bind();
        glClearBufferfv(GL_COLOR, 0, Zero);
      }
      ostate->PopFramebufferBindings();
      if (!ready)
      {
        vtkErrorMacro("Could not allocate the function blend's target; nothing drawn.");
      }
    }
    in.Timers.BeginPass(NEAREST_HIT_PASS);
    ready = ready && this->RenderNearestHitPass(ren, act);
    in.Timers.EndPass(NEAREST_HIT_PASS);

    in.Timers.BeginPass(BLEND_PASS);
    in.ResolveHit = in.Targets.Get(vtkSLIMRenderTargets::HIT);
    ready = ready && this->RenderBlendPass(ren, act, in.ResolveHit, true, true);
    ready = ready && (!peel || this->RenderPeelPass(ren, act));
    if (ready && functions && this->FunctionBlendRefinement)
    {
      ready = this->RenderRefinePass(ren, act);
    }
    in.Timers.EndPass(BLEND_PASS);

    if (!programPointSize)
    {
      glDisable(GL_PROGRAM_POINT_SIZE);
    }
  }
  if (!ready)
  {
    in.Timers.AbandonFrame();
    vtkErrorMacro("The ray-casting shaders did not build; nothing drawn.");
    return;
  }

  if (this->DisplayMode == DEPTH)
  {
    // An inspection mode: the targets are read back to find the surface's depth range.
    in.UpdateDepthDisplayRange(
      renWin, this->ProximityFactor, this->RefinedHits(), this->HitsGate());
  }
  in.Timers.BeginPass(RESOLVE_PASS);
  this->RenderResolvePass(ren, act);
  in.Timers.EndPass(RESOLVE_PASS);
  this->LastFrameTime = in.Timers.EndFrame();
  if (this->MeasurePasses)
  {
    this->LastFrameTime = 1e-3 *
      (in.Timers.GetPassTime(NEAREST_HIT_PASS) + in.Timers.GetPassTime(BLEND_PASS) +
        in.Timers.GetPassTime(RESOLVE_PASS));
  }
  if (this->LastFrameTime > 0.0)
  {
    this->TimeToDraw = std::max(this->LastFrameTime, 1e-6);
  }
  in.LastWindow = renWin;
  in.LastFrameEmpty = false;
  this->NumberOfDrawnNodes = static_cast<vtkIdType>(in.Drawn.GetCount());
}

//------------------------------------------------------------------------------
bool vtkSLIMMapper::DrawNodes(vtkOpenGLHelper& bo,
  vtkRenderer* ren,
  vtkActor* act,
  vtkTextureObject* hits)
{
  // Trees with sharp nodes: the smooth nodes (the first ones) with the smooth program, the
  // sharp ones with the sharp program. Each pass's result does not depend on the order of
  // its nodes (pass 1: the depth test; the blend: sums; the peel: GL_MIN, then the node at
  // that t), so the split draws what one draw of every node with the sharp program draws.
  auto& in = *this->Internals;
  const size_t count = in.Drawn.GetCount();
  if (!in.Nodes.HasSharpNodes() || !this->SplitSharpNodes)
  {
    return this->DrawNodeRange(bo, ren, act, hits, 0, count);
  }
  const size_t smooth = in.Drawn.GetNumberOfSmoothNodes();
  return (smooth == 0 || this->DrawNodeRange(bo, ren, act, hits, 0, smooth)) &&
    (smooth == count ||
      this->DrawNodeRange(in.SharpVariant(&bo), ren, act, hits, smooth, count - smooth));
}

//------------------------------------------------------------------------------
bool vtkSLIMMapper::DrawNodeRange(vtkOpenGLHelper& bo,
  vtkRenderer* ren,
  vtkActor* act,
  vtkTextureObject* hits,
  size_t first,
  size_t count)
{
  auto& in = *this->Internals;
  this->UpdateShaders(bo, ren, act);
  if (!bo.Program)
  {
    return false;
  }
  if (in.IsBlendPass(&bo))
  {
    bo.Program->SetUniformi("slimNearestHit", hits->GetTextureUnit());
  }
  else if (in.IsPeelPass(&bo))
  {
    // RenderPeelPass activates the starts, and in stage 2 the nearest t (stage 1 draws
    // into it).
    bo.Program->SetUniformi("slimHitStart", hits->GetTextureUnit());
    bo.Program->SetUniformi("slimPeelStage", in.PeelStage);
    if (in.PeelStage == 2)
    {
      bo.Program->SetUniformi(
        "slimPeelNearest", in.Targets.Get(vtkSLIMRenderTargets::ACCUM_GRADIENT)->GetTextureUnit());
    }
  }
  if (in.IsCullPass(&bo))
  {
    // RenderPeelPass activates the mask.
    vtkTextureObject* mask = in.PeelMask.GetTexture();
    bo.Program->SetUniformi("slimPeelMask", mask->GetTextureUnit());
    bo.Program->SetUniformi("slimPeelTile", vtkSLIMPeelMask::Tile);
    bo.Program->SetUniformi("slimPeelTopLevel", in.PeelMask.GetTopLevel());
    bo.Program->SetUniform2i("slimPeelBaseSize", in.PeelMask.GetBaseSize());
  }
  // Sharp nodes' extra quadrics (vtkSLIMSharp.glsl), for trees that have them.
  vtkTextureObject* sharp[2] = { nullptr, nullptr };
  if (this->UsesSharpProgram(&bo) &&
    in.Nodes.GetSharpTextures(
      static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow()), sharp[0], sharp[1]))
  {
    sharp[0]->Activate();
    sharp[1]->Activate();
    bo.Program->SetUniformi("slimSharpIndex", sharp[0]->GetTextureUnit());
    bo.Program->SetUniformi("slimSharpCoefficients", sharp[1]->GetTextureUnit());
  }
  // Measured passes count what a peel's draws pass to the rasterizer (the culled nodes
  // are clipped away whole): the test of the culling (vtkSLIMMapper::GetPeelPrimitives).
  const bool countPeel = in.PeelPrimitives >= 0 && in.IsCullPass(&bo);
  if (countPeel)
  {
    glBeginQuery(GL_CLIPPING_OUTPUT_PRIMITIVES_ARB, in.PeelQuery);
  }
  in.NearestHitBO.IBO->Bind();
  glDrawElements(GL_POINTS,
    static_cast<GLsizei>(count),
    GL_UNSIGNED_INT,
    reinterpret_cast<const void*>(first * sizeof(GLuint)));
  in.NearestHitBO.IBO->Release();
  if (countPeel)
  {
    glEndQuery(GL_CLIPPING_OUTPUT_PRIMITIVES_ARB);
    GLuint64 primitives = 0;
    glGetQueryObjectui64v(in.PeelQuery, GL_QUERY_RESULT, &primitives);
    in.PeelPrimitives += static_cast<vtkIdType>(primitives);
  }
  for (vtkTextureObject* t : sharp)
  {
    if (t)
    {
      t->Deactivate();
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// Pass 1: per fragment, the nearest front-facing hit of the node's quadric inside its
// support sphere wins the depth test; (t, node id + 1) into HIT.
bool vtkSLIMMapper::RenderNearestHitPass(vtkRenderer* ren, vtkActor* act)
{
  auto& in = *this->Internals;
  vtkOpenGLState* ostate = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow())->GetState();
  const float one = 1.0f;
  vtkOpenGLFramebufferObject* fbo = in.Targets.Get(vtkSLIMRenderTargets::HIT_FBO);
  ostate->PushFramebufferBindings();
  fbo->Bind();
  fbo->ActivateDrawBuffers(1);
  ostate->vtkglDepthMask(GL_TRUE);
  glClearBufferfv(GL_COLOR, 0, Zero);
  glClearBufferfv(GL_DEPTH, 0, &one);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_LESS);
  const bool drawn = this->DrawNodes(in.NearestHitBO, ren, act, nullptr) &&
    (!in.DrawQuads[0] || this->DrawNodes(in.NearestHitQuadBO, ren, act, nullptr));
  ostate->PopFramebufferBindings();
  return drawn;
}

//------------------------------------------------------------------------------
// Pass 2: additive blending, around the hits `hits`, of every node whose blend sphere
// holds the hit, into the ACCUM_* targets. Around pass 1's hits, the depth test against
// pass 1's depth (no writes) rejects nodes whose reach lies wholly behind the hit; around
// refined hits, which may lie in front of that depth, there is none (`depthTest` false).
// Without `clear`, the sums add to what the peel's mask left (RenderPeelPass); `peel`: a
// peel's blend, culled by its mask.
bool vtkSLIMMapper::RenderBlendPass(vtkRenderer* ren,
  vtkActor* act,
  vtkTextureObject* hits,
  bool depthTest,
  bool clear,
  bool peel)
{
  auto& in = *this->Internals;
  vtkOpenGLState* ostate = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow())->GetState();
  vtkOpenGLFramebufferObject* fbo = in.Targets.Get(vtkSLIMRenderTargets::ACCUM_FBO);
  const unsigned int targets = in.Targets.GetNumberOfAccumulationTargets();
  ostate->PushFramebufferBindings();
  fbo->Bind();
  fbo->ActivateDrawBuffers(targets);
  for (unsigned int k = 0; clear && k < targets; ++k)
  {
    glClearBufferfv(GL_COLOR, static_cast<GLint>(k), Zero);
  }
  if (depthTest)
  {
    // A peel's blend: LESS, so that a billboard at depth 0 (its sphere reaches the near
    // plane: the depth bound is clamped there) adds nothing to the finished pixels, whose
    // depth the peel's mask left at 0 (with LEQUAL it did; the peeled pixels are at 1).
    ostate->vtkglEnable(GL_DEPTH_TEST);
    ostate->vtkglDepthFunc(peel ? GL_LESS : GL_LEQUAL);
    ostate->vtkglDepthMask(GL_FALSE);
  }
  else
  {
    ostate->vtkglDisable(GL_DEPTH_TEST);
  }
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
  hits->Activate();
  // A peel's blend culls by the peel mask (RenderPeelPass activates it).
  vtkOpenGLHelper& points = peel ? in.PeelBlendBO : in.BlendBO;
  vtkOpenGLHelper& quads = peel ? in.PeelBlendQuadBO : in.BlendQuadBO;
  const bool drawn = this->DrawNodes(points, ren, act, hits) &&
    (!in.DrawQuads[1] || this->DrawNodes(quads, ren, act, hits));
  hits->Deactivate();
  fbo->DeactivateDrawBuffers();
  ostate->PopFramebufferBindings();
  return drawn;
}

//------------------------------------------------------------------------------
// The refinement's quad program (vtkSLIMRefineFS) over the whole target, reading the hits
// `from` and the accumulation targets, writing the first `drawBuffers` colour targets of
// `to`: the refined hits (`peel` 0), the peel's starts (1), or its mask (2: `from` is the
// starts; zeros and depth 1 where a pixel is peeled, nothing elsewhere). False when it did
// not build. The refinement's target must be prepared.
bool vtkSLIMMapper::RenderRefineQuad(vtkRenderer* ren,
  vtkTextureObject* from,
  vtkOpenGLFramebufferObject* to,
  unsigned int drawBuffers,
  int peel,
  bool keepRejected,
  float maskValue)
{
  auto& in = *this->Internals;
  auto* renWin = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  vtkOpenGLState* ostate = renWin->GetState();
  if (!in.RefineQuad)
  {
    in.RefineQuad.reset(
      new vtkOpenGLQuadHelper(renWin, nullptr, vtkSLIMShaderSources::Refine().c_str(), ""));
  }
  else
  {
    // The blend draws bound their own programs: bind this one again
    // (vtkOpenGLQuadHelper::Render does not).
    renWin->GetShaderCache()->ReadyShaderProgram(in.RefineQuad->Program);
  }
  vtkShaderProgram* refine = in.RefineQuad->Program;
  if (!refine)
  {
    return false;
  }
  vtkTextureObject* gradient = in.Targets.Get(vtkSLIMRenderTargets::ACCUM_GRADIENT);
  vtkTextureObject* offset = in.Targets.Get(vtkSLIMRenderTargets::ACCUM_OFFSET);
  vtkTextureObject* curvature = in.Targets.Get(vtkSLIMRenderTargets::ACCUM_CURVATURE);
  // The blend of hits' gate: its peel steps by the reach of the node hit (its radius from
  // the radius texture); the blend of hits has no curvature target. Every sampler is
  // bound (one left on a unit that holds a texture of another type makes the draw invalid).
  const double hitsGate = this->HitsGate();
  vtkTextureObject* radii = in.Nodes.GetRadiusTexture(renWin);
  if (!radii)
  {
    return false;
  }
  to->Bind();
  to->ActivateDrawBuffers(drawBuffers);
  ostate->vtkglDisable(GL_BLEND);
  if (peel == 2)
  {
    // The mask writes depth 1 where it draws (a depth write needs the test on).
    ostate->vtkglEnable(GL_DEPTH_TEST);
    ostate->vtkglDepthFunc(GL_ALWAYS);
    ostate->vtkglDepthMask(GL_TRUE);
  }
  else
  {
    ostate->vtkglDisable(GL_DEPTH_TEST);
  }
  // The mask reads only `from` (and may draw into the accumulators: not bound then).
  const bool sums = peel != 2;
  const bool withCurvature = sums && curvature;
  from->Activate();
  radii->Activate();
  if (sums)
  {
    gradient->Activate();
    offset->Activate();
  }
  if (withCurvature)
  {
    curvature->Activate();
  }
  const int fromUnit = from->GetTextureUnit();
  refine->SetUniformi("slimNearestHit", fromUnit);
  refine->SetUniformi("slimAccumGradient", sums ? gradient->GetTextureUnit() : fromUnit);
  refine->SetUniformi("slimAccumOffset", sums ? offset->GetTextureUnit() : fromUnit);
  refine->SetUniformi("slimAccumCurvature", withCurvature ? curvature->GetTextureUnit() : fromUnit);
  refine->SetUniformi("slimRadii", radii->GetTextureUnit());
  refine->SetUniformf("slimHitsGate", static_cast<float>(hitsGate));
  refine->SetUniformf("slimReachFactor", static_cast<float>(this->ProximityFactor));
  refine->SetUniformi("slimPeel", peel);
  refine->SetUniformf("slimPeelStep", hitsGate > 0.0 ? HitsBlendPeelStep : FunctionBlendPeelStep);
  // The blend of hits sums no polynomial: no step in front there.
  refine->SetUniformf("slimInsideStep", hitsGate > 0.0 ? 0.0f : FunctionBlendInsideStep);
  refine->SetUniformf("slimMaskValue", maskValue);
  refine->SetUniformi("slimKeepRejected", keepRejected ? 1 : 0);
  SetMatrix(refine, "slimRayDirection", in.Frame.RayDirection);
  // Only the screen bound of the drawn spheres can hold hits: the rest keeps what it has
  // (no hit, or a start that the depth 0 there makes unused), so that the quad's cost
  // follows the model's size on screen rather than the viewport's.
  const int w = in.Frame.ViewportSize[0];
  const int h = in.Frame.ViewportSize[1];
  const float* r = in.ResolveRect;
  const int x0 = std::max(0, static_cast<int>(std::floor(0.5f * (r[0] + 1.0f) * w)) - 1);
  const int y0 = std::max(0, static_cast<int>(std::floor(0.5f * (r[1] + 1.0f) * h)) - 1);
  const int x1 = std::min(w, static_cast<int>(std::ceil(0.5f * (r[2] + 1.0f) * w)) + 1);
  const int y1 = std::min(h, static_cast<int>(std::ceil(0.5f * (r[3] + 1.0f) * h)) + 1);
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  ostate->vtkglScissor(x0, y0, std::max(x1 - x0, 0), std::max(y1 - y0, 0));
  in.RefineQuad->Render();
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  if (withCurvature)
  {
    curvature->Deactivate();
  }
  if (sums)
  {
    offset->Deactivate();
    gradient->Deactivate();
  }
  radii->Deactivate();
  from->Deactivate();
  to->DeactivateDrawBuffers();
  return true;
}

//------------------------------------------------------------------------------
// Function blend peel: where the blend found no root of the summed polynomial within
// reach of pass 1's hit, that hit is a node's quadric where the blended surface is not
// (beyond a crease or a rim, inside its support): pass 1 runs again from behind it and the
// nodes are blended around the new hit. Without it such pixels were pinholes wherever the
// blended surface lies behind. Only those pixels are drawn again, so that the peel costs
// a fraction of passes 1 and 2: the refine quad writes the starts into REFINED_HIT ((t, 1)
// behind a rejected hit, (0, 0) where the pixel is done); its mask sets the depth 1 on the
// pixels to peel and leaves it 0 on the others, where the early depth test then rejects
// every fragment of the peel's pass 1 (PeelBO: no depth writes, the nearest hit taken by
// GL_MIN blending into ACCUM_GRADIENT and a second draw that writes the hit there) and of
// the blend, which adds to the sums the mask cleared. FunctionBlendPeels times: a pixel may
// lie behind several spurious hits (docs/accuracy.md). A rejected hit that lies inside the
// blended surface (a grazing ray: the surface is in front of it, where no quadric is hit)
// is moved FunctionBlendInsideStep reaches in front instead: the starts mark it 2, and
// the peel's pass 1 writes that start as its hit (vtkSLIMRefineFS, vtkSLIMNearestHitFS).
bool vtkSLIMMapper::RenderPeelPass(vtkRenderer* ren, vtkActor* act)
{
  auto& in = *this->Internals;
  auto* renWin = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  vtkOpenGLState* ostate = renWin->GetState();
  vtkTextureObject* hit = in.Targets.Get(vtkSLIMRenderTargets::HIT);
  vtkTextureObject* start = in.Targets.Get(vtkSLIMRenderTargets::REFINED_HIT);
  vtkTextureObject* nearest = in.Targets.Get(vtkSLIMRenderTargets::ACCUM_GRADIENT);
  vtkOpenGLFramebufferObject* hitFBO = in.Targets.Get(vtkSLIMRenderTargets::HIT_FBO);
  vtkOpenGLFramebufferObject* accumFBO = in.Targets.Get(vtkSLIMRenderTargets::ACCUM_FBO);
  const unsigned int accumTargets = in.Targets.GetNumberOfAccumulationTargets();
  const float zeroDepth = 0.0f;
  const int peels = this->HitsGate() > 0.0 ? HitsBlendPeels : FunctionBlendPeels;
  for (int peel = 0; peel < peels; ++peel)
  {
    // The starts, then the mask: nearest t "none" (3e38) and depth 1 where peeled.
    ostate->PushFramebufferBindings();
    bool marked = this->RenderRefineQuad(
      ren, hit, in.Targets.Get(vtkSLIMRenderTargets::REFINE_FBO), 1, 1, false, 0.0f);
    // Where this peel draws: the pyramid of its starts (PeelCulling off: everywhere).
    marked = marked &&
      in.PeelMask.Build(
        renWin, start, in.Frame.ViewportSize[0], in.Frame.ViewportSize[1], !this->PeelCulling);
    ostate->vtkglViewport(0, 0, in.Frame.ViewportSize[0], in.Frame.ViewportSize[1]);
    if (marked)
    {
      accumFBO->Bind();
      ostate->vtkglDepthMask(GL_TRUE);
      glClearBufferfv(GL_DEPTH, 0, &zeroDepth);
      marked = this->RenderRefineQuad(ren, start, accumFBO, 1, 2, false, 3.0e38f);
    }
    if (!marked)
    {
      ostate->PopFramebufferBindings();
      return true; // the refine program did not build: the unpeeled blend stands
    }
    // Pass 1 from the starts: the nearest t into ACCUM_GRADIENT's x, then the hit at it
    // into HIT (where none is found, the rejected hit stays and is rejected again).
    ostate->vtkglEnable(GL_DEPTH_TEST);
    ostate->vtkglDepthFunc(GL_LESS);
    ostate->vtkglDepthMask(GL_FALSE);
    ostate->vtkglEnable(GL_BLEND);
    start->Activate();
    in.PeelMask.GetTexture()->Activate();
    bool drawn = true;
    for (int stage = 1; stage <= 2 && drawn; ++stage)
    {
      in.PeelStage = stage;
      if (stage == 1)
      {
        accumFBO->Bind();
        accumFBO->ActivateDrawBuffers(1);
        ostate->vtkglBlendEquation(GL_MIN);
        ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
      }
      else
      {
        hitFBO->Bind();
        hitFBO->ActivateDrawBuffers(1);
        ostate->vtkglBlendEquation(GL_FUNC_ADD);
        ostate->vtkglBlendFuncSeparate(
          GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        nearest->Activate();
      }
      drawn = this->DrawNodes(in.PeelBO, ren, act, start) &&
        (!in.DrawQuads[0] || this->DrawNodes(in.PeelQuadBO, ren, act, start));
    }
    nearest->Deactivate();
    start->Deactivate();
    ostate->vtkglBlendEquation(GL_FUNC_ADD);
    // The sums of the peeled pixels cleared, and the nodes blended there.
    marked = drawn && this->RenderRefineQuad(ren, start, accumFBO, accumTargets, 2, false, 0.0f);
    ostate->PopFramebufferBindings();
    drawn = drawn && marked && this->RenderBlendPass(ren, act, hit, true, false, true);
    in.PeelMask.GetTexture()->Deactivate();
    if (!drawn)
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// Function blend refinement: move the hits to the roots of their summed polynomials and
// blend again there, FunctionBlendRefinementIterations times, ping-ponging between
// REFINED_HIT and HIT (pass 1's hits are not needed after the first); the resolve reads
// the last.
bool vtkSLIMMapper::RenderRefinePass(vtkRenderer* ren, vtkActor* act)
{
  auto& in = *this->Internals;
  vtkOpenGLState* ostate = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow())->GetState();
  ostate->PushFramebufferBindings();
  for (int iteration = 0; iteration < this->FunctionBlendRefinementIterations; ++iteration)
  {
    vtkTextureObject* hit = in.Targets.Get(vtkSLIMRenderTargets::HIT);
    vtkTextureObject* refined = in.Targets.Get(vtkSLIMRenderTargets::REFINED_HIT);
    vtkTextureObject* from = iteration % 2 ? refined : hit;
    vtkTextureObject* to = iteration % 2 ? hit : refined;
    if (!this->RenderRefineQuad(ren, from, in.Targets.FramebufferOf(to), 1, 0, iteration > 0, 0.0f))
    {
      ostate->PopFramebufferBindings();
      return true; // the refinement did not build: the unrefined blend stands
    }
    if (!this->RenderBlendPass(ren, act, to, false, true))
    {
      ostate->PopFramebufferBindings();
      return false;
    }
    in.ResolveHit = to;
  }
  ostate->PopFramebufferBindings();
  return true;
}

//------------------------------------------------------------------------------
// Pass 3: divide the sums, move each pixel's hit to the blended surface, shade it with
// VTK's lighting code and write its depth, into whatever framebuffer the renderer (or a
// render pass) has bound. Pixels with no hit keep what was there.
bool vtkSLIMMapper::RenderResolvePass(vtkRenderer* ren, vtkActor* act)
{
  auto& in = *this->Internals;
  auto* renWin = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTestSaver(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(ostate);
  vtkOpenGLState::ScopedglDepthMask depthMaskSaver(ostate);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_LEQUAL);
  ostate->vtkglDepthMask(GL_TRUE);
  vtkTextureObject* gradient = in.Targets.Get(vtkSLIMRenderTargets::ACCUM_GRADIENT);
  vtkTextureObject* offset = in.Targets.Get(vtkSLIMRenderTargets::ACCUM_OFFSET);
  vtkTextureObject* curvature = in.Targets.Get(vtkSLIMRenderTargets::ACCUM_CURVATURE);
  // Every sampler is bound: one left on a unit that holds a texture of another type would
  // make the draw invalid.
  vtkTextureObject* curvatureOrOffset = curvature ? curvature : offset;
  vtkTextureObject* levels = in.Nodes.GetLevelTexture(renWin);
  const bool scalarColors = this->UsesScalarColors() && in.Targets.GetOffsetComponents() != 1;
  std::vector<vtkTextureObject*> textures = { in.ResolveHit, gradient, offset };
  if (curvature)
  {
    textures.push_back(curvature);
  }
  if (levels)
  {
    textures.push_back(levels);
  }
  vtkTextureObject* colorTable = scalarColors ? this->UpdateColorTable(renWin) : nullptr;
  if (colorTable)
  {
    textures.push_back(colorTable);
  }
  for (vtkTextureObject* t : textures)
  {
    t->Activate();
  }
  this->UpdateShaders(in.ResolveBO, ren, act);
  vtkShaderProgram* program = in.ResolveBO.Program;
  if (program)
  {
    if (scalarColors)
    {
      program->SetUniformi("slimColorTable", colorTable->GetTextureUnit());
    }
    if (levels)
    {
      program->SetUniformi("slimLevels", levels->GetTextureUnit());
    }
    program->SetUniformi("slimNearestHit", in.ResolveHit->GetTextureUnit());
    program->SetUniformi("slimAccumGradient", gradient->GetTextureUnit());
    program->SetUniformi("slimAccumOffset", offset->GetTextureUnit());
    program->SetUniformi("slimAccumCurvature", curvatureOrOffset->GetTextureUnit());
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }
  else
  {
    vtkErrorMacro("The resolve shader did not build; nothing drawn.");
  }
  for (auto t = textures.rbegin(); t != textures.rend(); ++t)
  {
    (*t)->Deactivate();
  }
  return program != nullptr;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkSLIMMapper::UpdateColorTable(vtkOpenGLRenderWindow* win)
{
  vtkScalarsToColors* lut = this->GetLookupTable();
  // As vtkMapper::MapScalars: the mapper's range unless the table's own is asked for, and
  // a default table built on first use.
  if (!this->UseLookupTableScalarRange)
  {
    lut->SetRange(this->ScalarRange);
  }
  lut->Build();
  return this->Internals->ColorTable.Update(win, lut, std::max(lut->GetMTime(), this->GetMTime()));
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::RenderPieceFinish(vtkRenderer* ren, vtkActor* act)
{
  // The base times its own draw on the CPU now and then (by cell count) and would replace
  // the GPU frame time this mapper measures.
  const double timeToDraw = this->TimeToDraw;
  this->Superclass::RenderPieceFinish(ren, act);
  this->TimeToDraw = timeToDraw;
}

//------------------------------------------------------------------------------
int vtkSLIMMapper::AddLevelsToLODProp3D(vtkLODProp3D* prop,
  vtkPolyData* tree,
  vtkProperty* property,
  vtkIdList* lodIds)
{
  if (lodIds)
  {
    lodIds->Reset();
  }
  if (!prop || !vtkSLIMTree::IsValid(tree))
  {
    vtkGenericWarningMacro("AddLevelsToLODProp3D needs a vtkLODProp3D and a valid SLIM tree: "
      << vtkSLIMTree::Check(tree));
    return 0;
  }
  const int levels = vtkSLIMTree::GetMaximumLevel(tree) + 1;
  for (int level = 0; level < levels; ++level)
  {
    vtkNew<vtkSLIMMapper> mapper;
    mapper->SetInputData(tree);
    if (level + 1 == levels)
    {
      mapper->GetTreeCut()->SetModeToLeaves();
    }
    else
    {
      mapper->GetTreeCut()->SetModeToLevel();
      mapper->GetTreeCut()->SetLevel(level);
    }
    // Unknown times: vtkLODProp3D measures each level when it first renders it.
    const int id = property ? prop->AddLOD(mapper, property, 0.0) : prop->AddLOD(mapper, 0.0);
    // vtkLODProp3D prefers lower levels: the leaves are level 0, the roots the highest.
    prop->SetLODLevel(id, static_cast<double>(levels - 1 - level));
    if (lodIds)
    {
      lodIds->InsertNextId(id);
    }
  }
  return levels;
}

//------------------------------------------------------------------------------
bool vtkSLIMMapper::UpdateCut(vtkActor* act)
{
  auto& in = *this->Internals;
  vtkSLIMTreeCut* cut = in.Cut;
  // Level of detail: adapt the thresholds to the time the renderer allots.
  const int mode = cut->GetMode();
  const bool screen = mode == vtkSLIMTreeCut::SCREEN_RADIUS || mode == vtkSLIMTreeCut::SCREEN_ERROR;
  const double still = cut->GetPixelThreshold();
  double scale = 1.0;
  if (!in.Drawn.GetUsesNodeIds() && screen && this->AdaptPixelThreshold && still > 0.0)
  {
    const double allotted = act->GetAllocatedRenderTime();
    if (allotted < 1.0 && this->LastFrameTime > 0.0)
    {
      const double maximum = std::max(this->MaximumPixelThreshold / still, 1.0);
      scale = std::max(this->EffectivePixelThreshold / still, 1.0);
      if (this->LastFrameTime > allotted)
      {
        scale = std::min(scale * 1.5, maximum);
      }
      else if (this->LastFrameTime < 0.5 * allotted)
      {
        scale = std::max(scale / 1.25, 1.0);
      }
    }
  }
  this->EffectivePixelThreshold = still * scale;
  cut->SetThresholdScale(scale);
  // Culling must keep every node that can reach a pixel: the blend sphere in pass 2.
  cut->SetCullRadiusFactor(std::max(1.0, this->BlendRadiusFactor));

  const size_t ignored = in.Drawn.Select(cut,
    cut->GetFrustumCulling() || screen,
    this->CurrentInput,
    in.Nodes,
    in.Frame,
    in.NearestHitBO.IBO);
  if (ignored && !in.WarnedIds)
  {
    in.WarnedIds = true;
    vtkWarningMacro(<< ignored << " node ids are not in the tree and are ignored.");
  }
  this->LastCutTime = in.Drawn.GetCutTime();
  this->NumberOfCulledNodes = in.Drawn.GetNumberOfCulledNodes();
  this->NumberOfVisitedNodes = in.Drawn.GetNumberOfVisitedNodes();
  // Non-zero counts make the base bind the VAO of every pass (and attributes).
  const size_t count = in.Drawn.GetCount();
  for (vtkOpenGLHelper* bo : in.Helpers())
  {
    if (bo != &in.NearestHitBO)
    {
      bo->IBO->IndexCount = bo == &in.ResolveBO ? 4 : count;
    }
  }
  return count > 0;
}

//------------------------------------------------------------------------------
bool vtkSLIMMapper::GetSurfaceBuffers(vtkImageData* buffers)
{
  auto& in = *this->Internals;
  // A frame that drew no node left the targets as they were: its surface has no hit.
  const bool empty = in.LastFrameEmpty;
  const vtkSLIMRenderTargets& targets = in.Targets;
  if (!buffers ||
    (!empty &&
      (!in.LastWindow || !targets.Get(vtkSLIMRenderTargets::HIT_FBO) || targets.GetWidth() <= 0)))
  {
    return false;
  }
  const int w = empty ? in.Frame.ViewportSize[0] : targets.GetWidth();
  const int h = empty ? in.Frame.ViewportSize[1] : targets.GetHeight();
  if (empty)
  {
    vtkSLIMSurfaceBuffers::Reconstruct(
      in.Frame, w, h, nullptr, nullptr, nullptr, 1, nullptr, this->ProximityFactor, buffers);
    return true;
  }
  in.ReadSurface(
    in.LastWindow, this->ProximityFactor, this->RefinedHits(), this->HitsGate(), buffers);
  return true;
}

//------------------------------------------------------------------------------
double vtkSLIMMapper::GetPassTime(int pass) const
{
  return this->Internals->Timers.GetPassTime(pass);
}

//------------------------------------------------------------------------------
vtkIdType vtkSLIMMapper::GetPassFragments(int pass) const
{
  return this->Internals->Timers.GetPassFragments(pass);
}

//------------------------------------------------------------------------------
vtkIdType vtkSLIMMapper::GetPeelPrimitives() const
{
  return this->Internals->PeelPrimitives;
}

//------------------------------------------------------------------------------
double vtkSLIMMapper::GetEffectivePointSpriteSize() const
{
  return this->Internals->MaxPointSize;
}

//------------------------------------------------------------------------------
double vtkSLIMMapper::GetPointSpriteMargin() const
{
  return this->Internals->PointSizeMargin;
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* modes[] = {
    "Shaded", "Normal", "Depth", "NodeId", "WeightSum", "Level", "SupportSpheres", "Billboards"
  };
  os << indent << "DisplayMode: " << modes[this->DisplayMode] << "\n";
  os << indent << "BlendRadiusFactor: " << this->BlendRadiusFactor << "\n";
  os << indent << "ProximityFactor: " << this->ProximityFactor << "\n";
  os << indent << "HitsBlendGate: " << this->HitsBlendGate << "\n";
  os << indent << "WeightExponent: " << this->WeightExponent << "\n";
  os << indent << "FunctionBlendRefinement: " << (this->FunctionBlendRefinement ? "On" : "Off")
     << "\n";
  os << indent << "FunctionBlendRefinementIterations: " << this->FunctionBlendRefinementIterations
     << "\n";
  os << indent << "BlendMode: " << (this->BlendMode == BLEND_FUNCTIONS ? "Functions" : "Hits")
     << "\n";
  os << indent << "Orientation: " << this->Orientation << "\n";
  os << indent << "TreeCut:\n";
  this->Internals->Cut->PrintSelf(os, indent.GetNextIndent());
  os << indent << "UsesNodeIds: " << (this->Internals->Drawn.GetUsesNodeIds() ? "On" : "Off")
     << " (" << this->Internals->Drawn.GetNumberOfNodeIds() << " ids)\n";
  os << indent << "AdaptPixelThreshold: " << (this->AdaptPixelThreshold ? "On" : "Off") << "\n";
  os << indent << "MaximumPixelThreshold: " << this->MaximumPixelThreshold << "\n";
  os << indent << "NumberOfCulledNodes: " << this->NumberOfCulledNodes << "\n";
  os << indent << "EffectivePixelThreshold: " << this->EffectivePixelThreshold << "\n";
  os << indent << "LastCutTime: " << this->LastCutTime << " ms\n";
  os << indent << "LastFrameTime: " << this->LastFrameTime << " s\n";
  os << indent << "NumberOfDrawnNodes: " << this->NumberOfDrawnNodes << "\n";
  os << indent << "MeasurePasses: " << (this->MeasurePasses ? "On" : "Off") << "\n";
  os << indent << "PeelCulling: " << (this->PeelCulling ? "On" : "Off") << "\n";
  os << indent << "SplitSharpNodes: " << (this->SplitSharpNodes ? "On" : "Off") << "\n";
  os << indent << "MaximumPointSpriteSize: " << this->MaximumPointSpriteSize << "\n";
}
