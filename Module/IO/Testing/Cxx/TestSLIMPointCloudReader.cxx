// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMPointCloudReader on files this test writes: every format and variant (PLY ascii /
// binary LE / BE / tristrips, OFF, OBJ, STL binary / ascii, XYZ, NPTS), every normals
// source, inward and inconsistent meshes, unoriented and inward file normals, degenerate
// points. The surface is a torus, whose true normals are known.
#include "slimPointCloudTestHelpers.h"

#include "vtkTestUtilities.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>

namespace
{
using slimpc::Expect;
using slimpc::Read;
constexpr double Pi = 3.14159265358979323846;

// A torus (R = 1, r = 0.4) as a periodic grid: vertex (i, j) at angles u = 2 pi i / NU,
// v = 2 pi j / NV; quads (i, j) (i+1, j) (i+1, j+1) (i, j+1) run counterclockwise seen
// from outside.
constexpr int NU = 48;
constexpr int NV = 24;
int Vertex(int i, int j)
{
  return ((i + NU) % NU) * NV + (j + NV) % NV;
}
std::array<double, 3> TorusPoint(int v)
{
  const double u = 2.0 * Pi * (v / NV) / NU, w = 2.0 * Pi * (v % NV) / NV;
  return { (1.0 + 0.4 * std::cos(w)) * std::cos(u),
    (1.0 + 0.4 * std::cos(w)) * std::sin(u),
    0.4 * std::sin(w) };
}
std::array<double, 3> TorusNormal(int v)
{
  const double u = 2.0 * Pi * (v / NV) / NU, w = 2.0 * Pi * (v % NV) / NV;
  return { std::cos(u) * std::cos(w), std::sin(u) * std::cos(w), std::sin(w) };
}
std::vector<std::array<int, 3>> TorusTriangles(bool inward)
{
  std::vector<std::array<int, 3>> t;
  for (int i = 0; i < NU; ++i)
  {
    for (int j = 0; j < NV; ++j)
    {
      const int a = Vertex(i, j), b = Vertex(i + 1, j), c = Vertex(i + 1, j + 1),
                d = Vertex(i, j + 1);
      t.push_back(inward ? std::array<int, 3>{ a, c, b } : std::array<int, 3>{ a, b, c });
      t.push_back(inward ? std::array<int, 3>{ a, d, c } : std::array<int, 3>{ a, c, d });
    }
  }
  return t;
}
constexpr int NumVertices = NU * NV;

// Compare the output with the torus: every point must be a torus vertex; returns the
// smallest dot product with the true normal (1: exact, < 0: some normal points inward).
double MinDotWithTruth(const Read& r)
{
  double minDot = 2.0;
  for (vtkIdType i = 0; i < r.Size(); ++i)
  {
    const auto p = r.Point(i);
    // The vertex nearest to p, from its angles.
    const double u = std::atan2(p[1], p[0]);
    const double rho = std::sqrt(p[0] * p[0] + p[1] * p[1]) - 1.0;
    const double w = std::atan2(p[2], rho);
    const int iu = static_cast<int>(std::lround(u / (2.0 * Pi) * NU));
    const int iv = static_cast<int>(std::lround(w / (2.0 * Pi) * NV));
    const int v = Vertex(iu, iv);
    const auto q = TorusPoint(v);
    if (std::fabs(q[0] - p[0]) + std::fabs(q[1] - p[1]) + std::fabs(q[2] - p[2]) > 1e-5)
    {
      return -2.0; // not a vertex of the torus
    }
    minDot = std::min(minDot, slimpc::Dot(r.Normal(i), TorusNormal(v)));
  }
  return minDot;
}

std::string Num(double v)
{
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// Binary writers.
template<typename T>
void Put(std::string& out, T v, bool bigEndian)
{
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  const uint16_t one = 1;
  const bool hostLittle = *reinterpret_cast<const unsigned char*>(&one) == 1;
  if (bigEndian == hostLittle)
  {
    std::reverse(b, b + sizeof(T));
  }
  out.append(b, sizeof(T));
}

void WriteBinaryPLY(const std::string& path, bool bigEndian, bool doubles, double normalSign)
{
  const auto tris = TorusTriangles(false);
  std::string s = "ply\nformat ";
  s += bigEndian ? "binary_big_endian" : "binary_little_endian";
  s += " 1.0\ncomment written by TestSLIMPointCloudReader\nelement vertex " +
    std::to_string(NumVertices) + "\n";
  const std::string type = doubles ? "double" : "float";
  for (const char* name : { "x", "y", "z" })
  {
    s += "property " + type + " " + name + "\n";
  }
  s += "property uchar quality\n";
  for (const char* name : { "nx", "ny", "nz" })
  {
    s += "property float " + std::string(name) + "\n";
  }
  s += "element face " + std::to_string(tris.size()) +
    "\nproperty list uchar int vertex_indices\nend_header\n";
  for (int v = 0; v < NumVertices; ++v)
  {
    const auto p = TorusPoint(v);
    const auto n = TorusNormal(v);
    for (int d = 0; d < 3; ++d)
    {
      doubles ? Put<double>(s, p[d], bigEndian)
              : Put<float>(s, static_cast<float>(p[d]), bigEndian);
    }
    Put<uint8_t>(s, 7, bigEndian);
    for (int d = 0; d < 3; ++d)
    {
      Put<float>(s, static_cast<float>(normalSign * n[d]), bigEndian);
    }
  }
  for (const auto& t : tris)
  {
    Put<uint8_t>(s, 3, bigEndian);
    for (int id : t)
    {
      Put<int32_t>(s, id, bigEndian);
    }
  }
  slimpc::WriteText(path, s);
}

void TestPLY(const std::string& dir)
{
  // ascii, faces, no normals: mesh vertex normals.
  {
    std::string s = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(NumVertices) +
      "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
      std::to_string(2 * NumVertices) + "\nproperty list uchar int vertex_indices\nend_header\n";
    for (int v = 0; v < NumVertices; ++v)
    {
      const auto p = TorusPoint(v);
      s += Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]) + "\n";
    }
    for (const auto& t : TorusTriangles(false))
    {
      s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
        "\n";
    }
    slimpc::WriteText(dir + "/torus_ascii.ply", s);
    Read r(dir + "/torus_ascii.ply");
    slimpc::ExpectWellFormed(r, "ascii PLY");
    Expect(r.Size() == NumVertices && r.Source() == "mesh", "ascii PLY: mesh normals");
    Expect(r.Reader->GetNumberOfFaces() == 2 * NumVertices, "ascii PLY: faces");
    Expect(r.Policy()->GetNumberOfBoundaryEdges() == 0 &&
        r.Policy()->GetNumberOfNonManifoldEdges() == 0 &&
        r.Policy()->GetNumberOfInconsistentEdges() == 0,
      "ascii PLY: a closed, consistent manifold");
    Expect(MinDotWithTruth(r) > 0.995, "ascii PLY: normals match the torus");
    Expect(!r.Observer->GetWarning(), "ascii PLY: no warning: " + r.Observer->GetWarningMessage());

    Read e(dir + "/torus_ascii.ply", vtkSLIMNormalEstimation::NORMALS_ESTIMATE);
    Expect(e.Source() == "estimated" && e.Size() == NumVertices, "Estimate on a mesh");
    Expect(MinDotWithTruth(e) > 0.97, "Estimate on a mesh: outward and accurate");
  }
  // Binary little / big endian, float / double, with normals (and a property to skip).
  for (const bool big : { false, true })
  {
    const std::string path = dir + (big ? "/torus_be.ply" : "/torus_le.ply");
    WriteBinaryPLY(path, big, big, 1.0);
    Read r(path);
    const std::string name = big ? "binary BE PLY" : "binary LE PLY";
    slimpc::ExpectWellFormed(r, name);
    Expect(r.Size() == NumVertices && r.Source() == "file", name + ": file normals");
    Expect(r.Policy()->GetInputNormalsDisagreement() == 0.0, name + ": consistent with the mesh");
    Expect(MinDotWithTruth(r) > 0.9999, name + ": the file's normals");
  }
  // Inward file normals on a closed mesh are flipped, unless disabled.
  {
    WriteBinaryPLY(dir + "/torus_inward.ply", false, false, -1.0);
    Read r(dir + "/torus_inward.ply");
    Expect(r.Source() == "file (flipped outward)" && r.Policy()->GetNormalsFlippedOutward(),
      "inward PLY normals flipped: " + r.Source());
    Expect(MinDotWithTruth(r) > 0.9999, "inward PLY normals: now outward");
    Expect(r.Observer->GetWarningMessage().find("point inward") != std::string::npos,
      "inward PLY normals: warning");
    vtkNew<vtkSLIMPointCloudReader> keep;
    keep->SetFileName((dir + "/torus_inward.ply").c_str());
    keep->GetNormalEstimation()->OutwardCheckOff();
    keep->Update();
    double n[3];
    keep->GetOutput()->GetPointData()->GetNormals()->GetTuple(0, n);
    Expect(n[0] * TorusNormal(0)[0] + n[1] * TorusNormal(0)[1] + n[2] * TorusNormal(0)[2] < -0.99,
      "OutwardCheck off keeps inward normals");
  }
  // Triangle strips (as igea.ply): one strip per band of the grid, -1 separated.
  {
    std::string strips;
    vtkIdType count = 0;
    for (int j = 0; j < NV; ++j)
    {
      for (int i = 0; i <= NU; ++i)
      {
        strips += " " + std::to_string(Vertex(i, j + 1)) + " " + std::to_string(Vertex(i, j));
        count += 2;
      }
      if (j + 1 < NV)
      {
        strips += " -1";
        ++count;
      }
    }
    std::string s = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(NumVertices) +
      "\nproperty double x\nproperty double y\nproperty double z\nelement tristrips 1\n"
      "property list int int vertex_indices\nend_header\n";
    for (int v = 0; v < NumVertices; ++v)
    {
      const auto p = TorusPoint(v);
      s += Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]) + "\n";
    }
    s += std::to_string(count) + strips + "\n";
    slimpc::WriteText(dir + "/torus_strips.ply", s);
    // No flipping: the decoded winding itself is tested.
    Read r(dir + "/torus_strips.ply",
      vtkSLIMNormalEstimation::NORMALS_AUTO,
      vtkSLIMNormalEstimation::REORIENT_DETECT,
      false);
    Expect(r.Reader->GetNumberOfFaces() == 2 * NumVertices, "tristrips: triangles decoded");
    Expect(r.Policy()->GetNumberOfInconsistentEdges() == 0 &&
        r.Policy()->GetNumberOfBoundaryEdges() == 0,
      "tristrips: alternating winding decoded consistently");
    Expect(!r.Policy()->GetNormalsFlippedOutward() && MinDotWithTruth(r) > 0.995,
      "tristrips: outward without flipping");
  }
}

