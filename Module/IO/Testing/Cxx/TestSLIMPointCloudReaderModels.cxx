// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSLIMPointCloudReader on the real scans and meshes of ../shared/data/models (read in
// place; see SOURCES.md there for their defects): counts, normal sources, and outward
// normals, checked against independent references (the bunny's own oriented point set;
// ray-crossing parity against the closed meshes' triangles, parsed here separately).
#include "slimPointCloudTestHelpers.h"
#include "slimTestUtilities.h"

#include <cstdint>
#include <map>
#include <memory>
#include <sstream>

namespace
{
using slimpc::Expect;
using slimpc::Read;

// Triangles of a small OFF, OBJ (v / f only) or binary STL, read without the reader under
// test. Good enough for the known files only.
vtkSmartPointer<vtkPolyData> LoadTriangles(const std::string& path)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  std::ifstream in(path, std::ios::binary);
  const std::string ext = path.substr(path.size() - 4);
  if (ext == ".off")
  {
    std::string keyword;
    vtkIdType nv, nf, ne;
    in >> keyword >> nv >> nf >> ne;
    for (vtkIdType i = 0; i < nv; ++i)
    {
      double p[3];
      in >> p[0] >> p[1] >> p[2];
      points->InsertNextPoint(p);
    }
    for (vtkIdType f = 0; f < nf; ++f)
    {
      vtkIdType n, ids[3];
      in >> n >> ids[0] >> ids[1] >> ids[2];
      polys->InsertNextCell(3, ids);
    }
  }
  else if (ext == ".obj")
  {
    std::string line;
    while (std::getline(in, line))
    {
      std::istringstream s(line);
      std::string key;
      s >> key;
      if (key == "v")
      {
        double p[3];
        s >> p[0] >> p[1] >> p[2];
        points->InsertNextPoint(p);
      }
      else if (key == "f")
      {
        std::string corner;
        std::vector<vtkIdType> ids;
        while (s >> corner)
        {
          ids.push_back(std::stoll(corner) - 1);
        }
        polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      }
    }
  }
  else // binary STL
  {
    char header[80];
    uint32_t count = 0;
    in.read(header, 80);
    in.read(reinterpret_cast<char*>(&count), 4);
    for (uint32_t t = 0; t < count; ++t)
    {
      float v[12];
      uint16_t attribute;
      in.read(reinterpret_cast<char*>(v), 48);
      in.read(reinterpret_cast<char*>(&attribute), 2);
      vtkIdType ids[3];
      for (int k = 0; k < 3; ++k)
      {
        ids[k] = points->InsertNextPoint(v[3 + 3 * k], v[4 + 3 * k], v[5 + 3 * k]);
      }
      polys->InsertNextCell(3, ids);
    }
  }
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

double Diagonal(vtkPolyData* pd)
{
  double b[6];
  pd->GetBounds(b);
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

std::string Path(const std::string& name)
{
  return slimtest::SharedFile("data/models/" + name);
}

void Report(const std::string& name, const Read& r)
{
  std::cout << name << ": " << r.Size() << " points, " << r.Reader->GetNumberOfFaces()
            << " faces, normals: " << r.Source() << ", boundary/non-manifold/inconsistent edges: "
            << r.Policy()->GetNumberOfBoundaryEdges() << "/"
            << r.Policy()->GetNumberOfNonManifoldEdges() << "/"
            << r.Policy()->GetNumberOfInconsistentEdges()
            << ", file-normal disagreement: " << r.Policy()->GetInputNormalsDisagreement()
            << ", away from centroid: " << slimpc::AwayFraction(r) << "\n";
}

// Closed meshes: outward by ray parity on the file's own triangles.
void CheckClosedMesh(const std::string& name, vtkIdType points, vtkIdType faces, double minParity)
{
  const std::string path = Path(name);
  if (path.empty())
  {
    return;
  }
  Read r(path);
  Report(name, r);
  slimpc::ExpectWellFormed(r, name);
  Expect(r.Size() == points, name + ": " + std::to_string(points) + " points");
  Expect(r.Reader->GetNumberOfFaces() == faces, name + ": " + std::to_string(faces) + " faces");
  Expect(r.Source() == "mesh", name + ": mesh vertex normals");
  auto mesh = LoadTriangles(path);
  const double parity = slimpc::RayParityOutward(r, mesh, 1e-4 * Diagonal(mesh), 3);
  std::cout << name << ": ray parity outward " << parity << "\n";
  Expect(parity >= minParity, name + ": outward by ray parity");
}
} // namespace

int TestSLIMPointCloudReaderModels(int, char*[])
{
  if (slimtest::SharedDir().empty())
  {
    std::cout << "SKIP: ../shared is not present (SLIM_SHARED_DIR unset or missing)\n";
    return slimtest::SkipReturnCode;
  }

  // The bunny's oriented point set (Stanford coordinates, outward): the reference.
  std::unique_ptr<Read> bunnyPts;
  const std::string bunnyPtsPath = Path("bunny_pts.xyz");
  if (!bunnyPtsPath.empty())
  {
    bunnyPts.reset(new Read(bunnyPtsPath));
    Report("bunny_pts.xyz", *bunnyPts);
    slimpc::ExpectWellFormed(*bunnyPts, "bunny_pts.xyz");
    Expect(
      bunnyPts->Size() == 34835 && bunnyPts->Source() == "file", "bunny_pts.xyz: file normals");
    Expect(bunnyPts->Policy()->GetInputNormalsDisagreement() < 0.01,
      "bunny_pts.xyz: consistent with the estimated orientation");

    Read estimated(bunnyPtsPath, vtkSLIMNormalEstimation::NORMALS_ESTIMATE);
    const auto a = slimpc::CompareWith(estimated, *bunnyPts);
    std::cout << "bunny_pts.xyz estimated vs file: same sign " << a.SameSign << ", mean "
              << a.MeanDegrees << " deg\n";
    Expect(estimated.Source() == "estimated" && a.SameSign > 0.995 && a.MeanDegrees < 6.0,
      "bunny_pts.xyz: estimated normals match the file's");
  }

  // bunny.ply: the zipper mesh, open (holes), 1113 vertices used by no face.
  const std::string bunnyPath = Path("bunny.ply");
  if (!bunnyPath.empty())
  {
    Read r(bunnyPath);
    Report("bunny.ply", r);
    slimpc::ExpectWellFormed(r, "bunny.ply");
    Expect(r.Size() == 35947 - 1113 && r.Reader->GetNumberOfUnusedVertices() == 1113,
      "bunny.ply: unused vertices dropped");
    Expect(r.Reader->GetNumberOfFaces() == 69451 && r.Policy()->GetNumberOfBoundaryEdges() == 223 &&
        r.Policy()->GetNumberOfNonManifoldEdges() == 0,
      "bunny.ply: faces and edges as in SOURCES.md");
    Expect(r.Source() == "mesh" && slimpc::AwayFraction(r) > 0.85, "bunny.ply: mesh normals");
    if (bunnyPts)
    {
      const auto a = slimpc::CompareWith(r, *bunnyPts);
      std::cout << "bunny.ply vs bunny_pts.xyz: same sign " << a.SameSign << ", mean "
                << a.MeanDegrees << " deg\n";
      Expect(a.SameSign > 0.999 && a.MeanDegrees < 3.0, "bunny.ply: outward like bunny_pts.xyz");
    }
  }

  // bunny_res4.ply: Stanford's decimation, non-manifold: partly estimated.
  const std::string res4 = Path("bunny_res4.ply");
  if (!res4.empty())
  {
    Read r(res4);
    Report("bunny_res4.ply", r);
    slimpc::ExpectWellFormed(r, "bunny_res4.ply");
    Expect(r.Size() == 453 && r.Reader->GetNumberOfFaces() == 948, "bunny_res4.ply: counts");
    Expect(r.Policy()->GetNumberOfNonManifoldEdges() > 0 &&
        r.Policy()->GetNumberOfEstimatedPoints() > 0 && r.Source() == "mesh (partly estimated)",
      "bunny_res4.ply: non-manifold vertices estimated");
    if (bunnyPts)
    {
      const auto a = slimpc::CompareWith(r, *bunnyPts);
      std::cout << "bunny_res4.ply vs bunny_pts.xyz: same sign " << a.SameSign << "\n";
      Expect(a.SameSign > 0.95, "bunny_res4.ply: outward like bunny_pts.xyz");
    }
  }

  // cube_unoriented_pts.xyz: unit normals with arbitrary signs: re-oriented.
  const std::string cube = Path("cube_unoriented_pts.xyz");
  if (!cube.empty())
  {
    Read r(cube);
    Read raw(
      cube, vtkSLIMNormalEstimation::NORMALS_FROM_INPUT, vtkSLIMNormalEstimation::REORIENT_NEVER);
    Report("cube_unoriented_pts.xyz", r);
    slimpc::ExpectWellFormed(r, "cube_unoriented_pts.xyz");
    Expect(r.Size() == 50000 && raw.Size() == 50000, "cube: 50000 points");
    Expect(r.Source() == "file (re-oriented)", "cube: re-oriented");
    vtkIdType changedDirection = 0;
    for (vtkIdType i = 0; i < r.Size() && raw.Size() == r.Size(); ++i)
    {
      changedDirection += std::fabs(slimpc::Dot(r.Normal(i), raw.Normal(i))) < 1.0 - 1e-12 ? 1 : 0;
    }
    Expect(changedDirection == 0, "cube: directions kept, only signs changed");
    const double rawRate = slimpc::OpposedNeighbourRate(raw);
    const double rate = slimpc::OpposedNeighbourRate(r);
    std::cout << "cube: opposed neighbour pairs " << rawRate << " in the file, " << rate
              << " re-oriented\n";
    Expect(rate < 0.005 && rate < rawRate, "cube: locally consistent after re-orientation");
    Expect(slimpc::AwayFraction(r) > 0.88, "cube: outward");
  }

  // oni_pts.xyz: oriented, sparse (1435 points): the estimate disagrees in thin parts,
  // where the file is locally more consistent; the file's normals are kept.
  const std::string oni = Path("oni_pts.xyz");
  if (!oni.empty())
  {
    Read r(oni);
    Report("oni_pts.xyz", r);
    Expect(r.Size() == 1435 && r.Source() == "file", "oni_pts.xyz: file normals kept");
  }

  // Closed meshes, one per format; outward by ray parity.
  CheckClosedMesh("block.off", 2132, 4272, 0.97);
  CheckClosedMesh("spot.obj", 2930, 5856, 0.97);

  // featuretype.stl: overlapping shells (576 boundary edges) make ray parity useless;
  // binary STL stores a normal per facet, independent of the winding: compare with it.
  const std::string stl = Path("featuretype.stl");
  if (!stl.empty())
  {
    Read r(stl);
    Report("featuretype.stl", r);
    slimpc::ExpectWellFormed(r, "featuretype.stl");
    Expect(r.Size() == 2010 && r.Reader->GetNumberOfFaces() == 3476 && r.Source() == "mesh",
      "featuretype.stl: merged vertices, faces, mesh normals");
    std::map<std::array<float, 3>, std::array<double, 3>> facetSum;
    std::ifstream in(stl, std::ios::binary);
    char header[80];
    uint32_t count = 0;
    in.read(header, 80);
    in.read(reinterpret_cast<char*>(&count), 4);
    for (uint32_t t = 0; t < count && in; ++t)
    {
      float v[12];
      uint16_t attribute;
      in.read(reinterpret_cast<char*>(v), 48);
      in.read(reinterpret_cast<char*>(&attribute), 2);
      for (int k = 1; k <= 3; ++k)
      {
        auto& sum = facetSum[{ v[3 * k], v[3 * k + 1], v[3 * k + 2] }];
        for (int d = 0; d < 3; ++d)
        {
          sum[d] += v[d];
        }
      }
    }
    vtkIdType agree = 0;
    for (vtkIdType i = 0; i < r.Size(); ++i)
    {
      const auto p = r.Point(i);
      const auto it = facetSum.find(
        { static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]) });
      agree += (it != facetSum.end() && slimpc::Dot(r.Normal(i), it->second) > 0.0) ? 1 : 0;
    }
    std::cout << "featuretype.stl: " << agree << " of " << r.Size()
              << " normals agree with the stored facet normals\n";
    Expect(agree == r.Size(), "featuretype.stl: outward like the stored facet normals");
  }

  // An OBJ with per-vertex vn.
  const std::string dragon = Path("xyzrgb_dragon.obj");
  if (!dragon.empty())
  {
    Read r(dragon);
    Report("xyzrgb_dragon.obj", r);
    slimpc::ExpectWellFormed(r, "xyzrgb_dragon.obj");
    Expect(r.Size() == 14101 && r.Source() == "file" &&
        r.Policy()->GetInputNormalsDisagreement() < 0.001,
      "xyzrgb_dragon.obj: vn agree with the outward mesh");
  }

  // Binary little-endian PLY point set, and the tristrips mesh it was derived from.
  const std::string igeaPts = Path("igea_pts.ply");
  if (!igeaPts.empty())
  {
    Read r(igeaPts, vtkSLIMNormalEstimation::NORMALS_AUTO, vtkSLIMNormalEstimation::REORIENT_NEVER);
    slimpc::ExpectWellFormed(r, "igea_pts.ply");
    Expect(r.Size() == 134345 && r.Source() == "file" && slimpc::AwayFraction(r) > 0.99,
      "igea_pts.ply: binary PLY with normals");
  }
  const std::string igea = Path("igea.ply");
  if (!igea.empty())
  {
    Read r(igea);
    Report("igea.ply", r);
    Expect(r.Size() == 134345 && r.Reader->GetNumberOfFaces() == 268686, "igea.ply: tristrips");
    Expect(r.Policy()->GetNumberOfBoundaryEdges() == 0 &&
        r.Policy()->GetNumberOfInconsistentEdges() == 0 && !r.Policy()->GetNormalsFlippedOutward(),
      "igea.ply: closed, consistent, outward as wound");
  }

  return slimtest::ExitCode();
}
