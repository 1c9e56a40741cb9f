// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim render FILE -o out.png`: a SLIM surface rendered headless by vtkSLIMMapper (GPU
// ray casting) or, with --reference, by the CPU reference vtkSLIMRayCaster. FILE is a
// SLIM tree (.slim2t, .slim2, .vtp) or a mesh / point cloud, which is fitted first.
#include "SlimCommands.h"
#include "SlimMessages.h"
#include "SlimOptions.h"
#include "SlimScene.h"
#include "SlimTreeFile.h"

#include "vtkSLIMMapper.h"
#include "vtkSLIMOpenGLProbe.h"
#include "vtkSLIMRayCaster.h"
#include "vtkSLIMReader.h"
#include "vtkSLIMRenderWindowFactory.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMTreeCut.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkJPEGWriter.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkScalarsToColors.h"
#include "vtkSmartPointer.h"
#include "vtkTextProperty.h"
#include "vtkXMLImageDataWriter.h"
#include "vtksys/SystemTools.hxx"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <unistd.h>

namespace
{
struct RenderOptions
{
  std::string Input;
  std::string Output;
  std::string Size = "512x512";
  std::string Backend;
  std::string Camera = "0,0,1";
  std::string Mode = "shaded";
  bool Reference = false;
  std::string Buffers;
  bool Stats = false;
  double Tolerance = 1e-3;
  int WeightExponent = 1;
  std::string Cut = "leaves";
  double PixelThreshold = 2.0;
  double ErrorThreshold = 1e-5;
  double ErrorPixelThreshold = 0.1;
  int Level = 0;
  double BlendFactor = 1.5;
  double Proximity = 1.0;
  std::string Blend = "hits";
  int RefineIterations = 1;
  double HitsGate = 0.0;
  std::string ColorBy;
  std::string ColorComponent = "magnitude";
  std::vector<double> ColorRange;
  bool NoLegend = false;
  std::vector<double> Color = { 0.85, 0.75, 0.6 };
  std::vector<double> Background = { 0.1, 0.1, 0.15 };
};

/// --color-component of `values`: 0 .. n-1, or -1 for the magnitude (of a vector array;
/// a one-component array is its component 0); false with the reason in `why`.
bool ColorComponentOf(const std::string& choice,
  vtkDataArray* values,
  int& component,
  std::string& why)
{
  const int n = values->GetNumberOfComponents();
  if (choice == "magnitude")
  {
    component = n == 1 ? 0 : -1;
    return true;
  }
  char* end = nullptr;
  const long k = std::strtol(choice.c_str(), &end, 10);
  if (choice.empty() || *end != '\0' || k < 0 || k >= n)
  {
    why = "--color-component: must be magnitude or an integer in [0, " + std::to_string(n - 1) +
      "] for '" + values->GetName() + "' (" + std::to_string(n) + " component(s)), got " + choice;
    return false;
  }
  component = static_cast<int>(k);
  return true;
}

/// The value that colours node `id`: its component `component`, or its magnitude (-1).
double ColorValue(vtkDataArray* values, vtkIdType id, int component)
{
  if (component >= 0)
  {
    return values->GetComponent(id, component);
  }
  double sum = 0.0;
  for (int c = 0; c < values->GetNumberOfComponents(); ++c)
  {
    const double v = values->GetComponent(id, c);
    sum += v * v;
  }
  return std::sqrt(sum);
}

/// The robust range of `values` (component or magnitude) over the nodes `ids`, or over
/// every node when `ids` is empty: from the 1st to the 99th percentile of the finite values,
/// so that a few outliers (a root's error) do not give every other node one colour; false
/// if no value is finite.
bool ColorRangeOf(vtkDataArray* values,
  int component,
  const std::vector<unsigned int>& ids,
  double range[2])
{
  const vtkIdType n =
    ids.empty() ? values->GetNumberOfTuples() : static_cast<vtkIdType>(ids.size());
  std::vector<double> finite;
  finite.reserve(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double v = ColorValue(values, ids.empty() ? i : ids[i], component);
    if (std::isfinite(v))
    {
      finite.push_back(v);
    }
  }
  if (finite.empty())
  {
    return false;
  }
  const size_t last = finite.size() - 1;
  const size_t lo = last / 100;
  const size_t hi = last - last / 100;
  std::nth_element(finite.begin(), finite.begin() + lo, finite.end());
  range[0] = finite[lo];
  std::nth_element(finite.begin(), finite.begin() + hi, finite.end());
  range[1] = finite[hi];
  return true;
}

/// "Error", "Coefficients[2]" or "|Coefficients|": what --color-by colours.
std::string ColorLabel(vtkDataArray* values, int component)
{
  const std::string name = values->GetName() ? values->GetName() : "?";
  if (values->GetNumberOfComponents() == 1)
  {
    return name;
  }
  return component < 0 ? "|" + name + "|" : name + "[" + std::to_string(component) + "]";
}

/// The image writer for `path`'s extension: vtkPNGWriter for .png, vtkJPEGWriter for .jpg
/// and .jpeg; nullptr for any other.
vtkSmartPointer<vtkImageWriter> ImageWriterFor(const std::string& path)
{
  const std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(path));
  if (ext == ".png")
  {
    return vtkSmartPointer<vtkPNGWriter>::New();
  }
  if (ext == ".jpg" || ext == ".jpeg")
  {
    return vtkSmartPointer<vtkJPEGWriter>::New();
  }
  return nullptr;
}

