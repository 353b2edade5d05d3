// SPDX-License-Identifier: GPL-3.0-or-later
// Meshes with known answers for the tests and benchmarks: planar disks,
// annuli and circle domains, cylinders, closed surfaces, a colon-like tube,
// and small defective meshes (several components, non-manifold edges and
// vertices, flipped faces). Every generator returns counter-clockwise faces
// (outward normals for surfaces in 3-D) unless it says otherwise.
#ifndef OMTParam_Testing_SyntheticMeshes_h
#define OMTParam_Testing_SyntheticMeshes_h

#include "TriangleMesh.h"

#include <vector>

namespace omtparam
{
namespace synthetic
{

/// A circle in the plane z = 0.
struct Circle
{
  double X = 0.0;
  double Y = 0.0;
  double Radius = 1.0;
};

/// Planar disk of radius `radius` at the origin from concentric rings: ring i
/// (1..rings) has 6 i vertices at radius i/rings, so triangles are roughly
/// equilateral with side ~ radius/rings.
///   returns 1 + 3 rings (rings+1) vertices (0 = centre, then ring by ring, each
///   ring starting at angle 0), 6 rings^2 faces; the outer loop has 6 rings vertices
TriangleMesh MakeDisk(int rings, double radius = 1.0);

/// Planar annulus innerRadius <= r <= outerRadius, a structured polar grid.
///   rings  number of radial intervals (rings+1 circles), segments  vertices per circle
///   returns (rings+1) segments vertices (circle i, angle j at index i segments + j),
///   2 rings segments faces
TriangleMesh MakeAnnulus(double innerRadius, double outerRadius, int rings, int segments);

/// Unit disk from MakeDisk(rings) with every face removed that has a vertex strictly
/// inside one of the holes; hole boundaries are therefore polygonal (staircase-like).
///   holes  circles inside the unit disk, disjoint
TriangleMesh MakeDiskWithPolygonalHoles(const std::vector<Circle>& holes, int rings);

/// A genuine circle domain: the disk of radius outerRadius at the origin minus the
/// given open disks, meshed by CGAL's constrained Delaunay refinement (angle bound
/// ~20.7 degrees, edge length <= edgeLength). Every boundary vertex lies exactly on
/// its circle (to rounding); faces are counter-clockwise.
///   holes  disjoint circles strictly inside the outer circle; throws std::invalid_argument
///   edgeLength  target edge length (boundary circles get spacing ~ edgeLength)
TriangleMesh MakeCircleDomain(
  const std::vector<Circle>& holes, double edgeLength, double outerRadius = 1.0);

/// Unit square [0,1]^2 as an nx by ny grid of quads split into 2 triangles each.
///   returns (nx+1)(ny+1) vertices, 2 nx ny faces
TriangleMesh MakeSquareGrid(int nx, int ny);

/// Open cylinder x^2 + y^2 = radius^2, 0 <= z <= height, normals outward.
///   around  vertices per circle, along  number of axial intervals
///   returns (along+1) around vertices (ring i, angle j at i around + j), 2 around along faces
TriangleMesh MakeCylinder(double radius, double height, int around, int along);

/// Tube of radius 1 and length `height` (MakeCylinder, about square faces with
/// `around` vertices per ring), closed at its top by a fan round the apex
/// (0, 0, height + 0.5): a disk whose conformal map shrinks like e^(-height)
/// towards the cap. The open ring z = 0 is the boundary.
TriangleMesh MakeClosedTube(double height, int around);

/// Closed icosphere: icosahedron subdivided `subdivisions` times, projected to the sphere.
///   returns 10 4^s + 2 vertices, 20 4^s faces, normals outward
TriangleMesh MakeIcosphere(int subdivisions, double radius = 1.0);

/// Closed torus around the z axis, normals outward.
///   majorRadius  distance of the tube centre from the axis, minorRadius  tube radius
///   around  segments around the axis, tube  segments around the tube
///   returns around tube vertices, 2 around tube faces
TriangleMesh MakeTorus(double majorRadius, double minorRadius, int around, int tube);

/// Two unit disks (MakeDisk(rings)), the second translated by (3, 0, 0).
TriangleMesh MakeTwoDisjointDisks(int rings);

/// Three triangles sharing the edge (0, 1): one non-manifold edge, 5 vertices.
TriangleMesh MakeNonManifoldFan();

/// Two unit disks (MakeDisk(rings)) touching at one boundary vertex (1, 0, 0): the
/// second is translated by (2, 0, 0) and its vertex at (-1, 0) merged with the first's
/// vertex at (1, 0). One pinched (non-manifold) vertex, one component.
TriangleMesh MakePinchedDisks(int rings);

/// A colon-like tube, open at both ends: the centreline is the S-curve
/// (Length t, BendAmplitude sin(2 pi t), 0), t in [0, 1], and the radius
///   r(t, theta) = Radius (1 + FoldDepth sin(2 pi Haustra t)) (1 - TaeniaDepth sum_k g(theta -
///   theta_k))
/// with haustral folds along the tube and Taeniae longitudinal creases
/// g(d) = exp(-(d / TaeniaWidth)^2) at theta_k = 2 pi k / Taeniae.
struct ColonTubeParameters
{
  double Length = 300.0;       // extent along x (mm)
  double BendAmplitude = 40.0; // lateral amplitude of the S-curve (mm)
  double Radius = 25.0;        // mean tube radius r0 (mm)
  int Haustra = 12;            // number of fold periods along the tube
  double FoldDepth = 0.15;     // relative radius modulation of the folds
  int Taeniae = 3;             // number of longitudinal creases
  double TaeniaDepth = 0.1;    // relative depth of each crease
  double TaeniaWidth = 0.15;   // angular half-width of a crease (radians)
  int Around = 64;             // vertices per cross-section
  int Along = 120;             // axial intervals (Along+1 cross-sections)
};

/// The colon-like tube: (Along+1) Around vertices (cross-section i, angle j at
/// i Around + j), 2 Around Along faces (15360 by default), normals outward,
/// two boundary loops (the ends).
TriangleMesh MakeColonTube(const ColonTubeParameters& parameters = ColonTubeParameters());

/// Reverses the orientation of the listed faces (swaps their last two corners).
void FlipFaces(TriangleMesh& mesh, const std::vector<int>& faces);

/// Both meshes in one: b's vertices follow a's and b's faces are re-indexed.
TriangleMesh AppendMeshes(const TriangleMesh& a, const TriangleMesh& b);

/// A copy of mesh moved by (dx, dy, dz).
TriangleMesh Translated(const TriangleMesh& mesh, double dx, double dy, double dz);

/// A copy rotated (0.7 rad about (1, 2, -0.5)), scaled by `scale` and moved by
/// (12, -3.5, 40): a rigid motion with uniform scaling, for invariance tests.
TriangleMesh RigidlyMovedAndScaled(const TriangleMesh& mesh, double scale);

/// A copy with each listed face split into three at its centroid (the new
/// vertex has valence 3; each corner gains one edge). New vertices follow the old.
TriangleMesh SplitFacesAtCentroids(const TriangleMesh& mesh, const std::vector<int>& faces);

/// A copy without the listed faces (vertices kept, face order otherwise kept).
TriangleMesh RemoveFaces(const TriangleMesh& mesh, const std::vector<int>& faces);

/// A copy without the vertices no face references (faces re-indexed, order kept).
TriangleMesh RemoveUnreferencedVertices(const TriangleMesh& mesh);

} // namespace synthetic
} // namespace omtparam

#endif
