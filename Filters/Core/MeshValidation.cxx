// SPDX-License-Identifier: GPL-3.0-or-later
#include "MeshValidation.h"

#include "MeshTopology.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

namespace omtparam
{

namespace
{

// "1 face" / "3 faces": messages are read by people, so counts agree with nouns.
std::string Count(long long n, const char* singular, const char* plural)
{
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

// Verb agreement for "1 face repeats" / "2 faces repeat".
const char* Verb(long long n, const char* singular, const char* plural)
{
  return n == 1 ? singular : plural;
}

int CountDuplicateFaces(const Eigen::MatrixXi& F)
{
  // Same three vertices in any order or orientation: sort within, then across faces.
  std::vector<std::array<int, 3>> keys(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    keys[f] = { F(f, 0), F(f, 1), F(f, 2) };
    std::sort(keys[f].begin(), keys[f].end());
  }
  std::sort(keys.begin(), keys.end());
  int duplicates = 0;
  for (size_t i = 1; i < keys.size(); ++i)
  {
    if (keys[i] == keys[i - 1])
    {
      ++duplicates;
    }
  }
  return duplicates;
}

int CountCoincidentVertices(const Eigen::MatrixXd& V)
{
  std::vector<int> order(V.rows());
  std::iota(order.begin(), order.end(), 0);
  const Eigen::Index dims = V.cols();
  auto less = [&](int a, int b)
  {
    for (Eigen::Index d = 0; d < dims; ++d)
    {
      if (V(a, d) != V(b, d))
      {
        return V(a, d) < V(b, d);
      }
    }
    return false;
  };
  std::sort(order.begin(), order.end(), less);
  int coincident = 0;
  for (size_t i = 1; i < order.size(); ++i)
  {
    if (!less(order[i - 1], order[i]))
    {
      ++coincident;
    }
  }
  return coincident;
}

} // namespace

Status ValidatePolyAnnulus(
  const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, ValidationReport* report)
{
  ValidationReport localReport;
  ValidationReport& out = report ? *report : localReport;
  out = ValidationReport();
  out.NumberOfVertices = static_cast<int>(V.rows());
  out.NumberOfFaces = static_cast<int>(F.rows());

  if (F.rows() == 0 || V.rows() == 0)
  {
    return Status(StatusCode::EmptyInput, "input has no triangles");
  }
  if (F.cols() != 3)
  {
    return Status(StatusCode::InvalidCellIndices,
      "cells have " + std::to_string(F.cols()) +
        " corners, not 3: triangulate them with vtkTriangleFilter");
  }
  if (V.cols() != 2 && V.cols() != 3)
  {
    return Status(StatusCode::InvalidParameter,
      "points have " + std::to_string(V.cols()) + " coordinates, expected 3");
  }

  const int numVertices = static_cast<int>(V.rows());
  long long outOfRange = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    if ((F.row(f).array() < 0).any() || (F.row(f).array() >= numVertices).any())
    {
      ++outOfRange;
    }
  }
  if (outOfRange > 0)
  {
    return Status(StatusCode::InvalidCellIndices,
      Count(outOfRange, "triangle references", "triangles reference") + " point ids outside [0, " +
        std::to_string(numVertices) +
        "): the cells do not match the points; rebuild the cell array");
  }

  long long nonFinite = 0;
  for (Eigen::Index v = 0; v < V.rows(); ++v)
  {
    if (!V.row(v).allFinite())
    {
      ++nonFinite;
    }
  }
  if (nonFinite > 0)
  {
    return Status(StatusCode::NonFiniteCoordinates,
      Count(nonFinite, "point has", "points have") +
        " NaN or infinite coordinates: remove or repair them");
  }

  // Warnings need only valid indices and finite points, so they are gathered
  // here and survive a later failure.
  {
    std::vector<bool> referenced(numVertices, false);
    for (Eigen::Index f = 0; f < F.rows(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        referenced[F(f, k)] = true;
      }
    }
    out.NumberOfUnreferencedVertices =
      static_cast<int>(std::count(referenced.begin(), referenced.end(), false));

    // Zero area relative to the bounding box: below ~1e4 ulps of the squared
    // diagonal the area is rounding noise.
    const double diagonal = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
    const double areaFloor = 1e-12 * diagonal * diagonal;
    const Eigen::VectorXd areas = FaceAreas(V, F);
    for (Eigen::Index f = 0; f < F.rows(); ++f)
    {
      const bool repeats = F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 0) == F(f, 2);
      if (!repeats && areas(f) <= areaFloor)
      {
        ++out.NumberOfZeroAreaFaces;
      }
    }
    out.NumberOfCoincidentVertices = CountCoincidentVertices(V);

