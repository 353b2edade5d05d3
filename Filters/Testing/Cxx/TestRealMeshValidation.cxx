// SPDX-License-Identifier: GPL-3.0-or-later
// The input check on real meshes nobody here made (../shared/data/meshes):
// every poly-annulus passes with the loop count its README gives, every mesh
// in bad/ is rejected with its own code and a one-line message. A fixture over
// a folder of real meshes, as geometry-central tests do.
#include "RealMeshFixture.h"
#include "vtkParameterizationInput.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

namespace
{
const std::string& SharedMeshes = omtparam_testing::SharedMeshesFolder();

bool SharedMeshesPresent()
{
  return omtparam_testing::SharedMeshPresent("SOURCES.json");
}

struct Expected
{
  omtparam::StatusCode Code;
  int Loops; // for the good meshes
};

const std::map<std::string, Expected>& ExpectedOutcomes()
{
  using omtparam::StatusCode;
  static const std::map<std::string, Expected> outcomes = {
    { "colon_descending_gca00060.vtp", { StatusCode::Ok, 2 } },
    { "colon_caecum_gca00060.vtp", { StatusCode::Ok, 3 } },
    { "colon_splenic_gca00020.vtp", { StatusCode::Ok, 2 } },
    { "colon_rectosigmoid_gca00060.vtp", { StatusCode::Ok, 1 } },
    { "face_alex_3holes.vtp", { StatusCode::Ok, 4 } },
    { "lion_face_5holes.vtp", { StatusCode::Ok, 6 } },
    { "amoeba_annulus.vtp", { StatusCode::Ok, 2 } },
    { "face_disk.vtp", { StatusCode::Ok, 1 } },
    { "aphrodite_disk.vtp", { StatusCode::Ok, 1 } },
    { "hand_disk.vtp", { StatusCode::Ok, 1 } },
    { "brain_fsaverage5_left_disk.vtp", { StatusCode::Ok, 1 } },
    { "bad/bad_colon_closed_genus1.vtp", { StatusCode::NoBoundary, 0 } },
    { "bad/bad_colon_two_components.vtp", { StatusCode::MultipleComponents, 0 } },
    { "bad/bad_elephant_genus3_holes.vtp", { StatusCode::NonZeroGenus, 0 } },
    { "bad/bad_kitten_closed_genus1.vtp", { StatusCode::NoBoundary, 0 } },
  };
  return outcomes;
}

class RealMeshValidation : public ::testing::TestWithParam<std::string>
{
};

TEST_P(RealMeshValidation, GivesTheExpectedVerdict)
{
  if (!SharedMeshesPresent())
  {
    GTEST_SKIP() << "shared meshes absent";
  }
  const std::string name = GetParam();
  const Expected expected = ExpectedOutcomes().at(name);
  std::string error;
  auto surface = omtparam_io::ReadSurface(SharedMeshes + "/" + name, &error);
  ASSERT_TRUE(surface) << error;

  vtkParameterizationInput prepared;
  const omtparam::Status status = PrepareParameterizationInput(surface, -1, &prepared);
  EXPECT_EQ(
    omtparam::StatusCodeName(status.Code), std::string(omtparam::StatusCodeName(expected.Code)))
    << status.Message;
  EXPECT_EQ(status.Message.find('\n'), std::string::npos) << "message must be one line";
  if (expected.Code == omtparam::StatusCode::Ok)
  {
    EXPECT_EQ(static_cast<int>(prepared.Loops.size()), expected.Loops);
    EXPECT_EQ(prepared.Report.Genus, 0);
    EXPECT_EQ(prepared.Report.NumberOfComponents, 1);
    // The exterior loop is the longest in 3-D.
    double longest = 0.0;
    for (const auto& loop : prepared.Loops)
    {
      longest = std::max(longest, omtparam::BoundaryLoopLength(prepared.Mesh.V, loop));
    }
    EXPECT_DOUBLE_EQ(omtparam::BoundaryLoopLength(prepared.Mesh.V, prepared.Loops[0]), longest);
  }
  else
  {
    EXPECT_FALSE(status.Message.empty());
    std::cout << name << ": " << status.Message << "\n";
  }
}

std::vector<std::string> AllNames()
{
  std::vector<std::string> names;
  for (const auto& entry : ExpectedOutcomes())
  {
    names.push_back(entry.first);
  }
  return names;
}

std::string TestName(const ::testing::TestParamInfo<std::string>& info)
{
  std::string name = info.param;
  for (char& c : name)
  {
    if (!std::isalnum(static_cast<unsigned char>(c)))
    {
      c = '_';
    }
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(
  SharedMeshes, RealMeshValidation, ::testing::ValuesIn(AllNames()), TestName);

TEST(RealMeshValidation, MessagesDifferPerDefect)
{
  if (!SharedMeshesPresent())
  {
    GTEST_SKIP() << "shared meshes absent";
  }
  // The two closed genus-1 meshes share a defect; the others each have their own message.
  std::map<std::string, std::string> messages;
  for (const auto& entry : ExpectedOutcomes())
  {
    if (entry.second.Code == omtparam::StatusCode::Ok)
    {
      continue;
    }
    std::string error;
    auto surface = omtparam_io::ReadSurface(SharedMeshes + "/" + entry.first, &error);
    ASSERT_TRUE(surface) << error;
    vtkParameterizationInput prepared;
    messages[entry.first] = PrepareParameterizationInput(surface, -1, &prepared).Message;
  }
  EXPECT_NE(
    messages["bad/bad_colon_two_components.vtp"], messages["bad/bad_elephant_genus3_holes.vtp"]);
  EXPECT_NE(
    messages["bad/bad_colon_closed_genus1.vtp"], messages["bad/bad_elephant_genus3_holes.vtp"]);
  EXPECT_NE(
    messages["bad/bad_colon_two_components.vtp"].find("2 connected components"), std::string::npos)
    << messages["bad/bad_colon_two_components.vtp"];
  EXPECT_NE(messages["bad/bad_elephant_genus3_holes.vtp"].find("genus 3"), std::string::npos)
    << messages["bad/bad_elephant_genus3_holes.vtp"];
}
} // namespace