/// Whether the image can be written to `path` (a known image type in a writable folder),
/// checked before rendering; false with the reason in `why`.
bool CheckImagePath(const std::string& path, std::string& why)
{
  if (!slim::CheckOutputPath("-o", path, why))
  {
    return false;
  }
  if (!ImageWriterFor(path))
  {
    const std::string ext = vtksys::SystemTools::GetFilenameLastExtension(path);
    why = "-o " + path + ": " +
      (ext.empty() ? "no image type" : "unknown image type '" + ext + "'") +
      " (use .png, .jpg or .jpeg)";
    return false;
  }
  return true;
}

/// "<name>: cannot be written", with the writer's error caught by `messages` if any.
std::string CannotWrite(const std::string& name, const slim::MessageCatcher* messages)
{
  return name + ": cannot be written" +
    (messages->Error.empty() ? std::string() : " (" + messages->Error + ")");
}

bool WriteImage(vtkImageData* image, const std::string& path, std::string& why)
{
  vtkSmartPointer<vtkImageWriter> writer = ImageWriterFor(path);
  vtkNew<slim::MessageCatcher> messages;
  messages->Watch(writer);
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  if (writer->GetErrorCode() != 0 || !messages->Error.empty())
  {
    why = CannotWrite("-o " + path, messages);
    return false;
  }
  return true;
}

/// Bytes the machine can still give: MemAvailable of /proc/meminfo, else the free pages;
/// 0 if neither is known.
double AvailableBytes()
{
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kib = 0.0;
  std::string unit;
  while (meminfo >> key >> kib >> unit)
  {
    if (key == "MemAvailable:")
    {
      return kib * 1024.0;
    }
  }
  const long pages = sysconf(_SC_AVPHYS_PAGES);
  const long page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 0.0;
}

