// SPDX-License-Identifier: GPL-3.0-or-later
// Distortion of a planar map of a triangle mesh (DESIGN.md "Quality figures",
// the paper's §4.4 and Table 2): per-face area ratio and its statistics,
// per-face singular values of the 3-D -> 2-D affine map, corner-angle error
// and inverted faces. Loop roundness is LoopRoundness() in RicciFlow.h.
#ifndef OMTParam_Core_Distortion_h
#define OMTParam_Core_Distortion_h

#include <Eigen/Core>

namespace omtparam
{

struct AreaRatioStatistics
{
  /// Per face (2-D area / total 2-D area) / (3-D area / total 3-D area); 1 =
  /// preserved; 1 for faces without 3-D area.
  ///   #F
  Eigen::VectorXd AreaRatio;
  double Min = 0.0;
  double Max = 0.0;
  double Mean = 0.0;
  /// Population standard deviation over the faces (unweighted).
  double Std = 0.0;
  /// Fraction of the faces whose area ratio lies in [0.9, 1.1].
  double FractionWithin10Percent = 0.0;
  /// Faces with non-positive signed 2-D area.
  int InvertedFaces = 0;
};

/// Min, Max, Mean, Std and FractionWithin10Percent of statistics->AreaRatio,
/// whatever the ratios are taken against (AreaRatio and InvertedFaces are
/// left as they are).
///   statistics  in: AreaRatio (#F); out: the figures above
void SummarizeAreaRatios(AreaRatioStatistics* statistics);

/// Per-face area ratio of a planar map and its statistics.
///   V  #V by 2 or 3 reference positions, UV  #V by 2 map, F  #F by 3
///   statistics  output
void ComputeAreaRatioStatistics(const Eigen::MatrixXd& V, const Eigen::MatrixXd& UV,
  const Eigen::MatrixXi& F, AreaRatioStatistics* statistics);

struct DistortionStatistics
{
  AreaRatioStatistics Area;
  /// Singular values of the affine map of each face from its 3-D triangle to
  /// its 2-D image, after scaling the map so that the total areas agree
  /// (sigma_max sigma_min = area ratio; sigma_max / sigma_min = 1 for a
  /// similarity). Inverted faces get a negative SigmaMin; faces without 3-D
  /// area get 1, 1.
  ///   #F each
  Eigen::VectorXd SigmaMax;
  Eigen::VectorXd SigmaMin;
  /// Mean over faces of SigmaMax / |SigmaMin| (1 = conformal), non-degenerate faces only.
  double MeanConformalDistortion = 0.0;
  /// Mean over all corners of |2-D angle - 3-D angle|, in degrees.
  double MeanAngleErrorDegrees = 0.0;
};

/// Area and angle distortion of a planar map.
///   V  #V by 2 or 3 reference positions, UV  #V by 2 map, F  #F by 3
///   statistics  output
void ComputeDistortion(const Eigen::MatrixXd& V, const Eigen::MatrixXd& UV,
  const Eigen::MatrixXi& F, DistortionStatistics* statistics);

/// DistortionStatistics::MeanAngleErrorDegrees alone (the angles do not
/// depend on the map's scale), for a caller that compares two maps by it
/// and needs none of the rest.
///   V  #V by 2 or 3, UV  #V by 2, F  #F by 3
double MeanAngleErrorDegrees(
  const Eigen::MatrixXd& V, const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F);

} // namespace omtparam

#endif
