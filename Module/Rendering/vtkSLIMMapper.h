// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMMapper
 * @brief   Renders a SLIM tree by GPU ray casting (no polygonization).
 *
 * The input is a SLIM tree (vtkSLIMTree schema: one point per node with `Radius` and
 * `Coefficients`). Every node stays resident in GPU buffers (one vertex per node:
 * centre, radius, ten coefficients, level); a frame draws a subset, the leaves by default
 * or the ids given with SetNodeIds(), through an index list, so changing the subset
 * uploads only indices. Mappers of the same tree object share its node buffers (in one
 * render window) and its cut data, so call Modified() on a tree changed in place (VTK's
 * convention): a tree whose MTime did not change is taken to be the same. Each node is one
 * billboard, computed directly in NDC and provably covering the projection of its sphere (the tight
 * bound under perspective, centre +- r under parallel projection): a point sprite whose square
 * holds that bound, from the vertex shader, or, for nodes larger than the largest point sprite (see
 * MaximumPointSpriteSize), a quad of the bound from a geometry shader in a second draw.
 * Three passes, after Kanai,
 * Ohtake, Kawata and Kase, "Direct Rendering of Point-Based Implicit Surfaces on GPUs"
 * (2006):
 *
 *  1. **Nearest hit**: per fragment, the pixel's eye ray (computed from gl_FragCoord) is
 *     intersected, in node-local coordinates, with the node's quadric (numerically stable
 *     roots; linear and degenerate cases) inside its support sphere R; front-facing hits
 *     only for oriented trees. The nearest hit wins a depth test on `gl_FragDepth`
 *     computed from the hit; its ray parameter t and node id go to an RG32F target.
 *  2. **Blend**: additive blending into an RGBA32F and an R32F target (two draw buffers):
 *     (sum w grad f(p), sum w) and sum w s, where each node whose blend sphere
 *     (BlendRadiusFactor x R) contains the pass-1 hit P contributes its own hit
 *     p = P + s D nearest to P along the ray, unless farther than ProximityFactor x R.
 *     w is the quadratic B-spline of |P - c| over the blend radius (continuous zero at
 *     the rim), raised to WeightExponent: 1 by default (the authors' GPU blend state
 *     squared it by accident; against the CPU reference on the moai, w gives normals
 *     within 3 degrees on 99.2% of pixels, w^2 on 98.5%). The depth test (no writes)
 *     against pass 1's depth skips nodes whose reach lies wholly behind P. With
 *     HitsBlendGate on (off by default), a pixel whose sum w is below it is drawn again
 *     from behind P (the function blend's peels), or left empty.
 *  3. **Resolve**: divide, normalize the gradient, shade with VTK's own lighting code
 *     (the renderer's lights and the actor's vtkProperty), write the depth of the blended
 *     point so the surface composites with other opaque geometry in either order. Pixels
 *     with no hit keep what was there. It draws (no blit) into whatever framebuffer is
 *     bound, so it works in multisampled windows and inside render passes.
 *
 * Own FBOs and textures are created lazily, sized to the current viewport each frame and
 * freed in ReleaseGraphicsResources(). GL state goes through vtkOpenGLState and is
 * restored; the previous framebuffer bindings are restored, never bound to 0.
 *
 * Display modes for inspection: shaded, normal, depth, node id, weight sum, level, the
 * support spheres, the billboards.
 *
 * Colours: the actor's vtkProperty; or, with ScalarVisibility on, a per-node array (the
 * usual selection: SetScalarModeToUsePointFieldData() and SelectColorArray(name), or the
 * point scalars) blended like the surface (sum w v / sum w) and mapped through the lookup
 * table over ScalarRange (or the table's range with UseLookupTableScalarRange), component
 * or magnitude as the table's VectorMode says. Off by default: a tree's arrays (radius,
 * error...) are not colours.
 *
 * Hardware selection (vtkHardwareSelector, vtkPropPicker...) sees the SLIM actor where
 * its surface is; point and cell selections report the node whose quadric was hit first
 * at each pixel (a tree has one point and one vertex cell per node, so both ids are node
 * ids).
 *
 * @warning The surface is opaque: property opacity is ignored (HasTranslucent... false).
 * @warning Node coordinates are uploaded as floats relative to the tree's centre.
 * @warning Parallel projections with a view shear (vtkCamera::SetViewShear): the rays
 * follow the shear, but the billboards bound the spheres as if unsheared.
 * @sa vtkSLIMTree vtkSLIMRayCaster
 */
#ifndef vtkSLIMMapper_h
#define vtkSLIMMapper_h

#include "vtkOpenGLPolyDataMapper.h"
#include "vtkSLIMRenderingModule.h" // For export macro

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

class vtkIdList;
class vtkImageData;
class vtkDataArray;
class vtkLODProp3D;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkProperty;
class vtkTextureObject;
class vtkSLIMTreeCut;

class VTKSLIMRENDERING_EXPORT vtkSLIMMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkSLIMMapper* New();
  vtkTypeMacro(vtkSLIMMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum DisplayModes
  {
    SHADED = 0,
    NORMAL = 1,
    DEPTH = 2, ///< distance to the eye, white to black over what the drawn spheres span
    NODE_ID = 3,
    WEIGHT_SUM = 4,      ///< sum S of the blend weights, grey S / (S + 1) (0.5 at S = 1)
    LEVEL = 5,           ///< tree depth of the node hit first, blue (roots) to red
    SUPPORT_SPHERES = 6, ///< the support spheres (radius R) of the drawn nodes, shaded
    BILLBOARDS = 7       ///< the pass-1 billboards, flat, coloured by node id
  };

  ///@{
  /** What the resolve pass shows (default SHADED). */
  vtkSetClampMacro(DisplayMode, int, SHADED, BILLBOARDS);
  vtkGetMacro(DisplayMode, int);
  void SetDisplayModeToShaded() { this->SetDisplayMode(SHADED); }
  void SetDisplayModeToNormal() { this->SetDisplayMode(NORMAL); }
  void SetDisplayModeToDepth() { this->SetDisplayMode(DEPTH); }
  void SetDisplayModeToNodeId() { this->SetDisplayMode(NODE_ID); }
  void SetDisplayModeToWeightSum() { this->SetDisplayMode(WEIGHT_SUM); }
  void SetDisplayModeToLevel() { this->SetDisplayMode(LEVEL); }
  void SetDisplayModeToSupportSpheres() { this->SetDisplayMode(SUPPORT_SPHERES); }
  void SetDisplayModeToBillboards() { this->SetDisplayMode(BILLBOARDS); }
  ///@}

  ///@{
  /** Blend radius in units of the support radius R (default 1.5, as the authors). */
  vtkSetClampMacro(BlendRadiusFactor, double, 1.0, 4.0);
  vtkGetMacro(BlendRadiusFactor, double);
  ///@}

  ///@{
  /** Blend-pass hits farther than this times R from the pass-1 hit are rejected (k). */
  vtkSetClampMacro(ProximityFactor, double, 0.0, 100.0);
  vtkGetMacro(ProximityFactor, double);
  ///@}

  ///@{
  /**
   * The blend of hits' gate (issue 14): a pixel whose pass-1 hit P gathers a sum of weights
   * below this from the nodes that have their own root near P (the blend's sum w) is
   * taken for a node's quadric where the blended surface is not (beyond a crease or a rim,
   * near the edge of its support, where no neighbour agrees), and pass 1 and the blend run
   * again behind it (the function blend's peel, RenderPeelPass); a pixel still below it
   * after the peels has no surface. 0 turns the gate off (the paper's blend, every pass-1
   * hit kept). Weights are the B-spline of vtkSLIMBlendMath (0.75 at a node's centre,
   * 0.125 at its support radius). Ignored by the function blend, which has its own gate.
   * Default: see docs/accuracy.md ("A gate for the blend of hits").
   */
  vtkSetClampMacro(HitsBlendGate, double, 0.0, 10.0);
  vtkGetMacro(HitsBlendGate, double);
  ///@}

  ///@{
  /** Blend with w (1, default) or w^2 (2, what the authors' GPU blend state did). */
  vtkSetClampMacro(WeightExponent, int, 1, 2);
  vtkGetMacro(WeightExponent, int);
  ///@}

  enum BlendModes
  {
    /** The paper's blend: the weighted mean of each node's own hit near P (default). */
    BLEND_HITS = 0,
    /**
     * The zero along the ray of the weighted sum of the node quadrics (weights taken at
     * P), from the sums of their ray polynomials f_i(P + s D) = a_i s^2 + b_i s + c_i: the
     * blended implicit of vtkSLIMImplicitFunction, which the CPU reference ray casts, so
     * the two agree where neighbouring nodes disagree (creases, coarse patches). Oriented
     * trees only (the signs of unoriented quadrics do not add up); unoriented trees are
     * drawn with BLEND_HITS. Where the sum has no root within reach of P (P is a node's
     * quadric beyond an edge), passes 1 and 2 run again from behind P on those pixels only
     * (two peels; in all about twice the frame time of BLEND_HITS on llvmpipe, see
     * docs/accuracy.md), so that the surface behind is found rather than left a pinhole.
     * The choice for CAD parts (no fringes at silhouettes).
     */
    BLEND_FUNCTIONS = 1
  };

  ///@{
  /** How pass 2 blends the nodes around the pass-1 hit P (BlendModes). */
  vtkSetClampMacro(BlendMode, int, BLEND_HITS, BLEND_FUNCTIONS);
  vtkGetMacro(BlendMode, int);
  void SetBlendModeToHits() { this->SetBlendMode(BLEND_HITS); }
  void SetBlendModeToFunctions() { this->SetBlendMode(BLEND_FUNCTIONS); }
  ///@}

  ///@{
  /**
   * BLEND_FUNCTIONS only: blend a second time around the first estimate (the roots of the
   * summed polynomials), so that the weights and polynomials are taken there rather than
   * at the nearest node's hit; one more blend pass and a full-screen pass (default off).
   */
  vtkSetMacro(FunctionBlendRefinement, bool);
  vtkGetMacro(FunctionBlendRefinement, bool);
  vtkBooleanMacro(FunctionBlendRefinement, bool);
  ///@}

  ///@{
  /**
   * With FunctionBlendRefinement: how many times the hits are moved to the roots of the
   * summed polynomials and the nodes blended again there (default 1). Each iteration
   * costs a blend pass and a full-screen pass; where the weights change fast along the
   * ray (creases), more iterations bring the surface closer to the blended implicit (the
   * authors' pai: normals within 3 degrees of the CPU reference on 97.9% of the pixels
   * after 1, 98.7% after 2, 99.1% after 4).
   */
  vtkSetClampMacro(FunctionBlendRefinementIterations, int, 1, 8);
  vtkGetMacro(FunctionBlendRefinementIterations, int);
  ///@}

  ///@{
  /**
   * Orientation: -1 (default) from the tree's `SLIMOriented` field, 1 oriented (only hits
   * where the ray enters the surface), 0 unoriented (any hit).
   */
  vtkSetClampMacro(Orientation, int, -1, 1);
  vtkGetMacro(Orientation, int);
  ///@}

  ///@{
  /**
   * Which nodes a frame draws: a cut of the tree (see vtkSLIMTreeCut for its modes and
   * thresholds: leaves by default, a level, an error threshold, the paper's screen-radius
   * LOD, or the error-guarded screen LOD; frustum culling), computed for the frame's view
   * when a screen mode or culling needs it and kept while view, settings and tree stay.
   * The mapper owns one by default; set another to share settings. The mapper sets the
   * cut's tree (its input) and CullRadiusFactor (its BlendRadiusFactor: culling keeps every
   * node that can reach a pixel), and, while interacting, its ThresholdScale. The mapper's
   * MTime includes the cut's. Only the index list of the cut is uploaded; the nodes stay
   * resident. nullptr is refused (the mapper keeps its cut).
   */
  void SetTreeCut(vtkSLIMTreeCut* cut);
  vtkSLIMTreeCut* GetTreeCut();
  ///@}

  ///@{
  /**
   * SCREEN_RADIUS and SCREEN_ERROR cuts: while the renderer gives the actor less than a
   * second (interaction: vtkRenderWindowInteractor's DesiredUpdateRate), the cut's
   * thresholds are scaled up (vtkSLIMTreeCut::SetThresholdScale), to at most
   * MaximumPixelThreshold for the radius, while the last frame took longer than the
   * allocated time, and back toward 1 when it took less than half of it. Still renders
   * (StillUpdateRate) use the cut's own thresholds. Default on.
   */
  vtkSetMacro(AdaptPixelThreshold, bool);
  vtkGetMacro(AdaptPixelThreshold, bool);
  vtkBooleanMacro(AdaptPixelThreshold, bool);
  vtkSetClampMacro(MaximumPixelThreshold, double, 0.1, 1e4);
  vtkGetMacro(MaximumPixelThreshold, double);
  ///@}

  /**
   * Draw these node ids instead of the tree cut; nullptr goes back to the cut. Ids outside
   * the tree are ignored with a warning.
   */
  void SetNodeIds(vtkIdList* ids);
  /** Whether the mapper draws the ids given to SetNodeIds() rather than its cut. */
  bool GetUsesNodeIds() const;

  /**
   * Fill a vtkLODProp3D with one vtkSLIMMapper per tree depth (a LEVEL cut, 0 .. max level;
   * the finest is the leaves) sharing `property`, so that its automatic selection picks
   * the finest level that fits the allocated render time. Returns the number of LODs
   * added (0 for an invalid tree); `lodIds`, if given, receives the vtkLODProp3D ids,
   * coarsest first.
   */
  static int AddLevelsToLODProp3D(vtkLODProp3D* prop,
    vtkPolyData* tree,
    vtkProperty* property,
    vtkIdList* lodIds = nullptr);

  ///@{
  /** Statistics of the last frame. */
  vtkGetMacro(NumberOfDrawnNodes, vtkIdType);
  vtkGetMacro(NumberOfCulledNodes, vtkIdType);
  vtkGetMacro(NumberOfVisitedNodes, vtkIdType);
  /** Radius threshold the last frame used (the cut's PixelThreshold, or raised while
   * interacting). */
  vtkGetMacro(EffectivePixelThreshold, double);
  /** CPU time of the last cut computed, milliseconds (a frame whose view, settings and
   * tree are those of the frame before keeps its cut and computes nothing). */
  vtkGetMacro(LastCutTime, double);
  /** GPU time of a recent frame (all three passes; read a frame late so that nothing
   * waits, except a mapper's first frame), seconds. Also the mapper's TimeToDraw. */
  vtkGetMacro(LastFrameTime, double);
  ///@}

  ///@{
  /**
   * Largest billboard, in pixels, drawn as a point sprite; larger ones are drawn as
   * two-triangle quads by a second draw of the same nodes (it runs only when the camera
   * and the tree's largest node make it possible). 0 (default): the OpenGL
   * implementation's limit (GL_POINT_SIZE_RANGE; 255 on Mesa's llvmpipe). The picture does
   * not depend on it (except in the BILLBOARDS display mode, which shows the squares); it
   * is here to test and profile both paths.
   */
  vtkSetClampMacro(MaximumPointSpriteSize, double, 0.0, 8192.0);
  vtkGetMacro(MaximumPointSpriteSize, double);
  /** The limit the last frame used: MaximumPointSpriteSize or the implementation's. */
  double GetEffectivePointSpriteSize() const;
  /** Pixels added to each point sprite's side for the rasterizer's rounding of sizes. */
  double GetPointSpriteMargin() const;
  ///@}

  enum Passes
  {
    NEAREST_HIT_PASS = 0,
    BLEND_PASS = 1,
    RESOLVE_PASS = 2
  };

  ///@{
  /**
   * When on, each pass of every frame is measured with GL queries: GPU time and, where
   * the driver has ARB_pipeline_statistics_query, fragment-shader invocations. Reading
   * the results waits for the GPU, so leave it off except to profile (default off).
   */
  vtkSetMacro(MeasurePasses, bool);
  vtkGetMacro(MeasurePasses, bool);
  vtkBooleanMacro(MeasurePasses, bool);
  ///@}

  ///@{
  /**
   * Trees with sharp nodes: when on (the default), each billboard pass draws the smooth
   * nodes with the smooth program and only the sharp nodes with the sharp one (which costs
   * more per fragment); off, every node goes through the sharp program. Both draw the same
   * image (a check and a measure of the split; docs/sharp-features.md).
   */
  vtkSetMacro(SplitSharpNodes, bool);
  vtkGetMacro(SplitSharpNodes, bool);
  vtkBooleanMacro(SplitSharpNodes, bool);
  ///@}

  ///@{
  /**
   * The peels (the function blend's, and the blend of hits' with HitsBlendGate on) redraw
   * passes 1 and 2 behind the rejected pixels only. When on (the default), their draws
   * cull, in the vertex shader, every node that covers no such pixel, by a max pyramid of
   * those pixels (vtkSLIMPeelMask); the image is the same as with it off, which draws
   * every node (and is there to check and measure that).
   */
  vtkSetMacro(PeelCulling, bool);
  vtkGetMacro(PeelCulling, bool);
  vtkBooleanMacro(PeelCulling, bool);
  ///@}

  /**
   * With MeasurePasses on (and ARB_pipeline_statistics_query), the primitives the last
   * frame's peels passed to the rasterizer, over all their node draws (a point sprite is
   * one, a quad two; culled nodes none); 0 when no peel ran, -1 when not measured.
   */
  vtkIdType GetPeelPrimitives() const;

  ///@{
  /** Measurements of the last frame (MeasurePasses on): milliseconds, fragments (-1: n/a). */
  double GetPassTime(int pass) const;
  vtkIdType GetPassFragments(int pass) const;
  ///@}

  /**
   * The surface of the last frame as images, read back from the mapper's render targets
   * (call right after the render, with the window's context available): an image of the
   * last viewport's size with point arrays `Depth` (float; distance along the ray from
   * the eye, or from the near-plane point under parallel projection; NaN where no hit),
   * `Position` (3 floats, world), `Normal` (3 floats, world, toward the viewer), `Mask`
   * (unsigned char, 1 where hit) — the layout of vtkSLIMRayCaster's output. Row 0 is the
   * bottom. After a frame that drew no node (all culled, an empty tree), an image with no
   * hit. Returns false if nothing was rendered yet.
   */
  bool GetSurfaceBuffers(vtkImageData* buffers);

  void ReleaseGraphicsResources(vtkWindow* win) override;
  /** Includes the tree cut's MTime. */
  vtkMTimeType GetMTime() override;
  bool HasTranslucentPolygonalGeometry() override { return false; }
  using vtkOpenGLPolyDataMapper::GetBounds;
  double* GetBounds() override;

protected:
  vtkSLIMMapper();
  ~vtkSLIMMapper() override;

  void RenderPieceDraw(vtkRenderer* ren, vtkActor* act) override;
  void RenderPieceFinish(vtkRenderer* ren, vtkActor* act) override;
  void ComputeBounds() override;
  bool GetNeedToRebuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;
  void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;

  void GetShaderTemplate(std::map<vtkShader::Type, vtkShader*> shaders,
    vtkRenderer* ren,
    vtkActor* act) override;
  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders,
    vtkRenderer* ren,
    vtkActor* act) override;
  void ReplaceShaderPicking(std::map<vtkShader::Type, vtkShader*> shaders,
    vtkRenderer* ren,
    vtkActor* act) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void SetCameraShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;

  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  /** Whether pass 2 uses the function blend (BLEND_FUNCTIONS, oriented tree, surface modes). */
  bool UsesFunctionBlend();
  /** The gate of the blend of hits that applies to this frame (HitsBlendGate, or 0 for the
   * function blend and the support-sphere and billboard modes). */
  double HitsGate();
  /** The compiled-in variant of the billboard program of `bo` (geometry, blend, colours,
   * sharp). */
  int ShaderKey(const vtkOpenGLHelper* bo);
  /** Whether `bo`'s billboard program is the sharp one (SLIM_SHARP). */
  bool UsesSharpProgram(const vtkOpenGLHelper* bo);
  /** What the billboard passes draw: 0 the quadrics, 1 the support spheres, 2 the
   * billboards (the display mode's geometry). */
  int BillboardGeometry() const;
  /** The compiled-in variant of the resolve program (blend kind, colours). */
  int ResolveShaderKey();
  /** ScalarVisibility: the array that colours the nodes (one tuple per node), or nullptr;
   * the component used (-1: the magnitude). */
  vtkDataArray* ColoringArray(int& component);
  /** Whether the shaded surface takes its colour from ColoringArray and the lookup table. */
  bool UsesScalarColors();
  /** The lookup table over its range, sampled into the resolve's colour-table texture. */
  vtkTextureObject* UpdateColorTable(vtkOpenGLRenderWindow* win);

  /** Choose this frame's nodes and upload their indices if they changed; false if none. */
  bool UpdateCut(vtkActor* act);
  /** The frame's matrices and rays (vtkSLIMFrameGeometry) from the camera and the actor. */
  void UpdateFrameGeometry(vtkRenderer* ren, vtkActor* act, const int viewport[4]);

  ///@{
  /**
   * The passes of a frame, after the paper. Passes 1 and 2 (and the refinement) draw into
   * the mapper's own targets; the resolve into whatever framebuffer is bound. Each returns
   * false when its programs did not build.
   */
  bool RenderNearestHitPass(vtkRenderer* ren, vtkActor* act);
  bool RenderBlendPass(vtkRenderer* ren,
    vtkActor* act,
    vtkTextureObject* hits,
    bool depthTest,
    bool clear,
    bool peel = false);
  bool RenderRefinePass(vtkRenderer* ren, vtkActor* act);
  bool RenderPeelPass(vtkRenderer* ren, vtkActor* act);
  bool RenderRefineQuad(vtkRenderer* ren,
    vtkTextureObject* from,
    vtkOpenGLFramebufferObject* to,
    unsigned int drawBuffers,
    int peel,
    bool keepRejected,
    float maskValue);
  bool RefinedHits() { return this->UsesFunctionBlend() && this->FunctionBlendRefinement; }
  bool RenderResolvePass(vtkRenderer* ren, vtkActor* act);
  ///@}
  /** One draw of the cut's nodes as billboards with `bo`'s program (points or quads). */
  bool DrawNodes(vtkOpenGLHelper& bo, vtkRenderer* ren, vtkActor* act, vtkTextureObject* hits);
  /** The draw of the `count` nodes from `first` in the index buffer, with `bo`'s program. */
  bool DrawNodeRange(vtkOpenGLHelper& bo,
    vtkRenderer* ren,
    vtkActor* act,
    vtkTextureObject* hits,
    size_t first,
    size_t count);

  int DisplayMode = SHADED;
  double BlendRadiusFactor = 1.5;
  double ProximityFactor = 1.0;
  double HitsBlendGate = 0.0;
  int WeightExponent = 1;
  int BlendMode = BLEND_HITS;
  bool FunctionBlendRefinement = false;
  int FunctionBlendRefinementIterations = 1;
  int Orientation = -1;
  bool MeasurePasses = false;
  bool SplitSharpNodes = true;
  bool PeelCulling = true;
  double MaximumPointSpriteSize = 0.0;
  bool AdaptPixelThreshold = true;
  double MaximumPixelThreshold = 64.0;
  vtkIdType NumberOfDrawnNodes = 0;
  vtkIdType NumberOfCulledNodes = 0;
  vtkIdType NumberOfVisitedNodes = 0;
  double EffectivePixelThreshold = 2.0;
  double LastCutTime = 0.0;
  double LastFrameTime = 0.0;

private:
  vtkSLIMMapper(const vtkSLIMMapper&) = delete;
  void operator=(const vtkSLIMMapper&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
