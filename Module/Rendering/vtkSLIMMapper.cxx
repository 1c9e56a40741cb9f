// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkHardwareSelector.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkLODProp3D.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLActor.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLIndexBufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMTreeCut.h"
#include "vtkSLIMTreeDataCache.h"
#include "vtkScalarsToColors.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtk_glew.h"

#include "vtkSLIMBillboardBound.h"
#include "vtkSLIMBillboardGS.h"
#include "vtkSLIMBillboardMath.h"
#include "vtkSLIMBillboardVS.h"
#include "vtkSLIMBlendFS.h"
#include "vtkSLIMBlendMath.h"
#include "vtkSLIMMathMacros.h"
#include "vtkSLIMNearestHitFS.h"
#include "vtkSLIMRayQuadric.h"
#include "vtkSLIMRayQuadricMath.h"
#include "vtkSLIMRefineFS.h"
#include "vtkSLIMResolveDec.h"
#include "vtkSLIMResolveDepthImpl.h"
#include "vtkSLIMResolveModeImpl.h"
#include "vtkSLIMResolveNormalImpl.h"
#include "vtkSLIMResolvePositionImpl.h"
#include "vtkSLIMResolveVS.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

// `source` with each //SLIM::<Name>::Dec tag replaced by the embedded glsl/vtkSLIM<Name>.glsl,
// the tags of the inserted files too (vtkSLIMShaderMath.h: the math files shared with C++).
std::string ExpandSLIMIncludes(std::string source)
{
  static const std::pair<const char*, const char*> files[] = {
    { "//SLIM::BillboardBound::Dec", vtkSLIMBillboardBound },
    { "//SLIM::BillboardMath::Dec", vtkSLIMBillboardMath },
    { "//SLIM::BlendMath::Dec", vtkSLIMBlendMath },
    { "//SLIM::MathMacros::Dec", vtkSLIMMathMacros },
    { "//SLIM::RayQuadric::Dec", vtkSLIMRayQuadric },
    { "//SLIM::RayQuadricMath::Dec", vtkSLIMRayQuadricMath },
  };
  // Files include one another at most a few levels deep.
  for (int depth = 0, expanded = 1; expanded && depth < 8; ++depth)
  {
    expanded = 0;
    for (const auto& file : files)
    {
      expanded += vtkShaderProgram::Substitute(source, file.first, file.second) ? 1 : 0;
    }
  }
  return source;
}

// The root nearest 0 of a s^2 + b s + c (p = a, b, c): the function blend's offset along
// the ray; the linear (Newton) step where there is no real root. As the resolve shader.
double SummedPolynomialRoot(const float* p)
{
  const double a = p[0], b = p[1], c = p[2];
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0)
  {
    return b != 0.0 ? -c / b : 0.0;
  }
  const double q = -0.5 * (b + (b >= 0.0 ? std::sqrt(disc) : -std::sqrt(disc)));
  return q != 0.0 ? c / q : 0.0;
}

// A float render target of `components` (1, 2 or 4) channels.
vtkSmartPointer<vtkTextureObject> MakeFloatTarget(vtkOpenGLRenderWindow* win,
  int w,
  int h,
  int components)
{
  static const GLenum internal[] = { GL_R32F, GL_RG32F, GL_RGBA32F, GL_RGBA32F };
  static const GLenum format[] = { GL_RED, GL_RG, GL_RGBA, GL_RGBA };
  auto t = vtkSmartPointer<vtkTextureObject>::New();
  t->SetContext(win);
  t->SetInternalFormat(internal[components - 1]);
  t->SetFormat(format[components - 1]);
  t->SetDataType(GL_FLOAT);
  t->SetMinificationFilter(vtkTextureObject::Nearest);
  t->SetMagnificationFilter(vtkTextureObject::Nearest);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->Allocate2D(w, h, components, VTK_FLOAT);
  return t;
}
} // namespace

//------------------------------------------------------------------------------
namespace
{
// The float copies of a tree's node data that the mapper uploads, shifted to the tree's
// centre. Mappers of one tree (the levels of AddLevelsToLODProp3D, several views) share
// one set, and so also their GPU buffers: the render window's VBO cache is keyed by array.
struct NodeArrays
{
  vtkSmartPointer<vtkFloatArray> Centers, Radii, CoefA, CoefB, CoefC, Levels;
  vtkSmartPointer<vtkFloatArray> Zeros; // the colouring values when not colouring
  double Shift[3] = { 0.0, 0.0, 0.0 };
  float MaxLevel = 0.0f;
};

// The node arrays of `tree`, built.
std::shared_ptr<NodeArrays> BuildNodeArrays(vtkPolyData* tree,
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
  return arrays;
}

// The arrays of `tree` as it is now (its MTime): those another mapper built, while one
// still holds them, or new ones.
std::shared_ptr<const NodeArrays> GetNodeArrays(vtkPolyData* tree,
  vtkDataArray* radius,
  vtkDataArray* coeffs,
  vtkDataArray* levels)
{
  static vtkSLIMTreeDataCache<NodeArrays> cache;
  return cache.Get(tree, 0.0, [&] { return BuildNodeArrays(tree, radius, coeffs, levels); });
}

} // namespace

struct vtkSLIMMapper::vtkInternals
{
  // Passes 1 and 2 draw each node as a point sprite (NearestHitBO, BlendBO) or, when its
  // square would exceed the largest point size, as a quad (the *QuadBO programs).
  vtkOpenGLHelper NearestHitBO;     // pass 1
  vtkOpenGLHelper NearestHitQuadBO; // pass 1, large nodes
  vtkOpenGLHelper BlendBO;          // pass 2
  vtkOpenGLHelper BlendQuadBO;      // pass 2, large nodes
  vtkOpenGLHelper ResolveBO;        // pass 3

  bool IsBillboardPass(const vtkOpenGLHelper* bo) const
  {
    return bo == &this->NearestHitBO || bo == &this->NearestHitQuadBO || bo == &this->BlendBO ||
      bo == &this->BlendQuadBO;
  }
  bool IsBlendPass(const vtkOpenGLHelper* bo) const
  {
    return bo == &this->BlendBO || bo == &this->BlendQuadBO;
  }
  bool IsQuadPass(const vtkOpenGLHelper* bo) const
  {
    return bo == &this->NearestHitQuadBO || bo == &this->BlendQuadBO;
  }
  std::vector<vtkOpenGLHelper*> Helpers()
  {
    return { &this->NearestHitBO,
      &this->NearestHitQuadBO,
      &this->BlendBO,
      &this->BlendQuadBO,
      &this->ResolveBO };
  }

  // Render targets, sized to the viewport.
  vtkSmartPointer<vtkOpenGLFramebufferObject> HitFBO;
  vtkSmartPointer<vtkOpenGLFramebufferObject> AccumFBO;
  vtkSmartPointer<vtkTextureObject> HitTexture;     // RG32F (t, node id + 1)
  vtkSmartPointer<vtkTextureObject> DepthTexture;   // pass 1's depth
  vtkSmartPointer<vtkTextureObject> AccumGradient;  // RGBA32F (sum w grad f, sum w)
  vtkSmartPointer<vtkTextureObject> AccumOffset;    // R32F sum w s; function blend: RGBA32F
  vtkSmartPointer<vtkTextureObject> AccumCurvature; // function blend: RGBA32F sum w M D
  vtkSmartPointer<vtkTextureObject> RefinedHit;     // function blend, refined: RG32F
  vtkSmartPointer<vtkOpenGLFramebufferObject> RefineFBO;
  std::unique_ptr<vtkOpenGLQuadHelper> RefineQuad;
  vtkTextureObject* ResolveHit = nullptr; // what the resolve reads: HitTexture or RefinedHit
  int TargetSize[2] = { 0, 0 };

