  // vtkSLIMResolvePositionImpl: the blended surface point (replaces the VTK PositionVC Impl tag).
  ivec2 slimTexel = ivec2(gl_FragCoord.xy) - slimViewportOrigin;
  vec4 slimHit = texelFetch(slimNearestHit, slimTexel, 0);
  vec4 slimPosition = texelFetch(slimAccumPosition, slimTexel, 0);
  vec4 slimGradient = texelFetch(slimAccumGradient, slimTexel, 0);
  bool slimCovered = slimHit.w > 0.0 && slimPosition.w > 0.0;
  vec4 vertexVC = vec4(slimHit.xyz + (slimCovered ? slimPosition.xyz / slimPosition.w : vec3(0.0)), 1.0);
