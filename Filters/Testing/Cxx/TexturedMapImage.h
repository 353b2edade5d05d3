// SPDX-License-Identifier: GPL-3.0-or-later
// Regression images of the textured area-preserving map, shared by the
// Image*.cxx tests (run by VTK's test driver, see CMakeLists.txt here): one
// render window, the 3-D surface textured with the numbered checkerboard on
// the left, the disk (the OutputFlattened mesh, same texture) on the right.
#ifndef TexturedMapImage_h
#define TexturedMapImage_h

#include "vtkNumberedCheckerboardSource.h"
#include "vtkOMTAreaPreserving.h"
#include "vtkRicciFlowCircleDomain.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkImageDifference.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTesting.h"
#include "vtkTexture.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLPolyDataReader.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

namespace omtparam_image_test
{
// vtkTesting's default threshold of the summed thresholded pixel error.
constexpr double Threshold = 10.0;

/** What one image test renders. */
struct TexturedMapCase
{
  double Direction[3]; // camera position relative to the surface's centre
  double ViewUp[3];
  double RotationDegrees = 0.0; // rotates the map before texturing (a wrong map)
};

/** The value after `name` on the command line, or nullptr. */
inline const char* Argument(int argc, char* argv[], const char* name)
{
  for (int i = 0; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], name) == 0)
    {
      return argv[i + 1];
    }
  }
  return nullptr;
}

inline bool Flag(int argc, char* argv[], const char* name)
{
  for (int i = 0; i < argc; ++i)
  {
    if (std::strcmp(argv[i], name) == 0)
    {
      return true;
    }
  }
  return false;
}

/**
 * The two textured views of `--mesh PATH` in `window`. Returns false (with a
 * message) when the mesh cannot be read or mapped.
 */
inline bool RenderTexturedMap(
  const char* path, const TexturedMapCase& view, vtkRenderWindow* window)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path);
  reader->Update();
  vtkPolyData* surface = reader->GetOutput();
  if (surface->GetNumberOfCells() == 0)
  {
    std::cerr << "cannot read " << path << "\n";
    return false;
  }
  vtkNew<vtkRicciFlowCircleDomain> conformal;
  conformal->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkOMTAreaPreserving> area;
  area->SetInputConnection(conformal->GetOutputPort());
  area->OutputFlattenedOn();
  area->Update();
  if (area->GetStatus() != vtkParameterizationFilter::StatusOk)
  {
    std::cerr << "OMT failed on " << path << ": " << area->GetStatusMessage() << "\n";
    return false;
  }

  // The flattened output has the input's point order: the 3-D surface is the
  // same mesh with the input's points.
  vtkNew<vtkPolyData> disk;
  disk->ShallowCopy(area->GetOutput());
  vtkNew<vtkPolyData> textured;
  textured->ShallowCopy(disk);
  textured->SetPoints(surface->GetPoints());

  // The checkerboard covers [0, 1]^2, the map the unit disk.
  vtkDataArray* tcoords = disk->GetPointData()->GetTCoords();
  const double angle = view.RotationDegrees * 3.14159265358979323846 / 180.0;
  vtkNew<vtkDoubleArray> unitSquare;
  unitSquare->SetName("TCoords01");
  unitSquare->SetNumberOfComponents(2);
  unitSquare->SetNumberOfTuples(tcoords->GetNumberOfTuples());
  for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
  {
    const double u = tcoords->GetComponent(i, 0);
    const double v = tcoords->GetComponent(i, 1);
    unitSquare->SetTypedComponent(i, 0, 0.5 * (std::cos(angle) * u - std::sin(angle) * v) + 0.5);
    unitSquare->SetTypedComponent(i, 1, 0.5 * (std::sin(angle) * u + std::cos(angle) * v) + 0.5);
  }
  for (vtkPolyData* mesh : { static_cast<vtkPolyData*>(disk), static_cast<vtkPolyData*>(textured) })
  {
    vtkNew<vtkPointData> pointData; // the meshes share the filter's arrays otherwise
    pointData->ShallowCopy(mesh->GetPointData());
    pointData->SetTCoords(unitSquare);
    mesh->GetPointData()->ShallowCopy(pointData);
  }

  vtkNew<vtkNumberedCheckerboardSource> checkerboard;
  vtkNew<vtkTexture> texture;
  texture->SetInputConnection(checkerboard->GetOutputPort());
  texture->InterpolateOn();

  window->SetSize(600, 300);
  window->SetMultiSamples(0);
  for (int side = 0; side < 2; ++side)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(side == 0 ? textured.GetPointer() : disk.GetPointer());
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->SetTexture(texture);
    actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(0.5 * side, 0.0, 0.5 * side + 0.5, 1.0);
    renderer->SetBackground(0.32, 0.34, 0.43);
    renderer->AddActor(actor);
    window->AddRenderer(renderer);
    vtkCamera* camera = renderer->GetActiveCamera();
    if (side == 0)
    {
      double bounds[6];
      textured->GetBounds(bounds);
      const double center[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
        0.5 * (bounds[4] + bounds[5]) };
      camera->SetFocalPoint(center);
      camera->SetPosition(center[0] + view.Direction[0], center[1] + view.Direction[1],
        center[2] + view.Direction[2]);
      camera->SetViewUp(view.ViewUp);
      renderer->ResetCamera();
    }
    else
    {
      // Straight down on the unit disk, +v up.
      camera->SetFocalPoint(0.0, 0.0, 0.0);
      camera->SetPosition(0.0, 0.0, 5.0);
      camera->SetViewUp(0.0, 1.0, 0.0);
      camera->ParallelProjectionOn();
      camera->SetParallelScale(1.05);
      renderer->ResetCameraClippingRange();
    }
  }
  window->Render();
  return true;
}

