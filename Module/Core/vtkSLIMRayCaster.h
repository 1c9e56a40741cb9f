// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMRayCaster
 * @brief   CPU reference ray caster of a SLIM surface: one ray per pixel, first zero
 *          crossing of the blended implicit function, VTK's Phong shading.
 *
 * Input port 0 is a SLIM tree (vtkPolyData, vtkSLIMTree schema); the output is a
 * vtkImageData of ImageSize[0] x ImageSize[1] x 1 pixels with point arrays
 *
 * | array      | type             | meaning                                                |
 * |------------|------------------|--------------------------------------------------------|
 * | `Depth`    | float            | distance along the ray (see below); NaN where no hit   |
 * | `Position` | float, 3         | hit point, world coordinates (NaN where no hit)        |
 * | `Normal`   | float, 3         | normalized sum w grad f / sum w, world (0 where no hit)|
 * | `Mask`     | unsigned char    | 1 where a ray hit the surface                          |
 * | `Colors`   | unsigned char, 3 | shaded colour, Background where no hit (active scalars)|
 *
 * Depth is measured from the eye (perspective) or from the near-plane point (parallel);
 * Normal is the blended gradient.
 *
 * Pixel (i, j) (row 0 at the bottom, as vtkWindowToImageFilter) shoots the ray through
 * its centre exactly as OpenGL rasterizes: NDC ((i + 0.5) / w * 2 - 1, (j + 0.5) / h * 2 - 1)
 * unprojected at NDC z = -1 and +1 with the inverse of
 * `camera->GetCompositeProjectionTransformMatrix(w / h, -1, 1)`, so perspective and
 * parallel cameras work alike and the ray runs from the near to the far clipping plane.
 *
 * Along each ray the supports of the selected nodes (found with the bounding-volume
 * hierarchy of the implicit function's vtkSLIMSupportIndex) give the intervals where F is
 * defined; in each, F is sampled with a step of StepFactor times the local support radius
 * R (steps where the node polynomials prove one sign are skipped), and the first sign
 * change is refined to RelativeTolerance times the diagonal of the support bounds. When
 * the tree is oriented (SLIMOriented), only crossings from outside (F > 0) to inside
 * count; otherwise any. Where the weight sum is 0 nothing is hit.
 *
 * Shading replicates vtkOpenGLPolyDataMapper's Phong (non-PBR) fragment code of VTK 9.1
 * (ReplaceShaderLight) in view coordinates, for light complexity 0 (Lighting off or no
 * light: ambient + diffuse colour), 1 (one headlight: df = max(0, n_z), sf = df^power),
 * 2 (directional lights: df = max(0, n.(-l)), sf = sign(df) max(0, reflect(l, n).v)^power)
 * and 3 (positional lights, with attenuation and spot cones), with light colour =
 * diffuse colour * intensity, ambient/diffuse/specular colours times their coefficients,
 * and the clamped sum rounded to 8 bits as the framebuffer does. The normal is flipped
 * toward the eye (two-sided lighting). Lights come from the Renderer when one is set
 * (switched-on lights; a headlight when there are none and the renderer creates lights
 * automatically), else a white headlight of intensity 1; the geometry of headlights and
 * camera lights follows the camera as vtkRenderer makes it.
 *
 * The camera is Camera, else the Renderer's active camera, else one that frames the
 * support bounds from +z with a 30 degree view angle (as vtkRenderer::ResetCamera).
 *
 * Node selection is that of the internal vtkSLIMImplicitFunction, set through the
 * forwarding methods below or by SetImplicitFunction().
 *
 * @warning Rows are cast in parallel with vtkSMPTools; each pixel depends only on its
 * own ray, so the image is the same for any number of threads.
 *
 * @warning A missing or invalid input, or a camera with a degenerate projection, is
 * reported with vtkErrorMacro; the output is then the image with no hit.
 *
 * @sa vtkSLIMImplicitFunction vtkSLIMTree
 */
#ifndef vtkSLIMRayCaster_h
#define vtkSLIMRayCaster_h

#include "vtkImageAlgorithm.h"
#include "vtkSLIMCoreModule.h" // For export macro

class vtkCamera;
class vtkIdList;
class vtkProperty;
class vtkRenderer;
class vtkSLIMImplicitFunction;

class VTKSLIMCORE_EXPORT vtkSLIMRayCaster : public vtkImageAlgorithm
{
public:
  static vtkSLIMRayCaster* New();
  vtkTypeMacro(vtkSLIMRayCaster, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The camera; see the class description for the fallbacks. */
  virtual void SetCamera(vtkCamera*);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /** Image size in pixels (width, height), at least 1 x 1. Default 300 x 300. */
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /** Optional renderer to take lights, background and (without Camera) the camera from. */
  virtual void SetRenderer(vtkRenderer*);
  vtkGetObjectMacro(Renderer, vtkRenderer);
  ///@}

  ///@{
  /** Surface property (colours and coefficients); a default vtkProperty if none is set. */
  virtual void SetProperty(vtkProperty*);
  vtkProperty* GetProperty();
  ///@}

  ///@{
  /** Background colour where no ray hits (unless a Renderer is set). Default black. */
  vtkSetVector3Macro(Background, double);
  vtkGetVector3Macro(Background, double);
  ///@}

  ///@{
  /** The implicit function (owns the node selection). Never null. */
  virtual void SetImplicitFunction(vtkSLIMImplicitFunction*);
  vtkGetObjectMacro(ImplicitFunction, vtkSLIMImplicitFunction);
  ///@}

  ///@{
  /** Forwarded to the implicit function. */
  void SetNodeSelection(int mode);
  int GetNodeSelection();
  void SetNodeSelectionToLeaves() { this->SetNodeSelection(0); }
  void SetNodeSelectionToLevel() { this->SetNodeSelection(1); }
  void SetNodeSelectionToErrorThreshold() { this->SetNodeSelection(2); }
  void SetNodeSelectionToNodeIds() { this->SetNodeSelection(3); }
  void SetLevel(int level);
  int GetLevel();
  void SetErrorThreshold(double threshold);
  double GetErrorThreshold();
  void SetNodeIds(vtkIdList* ids);
  void SetBlendRadiusFactor(double factor);
  double GetBlendRadiusFactor();
  ///@}

  ///@{
  /** March step as a fraction of the local support radius R. Default 1/8. */
  vtkSetClampMacro(StepFactor, double, 1e-3, 1.0);
  vtkGetMacro(StepFactor, double);
  ///@}

  ///@{
  /** Root refinement tolerance, relative to the support bounds' diagonal. Default 1e-7. */
  vtkSetClampMacro(RelativeTolerance, double, 1e-14, 1e-2);
  vtkGetMacro(RelativeTolerance, double);
  ///@}

  ///@{
  /** Figures of the last execution: wall time (s), pixels hit, evaluations of F. */
  vtkGetMacro(LastRenderTime, double);
  vtkGetMacro(LastNumberOfHits, vtkIdType);
  vtkGetMacro(LastNumberOfEvaluations, vtkIdType);
  vtkGetMacro(LastLightComplexity, int);
  ///@}

  /** Includes the camera, property, renderer (and its lights) and implicit function. */
  vtkMTimeType GetMTime() override;

protected:
  vtkSLIMRayCaster();
  ~vtkSLIMRayCaster() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkCamera* Camera = nullptr;
  int ImageSize[2] = { 300, 300 };
  vtkRenderer* Renderer = nullptr;
  vtkProperty* Property = nullptr;
  double Background[3] = { 0.0, 0.0, 0.0 };
  vtkSLIMImplicitFunction* ImplicitFunction = nullptr;
  double StepFactor = 0.125;
  double RelativeTolerance = 1e-7;
  double LastRenderTime = 0.0;
  vtkIdType LastNumberOfHits = 0;
  vtkIdType LastNumberOfEvaluations = 0;
  int LastLightComplexity = 0;

private:
  vtkSLIMRayCaster(const vtkSLIMRayCaster&) = delete;
  void operator=(const vtkSLIMRayCaster&) = delete;
};

#endif
