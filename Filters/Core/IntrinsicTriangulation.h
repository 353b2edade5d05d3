// SPDX-License-Identifier: GPL-3.0-or-later
// Connectivity of an intrinsic triangulation: the vertices of an input mesh
// joined by edges that edge flips may move, as in intrinsic Delaunay
// triangulations (Sharp, Soliman, Crane 2019). Only connectivity lives here;
// the metric (edge lengths, conformal data) is kept by the caller in arrays
// indexed by edge id, which a flip keeps: the flipped edge keeps its id.
//
// Half-edge h belongs to face h / 3; its successor in the face is
// 3 (h / 3) + (h + 1) % 3. Faces keep the input orientation.
#ifndef OMTParam_Core_IntrinsicTriangulation_h
#define OMTParam_Core_IntrinsicTriangulation_h

#include <Eigen/Core>

#include <vector>

namespace omtparam
{

class IntrinsicTriangulation
{
public:
  /// Builds the triangulation of an oriented manifold mesh.
  ///   numberOfVertices  #V
  ///   F  #F by 3 counter-clockwise faces (validated: manifold, consistently oriented)
  IntrinsicTriangulation(int numberOfVertices, const Eigen::MatrixXi& F);

  int NumberOfVertices() const { return this->NumVertices; }
  int NumberOfFaces() const { return static_cast<int>(this->Tail.size() / 3); }
  int NumberOfEdges() const { return static_cast<int>(this->EdgeHalfedge.size()); }
  int NumberOfHalfedges() const { return static_cast<int>(this->Tail.size()); }

  static int Next(int h) { return 3 * (h / 3) + (h + 1) % 3; }
  static int Prev(int h) { return 3 * (h / 3) + (h + 2) % 3; }
  static int Face(int h) { return h / 3; }
  /// Start vertex of a half-edge.
  int TailVertex(int h) const { return this->Tail[static_cast<size_t>(h)]; }
  /// End vertex of a half-edge.
  int TipVertex(int h) const { return this->Tail[static_cast<size_t>(Next(h))]; }
  /// Opposite half-edge, -1 on the boundary.
  int Twin(int h) const { return this->TwinOf[static_cast<size_t>(h)]; }
  /// Edge id of a half-edge.
  int Edge(int h) const { return this->EdgeOf[static_cast<size_t>(h)]; }
  /// One half-edge of an edge (on the boundary the only one).
  int EdgeHalfedgeOf(int e) const { return this->EdgeHalfedge[static_cast<size_t>(e)]; }
  bool IsBoundaryEdge(int e) const { return this->Twin(this->EdgeHalfedgeOf(e)) < 0; }

  /// The two end vertices of an edge.
  void EdgeVertices(int e, int& i, int& j) const
  {
    const int h = this->EdgeHalfedgeOf(e);
    i = this->TailVertex(h);
    j = this->TipVertex(h);
  }

  /// Flips interior edge e: in the faces (i, j, k) and (j, i, l) around it the
  /// edge i-j becomes k-l, giving faces (k, l, j) and (l, k, i). The edge keeps
  /// its id; the other edges keep theirs. Returns false on a boundary edge or
  /// when k == l (a degree-2 vertex), and leaves the triangulation unchanged.
  bool Flip(int e);

  /// Current faces.
  ///   returns #F by 3 vertex indices
  Eigen::MatrixXi Faces() const;

private:
  int NumVertices = 0;
  std::vector<int> Tail;
  std::vector<int> TwinOf;
  std::vector<int> EdgeOf;
  std::vector<int> EdgeHalfedge;
};

} // namespace omtparam

#endif
