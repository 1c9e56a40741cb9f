  // vtkSLIMResolvePositionImpl: the blended surface point (replaces the VTK PositionVC Impl tag).
  vec2 slimPx = gl_FragCoord.xy - vec2(slimViewportOrigin);
  ivec2 slimTexel = ivec2(slimPx);
  vec4 slimHit = texelFetch(slimNearestHit, slimTexel, 0);
  vec4 slimSums = texelFetch(slimAccumGradient, slimTexel, 0);
  vec4 slimOffsets = texelFetch(slimAccumOffset, slimTexel, 0);
  bool slimCovered = slimHit.y > 0.0 && slimSums.w > 0.0;
#if SLIM_BLEND_FUNCTIONS
  // The function blend: the root nearest P of the summed ray polynomial a s^2 + b s + c,
  // within reach of the nodes around P (vtkSLIMBlendMath).
  float slimShift;
  bool slimRoot = slimSummedRoot(slimOffsets.xyz, slimSums.w,
    texelFetch(slimAccumCurvature, slimTexel, 0).w, slimReachFactor,
    slimRayDirection * vec3(1.0, slimPx), slimShift);
  // Refined hits are roots of the previous blend already: without a root within reach
  // here, they stay (vtkSLIMRefineFS).
  slimShift = slimRoot ? slimShift : 0.0;
  slimCovered = slimCovered && (slimRoot || slimRefinedHits != 0);
#else
  // The blend of hits: sum w s / sum w; its gate (vtkSLIMMapper::HitsBlendGate): a hit whose
  // sum of weights stayed below it after the peels has no surface.
  float slimShift = slimOffsets.x / slimSums.w;
  slimCovered = slimCovered && slimSums.w >= slimHitsGate;
#endif
  float slimT = slimHit.x + (slimCovered ? slimShift : 0.0);
#if SLIM_SCALAR_COLORS
  // The blended colouring value through the lookup table (texel k holds the colour of
  // range[0] + k / 255 of the range).
  float slimValue = (SLIM_BLEND_FUNCTIONS != 0 ? slimOffsets.w : slimOffsets.y) / max(slimSums.w, 1e-30);
  float slimU = clamp((slimValue - slimScalarRange.x) / max(slimScalarRange.y - slimScalarRange.x, 1e-30), 0.0, 1.0);
  vec4 slimScalarColor = texture(slimColorTable, vec2((slimU * 255.0 + 0.5) / 256.0, 0.5));
#endif
  vec3 slimPointMC = slimRayOrigin * vec3(1.0, slimPx) + slimT * (slimRayDirection * vec3(1.0, slimPx));
  vec4 vertexVC = vec4((slimMCVCMatrix * vec4(slimPointMC, 1.0)).xyz, 1.0);
