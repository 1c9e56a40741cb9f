//VTK::System::Dec
// vtkSLIMBillboardVS: one vertex per SLIM node, drawn as GL_POINTS through an index list.
// gl_VertexID is the node id (the index fetched from the element buffer).
//
// Default: the node's billboard as a point sprite, with no geometry shader: the square
// of side `side` pixels centred on the clamped bound of the projected sphere
// (vtkSLIMBillboardBound), at the bound's depth. Nodes that are culled (outside the view,
// back-facing) or too large for a point sprite (side > slimMaxPointSize: the quad draw
// takes them) are put outside the clip volume, which discards a point whole. The centre
// of a kept point lies inside the viewport, so no implementation clips it away.
// With SLIM_BILLBOARD_QUADS: the node's data for vtkSLIMBillboardGS.
//
// Inputs (per node, vtkSLIMMapper::BuildBufferObjects):
//   vertexMC  node centre in model coordinates minus the mapper's shift (xyz)
//   radiusMC  support radius R
//   coefA     a0 a1 a2 a3   (x^2, y^2, z^2, xy)
//   coefB     a4 a5 a6 a7   (yz, zx, x, y)
//   coefC     a8 a9         (z, 1)
//   scalarMC  the node's colouring value (0 when not colouring by scalars)

in vec4 vertexMC;
in float radiusMC;
in vec4 coefA;
in vec4 coefB;
in vec2 coefC;
in float scalarMC; // the node's colouring value (vtkSLIMMapper, ScalarVisibility)

//SLIM::BillboardBound::Dec

uniform float slimMaxPointSize;
#if SLIM_PEEL_CULL
// A peel's draws (vtkSLIMMapper::RenderPeelPass): the max pyramid of the pixels to peel
// (vtkSLIMPeelMask: level 0 one texel per slimPeelTile^2 pixels, each level above the
// maximum of 2 x 2 below, up to 1 x 1 at slimPeelTopLevel).
uniform sampler2D slimPeelMask;
uniform int slimPeelTile;
uniform int slimPeelTopLevel;
uniform ivec2 slimPeelBaseSize; // level 0's size (a power of two each way)

// True when a pixel to peel may lie under the node's point sprite or quad: the square of
// side `side` pixels centred on the bound [lo, hi] (the point sprite; it holds the quad),
// widened to whole pixels, is looked up at the lowest level where it spans at most 2 x 2
// texels. Conservative: a node it culls draws no fragment on a pixel to peel.
bool slimUnderPeel(vec2 lo, vec2 hi, float side)
{
  vec2 centre = (0.25 * (lo + hi) + 0.5) * slimViewportSize;
  ivec2 last = ivec2(slimViewportSize) - 1;
  ivec2 p0 = clamp(ivec2(floor(centre - 0.5 * side - 0.5)), ivec2(0), last);
  ivec2 p1 = clamp(ivec2(ceil(centre + 0.5 * side - 0.5)), ivec2(0), last);
  ivec2 t0 = p0 / slimPeelTile;
  ivec2 t1 = p1 / slimPeelTile;
  int extent = max(t1.x - t0.x, t1.y - t0.y);
  // 2^level > extent, so that t0 and t1 fall in neighbouring texels at that level (the
  // + 0.5 keeps log2 clear of the powers of two).
  int level = extent > 0 ? int(floor(log2(float(extent) + 0.5))) + 1 : 0;
  level = min(level, slimPeelTopLevel);
  // The level's size from level 0's: textureSize at a per-vertex level gave wrong sizes
  // on llvmpipe (Mesa 22.3), which culled nodes that draw.
  ivec2 top = max(slimPeelBaseSize >> level, ivec2(1)) - 1;
  ivec2 a = min(t0 >> level, top);
  ivec2 b = min(a + 1, top);
  float any = max(max(texelFetch(slimPeelMask, a, level).r,
                    texelFetch(slimPeelMask, ivec2(b.x, a.y), level).r),
    max(texelFetch(slimPeelMask, ivec2(a.x, b.y), level).r, texelFetch(slimPeelMask, b, level).r));
  return any > 0.0;
}
#endif
#if SLIM_SHARP
uniform samplerBuffer slimSharpIndex; // per node: -1 smooth, else sharp (vtkSLIMSharp)
#endif

#ifdef SLIM_BILLBOARD_QUADS
out vec4 centerMCVSOutput; // xyz centre, w radius
out vec4 coefAVSOutput;
out vec4 coefBVSOutput;
out vec2 coefCVSOutput;
out vec2 nodeVSOutput; // node id, colouring value
out float quadVSOutput;  // 1: drawn as a quad (decided here, as the point program does)
#else

// Named as the geometry shader's outputs: the fragment shaders are the same for both.
flat out vec4 centerMCGSOutput;
flat out vec4 coefAGSOutput;
flat out vec4 coefBGSOutput;
flat out vec2 coefCGSOutput;
flat out vec2 nodeGSOutput;
#endif

void main()
{
  vec4 center = vec4(vertexMC.xyz, radiusMC);
  vec2 node = vec2(float(gl_VertexID), scalarMC);
  // The same decision in the point and the quad programs, both in a vertex shader, so
  // that no node is drawn twice (the blend is additive) or not at all.
  vec2 lo;
  vec2 hi;
  float depthNDC;
  float side;
#if SLIM_SHARP
  // The back-facing bound holds for the node's quadric only, not for a sharp node.
  bool away = texelFetch(slimSharpIndex, gl_VertexID).x < 0.0 &&
    slimFacesAway(center, coefA, coefB, coefC);
#else
  bool away = slimFacesAway(center, coefA, coefB, coefC);
#endif
  bool visible = !away && slimBillboardBound(center, lo, hi, depthNDC, side);
#if SLIM_PEEL_CULL
  visible = visible && slimUnderPeel(lo, hi, side);
#endif
#ifdef SLIM_BILLBOARD_QUADS
  quadVSOutput = (visible && side > slimMaxPointSize) ? 1.0 : 0.0;
  centerMCVSOutput = center;
  coefAVSOutput = coefA;
  coefBVSOutput = coefB;
  coefCVSOutput = coefC;
  nodeVSOutput = node;
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
#else
  centerMCGSOutput = center;
  coefAGSOutput = coefA;
  coefBGSOutput = coefB;
  coefCGSOutput = coefC;
  nodeGSOutput = node;
  bool drawn = visible && side <= slimMaxPointSize;
  gl_Position = drawn ? vec4(0.5 * (lo + hi), depthNDC, 1.0) : vec4(0.0, 0.0, 2.0, 1.0);
  gl_PointSize = drawn ? side : 1.0;
#endif
}
