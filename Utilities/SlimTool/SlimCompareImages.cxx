// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim compare`: cameras, surface images of the mapper and of meshes, per-pixel errors
// against the reference, the pictures (shaded, depth error, montages) and their PNG files.
//
// A mesh's surface image comes from two frames: the shaded one (colour, and the depth
// buffer unprojected through the camera's composite projection to world positions) and
// one with the vertex normals as colours, (n + 1) / 2 interpolated across each triangle
// with no lighting: the normals vtkPolyDataMapper shades with, to 8 bits (0.2 degree).
#include "SlimCompare.h"
#include "SlimScene.h"

#include "vtkSLIMMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStdString.h"
#include "vtkTextProperty.h"
#include "vtkTextRenderer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace slim
{
namespace compare
{
namespace
{
void Normalize(float n[3])
{
  const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len > 0)
  {
    n[0] /= len;
    n[1] /= len;
    n[2] /= len;
  }
}

std::vector<unsigned char> FrameRgb(vtkRenderWindow* win)
{
  vtkSmartPointer<vtkImageData> frame = GrabFrame(win);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(frame->GetPointData()->GetScalars());
  if (!rgb)
  {
    return {};
  }
  return std::vector<unsigned char>(
    rgb->GetPointer(0), rgb->GetPointer(0) + rgb->GetNumberOfValues());
}

SurfaceImage Empty(int w, int h)
{
  SurfaceImage image;
  image.Width = w;
  image.Height = h;
  const size_t n = static_cast<size_t>(w) * h;
  image.Depth.assign(n, NAN);
  image.Position.assign(3 * n, 0.f);
  image.Normal.assign(3 * n, 0.f);
  image.Rgb.assign(3 * n, 0);
  return image;
}
}

std::vector<vtkSmartPointer<vtkCamera>> MakeCameras(const double bounds[6], int views)
{
  const double c[3] = {
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])
  };
  const double dx = bounds[1] - bounds[0], dy = bounds[3] - bounds[2], dz = bounds[5] - bounds[4];
  const double r = 0.5 * std::sqrt(dx * dx + dy * dy + dz * dz);
  std::vector<vtkSmartPointer<vtkCamera>> cameras;
  const double angle = 30.0;
  const double distance = 1.02 * r / std::sin(0.5 * angle * bench::Pi / 180.0);
  const double elevation = 20.0 * bench::Pi / 180.0;
  for (int k = 0; k < views; ++k)
  {
    const double a = (30.0 + 360.0 * k / views) * bench::Pi / 180.0;
    const double d[3] = {
      std::sin(a) * std::cos(elevation), std::sin(elevation), std::cos(a) * std::cos(elevation)
    };
    auto camera = vtkSmartPointer<vtkCamera>::New();
    camera->SetViewAngle(angle);
    camera->SetFocalPoint(c);
    camera->SetPosition(c[0] + distance * d[0], c[1] + distance * d[1], c[2] + distance * d[2]);
    camera->SetViewUp(0, 1, 0);
    camera->OrthogonalizeViewUp();
    camera->SetClippingRange(std::max(distance - 1.05 * r, 1e-3 * r), distance + 1.05 * r);
    cameras.push_back(camera);
  }
  return cameras;
}

vtkSmartPointer<vtkCamera> ZoomedCamera(vtkCamera* camera, const double point[3], double zoom)
{
  auto zoomed = vtkSmartPointer<vtkCamera>::New();
  zoomed->DeepCopy(camera);
  const double* eye = camera->GetPosition();
  const double* focal = camera->GetFocalPoint();
  const double dir[3] = { focal[0] - eye[0], focal[1] - eye[1], focal[2] - eye[2] };
  const double len = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  const double far = camera->GetClippingRange()[1];
  // The same direction, the point at the focal distance; clipping as before around it.
  const double toPoint = std::sqrt((point[0] - eye[0]) * (point[0] - eye[0]) +
    (point[1] - eye[1]) * (point[1] - eye[1]) + (point[2] - eye[2]) * (point[2] - eye[2]));
  zoomed->SetFocalPoint(point);
  zoomed->SetPosition(point[0] - dir[0] / len * toPoint,
    point[1] - dir[1] / len * toPoint,
    point[2] - dir[2] / len * toPoint);
  zoomed->SetViewAngle(camera->GetViewAngle() / zoom);
  zoomed->SetClippingRange(camera->GetClippingRange()[0], far);
  return zoomed;
}

