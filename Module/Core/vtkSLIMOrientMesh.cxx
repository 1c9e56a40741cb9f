// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSLIMOrientMesh.h"

#include "vtkSLIMDisjointSets.h"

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
#include <tuple>
#include <vector>

vtkStandardNewMacro(vtkSLIMOrientMesh);

namespace
{
// The polygons as flat arrays, the points in double precision.
struct Mesh
{
  std::vector<double> Points; // xyz
  std::vector<vtkIdType> FaceOffsets{ 0 };
  std::vector<vtkIdType> FaceIds;

  vtkIdType NumberOfPoints() const { return static_cast<vtkIdType>(this->Points.size() / 3); }
  vtkIdType NumberOfFaces() const { return static_cast<vtkIdType>(this->FaceOffsets.size()) - 1; }
};

struct MeshReport
{
  vtkIdType BoundaryEdges = 0;
  vtkIdType NonManifoldEdges = 0;
  vtkIdType InconsistentEdges = 0;
  vtkIdType ReorientedFaces = 0;
  vtkIdType FlippedComponents = 0;
  vtkIdType Components = 0;
  vtkIdType ClosedComponents = 0;
  bool Orientable = true;
};

// Newell's area vector of a polygon (twice its area along its normal).
void AreaVector(const std::vector<double>& x, const vtkIdType* ids, vtkIdType n, double out[3])
{
  out[0] = out[1] = out[2] = 0.0;
  const double* o = &x[3 * ids[0]];
  for (vtkIdType i = 1; i + 1 < n; ++i)
  {
    double a[3], b[3], c[3];
    vtkMath::Subtract(&x[3 * ids[i]], o, a);
    vtkMath::Subtract(&x[3 * ids[i + 1]], o, b);
    vtkMath::Cross(a, b, c);
    vtkMath::Add(out, c, out);
  }
}

// Passes 1 to 4 in place on the faces; vertexNormals (unit or zero) and the vertices
// without a reliable normal come back (nothing when the faces are not orientable).
MeshReport Orient(Mesh& mesh,
  bool outward,
  double tolerance,
  std::vector<double>& vertexNormals,
  std::vector<char>& unreliable)
{
  MeshReport report;
  const vtkIdType nf = mesh.NumberOfFaces();
  const vtkIdType np = mesh.NumberOfPoints();
  struct EdgeUse
  {
    vtkIdType A, B; // A < B
    vtkIdType Face;
    bool Forward; // the face runs A -> B
    bool operator<(const EdgeUse& o) const
    {
      return std::tie(this->A, this->B, this->Face) < std::tie(o.A, o.B, o.Face);
    }
  };
  std::vector<EdgeUse> uses;
  uses.reserve(mesh.FaceIds.size());
  for (vtkIdType f = 0; f < nf; ++f)
  {
    const vtkIdType b = mesh.FaceOffsets[f], e = mesh.FaceOffsets[f + 1];
    for (vtkIdType k = b; k < e; ++k)
    {
      const vtkIdType u = mesh.FaceIds[k];
      const vtkIdType v = mesh.FaceIds[k + 1 < e ? k + 1 : b];
      uses.push_back(EdgeUse{ std::min(u, v), std::max(u, v), f, u < v });
    }
  }
  std::sort(uses.begin(), uses.end());

  // Classify; manifold edges give face adjacency with the "same direction" parity.
  struct Link
  {
    vtkIdType Other;
    bool Same; // both faces run the edge the same way (inconsistent)
  };
  std::vector<std::vector<Link>> links(nf);
  unreliable.assign(np, 0);
  vtkSLIMDisjointSets faceSets(nf);
  std::vector<char> boundaryFace(nf, 0);
  for (size_t i = 0; i < uses.size();)
  {
    size_t j = i;
    while (j < uses.size() && uses[j].A == uses[i].A && uses[j].B == uses[i].B)
    {
      ++j;
    }
    const size_t count = j - i;
    for (size_t m = i + 1; m < j; ++m)
    {
      faceSets.Union(uses[i].Face, uses[m].Face);
    }
    if (count == 1)
    {
      ++report.BoundaryEdges;
      boundaryFace[uses[i].Face] = 1;
    }
    else if (count == 2)
    {
      const bool same = uses[i].Forward == uses[i + 1].Forward;
      report.InconsistentEdges += same ? 1 : 0;
      if (uses[i].Face != uses[i + 1].Face)
      {
        links[uses[i].Face].push_back(Link{ uses[i + 1].Face, same });
        links[uses[i + 1].Face].push_back(Link{ uses[i].Face, same });
      }
    }
    else
    {
      ++report.NonManifoldEdges;
      unreliable[uses[i].A] = 1;
      unreliable[uses[i].B] = 1;
    }
    i = j;
  }

  // Consistent orientation: a traversal across manifold edges decides which faces to
  // reverse; a contradiction means the surface is not orientable (as a Moebius strip).
  if (report.InconsistentEdges > 0)
  {
    std::vector<signed char> flip(nf, -1);
    std::vector<vtkIdType> stack;
    for (vtkIdType s = 0; s < nf && report.Orientable; ++s)
    {
      if (flip[s] >= 0)
      {
        continue;
      }
      flip[s] = 0;
      stack.push_back(s);
      while (!stack.empty() && report.Orientable)
      {
        const vtkIdType f = stack.back();
        stack.pop_back();
        for (const Link& l : links[f])
        {
          const signed char want = static_cast<signed char>(flip[f] ^ (l.Same ? 1 : 0));
          if (flip[l.Other] < 0)
          {
            flip[l.Other] = want;
            stack.push_back(l.Other);
          }
          else if (flip[l.Other] != want)
          {
            report.Orientable = false;
          }
        }
      }
    }
    if (!report.Orientable)
    {
      return report;
    }
    for (vtkIdType f = 0; f < nf; ++f)
    {
      if (flip[f] == 1)
      {
        std::reverse(mesh.FaceIds.begin() + mesh.FaceOffsets[f],
          mesh.FaceIds.begin() + mesh.FaceOffsets[f + 1]);
        ++report.ReorientedFaces;
      }
    }
  }

  // Components (faces sharing an edge): closed ones with a negative volume are reversed.
  std::vector<vtkIdType> label(nf, -1), rootLabel(nf, -1);
  for (vtkIdType f = 0; f < nf; ++f)
  {
    const vtkIdType r = faceSets.Find(f);
    if (rootLabel[r] < 0)
    {
      rootLabel[r] = report.Components++;
    }
    label[f] = rootLabel[r];
  }
  const vtkIdType nc = report.Components;
  std::vector<double> centre(3 * nc, 0.0), areaSum(3 * nc, 0.0), area(nc, 0.0), volume(nc, 0.0);
  std::vector<vtkIdType> corners(nc, 0);
  std::vector<char> open(nc, 0);
  for (vtkIdType f = 0; f < nf; ++f)
  {
    const vtkIdType c = label[f];
    open[c] |= boundaryFace[f];
    for (vtkIdType k = mesh.FaceOffsets[f]; k < mesh.FaceOffsets[f + 1]; ++k)
    {
      for (int d = 0; d < 3; ++d)
      {
        centre[3 * c + d] += mesh.Points[3 * mesh.FaceIds[k] + d];
      }
      ++corners[c];
    }
  }
  for (vtkIdType c = 0; c < nc; ++c)
  {
    for (int d = 0; d < 3; ++d)
    {
      centre[3 * c + d] /= std::max<vtkIdType>(1, corners[c]);
    }
  }
  std::vector<double> faceArea(3 * nf); // kept for the vertex normals
  for (vtkIdType f = 0; f < nf; ++f)
  {
    const vtkIdType c = label[f];
    const vtkIdType* ids = mesh.FaceIds.data() + mesh.FaceOffsets[f];
    const vtkIdType n = mesh.FaceOffsets[f + 1] - mesh.FaceOffsets[f];
    double* a = &faceArea[3 * f];
    AreaVector(mesh.Points, ids, n, a);
    vtkMath::Add(&areaSum[3 * c], a, &areaSum[3 * c]);
    area[c] += vtkMath::Norm(a);
    double o[3];
    vtkMath::Subtract(&mesh.Points[3 * ids[0]], &centre[3 * c], o);
    volume[c] += vtkMath::Dot(o, a) / 6.0; // fan tetrahedra
  }
  std::vector<char> flipComponent(nc, 0);
  for (vtkIdType c = 0; c < nc; ++c)
  {
    const double closure = area[c] > 0.0 ? vtkMath::Norm(&areaSum[3 * c]) / area[c] : 1.0;
    const bool closed = !open[c] || closure < tolerance;
    report.ClosedComponents += closed ? 1 : 0;
    if (outward && closed && volume[c] < 0.0)
    {
      flipComponent[c] = 1;
      ++report.FlippedComponents;
    }
  }
  for (vtkIdType f = 0; f < nf && report.FlippedComponents > 0; ++f)
  {
    if (flipComponent[label[f]])
    {
      std::reverse(
        mesh.FaceIds.begin() + mesh.FaceOffsets[f], mesh.FaceIds.begin() + mesh.FaceOffsets[f + 1]);
      // Again, from the reversed corners (the same up to the sign and rounding).
      AreaVector(mesh.Points,
        mesh.FaceIds.data() + mesh.FaceOffsets[f],
        mesh.FaceOffsets[f + 1] - mesh.FaceOffsets[f],
        &faceArea[3 * f]);
    }
  }

  // Area-weighted vertex normals.
  vertexNormals.assign(3 * np, 0.0);
  for (vtkIdType f = 0; f < nf; ++f)
  {
    const vtkIdType* ids = mesh.FaceIds.data() + mesh.FaceOffsets[f];
    const vtkIdType n = mesh.FaceOffsets[f + 1] - mesh.FaceOffsets[f];
    for (vtkIdType k = 0; k < n; ++k)
    {
      vtkMath::Add(&vertexNormals[3 * ids[k]], &faceArea[3 * f], &vertexNormals[3 * ids[k]]);
    }
  }
  for (vtkIdType i = 0; i < np; ++i)
  {
    double* v = &vertexNormals[3 * i];
    const double len = vtkMath::Norm(v);
    if (len > 0.0 && std::isfinite(len) && !unreliable[i])
    {
      v[0] /= len;
      v[1] /= len;
      v[2] /= len;
    }
    else
    {
      v[0] = v[1] = v[2] = 0.0; // on a non-manifold edge, or no area
      unreliable[i] = 1;
    }
  }
  return report;
}
} // namespace