/// Whether `win`'s context can render `size` (asked as `text`): within its largest viewport,
/// texture and renderbuffer, and within the memory left for the mapper's targets. Checked
/// before rendering: past these limits the driver draws nothing or a blank image.
bool CheckRenderSize(vtkRenderWindow* win,
  const int size[2],
  const std::string& text,
  std::string& why)
{
  vtkNew<vtkSLIMOpenGLProbe> probe;
  if (!probe->ProbeLimits(win))
  {
    why = "no usable OpenGL context (see `slim info --gl`)";
    return false;
  }
  struct Limit
  {
    const char* Name;
    int Width, Height;
  };
  const Limit limits[] = {
    { "viewport", probe->GetMaxViewportDims()[0], probe->GetMaxViewportDims()[1] },
    { "texture", probe->GetMaxTextureSize(), probe->GetMaxTextureSize() },
    { "renderbuffer", probe->GetMaxRenderbufferSize(), probe->GetMaxRenderbufferSize() },
  };
  for (const Limit& limit : limits)
  {
    if (size[0] > limit.Width || size[1] > limit.Height)
    {
      why = "--size " + text + ": larger than this OpenGL context's largest " + limit.Name + " (" +
        std::to_string(limit.Width) + "x" + std::to_string(limit.Height) + ")";
      return false;
    }
  }
  // The mapper's targets: hits (2 floats), two RGBA32F accumulators, the offset sums (up to
  // 4 floats), the resolved surface (4 floats) and a float depth; the window's colour and
  // depth-stencil buffers, twice (render and display framebuffers).
  const double bytesPerPixel = (2 + 4 + 4 + 4 + 4 + 1) * 4.0 + 2 * (4 + 4);
  const double needed = bytesPerPixel * double(size[0]) * double(size[1]);
  const double available = AvailableBytes();
  if (available > 0.0 && needed > available)
  {
    std::ostringstream s;
    s << std::fixed << std::setprecision(1) << "--size " << text << ": needs about "
      << needed / 1073741824.0 << " GiB for its render targets, more than the "
      << available / 1073741824.0 << " GiB of memory available";
    why = s.str();
    return false;
  }
  return true;
}