SurfaceImage GrabSlim(vtkRenderWindow* win, vtkSLIMMapper* slim)
{
  const int w = win->GetSize()[0], h = win->GetSize()[1];
  SurfaceImage image = Empty(w, h);
  vtkNew<vtkImageData> buffers;
  if (!slim->GetSurfaceBuffers(buffers) || buffers->GetDimensions()[0] != w ||
    buffers->GetDimensions()[1] != h)
  {
    return image;
  }
  auto* depth = vtkFloatArray::SafeDownCast(buffers->GetPointData()->GetArray("Depth"));
  auto* position = vtkFloatArray::SafeDownCast(buffers->GetPointData()->GetArray("Position"));
  auto* normal = vtkFloatArray::SafeDownCast(buffers->GetPointData()->GetArray("Normal"));
  if (!depth || !position || !normal)
  {
    return image;
  }
  const size_t n = static_cast<size_t>(w) * h;
  std::copy(depth->GetPointer(0), depth->GetPointer(0) + n, image.Depth.begin());
  std::copy(position->GetPointer(0), position->GetPointer(0) + 3 * n, image.Position.begin());
  std::copy(normal->GetPointer(0), normal->GetPointer(0) + 3 * n, image.Normal.begin());
  std::vector<unsigned char> rgb = FrameRgb(win);
  if (rgb.size() == 3 * n)
  {
    image.Rgb = std::move(rgb);
  }
  return image;
}

vtkSmartPointer<vtkActor> NewNormalActor(vtkPolyData* mesh)
{
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("NormalColors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double n[3] = { 0, 0, 1 };
    if (normals)
    {
      normals->GetTuple(i, n);
    }
    for (int c = 0; c < 3; ++c)
    {
      colors->SetValue(3 * i + c,
        static_cast<unsigned char>(std::lround(std::clamp(0.5 * (n[c] + 1.0), 0.0, 1.0) * 255)));
    }
  }
  vtkNew<vtkPolyData> colored;
  colored->ShallowCopy(mesh);
  colored->GetPointData()->SetScalars(colors);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(colored);
  mapper->ScalarVisibilityOn();
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUsePointData();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  return actor;
}

SurfaceImage GrabMesh(vtkRenderWindow* win,
  vtkRenderer* renderer,
  vtkActor* shaded,
  vtkActor* normals)
{
  const int w = win->GetSize()[0], h = win->GetSize()[1];
  SurfaceImage image = Empty(w, h);
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<unsigned char> rgb = FrameRgb(win);
  std::vector<float> z(n);
  if (rgb.size() != 3 * n || win->GetZbufferData(0, 0, w - 1, h - 1, z.data()) == 0)
  {
    return image;
  }
  image.Rgb = std::move(rgb);
  shaded->VisibilityOff();
  renderer->AddActor(normals);
  win->Render();
  std::vector<unsigned char> coded = FrameRgb(win);
  renderer->RemoveActor(normals);
  shaded->VisibilityOn();
  if (coded.size() != 3 * n)
  {
    return image;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> inverse;
  inverse->DeepCopy(camera->GetCompositeProjectionTransformMatrix(double(w) / h, -1, 1));
  inverse->Invert();
  const double* eye = camera->GetPosition();
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const size_t i = static_cast<size_t>(y) * w + x;
      if (!(z[i] < 1.0f))
      {
        continue;
      }
      const double ndc[4] = {
        2.0 * (x + 0.5) / w - 1.0, 2.0 * (y + 0.5) / h - 1.0, 2.0 * z[i] - 1.0, 1.0
      };
      double p[4];
      inverse->MultiplyPoint(ndc, p);
      float* pos = &image.Position[3 * i];
      for (int c = 0; c < 3; ++c)
      {
        pos[c] = static_cast<float>(p[c] / p[3]);
      }
      const double ray[3] = { pos[0] - eye[0], pos[1] - eye[1], pos[2] - eye[2] };
      image.Depth[i] =
        static_cast<float>(std::sqrt(ray[0] * ray[0] + ray[1] * ray[1] + ray[2] * ray[2]));
      float* nrm = &image.Normal[3 * i];
      for (int c = 0; c < 3; ++c)
      {
        nrm[c] = coded[3 * i + c] / 255.0f * 2.0f - 1.0f;
      }
      Normalize(nrm);
      if (nrm[0] * ray[0] + nrm[1] * ray[1] + nrm[2] * ray[2] > 0)
      {
        for (int c = 0; c < 3; ++c)
        {
          nrm[c] = -nrm[c];
        }
      }
    }
  }
  return image;
}

