//VTK::System::Dec
// vtkSLIMPeelMaskFS: one level of vtkSLIMPeelMask's max pyramid, drawn by a quad over that
// level (GL_R8).
// slimLevel 0: the texel's Tile x Tile pixels of the peel's starts (slimStarts,
// REFINED_HIT: second channel > 0 on a pixel to peel; pixels beyond the starts' size, the
// padding up to a power of two, count as not peeled): 1 if any is to peel, else 0.
// slimLevel > 0: the maximum of the 2 x 2 texels below it (slimBelow, the level below,
// which the mapper makes the texture's base and maximum level while this one is written;
// a level of size 1 in one direction reads its one texel there twice).
// slimEverywhere 1: every texel 1 (the peel culls nothing: vtkSLIMMapper::PeelCulling off).
uniform int slimLevel;
uniform int slimEverywhere;
uniform int slimTile;
uniform sampler2D slimStarts;
uniform sampler2D slimBelow;
in vec2 texCoord; // vtkOpenGLQuadHelper's (unused: the texel is gl_FragCoord's)
//VTK::Output::Dec
void main()
{
  ivec2 texel = ivec2(gl_FragCoord.xy);
  float any = float(slimEverywhere);
  if (slimLevel == 0)
  {
    ivec2 size = textureSize(slimStarts, 0);
    for (int j = 0; j < slimTile; ++j)
    {
      for (int i = 0; i < slimTile; ++i)
      {
        ivec2 p = texel * slimTile + ivec2(i, j);
        bool inside = p.x < size.x && p.y < size.y;
        float start = texelFetch(slimStarts, min(p, size - 1), 0).y;
        any = max(any, inside && start > 0.0 ? 1.0 : 0.0);
      }
    }
  }
  else
  {
    ivec2 last = textureSize(slimBelow, 0) - 1;
    ivec2 p = 2 * texel;
    any = max(max(texelFetch(slimBelow, min(p, last), 0).r,
                texelFetch(slimBelow, min(p + ivec2(1, 0), last), 0).r),
      max(texelFetch(slimBelow, min(p + ivec2(0, 1), last), 0).r,
        texelFetch(slimBelow, min(p + ivec2(1, 1), last), 0).r));
  }
  // (texCoord is never below 0: a use of it that the compiler cannot drop.)
  gl_FragData[0] = vec4(texCoord.x < 0.0 ? 1.0 : any, 0.0, 0.0, 1.0);
}
