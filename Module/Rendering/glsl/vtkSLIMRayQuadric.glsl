// vtkSLIMRayQuadric: shared by the nearest-hit and blend fragment shaders (inserted at
// their SLIM::RayQuadric::Dec tag): the pixel's eye ray, the displayed quadric, and the
// ray-quadric roots of vtkSLIMRayQuadricMath (the same code the CPU tests run), and sharp
// nodes through vtkSLIMSharp (slimNode*: today's code for trees without sharp nodes).
//
// The eye ray of a pixel is O + t D in the tree's (shifted) model coordinates; O and D
// are affine in the pixel position for perspective and parallel cameras, so the mapper
// uploads them as 3x3 maps of (1, x, y) (slimRayOrigin, slimRayDirection) and every
// pass, the resolve included, gets the same ray from gl_FragCoord. The parameter t of
// the nearest hit is what pass 1 stores.
//
// These shaders are written for SIMD rasterizers too (Mesa's llvmpipe runs both sides of
// every branch and all code after a discard): the common path has no loops and no
// discards, and branches only select values. Uniform: slimOriented (1: only hits where
// the ray enters the surface, dot(D, grad f) <= 0), passed to slimFirstHit and
// slimRootNear.

uniform mat3 slimRayOrigin;
uniform mat3 slimRayDirection;
uniform int slimOriented;

//SLIM::RayQuadricMath::Dec
//SLIM::Sharp::Dec

// The quadric a fragment shader intersects: the node's own (coefficients A, B, C) or, in
// the support-sphere display mode (SLIM_GEOMETRY 1), the sphere just inside its support R,
// so that the sphere's roots count as inside the support.
void slimDisplayedQuadric(float R, vec4 a, vec4 b, vec2 c, out vec4 A, out vec4 B, out vec2 C)
{
#if SLIM_GEOMETRY == 1
  A = vec4(1.0, 1.0, 1.0, 0.0);
  B = vec4(0.0);
  C = vec2(0.0, -0.998 * R * R);
#else
  A = a;
  B = b;
  C = c;
#endif
}

vec3 slimRayOriginAt(vec2 px)
{
  return slimRayOrigin * vec3(1.0, px);
}

vec3 slimRayDirectionAt(vec2 px)
{
  return slimRayDirection * vec3(1.0, px);
}