void TestOFF(const std::string& dir)
{
  // Inward winding, counts on the keyword line, comments, one unused vertex.
  std::string s = "OFF " + std::to_string(NumVertices + 1) + " " + std::to_string(2 * NumVertices) +
    " 0\n# a comment\n";
  for (int v = 0; v < NumVertices; ++v)
  {
    const auto p = TorusPoint(v);
    s += Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]) + "\n";
  }
  s += "5 5 5\n";
  for (const auto& t : TorusTriangles(true))
  {
    s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
      " 255 0 0\n";
  }
  slimpc::WriteText(dir + "/torus_inward.off", s);
  Read r(dir + "/torus_inward.off");
  slimpc::ExpectWellFormed(r, "OFF");
  Expect(r.Size() == NumVertices && r.Reader->GetNumberOfUnusedVertices() == 1,
    "OFF: the unused vertex is dropped");
  Expect(
    r.Source() == "mesh" && r.Policy()->GetNormalsFlippedOutward(), "OFF: inward mesh flipped");
  Expect(MinDotWithTruth(r) > 0.995, "OFF: outward");

  vtkNew<vtkSLIMPointCloudReader> keep;
  keep->SetFileName((dir + "/torus_inward.off").c_str());
  keep->GetNormalEstimation()->OutwardCheckOff();
  keep->Update();
  double n[3];
  keep->GetOutput()->GetPointData()->GetNormals()->GetTuple(0, n);
  Expect(n[0] * TorusNormal(0)[0] + n[1] * TorusNormal(0)[1] + n[2] * TorusNormal(0)[2] < -0.99,
    "OFF, OutwardCheck off: the winding is kept");

  // KeepFaces: the same points and normals, the file's triangles instead of vertex cells.
  vtkNew<vtkSLIMPointCloudReader> faces;
  faces->SetFileName((dir + "/torus_inward.off").c_str());
  faces->KeepFacesOn();
  faces->Update();
  vtkPolyData* mesh = faces->GetOutput();
  bool same = mesh->GetNumberOfPoints() == r.Size();
  for (vtkIdType i = 0; same && i < r.Size(); ++i)
  {
    double p[3], q[3];
    mesh->GetPoint(i, p);
    mesh->GetPointData()->GetNormals()->GetTuple(i, q);
    same = std::array<double, 3>{ p[0], p[1], p[2] } == r.Point(i) &&
      std::array<double, 3>{ q[0], q[1], q[2] } == r.Normal(i);
  }
  Expect(same, "OFF, KeepFaces: the same points and normals");
  Expect(mesh->GetNumberOfPolys() == 2 * NumVertices && mesh->GetNumberOfVerts() == 0 &&
      mesh->GetPointData()->GetNumberOfArrays() == 1,
    "OFF, KeepFaces: the triangles, no vertex cells, only the normals");
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  mesh->GetPolys()->GetCellAtId(0, npts, pts);
  const std::array<int, 3> first = TorusTriangles(true)[0];
  Expect(npts == 3 && pts[0] == first[0] && pts[1] == first[1] && pts[2] == first[2],
    "OFF, KeepFaces: the file's first triangle, as written");

  // NOFF: normals per vertex.
  std::string noff = "NOFF\n" + std::to_string(NumVertices) + " 0 0\n";
  for (int v = 0; v < NumVertices; ++v)
  {
    const auto p = TorusPoint(v);
    const auto q = TorusNormal(v);
    noff += Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]) + " " + Num(q[0]) + " " + Num(q[1]) +
      " " + Num(q[2]) + "\n";
  }
  slimpc::WriteText(dir + "/torus.noff.off", noff);
  Read nr(dir + "/torus.noff.off");
  Expect(nr.Size() == NumVertices && nr.Source() == "file" && MinDotWithTruth(nr) > 0.9999,
    "NOFF point set: file normals " + nr.Source());
}

