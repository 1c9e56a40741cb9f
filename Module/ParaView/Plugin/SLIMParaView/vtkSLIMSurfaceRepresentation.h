// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMSurfaceRepresentation
 * @brief   ParaView's "SLIM Surface" representation: a SLIM tree ray cast by vtkSLIMMapper.
 *
 * A vtkGeometryRepresentationWithFaces (the class of ParaView's Surface representation, so that
 * colouring, lighting and the actor's properties work as usual) whose mapper is a
 * vtkSLIMCompositeMapper. The LOD path is suppressed: ParaView's decimated LOD geometry is not
 * a SLIM tree, and the SLIM cut is the level of detail (CutMode, CutThreshold). The SLIM
 * settings are forwarded to the mapper.
 *
 * @sa vtkSLIMCompositeMapper vtkSLIMDistributedReader
 */
#ifndef vtkSLIMSurfaceRepresentation_h
#define vtkSLIMSurfaceRepresentation_h

#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkSLIMParaViewModule.h" // For export macro

class vtkSLIMCompositeMapper;

class VTKSLIMPARAVIEW_EXPORT vtkSLIMSurfaceRepresentation
  : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkSLIMSurfaceRepresentation* New();
  vtkTypeMacro(vtkSLIMSurfaceRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Forwarded to vtkSLIMCompositeMapper. */
  void SetSLIMDisplayMode(int mode);
  void SetSLIMBlendMode(int mode);
  void SetSLIMBlendRadiusFactor(double factor);
  void SetSLIMHitsBlendGate(double gate);
  void SetSLIMCutMode(int mode);
  void SetSLIMCutThreshold(double threshold);
  void SetSLIMClipToRegion(bool clip);
  void SetSLIMMeasurePasses(bool measure);
  ///@}

  /** The mapper, for statistics (nodes drawn, pass times and fragments). */
  vtkSLIMCompositeMapper* GetSLIMMapper();

  /** LOD is always suppressed (see the class comment). */
  void SetSuppressLOD(bool) override { this->SuppressLOD = true; }

protected:
  vtkSLIMSurfaceRepresentation();
  ~vtkSLIMSurfaceRepresentation() override;

private:
  vtkSLIMSurfaceRepresentation(const vtkSLIMSurfaceRepresentation&) = delete;
  void operator=(const vtkSLIMSurfaceRepresentation&) = delete;

  void ForEachMapper(void (*apply)(vtkSLIMCompositeMapper*, double), double value);
};

#endif
