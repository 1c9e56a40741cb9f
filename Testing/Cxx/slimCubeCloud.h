// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Test input with sharp features: oriented points on the faces of the cube [-0.5, 0.5]^3,
// n x n per face at cell centres (no point on an edge), normals the faces' outward ones.
#ifndef slimCubeCloud_h
#define slimCubeCloud_h

#include "vtkDoubleArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

namespace slimtest
{
inline vtkSmartPointer<vtkPolyData> CubeCloud(int n)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto normals = vtkSmartPointer<vtkDoubleArray>::New();
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      for (int a = 0; a < n; ++a)
      {
        for (int b = 0; b < n; ++b)
        {
          double p[3], nrm[3] = { 0.0, 0.0, 0.0 };
          p[axis] = side ? 0.5 : -0.5;
          p[(axis + 1) % 3] = (a + 0.5) / n - 0.5;
          p[(axis + 2) % 3] = (b + 0.5) / n - 0.5;
          nrm[axis] = side ? 1.0 : -1.0;
          points->InsertNextPoint(p);
          normals->InsertNextTuple(nrm);
        }
      }
    }
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->GetPointData()->SetNormals(normals);
  return cloud;
}
} // namespace slimtest

#endif