/**
 * A regression-image test: renders `--mesh PATH` and compares the window with
 * the baseline given by the test driver (-V). With --skip-if-missing a mesh
 * that is not there skips the test (VTK_SKIP_RETURN_CODE) and says so.
 */
inline int TexturedMapRegressionTest(int argc, char* argv[], const TexturedMapCase& view)
{
  const char* path = Argument(argc, argv, "--mesh");
  if (!path)
  {
    std::cerr << "usage: " << argv[0] << " --mesh MESH.vtp [--skip-if-missing] -V BASELINE.png\n";
    return EXIT_FAILURE;
  }
  if (Flag(argc, argv, "--skip-if-missing") && !std::ifstream(path).good())
  {
    std::cout << "skipped: " << path << " is not there (the shared meshes folder is absent)\n";
    return VTK_SKIP_RETURN_CODE;
  }
  vtkNew<vtkRenderWindow> window;
  if (!RenderTexturedMap(path, view, window))
  {
    return EXIT_FAILURE;
  }
  const int result = vtkRegressionTestImageThreshold(window, Threshold);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    vtkNew<vtkRenderWindowInteractor> interactor;
    interactor->SetRenderWindow(window);
    interactor->Start();
  }
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}

/**
 * The proof that the comparison catches a wrong map: renders `--mesh PATH`
 * with the map rotated by view.RotationDegrees and succeeds only when its
 * thresholded error against `--baseline PNG` (the correct map's image)
 * exceeds the threshold of the regression tests.
 */
inline int TexturedMapMustDiffer(int argc, char* argv[], const TexturedMapCase& view)
{
  const char* path = Argument(argc, argv, "--mesh");
  const char* baselinePath = Argument(argc, argv, "--baseline");
  if (!path || !baselinePath)
  {
    std::cerr << "usage: " << argv[0] << " --mesh MESH.vtp --baseline BASELINE.png\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkPNGReader> baseline;
  if (!baseline->CanReadFile(baselinePath))
  {
    std::cerr << "cannot read the baseline " << baselinePath << "\n";
    return EXIT_FAILURE;
  }
  baseline->SetFileName(baselinePath);
  baseline->Update();
  vtkNew<vtkRenderWindow> window;
  if (!RenderTexturedMap(path, view, window))
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->SetInputBufferTypeToRGB();
  capture->ReadFrontBufferOff();
  capture->Update();
  int captured[3], expected[3];
  capture->GetOutput()->GetDimensions(captured);
  baseline->GetOutput()->GetDimensions(expected);
  if (captured[0] != expected[0] || captured[1] != expected[1])
  {
    std::cerr << "the baseline is " << expected[0] << " x " << expected[1] << ", the window "
              << captured[0] << " x " << captured[1] << "\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkImageDifference> difference;
  difference->SetInputConnection(capture->GetOutputPort());
  difference->SetImageConnection(baseline->GetOutputPort());
  difference->Update();
  const double error = difference->GetThresholdedError();
  std::cout << "map rotated by " << view.RotationDegrees << " degrees: thresholded error " << error
            << " (the regression tests fail above " << Threshold << ")\n";
  return error > Threshold ? EXIT_SUCCESS : EXIT_FAILURE;
}
} // namespace omtparam_image_test

#endif
