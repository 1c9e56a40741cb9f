// vtkSLIMBillboardBound: the screen bound of a node's sphere and the back-facing test,
// shared by the point-sprite vertex shader and the quad geometry shader (inserted at
// //SLIM::BillboardBound::Dec). See vtkSLIMBillboardGS.glsl for the derivations.
//
// Uniforms: MCVCMatrix, VCDCMatrix, cameraParallel, slimRadiusScale (largest singular
// value of MCVC's 3x3 times the pass's support factor), slimDepthRadiusScale (the same
// for the depth bound), slimSupportFactor, slimOriented, slimGeometry, slimEyeMC,
// slimViewDirMC, slimViewportSize.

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
uniform float slimPointSizeMargin; // pixels: the rasterizer's snapping of point sizes

// True when every hit of the node inside its sphere (slimSupportFactor R) must face away
// from the eye, so that the oriented passes would discard them all.
bool slimFacesAway(vec4 center, vec4 A, vec4 B, vec2 C)
{
  if (slimOriented == 0 || slimGeometry != 0)
  {
    return false;
  }
  vec3 g0 = vec3(B.z, B.w, C.x);
  float q = sqrt(A.x * A.x + A.y * A.y + A.z * A.z + 0.5 * (A.w * A.w + B.x * B.x + B.y * B.y));
  float R = center.w * slimSupportFactor;
  vec3 v;
  float spread;
  if (cameraParallel != 0)
  {
    v = slimViewDirMC;
    spread = 0.0;
  }
  else
  {
    vec3 toCenter = center.xyz - slimEyeMC;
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

// The NDC rectangle [lo, hi] (clamped to the viewport) that holds the projection of the
// sphere (centre, slimRadiusScale R), its depth bound, and the side in pixels of the
// square that holds the rectangle. False when the sphere is outside the view.
bool slimBillboardBound(vec4 center, out vec2 lo, out vec2 hi, out float depthNDC, out float side)
{
  vec3 c = (MCVCMatrix * vec4(center.xyz, 1.0)).xyz;
  float r = center.w * slimRadiusScale;
  // Depth of the sphere's point nearest to the eye (the near plane if it reaches it).
  float zFront = c.z + center.w * slimDepthRadiusScale;
  vec4 front = VCDCMatrix * vec4(0.0, 0.0, zFront, 1.0);
  depthNDC = (cameraParallel == 0 && zFront >= 0.0) ? -1.0 : clamp(front.z / front.w, -1.0, 0.999999);
  side = 0.0;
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
      lo = vec2(2.0);
      hi = vec2(2.0);
      return false; // entirely behind the eye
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
  // View-frustum test of the bound; clamping keeps billboards of huge spheres small.
  if (lo.x > 1.0 || lo.y > 1.0 || hi.x < -1.0 || hi.y < -1.0)
  {
    return false;
  }
  lo = max(lo, vec2(-1.0));
  hi = min(hi, vec2(1.0));
  // The square's side in pixels, with a margin for the rasterizer's rounding of point
  // sizes (vtkSLIMMapper: half GL_POINT_SIZE_GRANULARITY, at least 1/64 pixel).
  vec2 sides = 0.5 * (hi - lo) * slimViewportSize + slimPointSizeMargin;
  side = max(sides.x, sides.y);
  return true;
}
