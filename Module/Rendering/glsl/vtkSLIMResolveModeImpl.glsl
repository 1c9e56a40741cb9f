  // vtkSLIMResolveModeImpl (after the lighting): the inspection display modes.
  if (slimDisplayMode == 1) // normal
  {
    gl_FragData[0] = vec4(0.5 * normalVCVSOutput + 0.5, 1.0);
  }
  else if (slimDisplayMode == 2) // depth, white (near) to black (far) over slimDepthRange
  {
    float slimD = (length(vertexVC.xyz) - slimDepthRange.x) / max(slimDepthRange.y - slimDepthRange.x, 1e-30);
    gl_FragData[0] = vec4(vec3(1.0 - clamp(slimD, 0.0, 1.0)), 1.0);
  }
  else if (slimDisplayMode == 5) // level of the node hit first, blue (0) to red (max)
  {
    float slimL = texelFetch(slimLevels, int(slimHit.y - 1.0)).r / max(slimMaxLevel, 1.0);
    vec3 slimRamp = clamp(vec3(2.0 * slimL - 0.5, 1.0 - abs(2.0 * slimL - 1.0), 1.5 - 2.0 * slimL), 0.0, 1.0);
    gl_FragData[0] = vec4(slimRamp * (0.35 + 0.65 * abs(normalVCVSOutput.z)), 1.0);
  }
  else if (slimDisplayMode == 3 || slimDisplayMode == 7) // node id, hashed to a colour
  {
    uint slimId = uint(slimHit.y - 1.0);
    slimId = (slimId ^ 61u) ^ (slimId >> 16u);
    slimId *= 9u;
    slimId = slimId ^ (slimId >> 4u);
    slimId *= 0x27d4eb2du;
    slimId = slimId ^ (slimId >> 15u);
    gl_FragData[0] = vec4(vec3(float(slimId & 255u), float((slimId >> 8u) & 255u),
      float((slimId >> 16u) & 255u)) / 255.0, 1.0);
  }
  else if (slimDisplayMode == 4) // sum of weights S as S / (S + 1): 0.5 at S = 1, never white
  {
    gl_FragData[0] = vec4(vec3(max(slimSums.w, 0.0) / (max(slimSums.w, 0.0) + 1.0)), 1.0);
  }
