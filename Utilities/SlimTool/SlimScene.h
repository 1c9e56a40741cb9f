// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// What `slim render` and `slim bench` both do with a scene: the CPU reference ray caster
// set up for the renderer's view, and the RGB image of a window's last frame.
#ifndef SlimScene_h
#define SlimScene_h

#include "vtkSmartPointer.h" // for the returned objects

#include <vector>

class vtkActor;
class vtkImageData;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;
class vtkSLIMRayCaster;

namespace slim
{
/// A vtkSLIMRayCaster on `tree` at `size`, with `renderer`'s lights and active camera and
/// `actor`'s property (not yet updated).
vtkSmartPointer<vtkSLIMRayCaster> NewReferenceCaster(vtkPolyData* tree,
  vtkRenderer* renderer,
  vtkActor* actor,
  const int size[2]);

/// The RGB back buffer of `win`'s last frame (no new render).
vtkSmartPointer<vtkImageData> GrabFrame(vtkRenderWindow* win);

/// Distances of `points` (x, y, z triples) to the surface of `mesh` (closest point on its
/// cells, vtkStaticCellLocator, threaded), sorted.
std::vector<double> DistancesToMesh(vtkPolyData* mesh, const std::vector<float>& points);
}

#endif
