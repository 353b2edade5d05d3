// SPDX-License-Identifier: GPL-3.0-or-later
// Regression image of the textured map: see TexturedMapImage.h.
#include "TexturedMapImage.h"

int ImageDisk(int argc, char* argv[])
{
  const omtparam_image_test::TexturedMapCase view{ { 0.0, -0.6, 1.0 }, { 0.0, 1.0, 0.0 } };
  return omtparam_image_test::TexturedMapRegressionTest(argc, argv, view);
}
