  // vtkSLIMResolvePositionImpl: the blended surface point (replaces the VTK PositionVC Impl tag).
  vec2 slimPx = gl_FragCoord.xy - vec2(slimViewportOrigin);
  ivec2 slimTexel = ivec2(slimPx);
  vec4 slimHit = texelFetch(slimNearestHit, slimTexel, 0);
  vec4 slimSums = texelFetch(slimAccumGradient, slimTexel, 0);
  vec4 slimOffsets = texelFetch(slimAccumOffset, slimTexel, 0);
  bool slimCovered = slimHit.y > 0.0 && slimSums.w > 0.0;
#if SLIM_BLEND_FUNCTIONS
  // The function blend: the root nearest P of the summed ray polynomial a s^2 + b s + c
  // (its linear step where it has no real root, but then the ray passes the blended
  // surface by near P: not covered).
  float slimDisc = slimOffsets.y * slimOffsets.y - 4.0 * slimOffsets.x * slimOffsets.z;
  float slimQ = -0.5 * (slimOffsets.y + (slimOffsets.y >= 0.0 ? 1.0 : -1.0) * sqrt(max(slimDisc, 0.0)));
  float slimShift = slimDisc < 0.0 ? (slimOffsets.y != 0.0 ? -slimOffsets.z / slimOffsets.y : 0.0)
                                   : (slimQ != 0.0 ? slimOffsets.z / slimQ : 0.0);
  // A root farther from P than the blend radius of the nodes around P is not theirs.
  float slimReach = slimReachFactor * texelFetch(slimAccumCurvature, slimTexel, 0).w / max(slimSums.w, 1e-30);
  float slimAlong = abs(slimShift) * length(slimRayDirection * vec3(1.0, slimPx));
  slimCovered = slimCovered && slimDisc >= 0.0 && slimAlong <= slimReach;
#else
  // The blend of hits: sum w s / sum w.
  float slimShift = slimOffsets.x / slimSums.w;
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
