  // vtkSLIMResolveDepthImpl (replaces the VTK Depth Impl tag): pixels without a surface keep
  // what was there; the others get the depth of the blended point.
  if (!slimCovered)
  {
    discard;
  }
  vec4 slimClip = VCDCMatrix * vertexVC;
  gl_FragDepth = clamp(0.5 * slimClip.z / slimClip.w + 0.5, 0.0, 1.0);