int Run(const RenderOptions& opt)
{
  int size[2];
  if (!slim::bench::ParseSize(opt.Size, size)) // checked by slim::ImageSize() already
  {
    return slim::Fail("--size: must be WxH, got " + opt.Size);
  }
  double azimuth = 0, elevation = 0, zoom = 1;
  {
    char extra = 0;
    if (std::sscanf(opt.Camera.c_str(), "%lf,%lf,%lf%c", &azimuth, &elevation, &zoom, &extra) !=
        3 ||
      !(zoom > 0) || !std::isfinite(azimuth) || !std::isfinite(elevation) || !std::isfinite(zoom))
    {
      return slim::Fail("--camera wants azimuth,elevation,zoom (got '" + opt.Camera + "')");
    }
  }
  const std::map<std::string, int> modes = { { "shaded", vtkSLIMMapper::SHADED },
    { "normal", vtkSLIMMapper::NORMAL },
    { "depth", vtkSLIMMapper::DEPTH },
    { "nodes", vtkSLIMMapper::NODE_ID },
    { "weights", vtkSLIMMapper::WEIGHT_SUM },
    { "level", vtkSLIMMapper::LEVEL },
    { "spheres", vtkSLIMMapper::SUPPORT_SPHERES },
    { "billboards", vtkSLIMMapper::BILLBOARDS } };
  auto mode = modes.find(opt.Mode);
  if (mode == modes.end())
  {
    return slim::Fail(
      "--mode is one of shaded, normal, depth, nodes, weights, level, spheres, billboards");
  }
  const std::map<std::string, int> cuts = { { "leaves", vtkSLIMTreeCut::LEAVES },
    { "lod", vtkSLIMTreeCut::SCREEN_RADIUS },
    { "lod-error", vtkSLIMTreeCut::SCREEN_ERROR },
    { "error", vtkSLIMTreeCut::ERROR_THRESHOLD },
    { "level", vtkSLIMTreeCut::LEVEL } };
  auto cutMode = cuts.find(opt.Cut);
  if (cutMode == cuts.end())
  {
    return slim::Fail("--cut is one of leaves, lod, lod-error, error, level");
  }
  if (opt.RefineIterations != 1 && opt.Blend != "refined")
  {
    return slim::Fail("--refine-iterations applies to --blend refined");
  }
  if (opt.HitsGate != 0.0 && opt.Blend != "hits")
  {
    return slim::Fail("--hits-gate applies to --blend hits");
  }
  if (opt.Reference && mode->second != vtkSLIMMapper::SHADED)
  {
    return slim::Fail("--reference renders the shaded mode only");
  }

  std::string why;
  if (!CheckImagePath(opt.Output, why) ||
    (!opt.Buffers.empty() && !slim::CheckOutputPath("--buffers", opt.Buffers, why)))
  {
    return slim::Fail(why);
  }
  slim::LoadedSurface surface;
  if (!slim::LoadTreeOrFit(opt.Input, opt.Tolerance, surface, why))
  {
    return slim::Fail(why);
  }
  vtkSmartPointer<vtkPolyData> tree = surface.Tree;
  if (surface.FittedPoints > 0)
  {
    std::cerr << "slim: fitted " << surface.FittedPoints << " points -> "
              << tree->GetNumberOfPoints() << " nodes (" << vtkSLIMTree::GetNumberOfLeaves(tree)
              << " leaves) in " << std::fixed << std::setprecision(2) << surface.FitSeconds
              << " s\n";
  }

  // The scene: the same camera, lights and property for the GPU and the CPU paths.
  vtkNew<vtkSLIMMapper> mapper;
  mapper->SetInputData(tree);
  mapper->SetDisplayMode(mode->second);
  mapper->SetWeightExponent(opt.WeightExponent);
  vtkSLIMTreeCut* cut = mapper->GetTreeCut();
  cut->SetMode(cutMode->second);
  cut->SetPixelThreshold(opt.PixelThreshold);
  cut->SetErrorThreshold(opt.ErrorThreshold);
  cut->SetErrorPixelThreshold(opt.ErrorPixelThreshold);
  cut->SetLevel(opt.Level);
  mapper->SetBlendRadiusFactor(opt.BlendFactor);
  mapper->SetProximityFactor(opt.Proximity);
  mapper->SetBlendMode(
    opt.Blend == "hits" ? vtkSLIMMapper::BLEND_HITS : vtkSLIMMapper::BLEND_FUNCTIONS);
  mapper->SetFunctionBlendRefinement(opt.Blend == "refined");
  mapper->SetFunctionBlendRefinementIterations(opt.RefineIterations);
  mapper->SetHitsBlendGate(opt.HitsGate);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(opt.Color[0], opt.Color[1], opt.Color[2]);
  vtkDataArray* colorValues = nullptr; // --color-by
  int colorComponent = 0;
  if (!opt.ColorBy.empty())
  {
    vtkDataArray* values = tree->GetPointData()->GetArray(opt.ColorBy.c_str());
    if (!values)
    {
      std::string names;
      for (int i = 0; i < tree->GetPointData()->GetNumberOfArrays(); ++i)
      {
        const char* name = tree->GetPointData()->GetArrayName(i);
        names += std::string(i ? ", " : "") + (name ? name : "?");
      }
      return slim::Fail(
        "--color-by: the tree has no point array '" + opt.ColorBy + "' (it has: " + names + ")");
    }
    if (opt.Reference)
    {
      return slim::Fail("--color-by colours the GPU rendering only (not --reference)");
    }
    if (!ColorComponentOf(opt.ColorComponent, values, colorComponent, why))
    {
      return slim::Fail(why);
    }
    colorValues = values;
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray(opt.ColorBy.c_str());
    // Over every node until the first frame says which are drawn (below).
    double range[2] = { 0.0, 1.0 };
    ColorRangeOf(values, colorComponent, {}, range);
    if (opt.ColorRange.size() == 2)
    {
      range[0] = opt.ColorRange[0];
      range[1] = opt.ColorRange[1];
    }
    mapper->SetScalarRange(range);
    if (colorComponent < 0)
    {
      mapper->GetLookupTable()->SetVectorModeToMagnitude();
    }
    else
    {
      mapper->GetLookupTable()->SetVectorModeToComponent();
      mapper->GetLookupTable()->SetVectorComponent(colorComponent);
    }
  }
  actor->GetProperty()->SetSpecular(0.25);
  actor->GetProperty()->SetSpecularPower(25);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(opt.Background[0], opt.Background[1], opt.Background[2]);
  renderer->AddActor(actor);
  vtkNew<vtkScalarBarActor> legend;
  if (colorValues && !opt.NoLegend)
  {
    legend->SetLookupTable(mapper->GetLookupTable());
    legend->SetTitle(ColorLabel(colorValues, colorComponent).c_str());
    legend->SetNumberOfLabels(3);
    legend->SetLabelFormat("%.3g");
    legend->SetTextPositionToPrecedeScalarBar(); // labels left of the bar, inside the image
    legend->SetPosition(0.74, 0.05);
    legend->SetWidth(0.24);
    legend->SetHeight(0.8);
    legend->SetVerticalTitleSeparation(4);
    legend->UnconstrainedFontSizeOn();
    const int fontSize = std::max(8, std::min(size[0], size[1]) / 20);
    legend->GetTitleTextProperty()->SetFontSize(fontSize);
    legend->GetLabelTextProperty()->SetFontSize(fontSize);
    renderer->AddActor2D(legend);
  }
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(azimuth);
  renderer->GetActiveCamera()->Elevation(elevation);
  renderer->GetActiveCamera()->OrthogonalizeViewUp();
  renderer->GetActiveCamera()->Zoom(zoom);
  renderer->ResetCameraClippingRange();

  vtkSmartPointer<vtkImageData> picture;
  vtkSmartPointer<vtkImageData> buffers;
  double seconds = 0.0;
  if (opt.Reference)
  {
    vtkSmartPointer<vtkSLIMRayCaster> caster =
      slim::NewReferenceCaster(tree, renderer, actor, size);
    caster->SetBackground(opt.Background[0], opt.Background[1], opt.Background[2]);
    caster->SetBlendRadiusFactor(opt.BlendFactor);
    const auto start = std::chrono::steady_clock::now();
    caster->Update();
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    buffers = caster->GetOutput();
    picture = vtkSmartPointer<vtkImageData>::New();
    picture->SetDimensions(size[0], size[1], 1);
    picture->GetPointData()->SetScalars(buffers->GetPointData()->GetArray("Colors"));
  }
  else
  {
    vtkSmartPointer<vtkRenderWindow> win;
    win.TakeReference(vtkSLIMRenderWindowFactory::CreateRenderWindow(opt.Backend, why));
    if (!win)
    {
      return slim::Fail(why);
    }
    if (!CheckRenderSize(win, size, opt.Size, why))
    {
      return slim::Fail(why);
    }
    win->SetSize(size[0], size[1]);
    win->SetMultiSamples(0);
    win->AddRenderer(renderer);
    // The mapper's errors (targets that cannot be allocated, shaders that do not build)
    // would leave a blank or partial image: they fail the command instead.
    vtkNew<slim::MessageCatcher> mapperMessages;
    mapperMessages->Watch(mapper);
    // A first frame builds the buffers and shaders (and says which nodes are drawn); the
    // second is timed.
    win->Render();
    if (colorValues && opt.ColorRange.size() != 2)
    {
      // The drawn nodes' robust range: over every node, the root's error (say) would make
      // every leaf the same colour.
      double range[2];
      if (ColorRangeOf(colorValues, colorComponent, mapper->GetTreeCut()->GetCut(), range))
      {
        mapper->SetScalarRange(range);
      }
    }
    mapper->SetMeasurePasses(opt.Stats);
    const auto start = std::chrono::steady_clock::now();
    win->Render();
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!mapperMessages->Error.empty())
    {
      return slim::Fail(mapperMessages->Error + "; nothing written");
    }
    if (!opt.Buffers.empty())
    {
      buffers = vtkSmartPointer<vtkImageData>::New();
      mapper->GetSurfaceBuffers(buffers);
    }
    picture = slim::GrabFrame(win);
    // A context that gave a smaller window than asked would make a wrong image.
    const int* actual = win->GetActualSize();
    const int* grabbed = picture->GetDimensions();
    if (actual[0] != size[0] || actual[1] != size[1] || grabbed[0] != size[0] ||
      grabbed[1] != size[1])
    {
      return slim::Fail("--size " + opt.Size + ": the OpenGL context rendered " +
        std::to_string(actual[0]) + "x" + std::to_string(actual[1]) + " instead; nothing written");
    }
  }

  if (!WriteImage(picture, opt.Output, why))
  {
    return slim::Fail(why);
  }
  if (!opt.Buffers.empty() && buffers)
  {
    vtkNew<vtkImageData> out;
    out->SetDimensions(size[0], size[1], 1);
    for (const char* name : { "Depth", "Normal", "Position", "Mask" })
    {
      out->GetPointData()->AddArray(buffers->GetPointData()->GetArray(name));
    }
    vtkNew<vtkXMLImageDataWriter> writer;
    vtkNew<slim::MessageCatcher> messages;
    messages->Watch(writer);
    writer->SetFileName(opt.Buffers.c_str());
    writer->SetInputData(out);
    if (!writer->Write() || !messages->Error.empty())
    {
      return slim::Fail(CannotWrite("--buffers " + opt.Buffers, messages));
    }
  }
  if (colorValues)
  {
    const double* range = mapper->GetScalarRange();
    std::cout << "colour: " << ColorLabel(colorValues, colorComponent) << " over ["
              << std::setprecision(4) << range[0] << ", " << range[1] << "], "
              << (opt.ColorRange.size() == 2 ? std::string("--color-range")
                                             : "1st to 99th percentile of the " +
                       std::to_string(mapper->GetNumberOfDrawnNodes()) + " drawn nodes")
              << (opt.NoLegend ? "" : ", legend on the right") << "\n";
  }
  std::cout << "wrote " << opt.Output << " (" << size[0] << "x" << size[1] << ", "
            << (opt.Reference ? "CPU reference" : "vtkSLIMMapper") << ", "
            << tree->GetNumberOfPoints() << " nodes, " << vtkSLIMTree::GetNumberOfLeaves(tree)
            << " leaves) in " << std::fixed << std::setprecision(1) << 1000.0 * seconds << " ms\n";
  if (opt.Stats && !opt.Reference)
  {
    const char* passes[] = { "nearest hit", "blend", "resolve" };
    std::cout << "nodes drawn: " << mapper->GetNumberOfDrawnNodes() << " (cut: " << opt.Cut << ", "
              << mapper->GetNumberOfCulledNodes() << " culled, "
              << mapper->GetNumberOfVisitedNodes() << " visited, " << std::setprecision(2)
              << mapper->GetLastCutTime() << " ms";
    if (opt.Cut == "lod" || opt.Cut == "lod-error")
    {
      std::cout << ", threshold " << mapper->GetEffectivePixelThreshold() << " px";
    }
    std::cout << ")\n";
    for (int p = 0; p < 3; ++p)
    {
      std::cout << "pass " << p + 1 << " (" << passes[p] << "): " << std::setprecision(2)
                << mapper->GetPassTime(p) << " ms, " << mapper->GetPassFragments(p)
                << " fragments\n";
    }
  }
  return 0;
}
} // namespace