SurfaceImage Downsample(const SurfaceImage& big, int factor)
{
  const int w = big.Width / factor, h = big.Height / factor;
  SurfaceImage out = Empty(w, h);
  const int samples = factor * factor;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const size_t o = static_cast<size_t>(y) * w + x;
      double depth = 0, pos[3] = { 0, 0, 0 }, rgb[3] = { 0, 0, 0 };
      float nrm[3] = { 0, 0, 0 };
      int covered = 0;
      for (int j = 0; j < factor; ++j)
      {
        for (int i = 0; i < factor; ++i)
        {
          const size_t k =
            (static_cast<size_t>(y) * factor + j) * big.Width + static_cast<size_t>(x) * factor + i;
          for (int c = 0; c < 3; ++c)
          {
            rgb[c] += big.Rgb[3 * k + c];
          }
          if (!big.Covered(k))
          {
            continue;
          }
          ++covered;
          depth += big.Depth[k];
          for (int c = 0; c < 3; ++c)
          {
            pos[c] += big.Position[3 * k + c];
            nrm[c] += big.Normal[3 * k + c];
          }
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        out.Rgb[3 * o + c] = static_cast<unsigned char>(std::lround(rgb[c] / samples));
      }
      if (covered != samples)
      {
        continue;
      }
      out.Depth[o] = static_cast<float>(depth / samples);
      Normalize(nrm);
      for (int c = 0; c < 3; ++c)
      {
        out.Position[3 * o + c] = static_cast<float>(pos[c] / samples);
        out.Normal[3 * o + c] = nrm[c];
      }
    }
  }
  return out;
}

double Quantile(const std::vector<double>& sorted, double q)
{
  if (sorted.empty())
  {
    return NAN;
  }
  const double at = q * (sorted.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(at));
  const size_t j = std::min(i + 1, sorted.size() - 1);
  return sorted[i] + (at - i) * (sorted[j] - sorted[i]);
}

namespace
{
void Summarize(PixelErrors& e)
{
  std::sort(e.Depths.begin(), e.Depths.end());
  std::sort(e.Angles.begin(), e.Angles.end());
  e.DepthMedian = Quantile(e.Depths, 0.5);
  e.DepthQ99 = Quantile(e.Depths, 0.99);
  e.NormalMedian = Quantile(e.Angles, 0.5);
  e.NormalQ99 = Quantile(e.Angles, 0.99);
  e.CoverageMismatch = e.Either ? double(e.Mismatched) / double(e.Either) : NAN;
}
}

namespace
{
/// Whether the reference is smooth at pixel (x, y): it and its four neighbours covered,
/// and no depth jump across it in x or y (a jump: the second difference of the depth is
/// over half the sum of the two first differences, and over 1e-4 of the diagonal).
bool Smooth(const SurfaceImage& r, int x, int y, double diagonal)
{
  if (x < 1 || y < 1 || x >= r.Width - 1 || y >= r.Height - 1)
  {
    return false;
  }
  const size_t i = static_cast<size_t>(y) * r.Width + x;
  const size_t neighbours[2][2] = { { i - 1, i + 1 }, { i - r.Width, i + r.Width } };
  for (const auto& pair : neighbours)
  {
    if (!r.Covered(i) || !r.Covered(pair[0]) || !r.Covered(pair[1]))
    {
      return false;
    }
    const double a = r.Depth[pair[0]] - r.Depth[i], b = r.Depth[pair[1]] - r.Depth[i];
    if (std::abs(a + b) > 0.5 * (std::abs(a) + std::abs(b)) && std::abs(a + b) > 1e-4 * diagonal)
    {
      return false;
    }
  }
  return true;
}
}

PixelErrors CompareImages(const SurfaceImage& image, const SurfaceImage& reference, double diagonal)
{
  PixelErrors e;
  if (image.Width != reference.Width || image.Height != reference.Height)
  {
    return e;
  }
  for (int y = 0; y < image.Height; ++y)
  {
    for (int x = 0; x < image.Width; ++x)
    {
      const size_t i = static_cast<size_t>(y) * image.Width + x;
      const bool a = image.Covered(i), b = reference.Covered(i);
      e.Either += (a || b) ? 1 : 0;
      if (a != b)
      {
        ++e.Mismatched;
        continue;
      }
      if (!a || !Smooth(reference, x, y, diagonal))
      {
        continue;
      }
      e.Depths.push_back(std::abs(image.Depth[i] - reference.Depth[i]) / diagonal);
      const float* p = &image.Normal[3 * i];
      const float* q = &reference.Normal[3 * i];
      const double dot = std::clamp(double(p[0] * q[0] + p[1] * q[1] + p[2] * q[2]), -1.0, 1.0);
      e.Angles.push_back(std::acos(dot) * 180.0 / bench::Pi);
    }
  }
  Summarize(e);
  return e;
}

