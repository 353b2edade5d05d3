// SPDX-License-Identifier: GPL-3.0-or-later
// Writes the project's synthetic meshes: the quick-start demo's colon-like
// tube, the shapes with known answers used by the tests, and one example of
// each input defect the validator rejects.
//   omtparam_generate_meshes OUTPUT_FOLDER
#include "MeshFileIO.h"
#include "SyntheticMeshes.h"

#include <iostream>
#include <string>
#include <sys/stat.h>
#include <utility>
#include <vector>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: omtparam_generate_meshes OUTPUT_FOLDER\n";
    return 2;
  }
  const std::string folder = argv[1];
  mkdir(folder.c_str(), 0755);

  namespace syn = omtparam::synthetic;
  syn::ColonTubeParameters tube;
  // A colon segment of moderate length: the conformal annulus of a tube of
  // length L and radius r has inner radius ~exp(-L / r), and the paper's
  // method needs that to stay well above double precision.
  tube.Length = 100.0;
  tube.BendAmplitude = 20.0;
  tube.Haustra = 5;
  tube.Around = 64;
  tube.Along = 60;
  omtparam::TriangleMesh flipped = syn::MakeDisk(12);
  syn::FlipFaces(flipped, { 0, 5, 17 });
  const std::vector<std::pair<std::string, omtparam::TriangleMesh>> meshes = {
    { "colon_tube.vtp", syn::MakeColonTube(tube) },
    { "disk.vtp", syn::MakeDisk(20) },
    { "annulus.vtp", syn::MakeAnnulus(0.3, 1.0, 12, 96) },
    { "circle_domain_3holes.vtp",
      syn::MakeCircleDomain(
        { { 0.4, 0.2, 0.15 }, { -0.35, 0.3, 0.2 }, { 0.0, -0.45, 0.18 } }, 0.05) },
    { "cylinder.vtp", syn::MakeCylinder(1.0, 2.0, 64, 40) },
    { "bad_sphere_closed.vtp", syn::MakeIcosphere(3) },
    { "bad_torus.vtp", syn::MakeTorus(2.0, 0.6, 48, 24) },
    { "bad_two_disks.vtp", syn::MakeTwoDisjointDisks(8) },
    { "bad_nonmanifold_fan.vtp", syn::MakeNonManifoldFan() },
    { "bad_pinched_disks.vtp", syn::MakePinchedDisks(6) },
    { "bad_flipped_faces.vtp", flipped },
  };
  for (const auto& [name, mesh] : meshes)
  {
    std::string error;
    if (!omtparam_io::WriteSurface(omtparam_io::ToPolyData(mesh), folder + "/" + name, &error))
    {
      std::cerr << "error: " << error << "\n";
      return 1;
    }
  }
  return 0;
}
