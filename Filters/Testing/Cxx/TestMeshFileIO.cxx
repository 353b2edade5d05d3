// SPDX-License-Identifier: GPL-3.0-or-later
// Every input format the tool reads gives back the same surface.
#include "MeshFileIO.h"
#include "SyntheticMeshes.h"
#include "vtkParameterizationInput.h"

#include "vtkNew.h"
#include "vtkOBJWriter.h"
#include "vtkSTLWriter.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

namespace
{
namespace syn = omtparam::synthetic;

std::string Scratch(const std::string& name)
{
  return ::testing::TempDir() + "omtparam_io_" + name;
}

void WriteOFF(const omtparam::TriangleMesh& mesh, const std::string& path)
{
  std::ofstream out(path);
  out << "OFF\n# written by the test\n" << mesh.V.rows() << " " << mesh.F.rows() << " 0\n";
  out.precision(17);
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i)
  {
    out << mesh.V(i, 0) << " " << mesh.V(i, 1) << " " << mesh.V(i, 2) << "\n";
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
  {
    out << "3 " << mesh.F(f, 0) << " " << mesh.F(f, 1) << " " << mesh.F(f, 2) << "\n";
  }
}

void PutBigEndian32(std::ofstream& out, std::uint32_t value)
{
  const unsigned char bytes[4] = { static_cast<unsigned char>(value >> 24),
    static_cast<unsigned char>(value >> 16), static_cast<unsigned char>(value >> 8),
    static_cast<unsigned char>(value) };
  out.write(reinterpret_cast<const char*>(bytes), 4);
}

void WriteFreeSurfer(const omtparam::TriangleMesh& mesh, const std::string& path)
{
  std::ofstream out(path, std::ios::binary);
  const unsigned char magic[3] = { 0xFF, 0xFF, 0xFE };
  out.write(reinterpret_cast<const char*>(magic), 3);
  out << "created by the test\n\n";
  PutBigEndian32(out, static_cast<std::uint32_t>(mesh.V.rows()));
  PutBigEndian32(out, static_cast<std::uint32_t>(mesh.F.rows()));
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      const float x = static_cast<float>(mesh.V(i, k));
      std::uint32_t bits;
      std::memcpy(&bits, &x, 4);
      PutBigEndian32(out, bits);
    }
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      PutBigEndian32(out, static_cast<std::uint32_t>(mesh.F(f, k)));
    }
  }
}

/// Reads `path` and checks it is the colon tube: its triangles, two loops, genus 0.
void ExpectTube(const std::string& path, const omtparam::TriangleMesh& tube, bool samePointCount)
{
  std::string error;
  auto surface = omtparam_io::ReadSurface(path, &error);
  ASSERT_TRUE(surface) << error;
  EXPECT_EQ(surface->GetNumberOfPolys(), tube.F.rows()) << path;
  if (samePointCount)
  {
    EXPECT_EQ(surface->GetNumberOfPoints(), tube.V.rows()) << path;
  }
  vtkParameterizationInput prepared;
  const omtparam::Status status = PrepareParameterizationInput(surface, -1, &prepared);
  ASSERT_TRUE(status.Ok()) << path << ": " << status.Message;
  EXPECT_EQ(prepared.Loops.size(), 2u) << path;
  EXPECT_EQ(prepared.Mesh.V.rows(), tube.V.rows()) << path;
}

class MeshFileIO : public ::testing::Test
{
protected:
  void SetUp() override
  {
    syn::ColonTubeParameters parameters;
    parameters.Around = 24;
    parameters.Along = 20;
    this->Tube = syn::MakeColonTube(parameters);
    this->TubeData = omtparam_io::ToPolyData(this->Tube);
  }
  omtparam::TriangleMesh Tube;
  vtkSmartPointer<vtkPolyData> TubeData;
};

TEST_F(MeshFileIO, VtpVtkPlyRoundTrip)
{
  for (const char* ext : { ".vtp", ".vtk", ".ply" })
  {
    const std::string path = Scratch(std::string("tube") + ext);
    std::string error;
    ASSERT_TRUE(omtparam_io::WriteSurface(this->TubeData, path, &error)) << error;
    ExpectTube(path, this->Tube, true);
    std::remove(path.c_str());
  }
}

TEST_F(MeshFileIO, OffAndFreeSurfer)
{
  const std::string off = Scratch("tube.off");
  WriteOFF(this->Tube, off);
  ExpectTube(off, this->Tube, true);
  const std::string pial = Scratch("lh.pial");
  WriteFreeSurfer(this->Tube, pial);
  ExpectTube(pial, this->Tube, true);
  std::remove(off.c_str());
  std::remove(pial.c_str());
}

TEST_F(MeshFileIO, StlIsWeldedAndObjKeepsPoints)
{
  const std::string stl = Scratch("tube.stl");
  vtkNew<vtkSTLWriter> stlWriter;
  stlWriter->SetInputData(this->TubeData);
  stlWriter->SetFileName(stl.c_str());
  stlWriter->SetFileTypeToBinary();
  ASSERT_EQ(stlWriter->Write(), 1);
  ExpectTube(stl, this->Tube, true); // triangle soup welded back to shared points

  const std::string obj = Scratch("tube.obj");
  vtkNew<vtkOBJWriter> objWriter;
  objWriter->SetInputData(this->TubeData);
  objWriter->SetFileName(obj.c_str());
  ASSERT_EQ(objWriter->Write(), 1);
  ExpectTube(obj, this->Tube, true);
  std::remove(stl.c_str());
  std::remove(obj.c_str());
}

TEST(MeshFileIOErrors, UnreadableFilesGiveOneLineReasons)
{
  std::string error;
  EXPECT_FALSE(omtparam_io::ReadSurface(Scratch("does-not-exist.vtp"), &error));
  EXPECT_NE(error.find("no such readable file"), std::string::npos) << error;

  const std::string junk = Scratch("junk.vtp");
  {
    std::ofstream out(junk);
    out << "this is not XML";
  }
  error.clear();
  EXPECT_FALSE(omtparam_io::ReadSurface(junk, &error));
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_NE(error.find("cannot read"), std::string::npos) << error;

  const std::string unknown = Scratch("mesh.xyz");
  {
    std::ofstream out(unknown);
    out << "1 2 3\n";
  }
  error.clear();
  EXPECT_FALSE(omtparam_io::ReadSurface(unknown, &error));
  EXPECT_NE(error.find("unknown file type"), std::string::npos) << error;
  std::remove(junk.c_str());
  std::remove(unknown.c_str());
}
} // namespace