PixelErrors Pool(const std::vector<PixelErrors>& views)
{
  PixelErrors e;
  for (const PixelErrors& v : views)
  {
    e.Depths.insert(e.Depths.end(), v.Depths.begin(), v.Depths.end());
    e.Angles.insert(e.Angles.end(), v.Angles.begin(), v.Angles.end());
    e.Mismatched += v.Mismatched;
    e.Either += v.Either;
  }
  Summarize(e);
  return e;
}

Picture Shaded(const SurfaceImage& image)
{
  Picture p;
  p.Width = image.Width;
  p.Height = image.Height;
  p.Rgb = image.Rgb;
  p.Rgb.resize(3 * static_cast<size_t>(p.Width) * p.Height, 0);
  return p;
}

Picture DepthErrorPicture(const SurfaceImage& image,
  const SurfaceImage& reference,
  double diagonal,
  double scale)
{
  Picture p;
  p.Width = image.Width;
  p.Height = image.Height;
  const size_t n = static_cast<size_t>(p.Width) * p.Height;
  p.Rgb.assign(3 * n, 0);
  if (reference.Width != image.Width || reference.Height != image.Height)
  {
    return p;
  }
  static const std::array<std::array<double, 3>, 4> ramp = {
    { { 20, 20, 90 }, { 200, 40, 40 }, { 250, 220, 40 }, { 255, 255, 255 } }
  };
  for (size_t i = 0; i < n; ++i)
  {
    const bool a = image.Covered(i), b = reference.Covered(i);
    unsigned char* c = &p.Rgb[3 * i];
    if (a != b)
    {
      c[0] = 255;
      c[1] = 0;
      c[2] = 255;
      continue;
    }
    if (!a)
    {
      continue;
    }
    const double t =
      std::clamp(std::abs(image.Depth[i] - reference.Depth[i]) / diagonal / scale, 0.0, 1.0) * 3.0;
    const int k = std::min(2, static_cast<int>(t));
    const double f = t - k;
    for (int ch = 0; ch < 3; ++ch)
    {
      c[ch] = static_cast<unsigned char>(ramp[k][ch] + f * (ramp[k + 1][ch] - ramp[k][ch]));
    }
  }
  return p;
}

namespace
{
constexpr int CaptionHeight = 18;

/// `text` drawn in white at (x, y) (its lower left corner) into `canvas`.
void DrawText(Picture& canvas, const std::string& text, int x, int y)
{
  vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
  if (!renderer || text.empty())
  {
    return;
  }
  vtkNew<vtkTextProperty> property;
  property->SetFontSize(12);
  property->SetColor(1, 1, 1);
  property->SetJustificationToLeft();
  property->SetVerticalJustificationToBottom();
  vtkNew<vtkImageData> image;
  int dims[2] = { 0, 0 };
  if (!renderer->RenderString(property, vtkStdString(text), image, dims, 72))
  {
    return;
  }
  int extent[6];
  image->GetExtent(extent);
  for (int j = 0; j < dims[1] && j <= extent[3] - extent[2]; ++j)
  {
    for (int i = 0; i < dims[0] && i <= extent[1] - extent[0]; ++i)
    {
      const int cx = x + i, cy = y + j;
      if (cx < 0 || cy < 0 || cx >= canvas.Width || cy >= canvas.Height)
      {
        continue;
      }
      const auto* s =
        static_cast<unsigned char*>(image->GetScalarPointer(extent[0] + i, extent[2] + j, 0));
      const double alpha = s[3] / 255.0;
      unsigned char* d = &canvas.Rgb[3 * (static_cast<size_t>(cy) * canvas.Width + cx)];
      for (int c = 0; c < 3; ++c)
      {
        d[c] = static_cast<unsigned char>(d[c] * (1 - alpha) + s[c] * alpha);
      }
    }
  }
}
}

