// vtkSLIMResolveDec: declarations of the resolve pass (replaces the VTK PositionVC Dec tag).
uniform sampler2D slimNearestHit;    // pass 1: hit in VC, w = node id + 1
uniform sampler2D slimAccumPosition; // pass 2: (sum w (p - P), sum w)
uniform sampler2D slimAccumGradient; // pass 2: (sum w grad f, sum w)
uniform ivec2 slimViewportOrigin;    // texel = gl_FragCoord.xy - viewport origin
uniform mat4 VCDCMatrix;
uniform int slimDisplayMode;         // vtkSLIMMapper::DisplayModes
uniform vec2 slimDepthRange;         // VC distance range for the depth display mode
uniform float slimMaxLevel;          // for the level display mode
uniform samplerBuffer slimLevels;    // per-node level, indexed by node id
