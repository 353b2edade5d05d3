// SPDX-License-Identifier: GPL-3.0-or-later
// Combinatorics of a triangle mesh, computed once: edges, edge-face and
// face-edge incidence, boundary loops, components and the defects the input
// validator reports (non-manifold edges and vertices, inconsistent
// orientation). Everything is built from sorted edge keys and union-find, in
// O(#F log #F) time and O(#F) memory, so it stays fast on million-face scans.
#ifndef OMTParam_Core_MeshTopology_h
#define OMTParam_Core_MeshTopology_h

#include <Eigen/Core>

#include <vector>

namespace omtparam
{

class MeshTopology
{
public:
  /// Builds the topology of a triangle mesh.
  ///   numberOfVertices  #V (vertices no face references are counted as unreferenced)
  ///   F  #F by 3 vertex indices in [0, #V); throws std::invalid_argument otherwise
  ///      (validate untrusted input with ValidatePolyAnnulus first)
  MeshTopology(int numberOfVertices, const Eigen::MatrixXi& F);

  int NumberOfVertices() const { return this->NumVertices; }
  int NumberOfFaces() const { return static_cast<int>(this->FaceEdgeIds.rows()); }
  int NumberOfEdges() const { return static_cast<int>(this->EdgeVertices.rows()); }

  /// Unique undirected edges, sorted lexicographically.
  ///   returns #E by 2, row e = (i, j) with i < j
  const Eigen::MatrixXi& Edges() const { return this->EdgeVertices; }

  /// Number of faces incident to each edge (1 = boundary, 2 = interior, > 2 = non-manifold).
  ///   returns #E counts
  const Eigen::VectorXi& EdgeFaceCounts() const { return this->EdgeFaceCount; }

  /// The first two faces incident to each edge, in increasing face order.
  ///   returns #E by 2 face indices; column 1 is -1 on boundary edges
  const Eigen::MatrixXi& EdgeFaces() const { return this->EdgeFaceIds; }

  /// Edge of each face side.
  ///   returns #F by 3 edge indices; column k is the edge opposite corner k,
  ///   i.e. the edge joining F(f, (k+1)%3) and F(f, (k+2)%3)
  const Eigen::MatrixXi& FaceEdges() const { return this->FaceEdgeIds; }

  /// Index of edge (i, j) in Edges() (either order), or -1 if there is none. O(log #E).
  int FindEdge(int i, int j) const;

  /// True for vertices on a boundary edge (an edge with exactly one face).
  ///   returns #V flags
  const std::vector<bool>& BoundaryVertices() const { return this->IsBoundaryVertex; }

  /// Boundary loops as ordered vertex lists. Each loop follows its boundary
  /// half-edges, so with counter-clockwise faces the surface lies on the left
  /// (a planar disk's outer loop runs counter-clockwise, its holes clockwise).
  /// Each loop starts at its smallest vertex id and loops are sorted by that id.
  /// On non-manifold or inconsistently oriented meshes a "loop" may be an open
  /// chain or pass a pinched vertex twice; validate first.
  const std::vector<std::vector<int>>& BoundaryLoops() const { return this->Loops; }

  /// Index into BoundaryLoops() of each vertex, -1 for interior and unreferenced vertices.
  ///   returns #V loop indices
  const Eigen::VectorXi& VertexBoundaryLoop() const { return this->VertexLoop; }

  /// Number of connected components (faces are connected through shared vertices).
  int NumberOfComponents() const { return this->NumComponents; }

  /// Component of each face, numbered 0.. in order of each component's first face.
  ///   returns #F component ids
  const Eigen::VectorXi& FaceComponents() const { return this->FaceComponent; }

  /// Number of vertices referenced by no face.
  int NumberOfUnreferencedVertices() const { return this->NumUnreferenced; }

  /// Number of edges shared by more than two faces.
  int NumberOfNonManifoldEdges() const { return this->NumNonManifoldEdges; }

  /// Number of vertices whose incident faces form more than one edge-connected
  /// fan (pinched / bowtie vertices).
  int NumberOfNonManifoldVertices() const { return this->NumNonManifoldVertices; }

  /// Number of two-face edges that both faces traverse in the same direction.
  int NumberOfInconsistentEdges() const { return this->NumInconsistentEdges; }

  /// Euler characteristic V - E + F, counting referenced vertices only.
  int EulerCharacteristic() const { return this->Chi; }

  /// Genus (2 c - b - chi) / 2 with c components and b boundary loops; for a
  /// connected oriented manifold this is the usual (2 - b - chi) / 2, and it is
  /// the total genus of several such components. Meaningless on non-manifold input.
  int Genus() const { return this->GenusValue; }

private:
  int NumVertices = 0;
  Eigen::MatrixXi EdgeVertices;
  Eigen::VectorXi EdgeFaceCount;
  Eigen::MatrixXi EdgeFaceIds;
  Eigen::MatrixXi FaceEdgeIds;
  std::vector<bool> IsBoundaryVertex;
  std::vector<std::vector<int>> Loops;
  Eigen::VectorXi VertexLoop;
  int NumComponents = 0;
  Eigen::VectorXi FaceComponent;
  int NumUnreferenced = 0;
  int NumNonManifoldEdges = 0;
  int NumNonManifoldVertices = 0;
  int NumInconsistentEdges = 0;
  int Chi = 0;
  int GenusValue = 0;
};

/// Index of the longest boundary loop, measured in 3-D (closed polygon length).
///   V  #V by 2 or 3 positions
///   loops  ordered vertex lists, e.g. MeshTopology::BoundaryLoops()
///   returns an index into loops, or -1 when there is none
int LongestBoundaryLoop(const Eigen::MatrixXd& V, const std::vector<std::vector<int>>& loops);

/// Length of a closed boundary loop (including the side from the last vertex back to the first).
///   V  #V by 2 or 3 positions, loop  ordered vertex indices
double BoundaryLoopLength(const Eigen::MatrixXd& V, const std::vector<int>& loop);

/// Cumulative lengths along a closed loop, in loop order.
///   V  #V by 2 or 3 positions, loop  ordered vertex indices
///   returns #loop + 1 values: 0, the length from loop[0] to each following
///   vertex, and the whole loop's length last
std::vector<double> BoundaryLoopArcLengths(const Eigen::MatrixXd& V, const std::vector<int>& loop);

/// Flags of the vertices that lie on any of the given loops.
///   numberOfVertices  #V, loops  vertex lists with indices in [0, #V)
///   returns #V flags
std::vector<bool> LoopVertexFlags(int numberOfVertices, const std::vector<std::vector<int>>& loops);

} // namespace omtparam

#endif
