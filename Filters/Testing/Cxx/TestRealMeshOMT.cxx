// SPDX-License-Identifier: GPL-3.0-or-later
// Both stages through the VTK filters on every real poly-annulus in
// ../shared/data/meshes, against issue 4's targets: the transport converges to
// the tolerance in at most 50 Newton steps, no inverted face, per-face area
// ratio std <= 0.04, max <= 2.0, at least 95 % of the faces within +-10 %,
// and hole outlines without spikes.
#include "RealMeshFixture.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkOMTAreaPreserving.h"
#include "vtkPointData.h"
#include "vtkRicciFlowCircleDomain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace
{
using omtparam_testing::FieldValue;

class RealMeshOMT : public ::testing::TestWithParam<std::string>
{
};

TEST_P(RealMeshOMT, MeetsTheAreaTargets)
{
  const std::string name = GetParam();
  if (!omtparam_testing::SharedMeshPresent(name))
  {
    GTEST_SKIP();
  }
  auto surface = omtparam_testing::ReadSharedMesh(name);
  ASSERT_TRUE(surface);

  vtkNew<vtkRicciFlowCircleDomain> conformal;
  conformal->GlobalWarningDisplayOff();
  conformal->SetInputData(surface);
  vtkNew<vtkOMTAreaPreserving> area;
  area->SetInputConnection(conformal->GetOutputPort());
  area->Update();
  vtkPolyData* output = area->GetOutput();

  std::ostringstream figures;
  const bool ok = area->GetStatus() == vtkParameterizationFilter::StatusOk;
  figures << "status " << area->GetStatus() << " " << area->GetStatusMessage() << "; Newton steps "
          << FieldValue(output, "OMTIterations") << ", residual "
          << FieldValue(output, "OMTMaxRelativeAreaError") << ", inverted "
          << FieldValue(output, "InvertedFaces") << ", inverted holes "
          << FieldValue(output, "InvertedHoles") << ", std " << FieldValue(output, "AreaRatioStd")
          << ", max " << FieldValue(output, "AreaRatioMax") << ", within 10% "
          << FieldValue(output, "AreaRatioWithin10Percent") << ", hole vertices turning > 90 deg "
          << FieldValue(output, "HoleOutlineSharpTurnFraction") << " (largest "
          << FieldValue(output, "HoleOutlineLargestTurn") << "), "
          << FieldValue(output, "OMTSeconds") << " s";
  std::cout << name << ": " << figures.str() << "\n";
  ASSERT_TRUE(ok) << area->GetStatusMessage();
  EXPECT_LE(FieldValue(output, "OMTIterations"), 50);
  EXPECT_LE(FieldValue(output, "OMTMaxRelativeAreaError"), area->GetTolerance());
  EXPECT_EQ(FieldValue(output, "InvertedFaces"), 0.0);
  EXPECT_EQ(FieldValue(output, "InvertedHoles"), 0.0);
  EXPECT_LE(FieldValue(output, "AreaRatioStd"), 0.04);
  EXPECT_LE(FieldValue(output, "AreaRatioMax"), 2.0);
  EXPECT_GE(FieldValue(output, "AreaRatioWithin10Percent"), 0.95);
  // Hole outlines without spikes: before the loop smoothness term of the
  // refinement 27-62 % of the hole vertices turned by more than 90 degrees
  // on lion_face_5holes, amoeba_annulus and colon_descending (its hole is
  // raised to the area floor), 0-4.6 % with it.
  EXPECT_LE(FieldValue(output, "HoleOutlineSharpTurnFraction"), 0.1);
  // The conformal map is kept, the area-preserving one is the active TCoords.
  EXPECT_TRUE(output->GetPointData()->GetArray("ConformalTCoords"));
  ASSERT_TRUE(output->GetPointData()->GetTCoords());
  EXPECT_STREQ(output->GetPointData()->GetTCoords()->GetName(), "TCoords");
}

INSTANTIATE_TEST_SUITE_P(SharedMeshes, RealMeshOMT,
  ::testing::ValuesIn(omtparam_testing::GoodSharedMeshNames()), omtparam_testing::MeshTestName);
} // namespace
