// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to SLIM::Core (not installed, not wrapped): the estimation passes 2 to 7 of
// vtkSLIMNormalEstimation (see its class description) on plain arrays, so that the
// normal policy can run them on the points it holds (the reference orientation of given
// normals, the repair of mesh vertices without a reliable normal).
#ifndef vtkSLIMNormalEstimationPasses_h
#define vtkSLIMNormalEstimationPasses_h

#include "vtkType.h" // for vtkIdType

#include <vector> // for std::vector

class vtkObject;

namespace vtkSLIMNormalEstimationPasses
{
/** The filter's settings the passes use. */
struct Options
{
  int NumberOfNeighbors = 16;
  bool ConsistentOrientation = true;
  bool OutwardCheck = true;
  bool MirroredDot = true;
  double ClosureTolerance = 0.25;
  vtkObject* Owner = nullptr; // for debug output
};

/** Normals (zero where Keep is 0) and the figures of one run. */
struct Result
{
  std::vector<double> Normals;
  std::vector<char> Keep;
  vtkIdType FlippedNormals = 0;
  vtkIdType Components = 0;
  vtkIdType ClosedComponents = 0;
  vtkIdType ComponentsFlippedOutward = 0;
};

/**
 * Passes 2 to 7 on finite points x (xyz, at least 3 points: fewer give all Keep 0).
 * givenUnit / givenValid: unit given normals and whether each is usable, or null.
 */
Result Estimate(const std::vector<double>& x,
  const std::vector<double>* givenUnit,
  const std::vector<char>* givenValid,
  const Options& options);

double Dot(const double* a, const double* b);

/** Unit copy of v into out; false (out untouched) for a zero or non-finite vector. */
bool Normalized(const double v[3], double out[3]);
} // namespace vtkSLIMNormalEstimationPasses

#endif
// VTK-HeaderTest-Exclude: vtkSLIMNormalEstimationPasses.h
