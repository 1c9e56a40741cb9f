// vtkSLIMResolveDec: declarations of the resolve pass (replaces the VTK PositionVC Dec tag).
uniform sampler2D slimNearestHit;    // pass 1: (t, node id + 1) of the nearest hit O + t D
uniform sampler2D slimAccumGradient; // pass 2: (sum w grad f, sum w), model coordinates
uniform sampler2D slimAccumOffset;   // pass 2: sum w s, or sum w (a, b, c) (function blend)
uniform sampler2D slimAccumCurvature; // function blend: sum w M D
// SLIM_BLEND_FUNCTIONS (defined by the mapper): 1 for the function blend.
// SLIM_SCALAR_COLORS: 1 when the surface is coloured by the blended node values.
uniform float slimReachFactor;       // function blend: how far (x R) the blend may move P
uniform int slimRefinedHits;         // 1: the hits are refined (roots of a blend already)
uniform float slimHitsGate;          // blend of hits: no surface where sum w is below it (0: off)
//SLIM::BlendMath::Dec
#if SLIM_SCALAR_COLORS
uniform sampler2D slimColorTable;    // the lookup table, 256 samples over slimScalarRange
uniform vec2 slimScalarRange;
#endif
uniform mat3 slimRayOrigin;          // the pixel's eye ray, as in vtkSLIMRayQuadric
uniform mat3 slimRayDirection;
uniform mat4 slimMCVCMatrix;         // (shifted) model -> view coordinates
uniform mat3 slimGradientMatrix;     // model gradients -> view normals (inverse transpose)
uniform ivec2 slimViewportOrigin;    // texel = gl_FragCoord.xy - viewport origin
uniform mat4 VCDCMatrix;
uniform int slimDisplayMode;         // vtkSLIMMapper::DisplayModes
uniform vec2 slimDepthRange;         // VC distance range for the depth display mode
uniform float slimMaxLevel;          // for the level display mode
uniform samplerBuffer slimLevels;    // per-node level, indexed by node id
