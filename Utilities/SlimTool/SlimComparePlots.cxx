// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// `slim compare`: the plots of one model, drawn by VTK's charts (vtkChartXY in a
// vtkContextView) in the tool's offscreen window (EGL when headless) and written as PNG.
#include "SlimCompare.h"
#include "SlimScene.h"

#include "vtkAxis.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkPlotPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"

#include <algorithm>
#include <functional>

namespace slim
{
namespace compare
{
namespace
{
struct Series
{
  std::string Name;
  std::vector<const Row*> Rows;
  unsigned char Color[3];
  bool Line;
};

std::vector<Series> SeriesOf(const ModelReport& report)
{
  std::vector<Series> series = { { "marching cubes", {}, { 200, 60, 40 }, true },
    { "SLIM mapper (tree)", {}, { 30, 90, 200 }, false },
    { "decimated to the tree's bytes", {}, { 40, 150, 60 }, false },
    { "source mesh", {}, { 120, 120, 120 }, false } };
  for (const Row& row : report.Rows)
  {
    const int k = row.Kind == "marching cubes" ? 0
      : row.Kind == "slim"                     ? 1
      : row.Kind == "decimated"                ? 2
                                               : 3;
    series[k].Rows.push_back(&row);
  }
  return series;
}

bool WritePlot(const ModelReport& report,
  const std::string& path,
  const std::string& backend,
  const std::string& title,
  const std::string& yTitle,
  bool logY,
  const std::function<double(const Row&)>& value,
  std::string& why)
{
  bench::BenchOptions windowOptions;
  windowOptions.Backend = backend;
  const int size[2] = { 640, 420 };
  vtkSmartPointer<vtkRenderWindow> win = bench::MakeWindow(windowOptions, size, why);
  if (!win)
  {
    return false;
  }
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(win);
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(report.Name + ": " + title);
  chart->GetTitleProperties()->SetFontSize(14);
  chart->SetShowLegend(true);
  // Error and frame rate fall with the bytes, time to the first image rises: the legend
  // goes in the corner the data leave free.
  chart->GetLegend()->SetHorizontalAlignment(
    title.find("first image") != std::string::npos ? vtkChartLegend::LEFT : vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  vtkAxis* x = chart->GetAxis(vtkAxis::BOTTOM);
  x->SetTitle("bytes in memory (log)");
  x->SetLogScale(true);
  vtkAxis* y = chart->GetAxis(vtkAxis::LEFT);
  y->SetTitle(yTitle + (logY ? " (log)" : ""));
  y->SetLogScale(logY);
  int plotted = 0;
  double range[2][2] = { { 1e300, -1e300 }, { 1e300, -1e300 } }; // x, y
  for (const Series& s : SeriesOf(report))
  {
    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> xs, ys;
    xs->SetName("bytes");
    ys->SetName(s.Name.c_str());
    for (const Row* row : s.Rows)
    {
      const double v = value(*row);
      if (std::isfinite(v) && (!logY || v > 0) && row->Bytes > 0)
      {
        xs->InsertNextValue(row->Bytes);
        ys->InsertNextValue(v);
        range[0][0] = std::min(range[0][0], row->Bytes);
        range[0][1] = std::max(range[0][1], row->Bytes);
        range[1][0] = std::min(range[1][0], v);
        range[1][1] = std::max(range[1][1], v);
      }
    }
    if (xs->GetNumberOfTuples() == 0)
    {
      continue;
    }
    table->AddColumn(xs);
    table->AddColumn(ys);
    const bool line = s.Line && xs->GetNumberOfTuples() > 1;
    vtkPlot* plot = chart->AddPlot(line ? vtkChart::LINE : vtkChart::POINTS);
    plot->SetInputData(table, 0, 1);
    plot->SetColor(s.Color[0], s.Color[1], s.Color[2], 255);
    plot->SetWidth(line ? 2.0f : 1.0f);
    if (auto* points = vtkPlotPoints::SafeDownCast(plot))
    {
      points->SetMarkerStyle(line ? vtkPlotPoints::CIRCLE : vtkPlotPoints::DIAMOND);
      points->SetMarkerSize(line ? 8 : 14);
    }
    ++plotted;
  }
  if (plotted == 0)
  {
    why = path + ": nothing to plot";
    return false;
  }
  // Fixed ranges with a margin (a factor 1.3 either side on a log axis), so that no
  // point sits on the frame.
  x->SetBehavior(vtkAxis::FIXED);
  x->SetUnscaledRange(range[0][0] / 1.3, range[0][1] * 1.3);
  y->SetBehavior(vtkAxis::FIXED);
  if (logY)
  {
    y->SetUnscaledRange(range[1][0] / 1.3, range[1][1] * 1.3);
  }
  else
  {
    const double pad = 0.05 * (range[1][1] - range[1][0]) + 1e-12;
    y->SetUnscaledRange(range[1][0] - pad, range[1][1] + pad);
  }
  // The first frame lays the chart out (axes, legend), the second draws it.
  win->Render();
  win->Render();
  return WritePng(GrabFrame(win), path, why);
}
}

bool WritePlots(const ModelReport& report,
  const std::string& dir,
  const std::string& backend,
  std::vector<std::string>& written,
  std::string& why)
{
  struct Plot
  {
    const char* File;
    const char* Title;
    const char* Y;
    bool LogY;
    std::function<double(const Row&)> Value;
  };
  // The geometric error: the distance to the source mesh when there is one (the truth),
  // else the depth error against the reference.
  const bool mesh = report.HasMesh;
  const Plot plots[] = {
    { "error-vs-bytes",
      mesh ? "q99 distance to the source mesh against bytes" : "q99 depth error against bytes",
      mesh ? "q99 distance to the source mesh, % of the diagonal"
           : "q99 depth error, % of the diagonal",
      true,
      [mesh](const Row& r) { return 100.0 * (mesh ? r.DistanceQ99 : r.Errors.DepthQ99); } },
    { "fps-vs-bytes",
      "frames per second against bytes",
      "frames per second (median)",
      true,
      [](const Row& r) { return r.Fps; } },
    { "first-image",
      "time to the first image",
      "seconds to the first image",
      true,
      [](const Row& r) { return r.FirstImageSeconds(); } },
  };
  for (const Plot& p : plots)
  {
    const std::string file = report.Name + "-" + p.File + ".png";
    if (!WritePlot(report, dir + "/" + file, backend, p.Title, p.Y, p.LogY, p.Value, why))
    {
      return false;
    }
    written.push_back(file);
  }
  return true;
}
}
}
