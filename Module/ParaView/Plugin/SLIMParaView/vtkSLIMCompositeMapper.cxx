// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMCompositeMapper.h"

#include "vtkBoundingBox.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkSLIMMapper.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMTreeCut.h"
#include "vtkSLIMTreePartition.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>

vtkStandardNewMacro(vtkSLIMCompositeMapper);

namespace
{
// The copy of a clipped piece into the bound framebuffer.
const char* ClipFS = R"GLSL(//VTK::System::Dec
in vec2 texCoord;
uniform sampler2D slimClipColor;
uniform sampler2D slimClipDepth;
uniform mat4 slimNDCToWorld;
uniform vec3 slimBoxMin;
uniform vec3 slimBoxMax;
uniform vec3 slimFrameU; // the rows of the frame the box is in
uniform vec3 slimFrameV;
uniform vec3 slimFrameW;
uniform vec2 slimViewportOrigin;
uniform vec2 slimViewportSize;
//VTK::Output::Dec
void main()
{
  // texCoord spans the viewport; the targets are in window pixels.
  ivec2 pixel = ivec2(slimViewportOrigin + texCoord * slimViewportSize);
  float depth = texelFetch(slimClipDepth, pixel, 0).r;
  if (depth >= 1.0)
  {
    discard;
  }
  vec2 ndc = texCoord * 2.0 - 1.0;
  vec4 world = slimNDCToWorld * vec4(ndc, 2.0 * depth - 1.0, 1.0);
  vec3 w = world.xyz / world.w;
  vec3 p = vec3(dot(slimFrameU, w), dot(slimFrameV, w), dot(slimFrameW, w));
  if (any(lessThan(p, slimBoxMin)) || any(greaterThan(p, slimBoxMax)))
  {
    discard;
  }
  gl_FragData[0] = texelFetch(slimClipColor, pixel, 0);
  gl_FragDepth = depth;
}
)GLSL";

struct Leaf
{
  vtkSmartPointer<vtkSLIMMapper> Mapper;
  vtkPolyData* Data = nullptr;
  bool Clip = false;
  double Box[6] = { 0, 0, 0, 0, 0, 0 };            // grown by the margin
  double Frame[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 }; // the box's axes (rows)
};

// The region of a partitioned piece, grown by its margin, and the frame its box is in (the
// identity for a piece without one); false for a whole tree.
bool RegionOf(vtkPolyData* tree, double box[6], double frame[9])
{
  vtkFieldData* fd = tree->GetFieldData();
  vtkDataArray* bounds = fd->GetArray(vtkSLIMTreePartition::RegionBoundsArrayName());
  vtkDataArray* pieces = fd->GetArray(vtkSLIMTreePartition::NumberOfPiecesArrayName());
  vtkDataArray* margin = fd->GetArray(vtkSLIMTreePartition::RegionMarginArrayName());
  if (!bounds || bounds->GetNumberOfValues() != 6 || !pieces || pieces->GetComponent(0, 0) < 2)
  {
    return false;
  }
  vtkDataArray* axes = fd->GetArray(vtkSLIMTreePartition::RegionFrameArrayName());
  for (int k = 0; k < 9; ++k)
  {
    frame[k] = axes && axes->GetNumberOfValues() == 9 ? axes->GetComponent(k, 0) : (k % 4 == 0);
  }
  const double m = margin ? margin->GetComponent(0, 0) : 0.0;
  for (int k = 0; k < 3; ++k)
  {
    // Open sides stay beyond any surface point (and finite for the float uniforms).
    box[2 * k] = std::max(bounds->GetComponent(2 * k, 0) - m, -1e30);
    box[2 * k + 1] = std::min(bounds->GetComponent(2 * k + 1, 0) + m, 1e30);
  }
  return true;
}
} // namespace

