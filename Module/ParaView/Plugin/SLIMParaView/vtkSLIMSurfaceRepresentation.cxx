// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMSurfaceRepresentation.h"

#include "vtkObjectFactory.h"
#include "vtkSLIMCompositeMapper.h"

vtkStandardNewMacro(vtkSLIMSurfaceRepresentation);

//------------------------------------------------------------------------------
vtkSLIMSurfaceRepresentation::vtkSLIMSurfaceRepresentation()
{
  // Replace the superclass's mappers, then let it wire its pipeline to ours.
  this->Mapper->Delete();
  this->LODMapper->Delete();
  this->Mapper = vtkSLIMCompositeMapper::New();
  this->LODMapper = vtkSLIMCompositeMapper::New();
  this->SuppressLOD = true;
  this->SetupDefaults();
}

//------------------------------------------------------------------------------
vtkSLIMSurfaceRepresentation::~vtkSLIMSurfaceRepresentation() = default;

//------------------------------------------------------------------------------
vtkSLIMCompositeMapper* vtkSLIMSurfaceRepresentation::GetSLIMMapper()
{
  return vtkSLIMCompositeMapper::SafeDownCast(this->Mapper);
}

//------------------------------------------------------------------------------
void vtkSLIMSurfaceRepresentation::ForEachMapper(void (*apply)(vtkSLIMCompositeMapper*, double),
  double value)
{
  for (vtkMapper* m : { this->Mapper, this->LODMapper })
  {
    if (auto* slim = vtkSLIMCompositeMapper::SafeDownCast(m))
    {
      apply(slim, value);
    }
  }
  this->Modified();
}

void vtkSLIMSurfaceRepresentation::SetSLIMDisplayMode(int mode)
{
  this->ForEachMapper(
    [](vtkSLIMCompositeMapper* m, double v) { m->SetDisplayMode(static_cast<int>(v)); }, mode);
}

void vtkSLIMSurfaceRepresentation::SetSLIMBlendMode(int mode)
{
  this->ForEachMapper(
    [](vtkSLIMCompositeMapper* m, double v) { m->SetBlendMode(static_cast<int>(v)); }, mode);
}

void vtkSLIMSurfaceRepresentation::SetSLIMBlendRadiusFactor(double factor)
{
  this->ForEachMapper(
    [](vtkSLIMCompositeMapper* m, double v) { m->SetBlendRadiusFactor(v); }, factor);
}

void vtkSLIMSurfaceRepresentation::SetSLIMHitsBlendGate(double gate)
{
  this->ForEachMapper([](vtkSLIMCompositeMapper* m, double v) { m->SetHitsBlendGate(v); }, gate);
}

void vtkSLIMSurfaceRepresentation::SetSLIMCutMode(int mode)
{
  this->ForEachMapper(
    [](vtkSLIMCompositeMapper* m, double v) { m->SetCutMode(static_cast<int>(v)); }, mode);
}

void vtkSLIMSurfaceRepresentation::SetSLIMCutThreshold(double threshold)
{
  this->ForEachMapper(
    [](vtkSLIMCompositeMapper* m, double v) { m->SetCutThreshold(v); }, threshold);
}

void vtkSLIMSurfaceRepresentation::SetSLIMClipToRegion(bool clip)
{
  this->ForEachMapper(
    [](vtkSLIMCompositeMapper* m, double v) { m->SetClipToRegion(v != 0.0); }, clip);
}

void vtkSLIMSurfaceRepresentation::SetSLIMMeasurePasses(bool measure)
{
  this->ForEachMapper(
    [](vtkSLIMCompositeMapper* m, double v) { m->SetMeasurePasses(v != 0.0); }, measure);
}

//------------------------------------------------------------------------------
void vtkSLIMSurfaceRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
