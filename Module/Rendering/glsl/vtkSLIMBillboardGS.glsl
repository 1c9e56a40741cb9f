//VTK::System::Dec
// vtkSLIMBillboardGS: the billboard of a node too large for a point sprite: the
// screen-aligned rectangle, emitted directly in NDC, that covers the projection of the
// node's sphere of radius slimRadiusScale * R (R for the nearest-hit pass, the blend
// radius for the blend pass).
//
// Perspective: the tight bound of the projected sphere. For each screen axis a, with the
// centre c in VC and D = -c.z, the planes through the eye tangent to the sphere have slopes
// u = (c_a D +- r sqrt(c_a^2 + D^2 - r^2)) / (D^2 - r^2), and ndc_a = P_aa u - P_a2
// (Mara and McGuire 2013). A sphere that reaches the eye plane covers the whole viewport.
// Parallel: the centre +- r through VCDCMatrix. The bound is clamped to the viewport.
//
// Most nodes are drawn as point sprites by vtkSLIMBillboardVS alone (no geometry stage:
// 8% less time per frame for a 582k-leaf tree on llvmpipe); this geometry shader
// draws the others, whose square would exceed slimMaxPointSize pixels, as two-triangle
// quads of the bound itself, in a second draw of the same nodes. A point is one primitive
// to the rasterizer where a quad is two: Mesa's llvmpipe shades whole 4x4 blocks per
// primitive, so the quad's diagonal costs blocks twice. The bound and the back-facing
// test below are in vtkSLIMBillboardBound.glsl.
//
// The fragment shaders compute the eye ray from gl_FragCoord (vtkSLIMRayQuadric), so
// nothing but the node's own data is passed on.
//
// The depth is that of the point of the sphere of radius slimDepthRadiusScale * R
// nearest to the eye: no fragment of the node can be nearer, so the depth test can reject
// whole nodes behind what is already there (pass 1 declares depth_greater; pass 2 tests
// against pass 1's depth without writing).
//
// Oriented trees: a node all of whose hits inside its sphere (radius slimSupportFactor R)
// must face away from the eye emits nothing, since those hits would be discarded. With
// g0 = grad f(0) and |grad f(x) - g0| <= 2 |Q| |x| (|Q| <= Frobenius norm), every ray
// direction d through the sphere sees d . grad f >= v . g0 - |g0| |d - v| - 2 |Q| R > 0
// when that bound is positive, v being the direction to the centre and |d - v| at most
// (pi/2) R / D at distance D (0 under parallel projection).
//
// Uniforms: those of vtkSLIMBillboardBound, slimMaxPointSize.

layout(points) in;
layout(triangle_strip, max_vertices = 4) out;

//SLIM::BillboardBound::Dec

uniform float slimMaxPointSize;

in vec4 centerMCVSOutput[];
in vec4 coefAVSOutput[];
in vec4 coefBVSOutput[];
in vec2 coefCVSOutput[];
in vec2 nodeVSOutput[];
in float quadVSOutput[];

flat out vec4 centerMCGSOutput;
flat out vec4 coefAGSOutput;
flat out vec4 coefBGSOutput;
flat out vec2 coefCGSOutput;
flat out vec2 nodeGSOutput;

void emitCorner(vec2 ndc, float depthNDC)
{
  centerMCGSOutput = centerMCVSOutput[0];
  coefAGSOutput = coefAVSOutput[0];
  coefBGSOutput = coefBVSOutput[0];
  coefCGSOutput = coefCVSOutput[0];
  nodeGSOutput = nodeVSOutput[0];
  gl_Position = vec4(ndc, depthNDC, 1.0);
  EmitVertex();
}

void main()
{
  vec2 lo;
  vec2 hi;
  float depthNDC;
  float side;
  // The vertex shader decided (culled, point sprite or quad).
  if (quadVSOutput[0] < 0.5 || !slimBillboardBound(centerMCVSOutput[0], lo, hi, depthNDC, side))
  {
    return;
  }
  emitCorner(vec2(lo.x, lo.y), depthNDC);
  emitCorner(vec2(hi.x, lo.y), depthNDC);
  emitCorner(vec2(lo.x, hi.y), depthNDC);
  emitCorner(vec2(hi.x, hi.y), depthNDC);
  EndPrimitive();
}
