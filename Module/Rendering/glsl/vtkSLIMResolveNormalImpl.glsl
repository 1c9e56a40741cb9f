  // vtkSLIMResolveNormalImpl (replaces the VTK Normal Impl tag): the blended gradient,
  // normalized and turned toward the viewer (two-sided, as the paper's normal).
  vec3 slimGradientMC = slimSums.xyz;
#if SLIM_BLEND_FUNCTIONS
  // The summed gradient moved from P to the blended point.
  slimGradientMC += 2.0 * slimShift * texelFetch(slimAccumCurvature, slimTexel, 0).xyz;
#endif
  vec3 normalVCVSOutput = normalize(slimGradientMatrix * slimGradientMC);
  vec3 slimViewDir = (cameraParallel != 0) ? vec3(0.0, 0.0, -1.0) : normalize(vertexVC.xyz);
  if (dot(normalVCVSOutput, slimViewDir) > 0.0)
  {
    normalVCVSOutput = -normalVCVSOutput;
  }