struct vtkSLIMCompositeMapper::vtkInternals
{
  std::map<unsigned int, Leaf> Leaves; // by flat index
  // The clip's framebuffer, its targets and the copy pass.
  vtkSmartPointer<vtkOpenGLFramebufferObject> FBO;
  vtkSmartPointer<vtkTextureObject> Color;
  vtkSmartPointer<vtkTextureObject> Depth;
  std::unique_ptr<vtkOpenGLQuadHelper> Copy;
  vtkOpenGLRenderWindow* Window = nullptr;
  bool WarnedGhostReach = false;

  void Release(vtkWindow* win)
  {
    for (auto* t : { this->Color.Get(), this->Depth.Get() })
    {
      if (t)
      {
        t->ReleaseGraphicsResources(win);
      }
    }
    if (this->FBO)
    {
      this->FBO->ReleaseGraphicsResources(win);
    }
    this->FBO = nullptr;
    this->Color = this->Depth = nullptr;
    this->Copy.reset();
    this->Window = nullptr;
  }

  // Targets of at least w x h in `win`'s context; false when they cannot be allocated.
  bool Prepare(vtkOpenGLRenderWindow* win, int w, int h)
  {
    if (this->Window != win)
    {
      this->Release(this->Window);
    }
    if (!this->FBO)
    {
      this->Window = win;
      this->Color = vtkSmartPointer<vtkTextureObject>::New();
      this->Color->SetContext(win);
      this->Depth = vtkSmartPointer<vtkTextureObject>::New();
      this->Depth->SetContext(win);
      if (!this->Color->Allocate2D(w, h, 4, VTK_UNSIGNED_CHAR) ||
        !this->Depth->AllocateDepth(w, h, vtkTextureObject::Float32))
      {
        this->Release(win);
        return false;
      }
      vtkOpenGLState* ostate = win->GetState();
      ostate->PushFramebufferBindings();
      this->FBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      this->FBO->SetContext(win);
      this->FBO->Bind();
      this->FBO->AddColorAttachment(0, this->Color);
      this->FBO->AddDepthAttachment(this->Depth);
      ostate->PopFramebufferBindings();
    }
    else if (static_cast<int>(this->Color->GetWidth()) != w ||
      static_cast<int>(this->Color->GetHeight()) != h)
    {
      this->Color->Resize(w, h);
      this->Depth->Resize(w, h);
    }
    return true;
  }
};

//------------------------------------------------------------------------------
vtkSLIMCompositeMapper::vtkSLIMCompositeMapper()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkSLIMCompositeMapper::~vtkSLIMCompositeMapper() = default;

//------------------------------------------------------------------------------
void vtkSLIMCompositeMapper::Configure(vtkSLIMMapper* m)
{
  m->SetDisplayMode(this->DisplayMode);
  m->SetBlendMode(this->BlendMode);
  m->SetBlendRadiusFactor(this->BlendRadiusFactor);
  m->SetHitsBlendGate(this->HitsBlendGate);
  m->SetMeasurePasses(this->MeasurePasses);
  vtkSLIMTreeCut* cut = m->GetTreeCut();
  cut->SetMode(this->CutMode);
  switch (this->CutMode)
  {
    case vtkSLIMTreeCut::LEVEL:
      cut->SetLevel(static_cast<int>(this->CutThreshold));
      break;
    case vtkSLIMTreeCut::ERROR_THRESHOLD:
      cut->SetErrorThreshold(this->CutThreshold);
      break;
    case vtkSLIMTreeCut::SCREEN_RADIUS:
      cut->SetPixelThreshold(this->CutThreshold);
      break;
    case vtkSLIMTreeCut::SCREEN_ERROR:
      cut->SetErrorPixelThreshold(this->CutThreshold);
      break;
    default:
      break;
  }
  // vtkMapper's colouring, as ParaView's representation set it on this mapper.
  m->SetLookupTable(this->GetLookupTable());
  m->SetScalarVisibility(this->GetScalarVisibility());
  m->SetScalarMode(this->GetScalarMode());
  m->SetColorMode(this->GetColorMode());
  m->SetScalarRange(this->GetScalarRange());
  m->SetUseLookupTableScalarRange(this->GetUseLookupTableScalarRange());
  m->SetInterpolateScalarsBeforeMapping(this->GetInterpolateScalarsBeforeMapping());
  m->SetArrayAccessMode(this->GetArrayAccessMode());
  m->SetArrayName(this->GetArrayName());
  m->SetArrayId(this->GetArrayId());
  m->SetArrayComponent(this->GetArrayComponent());
  m->SetStatic(this->GetStatic());
}

