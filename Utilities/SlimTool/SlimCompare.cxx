// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim compare MODEL... -o DIR [--resolutions 64,128,256,512] [--size WxH] [--views N]`:
// vtkSLIMMapper against marching-cubes meshes drawn by vtkPolyDataMapper (SlimCompare.h).
//
// Per model: the tree (read, or fitted to a mesh or point cloud, which then is the truth),
// its cameras, the reference images, then one row at a time (the SLIM mapper, a mesh per
// resolution, the mesh decimated to the tree's bytes, the source mesh): its time to the
// first image in a new mapper, its frames per view, its surface images against the
// reference, its 8x zoom into a detail. Then the CSV, the plots, the pictures and the
// Markdown report in DIR.
#include "SlimCompare.h"
#include "SlimCommands.h"
#include "SlimMessages.h"
#include "SlimOptions.h"
#include "SlimScene.h"
#include "SlimTreeFile.h"

#include "vtkSLIMOpenGLProbe.h"
#include "vtkSLIMReader.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMWriter.h"

#include "vtkCamera.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkSMPTools.h"
#include "vtksys/SystemTools.hxx"

#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

namespace slim
{
namespace compare
{
namespace
{
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void Progress(const std::string& model, const std::string& what)
{
  std::cerr << "slim compare: " << model << ": " << what << std::endl;
}

/// What one row leaves for the pictures: per view its shaded and depth-error pictures,
/// and its zoomed picture.
struct RowPictures
{
  std::vector<Picture> Shaded;
  std::vector<Picture> Errors;
  Picture Zoom;
};

/// Everything of one model that the rows share.
struct Session
{
  const CompareOptions* Options = nullptr;
  std::string ModelName;
  int Size[2] = { 0, 0 };
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkPolyData> Mesh; // source mesh with normals, or nullptr
  std::vector<vtkSmartPointer<vtkCamera>> Cameras;
  vtkSmartPointer<vtkCamera> ZoomCamera;
  std::vector<SurfaceImage> References;
  SurfaceImage ZoomReference;
  double Diagonal = 1;
  std::vector<RowPictures> Pictures;
  std::vector<std::string> Captions;
};

/// The depth-error pictures' white point, a fraction of the diagonal.
constexpr double ErrorScale = 0.005;

/// How a row's surface images are taken from the window's current frame.
using Grabber = std::function<SurfaceImage()>;

/// The frames, images, errors, distances and zoom of one row whose actor is in the
/// session's renderer (its first frame already drawn).
void MeasureRow(Session& s, Row& row, const Grabber& grab)
{
  const CompareOptions& opt = *s.Options;
  bench::FrameTimes times;
  std::vector<PixelErrors> errors;
  std::vector<float> points;
  RowPictures pictures;
  for (size_t v = 0; v < s.Cameras.size(); ++v)
  {
    s.Renderer->SetActiveCamera(s.Cameras[v]);
    const bench::FrameTimes t = bench::TimeFrames(s.Window, opt.Frames, opt.Warmup, opt.MaxSeconds);
    times.Seconds.insert(times.Seconds.end(), t.Seconds.begin(), t.Seconds.end());
    const SurfaceImage image = grab();
    errors.push_back(CompareImages(image, s.References[v], s.Diagonal));
    pictures.Shaded.push_back(Shaded(image));
    pictures.Errors.push_back(DepthErrorPicture(image, s.References[v], s.Diagonal, ErrorScale));
    for (size_t i = 0; i < image.Depth.size(); ++i)
    {
      if (image.Covered(i))
      {
        points.insert(points.end(), &image.Position[3 * i], &image.Position[3 * i] + 3);
      }
    }
  }
  if (s.ZoomCamera)
  {
    s.Renderer->SetActiveCamera(s.ZoomCamera);
    s.Window->Render();
    pictures.Zoom = Shaded(grab());
  }
  s.Renderer->SetActiveCamera(s.Cameras[0]);
  row.Fps = 1.0 / times.Median();
  row.Errors = Pool(errors);
  row.Errors.Depths.clear();
  row.Errors.Angles.clear();
  if (s.Mesh)
  {
    // At most 200,000 of the surface points seen, evenly spread over the views' pixels.
    const size_t n = points.size() / 3, keep = 200000;
    std::vector<float> sample;
    const size_t step = std::max<size_t>(1, n / keep);
    for (size_t i = 0; i < n; i += step)
    {
      sample.insert(sample.end(), &points[3 * i], &points[3 * i] + 3);
    }
    const std::vector<double> d = DistancesToMesh(s.Mesh, sample);
    row.DistanceMedian = Quantile(d, 0.5) / s.Diagonal;
    row.DistanceQ99 = Quantile(d, 0.99) / s.Diagonal;
  }
  s.Pictures.push_back(std::move(pictures));
  s.Captions.push_back(row.Name);
  std::ostringstream line;
  line << row.Name << ": " << bench::Fixed(row.Fps, 1) << " fps, q99 depth error "
       << bench::Fixed(100 * row.Errors.DepthQ99, 4) << "% of the diagonal, median normal error "
       << bench::Fixed(row.Errors.NormalMedian, 2) << " deg";
  Progress(s.ModelName, line.str());
}

/// `actor` in the session's renderer with the `slim render` property, lights and
/// background (bench::SetUpScene, whose ResetCamera goes to a scratch camera), view 0 active.
void AddActor(Session& s, vtkActor* actor)
{
  vtkNew<vtkCamera> scratch;
  s.Renderer->SetActiveCamera(scratch);
  bench::SetUpScene(s.Renderer, actor);
  s.Renderer->SetActiveCamera(s.Cameras[0]);
}

/// A mesh row: a new vtkPolyDataMapper of `mesh` (its first frame timed), then MeasureRow.
Row MeshRow(Session& s,
  const std::string& name,
  const std::string& kind,
  vtkPolyData* mesh,
  double prepareSeconds)
{
  Row row;
  row.Name = name;
  row.Kind = kind;
  row.Triangles = mesh->GetNumberOfPolys();
  row.Bytes = Bytes(mesh);
  row.PrepareSeconds = prepareSeconds;
  s.Renderer->SetActiveCamera(s.Cameras[0]);
  const auto start = Clock::now();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  AddActor(s, actor);
  s.Window->Render();
  s.Window->WaitForCompletion();
  row.FirstFrameSeconds = Since(start);
  vtkSmartPointer<vtkActor> normals = NewNormalActor(mesh);
  MeasureRow(s, row, [&]() { return GrabMesh(s.Window, s.Renderer, actor, normals); });
  s.Renderer->RemoveAllViewProps();
  return row;
}

/// The SLIM row: the tree file read by a new vtkSLIMReader, a new vtkSLIMMapper, its first
/// frame; then MeasureRow.
bool SlimRow(Session& s, const std::string& treeFile, Row& row, std::string& why)
{
  row.Name = "slim";
  row.Kind = "slim";
  s.Renderer->SetActiveCamera(s.Cameras[0]);
  const auto start = Clock::now();
  vtkNew<vtkSLIMReader> reader;
  if (!ReadTree(reader, treeFile, why))
  {
    return false;
  }
  vtkPolyData* tree = reader->GetOutput();
  row.PrepareSeconds = Since(start);
  const auto upload = Clock::now();
  vtkNew<vtkSLIMMapper> mapper;
  mapper->SetInputData(tree);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  AddActor(s, actor);
  s.Window->Render();
  s.Window->WaitForCompletion();
  row.FirstFrameSeconds = Since(upload);
  row.Nodes = tree->GetNumberOfPoints();
  row.Bytes = Bytes(tree);
  MeasureRow(s, row, [&]() { return GrabSlim(s.Window, mapper); });
  s.Renderer->RemoveAllViewProps();
  return true;
}

/// The reference images of every view and of the zoom: the source mesh, else the tree,
/// drawn at twice the size each way and averaged down.
void MakeReferences(Session& s, vtkPolyData* tree, ModelReport& report)
{
  vtkNew<vtkActor> actor;
  vtkNew<vtkPolyDataMapper> meshMapper;
  vtkNew<vtkSLIMMapper> slimMapper;
  vtkSmartPointer<vtkActor> normals;
  if (s.Mesh)
  {
    meshMapper->SetInputData(s.Mesh);
    meshMapper->ScalarVisibilityOff();
    actor->SetMapper(meshMapper);
    normals = NewNormalActor(s.Mesh);
    report.Reference = "the source mesh (smooth vertex normals) drawn by vtkPolyDataMapper at "
                       "2x the size each way, averaged down (the truth)";
  }
  else
  {
    slimMapper->SetInputData(tree);
    actor->SetMapper(slimMapper);
    report.Reference = "the SLIM surface itself (vtkSLIMMapper, leaves) at 2x the size each way, "
                       "averaged down: no source mesh, so the mapper's own surface stands for the "
                       "truth and its row shows only its sampling error";
  }
  AddActor(s, actor);
  s.Window->SetSize(2 * s.Size[0], 2 * s.Size[1]);
  auto grab = [&]()
  {
    s.Window->Render();
    return Downsample(
      s.Mesh ? GrabMesh(s.Window, s.Renderer, actor, normals) : GrabSlim(s.Window, slimMapper), 2);
  };
  for (vtkCamera* camera : s.Cameras)
  {
    s.Renderer->SetActiveCamera(camera);
    s.References.push_back(grab());
  }
  double point[3];
  const int margin = std::max(2, std::min(s.Size[0], s.Size[1]) / (2 * s.Options->Zoom));
  if (s.Options->Zoom > 1 && PickDetail(s.References[0], margin, point))
  {
    s.ZoomCamera = ZoomedCamera(s.Cameras[0], point, s.Options->Zoom);
    s.Renderer->SetActiveCamera(s.ZoomCamera);
    s.ZoomReference = grab();
  }
  s.Window->SetSize(s.Size[0], s.Size[1]);
  s.Renderer->SetActiveCamera(s.Cameras[0]);
  s.Renderer->RemoveAllViewProps();
}

/// The side-by-side pictures: per view the shaded images (reference first) over their
/// depth errors, and the zoom.
bool WritePictures(Session& s, ModelReport& report, const std::string& dir, std::string& why)
{
  const int columns = static_cast<int>(s.Pictures.size()) + 1;
  for (size_t v = 0; v < s.Cameras.size(); ++v)
  {
    std::vector<Picture> tiles = { Shaded(s.References[v]) };
    std::vector<std::string> captions = { "reference" };
    for (size_t r = 0; r < s.Pictures.size(); ++r)
    {
      tiles.push_back(s.Pictures[r].Shaded[v]);
      captions.push_back(s.Captions[r]);
    }
    Picture legend;
    legend.Width = s.Size[0];
    legend.Height = s.Size[1];
    legend.Rgb.assign(3 * size_t(s.Size[0]) * s.Size[1], 0);
    tiles.push_back(legend);
    captions.push_back("error, white: " + bench::Fixed(100 * ErrorScale, 1) + "%");
    for (size_t r = 0; r < s.Pictures.size(); ++r)
    {
      tiles.push_back(s.Pictures[r].Errors[v]);
      captions.push_back(s.Captions[r] + " error");
    }
    const std::string file = report.Name + "-view" + std::to_string(v) + ".png";
    if (!WritePng(Montage(tiles, captions, columns), dir + "/" + file, why))
    {
      return false;
    }
    report.Images.push_back(file);
    report.ImageCaptions.push_back(
      "view " + std::to_string(v) + ": shaded (top) and depth error against the reference (below)");
  }
  if (s.ZoomCamera)
  {
    std::vector<Picture> tiles = { Shaded(s.ZoomReference) };
    std::vector<std::string> captions = { "reference" };
    for (size_t r = 0; r < s.Pictures.size(); ++r)
    {
      tiles.push_back(s.Pictures[r].Zoom);
      captions.push_back(s.Captions[r]);
    }
    const std::string file = report.Name + "-zoom.png";
    if (!WritePng(Montage(tiles, captions, std::min(columns, 4)), dir + "/" + file, why))
    {
      return false;
    }
    report.Images.push_back(file);
    report.ImageCaptions.push_back(std::to_string(s.Options->Zoom) +
      "x zoom into a detail of view 0: facets against the implicit surface");
  }
  return true;
}

/// Whether two boxes agree to 5% of the diagonal of `b` at every face.
bool SameBox(const double a[6], const double b[6])
{
  const double d = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  for (int i = 0; i < 6; ++i)
  {
    if (std::abs(a[i] - b[i]) > 0.05 * d)
    {
      return false;
    }
  }
  return true;
}

bool CompareModel(const CompareOptions& opt,
  const bench::BenchOptions& load,
  const std::string& name,
  const int size[2],
  ModelReport& report,
  bool& available,
  std::string& why)
{
  bench::Model model;
  if (!bench::LoadModel(load, name, model, available, why))
  {
    return false;
  }
  Progress(model.Name, "loaded " + model.Source);
  report.Name = model.Name;
  report.Source = model.Source;
  Session s;
  s.Options = &opt;
  s.ModelName = model.Name;
  s.Size[0] = size[0];
  s.Size[1] = size[1];
  if (!model.MeshPath.empty())
  {
    vtkSmartPointer<vtkPolyData> mesh = bench::ReadMesh(model.MeshPath);
    if (mesh)
    {
      s.Mesh = WithNormals(mesh);
      report.HasMesh = true;
      report.Source += "; source mesh " + vtksys::SystemTools::GetFilenameName(model.MeshPath) +
        " (" + bench::Grouped(s.Mesh->GetNumberOfPolys()) + " triangles)";
    }
  }
  // The tree as the mapper's users keep it: a .slim2t file, read back for the timed row; a
  // .vtp when it has sharp nodes, which the authors' format cannot hold.
  const vtkIdType sharpNodes = vtkSLIMTree::GetNumberOfSharpNodes(model.Tree);
  const std::string treeFile = opt.Output + "/" + model.Name + (sharpNodes ? ".vtp" : ".slim2t");
  if (!WriteTree(model.Tree,
        treeFile,
        sharpNodes ? vtkSLIMWriter::FORMAT_VTP : vtkSLIMWriter::FORMAT_SLIM2T,
        why))
  {
    return false;
  }
  const std::string sharpNote = sharpNodes ? "; " + bench::Grouped(sharpNodes) +
      " sharp nodes, so the tree is kept as .vtp (.slim2t cannot hold them)"
                                           : std::string();
  Progress(model.Name,
    "tree " + bench::Grouped(model.Tree->GetNumberOfPoints()) + " nodes" +
      (sharpNodes ? " (" + bench::Grouped(sharpNodes) + " sharp)" : std::string()) +
      " written to " + treeFile);

  // The marching-cubes meshes first: the finest frames the views when there is no mesh.
  struct Polygonized
  {
    int Cells;
    vtkSmartPointer<vtkPolyData> Mesh;
    double Seconds;
  };
  std::vector<Polygonized> meshes;
  for (int cells : opt.Resolutions)
  {
    const auto start = Clock::now();
    vtkSmartPointer<vtkPolyData> mesh = PolygonizeTree(model.Tree, cells, why);
    if (!mesh)
    {
      why = model.Name + ": polygonizing at " + std::to_string(cells) + " cells across: " + why;
      return false;
    }
    meshes.push_back({ cells, mesh, Since(start) });
    Progress(model.Name,
      "mc " + std::to_string(cells) + ": " + bench::Grouped(mesh->GetNumberOfPolys()) +
        " triangles in " + bench::Fixed(meshes.back().Seconds, 2) + " s");
  }
  double bounds[6];
  meshes.back().Mesh->GetBounds(bounds);
  if (s.Mesh && !SameBox(s.Mesh->GetBounds(), bounds))
  {
    // The tree is not a fit of this mesh (another frame or scale: the authors' moai tree
    // and models/moai.off), so the mesh is no truth for it.
    Progress(model.Name,
      "the source mesh does not lie where the tree's surface does (bounds differ by more "
      "than 5% of the diagonal): it is left out, the SLIM surface is the reference");
    s.Mesh = nullptr;
    report.HasMesh = false;
    report.Source = model.Source + "; the source mesh " +
      vtksys::SystemTools::GetFilenameName(model.MeshPath) +
      " is left out: it does not lie where the tree's surface does";
  }
  report.Source += sharpNote;
  if (s.Mesh)
  {
    s.Mesh->GetBounds(bounds);
  }
  s.Diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  report.Diagonal = s.Diagonal;
  s.Cameras = MakeCameras(bounds, opt.Views);
  bench::BenchOptions windowOptions;
  windowOptions.Backend = opt.Backend;
  s.Window = bench::MakeWindow(windowOptions, size, why);
  if (!s.Window)
  {
    return false;
  }
  s.Window->AddRenderer(s.Renderer);
  MakeReferences(s, model.Tree, report);
  Progress(model.Name, "reference images done (" + report.Reference.substr(0, 16) + "...)");

  Row slimRow;
  if (!SlimRow(s, treeFile, slimRow, why))
  {
    return false;
  }
  report.Rows.push_back(slimRow);
  for (Polygonized& p : meshes)
  {
    report.Rows.push_back(
      MeshRow(s, "mc " + std::to_string(p.Cells), "marching cubes", p.Mesh, p.Seconds));
    report.Rows.back().Cells = p.Cells;
    if (&p != &meshes.back() || s.Mesh)
    {
      p.Mesh = nullptr; // only the finest is kept, to decimate when there is no source mesh
    }
  }
  if (opt.Decimate)
  {
    vtkPolyData* from = s.Mesh ? s.Mesh.Get() : meshes.back().Mesh.Get();
    const auto start = Clock::now();
    std::string decimateWhy;
    vtkIdType refused = 0;
    vtkSmartPointer<vtkPolyData> decimated =
      DecimateToBytes(from, slimRow.Bytes, refused, decimateWhy);
    const double seconds = Since(start);
    if (decimated)
    {
      const double gap = Bytes(decimated) / slimRow.Bytes - 1.0;
      Progress(model.Name,
        "decimated " + bench::Grouped(from->GetNumberOfPolys()) + " to " +
          bench::Grouped(decimated->GetNumberOfPolys()) + " triangles in " +
          bench::Fixed(seconds, 2) + " s, " + bench::Fixed(100 * gap, 1) +
          "% from the tree's bytes" +
          (refused ? "; OpenMesh refused " + bench::Grouped(refused) + " non-manifold faces" : ""));
      report.Rows.push_back(MeshRow(s, "decimated", "decimated", decimated, seconds));
    }
    else
    {
      Progress(model.Name, "no decimated row: " + decimateWhy);
    }
  }
  meshes.clear();
  if (s.Mesh)
  {
    report.Rows.push_back(MeshRow(s, "source mesh", "source mesh", s.Mesh, NAN));
  }
  if (!WritePictures(s, report, opt.Output, why))
  {
    return false;
  }
  return true;
}

/// DIR exists (made if missing, its parent must exist) and files can be written in it.
bool PrepareOutput(const std::string& dir, std::string& why)
{
  if (vtksys::SystemTools::FileExists(dir) && !vtksys::SystemTools::FileIsDirectory(dir))
  {
    why = "-o " + dir + ": is not a folder";
    return false;
  }
  if (!vtksys::SystemTools::FileIsDirectory(dir))
  {
    std::string parent = vtksys::SystemTools::GetFilenamePath(dir);
    parent = parent.empty() ? "." : parent;
    if (!vtksys::SystemTools::FileIsDirectory(parent))
    {
      why = "-o " + dir + ": the folder " + parent + " does not exist";
      return false;
    }
    if (!vtksys::SystemTools::MakeDirectory(dir))
    {
      why = "-o " + dir + ": cannot be created";
      return false;
    }
  }
  return CheckOutputPath("-o", dir + "/comparison.csv", why);
}

int Run(const CompareOptions& opt)
{
  int size[2];
  bench::ParseSize(opt.Size, size); // checked by slim::ImageSize()
  std::string why;
  if (!PrepareOutput(opt.Output, why))
  {
    return Fail(why);
  }
  bench::BenchOptions load;
  load.Tolerance = opt.Tolerance;
  load.Sharp = opt.Sharp;
  load.Data = opt.Data;
  bench::Machine machine;
  machine.Cpu = bench::CpuModel();
  machine.Cores = std::thread::hardware_concurrency();
  machine.Threads = vtkSMPTools::GetEstimatedNumberOfThreads();
  machine.LoadAtStart = bench::LoadAverage();
  {
    bench::BenchOptions windowOptions;
    windowOptions.Backend = opt.Backend;
    vtkSmartPointer<vtkRenderWindow> win = bench::MakeWindow(windowOptions, size, why);
    if (!win)
    {
      return Fail(why);
    }
    vtkNew<vtkSLIMOpenGLProbe> probe;
    if (probe->Probe(win))
    {
      machine.GL.Renderer = probe->GetRenderer();
      machine.GL.Version = probe->GetVersion();
    }
    machine.GL.Platform = win->GetClassName();
  }
  std::vector<ModelReport> reports;
  for (const std::string& name : opt.Models)
  {
    ModelReport report;
    bool available = true;
    if (!CompareModel(opt, load, name, size, report, available, why))
    {
      if (!available)
      {
        Progress(name, "skipped: " + why);
        continue;
      }
      return Fail(why);
    }
    std::vector<std::string> plots;
    if (!WritePlots(report, opt.Output, opt.Backend, plots, why))
    {
      return Fail(why);
    }
    const char* plotCaptions[] = { report.HasMesh ? "q99 distance to the source mesh against bytes"
                                                  : "q99 depth error against bytes",
      "frames per second against bytes",
      "time to the first image against bytes" };
    for (size_t i = 0; i < plots.size(); ++i)
    {
      report.Images.insert(report.Images.begin() + i, plots[i]);
      report.ImageCaptions.insert(report.ImageCaptions.begin() + i, plotCaptions[i]);
    }
    Progress(report.Name, "plots and pictures written");
    reports.push_back(std::move(report));
  }
  if (reports.empty())
  {
    return Fail("no model to compare");
  }
  if (!WriteCsv(reports, opt.Output + "/comparison.csv", why) ||
    !WriteMarkdown(reports, opt, machine, opt.Output + "/report.md", why))
  {
    return Fail(why);
  }
  std::cout << "wrote " << opt.Output << "/comparison.csv, " << opt.Output << "/report.md and "
            << "the plots and pictures of " << reports.size() << " model(s)\n";
  return 0;
}
}
}

Command AddCompareCommand(CLI::App& app)
{
  auto opt = std::make_shared<compare::CompareOptions>();
  CLI::App* cmd = app.add_subcommand("compare",
    "Compare vtkSLIMMapper with marching-cubes meshes drawn by vtkPolyDataMapper: time to the "
    "first image, bytes, frame rate, geometric error; CSV, Markdown, plots and pictures");
  cmd
    ->add_option("MODEL",
      opt->Models,
      "SLIM tree files, or meshes / point clouds (fitted first; a mesh is the truth), or the "
      "names of `slim bench` (bunny, moai, ...)")
    ->required();
  cmd->add_option("-o,--output", opt->Output, "Folder for the report (made if missing)")
    ->required();
  cmd->add_option("--resolutions", opt->Resolutions, "Marching-cubes cells across the diagonal")
    ->delimiter(',')
    ->check(IntegerRange(4, 4096))
    ->capture_default_str();
  cmd->add_option("--size", opt->Size, "Image size WxH")->check(ImageSize())->capture_default_str();
  cmd->add_option("--views", opt->Views, "Cameras around the bounding sphere")
    ->check(IntegerRange(1, 64))
    ->capture_default_str();
  cmd->add_option("--frames", opt->Frames, "Timed frames per view")
    ->check(IntegerRange(1, 100000))
    ->capture_default_str();
  cmd->add_option("--warmup", opt->Warmup, "Untimed frames first, per view")
    ->check(IntegerRange(0, 1000))
    ->capture_default_str();
  cmd->add_option("--max-seconds", opt->MaxSeconds, "Stop timing a view after this long")
    ->check(Positive())
    ->capture_default_str();
  cmd->add_option("--zoom", opt->Zoom, "Magnification of the detail pictures (1: none)")
    ->check(IntegerRange(1, 64))
    ->capture_default_str();
  cmd->add_flag("!--no-decimate", opt->Decimate, "Leave out the decimated (OpenMesh) row");
  cmd->add_option("--tolerance", opt->Tolerance, "Fit tolerance of mesh and point models")
    ->check(Tolerance())
    ->capture_default_str();
  cmd->add_flag_function(
    "--sharp,!--no-sharp",
    [opt](std::int64_t n) { opt->Sharp = n > 0 ? 1 : 0; },
    "Fit mesh and point models with sharp nodes (default; the tree is then kept as .vtp) or "
    "without (kept as .slim2t)");
  cmd->add_option("--backend", opt->Backend, "OpenGL backend: egl, x (default: auto)");
  cmd->add_option("--data",
    opt->Data,
    "Folder with slim/ and models/ (default: $SLIM_SHARED_DIR/data, else ../shared/data)");
  return [opt]() { return compare::Run(*opt); };
}
}