void TestOBJ(const std::string& dir)
{
  // Faces of the band j = 3 reversed (inconsistent), all corner syntaxes, negative indices.
  {
    std::string s = "# torus\nmtllib none.mtl\no torus\n";
    for (int v = 0; v < NumVertices; ++v)
    {
      const auto p = TorusPoint(v);
      s += "v " + Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]) + "\n";
    }
    s += "vt 0 0\nvn 0 0 1\ns off\n";
    int k = 0;
    for (auto t : TorusTriangles(false))
    {
      if ((t[0] % NV) == 3)
      {
        std::swap(t[1], t[2]);
      }
      switch (k++ % 4)
      {
        case 0:
          s += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
            std::to_string(t[2] + 1) + "\n";
          break;
        case 1:
          s += "f " + std::to_string(t[0] + 1) + "/1 " + std::to_string(t[1] + 1) + "/1 " +
            std::to_string(t[2] + 1) + "/1\n";
          break;
        case 2:
          s += "f " + std::to_string(t[0] - NumVertices) + "//1 " +
            std::to_string(t[1] - NumVertices) + "/1/1 " + std::to_string(t[2] + 1) + "\n";
          break;
        default:
          s += "f " + std::to_string(t[0] + 1) + "/1/1 " + std::to_string(t[1] + 1) + "/1/1 " +
            std::to_string(t[2] + 1) + "/1/1\n";
      }
    }
    slimpc::WriteText(dir + "/torus_mixed.obj", s);
    Read r(dir + "/torus_mixed.obj");
    slimpc::ExpectWellFormed(r, "OBJ");
    Expect(r.Size() == NumVertices && r.Source() == "mesh", "OBJ: mesh normals, " + r.Source());
    Expect(r.Policy()->GetNumberOfInconsistentEdges() > 0, "OBJ: inconsistent edges found");
    Expect(r.Observer->GetWarningMessage().find("reversed") != std::string::npos,
      "OBJ: repair warning: " + r.Observer->GetWarningMessage());
    Expect(r.Observer->GetWarningMessage().find("vn are ignored") != std::string::npos,
      "OBJ: partial vn ignored with a warning");
    Expect(MinDotWithTruth(r) > 0.995, "OBJ: repaired and outward");
  }
  // Triangle soup with per-corner vn pointing inward: merged vertices, flipped normals.
  {
    std::string s;
    for (int v = 0; v < NumVertices; ++v)
    {
      const auto q = TorusNormal(v);
      s += "vn " + Num(-q[0]) + " " + Num(-q[1]) + " " + Num(-q[2]) + "\n";
    }
    int next = 1;
    for (const auto& t : TorusTriangles(false))
    {
      for (int id : t)
      {
        const auto p = TorusPoint(id);
        s += "v " + Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]) + "\n";
      }
      s += "f " + std::to_string(next) + "//" + std::to_string(t[0] + 1) + " " +
        std::to_string(next + 1) + "//" + std::to_string(t[1] + 1) + " " +
        std::to_string(next + 2) + "//" + std::to_string(t[2] + 1) + "\n";
      next += 3;
    }
    slimpc::WriteText(dir + "/torus_soup.obj", s);
    Read r(dir + "/torus_soup.obj");
    Expect(r.Size() == NumVertices && r.Reader->GetNumberOfMergedPoints() == 5 * NumVertices,
      "OBJ soup: coincident vertices merged (" + std::to_string(r.Size()) + ")");
    Expect(r.Policy()->GetNumberOfBoundaryEdges() == 0, "OBJ soup: closed after merging");
    Expect(r.Source() == "file (flipped outward)" && MinDotWithTruth(r) > 0.9999,
      "OBJ soup: inward vn flipped, " + r.Source());
  }
  // A Moebius strip cannot be oriented: normals are estimated.
  {
    std::string s;
    const int n = 60;
    for (int i = 0; i < n; ++i)
    {
      const double t = 2.0 * Pi * i / n;
      for (const double w : { -0.3, 0.0, 0.3 })
      {
        s += "v " + Num((1.0 + w * std::cos(t / 2)) * std::cos(t)) + " " +
          Num((1.0 + w * std::cos(t / 2)) * std::sin(t)) + " " + Num(w * std::sin(t / 2)) + "\n";
      }
    }
    for (int i = 0; i < n; ++i)
    {
      for (int w = 0; w < 2; ++w)
      {
        const int a = 3 * i + w + 1, b = a + 1;
        // Across the seam the strip comes back upside down.
        const int c = i + 1 < n ? a + 3 : 3 - w, d = i + 1 < n ? b + 3 : 2 - w;
        s += "f " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(d) + " " +
          std::to_string(b) + "\n";
      }
    }
    slimpc::WriteText(dir + "/moebius.obj", s);
    Read r(dir + "/moebius.obj");
    slimpc::ExpectWellFormed(r, "Moebius OBJ");
    Expect(r.Source() == "estimated" && r.Size() == 3 * n, "Moebius: estimated, " + r.Source());
    Expect(r.Observer->GetWarningMessage().find("cannot be oriented") != std::string::npos,
      "Moebius: warning: " + r.Observer->GetWarningMessage());
  }
}

