// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMTorusSource.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <random>

vtkStandardNewMacro(vtkSLIMTorusSource);

//------------------------------------------------------------------------------
vtkSLIMTorusSource::vtkSLIMTorusSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
void vtkSLIMTorusSource::EvaluateSurface(double u,
  double v,
  double point[3],
  double normal[3]) const
{
  const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
  const double r0 = this->MinorRadius, b = this->BumpAmplitude, d = this->DetailAmplitude;
  const double r =
    r0 * (1.0 + b * std::sin(5 * u) * std::cos(3 * v) + d * std::sin(48 * u) * std::sin(20 * v));
  const double ru =
    r0 * (5 * b * std::cos(5 * u) * std::cos(3 * v) + 48 * d * std::cos(48 * u) * std::sin(20 * v));
  const double rv = r0 *
    (-3 * b * std::sin(5 * u) * std::sin(3 * v) + 20 * d * std::sin(48 * u) * std::cos(20 * v));
  const double rho = this->MajorRadius + r * cv;
  point[0] = rho * cu;
  point[1] = rho * su;
  point[2] = r * sv;
  // p = c(u) + r n0 with the orthonormal frame (t_u, t_v, n0): p_u x p_v is proportional
  // to n0 - (r_u / rho) t_u - (r_v / r) t_v.
  const double n0[3] = { cv * cu, cv * su, sv };
  const double tu[3] = { -su, cu, 0.0 };
  const double tv[3] = { -sv * cu, -sv * su, cv };
  for (int k = 0; k < 3; ++k)
  {
    normal[k] = n0[k] - (ru / rho) * tu[k] - (rv / r) * tv[k];
  }
  vtkMath::Normalize(normal);
}

//------------------------------------------------------------------------------
int vtkSLIMTorusSource::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!(this->MinorRadius < this->MajorRadius))
  {
    vtkErrorMacro("MinorRadius (" << this->MinorRadius << ") must be smaller than MajorRadius ("
                                  << this->MajorRadius << ")");
    return 0;
  }
  if (!(this->BumpAmplitude + this->DetailAmplitude < 1.0))
  {
    vtkErrorMacro("BumpAmplitude + DetailAmplitude must be below 1 (the tube radius would "
                  "reach 0)");
    return 0;
  }

  const double pi = vtkMath::Pi();
  const double R = this->MajorRadius, r0 = this->MinorRadius;
  vtkIdType nu = 0, nv = 0, count = this->NumberOfPoints;
  if (this->Sampling == SAMPLING_GRID)
  {
    nv = std::max<vtkIdType>(8, std::llround(std::sqrt(count * r0 / R)));
    nu = std::max<vtkIdType>(8, count / nv);
    count = nu * nv;
  }

  std::mt19937_64 rng(this->Seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(count);
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(count);
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(count, count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    double u, v;
    if (this->Sampling == SAMPLING_GRID)
    {
      const vtkIdType iu = i / nv, jv = i % nv;
      u = 2 * pi * (iu + 0.5 * (jv % 2)) / nu;
      v = 2 * pi * (jv + 0.5) / nv;
    }
    else
    {
      // The plain torus' area element is proportional to R + r0 cos v.
      do
      {
        u = 2 * pi * uniform(rng);
        v = 2 * pi * uniform(rng);
      } while (uniform(rng) * (R + r0) > R + r0 * std::cos(v));
    }
    double p[3], n[3];
    this->EvaluateSurface(u, v, p, n);
    const double offset = this->Noise * gauss(rng);
    for (int k = 0; k < 3; ++k)
    {
      p[k] += offset * n[k];
    }
    points->SetPoint(i, p);
    normals->SetTypedTuple(i, n);
    verts->InsertNextCell(1, &i);
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  output->GetPointData()->SetNormals(normals);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSLIMTorusSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MajorRadius: " << this->MajorRadius << "\n";
  os << indent << "MinorRadius: " << this->MinorRadius << "\n";
  os << indent << "NumberOfPoints: " << this->NumberOfPoints << "\n";
  os << indent << "Sampling: " << (this->Sampling == SAMPLING_GRID ? "Grid" : "Random") << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "BumpAmplitude: " << this->BumpAmplitude << "\n";
  os << indent << "DetailAmplitude: " << this->DetailAmplitude << "\n";
  os << indent << "Noise: " << this->Noise << "\n";
}