//------------------------------------------------------------------------------
int vtkSLIMCompositeMapper::SyncLeaves()
{
  vtkInternals& in = *this->Internals;
  std::map<unsigned int, Leaf> previous;
  previous.swap(in.Leaves);
  auto add = [&](unsigned int index, vtkDataObject* obj)
  {
    vtkPolyData* tree = vtkPolyData::SafeDownCast(obj);
    if (!tree || tree->GetNumberOfPoints() == 0)
    {
      return;
    }
    Leaf leaf;
    auto old = previous.find(index);
    if (old != previous.end())
    {
      leaf.Mapper = old->second.Mapper;
    }
    else
    {
      leaf.Mapper = vtkSmartPointer<vtkSLIMMapper>::New();
    }
    leaf.Data = tree;
    if (leaf.Mapper->GetInput() != tree)
    {
      leaf.Mapper->SetInputData(tree);
    }
    leaf.Clip = this->ClipToRegion && RegionOf(tree, leaf.Box, leaf.Frame);
    vtkDataArray* reach =
      tree->GetFieldData()->GetArray(vtkSLIMTreePartition::GhostRadiusFactorArrayName());
    if (leaf.Clip && reach && reach->GetComponent(0, 0) < this->BlendRadiusFactor &&
      !in.WarnedGhostReach)
    {
      vtkWarningMacro("BlendRadiusFactor " << this->BlendRadiusFactor
                                           << " exceeds the pieces' ghost reach "
                                           << reach->GetComponent(0, 0)
                                           << ": the blend near region borders is incomplete "
                                              "(raise the reader's GhostRadiusFactor)");
      in.WarnedGhostReach = true;
    }
    this->Configure(leaf.Mapper);
    in.Leaves[index] = leaf;
  };
  vtkDataObject* input = this->GetInputDataObject(0, 0);
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      add(it->GetCurrentFlatIndex(), it->GetCurrentDataObject());
    }
  }
  else if (input)
  {
    add(0, input);
  }
  for (auto& old : previous)
  {
    if (in.Leaves.find(old.first) == in.Leaves.end() && in.Window)
    {
      old.second.Mapper->ReleaseGraphicsResources(in.Window);
    }
  }
  return static_cast<int>(in.Leaves.size());
}

//------------------------------------------------------------------------------
void vtkSLIMCompositeMapper::ComputeBounds()
{
  vtkBoundingBox box;
  this->SyncLeaves();
  for (auto& entry : this->Internals->Leaves)
  {
    double b[6];
    entry.second.Mapper->GetBounds(b);
    if (vtkMath::AreBoundsInitialized(b))
    {
      box.AddBounds(b);
    }
  }
  if (box.IsValid())
  {
    box.GetBounds(this->Bounds);
  }
  else
  {
    vtkMath::UninitializeBounds(this->Bounds);
  }
  this->BoundsMTime.Modified();
}