void TestSTL(const std::string& dir)
{
  // Binary: the torus as a soup (vtkSTLReader merges the points).
  {
    const auto tris = TorusTriangles(false);
    std::string s(80, ' ');
    s.replace(0, 16, "solid but binary");
    Put<uint32_t>(s, static_cast<uint32_t>(tris.size()), false);
    for (const auto& t : tris)
    {
      for (int d = 0; d < 3; ++d)
      {
        Put<float>(s, 0.0f, false);
      }
      for (int id : t)
      {
        const auto p = TorusPoint(id);
        for (int d = 0; d < 3; ++d)
        {
          Put<float>(s, static_cast<float>(p[d]), false);
        }
      }
      Put<uint16_t>(s, 0, false);
    }
    slimpc::WriteText(dir + "/torus.stl", s);
    Read r(dir + "/torus.stl");
    slimpc::ExpectWellFormed(r, "binary STL");
    Expect(r.Size() == NumVertices && r.Source() == "mesh", "binary STL: merged points, mesh");
    Expect(r.Policy()->GetNumberOfBoundaryEdges() == 0, "binary STL: closed");
    // float coordinates: compare with a looser vertex match through the normals only
    double minDot = 2.0;
    for (vtkIdType i = 0; i < r.Size(); ++i)
    {
      auto p = r.Point(i);
      const double rho = std::sqrt(p[0] * p[0] + p[1] * p[1]);
      const std::array<double, 3> truth = {
        (rho - 1.0) / 0.4 * p[0] / rho, (rho - 1.0) / 0.4 * p[1] / rho, p[2] / 0.4
      };
      minDot = std::min(minDot, slimpc::Dot(r.Normal(i), truth));
    }
    Expect(minDot > 0.99, "binary STL: outward");
  }
  // ascii: a tetrahedron wound inward.
  {
    const double v[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
    const int f[4][3] = { { 0, 1, 2 }, { 0, 3, 1 }, { 0, 2, 3 }, { 1, 3, 2 } }; // inward
    std::string s = "solid tetra\n";
    for (const auto& t : f)
    {
      s += " facet normal 0 0 0\n  outer loop\n";
      for (int id : t)
      {
        s += "   vertex " + Num(v[id][0]) + " " + Num(v[id][1]) + " " + Num(v[id][2]) + "\n";
      }
      s += "  endloop\n endfacet\n";
    }
    s += "endsolid tetra\n";
    slimpc::WriteText(dir + "/tetra.stl", s);
    Read r(dir + "/tetra.stl");
    slimpc::ExpectWellFormed(r, "ascii STL");
    Expect(r.Size() == 4 && r.Policy()->GetNormalsFlippedOutward(), "ascii STL: 4 points, flipped");
    Expect(slimpc::AwayFraction(r) == 1.0, "ascii STL: outward");
  }
}

void TestText(const std::string& dir)
{
  // XYZ with 3 columns: estimated (with a warning).
  std::string xyz = "# x y z\n\n";
  for (int v = 0; v < NumVertices; ++v)
  {
    const auto p = TorusPoint(v);
    xyz += Num(p[0]) + " " + Num(p[1]) + "\t" + Num(p[2]) + "\n";
  }
  slimpc::WriteText(dir + "/torus3.xyz", xyz);
  Read r(dir + "/torus3.xyz");
  slimpc::ExpectWellFormed(r, "XYZ");
  Expect(r.Size() == NumVertices && r.Source() == "estimated", "XYZ: estimated");
  Expect(r.Observer->GetWarningMessage().find("estimating") != std::string::npos,
    "XYZ: the estimation is announced");
  Expect(MinDotWithTruth(r) > 0.97, "XYZ: estimated normals outward and accurate");

  // 6 columns, random signs: re-oriented (directions kept).
  uint64_t state = 5;
  std::string signs;
  for (int v = 0; v < NumVertices; ++v)
  {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double s = (state >> 63) ? -1.0 : 1.0;
    const auto p = TorusPoint(v);
    const auto n = TorusNormal(v);
    signs += Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]) + " " + Num(s * n[0]) + " " +
      Num(s * n[1]) + " " + Num(s * n[2]) + "\n";
  }
  slimpc::WriteText(dir + "/torus_signs.npts", signs);
  Read s(dir + "/torus_signs.npts");
  Expect(s.Source() == "file (re-oriented)" && s.Policy()->GetInputNormalsReoriented(),
    "random signs re-oriented: " + s.Source());
  Expect(s.Policy()->GetInputNormalsDisagreement() > 0.3 &&
      s.Policy()->GetInputNormalsDisagreement() < 0.7,
    "random signs: about half disagreed");
  Expect(MinDotWithTruth(s) > 0.9999, "random signs: outward, directions kept");
  Read never(dir + "/torus_signs.npts",
    vtkSLIMNormalEstimation::NORMALS_AUTO,
    vtkSLIMNormalEstimation::REORIENT_NEVER);
  Expect(
    never.Source() == "file" && MinDotWithTruth(never) < -0.9999, "REORIENT_NEVER keeps the signs");

  // Degenerate points: a NaN coordinate, a zero normal; both removed and counted.
  std::string bad = signs;
  bad.insert(0, "nan 0 0 0 0 1\n1 2 3 0 0 0\n");
  slimpc::WriteText(dir + "/torus_bad.pwn", bad);
  Read b(dir + "/torus_bad.pwn",
    vtkSLIMNormalEstimation::NORMALS_AUTO,
    vtkSLIMNormalEstimation::REORIENT_ALWAYS);
  Expect(b.Size() == NumVertices && b.Reader->GetNumberOfRemovedPoints() == 2,
    "degenerate points removed (" + std::to_string(b.Reader->GetNumberOfRemovedPoints()) + ")");
  Expect(b.Observer->GetWarningMessage().find("removed 2 of") != std::string::npos,
    "degenerate points: count in the warning: " + b.Observer->GetWarningMessage());
  Expect(MinDotWithTruth(b) > 0.9999, "degenerate points: the rest re-oriented");
}
} // namespace

int TestSLIMPointCloudReader(int argc, char* argv[])
{
  char* temp =
    vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", "Testing/Temporary");
  const std::string dir = std::string(temp) + "/SLIMPointCloudReader";
  delete[] temp;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  Expect(!ec, "temporary folder " + dir);
  Expect(vtkSLIMPointCloudReader::CanReadFile("a/B.PLY") &&
      vtkSLIMPointCloudReader::CanReadFile("x.npts") &&
      !vtkSLIMPointCloudReader::CanReadFile("x.vtp"),
    "CanReadFile by extension");
  TestPLY(dir);
  TestOFF(dir);
  TestOBJ(dir);
  TestSTL(dir);
  TestText(dir);
  return slimtest::ExitCode();
}