Picture Montage(const std::vector<Picture>& pictures,
  const std::vector<std::string>& captions,
  int columns)
{
  Picture m;
  if (pictures.empty())
  {
    return m;
  }
  const int w = pictures[0].Width, h = pictures[0].Height;
  const int count = static_cast<int>(pictures.size());
  columns = std::max(1, std::min(columns, count));
  const int rows = (count + columns - 1) / columns;
  const int cellH = h + CaptionHeight;
  m.Width = columns * w;
  m.Height = rows * cellH;
  m.Rgb.assign(3 * static_cast<size_t>(m.Width) * m.Height, 0);
  for (int k = 0; k < count; ++k)
  {
    const Picture& p = pictures[k];
    if (p.Width != w || p.Height != h || p.Rgb.size() != 3 * static_cast<size_t>(w) * h)
    {
      continue;
    }
    const int col = k % columns, row = k / columns;
    // Row 0 of the montage is its bottom: the first row of pictures goes at the top.
    const int y0 = (rows - 1 - row) * cellH;
    for (int y = 0; y < h; ++y)
    {
      std::copy(p.Rgb.begin() + 3 * static_cast<size_t>(y) * w,
        p.Rgb.begin() + 3 * (static_cast<size_t>(y) + 1) * w,
        m.Rgb.begin() +
          3 * ((static_cast<size_t>(y0) + y) * m.Width + static_cast<size_t>(col) * w));
    }
    if (k < static_cast<int>(captions.size()))
    {
      DrawText(m, captions[k], col * w + 4, y0 + h + 3);
    }
  }
  return m;
}

bool WritePng(vtkImageData* image, const std::string& path, std::string& why)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    why = path + ": cannot be written";
    return false;
  }
  return true;
}

bool WritePng(const Picture& picture, const std::string& path, std::string& why)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(picture.Width, picture.Height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::copy(
    picture.Rgb.begin(), picture.Rgb.end(), static_cast<unsigned char*>(image->GetScalarPointer()));
  return WritePng(image, path, why);
}

bool PickDetail(const SurfaceImage& reference, int margin, double point[3])
{
  const int w = reference.Width, h = reference.Height;
  if (2 * margin + 1 > std::min(w, h))
  {
    return false;
  }
  // Summed-area tables of coverage and normals: the covered windows of half-size
  // `margin`, and in each the spread of its normals, 1 - |mean normal|.
  const size_t W = static_cast<size_t>(w) + 1;
  std::vector<double> sums[4];
  for (auto& s : sums)
  {
    s.assign(W * (h + 1), 0.0);
  }
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const size_t i = static_cast<size_t>(y) * w + x;
      const bool covered = reference.Covered(i);
      const double v[4] = { covered ? 1.0 : 0.0,
        covered ? reference.Normal[3 * i] : 0.0,
        covered ? reference.Normal[3 * i + 1] : 0.0,
        covered ? reference.Normal[3 * i + 2] : 0.0 };
      for (int k = 0; k < 4; ++k)
      {
        sums[k][(y + 1) * W + x + 1] =
          v[k] + sums[k][y * W + x + 1] + sums[k][(y + 1) * W + x] - sums[k][y * W + x];
      }
    }
  }
  auto box = [&](int k, int x0, int y0, int x1, int y1) // inclusive pixel box
  {
    return sums[k][(y1 + 1) * W + x1 + 1] - sums[k][y0 * W + x1 + 1] - sums[k][(y1 + 1) * W + x0] +
      sums[k][y0 * W + x0];
  };
  const double area = double(2 * margin + 1) * (2 * margin + 1);
  double best = -1;
  size_t at = 0;
  for (int y = margin; y < h - margin; ++y)
  {
    for (int x = margin; x < w - margin; ++x)
    {
      if (box(0, x - margin, y - margin, x + margin, y + margin) < area)
      {
        continue;
      }
      const double nx = box(1, x - margin, y - margin, x + margin, y + margin) / area;
      const double ny = box(2, x - margin, y - margin, x + margin, y + margin) / area;
      const double nz = box(3, x - margin, y - margin, x + margin, y + margin) / area;
      const double spread = 1.0 - std::sqrt(nx * nx + ny * ny + nz * nz);
      if (spread > best)
      {
        best = spread;
        at = static_cast<size_t>(y) * w + x;
      }
    }
  }
  if (best < 0)
  {
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    point[c] = reference.Position[3 * at + c];
  }
  return true;
}
}
}
