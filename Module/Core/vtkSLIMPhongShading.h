// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMPhongShading
 * @brief   VTK 9.1's OpenGL Phong (non-PBR) lighting on the CPU, for vtkSLIMRayCaster.
 *
 * Private to SLIM::Core (not installed, not wrapped). Configure() gathers the lights the
 * way vtkOpenGLRenderer::UpdateLights does (switched-on lights and their complexity
 * 0 to 3; a headlight when there are none and the renderer creates lights automatically;
 * a white headlight of intensity 1 without a renderer; complexity 0 when the property's
 * Lighting is off), places them in view coordinates as vtkRenderer makes headlights and
 * camera lights follow the camera, and takes the material terms of the property. Shade()
 * is vtkOpenGLPolyDataMapper::ReplaceShaderLight's fragment code for one view-coordinate
 * normal and position. TestSLIMRayCasterVTKShading.py checks it against VTK's OpenGL.
 *
 * @sa vtkSLIMRayCaster
 */
#ifndef vtkSLIMPhongShading_h
#define vtkSLIMPhongShading_h

#include "vtkSLIMCoreModule.h" // for VTKSLIMCORE_NO_EXPORT

#include <vector> // for std::vector

class vtkCamera;
class vtkMatrix4x4;
class vtkProperty;
class vtkRenderer;

class VTKSLIMCORE_NO_EXPORT vtkSLIMPhongShading
{
public:
  /**
   * Lights and material for `renderer` (may be null), `prop` and `camera`;
   * normalMatrix is the inverse transpose of modelView's 3x3 (vtkOpenGLCamera).
   */
  void Configure(vtkRenderer* renderer,
    vtkProperty* prop,
    vtkCamera* camera,
    const double normalMatrix[3][3],
    vtkMatrix4x4* modelView);

  /// The light complexity of the fragment shader (0 to 3), once configured.
  int GetLightComplexity() const { return this->Complexity; }

  /// Colour (not clamped) for the unit view-coordinate normal n at view position p.
  void Shade(const double n[3], const double p[3], double rgb[3]) const;

private:
  /// One light in view coordinates, as vtkOpenGLRenderer::UpdateLightingUniforms sets it.
  struct LightVC
  {
    double Color[3];     ///< diffuse colour * intensity
    double Direction[3]; ///< normalized, from the light toward its focal point
    double Position[3];
    double Attenuation[3];
    double ConeAngle;
    double Exponent;
    bool Positional;
  };

  /// Material terms of the fragment shader (ambientColor, diffuseColor, ...).
  struct Material
  {
    double Ambient[3];
    double Diffuse[3];
    double Specular[3];
    double Power;
  };

  int Complexity = 0;
  std::vector<LightVC> Lights;
  Material Mat = {};
};

#endif