    const int unreferenced = out.NumberOfUnreferencedVertices;
    if (unreferenced > 0)
    {
      out.Warnings.push_back(Count(unreferenced, "point is", "points are") +
        " used by no triangle: they are ignored (vtkCleanPolyData removes them)");
    }
    if (out.NumberOfCoincidentVertices > 0)
    {
      out.Warnings.push_back(
        Count(out.NumberOfCoincidentVertices, "point coincides", "points coincide") +
        " with another point: if they should be one, merge them with vtkCleanPolyData");
    }
    if (out.NumberOfZeroAreaFaces > 0)
    {
      out.Warnings.push_back(Count(out.NumberOfZeroAreaFaces, "triangle has", "triangles have") +
        " zero area: the Ricci flow usually stops on them; vtkCleanPolyData with a tolerance "
        "removes them");
    }
  }

  long long repeated = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    if (F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 0) == F(f, 2))
    {
      ++repeated;
    }
  }
  if (repeated > 0)
  {
    return Status(StatusCode::RepeatedVertexInFace,
      Count(repeated, "face", "faces") + " " + Verb(repeated, "repeats", "repeat") +
        " a vertex: remove degenerate cells with vtkCleanPolyData");
  }

  const int duplicates = CountDuplicateFaces(F);
  if (duplicates > 0)
  {
    return Status(StatusCode::DuplicateFaces,
      Count(duplicates, "face duplicates", "faces duplicate") +
        " another face (same three points): remove them with vtkRemoveDuplicatePolys");
  }

  const MeshTopology topology(numVertices, F);
  out.HasTopology = true;
  out.NumberOfEdges = topology.NumberOfEdges();
  out.NumberOfBoundaryLoops = static_cast<int>(topology.BoundaryLoops().size());
  out.NumberOfComponents = topology.NumberOfComponents();
  out.EulerCharacteristic = topology.EulerCharacteristic();
  out.Genus = topology.Genus();

  if (topology.NumberOfComponents() > 1)
  {
    return Status(StatusCode::MultipleComponents,
      std::to_string(topology.NumberOfComponents()) +
        " connected components: extract one with vtkConnectivityFilter (e.g. largest region)");
  }
  const int nonManifoldEdges = topology.NumberOfNonManifoldEdges();
  if (nonManifoldEdges > 0)
  {
    return Status(StatusCode::NonManifoldEdges,
      Count(nonManifoldEdges, "edge is", "edges are") +
        " shared by more than two triangles: remove the extra triangles (vtkFeatureEdges with "
        "NonManifoldEdges on shows them)");
  }
  const int nonManifoldVertices = topology.NumberOfNonManifoldVertices();
  if (nonManifoldVertices > 0)
  {
    return Status(StatusCode::NonManifoldVertices,
      Count(nonManifoldVertices, "point is", "points are") +
        " pinched (their triangles form more than one fan): duplicate each such point once per "
        "fan, or delete the triangles of the smaller fans");
  }
  const int inconsistent = topology.NumberOfInconsistentEdges();
  if (inconsistent > 0)
  {
    return Status(StatusCode::InconsistentOrientation,
      Count(inconsistent, "edge is", "edges are") +
        " traversed in the same direction by both their faces: make the orientation consistent "
        "with vtkPolyDataNormals (Consistency on)");
  }
  if (topology.BoundaryLoops().empty())
  {
    return Status(StatusCode::NoBoundary,
      "the surface is closed (genus " + std::to_string(topology.Genus()) +
        ", no boundary loop): a poly-annulus needs at least one; cut it open, e.g. with "
        "vtkClipPolyData");
  }
  if (topology.Genus() != 0)
  {
    const long long loops = static_cast<long long>(topology.BoundaryLoops().size());
    return Status(StatusCode::NonZeroGenus,
      "genus " + std::to_string(topology.Genus()) + " with " +
        Count(loops, "boundary loop", "boundary loops") +
        ": only genus-0 surfaces can be mapped to a circle domain; cut each handle open");
  }
  return Status::Success();
}

} // namespace omtparam
