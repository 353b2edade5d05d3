// SPDX-License-Identifier: GPL-3.0-or-later
// What the tests over the real meshes in ../shared/data/meshes share: finding
// and reading a mesh (saying so when the folder is absent, failing in CI,
// which always has it) and reading the filters' field statistics.
#ifndef OMTParam_RealMeshFixture_h
#define OMTParam_RealMeshFixture_h

#include "MeshFileIO.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace omtparam_testing
{

inline const std::string& SharedMeshesFolder()
{
  static const std::string folder = OMTPARAM_SHARED_MESHES_DIR;
  return folder;
}

/// True when `relativePath` exists in the shared folder; otherwise says the
/// folder is absent and records a failure when running in CI.
inline bool SharedMeshPresent(const std::string& relativePath)
{
  if (std::ifstream(SharedMeshesFolder() + "/" + relativePath))
  {
    return true;
  }
  std::cout << "shared meshes folder absent: " << SharedMeshesFolder()
            << " (tests on real meshes skipped)\n";
  const char* ci = std::getenv("CI");
  EXPECT_FALSE(ci && std::string(ci) == "true") << "CI must have the shared meshes";
  return false;
}

/// Reads a shared mesh; nullptr (with a test failure) when it cannot be read.
inline vtkSmartPointer<vtkPolyData> ReadSharedMesh(const std::string& relativePath)
{
  std::string error;
  auto surface = omtparam_io::ReadSurface(SharedMeshesFolder() + "/" + relativePath, &error);
  EXPECT_TRUE(surface) << error;
  return surface;
}

/// First value of a one-value field array of a filter output, NaN when absent.
inline double FieldValue(vtkPolyData* output, const char* name)
{
  auto* array = vtkDataArray::SafeDownCast(output->GetFieldData()->GetAbstractArray(name));
  return array ? array->GetTuple1(0) : std::nan("");
}

/// The poly-annulus meshes of the shared folder (bad/ excluded), for
/// INSTANTIATE_TEST_SUITE_P.
inline std::vector<std::string> GoodSharedMeshNames()
{
  return { "amoeba_annulus.vtp", "aphrodite_disk.vtp", "brain_fsaverage5_left_disk.vtp",
    "colon_caecum_gca00060.vtp", "colon_descending_gca00060.vtp", "colon_rectosigmoid_gca00060.vtp",
    "colon_splenic_gca00020.vtp", "face_alex_3holes.vtp", "face_disk.vtp", "hand_disk.vtp",
    "lion_face_5holes.vtp" };
}

/// Test name of a mesh parameter: its file name without the extension.
inline std::string MeshTestName(const ::testing::TestParamInfo<std::string>& info)
{
  return info.param.substr(0, info.param.find('.'));
}

} // namespace omtparam_testing

#endif
