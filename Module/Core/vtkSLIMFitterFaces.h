// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkSLIMFitterFaces.h
 * @brief   vtkSLIMFitter's samples of a mesh's faces (private to SLIM::Core).
 *
 * A mesh's vertices alone leave its large faces unsampled: a CAD part of a few thousand
 * vertices (the shared block.off: 2,132) has flat faces spanning a tenth of its diagonal
 * between two vertices, and the fit bulges there. SampleFaces adds points inside the
 * triangles (the polygons and strips through vtkTriangleFilter) with VTK's
 * vtkPolyDataPointSampler in its random mode: about 2 area / spacing^2 points per
 * triangle whatever its shape (area-weighted; the regular mode's grid follows two edges
 * and gave skinny CAD triangles up to 12 times that), from the sampler's own seeded
 * sequence, so the same points at every run. The normals:
 * - on a *smooth* triangle (every corner normal within the crease angle, the fitter's
 *   SharpAngle, of the face normal), the corner normals interpolated (the curved surface the vertex
 * normals describe); smooth triangles smaller than spacing^2 / 2 (a dense scan's) get none: their
 * vertices sample them already;
 * - on a *crease* triangle (a corner normal farther: the vertex is on a crease and its
 *   normal the average of both sides'), the face normal, oriented like the corner
 *   normals, on every crease triangle however small (the random mode gives each at least
 *   one point): the averaged vertex normals tilt the gradient across the whole face.
 *   Measured (TestSLIMFitterFaceSamples and `slim fit`, 2026-12-17): leaving the small
 *   ones out took fandisk's q99 distance from 0.31% back to 0.55% of the diagonal, and
 *   leaving out those under spacing^2 / 16 made the dragon scan's largest error worse
 *   (2.4% against 1.1% with its vertices alone, 0.45% with all). The crease angle is
 *   SharpAngle rather than half of it (the averaged normal of a crease vertex lies half
 *   the dihedral angle off each face) because scans' noisy normals made 12.5 degrees
 *   too many crease triangles: 24,000 samples on the dragon, 2.5 times its fit time, 25
 *   degrees 14,700 and 2.0 times, the CAD parts' q99 changing by 10% at most.
 * Degenerate triangles (zero area) get no samples. Not installed, not wrapped.
 */
#ifndef vtkSLIMFitterFaces_h
#define vtkSLIMFitterFaces_h

#include "vtkType.h"

#include <vector>

class vtkPolyData;

namespace slimfit
{
/// What SampleFaces added.
struct FaceSamples
{
  vtkIdType Count = 0;       ///< points appended
  double Spacing = 0.0;      ///< the sampler's distance used (input units)
  vtkIdType CreaseFaces = 0; ///< faces sampled with their face normal
};

/**
 * Appends samples of `mesh`'s polygons and strips to `points` and `normals` (contiguous
 * x y z, the first mesh->GetNumberOfPoints() entries being the mesh's points and their
 * unit normals). `spacing` is the sampler's distance; when that would give more than
 * `maximumSamples` points, the spacing grows (by the square root of the excess, repeated
 * until it fits) so that the count is bounded. `creaseCosine` is the cosine of the angle
 * between a corner normal and the face normal beyond which the face is a crease face.
 */
FaceSamples SampleFaces(vtkPolyData* mesh,
  double spacing,
  double creaseCosine,
  vtkIdType maximumSamples,
  std::vector<double>& points,
  std::vector<double>& normals);
} // namespace slimfit

#endif