//------------------------------------------------------------------------------
void vtkSLIMCompositeMapper::Render(vtkRenderer* ren, vtkActor* act)
{
  vtkInternals& in = *this->Internals;
  if (!this->Static)
  {
    this->Update();
  }
  this->NumberOfLeaves = this->SyncLeaves();
  this->NumberOfDrawnNodes = 0;
  auto* win = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!win)
  {
    return;
  }
  vtkOpenGLState* ostate = win->GetState();
  const auto start = std::chrono::steady_clock::now();
  for (auto& entry : in.Leaves)
  {
    Leaf& leaf = entry.second;
    if (!leaf.Clip)
    {
      leaf.Mapper->Render(ren, act);
      this->NumberOfDrawnNodes += leaf.Mapper->GetNumberOfDrawnNodes();
      continue;
    }
    int vp[4];
    ostate->vtkglGetIntegerv(GL_VIEWPORT, vp);
    const int w = std::max(vp[0] + vp[2], 1);
    const int h = std::max(vp[1] + vp[3], 1);
    if (!in.Prepare(win, w, h))
    {
      vtkErrorMacro("cannot allocate the " << w << "x" << h << " region-clip targets");
      return;
    }
    // The piece, alone, into the clip targets.
    ostate->PushFramebufferBindings();
    in.FBO->Bind();
    in.FBO->ActivateDrawBuffer(0);
    {
      vtkOpenGLState::ScopedglClearColor clearColor(ostate);
      vtkOpenGLState::ScopedglDepthMask depthMask(ostate);
      ostate->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
      ostate->vtkglDepthMask(GL_TRUE);
      ostate->vtkglClearDepth(1.0);
      ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    leaf.Mapper->Render(ren, act);
    this->NumberOfDrawnNodes += leaf.Mapper->GetNumberOfDrawnNodes();
    ostate->PopFramebufferBindings();

    // Its pixels inside the region, with their depth, into the bound framebuffer.
    if (!in.Copy)
    {
      in.Copy.reset(new vtkOpenGLQuadHelper(win, nullptr, ClipFS, ""));
    }
    else
    {
      win->GetShaderCache()->ReadyShaderProgram(in.Copy->Program);
    }
    vtkShaderProgram* program = in.Copy->Program;
    if (!program)
    {
      vtkErrorMacro("the region-clip shader does not build");
      return;
    }
    vtkMatrix4x4* wcvc;
    vtkMatrix3x3* normal;
    vtkMatrix4x4* vcdc;
    vtkMatrix4x4* wcdc;
    static_cast<vtkOpenGLCamera*>(ren->GetActiveCamera())
      ->GetKeyMatrices(ren, wcvc, normal, vcdc, wcdc);
    vtkNew<vtkMatrix4x4> dcwc; // GL layout, as VTK's key matrices
    vtkMatrix4x4::Invert(wcdc, dcwc);
    in.Color->Activate();
    in.Depth->Activate();
    program->SetUniformi("slimClipColor", in.Color->GetTextureUnit());
    program->SetUniformi("slimClipDepth", in.Depth->GetTextureUnit());
    program->SetUniformMatrix("slimNDCToWorld", dcwc);
    const float boxMin[3] = { static_cast<float>(leaf.Box[0]),
      static_cast<float>(leaf.Box[2]),
      static_cast<float>(leaf.Box[4]) };
    const float boxMax[3] = { static_cast<float>(leaf.Box[1]),
      static_cast<float>(leaf.Box[3]),
      static_cast<float>(leaf.Box[5]) };
    program->SetUniform3f("slimBoxMin", boxMin);
    program->SetUniform3f("slimBoxMax", boxMax);
    const char* const rows[3] = { "slimFrameU", "slimFrameV", "slimFrameW" };
    for (int r = 0; r < 3; ++r)
    {
      const float row[3] = { static_cast<float>(leaf.Frame[3 * r]),
        static_cast<float>(leaf.Frame[3 * r + 1]),
        static_cast<float>(leaf.Frame[3 * r + 2]) };
      program->SetUniform3f(rows[r], row);
    }
    const float origin[2] = { static_cast<float>(vp[0]), static_cast<float>(vp[1]) };
    const float size[2] = { static_cast<float>(std::max(vp[2], 1)),
      static_cast<float>(std::max(vp[3], 1)) };
    program->SetUniform2f("slimViewportOrigin", origin);
    program->SetUniform2f("slimViewportSize", size);
    {
      vtkOpenGLState::ScopedglEnableDisable depthTest(ostate, GL_DEPTH_TEST);
      vtkOpenGLState::ScopedglEnableDisable blend(ostate, GL_BLEND);
      vtkOpenGLState::ScopedglDepthMask depthMask(ostate);
      vtkOpenGLState::ScopedglDepthFunc depthFunc(ostate);
      ostate->vtkglEnable(GL_DEPTH_TEST);
      ostate->vtkglDisable(GL_BLEND);
      ostate->vtkglDepthMask(GL_TRUE);
      ostate->vtkglDepthFunc(GL_LEQUAL);
      in.Copy->Render();
    }
    in.Color->Deactivate();
    in.Depth->Deactivate();
  }
  if (const char* stats = std::getenv("SLIM_PARAVIEW_STATS"))
  {
    this->WriteStatistics(stats,
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
}

//------------------------------------------------------------------------------
void vtkSLIMCompositeMapper::WriteStatistics(const char* prefix, double milliseconds)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int rank = controller ? controller->GetLocalProcessId() : 0;
  vtkIdType nodes = 0;
  vtkIdType ghosts = 0;
  for (const auto& entry : this->Internals->Leaves)
  {
    vtkPolyData* tree = entry.second.Data;
    nodes += tree->GetNumberOfPoints();
    if (vtkDataArray* kind = tree->GetPointData()->GetArray(vtkSLIMTreePartition::GhostArrayName()))
    {
      for (vtkIdType i = 0; i < kind->GetNumberOfTuples(); ++i)
      {
        ghosts += kind->GetComponent(i, 0) == vtkSLIMTreePartition::GHOST;
      }
    }
  }
  std::ofstream out(std::string(prefix) + "." + std::to_string(rank), std::ios::app);
  out << "{\"rank\": " << rank << ", \"leaves\": " << this->NumberOfLeaves
      << ", \"nodes\": " << nodes << ", \"ghost_nodes\": " << ghosts
      << ", \"drawn_nodes\": " << this->NumberOfDrawnNodes << ", \"cpu_ms\": " << milliseconds;
  static const char* const names[] = { "hit", "blend", "resolve" };
  for (int pass = 0; pass < 3; ++pass)
  {
    out << ", \"" << names[pass] << "_ms\": " << this->GetPassTime(pass) << ", \"" << names[pass]
        << "_fragments\": " << this->GetPassFragments(pass);
  }
  out << "}\n";
}

//------------------------------------------------------------------------------
double vtkSLIMCompositeMapper::GetPassTime(int pass) const
{
  double sum = 0.0;
  for (const auto& entry : this->Internals->Leaves)
  {
    sum += std::max(entry.second.Mapper->GetPassTime(pass), 0.0);
  }
  return sum;
}

//------------------------------------------------------------------------------
vtkIdType vtkSLIMCompositeMapper::GetPassFragments(int pass) const
{
  vtkIdType sum = -1;
  for (const auto& entry : this->Internals->Leaves)
  {
    const vtkIdType f = entry.second.Mapper->GetPassFragments(pass);
    if (f >= 0)
    {
      sum = std::max<vtkIdType>(sum, 0) + f;
    }
  }
  return sum;
}

//------------------------------------------------------------------------------
void vtkSLIMCompositeMapper::ReleaseGraphicsResources(vtkWindow* win)
{
  for (auto& entry : this->Internals->Leaves)
  {
    entry.second.Mapper->ReleaseGraphicsResources(win);
  }
  this->Internals->Release(win);
  this->Superclass::ReleaseGraphicsResources(win);
}

//------------------------------------------------------------------------------
void vtkSLIMCompositeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DisplayMode: " << this->DisplayMode << "\n";
  os << indent << "BlendMode: " << this->BlendMode << "\n";
  os << indent << "BlendRadiusFactor: " << this->BlendRadiusFactor << "\n";
  os << indent << "HitsBlendGate: " << this->HitsBlendGate << "\n";
  os << indent << "CutMode: " << this->CutMode << "\n";
  os << indent << "CutThreshold: " << this->CutThreshold << "\n";
  os << indent << "ClipToRegion: " << this->ClipToRegion << "\n";
  os << indent << "MeasurePasses: " << this->MeasurePasses << "\n";
}