  // Node buffers (owned so that the VBO cache keys stay valid; shared with the other
  // mappers of the same tree, see GetNodeArrays).
  std::shared_ptr<const NodeArrays> Nodes;
  // Scalar colouring (ScalarVisibility): the value of each node, its source, and the
  // lookup table sampled into a texture.
  vtkSmartPointer<vtkFloatArray> NodeScalars;
  vtkDataArray* ScalarSource = nullptr;
  vtkMTimeType ScalarSourceTime = 0;
  int ScalarComponent = -1; // -1: magnitude
  bool BuiltWithScalars = false;
  vtkSmartPointer<vtkTextureObject> ColorTable;
  vtkMTimeType ColorTableTime = 0;
  double ColorRange[2] = { 0.0, 1.0 };
  // Per-node levels for the LEVEL display mode (a buffer texture, no size limit of 2D).
  vtkSmartPointer<vtkOpenGLBufferObject> LevelBuffer;
  vtkSmartPointer<vtkTextureObject> LevelTexture;
  float MaxLevel = 0.0f;
  vtkIdType NumberOfNodes = 0;
  double Shift[3] = { 0.0, 0.0, 0.0 };
  // Of the drawn nodes (set with the uploaded cut): their shifted centres' box and their
  // largest radius, for MayNeedQuads.
  double CenterBounds[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  double MaxRadius = 0.0;
  double DrawnBounds[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 }; // the drawn spheres, shifted MC
  float ResolveRect[4] = { -1.0f, -1.0f, 1.0f, 1.0f };      // their screen bound, NDC
  bool TreeOriented = true;
  vtkPolyData* BuiltInput = nullptr;
  vtkTimeStamp BuildTime;
  vtkPolyData* BoundsInput = nullptr; // bounds cache of GetBounds()
  vtkTimeStamp BoundsTime;

  // The drawn subset: a cut of the tree, or explicit ids.
  vtkNew<vtkSLIMTreeCut> Cut;
  std::vector<unsigned int> ExplicitIds;
  bool WarnedIds = false;
  std::vector<unsigned int> Uploaded; // what the index buffer holds
  bool UploadValid = false;
  vtkMTimeType UploadedCut = 0; // the tree cut's CutTime of the uploaded indices (0: none)
  double TreeCutTime = 0.0;     // ms, the last computation of the tree cut
  size_t IndexCount = 0;

  // Whole-frame GPU time, read one frame late so that nothing waits (ping-pong queries).
  GLuint FrameQueries[2] = { 0, 0 };
  int FrameQueryIndex = 0;
  bool FrameQueryPending[2] = { false, false };

  // Per-frame matrices (GLSL orientation, not VTK's transposed storage).
  vtkNew<vtkMatrix4x4> MCVC, VCMC, VCDC, DCVC, MCDC;
  vtkNew<vtkMatrix3x3> GradientToVC;
  // The eye ray of pixel (x, y) of the viewport (gl_FragCoord convention): origin and
  // direction = M (1, x, y), in shifted model coordinates.
  double RayOrigin[3][3];
  double RayDirection[3][3];
  float ImplementationPointSize = 1.0f; // GL_POINT_SIZE_RANGE's maximum
  float PointSizeMargin = 1.0f / 64.0f; // pixels added to every point sprite
  float MaxPointSize = 1.0f;            // largest point sprite drawn this frame
  vtkOpenGLRenderWindow* PointSizeWindow = nullptr;
  bool DrawQuads[2] = { true, true };               // this frame needs the quad draws
  std::map<const vtkOpenGLHelper*, int> ShaderKeys; // variant each billboard program has
  int OffsetComponents = 1; // 1: sum w s; 2: and sum w v (scalar colours); 4: function blend // of
                            // AccumOffset: 1, or 4 (function blend)
  double RadiusScale = 1.0;
  int ViewportSize[2] = { 1, 1 };
  int ViewportOrigin[2] = { 0, 0 };
  int Parallel = 0;
  double DepthRange[2] = { 0.0, 1.0 };
  vtkNew<vtkMatrix4x4> VCWC;                   // for GetSurfaceBuffers
  float EyeMC[3] = { 0.0f, 0.0f, 0.0f };       // eye in (shifted) model coordinates
  float ViewDirMC[3] = { 0.0f, 0.0f, -1.0f };  // parallel view direction in MC
  vtkOpenGLRenderWindow* LastWindow = nullptr; // the context of the last frame
  bool LastFrameEmpty = false; // the last frame drew no node (its targets are stale)

  // GL queries of MeasurePasses: time elapsed and fragment-shader invocations per pass.
  GLuint TimeQueries[3] = { 0, 0, 0 };
  GLuint FragmentQueries[3] = { 0, 0, 0 };
  double PassTime[3] = { 0.0, 0.0, 0.0 };
  vtkIdType PassFragments[3] = { -1, -1, -1 };
  bool Measuring = false;

  void BeginPass(int pass)
  {
    if (!this->Measuring)
    {
      return;
    }
    if (!this->TimeQueries[0])
    {
      glGenQueries(3, this->TimeQueries);
      if (GLEW_ARB_pipeline_statistics_query)
      {
        glGenQueries(3, this->FragmentQueries);
      }
    }
    glBeginQuery(GL_TIME_ELAPSED, this->TimeQueries[pass]);
    if (this->FragmentQueries[0])
    {
      glBeginQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, this->FragmentQueries[pass]);
    }
  }

