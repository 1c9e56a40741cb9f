  // vtkSLIMResolvePositionImpl: the blended surface point (replaces the VTK PositionVC Impl tag).
  vec2 slimPx = gl_FragCoord.xy - vec2(slimViewportOrigin);
  ivec2 slimTexel = ivec2(slimPx);
  vec4 slimHit = texelFetch(slimNearestHit, slimTexel, 0);
  vec4 slimSums = texelFetch(slimAccumGradient, slimTexel, 0);
  float slimOffset = texelFetch(slimAccumOffset, slimTexel, 0).x;
  bool slimCovered = slimHit.y > 0.0 && slimSums.w > 0.0;
  float slimT = slimHit.x + (slimCovered ? slimOffset / slimSums.w : 0.0);
  vec3 slimPointMC = slimRayOrigin * vec3(1.0, slimPx) + slimT * (slimRayDirection * vec3(1.0, slimPx));
  vec4 vertexVC = vec4((slimMCVCMatrix * vec4(slimPointMC, 1.0)).xyz, 1.0);
