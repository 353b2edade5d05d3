// SPDX-License-Identifier: GPL-3.0-or-later
// The mesh every core algorithm works on, and the per-element geometry that
// the solvers and the distortion measures share.
#ifndef OMTParam_Core_TriangleMesh_h
#define OMTParam_Core_TriangleMesh_h

#include <Eigen/Core>

#include <vector>

namespace omtparam
{

/// pi, for every core file (angles, circle areas).
constexpr double Pi = 3.14159265358979323846;

/// A triangle mesh as libigl keeps one.
///   V  #V by 3 vertex positions (a flat map uses 2 columns or z = 0)
///   F  #F by 3 vertex indices into V, counter-clockwise seen from outside
struct TriangleMesh
{
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;

  int NumberOfVertices() const { return static_cast<int>(this->V.rows()); }
  int NumberOfFaces() const { return static_cast<int>(this->F.rows()); }
};

/// Area of every face.
///   V  #V by 2 or 3 positions, F  #F by 3
///   returns #F areas (unsigned)
Eigen::VectorXd FaceAreas(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

/// Signed area of every face of a planar map (positive = counter-clockwise).
///   UV  #V by 2 positions, F  #F by 3
///   returns #F signed areas
Eigen::VectorXd SignedFaceAreas2D(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F);

/// Signed area enclosed by a closed loop of planar points (shoelace formula;
/// positive counter-clockwise, so an inner loop with the surface on its left
/// gives minus its hole's area).
///   UV  #V by 2 positions, loop  vertex indices in order
double LoopSignedArea2D(const Eigen::MatrixXd& UV, const std::vector<int>& loop);

/// Turning angle of a closed planar loop at each of its vertices, in degrees:
/// 0 where the outline goes straight on, 180 where it doubles back (a spike).
///   UV  #V by 2 positions, loop  vertex indices in order
///   returns loop.size() angles in [0, 180]
Eigen::VectorXd LoopTurningAngles(const Eigen::MatrixXd& UV, const std::vector<int>& loop);

/// One third of the area of the faces around each vertex (the paper's mu_k).
///   returns #V areas; vertices referenced by no face get 0
Eigen::VectorXd VertexAreas(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

/// Lengths of the three sides of every face; column k is the side opposite corner k.
///   returns #F by 3
Eigen::MatrixXd FaceSideLengths(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

} // namespace omtparam

#endif
