//VTK::System::Dec
// vtkSLIMBillboardGS: the screen-aligned square or rectangle, emitted directly in NDC,
// that covers the projection of the node's sphere of radius slimSupportFactor * R (R for
// the nearest-hit pass, the blend radius for the blend pass).
//
// Perspective: the tight bound of the projected sphere. For each screen axis a, with the
// centre c in VC and D = -c.z, the planes through the eye tangent to the sphere have slopes
// u = (c_a D +- r sqrt(c_a^2 + D^2 - r^2)) / (D^2 - r^2), and ndc_a = P_aa u - P_a2
// (Mara and McGuire 2013). A sphere that reaches the eye plane covers the whole viewport.
// Parallel: the centre +- r through VCDCMatrix. The bound is clamped to the viewport.
//
// Two variants (SLIM_BILLBOARD_QUADS defined or not, one draw each): by default a point
// sprite whose square holds the bound, for nodes whose square fits slimMaxPointSize
// pixels; with SLIM_BILLBOARD_QUADS, a two-triangle quad of the bound itself for the
// others. A point is one primitive to the rasterizer where a quad is two: Mesa's llvmpipe
// shades whole 4x4 blocks per primitive, so the quad's diagonal costs blocks twice. The
// point's centre is the centre of the clamped bound, so it lies inside the viewport and no
// implementation clips it away.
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
// Uniforms: MCVCMatrix, VCDCMatrix, cameraParallel, slimRadiusScale (largest singular
// value of MCVC's 3x3 times the pass's support factor), slimDepthRadiusScale (the same
// for the depth bound), slimViewportSize, slimMaxPointSize.

layout(points) in;
#ifdef SLIM_BILLBOARD_QUADS
layout(triangle_strip, max_vertices = 4) out;
#else
layout(points, max_vertices = 1) out;
#endif

uniform mat4 MCVCMatrix;
uniform mat4 VCDCMatrix;
uniform int cameraParallel;
uniform float slimRadiusScale;
uniform float slimDepthRadiusScale;
uniform float slimSupportFactor;
uniform int slimOriented;
uniform int slimGeometry; // 0: quadrics; spheres and billboards are never culled here
uniform vec3 slimEyeMC;
uniform vec3 slimViewDirMC;
uniform vec2 slimViewportSize;
uniform float slimMaxPointSize;

in vec4 centerMCVSOutput[];
in vec4 coefAVSOutput[];
in vec4 coefBVSOutput[];
in vec2 coefCVSOutput[];
in vec2 nodeVSOutput[];

flat out vec4 centerMCGSOutput;
flat out vec4 coefAGSOutput;
flat out vec4 coefBGSOutput;
flat out vec2 coefCGSOutput;
flat out vec2 nodeGSOutput;
float frontDepthNDC;

void emitNode(vec2 ndc, float size)
{
  centerMCGSOutput = centerMCVSOutput[0];
  coefAGSOutput = coefAVSOutput[0];
  coefBGSOutput = coefBVSOutput[0];
  coefCGSOutput = coefCVSOutput[0];
  nodeGSOutput = nodeVSOutput[0];
  gl_Position = vec4(ndc, frontDepthNDC, 1.0);
#ifndef SLIM_BILLBOARD_QUADS
  gl_PointSize = size;
#endif
  EmitVertex();
}

bool slimFacesAway()
{
  if (slimOriented == 0 || slimGeometry != 0)
  {
    return false;
  }
  vec4 A = coefAVSOutput[0];
  vec4 B = coefBVSOutput[0];
  vec2 C = coefCVSOutput[0];
  vec3 g0 = vec3(B.z, B.w, C.x);
  float q = sqrt(A.x * A.x + A.y * A.y + A.z * A.z + 0.5 * (A.w * A.w + B.x * B.x + B.y * B.y));
  float R = centerMCVSOutput[0].w * slimSupportFactor;
  vec3 v;
  float spread;
  if (cameraParallel != 0)
  {
    v = slimViewDirMC;
    spread = 0.0;
  }
  else
  {
    vec3 toCenter = centerMCVSOutput[0].xyz - slimEyeMC;
    float D = length(toCenter);
    if (D <= R)
    {
      return false;
    }
    v = toCenter / D;
    spread = 1.5707964 * R / D;
  }
  return dot(v, g0) - length(g0) * spread - 2.0 * q * R > 0.0;
}

void main()
{
  if (slimFacesAway())
  {
    return;
  }
  vec3 c = (MCVCMatrix * vec4(centerMCVSOutput[0].xyz, 1.0)).xyz;
  float r = centerMCVSOutput[0].w * slimRadiusScale;
  // Depth of the sphere's point nearest to the eye (the near plane if it reaches it).
  float zFront = c.z + centerMCVSOutput[0].w * slimDepthRadiusScale;
  vec4 front = VCDCMatrix * vec4(0.0, 0.0, zFront, 1.0);
  frontDepthNDC = (cameraParallel == 0 && zFront >= 0.0) ? -1.0 : clamp(front.z / front.w, -1.0, 0.999999);
  vec2 lo;
  vec2 hi;
  if (cameraParallel != 0)
  {
    vec4 a = VCDCMatrix * vec4(c.xy - vec2(r), c.z, 1.0);
    vec4 b = VCDCMatrix * vec4(c.xy + vec2(r), c.z, 1.0);
    lo = min(a.xy, b.xy);
    hi = max(a.xy, b.xy);
  }
  else
  {
    float D = -c.z;
    if (D <= -r)
    {
      return; // entirely behind the eye
    }
    float den = D * D - r * r;
    if (D <= r || den <= 1e-6 * D * D)
    {
      lo = vec2(-1.0);
      hi = vec2(1.0);
    }
    else
    {
      vec2 s = r * sqrt(max(c.xy * c.xy + vec2(den), vec2(0.0)));
      vec2 u0 = (c.xy * D - s) / den;
      vec2 u1 = (c.xy * D + s) / den;
      vec2 P = vec2(VCDCMatrix[0][0], VCDCMatrix[1][1]);
      vec2 Q = vec2(VCDCMatrix[2][0], VCDCMatrix[2][1]);
      vec2 n0 = P * u0 - Q;
      vec2 n1 = P * u1 - Q;
      lo = min(n0, n1);
      hi = max(n0, n1);
    }
  }
  // View-frustum test of the bound; clamping keeps quads of huge spheres small.
  if (lo.x > 1.0 || lo.y > 1.0 || hi.x < -1.0 || hi.y < -1.0)
  {
    return;
  }
  lo = max(lo, vec2(-1.0));
  hi = min(hi, vec2(1.0));
  // The square's side in pixels, with 1/16 pixel of margin for the rasterizer's
  // sub-pixel snapping (8 bits on llvmpipe and current GPUs).
  vec2 sides = 0.5 * (hi - lo) * slimViewportSize + 0.0625;
  float side = max(sides.x, sides.y);
#ifdef SLIM_BILLBOARD_QUADS
  if (side <= slimMaxPointSize)
  {
    return; // drawn as a point sprite
  }
  emitNode(vec2(lo.x, lo.y), 0.0);
  emitNode(vec2(hi.x, lo.y), 0.0);
  emitNode(vec2(lo.x, hi.y), 0.0);
  emitNode(vec2(hi.x, hi.y), 0.0);
#else
  if (side > slimMaxPointSize)
  {
    return; // drawn as a quad
  }
  emitNode(0.5 * (lo + hi), side);
#endif
  EndPrimitive();
}
