// SPDX-License-Identifier: GPL-3.0-or-later
// Power diagram of weighted sites restricted to the closed unit disk, with
// every cell clipped exactly by the unit circle (paper §2.2, §3.2 step 2).
//
// The cell of site i for power weights w is
//   W_i(w) = { x in D : |x - y_i|^2 - w_i <= |x - y_j|^2 - w_j for all j };
// for the OMT heights h of the paper (cell = argmax <x, y_i> + h_i) the weight
// is w_i = |y_i|^2 + 2 h_i, and w = 0 is the Voronoi diagram. The
// combinatorics come from CGAL's Regular_triangulation_2 (exact predicates,
// the power test filtered in double first; inexact constructions); all
// geometry (power centres, clipped power edges, circular arcs, areas,
// centroids) is then evaluated from the weights,
// relative to each cell's own site, so that the areas of tiny cells keep their
// relative accuracy. Arcs of the circle inside a cell are the intersection of
// the arcs that each of its half-planes cuts from the circle, which makes every
// quantity a continuous function of the weights (no angle ambiguity when a
// power centre lies on the circle).
#ifndef OMTParam_Core_PowerDiagramDisk_h
#define OMTParam_Core_PowerDiagramDisk_h

#include "OMTStatus.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace omtparam
{

/// Scratch memory of ComputeDiskPowerDiagram kept from one call to the next.
/// A solver that computes many diagrams of the same sites (the OMT: 2-3 per
/// Newton step) passes one workspace to all of them, so the dozen buffers of
/// a diagram (faces, edges, their sort, the cell incidence) keep their
/// capacity instead of being allocated, freed and given back to the system
/// each time; the page faults of touching them again were ~13 % of the
/// transport's time on amoeba_annulus. One workspace per thread at a time.
class PowerDiagramWorkspace
{
public:
  PowerDiagramWorkspace();
  ~PowerDiagramWorkspace();
  PowerDiagramWorkspace(PowerDiagramWorkspace&&) noexcept;
  PowerDiagramWorkspace& operator=(PowerDiagramWorkspace&&) noexcept;

  /// The buffers (defined where they are used).
  struct Buffers;
  Buffers& Get() { return *this->Data; }

private:
  std::unique_ptr<Buffers> Data;
};

/// Cells of a power diagram clipped by the unit disk.
struct DiskPowerDiagram
{
  /// Area of each clipped cell (0 for hidden sites and cells outside the disk).
  ///   #S
  Eigen::VectorXd CellAreas;
  /// Centroid of each clipped cell, circular segments included; the site itself for empty cells.
  ///   #S by 2
  Eigen::MatrixXd CellCentroids;
  /// Total angle of the unit circle inside each cell (0 for cells away from the circle).
  ///   #S
  Eigen::VectorXd ArcAngles;
  /// Unit vector towards the angular mean of each cell's circle arcs (for one
  /// arc, its midpoint); the zero vector where ArcAngles is 0.
  ///   #S by 2
  Eigen::MatrixXd ArcMidpoints;
  /// Pairs of neighbouring cells whose shared power edge has positive length inside the disk.
  ///   #E by 2, row = (i, j) with i < j
  Eigen::MatrixXi Edges;
  /// Length of each shared power edge inside the disk.
  ///   #E
  Eigen::VectorXd EdgeLengths;
  /// End points of each shared power edge inside the disk: (x0, y0, x1, y1).
  ///   #E by 4
  Eigen::MatrixXd EdgeEndpoints;
  /// The regular triangulation (the diagram's dual) where it is two-dimensional:
  /// its finite triangles, counter-clockwise, each from its smallest site, in
  /// lexicographic order; empty otherwise and where the computation stopped at
  /// a hidden site.
  ///   #T by 3 site indices
  Eigen::MatrixXi Triangles;
  /// The triangle across the side opposite each corner of a triangle (-1: the convex hull).
  ///   #T by 3
  Eigen::MatrixXi TriangleNeighbours;
  /// Whether the triangulation was flipped from a start diagram's rather than built by CGAL.
  bool FlippedFromStart = false;
  /// Number of sites hidden in the regular triangulation (empty power cells
  /// in the whole plane); where the computation stopped at a hidden site
  /// found by the flips from a start diagram, 1.
  int NumberOfHiddenSites = 0;
  /// False when the computation stopped at an empty cell (stopAtEmptyCell):
  /// then only NumberOfHiddenSites holds, and every area is 0.
  bool Complete = true;
};

/// Computes the power diagram of weighted sites, clipped by the unit disk.
///   sites    #S by 2 site positions y_i (anywhere; usually inside the closed unit disk)
///   weights  #S power weights w_i (CGAL's convention; OMT heights h give w_i = |y_i|^2 + 2 h_i)
///   diagram  output; see DiskPowerDiagram
///   numberOfThreads  threads for the per-face / per-edge geometry (0 = hardware concurrency)
/// Returns InvalidParameter for mismatched sizes or non-finite input, Ok otherwise.
/// The cell areas sum to pi up to rounding.
Status ComputeDiskPowerDiagram(const Eigen::MatrixXd& sites, const Eigen::VectorXd& weights,
  DiskPowerDiagram* diagram, int numberOfThreads = 0);

/// As above for double-double weights w_i = weights_i + weightCorrections_i
/// (|weightCorrections_i| <= ulp(weights_i) / 2): the combinatorics use the
/// rounded weights, the geometry the differences w_i - w_j to about 32 digits.
/// Needed when sites are so close (|y_i - y_j| ~ 1e-11) that the edge offsets
/// (w_i - w_j) / |y_i - y_j| lose all their digits in plain double weights.
///   stopAtEmptyCell  true: return as soon as a cell is known to be empty (a
///         hidden site, or a cell whose edges all miss the open disk), with
///         Complete false, NumberOfHiddenSites set and every cell area 0: a
///         line search that rejects any empty cell needs no more (the cell
///         integrals skipped were ~15 % of a diagram on aphrodite_disk)
///   insertionOrder  PowerDiagramInsertionOrder(sites), computed once by a
///         caller that computes many diagrams of the same sites; null: sorted
///         here; anything but a permutation of the sites is InvalidParameter
///   workspace  scratch memory reused between calls; null: allocated here
///   start  a diagram of the same sites for other weights, with no hidden
///         site (the OMT's last accepted one), or null: its triangulation is
///         flipped to these weights (Lawson flips, exact predicates) instead of
///         inserting every site into a new one. A hidden site the flips find
///         stops a stopAtEmptyCell computation there; where they stall (a
///         non-regular edge that no flip can remove), or find a hidden site
///         otherwise, the triangulation is built anew. Either way it is the
///         regular triangulation of the weights (ties of four sites on one
///         power circle aside, which give zero-length power edges)
Status ComputeDiskPowerDiagram(const Eigen::MatrixXd& sites, const Eigen::VectorXd& weights,
  const Eigen::VectorXd& weightCorrections, DiskPowerDiagram* diagram, int numberOfThreads = 0,
  bool stopAtEmptyCell = false, const std::vector<int>* insertionOrder = nullptr,
  PowerDiagramWorkspace* workspace = nullptr, const DiskPowerDiagram* start = nullptr);

/// The order in which ComputeDiskPowerDiagram inserts the sites into the
/// regular triangulation: CGAL's spatial sort (Hilbert order) of the points,
/// which depends on their positions alone. The OMT computes ~50 diagrams of
/// the same sites with other weights; sorting once instead of per diagram
/// saves ~4 % of the CPU time at 100k faces (perf, aphrodite_disk), and the
/// triangulation is the same.
///   sites  #S by 2
/// Returns #S site indices, each once.
std::vector<int> PowerDiagramInsertionOrder(const Eigen::MatrixXd& sites);

/// The power test of the regular triangulation: the side of t (+1, 0, -1 as
/// CGAL::Oriented_side) of the power circle of p, q, r, each {x, y, weight}.
///   filtered  true: through the double-precision filter the diagram uses,
///             the exact test only where the filter is not certain; false:
///             CGAL Epick's test alone. Both must give the same sign (tests).
int PowerSideOfOrientedPowerCircle(
  const double p[3], const double q[3], const double r[3], const double t[3], bool filtered);

} // namespace omtparam

#endif