//------------------------------------------------------------------------------
int vtkSLIMOrientMesh::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->NumberOfBoundaryEdges = 0;
  this->NumberOfNonManifoldEdges = 0;
  this->NumberOfInconsistentEdges = 0;
  this->NumberOfReorientedFaces = 0;
  this->NumberOfComponents = 0;
  this->NumberOfClosedComponents = 0;
  this->NumberOfComponentsFlippedOutward = 0;
  this->NumberOfUnreliableVertices = 0;
  this->Orientable = true;
  if (!input || !input->GetPoints())
  {
    return 1;
  }

  Mesh mesh;
  const vtkIdType np = input->GetNumberOfPoints();
  mesh.Points.resize(3 * np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    input->GetPoint(i, &mesh.Points[3 * i]);
  }
  vtkCellArray* polys = input->GetPolys();
  mesh.FaceIds.reserve(polys->GetNumberOfConnectivityIds());
  mesh.FaceOffsets.reserve(polys->GetNumberOfCells() + 1);
  vtkIdType n;
  const vtkIdType* pts;
  for (polys->InitTraversal(); polys->GetNextCell(n, pts);)
  {
    mesh.FaceIds.insert(mesh.FaceIds.end(), pts, pts + n);
    mesh.FaceOffsets.push_back(static_cast<vtkIdType>(mesh.FaceIds.size()));
  }

  std::vector<double> normals;
  std::vector<char> unreliable;
  const MeshReport report =
    Orient(mesh, this->OutwardCheck, this->ClosureTolerance, normals, unreliable);
  this->NumberOfBoundaryEdges = report.BoundaryEdges;
  this->NumberOfNonManifoldEdges = report.NonManifoldEdges;
  this->NumberOfInconsistentEdges = report.InconsistentEdges;
  this->NumberOfReorientedFaces = report.ReorientedFaces;
  this->NumberOfComponents = report.Components;
  this->NumberOfClosedComponents = report.ClosedComponents;
  this->NumberOfComponentsFlippedOutward = report.FlippedComponents;
  this->Orientable = report.Orientable;

  output->SetPoints(input->GetPoints());
  output->GetPointData()->PassData(input->GetPointData());
  if (!report.Orientable)
  {
    vtkWarningMacro("The faces cannot be oriented consistently ("
      << report.InconsistentEdges << " inconsistent edges, a non-orientable surface).");
    output->SetPolys(polys);
    return 1;
  }
  vtkNew<vtkCellArray> oriented;
  oriented->AllocateExact(mesh.NumberOfFaces(), static_cast<vtkIdType>(mesh.FaceIds.size()));
  for (vtkIdType f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    oriented->InsertNextCell(
      mesh.FaceOffsets[f + 1] - mesh.FaceOffsets[f], mesh.FaceIds.data() + mesh.FaceOffsets[f]);
  }
  output->SetPolys(oriented);
  vtkNew<vtkDoubleArray> vertexNormals;
  vertexNormals->SetName("Normals");
  vertexNormals->SetNumberOfComponents(3);
  vertexNormals->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    vertexNormals->SetTypedTuple(i, &normals[3 * i]);
    this->NumberOfUnreliableVertices += unreliable[i] ? 1 : 0;
  }
  output->GetPointData()->SetNormals(vertexNormals);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSLIMOrientMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutwardCheck: " << (this->OutwardCheck ? "On" : "Off") << "\n";
  os << indent << "ClosureTolerance: " << this->ClosureTolerance << "\n";
  os << indent << "NumberOfBoundaryEdges: " << this->NumberOfBoundaryEdges << "\n";
  os << indent << "NumberOfNonManifoldEdges: " << this->NumberOfNonManifoldEdges << "\n";
  os << indent << "NumberOfInconsistentEdges: " << this->NumberOfInconsistentEdges << "\n";
  os << indent << "NumberOfReorientedFaces: " << this->NumberOfReorientedFaces << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "NumberOfClosedComponents: " << this->NumberOfClosedComponents << "\n";
  os << indent << "NumberOfComponentsFlippedOutward: " << this->NumberOfComponentsFlippedOutward
     << "\n";
  os << indent << "NumberOfUnreliableVertices: " << this->NumberOfUnreliableVertices << "\n";
  os << indent << "Orientable: " << (this->Orientable ? "On" : "Off") << "\n";
}
