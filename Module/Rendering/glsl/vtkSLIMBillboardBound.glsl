// vtkSLIMBillboardBound: the screen bound of a node's sphere and the back-facing test of
// vtkSLIMBillboardMath for the current view, shared by the point-sprite vertex shader and
// the quad geometry shader (inserted at their SLIM::BillboardBound::Dec tag).
//
// Uniforms: MCVCMatrix, VCDCMatrix, cameraParallel, slimRadiusScale (largest singular
// value of MCVC's 3x3 times the pass's support factor), slimDepthRadiusScale (the same
// for the depth bound), slimSupportFactor, slimOriented, slimGeometry, slimEyeMC,
// slimViewDirMC, slimViewportSize.

uniform mat4 MCVCMatrix;
uniform mat4 VCDCMatrix;
uniform int cameraParallel;
uniform float slimRadiusScale;
uniform float slimDepthRadiusScale;
uniform float slimSupportFactor;
uniform int slimOriented;
uniform int slimGeometry; // 0: quadrics; spheres and billboards are never culled here
uniform vec3 slimEyeMC;
uniform vec3 slimViewDirMC;
uniform vec2 slimViewportSize;
uniform float slimPointSizeMargin; // pixels: the rasterizer's snapping of point sizes

//SLIM::BillboardMath::Dec

// True when every hit of the node inside its sphere (slimSupportFactor R) must face away
// from the eye, so that the oriented passes would discard them all.
bool slimFacesAway(vec4 center, vec4 A, vec4 B, vec2 C)
{
  return slimOriented != 0 && slimGeometry == 0 &&
    slimFacesAway(
      center, A, B, C, slimSupportFactor, cameraParallel != 0, slimEyeMC, slimViewDirMC);
}

// The NDC rectangle [lo, hi] (clamped to the viewport) that holds the projection of the
// sphere (centre, slimRadiusScale R), its depth bound, and the side in pixels of the
// square that holds the rectangle. False when the sphere is outside the view.
bool slimBillboardBound(vec4 center, out vec2 lo, out vec2 hi, out float depthNDC, out float side)
{
  return slimBillboardBound(center, MCVCMatrix, VCDCMatrix, cameraParallel != 0, slimRadiusScale,
    slimDepthRadiusScale, slimViewportSize, slimPointSizeMargin, lo, hi, depthNDC, side);
}
