// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 1 through the VTK filter on every real poly-annulus in
// ../shared/data/meshes: converges, every loop round, the exterior loop on the
// unit circle, every texture coordinate in the closed unit disk, no inverted face.
#include "RealMeshFixture.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRicciFlowCircleDomain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

namespace
{
using omtparam_testing::FieldValue;

/// Known defects of stage 1 that are not fixed yet, with the reason; these
/// meshes are reported as skipped, never as passing.
const std::map<std::string, std::string>& KnownDefects()
{
  // Empty since colon_rectosigmoid's tip is laid out at the origin
  // (RicciFlowResult::CentreVertex): no real mesh collapses a face any more.
  static const std::map<std::string, std::string> defects = {};
  return defects;
}

class RealMeshRicciFlow : public ::testing::TestWithParam<std::string>
{
};

TEST_P(RealMeshRicciFlow, ConvergesRoundAndNotInverted)
{
  const std::string name = GetParam();
  if (!omtparam_testing::SharedMeshPresent(name))
  {
    GTEST_SKIP();
  }
  auto surface = omtparam_testing::ReadSharedMesh(name);
  ASSERT_TRUE(surface);

  vtkNew<vtkRicciFlowCircleDomain> filter;
  filter->GlobalWarningDisplayOff();
  filter->SetInputData(surface);
  filter->Update();
  ASSERT_EQ(filter->GetStatus(), vtkParameterizationFilter::StatusOk) << filter->GetStatusMessage();
  vtkPolyData* output = filter->GetOutput();
  EXPECT_LE(FieldValue(output, "RicciFlowCurvatureError"), filter->GetCurvatureTolerance());
  EXPECT_LE(FieldValue(output, "RicciFlowRoundness"), filter->GetRoundnessTolerance());

  vtkDataArray* tcoords = output->GetPointData()->GetTCoords();
  auto* labels = vtkIntArray::SafeDownCast(output->GetPointData()->GetArray("BoundaryLoop"));
  ASSERT_TRUE(tcoords && labels);
  int outside = 0, offCircle = 0;
  for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
  {
    const double r = std::hypot(tcoords->GetComponent(i, 0), tcoords->GetComponent(i, 1));
    outside += r > 1.0 + 1e-12 ? 1 : 0;
    offCircle += (labels->GetValue(i) == 0 && std::abs(r - 1.0) > 1e-9) ? 1 : 0;
  }
  EXPECT_EQ(outside, 0) << "texture coordinates outside the closed unit disk";
  EXPECT_EQ(offCircle, 0) << "exterior-loop points off the unit circle";

  const double inverted = FieldValue(output, "RicciFlowCollapsedFaces");
  const auto known = KnownDefects().find(name);
  if (known != KnownDefects().end() && inverted > 0)
  {
    GTEST_SKIP() << "known defect, not fixed yet: " << known->second << " (" << inverted
                 << " collapsed faces)";
  }
  EXPECT_EQ(inverted, 0.0);
  // Only the long tube closed at one end needs its tip at the origin.
  EXPECT_EQ(FieldValue(output, "RicciFlowCentrePoint") >= 0.0,
    name == "colon_rectosigmoid_gca00060.vtp");
  std::cout << name << ": " << FieldValue(output, "RicciFlowIterations") << " Newton steps, "
            << FieldValue(output, "RicciFlowSeconds") << " s\n";
}

INSTANTIATE_TEST_SUITE_P(SharedMeshes, RealMeshRicciFlow,
  ::testing::ValuesIn(omtparam_testing::GoodSharedMeshNames()), omtparam_testing::MeshTestName);
} // namespace
