// SPDX-License-Identifier: GPL-3.0-or-later
#include "Screenshot.h"

#ifdef OMTPARAM_HAVE_RENDERING
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"
#endif

namespace omtparam_io
{

#ifdef OMTPARAM_HAVE_RENDERING
namespace
{
/// A renderer showing `surface` coloured by the named cell or point array.
vtkSmartPointer<vtkRenderer> MakeView(vtkPolyData* surface, const char* title, double viewport[4])
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  if (vtkDataArray* area = surface->GetCellData()->GetArray("AreaDistortion"))
  {
    mapper->SetScalarModeToUseCellFieldData();
    mapper->SelectColorArray(area->GetName());
    mapper->SetScalarRange(0.0, 2.0);
    mapper->ScalarVisibilityOn();
  }
  else if (vtkDataArray* loops = surface->GetPointData()->GetArray("BoundaryLoop"))
  {
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray(loops->GetName());
    double range[2];
    loops->GetRange(range);
    mapper->SetScalarRange(-1.0, range[1] > 0 ? range[1] : 1.0);
    mapper->ScalarVisibilityOn();
  }
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetEdgeVisibility(surface->GetNumberOfCells() < 20000);
  actor->GetProperty()->SetEdgeColor(0.2, 0.2, 0.2);

  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetViewport(viewport);
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(actor);
  vtkNew<vtkTextActor> label;
  label->SetInput(title);
  label->GetTextProperty()->SetColor(0.0, 0.0, 0.0);
  label->GetTextProperty()->SetFontSize(18);
  label->SetDisplayPosition(10, 10);
  renderer->AddViewProp(label);
  renderer->ResetCamera();
  return renderer;
}
} // namespace
#endif

bool WriteScreenshot(vtkPolyData* surface, const std::string& path, std::string* error)
{
#ifdef OMTPARAM_HAVE_RENDERING
  vtkDataArray* tcoords = surface->GetPointData()->GetTCoords();
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(tcoords ? 1200 : 700, 600);
  double left[4] = { 0.0, 0.0, tcoords ? 0.5 : 1.0, 1.0 };
  window->AddRenderer(MakeView(surface, "surface", left));
  vtkNew<vtkPolyData> flat;
  if (tcoords)
  {
    vtkNew<vtkPoints> points;
    points->SetNumberOfPoints(surface->GetNumberOfPoints());
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
    {
      const double* uv = tcoords->GetTuple2(i);
      points->SetPoint(i, uv[0], uv[1], 0.0);
    }
    flat->ShallowCopy(surface);
    flat->SetPoints(points);
    double right[4] = { 0.5, 0.0, 1.0, 1.0 };
    auto view = MakeView(flat, "parameterization", right);
    view->GetActiveCamera()->SetPosition(0, 0, 5);
    view->GetActiveCamera()->SetFocalPoint(0, 0, 0);
    view->GetActiveCamera()->SetViewUp(0, 1, 0);
    view->ResetCamera();
    window->AddRenderer(view);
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