  void EndPass()
  {
    if (!this->Measuring)
    {
      return;
    }
    glEndQuery(GL_TIME_ELAPSED);
    if (this->FragmentQueries[0])
    {
      glEndQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB);
    }
  }

  void CollectPasses()
  {
    if (!this->Measuring)
    {
      return;
    }
    for (int pass = 0; pass < 3; ++pass)
    {
      GLuint64 ns = 0;
      glGetQueryObjectui64v(this->TimeQueries[pass], GL_QUERY_RESULT, &ns);
      this->PassTime[pass] = 1e-6 * static_cast<double>(ns);
      this->PassFragments[pass] = -1;
      if (this->FragmentQueries[0])
      {
        GLuint64 count = 0;
        glGetQueryObjectui64v(this->FragmentQueries[pass], GL_QUERY_RESULT, &count);
        this->PassFragments[pass] = static_cast<vtkIdType>(count);
      }
    }
  }

  void ReleaseQueries()
  {
    if (this->FrameQueries[0])
    {
      glDeleteQueries(2, this->FrameQueries);
      this->FrameQueries[0] = this->FrameQueries[1] = 0;
      this->FrameQueryPending[0] = this->FrameQueryPending[1] = false;
    }
    if (this->TimeQueries[0])
    {
      glDeleteQueries(3, this->TimeQueries);
    }
    if (this->FragmentQueries[0])
    {
      glDeleteQueries(3, this->FragmentQueries);
    }
    for (int i = 0; i < 3; ++i)
    {
      this->TimeQueries[i] = this->FragmentQueries[i] = 0;
    }
  }

  vtkInternals()
  {
    for (vtkOpenGLHelper* bo : this->Helpers())
    {
      bo->PrimitiveType = vtkOpenGLPolyDataMapper::PrimitiveTris;
    }
  }

  // The eye ray of the viewport's pixels as affine maps of (1, x, y): exact for
  // perspective and parallel projections (VTK's DCVC keeps w fixed on a plane of constant
  // NDC z). Perspective: origin at the eye, direction to the near-plane point; parallel:
  // origin on the near plane, direction -z of VC.
  void ComputeRays()
  {
    const double px[3][2] = { { 0.0, 0.0 }, { 1.0, 0.0 }, { 0.0, 1.0 } };
    double origin[3][3];
    double direction[3][3];
    for (int i = 0; i < 3; ++i)
    {
      const double ndc[4] = { 2.0 * px[i][0] / this->ViewportSize[0] - 1.0,
        2.0 * px[i][1] / this->ViewportSize[1] - 1.0,
        -1.0,
        1.0 };
      double q[4];
      this->DCVC->MultiplyPoint(ndc, q);
      // Parallel: the direction from the near to the far plane (not always -z: view
      // shear), scaled to -1 in z.
      const double farNdc[4] = { ndc[0], ndc[1], 1.0, 1.0 };
      double f[4];
      this->DCVC->MultiplyPoint(farNdc, f);
      const double along[3] = {
        f[0] / f[3] - q[0] / q[3], f[1] / f[3] - q[1] / q[3], f[2] / f[3] - q[2] / q[3]
      };
      const double dz = along[2] != 0.0 ? -along[2] : 1.0;
      const double originVC[4] = { this->Parallel ? q[0] / q[3] : 0.0,
        this->Parallel ? q[1] / q[3] : 0.0,
        this->Parallel ? q[2] / q[3] : 0.0,
        1.0 };
      const double dirVC[4] = { this->Parallel ? along[0] / dz : q[0] / q[3],
        this->Parallel ? along[1] / dz : q[1] / q[3],
        this->Parallel ? -1.0 : q[2] / q[3],
        0.0 };
      double o[4];
      double d[4];
      this->VCMC->MultiplyPoint(originVC, o);
      this->VCMC->MultiplyPoint(dirVC, d);
      for (int k = 0; k < 3; ++k)
      {
        origin[i][k] = o[k] / o[3];
        direction[i][k] = d[k];
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      this->RayOrigin[k][0] = origin[0][k];
      this->RayOrigin[k][1] = origin[1][k] - origin[0][k];
      this->RayOrigin[k][2] = origin[2][k] - origin[0][k];
      this->RayDirection[k][0] = direction[0][k];
      this->RayDirection[k][1] = direction[1][k] - direction[0][k];
      this->RayDirection[k][2] = direction[2][k] - direction[0][k];
    }
  }

  // Whether some drawn node, at `factor` times its radius, may project to a square
  // larger than the largest point sprite (then the quad draws run too). A bound over the
  // drawn nodes (the uploaded cut): the largest radius r, the nearest depth D and the farthest
  // distance |c| of the centres' bounding box; per axis the bound is P_aa W_a r |c| / (D^2 - r^2).
  bool MayNeedQuads(double factor) const
  {
    const double width = this->ViewportSize[0];
    const double height = this->ViewportSize[1];
    // The billboard square is at most the viewport plus a pixel.
    if (std::max(width, height) + 2.0 <= this->MaxPointSize)
    {
      return false;
    }
    const double r = this->MaxRadius * this->RadiusScale * factor;
    const double scale = std::max(std::abs(this->VCDC->GetElement(0, 0)) * width,
      std::abs(this->VCDC->GetElement(1, 1)) * height);
    double bound = 0.0;
    if (this->Parallel)
    {
      bound = scale * r;
    }
    else
    {
      double nearest = VTK_DOUBLE_MAX;
      double farthest = 0.0;
      for (int corner = 0; corner < 8; ++corner)
      {
        const double p[4] = { this->CenterBounds[(corner & 1) ? 1 : 0],
          this->CenterBounds[(corner & 2) ? 3 : 2],
          this->CenterBounds[(corner & 4) ? 5 : 4],
          1.0 };
        double v[4];
        this->MCVC->MultiplyPoint(p, v);
        nearest = std::min(nearest, -v[2]);
        farthest = std::max(farthest, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
      }
      if (nearest <= 1.001 * r)
      {
        return true;
      }
      bound = scale * r * farthest / (nearest * nearest - r * r);
    }
    return bound + 1.0 > this->MaxPointSize;
  }

  // The NDC rectangle that holds the projection of DrawnBounds (the whole viewport when
  // the box reaches behind the eye), a pixel of margin around it.
  void ComputeResolveRect()
  {
    double lo[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
    double hi[2] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    bool whole = false;
    for (int corner = 0; corner < 8 && !whole; ++corner)
    {
      const double p[4] = { this->DrawnBounds[(corner & 1) ? 1 : 0],
        this->DrawnBounds[(corner & 2) ? 3 : 2],
        this->DrawnBounds[(corner & 4) ? 5 : 4],
        1.0 };
      double clip[4];
      this->MCDC->MultiplyPoint(p, clip);
      if (clip[3] <= 1e-9 * std::abs(clip[2]) || clip[3] <= 0.0)
      {
        whole = true;
        break;
      }
      for (int a = 0; a < 2; ++a)
      {
        lo[a] = std::min(lo[a], clip[a] / clip[3]);
        hi[a] = std::max(hi[a], clip[a] / clip[3]);
      }
    }
    for (int a = 0; a < 2; ++a)
    {
      const double margin = 2.0 / this->ViewportSize[a];
      this->ResolveRect[a] = whole ? -1.0f : static_cast<float>(std::max(-1.0, lo[a] - margin));
      this->ResolveRect[a + 2] = whole ? 1.0f : static_cast<float>(std::min(1.0, hi[a] + margin));
    }
  }

  void ReleaseTargets(vtkWindow* win)
  {
    for (auto* fbo : { this->HitFBO.Get(), this->AccumFBO.Get() })
    {
      if (fbo)
      {
        fbo->ReleaseGraphicsResources(win);
      }
    }
    for (auto* t : { this->HitTexture.Get(),
           this->DepthTexture.Get(),
           this->AccumGradient.Get(),
           this->AccumOffset.Get(),
           this->AccumCurvature.Get() })
    {
      if (t)
      {
        t->ReleaseGraphicsResources(win);
      }
    }
    if (this->RefineFBO)
    {
      this->RefineFBO->ReleaseGraphicsResources(win);
      this->RefinedHit->ReleaseGraphicsResources(win);
    }
    if (this->RefineQuad)
    {
      this->RefineQuad->ReleaseGraphicsResources(win);
    }
    this->RefineQuad.reset();
    this->RefineFBO = nullptr;
    this->RefinedHit = nullptr;
    this->ResolveHit = nullptr;
    this->HitFBO = nullptr;
    this->AccumFBO = nullptr;
    this->HitTexture = nullptr;
    this->DepthTexture = nullptr;
    this->AccumGradient = nullptr;
    this->AccumOffset = nullptr;
    this->AccumCurvature = nullptr;
    this->TargetSize[0] = this->TargetSize[1] = 0;
  }

  // Create the FBOs lazily, resize them with the viewport.
  bool PrepareTargets(vtkOpenGLRenderWindow* win, int w, int h, int offsetComponents)
  {
    if (this->HitFBO &&
      (this->HitFBO->GetContext() != win || offsetComponents != this->OffsetComponents))
    {
      this->ReleaseTargets(win);
    }
    this->OffsetComponents = offsetComponents;
    vtkOpenGLState* ostate = win->GetState();
    if (!this->HitFBO)
    {
      this->HitTexture = MakeFloatTarget(win, w, h, 2);
      this->AccumGradient = MakeFloatTarget(win, w, h, 4);
      this->AccumOffset = MakeFloatTarget(win, w, h, this->OffsetComponents);
      if (this->OffsetComponents == 4)
      {
        this->AccumCurvature = MakeFloatTarget(win, w, h, 4);
      }
      this->DepthTexture = vtkSmartPointer<vtkTextureObject>::New();
      this->DepthTexture->SetContext(win);
      this->DepthTexture->AllocateDepth(w, h, vtkTextureObject::Float32);

      ostate->PushFramebufferBindings();
      this->HitFBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      this->HitFBO->SetContext(win);
      this->HitFBO->Bind();
      this->HitFBO->AddColorAttachment(0, this->HitTexture);
      this->HitFBO->AddDepthAttachment(this->DepthTexture);
      this->AccumFBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      this->AccumFBO->SetContext(win);
      this->AccumFBO->Bind();
      this->AccumFBO->AddColorAttachment(0, this->AccumGradient);
      this->AccumFBO->AddColorAttachment(1, this->AccumOffset);
      if (this->AccumCurvature)
      {
        this->AccumFBO->AddColorAttachment(2, this->AccumCurvature);
      }
      // Pass 1's depth, tested (not written) by pass 2.
      this->AccumFBO->AddDepthAttachment(this->DepthTexture);
      ostate->PopFramebufferBindings();
    }
    else if (this->TargetSize[0] != w || this->TargetSize[1] != h)
    {
      // Resize keeps the GL names, so the attachments stay valid.
      this->HitTexture->Resize(w, h);
      this->AccumGradient->Resize(w, h);
      this->AccumOffset->Resize(w, h);
      if (this->AccumCurvature)
      {
        this->AccumCurvature->Resize(w, h);
      }
      this->DepthTexture->Resize(w, h);
    }
    this->TargetSize[0] = w;
    this->TargetSize[1] = h;
    return this->HitTexture->GetHandle() != 0;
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
  in.ReleaseTargets(win);
  if (in.ColorTable)
  {
    in.ColorTable->ReleaseGraphicsResources(win);
    in.ColorTable = nullptr;
    in.ColorTableTime = 0;
  }
  if (in.LevelTexture)
  {
    in.LevelTexture->ReleaseGraphicsResources(win);
    in.LevelBuffer->ReleaseGraphicsResources();
    in.LevelTexture = nullptr;
    in.LevelBuffer = nullptr;
  }
  in.LastWindow = nullptr;
  in.LastFrameEmpty = false;
  if ((in.TimeQueries[0] || in.FrameQueries[0]) && win)
  {
    static_cast<vtkOpenGLRenderWindow*>(win)->MakeCurrent();
    in.ReleaseQueries();
  }
  in.IndexCount = 0;
  in.UploadValid = false;
  in.BuildTime = vtkTimeStamp();
  in.BuiltInput = nullptr;
  this->Superclass::ReleaseGraphicsResources(win);
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::SetNodeIds(vtkIdList* ids)
{
  auto& in = *this->Internals;
  if (!ids)
  {
    this->UseLeaves();
    return;
  }
  in.ExplicitIds.resize(static_cast<size_t>(ids->GetNumberOfIds()));
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
  {
    in.ExplicitIds[i] = static_cast<unsigned int>(ids->GetId(i));
  }
  in.WarnedIds = false;
  this->SetCutMode(CUT_NODE_IDS);
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::ComputeBounds()
{
  // The surface lies in the supports of the leaves; coarse nodes (a root's support spans
  // the whole model and more) would make the camera frame far too much.
  vtkPolyData* input = this->GetInput();
  vtkMath::UninitializeBounds(this->Bounds);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return;
  }
  vtkDataArray* radius = input->GetPointData()->GetArray(vtkSLIMTree::RadiusArrayName());
  vtkDataArray* children = input->GetPointData()->GetArray(vtkSLIMTree::ChildCountArrayName());
  if (!radius || radius->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    input->GetPoints()->GetBounds(this->Bounds);
    return;
  }
  double b[6] = {
    VTK_DOUBLE_MAX, VTK_DOUBLE_MIN, VTK_DOUBLE_MAX, VTK_DOUBLE_MIN, VTK_DOUBLE_MAX, VTK_DOUBLE_MIN
  };
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    if (children && children->GetNumberOfTuples() == input->GetNumberOfPoints() &&
      children->GetComponent(i, 0) != 0)
    {
      continue;
    }
    double p[3];
    input->GetPoint(i, p);
    const double r = radius->GetComponent(i, 0);
    for (int k = 0; k < 3; ++k)
    {
      b[2 * k] = std::min(b[2 * k], p[k] - r);
      b[2 * k + 1] = std::max(b[2 * k + 1], p[k] + r);
    }
  }
  std::copy(b, b + 6, this->Bounds);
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
    in.NumberOfNodes == 0)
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
  in.NumberOfNodes = 0;
  in.UploadValid = false;
  const vtkIdType n = poly ? poly->GetNumberOfPoints() : 0;
  vtkPointData* pd = poly ? poly->GetPointData() : nullptr;
  vtkDataArray* radius = pd ? pd->GetArray(vtkSLIMTree::RadiusArrayName()) : nullptr;
  vtkDataArray* coeffs = pd ? pd->GetArray(vtkSLIMTree::CoefficientsArrayName()) : nullptr;
  vtkDataArray* levels = pd ? pd->GetArray(vtkSLIMTree::LevelArrayName()) : nullptr;
  vtkDataArray* children = pd ? pd->GetArray(vtkSLIMTree::ChildCountArrayName()) : nullptr;
  if (n == 0 || !radius || !coeffs || coeffs->GetNumberOfComponents() != 10 ||
    radius->GetNumberOfTuples() != n || coeffs->GetNumberOfTuples() != n)
  {
    vtkErrorMacro("The input is not a SLIM tree (needs point arrays '"
      << vtkSLIMTree::RadiusArrayName() << "' and '" << vtkSLIMTree::CoefficientsArrayName()
      << "' with 10 components; see vtkSLIMTree).");
    return;
  }
  if (n > (vtkIdType(1) << 24))
  {
    // Node ids travel as floats through pass 1.
    vtkErrorMacro("Trees of more than 2^24 nodes are not supported (" << n << " nodes).");
    return;
  }

  in.TreeOriented = true;
  if (vtkDataArray* flag = poly->GetFieldData()->GetArray(vtkSLIMTree::OrientedArrayName()))
  {
    in.TreeOriented = flag->GetNumberOfTuples() > 0 && flag->GetComponent(0, 0) != 0;
  }

  in.Nodes = GetNodeArrays(poly, radius, coeffs, levels);
  std::copy(in.Nodes->Shift, in.Nodes->Shift + 3, in.Shift);
  if (!children)
  {
    vtkWarningMacro("The tree has no '" << vtkSLIMTree::ChildCountArrayName()
                                        << "' array: every node is drawn as a leaf.");
  }
  this->VBOs->CacheDataArray("vertexMC", in.Nodes->Centers, ren, VTK_FLOAT);
  this->VBOs->CacheDataArray("radiusMC", in.Nodes->Radii, ren, VTK_FLOAT);
  this->VBOs->CacheDataArray("coefA", in.Nodes->CoefA, ren, VTK_FLOAT);
  this->VBOs->CacheDataArray("coefB", in.Nodes->CoefB, ren, VTK_FLOAT);
  this->VBOs->CacheDataArray("coefC", in.Nodes->CoefC, ren, VTK_FLOAT);
  // Per-node colouring values (the shared zeros when not colouring by scalars).
  in.ScalarSource = this->ColoringArray(in.ScalarComponent);
  in.ScalarSourceTime = in.ScalarSource ? in.ScalarSource->GetMTime() : 0;
  in.BuiltWithScalars = in.ScalarSource != nullptr;
  if (in.ScalarSource)
  {
    in.NodeScalars = vtkSmartPointer<vtkFloatArray>::New();
    in.NodeScalars->SetNumberOfTuples(n);
  }
  else
  {
    in.NodeScalars = in.Nodes->Zeros;
  }
  for (vtkIdType i = 0; in.ScalarSource && i < n; ++i)
  {
    double v = 0.0;
    const int comps = in.ScalarSource->GetNumberOfComponents();
    if (in.ScalarComponent >= 0 || comps == 1)
    {
      v = in.ScalarSource->GetComponent(i, std::max(in.ScalarComponent, 0));
    }
    else
    {
      for (int k = 0; k < comps; ++k)
      {
        const double c = in.ScalarSource->GetComponent(i, k);
        v += c * c;
      }
      v = std::sqrt(v);
    }
    in.NodeScalars->SetValue(i, static_cast<float>(v));
  }
  this->VBOs->CacheDataArray("scalarMC", in.NodeScalars, ren, VTK_FLOAT);
  this->VBOs->BuildAllVBOs(ren);
  in.MaxLevel = in.Nodes->MaxLevel;
  in.LevelTexture = nullptr;
  in.LevelBuffer = nullptr;
  in.NumberOfNodes = n;
  this->VBOBuildTime.Modified();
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
int vtkSLIMMapper::ShaderKey()
{
  const int geometry = this->DisplayMode == SUPPORT_SPHERES ? 1
    : this->DisplayMode == BILLBOARDS                       ? 2
                                                            : 0;
  return geometry + (this->UsesFunctionBlend() ? 4 : 0) + (this->UsesScalarColors() ? 8 : 0);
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
    const int key = billboards ? this->ShaderKey() : this->ResolveShaderKey();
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
    // The display mode's geometry and the billboard kind are compiled in, not branched on:
    // SIMD rasterizers run every side of a branch.
    const int geometry = this->DisplayMode == SUPPORT_SPHERES ? 1
      : this->DisplayMode == BILLBOARDS                       ? 2
                                                              : 0;
    std::string defines = "//VTK::System::Dec\n#define SLIM_GEOMETRY " + std::to_string(geometry) +
      "\n#define SLIM_BLEND_FUNCTIONS " + (this->UsesFunctionBlend() ? "1" : "0") +
      "\n#define SLIM_SCALAR_COLORS " + (this->UsesScalarColors() ? "1" : "0");
    in.ShaderKeys[this->LastBoundBO] = this->ShaderKey();
    std::string fs = in.IsBlendPass(this->LastBoundBO) ? vtkSLIMBlendFS : vtkSLIMNearestHitFS;
    vtkShaderProgram::Substitute(fs, "//VTK::System::Dec", defines);
    fs = ExpandSLIMIncludes(fs);
    // Point sprites come from the vertex shader alone; large nodes from the quad
    // geometry shader.
    std::string vs = vtkSLIMBillboardVS;
    std::string gs;
    if (in.IsQuadPass(this->LastBoundBO))
    {
      vtkShaderProgram::Substitute(
        vs, "//VTK::System::Dec", "//VTK::System::Dec\n#define SLIM_BILLBOARD_QUADS");
      gs = ExpandSLIMIncludes(vtkSLIMBillboardGS);
    }
    // Both vertex shaders decide which nodes are point sprites.
    vs = ExpandSLIMIncludes(vs);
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
    shaders[vtkShader::Vertex]->SetSource(vtkSLIMResolveVS);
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
    std::string fs = shaders[vtkShader::Fragment]->GetSource();
    in.ShaderKeys[this->LastBoundBO] = this->ResolveShaderKey();
    // Scalar colouring: the surface colour from the lookup table at the blended value,
    // after VTK's own colour code (which sets the property's colours).
    if (this->UsesScalarColors())
    {
      vtkShaderProgram::Substitute(fs,
        "//VTK::Color::Impl",
        "//VTK::Color::Impl\n"
        "  diffuseColor = diffuseIntensity * slimScalarColor.rgb;\n"
        "  ambientColor = ambientIntensity * slimScalarColor.rgb;\n");
    }
    vtkShaderProgram::Substitute(fs,
      "//VTK::PositionVC::Dec",
      std::string("#define SLIM_BLEND_FUNCTIONS ") + (this->UsesFunctionBlend() ? "1\n" : "0\n") +
        "#define SLIM_SCALAR_COLORS " + (this->UsesScalarColors() ? "1\n" : "0\n") +
        vtkSLIMResolveDec);
    vtkShaderProgram::Substitute(fs, "//VTK::PositionVC::Impl", vtkSLIMResolvePositionImpl);
    vtkShaderProgram::Substitute(fs, "//VTK::Depth::Impl", vtkSLIMResolveDepthImpl);
    vtkShaderProgram::Substitute(fs, "//VTK::Normal::Dec", "");
    vtkShaderProgram::Substitute(fs, "//VTK::Normal::Impl", vtkSLIMResolveNormalImpl);
    vtkShaderProgram::Substitute(
      fs, "//VTK::Light::Impl", std::string("//VTK::Light::Impl\n") + vtkSLIMResolveModeImpl);
    vtkShaderProgram::Substitute(fs, "//VTK::TCoord::Dec", "");
    vtkShaderProgram::Substitute(fs, "//VTK::TCoord::Impl", "");
    // The coincident-topology offset would overwrite gl_FragDepth.
    vtkShaderProgram::Substitute(fs, "//VTK::Coincident::Dec", "");
    vtkShaderProgram::Substitute(fs, "//VTK::Coincident::Impl", "");
    shaders[vtkShader::Fragment]->SetSource(ExpandSLIMIncludes(fs));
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
  vtkShaderProgram::Substitute(vs, "//VTK::Picking::Dec", "");
  vtkShaderProgram::Substitute(vs, "//VTK::Picking::Impl", "");
  vtkShaderProgram::Substitute(fs, "//VTK::Picking::Dec", "");
  vtkShaderProgram::Substitute(fs,
    "//VTK::Picking::Impl",
    low ? "  int slimNode = int(slimHit.y - 1.0);\n"
          "  gl_FragData[0] = vec4(float(slimNode % 256) / 255.0, "
          "float((slimNode / 256) % 256) / 255.0, float((slimNode / 65536) % 256) / 255.0, 1.0);\n"
        : "  int slimNode = int(slimHit.y - 1.0);\n"
          "  gl_FragData[0] = vec4(float((slimNode >> 24) & 255) / 255.0, 0.0, 0.0, 1.0);\n");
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
    program->SetUniformi("slimGeometry",
      this->DisplayMode == SUPPORT_SPHERES ? 1
        : this->DisplayMode == BILLBOARDS  ? 2
                                           : 0);
    const float size[2] = { static_cast<float>(in.ViewportSize[0]),
      static_cast<float>(in.ViewportSize[1]) };
    program->SetUniform2f("slimViewportSize", size);
    program->SetUniformf("slimMaxPointSize", in.MaxPointSize);
    program->SetUniformf("slimPointSizeMargin", in.PointSizeMargin);
    program->SetUniformf("slimRadiusScale",
      static_cast<float>(in.RadiusScale * (blend ? this->BlendRadiusFactor : 1.0)));
    // Back-facing culling must bound every hit a pass can use: within R in pass 1, within
    // the proximity gate around a point of the blend sphere in pass 2.
    program->SetUniformf("slimSupportFactor",
      static_cast<float>(blend ? this->BlendRadiusFactor + this->ProximityFactor : 1.0));
    program->SetUniform3f("slimEyeMC", in.EyeMC);
    program->SetUniform3f("slimViewDirMC", in.ViewDirMC);
    // The depth bound: pass 1's hits lie in the sphere R; a pass-2 fragment counts only
    // where the pixel's pass-1 hit P (the depth it is tested against) lies in the blend
    // sphere, so nothing nearer than that sphere's front can pass.
    program->SetUniformf("slimDepthRadiusScale",
      static_cast<float>(in.RadiusScale * (blend ? this->BlendRadiusFactor : 1.0)));
    SetMatrix(program, "slimRayOrigin", in.RayOrigin);
    SetMatrix(program, "slimRayDirection", in.RayDirection);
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
    program->SetUniformf("slimMaxLevel", in.MaxLevel);
    program->SetUniform2i("slimViewportOrigin", in.ViewportOrigin);
    program->SetUniform4f("slimResolveRect", in.ResolveRect);
    program->SetUniformf("slimReachFactor", static_cast<float>(this->ProximityFactor));
    const float colorRange[2] = { static_cast<float>(in.ColorRange[0]),
      static_cast<float>(in.ColorRange[1]) };
    program->SetUniform2f("slimScalarRange", colorRange);
    const float range[2] = { static_cast<float>(in.DepthRange[0]),
      static_cast<float>(in.DepthRange[1]) };
    program->SetUniform2f("slimDepthRange", range);
    SetMatrix(program, "slimRayOrigin", in.RayOrigin);
    SetMatrix(program, "slimRayDirection", in.RayDirection);
    SetMatrix(program, "slimMCVCMatrix", in.MCVC);
    SetMatrix(program, "slimGradientMatrix", in.GradientToVC);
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
    SetMatrix(program, "VCDCMatrix", in.VCDC);
    return;
  }
  if (!in.IsBillboardPass(&cellBO))
  {
    this->Superclass::SetCameraShaderParameters(cellBO, ren, act);
    return;
  }
  SetMatrix(program, "MCVCMatrix", in.MCVC);
  SetMatrix(program, "VCMCMatrix", in.VCMC);
  SetMatrix(program, "VCDCMatrix", in.VCDC);
  SetMatrix(program, "DCVCMatrix", in.DCVC);
  SetMatrix(program, "MCDCMatrix", in.MCDC);
  program->SetUniformi("cameraParallel", in.Parallel);
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::RenderPieceDraw(vtkRenderer* ren, vtkActor* act)
{
  auto& in = *this->Internals;
  this->NumberOfDrawnNodes = 0;
  if (in.NumberOfNodes == 0)
  {
    return;
  }
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkOpenGLState* ostate = renWin->GetState();

  // Viewport and matrices for this frame.
  int vp[4];
  ostate->vtkglGetIntegerv(GL_VIEWPORT, vp);
  const int w = std::max(vp[2], 1);
  const int h = std::max(vp[3], 1);
  in.ViewportOrigin[0] = vp[0];
  in.ViewportOrigin[1] = vp[1];
  in.ViewportSize[0] = w;
  in.ViewportSize[1] = h;
  {
    vtkMatrix4x4* wcvcT;
    vtkMatrix3x3* normT;
    vtkMatrix4x4* vcdcT;
    vtkMatrix4x4* wcdcT;
    static_cast<vtkOpenGLCamera*>(ren->GetActiveCamera())
      ->GetKeyMatrices(ren, wcvcT, normT, vcdcT, wcdcT);
    vtkNew<vtkMatrix4x4> wcvc;
    vtkMatrix4x4::Transpose(wcvcT, wcvc);
    vtkMatrix4x4::Invert(wcvc, in.VCWC);
    vtkMatrix4x4::Transpose(vcdcT, in.VCDC);
    vtkNew<vtkMatrix4x4> mcwc;
    if (!act->GetIsIdentity())
    {
      act->GetMatrix(mcwc);
    }
    vtkNew<vtkMatrix4x4> shift;
    for (int k = 0; k < 3; ++k)
    {
      shift->SetElement(k, 3, in.Shift[k]);
    }
    vtkMatrix4x4::Multiply4x4(mcwc, shift, mcwc);
    vtkMatrix4x4::Multiply4x4(wcvc, mcwc, in.MCVC);
    vtkMatrix4x4::Invert(in.MCVC, in.VCMC);
    vtkMatrix4x4::Multiply4x4(in.VCDC, in.MCVC, in.MCDC);
    const double eyeVC[4] = { 0.0, 0.0, 0.0, 1.0 };
    const double viewVC[4] = { 0.0, 0.0, -1.0, 0.0 };
    double eye[4], view[4];
    in.VCMC->MultiplyPoint(eyeVC, eye);
    in.VCMC->MultiplyPoint(viewVC, view);
    vtkMath::Normalize(view);
    for (int k = 0; k < 3; ++k)
    {
      in.EyeMC[k] = static_cast<float>(eye[k] / eye[3]);
      in.ViewDirMC[k] = static_cast<float>(view[k]);
    }
    vtkMatrix4x4::Invert(in.VCDC, in.DCVC);
    double m3[3][3];
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        m3[r][c] = in.MCVC->GetElement(r, c);
        // Gradients are covectors: MC -> VC by the inverse transpose.
        in.GradientToVC->SetElement(r, c, in.VCMC->GetElement(c, r));
      }
    }
    double u[3][3], sigma[3], vt[3][3];
    vtkMath::SingularValueDecomposition3x3(m3, u, sigma, vt);
    in.RadiusScale = std::max({ std::abs(sigma[0]), std::abs(sigma[1]), std::abs(sigma[2]) });
    in.Parallel = ren->GetActiveCamera()->GetParallelProjection() ? 1 : 0;
    const double* range = ren->GetActiveCamera()->GetClippingRange();
    in.DepthRange[0] = range[0];
    in.DepthRange[1] = range[1];
    in.ComputeRays();
  }

  if (!this->UpdateCut(ren, act))
  {
    in.LastFrameEmpty = true;
    return;
  }

  in.ComputeResolveRect();
  if (this->DisplayMode == BILLBOARDS)
  {
    // The point-sprite squares reach beyond the spheres' bound.
    std::fill(in.ResolveRect, in.ResolveRect + 2, -1.0f);
    std::fill(in.ResolveRect + 2, in.ResolveRect + 4, 1.0f);
  }
  if (!in.PrepareTargets(
        renWin, w, h, this->UsesFunctionBlend() ? 4 : (this->UsesScalarColors() ? 2 : 1)))
  {
    vtkErrorMacro("Could not allocate the float render targets.");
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
  in.DrawQuads[0] = in.MayNeedQuads(1.0);
  in.DrawQuads[1] = in.MayNeedQuads(this->BlendRadiusFactor);

  const float zero[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
  const float one = 1.0f;
  // Billboards and the resolve rectangle are never to be culled by the actor's face
  // culling (restored on return).
  vtkOpenGLState::ScopedglEnableDisable cullSaver(ostate, GL_CULL_FACE);
  ostate->vtkglDisable(GL_CULL_FACE);
  bool measureFrame = false;
  {
    vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
    vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthTestSaver(ostate, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(ostate);
    vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(ostate);
    vtkOpenGLState::ScopedglDepthMask depthMaskSaver(ostate);
    vtkOpenGLState::ScopedglColorMask colorMaskSaver(ostate);
    ostate->PushFramebufferBindings();
    ostate->vtkglViewport(0, 0, w, h);
    ostate->vtkglDisable(GL_SCISSOR_TEST);
    ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    // Whole-frame timer: the previous frame's query is read when its result is available
    // (usually at once here); the one about to be reused is two frames old.
    if (!in.FrameQueries[0])
    {
      glGenQueries(2, in.FrameQueries);
    }
    for (int q : { 1 - in.FrameQueryIndex, in.FrameQueryIndex })
    {
      if (!in.FrameQueryPending[q])
      {
        continue;
      }
      GLuint available = GL_TRUE;
      if (q != in.FrameQueryIndex)
      {
        glGetQueryObjectuiv(in.FrameQueries[q], GL_QUERY_RESULT_AVAILABLE, &available);
      }
      if (available)
      {
        GLuint64 ns = 0;
        glGetQueryObjectui64v(in.FrameQueries[q], GL_QUERY_RESULT, &ns);
        this->LastFrameTime = 1e-9 * static_cast<double>(ns);
        this->TimeToDraw = std::max(this->LastFrameTime, 1e-6);
        in.FrameQueryPending[q] = false;
      }
    }
    measureFrame = !this->MeasurePasses;
    if (measureFrame)
    {
      glBeginQuery(GL_TIME_ELAPSED, in.FrameQueries[in.FrameQueryIndex]);
    }

    // Point sprites take their size from the vertex shader (state not tracked by
    // vtkOpenGLState: restored below).
    const GLboolean programPointSize = glIsEnabled(GL_PROGRAM_POINT_SIZE);
    glEnable(GL_PROGRAM_POINT_SIZE);
    // One draw of the node indices with the helper's program; false if it did not build.
    bool ready = true;
    vtkTextureObject* blendSource = in.HitTexture; // the hits pass 2 blends around
    auto drawNodes = [&](vtkOpenGLHelper& bo)
    {
      this->UpdateShaders(bo, ren, act);
      if (!bo.Program)
      {
        ready = false;
        return false;
      }
      if (in.IsBlendPass(&bo))
      {
        bo.Program->SetUniformi("slimNearestHit", blendSource->GetTextureUnit());
      }
      in.NearestHitBO.IBO->Bind();
      glDrawElements(GL_POINTS, static_cast<GLsizei>(in.IndexCount), GL_UNSIGNED_INT, nullptr);
      in.NearestHitBO.IBO->Release();
      return true;
    };

    // The blend draws of pass 2 (points, then the quads of large nodes if any).
    auto blendNodes = [&]()
    {
      if (ready && drawNodes(in.BlendBO) && in.DrawQuads[1])
      {
        drawNodes(in.BlendQuadBO);
      }
    };

    // Pass 1: nearest hit.
    in.Measuring = this->MeasurePasses;
    in.BeginPass(NEAREST_HIT_PASS);
    in.HitFBO->Bind();
    in.HitFBO->ActivateDrawBuffers(1);
    ostate->vtkglDepthMask(GL_TRUE);
    glClearBufferfv(GL_COLOR, 0, zero);
    glClearBufferfv(GL_DEPTH, 0, &one);
    ostate->vtkglDisable(GL_BLEND);
    ostate->vtkglEnable(GL_DEPTH_TEST);
    ostate->vtkglDepthFunc(GL_LESS);
    if (drawNodes(in.NearestHitBO) && in.DrawQuads[0])
    {
      drawNodes(in.NearestHitQuadBO);
    }
    in.EndPass();

    // Pass 2: blend.
    in.BeginPass(BLEND_PASS);
    in.AccumFBO->Bind();
    const unsigned int accumTargets = in.AccumCurvature ? 3 : 2;
    in.AccumFBO->ActivateDrawBuffers(accumTargets);
    glClearBufferfv(GL_COLOR, 0, zero);
    glClearBufferfv(GL_COLOR, 1, zero);
    if (accumTargets == 3)
    {
      glClearBufferfv(GL_COLOR, 2, zero);
    }
    // Nodes whose reach lies wholly behind the nearest hit fail this test early.
    ostate->vtkglEnable(GL_DEPTH_TEST);
    ostate->vtkglDepthFunc(GL_LEQUAL);
    ostate->vtkglDepthMask(GL_FALSE);
    ostate->vtkglEnable(GL_BLEND);
    ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
    in.HitTexture->Activate();
    blendNodes();
    in.HitTexture->Deactivate();
    in.ResolveHit = in.HitTexture;
    if (ready && this->UsesFunctionBlend() && this->FunctionBlendRefinement)
    {
      // Refinement: move the hits to the roots of their summed polynomials, blend again.
      if (!in.RefinedHit || in.RefinedHit->GetContext() != renWin)
      {
        in.RefinedHit = MakeFloatTarget(renWin, w, h, 2);
        in.RefineFBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
        in.RefineFBO->SetContext(renWin);
        in.RefineFBO->Bind();
        in.RefineFBO->AddColorAttachment(0, in.RefinedHit);
      }
      else if (static_cast<int>(in.RefinedHit->GetWidth()) != w ||
        static_cast<int>(in.RefinedHit->GetHeight()) != h)
      {
        in.RefinedHit->Resize(w, h);
      }
      if (!in.RefineQuad)
      {
        in.RefineQuad.reset(new vtkOpenGLQuadHelper(
          renWin, nullptr, ExpandSLIMIncludes(vtkSLIMRefineFS).c_str(), ""));
      }
      else
      {
        renWin->GetShaderCache()->ReadyShaderProgram(in.RefineQuad->Program);
      }
      vtkShaderProgram* refine = in.RefineQuad->Program;
      for (int iteration = 0; refine && iteration < this->FunctionBlendRefinementIterations;
           ++iteration)
      {
        // Ping-pong: pass 1's hits into RefinedHit, those into HitTexture (pass 1's hits
        // are no longer needed), and so on; the resolve reads the last.
        vtkTextureObject* from = iteration % 2 ? in.RefinedHit.Get() : in.HitTexture.Get();
        vtkTextureObject* to = iteration % 2 ? in.HitTexture.Get() : in.RefinedHit.Get();
        vtkOpenGLFramebufferObject* toFBO = iteration % 2 ? in.HitFBO.Get() : in.RefineFBO.Get();
        // The blend draws bound their own programs: bind the refinement's again.
        if (iteration > 0)
        {
          renWin->GetShaderCache()->ReadyShaderProgram(refine);
        }
        toFBO->Bind();
        toFBO->ActivateDrawBuffers(1);
        ostate->vtkglDisable(GL_BLEND);
        ostate->vtkglDisable(GL_DEPTH_TEST);
        from->Activate();
        in.AccumGradient->Activate();
        in.AccumOffset->Activate();
        in.AccumCurvature->Activate();
        refine->SetUniformi("slimNearestHit", from->GetTextureUnit());
        refine->SetUniformi("slimAccumGradient", in.AccumGradient->GetTextureUnit());
        refine->SetUniformi("slimAccumOffset", in.AccumOffset->GetTextureUnit());
        refine->SetUniformi("slimAccumCurvature", in.AccumCurvature->GetTextureUnit());
        refine->SetUniformf("slimReachFactor", static_cast<float>(this->ProximityFactor));
        SetMatrix(refine, "slimRayDirection", in.RayDirection);
        in.RefineQuad->Render();
        in.AccumCurvature->Deactivate();
        in.AccumOffset->Deactivate();
        in.AccumGradient->Deactivate();
        from->Deactivate();
        // The next blend: around the refined hits, with no depth test (a refined hit
        // may lie in front of pass 1's depth).
        in.AccumFBO->Bind();
        in.AccumFBO->ActivateDrawBuffers(accumTargets);
        for (unsigned int k = 0; k < accumTargets; ++k)
        {
          glClearBufferfv(GL_COLOR, static_cast<GLint>(k), zero);
        }
        ostate->vtkglEnable(GL_BLEND);
        to->Activate();
        blendSource = to;
        blendNodes();
        to->Deactivate();
        in.ResolveHit = to;
      }
    }
    in.EndPass();
    if (!programPointSize)
    {
      glDisable(GL_PROGRAM_POINT_SIZE);
    }

    in.AccumFBO->DeactivateDrawBuffers();
    ostate->PopFramebufferBindings();
    if (!ready)
    {
      if (measureFrame)
      {
        glEndQuery(GL_TIME_ELAPSED);
      }
      vtkErrorMacro("The ray-casting shaders did not build; nothing drawn.");
      in.Measuring = false;
      return;
    }
  }

  // Pass 3: resolve into whatever framebuffer the renderer (or a render pass) has bound.
  {
    vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthTestSaver(ostate, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(ostate);
    vtkOpenGLState::ScopedglDepthMask depthMaskSaver(ostate);
    ostate->vtkglDisable(GL_BLEND);
    ostate->vtkglEnable(GL_DEPTH_TEST);
    ostate->vtkglDepthFunc(GL_LEQUAL);
    ostate->vtkglDepthMask(GL_TRUE);
    in.BeginPass(RESOLVE_PASS);
    // Always bound: a sampler left on a unit that holds a texture of another type would
    // make the draw invalid.
    if (!in.LevelTexture)
    {
      in.LevelBuffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
      in.LevelBuffer->SetType(vtkOpenGLBufferObject::TextureBuffer);
      in.LevelBuffer->Upload(in.Nodes->Levels->GetPointer(0),
        static_cast<size_t>(in.Nodes->Levels->GetNumberOfTuples()),
        vtkOpenGLBufferObject::TextureBuffer);
      in.LevelTexture = vtkSmartPointer<vtkTextureObject>::New();
      in.LevelTexture->SetContext(renWin);
      in.LevelTexture->CreateTextureBuffer(
        static_cast<unsigned int>(in.Nodes->Levels->GetNumberOfTuples()),
        1,
        VTK_FLOAT,
        in.LevelBuffer);
    }
    in.ResolveHit->Activate();
    in.AccumGradient->Activate();
    in.AccumOffset->Activate();
    vtkTextureObject* curvature =
      in.AccumCurvature ? in.AccumCurvature.Get() : in.AccumOffset.Get();
    curvature->Activate();
    if (in.LevelTexture)
    {
      in.LevelTexture->Activate();
    }
    const bool scalarColors = this->UsesScalarColors() && in.OffsetComponents != 1;
    if (scalarColors)
    {
      this->UpdateColorTable(renWin);
      in.ColorTable->Activate();
    }
    this->UpdateShaders(in.ResolveBO, ren, act);
    vtkShaderProgram* program = in.ResolveBO.Program;
    if (program && scalarColors)
    {
      program->SetUniformi("slimColorTable", in.ColorTable->GetTextureUnit());
    }
    if (!program)
    {
      vtkErrorMacro("The resolve shader did not build; nothing drawn.");
    }
    else if (in.LevelTexture)
    {
      program->SetUniformi("slimLevels", in.LevelTexture->GetTextureUnit());
    }
    if (program)
    {
      program->SetUniformi("slimNearestHit", in.ResolveHit->GetTextureUnit());
      program->SetUniformi("slimAccumGradient", in.AccumGradient->GetTextureUnit());
      program->SetUniformi("slimAccumOffset", in.AccumOffset->GetTextureUnit());
      program->SetUniformi("slimAccumCurvature", curvature->GetTextureUnit());
      glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    if (in.LevelTexture)
    {
      in.LevelTexture->Deactivate();
    }
    if (curvature != in.AccumOffset.Get())
    {
      curvature->Deactivate();
    }
    in.AccumOffset->Deactivate();
    in.AccumGradient->Deactivate();
    in.ResolveHit->Deactivate();
    if (scalarColors)
    {
      in.ColorTable->Deactivate();
    }
    in.EndPass();
  }
  if (measureFrame)
  {
    glEndQuery(GL_TIME_ELAPSED);
    if (this->LastFrameTime <= 0.0)
    {
      // No earlier frame to report: wait for this one once, so that TimeToDraw (what
      // vtkLODProp3D and the renderer's time allocation read) is never a placeholder.
      GLuint64 ns = 0;
      glGetQueryObjectui64v(in.FrameQueries[in.FrameQueryIndex], GL_QUERY_RESULT, &ns);
      this->LastFrameTime = 1e-9 * static_cast<double>(ns);
      this->TimeToDraw = std::max(this->LastFrameTime, 1e-6);
    }
    else
    {
      in.FrameQueryPending[in.FrameQueryIndex] = true;
      in.FrameQueryIndex = 1 - in.FrameQueryIndex;
    }
  }
  in.CollectPasses();
  if (this->MeasurePasses)
  {
    this->LastFrameTime = 1e-3 * (in.PassTime[0] + in.PassTime[1] + in.PassTime[2]);
    this->TimeToDraw = this->LastFrameTime;
  }
  in.LastWindow = renWin;
  in.LastFrameEmpty = false;
  this->NumberOfDrawnNodes = static_cast<vtkIdType>(in.IndexCount);
}

//------------------------------------------------------------------------------
void vtkSLIMMapper::UpdateColorTable(vtkOpenGLRenderWindow* win)
{
  auto& in = *this->Internals;
  vtkScalarsToColors* lut = this->GetLookupTable();
  // As vtkMapper::MapScalars: the mapper's range unless the table's own is asked for.
  if (!this->UseLookupTableScalarRange)
  {
    lut->SetRange(this->ScalarRange);
  }
  lut->Build(); // as vtkMapper::MapScalars: a default table is built on first use
  const vtkMTimeType time = std::max(lut->GetMTime(), this->GetMTime());
  if (in.ColorTable && in.ColorTable->GetContext() == win && in.ColorTableTime == time)
  {
    return;
  }
  const double* range = lut->GetRange();
  in.ColorRange[0] = range[0];
  in.ColorRange[1] = range[1];
  // 256 samples from range[0] to range[1], interpolated linearly by the resolve.
  const int samples = 256;
  std::vector<unsigned char> rgba(4 * samples);
  for (int k = 0; k < samples; ++k)
  {
    const double v = range[0] + (range[1] - range[0]) * k / (samples - 1.0);
    const unsigned char* c = lut->MapValue(v);
    std::copy(c, c + 4, &rgba[4 * k]);
  }
  if (!in.ColorTable || in.ColorTable->GetContext() != win)
  {
    in.ColorTable = vtkSmartPointer<vtkTextureObject>::New();
    in.ColorTable->SetContext(win);
  }
  in.ColorTable->SetMinificationFilter(vtkTextureObject::Linear);
  in.ColorTable->SetMagnificationFilter(vtkTextureObject::Linear);
  in.ColorTable->SetWrapS(vtkTextureObject::ClampToEdge);
  in.ColorTable->SetWrapT(vtkTextureObject::ClampToEdge);
  in.ColorTable->Create2DFromRaw(samples, 1, 4, VTK_UNSIGNED_CHAR, rgba.data());
  in.ColorTableTime = time;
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
      mapper->SetCutModeToLeaves();
    }
    else
    {
      mapper->SetCutModeToLevel();
      mapper->SetLevel(level);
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
bool vtkSLIMMapper::UpdateCut(vtkRenderer* ren, vtkActor* act)
{
  auto& in = *this->Internals;
  const std::vector<unsigned int>* ids = nullptr;
  std::vector<unsigned int> valid;
  bool sameCut = false; // the tree cut kept its last result (and that was uploaded)
  if (this->CutMode == CUT_NODE_IDS)
  {
    valid.reserve(in.ExplicitIds.size());
    for (unsigned int id : in.ExplicitIds)
    {
      if (static_cast<vtkIdType>(id) < in.NumberOfNodes)
      {
        valid.push_back(id);
      }
    }
    if (valid.size() != in.ExplicitIds.size() && !in.WarnedIds)
    {
      in.WarnedIds = true;
      vtkWarningMacro(<< in.ExplicitIds.size() - valid.size()
                      << " node ids are not in the tree and are ignored.");
    }
    ids = &valid;
    this->NumberOfCulledNodes = 0;
    this->NumberOfVisitedNodes = 0;
    this->LastCutTime = 0.0;
  }
  else
  {
    // Level of detail: adapt the threshold to the time the renderer allots.
    double threshold = this->PixelThreshold;
    const bool screen = this->CutMode == CUT_SCREEN_RADIUS || this->CutMode == CUT_SCREEN_ERROR;
    if (screen && this->AdaptPixelThreshold)
    {
      const double allotted = act->GetAllocatedRenderTime();
      if (allotted < 1.0 && this->LastFrameTime > 0.0)
      {
        threshold = std::max(this->EffectivePixelThreshold, this->PixelThreshold);
        if (this->LastFrameTime > allotted)
        {
          threshold = std::min(threshold * 1.5, this->MaximumPixelThreshold);
        }
        else if (this->LastFrameTime < 0.5 * allotted)
        {
          threshold = std::max(threshold / 1.25, this->PixelThreshold);
        }
      }
    }
    this->EffectivePixelThreshold = threshold;

    const double start = vtkTimerLog::GetUniversalTime();
    vtkSLIMTreeCut* cut = in.Cut;
    cut->SetTree(this->CurrentInput);
    cut->SetMode(vtkSLIMMapper::GetTreeCutMode(this->CutMode));
    cut->SetLevel(this->Level);
    cut->SetErrorThreshold(this->ErrorThreshold);
    cut->SetPixelThreshold(threshold);
    // While interacting, the error threshold coarsens in step with the radius threshold.
    cut->SetErrorPixelThreshold(this->ErrorPixelThreshold * threshold / this->PixelThreshold);
    cut->SetFrustumCulling(this->FrustumCulling);
    // Culling must keep every node that can reach a pixel: the blend sphere in pass 2.
    cut->SetCullRadiusFactor(std::max(1.0, this->BlendRadiusFactor));
    if (this->FrustumCulling || screen)
    {
      // The tree's coordinates to clip coordinates: MCDC of the shifted nodes, unshifted.
      vtkNew<vtkMatrix4x4> unshift;
      for (int k = 0; k < 3; ++k)
      {
        unshift->SetElement(k, 3, -in.Shift[k]);
      }
      vtkNew<vtkMatrix4x4> modelToClip;
      vtkMatrix4x4::Multiply4x4(in.MCDC, unshift, modelToClip);
      double eye[3] = {
        in.EyeMC[0] + in.Shift[0], in.EyeMC[1] + in.Shift[1], in.EyeMC[2] + in.Shift[2]
      };
      cut->SetView(modelToClip->GetData(), in.ViewportSize[1], eye, in.Parallel != 0);
    }
    else
    {
      cut->ClearView();
    }
    const vtkMTimeType cutBefore = cut->GetCutTime();
    cut->Update();
    // A cut kept from the last frame (nothing changed) keeps its time and statistics.
    if (cut->GetCutTime() != cutBefore)
    {
      in.TreeCutTime = 1000.0 * (vtkTimerLog::GetUniversalTime() - start);
    }
    this->LastCutTime = in.TreeCutTime;
    sameCut = cut->GetCutTime() != 0 && cut->GetCutTime() == cutBefore &&
      in.UploadedCut == cut->GetCutTime();
    this->NumberOfCulledNodes = cut->GetNumberOfCulledNodes();
    this->NumberOfVisitedNodes = cut->GetNumberOfVisitedNodes();
    ids = &cut->GetCut();
  }
  // Upload the indices only when the cut changed.
  if (!in.UploadValid || (!sameCut && *ids != in.Uploaded))
  {
    in.Uploaded = *ids;
    in.IndexCount = ids->size();
    // The box of the drawn spheres, for the resolve's rectangle, and of their centres
    // with their largest radius, for the quad draws' bound.
    double box[6] = { VTK_DOUBLE_MAX,
      -VTK_DOUBLE_MAX,
      VTK_DOUBLE_MAX,
      -VTK_DOUBLE_MAX,
      VTK_DOUBLE_MAX,
      -VTK_DOUBLE_MAX };
    double centerBox[6];
    std::copy(box, box + 6, centerBox);
    double maxRadius = 0.0;
    for (unsigned int id : *ids)
    {
      const float* c = in.Nodes->Centers->GetPointer(3 * static_cast<vtkIdType>(id));
      const double r = in.Nodes->Radii->GetValue(id);
      maxRadius = std::max(maxRadius, r);
      for (int k = 0; k < 3; ++k)
      {
        box[2 * k] = std::min(box[2 * k], c[k] - r);
        box[2 * k + 1] = std::max(box[2 * k + 1], c[k] + r);
        centerBox[2 * k] = std::min(centerBox[2 * k], static_cast<double>(c[k]));
        centerBox[2 * k + 1] = std::max(centerBox[2 * k + 1], static_cast<double>(c[k]));
      }
    }
    std::copy(box, box + 6, in.DrawnBounds);
    std::copy(centerBox, centerBox + 6, in.CenterBounds);
    in.MaxRadius = maxRadius;
    if (!ids->empty())
    {
      in.NearestHitBO.IBO->Upload(*ids, vtkOpenGLBufferObject::ElementArrayBuffer);
    }
    in.NearestHitBO.IBO->IndexCount = in.IndexCount;
    // Non-zero counts make the base bind the VAO of every pass (and attributes).
    in.NearestHitQuadBO.IBO->IndexCount = in.IndexCount;
    in.BlendBO.IBO->IndexCount = in.IndexCount;
    in.BlendQuadBO.IBO->IndexCount = in.IndexCount;
    in.ResolveBO.IBO->IndexCount = 4;
    in.UploadValid = true;
  }
  in.UploadedCut = this->CutMode == CUT_NODE_IDS ? 0 : in.Cut->GetCutTime();
  (void)ren;
  return in.IndexCount > 0;
}

//------------------------------------------------------------------------------
bool vtkSLIMMapper::GetSurfaceBuffers(vtkImageData* buffers)
{
  auto& in = *this->Internals;
  // A frame that drew no node left the targets as they were: its surface has no hit.
  const bool empty = in.LastFrameEmpty;
  if (!buffers || (!empty && (!in.LastWindow || !in.HitFBO || in.TargetSize[0] <= 0)) ||
    (empty && in.ViewportSize[0] <= 0))
  {
    return false;
  }
  const int w = empty ? in.ViewportSize[0] : in.TargetSize[0];
  const int h = empty ? in.ViewportSize[1] : in.TargetSize[1];
  const size_t n = static_cast<size_t>(w) * h;
  const int oc = in.OffsetComponents;
  std::vector<float> hit(2 * n), gradient(4 * n), offset(oc * n), curvature(oc == 4 ? 4 * n : 0);
  if (!empty)
  {
    vtkOpenGLRenderWindow* win = in.LastWindow;
    win->MakeCurrent();
    vtkOpenGLState* ostate = win->GetState();
    ostate->PushReadFramebufferBinding();
    vtkOpenGLFramebufferObject* hitFBO =
      in.ResolveHit == in.RefinedHit.Get() ? in.RefineFBO.Get() : in.HitFBO.Get();
    hitFBO->Bind(GL_READ_FRAMEBUFFER);
    hitFBO->ActivateReadBuffer(0);
    // Tightly packed rows whatever the widths.
    GLint packAlignment = 4;
    glGetIntegerv(GL_PACK_ALIGNMENT, &packAlignment);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RG, GL_FLOAT, hit.data());
    in.AccumFBO->Bind(GL_READ_FRAMEBUFFER);
    in.AccumFBO->ActivateReadBuffer(0);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, gradient.data());
    in.AccumFBO->ActivateReadBuffer(1);
    glReadPixels(
      0, 0, w, h, oc == 4 ? GL_RGBA : (oc == 2 ? GL_RG : GL_RED), GL_FLOAT, offset.data());
    if (oc == 4)
    {
      in.AccumFBO->ActivateReadBuffer(2);
      glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, curvature.data());
    }
    glPixelStorei(GL_PACK_ALIGNMENT, packAlignment);
    ostate->PopReadFramebufferBinding();
  }

  buffers->Initialize();
  buffers->SetDimensions(w, h, 1);
  auto makeFloat = [n](const char* name, int comps)
  {
    auto a = vtkSmartPointer<vtkFloatArray>::New();
    a->SetName(name);
    a->SetNumberOfComponents(comps);
    a->SetNumberOfTuples(static_cast<vtkIdType>(n));
    return a;
  };
  auto depth = makeFloat("Depth", 1);
  auto pos = makeFloat("Position", 3);
  auto normal = makeFloat("Normal", 3);
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetName("Mask");
  mask->SetNumberOfTuples(static_cast<vtkIdType>(n));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const double nearDistance = in.DepthRange[0];
  for (size_t i = 0; i < n; ++i)
  {
    const float* hp = &hit[2 * i];
    const float* gp = &gradient[4 * i];
    // The blended point on the pixel's ray, as the resolve pass computes it.
    const double x = static_cast<double>(i % static_cast<size_t>(w)) + 0.5;
    const double y = static_cast<double>(i / static_cast<size_t>(w)) + 0.5;
    bool covered = hp[1] > 0.0f && gp[3] > 0.0f;
    double shift = 0.0;
    if (covered && oc == 4)
    {
      // Function blend: no real root means the ray passes the blended surface by near P;
      // a root farther from P than the nodes' blend radius is not theirs.
      const float* pp = &offset[4 * i];
      shift = SummedPolynomialRoot(pp);
      double dirLength = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        const double dk =
          in.RayDirection[k][0] + x * in.RayDirection[k][1] + y * in.RayDirection[k][2];
        dirLength += dk * dk;
      }
      const double reach = this->ProximityFactor * curvature[4 * i + 3] / gp[3];
      covered = double(pp[1]) * pp[1] - 4.0 * double(pp[0]) * pp[2] >= 0.0 &&
        std::abs(shift) * std::sqrt(dirLength) <= reach;
    }
    else if (covered)
    {
      shift = offset[oc * i] / gp[3];
    }
    const vtkIdType id = static_cast<vtkIdType>(i);
    mask->SetValue(id, covered ? 1 : 0);
    if (!covered)
    {
      depth->SetValue(id, nan);
      pos->SetTuple3(id, nan, nan, nan);
      normal->SetTuple3(id, 0.0, 0.0, 0.0);
      continue;
    }
    const double t = static_cast<double>(hp[0]) + shift;
    double mc[4] = { 0.0, 0.0, 0.0, 1.0 };
    for (int k = 0; k < 3; ++k)
    {
      mc[k] = in.RayOrigin[k][0] + x * in.RayOrigin[k][1] + y * in.RayOrigin[k][2] +
        t * (in.RayDirection[k][0] + x * in.RayDirection[k][1] + y * in.RayDirection[k][2]);
    }
    double vc[4];
    in.MCVC->MultiplyPoint(mc, vc);
    double g[3] = { 0.0, 0.0, 0.0 };
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        // Function blend: the summed gradient moved from P to the blended point.
        const double gc = gp[c] + (oc == 4 ? 2.0 * shift * curvature[4 * i + c] : 0.0);
        g[r] += in.GradientToVC->GetElement(r, c) * gc;
      }
    }
    vtkMath::Normalize(g);
    const double view[3] = {
      in.Parallel ? 0.0 : vc[0], in.Parallel ? 0.0 : vc[1], in.Parallel ? -1.0 : vc[2]
    };
    if (vtkMath::Dot(g, view) > 0.0)
    {
      g[0] = -g[0];
      g[1] = -g[1];
      g[2] = -g[2];
    }
    depth->SetValue(id,
      static_cast<float>(in.Parallel ? -vc[2] - nearDistance : std::sqrt(vtkMath::Dot(vc, vc))));
    double wc[4];
    in.VCWC->MultiplyPoint(vc, wc);
    pos->SetTuple3(id, wc[0] / wc[3], wc[1] / wc[3], wc[2] / wc[3]);
    double gw[3];
    for (int r = 0; r < 3; ++r)
    {
      gw[r] = in.VCWC->GetElement(r, 0) * g[0] + in.VCWC->GetElement(r, 1) * g[1] +
        in.VCWC->GetElement(r, 2) * g[2];
    }
    vtkMath::Normalize(gw);
    normal->SetTuple(id, gw);
  }
  buffers->GetPointData()->AddArray(depth);
  buffers->GetPointData()->AddArray(pos);
  buffers->GetPointData()->AddArray(normal);
  buffers->GetPointData()->AddArray(mask);
  return true;
}

//------------------------------------------------------------------------------
double vtkSLIMMapper::GetPassTime(int pass) const
{
  return (pass >= 0 && pass < 3) ? this->Internals->PassTime[pass] : 0.0;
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
vtkIdType vtkSLIMMapper::GetPassFragments(int pass) const
{
  return (pass >= 0 && pass < 3) ? this->Internals->PassFragments[pass] : -1;
}

//------------------------------------------------------------------------------
int vtkSLIMMapper::GetTreeCutMode(int cutMode)
{
  switch (cutMode)
  {
    case CUT_LEAVES:
      return vtkSLIMTreeCut::LEAVES;
    case CUT_LEVEL:
      return vtkSLIMTreeCut::LEVEL;
    case CUT_ERROR_THRESHOLD:
      return vtkSLIMTreeCut::ERROR_THRESHOLD;
    case CUT_SCREEN_RADIUS:
      return vtkSLIMTreeCut::SCREEN_RADIUS;
    case CUT_SCREEN_ERROR:
      return vtkSLIMTreeCut::SCREEN_ERROR;
    default:
      return -1;
  }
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
  os << indent << "WeightExponent: " << this->WeightExponent << "\n";
  os << indent << "FunctionBlendRefinement: " << (this->FunctionBlendRefinement ? "On" : "Off")
     << "\n";
  os << indent << "FunctionBlendRefinementIterations: " << this->FunctionBlendRefinementIterations
     << "\n";
  os << indent << "BlendMode: " << (this->BlendMode == BLEND_FUNCTIONS ? "Functions" : "Hits")
     << "\n";
  os << indent << "Orientation: " << this->Orientation << "\n";
  static const char* cuts[] = {
    "Leaves", "Level", "ErrorThreshold", "ScreenRadius", "NodeIds", "ScreenError"
  };
  os << indent << "CutMode: " << cuts[this->CutMode] << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "ErrorThreshold: " << this->ErrorThreshold << "\n";
  os << indent << "PixelThreshold: " << this->PixelThreshold << "\n";
  os << indent << "ErrorPixelThreshold: " << this->ErrorPixelThreshold << "\n";
  os << indent << "AdaptPixelThreshold: " << (this->AdaptPixelThreshold ? "On" : "Off") << "\n";
  os << indent << "MaximumPixelThreshold: " << this->MaximumPixelThreshold << "\n";
  os << indent << "FrustumCulling: " << (this->FrustumCulling ? "On" : "Off") << "\n";
  os << indent << "NodeIds: " << this->Internals->ExplicitIds.size() << "\n";
  os << indent << "NumberOfCulledNodes: " << this->NumberOfCulledNodes << "\n";
  os << indent << "EffectivePixelThreshold: " << this->EffectivePixelThreshold << "\n";
  os << indent << "LastCutTime: " << this->LastCutTime << " ms\n";
  os << indent << "LastFrameTime: " << this->LastFrameTime << " s\n";
  os << indent << "NumberOfDrawnNodes: " << this->NumberOfDrawnNodes << "\n";
  os << indent << "MeasurePasses: " << (this->MeasurePasses ? "On" : "Off") << "\n";
  os << indent << "MaximumPointSpriteSize: " << this->MaximumPointSpriteSize << "\n";
}
