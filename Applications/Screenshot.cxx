// SPDX-License-Identifier: GPL-3.0-or-later
#include "Screenshot.h"

#ifdef OMTPARAM_HAVE_RENDERING
#include "vtkActor.h"
#include "vtkAxis.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextActor.h"
#include "vtkContextScene.h"
#include "vtkCoordinate.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkNumberedCheckerboardSource.h"
#include "vtkPNGWriter.h"
#include "vtkPlot.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkTable.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTexture.h"
#include "vtkTransform.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdlib>
#include <vector>
#endif

namespace omtparam_io
{

#ifdef OMTPARAM_HAVE_RENDERING
namespace
{
constexpr double DistortionRange[2] = { 0.0, 2.0 };

/// The surface with its points replaced by a 2-component point array (u, v, 0).
vtkSmartPointer<vtkPolyData> Flattened(vtkPolyData* surface, vtkDataArray* uv)
{
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    points->SetPoint(i, uv->GetComponent(i, 0), uv->GetComponent(i, 1), 0.0);
  }
  auto flat = vtkSmartPointer<vtkPolyData>::New();
  flat->ShallowCopy(surface);
  flat->SetPoints(points);
  return flat;
}

/// Per-face (2-D area share) / (3-D area share), as the AreaDistortion array.
std::vector<double> AreaRatios(vtkPolyData* surface, vtkDataArray* uv)
{
  std::vector<double> area2d, area3d;
  double total2d = 0.0, total3d = 0.0;
  auto it = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    double p[3][3], q[3][2];
    for (int k = 0; k < 3; ++k)
    {
      surface->GetPoint(ids[k], p[k]);
      q[k][0] = uv->GetComponent(ids[k], 0);
      q[k][1] = uv->GetComponent(ids[k], 1);
    }
    const double a[3] = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
    const double b[3] = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
    const double cross[3] = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
      a[0] * b[1] - a[1] * b[0] };
    area3d.push_back(
      0.5 * std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]));
    area2d.push_back(0.5 *
      ((q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[2][0] - q[0][0]) * (q[1][1] - q[0][1])));
    total3d += area3d.back();
    total2d += area2d.back();
  }
  std::vector<double> ratios(area2d.size(), 1.0);
  for (size_t f = 0; f < ratios.size(); ++f)
  {
    if (area3d[f] > 0.0 && total2d != 0.0)
    {
      ratios[f] = (area2d[f] / total2d) / (area3d[f] / total3d);
    }
  }
  return ratios;
}

vtkSmartPointer<vtkLookupTable> DistortionColors()
{
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetTableRange(DistortionRange[0], DistortionRange[1]);
  table->SetHueRange(0.667, 0.0); // blue (shrunk) .. red (enlarged), 1 in the middle
  table->Build();
  return table;
}

vtkSmartPointer<vtkRenderer> MakeRenderer(const double viewport[4], const char* title)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkTextActor> label;
  label->SetInput(title);
  label->GetTextProperty()->SetColor(0.0, 0.0, 0.0);
  label->GetTextProperty()->SetFontSize(18);
  // Normalized-viewport coordinates: display positions would all land in the
  // window's corner.
  label->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  label->SetPosition(0.02, 0.02);
  renderer->AddViewProp(label);
  return renderer;
}

/// A flat disk view coloured by a per-face area distortion.
vtkSmartPointer<vtkRenderer> DiskView(
  vtkPolyData* flat, const std::vector<double>& ratios, const double viewport[4], const char* title)
{
  vtkNew<vtkDoubleArray> colors;
  colors->SetName("ScreenshotAreaDistortion");
  for (double r : ratios)
  {
    colors->InsertNextValue(r);
  }
  auto colored = vtkSmartPointer<vtkPolyData>::New();
  colored->ShallowCopy(flat);
  colored->GetCellData()->AddArray(colors);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(colored);
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray(colors->GetName());
  mapper->SetLookupTable(DistortionColors());
  mapper->SetScalarRange(DistortionRange[0], DistortionRange[1]);
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  auto renderer = MakeRenderer(viewport, title);
  renderer->AddActor(actor);
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(mapper->GetLookupTable());
  bar->SetTitle("area ratio");
  bar->SetNumberOfLabels(5);
  bar->SetWidth(0.1);
  bar->SetPosition(0.88, 0.1);
  bar->GetTitleTextProperty()->SetColor(0, 0, 0);
  bar->GetLabelTextProperty()->SetColor(0, 0, 0);
  renderer->AddViewProp(bar);
  renderer->GetActiveCamera()->SetPosition(0, 0, 5);
  renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
  renderer->GetActiveCamera()->SetViewUp(0, 1, 0);
  renderer->ResetCamera(-1, 1, -1, 1, 0, 0);
  return renderer;
}

