// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMShaderSources.h"

#include "vtkShaderProgram.h"

#include "vtkSLIMBillboardBound.h"
#include "vtkSLIMBillboardGS.h"
#include "vtkSLIMBillboardMath.h"
#include "vtkSLIMBillboardVS.h"
#include "vtkSLIMBlendFS.h"
#include "vtkSLIMBlendMath.h"
#include "vtkSLIMMathMacros.h"
#include "vtkSLIMNearestHitFS.h"
#include "vtkSLIMPeelMaskFS.h"
#include "vtkSLIMRayQuadric.h"
#include "vtkSLIMRayQuadricMath.h"
#include "vtkSLIMRefineFS.h"
#include "vtkSLIMResolveDec.h"
#include "vtkSLIMResolveDepthImpl.h"
#include "vtkSLIMResolveModeImpl.h"
#include "vtkSLIMResolveNormalImpl.h"
#include "vtkSLIMResolvePositionImpl.h"
#include "vtkSLIMResolveVS.h"
#include "vtkSLIMSharp.h"
#include "vtkSLIMSharpMath.h"

#include <utility>

//------------------------------------------------------------------------------
std::string vtkSLIMShaderSources::Expand(std::string source)
{
  static const std::pair<const char*, const char*> files[] = {
    { "//SLIM::BillboardBound::Dec", vtkSLIMBillboardBound },
    { "//SLIM::BillboardMath::Dec", vtkSLIMBillboardMath },
    { "//SLIM::BlendMath::Dec", vtkSLIMBlendMath },
    { "//SLIM::MathMacros::Dec", vtkSLIMMathMacros },
    { "//SLIM::RayQuadric::Dec", vtkSLIMRayQuadric },
    { "//SLIM::RayQuadricMath::Dec", vtkSLIMRayQuadricMath },
    { "//SLIM::Sharp::Dec", vtkSLIMSharp },
    { "//SLIM::SharpMath::Dec", vtkSLIMSharpMath },
  };
  // Files include one another at most a few levels deep.
  for (int depth = 0, expanded = 1; expanded && depth < 8; ++depth)
  {
    expanded = 0;
    for (const auto& file : files)
    {
      expanded += vtkShaderProgram::Substitute(source, file.first, file.second) ? 1 : 0;
    }
  }
  return source;
}

//------------------------------------------------------------------------------
void vtkSLIMShaderSources::Billboard(bool blend,
  bool quads,
  int geometry,
  bool functionBlend,
  bool scalarColors,
  bool sharp,
  bool peel,
  bool cull,
  std::string& vertex,
  std::string& geometryShader,
  std::string& fragment)
{
  const std::string defines = "//VTK::System::Dec\n#define SLIM_GEOMETRY " +
    std::to_string(geometry) + "\n#define SLIM_BLEND_FUNCTIONS " + (functionBlend ? "1" : "0") +
    "\n#define SLIM_SCALAR_COLORS " + (scalarColors ? "1" : "0") + "\n#define SLIM_SHARP " +
    (sharp ? "1" : "0") + "\n#define SLIM_PEEL " + (peel ? "1" : "0");
  fragment = blend ? vtkSLIMBlendFS : vtkSLIMNearestHitFS;
  vtkShaderProgram::Substitute(fragment, "//VTK::System::Dec", defines);
  fragment = Expand(fragment);
  // Point sprites come from the vertex shader alone; large nodes from the quad geometry
  // shader. Both vertex shaders decide which nodes are point sprites.
  vertex = vtkSLIMBillboardVS;
  vtkShaderProgram::Substitute(vertex,
    "//VTK::System::Dec",
    std::string("//VTK::System::Dec\n#define SLIM_SHARP ") + (sharp ? "1" : "0") +
      "\n#define SLIM_PEEL_CULL " + (cull ? "1" : "0"));
  geometryShader.clear();
  if (quads)
  {
    vtkShaderProgram::Substitute(
      vertex, "//VTK::System::Dec", "//VTK::System::Dec\n#define SLIM_BILLBOARD_QUADS");
    geometryShader = Expand(vtkSLIMBillboardGS);
  }
  vertex = Expand(vertex);
}

