// vtkSLIMSharp: sharp nodes (docs/sharp-features.md) in the nearest-hit and blend fragment
// shaders (inserted by vtkSLIMRayQuadric): each node's quadric roots and ray polynomial go
// through the slimNode* functions below, which are today's smooth code unless SLIM_SHARP
// (defined by the mapper: 1 when the tree has sharp nodes). Then two buffer textures
// (vtkSLIMNodeBuffers) hold the extra data:
//   slimSharpIndex         one float per node: its row in slimSharpCoefficients, -1: smooth
//   slimSharpCoefficients  six RGBA texels per sharp node: f1's A, B, (C, kind, 0), then
//                          f2's A, B, (C, 0, 0) (vtkSLIMRayQuadricMath's layout)
// and a sharp node is the min/max of its quadric and those (vtkSLIMSharpMath). In the
// support-sphere display mode (SLIM_GEOMETRY 1) every node is its sphere.

#if SLIM_SHARP
uniform samplerBuffer slimSharpIndex;
uniform samplerBuffer slimSharpCoefficients;

//SLIM::SharpMath::Dec

// The kind of node `id` (0: smooth) and its functions f1, f2.
int slimSharpNode(float id, out vec4 A1, out vec4 B1, out vec2 C1, out vec4 A2, out vec4 B2,
  out vec2 C2)
{
  float row = texelFetch(slimSharpIndex, int(id)).x;
  int base = 6 * int(max(row, 0.0));
  A1 = texelFetch(slimSharpCoefficients, base);
  B1 = texelFetch(slimSharpCoefficients, base + 1);
  vec4 c1 = texelFetch(slimSharpCoefficients, base + 2);
  A2 = texelFetch(slimSharpCoefficients, base + 3);
  B2 = texelFetch(slimSharpCoefficients, base + 4);
  C2 = texelFetch(slimSharpCoefficients, base + 5).xy;
  C1 = c1.xy;
  return (row >= 0.0 && SLIM_GEOMETRY == 0) ? int(c1.z + 0.5) : 0;
}
#endif

// Pass 1 (vtkSLIMNearestHitFS): slimFirstHit of node `id`'s displayed quadric A, B, C, or
// of its combination when it is sharp.
bool slimNodeFirstHit(float id, vec3 o, vec3 d, float R, bool oriented, vec4 A, vec4 B, vec2 C,
  out float tHit)
{
#if SLIM_SHARP
  vec4 A1, B1, A2, B2;
  vec2 C1, C2;
  int kind = slimSharpNode(id, A1, B1, C1, A2, B2, C2);
  int chosen;
  return slimSharpFirstHit(o, d, R, oriented, kind, A, B, C, A1, B1, C1, A2, B2, C2, tHit, chosen);
#else
  return slimFirstHit(o, d, R, oriented, A, B, C, tHit);
#endif
}

// Pass 2, blend of hits (vtkSLIMBlendFS): slimRootNear of node `id`, or of its combination.
bool slimNodeRootNear(float id, vec3 P, vec3 d, float gate, bool oriented, vec4 A, vec4 B,
  vec2 C, out float sHit, out vec3 gradHit)
{
#if SLIM_SHARP
  vec4 A1, B1, A2, B2;
  vec2 C1, C2;
  int kind = slimSharpNode(id, A1, B1, C1, A2, B2, C2);
  return slimSharpRootNear(P, d, gate, oriented, kind, A, B, C, A1, B1, C1, A2, B2, C2, sHit,
    gradHit);
#else
  return slimRootNear(P, d, gate, oriented, A, B, C, sHit, gradHit);
#endif
}

// Pass 2, function blend (vtkSLIMBlendFS): node `id`'s function near P is the quadric chosen
// at P (its value and gradient there): A, B, C become that quadric's (unchanged when smooth).
void slimNodeActiveQuadric(float id, vec3 P, inout vec4 A, inout vec4 B, inout vec2 C)
{
#if SLIM_SHARP
  vec4 A1, B1, A2, B2;
  vec2 C1, C2;
  int kind = slimSharpNode(id, A1, B1, C1, A2, B2, C2);
  slimSharpActiveQuadric(kind, P, A1, B1, C1, A2, B2, C2, A, B, C);
#endif
}