/// Histograms of the area distortions, like the paper's Fig. 8.
vtkSmartPointer<vtkRenderer> HistogramView(const std::vector<std::vector<double>>& series,
  const std::vector<std::string>& names, const double viewport[4])
{
  const int bins = 60;
  const double high = 3.0;
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> centers;
  centers->SetName("area ratio");
  table->AddColumn(centers);
  for (const auto& name : names)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name.c_str());
    table->AddColumn(column);
  }
  table->SetNumberOfRows(bins);
  for (int b = 0; b < bins; ++b)
  {
    table->SetValue(b, 0, (b + 0.5) * high / bins);
    for (size_t s = 0; s < series.size(); ++s)
    {
      table->SetValue(b, static_cast<vtkIdType>(s + 1), 0.0);
    }
  }
  for (size_t s = 0; s < series.size(); ++s)
  {
    std::vector<double> counts(bins, 0.0);
    for (double r : series[s])
    {
      const int b = static_cast<int>(std::floor(r / high * bins));
      counts[std::min(std::max(b, 0), bins - 1)] += 1.0;
    }
    for (int b = 0; b < bins; ++b)
    {
      // Share of the faces, so meshes of any size compare.
      table->SetValue(
        b, static_cast<vtkIdType>(s + 1), counts[b] / std::max<size_t>(1, series[s].size()));
    }
  }
  vtkNew<vtkChartXY> chart;
  const unsigned char palette[2][3] = { { 200, 80, 40 }, { 40, 90, 180 } };
  for (size_t s = 0; s < series.size(); ++s)
  {
    vtkPlot* plot = chart->AddPlot(vtkChart::BAR);
    plot->SetInputData(table, 0, static_cast<vtkIdType>(s + 1));
    plot->SetColor(palette[s % 2][0], palette[s % 2][1], palette[s % 2][2], 200);
  }
  chart->SetShowLegend(true);
  chart->SetTitle("area distortion per face");
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("(2-D area share) / (3-D area share)");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("share of faces");
  vtkNew<vtkContextScene> scene;
  scene->AddItem(chart);
  vtkNew<vtkContextActor> actor;
  actor->SetScene(scene);
  auto renderer = MakeRenderer(viewport, "");
  renderer->AddActor(actor);
  scene->SetRenderer(renderer);
  return renderer;
}
} // namespace
#endif

bool WriteScreenshot(vtkPolyData* surface, const std::string& path, std::string* error)
{
#ifdef OMTPARAM_HAVE_RENDERING
  // Debian's VTK renders through X only: without a display it would abort.
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    *error = "cannot write " + path + ": rendering needs a display (run under xvfb-run -a)";
    return false;
  }
  vtkDataArray* tcoords = surface->GetPointData()->GetTCoords();
  vtkDataArray* conformal = surface->GetPointData()->GetArray("ConformalTCoords");
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(tcoords ? 1400 : 700, tcoords ? 1100 : 600);

  // The 3-D surface: checkerboard through the map, or the boundary labels.
  const double surfaceViewport[4] = { 0.0, tcoords ? 0.5 : 0.0, tcoords ? 0.5 : 1.0, 1.0 };
  auto surfaceView =
    MakeRenderer(surfaceViewport, tcoords ? "surface, textured through the map" : "surface");
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  if (tcoords)
  {
    vtkNew<vtkNumberedCheckerboardSource> checkerboard;
    vtkNew<vtkTexture> texture;
    texture->SetInputConnection(checkerboard->GetOutputPort());
    texture->InterpolateOn();
    // The map lies in [-1, 1]^2, the texture in [0, 1]^2.
    vtkNew<vtkTransform> toUnitSquare;
    toUnitSquare->Translate(0.5, 0.5, 0.0);
    toUnitSquare->Scale(0.5, 0.5, 1.0);
    texture->SetTransform(toUnitSquare);
    actor->SetTexture(texture);
    mapper->ScalarVisibilityOff();
  }
  else if (vtkDataArray* loops = surface->GetPointData()->GetArray("BoundaryLoop"))
  {
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray(loops->GetName());
    mapper->SetScalarRange(-1.0, std::max(1.0, loops->GetRange()[1]));
    mapper->ScalarVisibilityOn();
  }
  surfaceView->AddActor(actor);
  surfaceView->ResetCamera();
  window->AddRenderer(surfaceView);

  if (tcoords)
  {
    // Conformal disk (top right), area-preserving disk (bottom left), histograms.
    vtkDataArray* conformalMap = conformal ? conformal : tcoords;
    const std::vector<double> conformalRatios = AreaRatios(surface, conformalMap);
    const double conformalViewport[4] = { 0.5, 0.5, 1.0, 1.0 };
    window->AddRenderer(DiskView(Flattened(surface, conformalMap), conformalRatios,
      conformalViewport, "conformal map (Ricci flow)"));
    std::vector<std::vector<double>> series{ conformalRatios };
    std::vector<std::string> names{ "conformal" };
    if (conformal)
    {
      const std::vector<double> ratios = AreaRatios(surface, tcoords);
      const double mapViewport[4] = { 0.0, 0.0, 0.5, 0.5 };
      window->AddRenderer(
        DiskView(Flattened(surface, tcoords), ratios, mapViewport, "area-preserving map (OMT)"));
      series.push_back(ratios);
      names.emplace_back("area-preserving");
    }
    const double chartViewport[4] = { 0.5, 0.0, 1.0, 0.5 };
    window->AddRenderer(HistogramView(series, names, chartViewport));
  }

  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    *error = "cannot write " + path;
    return false;
  }
  return true;
#else
  (void)surface;
  *error = "cannot write " + path + ": this build has no rendering (VTK::RenderingOpenGL2 missing)";
  return false;
#endif
}

} // namespace omtparam_io