//------------------------------------------------------------------------------
std::string vtkSLIMShaderSources::ResolveVertex()
{
  return vtkSLIMResolveVS;
}

//------------------------------------------------------------------------------
void vtkSLIMShaderSources::ResolveFragment(std::string& fs, bool functionBlend, bool scalarColors)
{
  // Scalar colouring: the surface colour from the lookup table at the blended value, after
  // VTK's own colour code (which sets the property's colours).
  if (scalarColors)
  {
    vtkShaderProgram::Substitute(fs,
      "//VTK::Color::Impl",
      "//VTK::Color::Impl\n"
      "  diffuseColor = diffuseIntensity * slimScalarColor.rgb;\n"
      "  ambientColor = ambientIntensity * slimScalarColor.rgb;\n");
  }
  vtkShaderProgram::Substitute(fs,
    "//VTK::PositionVC::Dec",
    std::string("#define SLIM_BLEND_FUNCTIONS ") + (functionBlend ? "1\n" : "0\n") +
      "#define SLIM_SCALAR_COLORS " + (scalarColors ? "1\n" : "0\n") + vtkSLIMResolveDec);
  vtkShaderProgram::Substitute(fs, "//VTK::PositionVC::Impl", vtkSLIMResolvePositionImpl);
  vtkShaderProgram::Substitute(fs, "//VTK::Depth::Impl", vtkSLIMResolveDepthImpl);
  vtkShaderProgram::Substitute(fs, "//VTK::Normal::Dec", "");
  vtkShaderProgram::Substitute(fs, "//VTK::Normal::Impl", vtkSLIMResolveNormalImpl);
  vtkShaderProgram::Substitute(
    fs, "//VTK::Light::Impl", std::string("//VTK::Light::Impl\n") + vtkSLIMResolveModeImpl);
  vtkShaderProgram::Substitute(fs, "//VTK::TCoord::Dec", "");
  vtkShaderProgram::Substitute(fs, "//VTK::TCoord::Impl", "");
  // The coincident-topology offset would overwrite gl_FragDepth.
  vtkShaderProgram::Substitute(fs, "//VTK::Coincident::Dec", "");
  vtkShaderProgram::Substitute(fs, "//VTK::Coincident::Impl", "");
  fs = Expand(fs);
}

//------------------------------------------------------------------------------
void vtkSLIMShaderSources::PickingIds(std::string& vs, std::string& fs, bool low)
{
  vtkShaderProgram::Substitute(vs, "//VTK::Picking::Dec", "");
  vtkShaderProgram::Substitute(vs, "//VTK::Picking::Impl", "");
  vtkShaderProgram::Substitute(fs, "//VTK::Picking::Dec", "");
  vtkShaderProgram::Substitute(fs,
    "//VTK::Picking::Impl",
    low ? "  int slimNode = int(slimHit.y - 1.0);\n"
          "  gl_FragData[0] = vec4(float(slimNode % 256) / 255.0, "
          "float((slimNode / 256) % 256) / 255.0, float((slimNode / 65536) % 256) / 255.0, 1.0);\n"
        : "  int slimNode = int(slimHit.y - 1.0);\n"
          "  gl_FragData[0] = vec4(float((slimNode >> 24) & 255) / 255.0, 0.0, 0.0, 1.0);\n");
}

//------------------------------------------------------------------------------
std::string vtkSLIMShaderSources::Refine()
{
  return Expand(vtkSLIMRefineFS);
}

//------------------------------------------------------------------------------
std::string vtkSLIMShaderSources::PeelMask()
{
  return vtkSLIMPeelMaskFS;
}