slim::Command slim::AddRenderCommand(CLI::App& app)
{
  auto opt = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render",
    "Render a SLIM surface (or a mesh / point cloud, fitted first) to a PNG or JPEG, headless");
  cmd->add_option("FILE", opt->Input, "SLIM tree (.slim2t, .slim2, .vtp) or mesh / points")
    ->required();
  cmd->add_option("-o,--output", opt->Output, "Image to write: .png, .jpg or .jpeg")->required();
  cmd->add_option("--size", opt->Size, "Image size WxH")
    ->check(slim::ImageSize())
    ->capture_default_str();
  cmd->add_option("--backend", opt->Backend, "OpenGL backend: egl, x (default: auto)");
  cmd
    ->add_option("--camera",
      opt->Camera,
      "azimuth,elevation,zoom applied to the camera that frames the surface")
    ->capture_default_str();
  cmd
    ->add_option(
      "--mode", opt->Mode, "shaded, normal, depth, nodes, weights, level, spheres or billboards")
    ->capture_default_str();
  cmd->add_flag("--reference", opt->Reference, "Use the CPU reference ray caster");
  cmd->add_option(
    "--buffers", opt->Buffers, "Also write Depth, Normal, Position, Mask as a .vti image");
  cmd->add_flag("--stats", opt->Stats, "Print nodes drawn and time/fragments per pass");
  cmd->add_option("--tolerance", opt->Tolerance, "Fit tolerance when FILE is not a tree")
    ->check(slim::Tolerance())
    ->capture_default_str();
  cmd->add_option("--weight-exponent", opt->WeightExponent, "Blend with w (1) or w^2 (2)")
    ->check(slim::IntegerRange(1, 2))
    ->capture_default_str();
  cmd->add_option("--blend-factor", opt->BlendFactor, "Blend radius in units of R")
    ->check(slim::Range(1.0, 4.0))
    ->capture_default_str();
  cmd
    ->add_option("--proximity",
      opt->Proximity,
      "Blend hits farther than this times R from the nearest hit are rejected")
    ->check(slim::Range(0.0, 100.0))
    ->capture_default_str();
  cmd
    ->add_option("--blend",
      opt->Blend,
      "hits: the paper's mean of the nodes' hits; functions: the zero of the summed node "
      "polynomials along the ray (the implicit the CPU reference casts; oriented trees); "
      "refined: functions, blended again around that zero (one more blend pass)")
    ->check(CLI::IsMember({ "hits", "functions", "refined" }))
    ->capture_default_str();
  cmd
    ->add_option("--refine-iterations",
      opt->RefineIterations,
      "--blend refined: how many times the hits move to the zero and the nodes are blended "
      "again (each one more blend pass; more converge closer at creases)")
    ->check(slim::IntegerRange(1, 8))
    ->capture_default_str();
  cmd
    ->add_option("--hits-gate",
      opt->HitsGate,
      "--blend hits: redraw behind, or drop, pass-1 hits whose blend weight sum is below this "
      "(0: off; 0.5 removes most fringes on CAD parts at about the function blend's cost; "
      "docs/accuracy.md)")
    ->check(slim::Range(0.0, 10.0))
    ->capture_default_str();
  cmd
    ->add_option("--cut",
      opt->Cut,
      "Nodes to draw: leaves, lod (projected radius), lod-error (projected radius where the "
      "projected node error is small too), error (stored error), level")
    ->capture_default_str();
  cmd
    ->add_option(
      "--pixel-threshold", opt->PixelThreshold, "lod, lod-error: projected radius in pixels")
    ->check(slim::Range(0.0, 1e6))
    ->capture_default_str();
  cmd
    ->add_option("--error-pixel-threshold",
      opt->ErrorPixelThreshold,
      "lod-error: largest projected node error in pixels")
    ->check(slim::Range(0.0, 1e6))
    ->capture_default_str();
  cmd->add_option("--error-threshold", opt->ErrorThreshold, "error: stored-error threshold")
    ->check(slim::NonNegative())
    ->capture_default_str();
  cmd->add_option("--level", opt->Level, "level: depth of the cut")
    ->check(slim::IntegerRange(0, 1000))
    ->capture_default_str();
  cmd->add_option("--color", opt->Color, "Surface colour r g b in [0,1]")
    ->expected(3)
    ->check(slim::Range(0.0, 1.0));
  cmd->add_option("--color-by",
    opt->ColorBy,
    "Colour by a per-node point array of the tree (e.g. Level, Radius, Error) through VTK's "
    "default lookup table, over the 1st to 99th percentile of the drawn nodes' values "
    "(printed), with a legend");
  cmd
    ->add_option("--color-component",
      opt->ColorComponent,
      "--color-by an array of several components (e.g. Coefficients): magnitude, or the "
      "component 0 .. n-1")
    ->capture_default_str();
  cmd->add_option("--color-range", opt->ColorRange, "Range for --color-by: min max")
    ->expected(2)
    ->check(slim::Finite());
  cmd->add_flag("--no-legend", opt->NoLegend, "--color-by without the colour legend");
  cmd->add_option("--background", opt->Background, "Background r g b in [0,1]")
    ->expected(3)
    ->check(slim::Range(0.0, 1.0));
  return [opt]() { return Run(*opt); };
}
