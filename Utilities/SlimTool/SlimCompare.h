// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim compare MODEL... -o DIR`: vtkSLIMMapper (ray casting the tree) against
// marching-cubes meshes of the same surface drawn by vtkPolyDataMapper, for the same
// cameras (namespace slim::compare):
//
//   SlimCompare.cxx          the command, its options and the run of one model
//   SlimCompareMeshes.cxx    the polygonizer (PolygonizeTree), the OpenMesh decimater row,
//                            bytes in memory, distances to the source mesh
//   SlimCompareImages.cxx    cameras, surface images (depth, normal, colour) of the mapper
//                            and of meshes, per-pixel errors, montages and PNG files
//   SlimComparePlots.cxx     the plots (vtkChartXY in a vtkContextView on the EGL window)
//   SlimCompareReport.cxx    the CSV and Markdown report
//
// Every row is measured with the same window size, views, property and lights. The
// reference of the per-pixel errors is the source mesh rendered at twice the size each
// way when the model came from a mesh, else the SLIM surface itself rendered at twice the
// size (stated as such in the report).
#ifndef SlimCompare_h
#define SlimCompare_h

#include "SlimBench.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cmath>
#include <string>
#include <vector>

class vtkCamera;
class vtkImageData;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;

namespace slim
{
namespace compare
{
struct CompareOptions
{
  std::vector<std::string> Models;
  std::string Output;
  std::vector<int> Resolutions = { 64, 128, 256, 512 };
  std::string Size = "512x512";
  int Views = 3;
  int Frames = 10;
  int Warmup = 2;
  double MaxSeconds = 5.0;
  int Zoom = 8;
  bool Decimate = true;
  double Tolerance = 1e-3;
  int Sharp = -1; ///< fits: vtkSLIMFitter::SharpFeatures 1 on, 0 off, -1 its default (on)
  std::string Backend;
  std::string Data;
};

// ----------------------------------------------------------------------------------
// Meshes (SlimCompareMeshes.cxx).

/// The marching-cubes mesh of the tree's surface at `cellsAcross` cells across the
/// bounding-box diagonal, with vertex normals; nullptr with `why` on failure.
vtkSmartPointer<vtkPolyData> PolygonizeTree(vtkPolyData* tree, int cellsAcross, std::string& why);

/// What the polygonizer is, for the report (one line).
std::string PolygonizerDescription();

/// `mesh` decimated by OpenMesh's Decimater (quadric module) until its bytes in memory
/// (Bytes, with vertex normals) are about `targetBytes`; its normals recomputed. nullptr
/// with `why` on failure. Exactly coincident points are merged first; the faces OpenMesh
/// refuses (non-manifold) are left out and counted in `refused`.
vtkSmartPointer<vtkPolyData> DecimateToBytes(vtkPolyData* mesh,
  double targetBytes,
  vtkIdType& refused,
  std::string& why);

/// Bytes in memory of a polydata's arrays: points, point, cell and field data, cells
/// (offsets and connectivity of verts, lines, polys, strips).
double Bytes(vtkPolyData* data);

/// `mesh` as triangles with smooth vertex normals (vtkPolyDataNormals, no splitting), as
/// vtkPolyDataMapper draws every mesh here.
vtkSmartPointer<vtkPolyData> WithNormals(vtkPolyData* mesh);

/// DistancesToMesh (distances to the source mesh) is in SlimScene.h, shared with `slim bench
/// surface`.

// ----------------------------------------------------------------------------------
// Images (SlimCompareImages.cxx).

/// One rendered view of a surface: per pixel (row 0 at the bottom) the distance along the
/// ray from the eye (NaN: no hit), the world position and the unit normal facing the
/// viewer, and the shaded colour.
struct SurfaceImage
{
  int Width = 0;
  int Height = 0;
  std::vector<float> Depth;
  std::vector<float> Position;
  std::vector<float> Normal;
  std::vector<unsigned char> Rgb;
  bool Covered(size_t i) const { return std::isfinite(this->Depth[i]); }
};

/// `views` cameras around the bounding sphere of `bounds` (azimuths 360/views apart, 20
/// degrees of elevation), each framing the whole sphere.
std::vector<vtkSmartPointer<vtkCamera>> MakeCameras(const double bounds[6], int views);

/// `camera` moved to look at `point` from the same direction and distance, its view
/// angle divided by `zoom`.
vtkSmartPointer<vtkCamera> ZoomedCamera(vtkCamera* camera, const double point[3], double zoom);

/// The current frame of `win` as a SurfaceImage. For a vtkSLIMMapper `slim` (else
/// nullptr): its surface buffers; for polygons: the depth buffer unprojected with
/// `renderer`'s camera and the normals from one more frame in which `normals` (the
/// normal-colour actor) replaces `shaded` (the visible actor).
SurfaceImage GrabSlim(vtkRenderWindow* win, vtkSLIMMapper* slim);
SurfaceImage GrabMesh(vtkRenderWindow* win,
  vtkRenderer* renderer,
  vtkActor* shaded,
  vtkActor* normals);

/// The normal-colour actor of a mesh with vertex normals (colours (n + 1) / 2, no
/// lighting), for GrabMesh.
vtkSmartPointer<vtkActor> NewNormalActor(vtkPolyData* mesh);

/// `big` (factor times larger each way) averaged down: a pixel is covered when all its
/// subsamples are; depth, position and colour averaged, normals averaged and normalized.
SurfaceImage Downsample(const SurfaceImage& big, int factor);

/// Per-pixel errors of an image against the reference, where both are covered and the
/// reference is smooth (not at its silhouettes or depth jumps: one pixel either side).
struct PixelErrors
{
  double DepthMedian = NAN; // fraction of the diagonal
  double DepthQ99 = NAN;
  double NormalMedian = NAN; // degrees
  double NormalQ99 = NAN;
  double CoverageMismatch = NAN; // pixels covered by one only / covered by either
  std::vector<double> Depths;    // every compared pixel's depth error, for pooling views
  std::vector<double> Angles;
  size_t Mismatched = 0;
  size_t Either = 0;
};

PixelErrors CompareImages(const SurfaceImage& image,
  const SurfaceImage& reference,
  double diagonal);

/// The errors of several views pooled (medians and quantiles over all their pixels).
PixelErrors Pool(const std::vector<PixelErrors>& views);

/// q-quantile of sorted values (linear interpolation); NaN if empty.
double Quantile(const std::vector<double>& sorted, double q);

/// An RGB image of `width` x `height` (row 0 at the bottom).
struct Picture
{
  int Width = 0;
  int Height = 0;
  std::vector<unsigned char> Rgb;
};

Picture Shaded(const SurfaceImage& image);

/// The depth error of `image` against `reference` as colours: black where neither is
/// covered, magenta where only one is, else a ramp from dark blue (0) through yellow to
/// white at `scale` (a fraction of the diagonal) and above.
Picture DepthErrorPicture(const SurfaceImage& image,
  const SurfaceImage& reference,
  double diagonal,
  double scale);

/// Pictures side by side in rows of `columns`, each with its caption drawn above it
/// (vtkTextRenderer, FreeType).
Picture Montage(const std::vector<Picture>& pictures,
  const std::vector<std::string>& captions,
  int columns);

/// Writes `picture` (or an RGB image) as PNG; false with `why`.
bool WritePng(const Picture& picture, const std::string& path, std::string& why);
bool WritePng(vtkImageData* image, const std::string& path, std::string& why);

/// The covered pixel of `reference` around which its normals vary most (a detail worth a
/// zoom), at least `margin` pixels inside the covered region; its world position.
bool PickDetail(const SurfaceImage& reference, int margin, double point[3]);

// ----------------------------------------------------------------------------------
// Rows, plots and the report (SlimComparePlots.cxx, SlimCompareReport.cxx).

struct Row
{
  std::string Name; // "slim", "mc 64", "decimated"
  std::string Kind; // "slim", "marching cubes", "decimated", "source mesh"
  int Cells = 0;    // cells across the diagonal (marching cubes), else 0
  vtkIdType Triangles = 0;
  vtkIdType Nodes = 0;
  double Bytes = 0;
  double PrepareSeconds = NAN;    // read the tree / polygonize / decimate
  double FirstFrameSeconds = NAN; // upload + first frame
  double Fps = NAN;               // median
  PixelErrors Errors;
  double DistanceMedian = NAN; // of the drawn surface to the source mesh, / diagonal
  double DistanceQ99 = NAN;
  double FirstImageSeconds() const { return this->PrepareSeconds + this->FirstFrameSeconds; }
};

struct ModelReport
{
  std::string Name;
  std::string Source;
  std::string Reference; // what the per-pixel errors are against
  double Diagonal = 0;
  bool HasMesh = false;
  std::vector<Row> Rows;
  std::vector<std::string> Images; // file names in DIR, with their captions
  std::vector<std::string> ImageCaptions;
};

/// error-vs-bytes, fps-vs-bytes and first-image plots of one model as PNG files in `dir`
/// named `<model>-<plot>.png`; their file names appended to `written`.
bool WritePlots(const ModelReport& report,
  const std::string& dir,
  const std::string& backend,
  std::vector<std::string>& written,
  std::string& why);

/// comparison.csv (every model's rows) and report.md in `dir`.
bool WriteCsv(const std::vector<ModelReport>& reports, const std::string& path, std::string& why);
bool WriteMarkdown(const std::vector<ModelReport>& reports,
  const CompareOptions& opt,
  const bench::Machine& machine,
  const std::string& path,
  std::string& why);
}
}

#endif
