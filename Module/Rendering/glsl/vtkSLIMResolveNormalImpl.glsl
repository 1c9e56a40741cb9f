  // vtkSLIMResolveNormalImpl (replaces the VTK Normal Impl tag): the blended gradient,
  // normalized and turned toward the viewer (two-sided, as the paper's normal).
  vec3 normalVCVSOutput = normalize(slimGradientMatrix * slimSums.xyz);
  vec3 slimViewDir = (cameraParallel != 0) ? vec3(0.0, 0.0, -1.0) : normalize(vertexVC.xyz);
  if (dot(normalVCVSOutput, slimViewDir) > 0.0)
  {
    normalVCVSOutput = -normalVCVSOutput;
  }
