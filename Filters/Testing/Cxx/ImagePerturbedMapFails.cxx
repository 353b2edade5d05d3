// SPDX-License-Identifier: GPL-3.0-or-later
// The C++ image comparison catches a wrong map: the colon tube's map rotated by
// 10 degrees must differ from ImageColonTube's baseline (see TexturedMapImage.h).
#include "TexturedMapImage.h"

int ImagePerturbedMapFails(int argc, char* argv[])
{
  // The same camera as ImageColonTube.
  const omtparam_image_test::TexturedMapCase view{ { 0.3, -1.0, 0.5 }, { 0.0, 0.0, 1.0 }, 10.0 };
  return omtparam_image_test::TexturedMapMustDiffer(argc, argv, view);
}
