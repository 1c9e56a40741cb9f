//SLIM::MathMacros::Dec
// vtkSLIMBillboardMath: the screen bound of a node's sphere and the back-facing test as
// pure functions of their inputs, shared by the billboard shaders (through
// vtkSLIMBillboardBound, which passes the uniforms) and by C++ (vtkSLIMShaderMath.h). See
// vtkSLIMBillboardGS.glsl for the derivations. Matrices as in GLSL (column-major): MCVC
// model -> view, VCDC view -> clip (VTK's projection).

// True when the sphere at view depth D (= -z of its centre) of radius r reaches the eye
// plane, or nearly (its perspective bound would be unstable): its bound is the viewport.
SLIM_INLINE bool slimSphereCoversView(float D, float r)
{
  return D <= r || D * D - r * r <= 1e-6f * D * D;
}

// True when every hit of the node (centre and R in `center`, coefficients A, B, C) inside
// its sphere of radius supportFactor R must face away from the eye at eyeMC (perspective)
// or along viewDirMC (parallel), so that the oriented passes would discard them all.
SLIM_INLINE bool slimFacesAway(vec4 center, vec4 A, vec4 B, vec2 C, float supportFactor,
  bool parallel, vec3 eyeMC, vec3 viewDirMC)
{
  vec3 g0 = vec3(B.z, B.w, C.x);
  float q = sqrt(A.x * A.x + A.y * A.y + A.z * A.z + 0.5f * (A.w * A.w + B.x * B.x + B.y * B.y));
  float R = center.w * supportFactor;
  vec3 v;
  float spread;
  if (parallel)
  {
    v = viewDirMC;
    spread = 0.0f;
  }
  else
  {
    vec3 toCenter = vec3(center) - eyeMC;
    float D = length(toCenter);
    if (D <= R)
    {
      return false;
    }
    v = toCenter / D;
    spread = 1.5707964f * R / D;
  }
  return dot(v, g0) - length(g0) * spread - 2.0f * q * R > 0.0f;
}

// The NDC rectangle [lo, hi] (clamped to the viewport) that holds the projection of the
// sphere (centre, radiusScale R), its depth bound (the sphere of radius
// depthRadiusScale R), and the side in pixels of the square that holds the rectangle, plus
// pointSizeMargin. False when the sphere is outside the view.
SLIM_INLINE bool slimBillboardBound(vec4 center, mat4 MCVC, mat4 VCDC, bool parallel,
  float radiusScale, float depthRadiusScale, vec2 viewportSize, float pointSizeMargin,
  SLIM_OUT(vec2) lo, SLIM_OUT(vec2) hi, SLIM_OUT(float) depthNDC, SLIM_OUT(float) side)
{
  vec3 c = vec3(MCVC * vec4(vec3(center), 1.0f));
  float r = center.w * radiusScale;
  // Depth of the sphere's point nearest to the eye (the near plane if it reaches it).
  float zFront = c.z + center.w * depthRadiusScale;
  vec4 front = VCDC * vec4(0.0f, 0.0f, zFront, 1.0f);
  depthNDC = (!parallel && zFront >= 0.0f) ? -1.0f : clamp(front.z / front.w, -1.0f, 0.999999f);
  side = 0.0f;
  if (parallel)
  {
    vec4 a = VCDC * vec4(c.x - r, c.y - r, c.z, 1.0f);
    vec4 b = VCDC * vec4(c.x + r, c.y + r, c.z, 1.0f);
    lo = min(vec2(a.x, a.y), vec2(b.x, b.y));
    hi = max(vec2(a.x, a.y), vec2(b.x, b.y));
  }
  else
  {
    float D = -c.z;
    if (D <= -r)
    {
      lo = vec2(2.0f);
      hi = vec2(2.0f);
      return false; // entirely behind the eye
    }
    float den = D * D - r * r;
    if (slimSphereCoversView(D, r))
    {
      lo = vec2(-1.0f);
      hi = vec2(1.0f);
    }
    else
    {
      vec2 cxy = vec2(c.x, c.y);
      vec2 s = r * sqrt(max(cxy * cxy + vec2(den), vec2(0.0f)));
      vec2 u0 = (cxy * D - s) / den;
      vec2 u1 = (cxy * D + s) / den;
      vec2 P = vec2(VCDC[0][0], VCDC[1][1]);
      vec2 Q = vec2(VCDC[2][0], VCDC[2][1]);
      vec2 n0 = P * u0 - Q;
      vec2 n1 = P * u1 - Q;
      lo = min(n0, n1);
      hi = max(n0, n1);
    }
  }
  // View-frustum test of the bound; clamping keeps billboards of huge spheres small.
  if (lo.x > 1.0f || lo.y > 1.0f || hi.x < -1.0f || hi.y < -1.0f)
  {
    return false;
  }
  lo = max(lo, vec2(-1.0f));
  hi = min(hi, vec2(1.0f));
  // The square's side in pixels, with a margin for the rasterizer's rounding of point
  // sizes (vtkSLIMMapper: half GL_POINT_SIZE_GRANULARITY, at least 1/64 pixel).
  vec2 sides = 0.5f * (hi - lo) * viewportSize + pointSizeMargin;
  side = max(sides.x, sides.y);
  return true;
}
