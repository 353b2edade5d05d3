// SPDX-License-Identifier: GPL-3.0-or-later
#include "SyntheticMeshes.h"

#include "MeshTopology.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <list>
#include <map>
#include <stdexcept>
#include <utility>

namespace omtparam
{
namespace synthetic
{

namespace
{

// Faces collected row by row before they are copied into an Eigen matrix.
struct FaceList
{
  std::vector<Eigen::Vector3i> Faces;
  void Add(int a, int b, int c) { this->Faces.emplace_back(a, b, c); }
  Eigen::MatrixXi ToMatrix() const
  {
    Eigen::MatrixXi F(this->Faces.size(), 3);
    for (size_t f = 0; f < this->Faces.size(); ++f)
    {
      F.row(f) = this->Faces[f].transpose();
    }
    return F;
  }
};

// Two triangles per quad of a grid whose vertex (i, j) is i * columns + (j % columns);
// `wrap` closes the grid in j. With j the counter-clockwise (or "around") direction
// and i the outward (or "along") direction the triangles are counter-clockwise.
void AddGridFaces(
  FaceList& faces, int rows, int columns, bool wrapColumns, bool wrapRows, bool aroundFirst)
{
  const int quadColumns = wrapColumns ? columns : columns - 1;
  const int rowCount = wrapRows ? rows : rows - 1;
  for (int i = 0; i < rowCount; ++i)
  {
    for (int j = 0; j < quadColumns; ++j)
    {
      const int v00 = i * columns + j;
      const int v01 = i * columns + (j + 1) % columns;
      const int v10 = ((i + 1) % rows) * columns + j;
      const int v11 = ((i + 1) % rows) * columns + (j + 1) % columns;
      if (aroundFirst)
      {
        // Normal = d(around) x d(along).
        faces.Add(v00, v01, v11);
        faces.Add(v00, v11, v10);
      }
      else
      {
        // Normal = d(along) x d(around).
        faces.Add(v00, v10, v11);
        faces.Add(v00, v11, v01);
      }
    }
  }
}

// Makes every face's normal agree with `outward` (evaluated at the face centroid);
// used for closed convex-like surfaces where that test is exact.
template <typename OutwardFunction>
void OrientFacesOutward(TriangleMesh& mesh, OutwardFunction outward)
{
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose();
    const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1)).transpose();
    const Eigen::Vector3d c = mesh.V.row(mesh.F(f, 2)).transpose();
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    if (normal.dot(outward((a + b + c) / 3.0)) < 0.0)
    {
      std::swap(mesh.F(f, 1), mesh.F(f, 2));
    }
  }
}

} // namespace

TriangleMesh MakeDisk(int rings, double radius)
{
  if (rings < 1)
  {
    throw std::invalid_argument("MakeDisk: rings must be >= 1");
  }
  TriangleMesh mesh;
  mesh.V.setZero(1 + 3 * rings * (rings + 1), 3);
  auto ringStart = [](int i) { return i == 0 ? 0 : 1 + 3 * i * (i - 1); };
  auto ringSize = [](int i) { return i == 0 ? 1 : 6 * i; };
  for (int i = 1; i <= rings; ++i)
  {
    const double r = radius * i / rings;
    for (int j = 0; j < ringSize(i); ++j)
    {
      const double angle = 2.0 * Pi * j / ringSize(i);
      mesh.V.row(ringStart(i) + j) << r * std::cos(angle), r * std::sin(angle), 0.0;
    }
  }
  // Zip consecutive rings together by angle, advancing on whichever ring's next
  // vertex comes first (integer comparison of j / n avoids rounding ties).
  FaceList faces;
  for (int i = 1; i <= rings; ++i)
  {
    const int n0 = ringSize(i - 1), n1 = ringSize(i);
    const int s0 = ringStart(i - 1), s1 = ringStart(i);
    int a = 0, b = 0;
    // The centre is a single vertex, not a polygon: ring 1 is a plain fan.
    const int innerSteps = i == 1 ? 0 : n0;
    while (a < innerSteps || b < n1)
    {
      const bool advanceOuter = b < n1 && (a == innerSteps || (b + 1) * n0 <= (a + 1) * n1);
      if (advanceOuter)
      {
        faces.Add(s0 + a % n0, s1 + b, s1 + (b + 1) % n1);
        ++b;
      }
      else
      {
        faces.Add(s0 + a, s1 + b % n1, s0 + (a + 1) % n0);
        ++a;
      }
    }
  }
  mesh.F = faces.ToMatrix();
  return mesh;
}

TriangleMesh MakeAnnulus(double innerRadius, double outerRadius, int rings, int segments)
{
  if (!(innerRadius > 0.0 && outerRadius > innerRadius) || rings < 1 || segments < 3)
  {
    throw std::invalid_argument("MakeAnnulus: need 0 < r_in < r_out, rings >= 1, segments >= 3");
  }
  TriangleMesh mesh;
  mesh.V.setZero((rings + 1) * segments, 3);
  for (int i = 0; i <= rings; ++i)
  {
    const double r = innerRadius + (outerRadius - innerRadius) * i / rings;
    for (int j = 0; j < segments; ++j)
    {
      const double angle = 2.0 * Pi * j / segments;
      mesh.V.row(i * segments + j) << r * std::cos(angle), r * std::sin(angle), 0.0;
    }
  }
  FaceList faces;
  AddGridFaces(faces, rings + 1, segments, true, false, false);
  mesh.F = faces.ToMatrix();
  return mesh;
}

TriangleMesh MakeDiskWithPolygonalHoles(const std::vector<Circle>& holes, int rings)
{
  const TriangleMesh disk = MakeDisk(rings);
  std::vector<bool> insideHole(disk.V.rows(), false);
  for (int v = 0; v < disk.NumberOfVertices(); ++v)
  {
    for (const Circle& hole : holes)
    {
      if (std::hypot(disk.V(v, 0) - hole.X, disk.V(v, 1) - hole.Y) < hole.Radius)
      {
        insideHole[v] = true;
      }
    }
  }
  FaceList faces;
  for (int f = 0; f < disk.NumberOfFaces(); ++f)
  {
    if (!insideHole[disk.F(f, 0)] && !insideHole[disk.F(f, 1)] && !insideHole[disk.F(f, 2)])
    {
      faces.Add(disk.F(f, 0), disk.F(f, 1), disk.F(f, 2));
    }
  }
  TriangleMesh mesh;
  mesh.V = disk.V;
  mesh.F = faces.ToMatrix();
  return RemoveUnreferencedVertices(mesh);
}

TriangleMesh MakeCircleDomain(
  const std::vector<Circle>& holes, double edgeLength, double outerRadius)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using VertexBase = CGAL::Delaunay_mesh_vertex_base_2<Kernel>;
  using FaceBase = CGAL::Delaunay_mesh_face_base_2<Kernel>;
  using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds>;
  using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
  using Point = CDT::Point;

  if (!(edgeLength > 0.0) || !(outerRadius > 0.0))
  {
    throw std::invalid_argument("MakeCircleDomain: edgeLength and outerRadius must be > 0");
  }
  std::vector<Circle> circles{ Circle{ 0.0, 0.0, outerRadius } };
  for (size_t h = 0; h < holes.size(); ++h)
  {
    const Circle& a = holes[h];
    if (!(a.Radius > 0.0) || std::hypot(a.X, a.Y) + a.Radius >= outerRadius)
    {
      throw std::invalid_argument("MakeCircleDomain: every hole must lie inside the outer circle");
    }
    for (size_t k = 0; k < h; ++k)
    {
      const Circle& b = holes[k];
      if (std::hypot(a.X - b.X, a.Y - b.Y) <= a.Radius + b.Radius)
      {
        throw std::invalid_argument("MakeCircleDomain: holes must be disjoint");
      }
    }
    circles.push_back(a);
  }

  // Boundary polygons inscribed in the circles, then Delaunay refinement of the
  // region outside the holes (seeds at the hole centres mark them as outside).
  CDT cdt;
  for (const Circle& circle : circles)
  {
    const int n = std::max(8, static_cast<int>(std::ceil(2.0 * Pi * circle.Radius / edgeLength)));
    std::vector<CDT::Vertex_handle> ring;
    for (int j = 0; j < n; ++j)
    {
      const double angle = 2.0 * Pi * j / n;
      ring.push_back(cdt.insert(Point(
        circle.X + circle.Radius * std::cos(angle), circle.Y + circle.Radius * std::sin(angle))));
    }
    for (int j = 0; j < n; ++j)
    {
      cdt.insert_constraint(ring[j], ring[(j + 1) % n]);
    }
  }
  std::list<Point> seeds;
  for (const Circle& hole : holes)
  {
    seeds.emplace_back(hole.X, hole.Y);
  }
  CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Criteria(0.125, edgeLength));

  std::map<CDT::Vertex_handle, int> index;
  FaceList faces;
  std::vector<Eigen::Vector3d> points;
  std::vector<bool> onBoundary;
  auto indexOf = [&](CDT::Vertex_handle v)
  {
    auto inserted = index.emplace(v, static_cast<int>(points.size()));
    if (inserted.second)
    {
      points.emplace_back(v->point().x(), v->point().y(), 0.0);
      onBoundary.push_back(false);
    }
    return inserted.first->second;
  };
  for (auto face = cdt.finite_faces_begin(); face != cdt.finite_faces_end(); ++face)
  {
    if (!face->is_in_domain())
    {
      continue;
    }
    const int a = indexOf(face->vertex(0));
    const int b = indexOf(face->vertex(1));
    const int c = indexOf(face->vertex(2));
    faces.Add(a, b, c);
    for (int k = 0; k < 3; ++k)
    {
      if (face->is_constrained(k))
      {
        onBoundary[indexOf(face->vertex((k + 1) % 3))] = true;
        onBoundary[indexOf(face->vertex((k + 2) % 3))] = true;
      }
    }
  }
  // Refinement splits encroached boundary segments at their midpoints, slightly
  // inside the circle: push those points back onto their circle.
  for (size_t v = 0; v < points.size(); ++v)
  {
    if (!onBoundary[v])
    {
      continue;
    }
    const Circle* nearest = nullptr;
    double nearestGap = 0.0;
    for (const Circle& circle : circles)
    {
      const double gap =
        std::abs(std::hypot(points[v].x() - circle.X, points[v].y() - circle.Y) - circle.Radius);
      if (!nearest || gap < nearestGap)
      {
        nearest = &circle;
        nearestGap = gap;
      }
    }
    const double angle = std::atan2(points[v].y() - nearest->Y, points[v].x() - nearest->X);
    points[v].x() = nearest->X + nearest->Radius * std::cos(angle);
    points[v].y() = nearest->Y + nearest->Radius * std::sin(angle);
  }
  TriangleMesh mesh;
  mesh.V.resize(points.size(), 3);
  for (size_t v = 0; v < points.size(); ++v)
  {
    mesh.V.row(v) = points[v].transpose();
  }
  mesh.F = faces.ToMatrix();
  return mesh;
}

TriangleMesh MakeSquareGrid(int nx, int ny)
{
  TriangleMesh mesh;
  mesh.V.setZero((nx + 1) * (ny + 1), 3);
  for (int i = 0; i <= ny; ++i)
  {
    for (int j = 0; j <= nx; ++j)
    {
      mesh.V.row(i * (nx + 1) + j) << static_cast<double>(j) / nx, static_cast<double>(i) / ny, 0.0;
    }
  }
  // Rows go up (+y), columns right (+x): d(x) x d(y) = +z, counter-clockwise.
  FaceList faces;
  faces.Faces.reserve(2 * static_cast<size_t>(nx) * ny);
  AddGridFaces(faces, ny + 1, nx + 1, false, false, true);
  mesh.F = faces.ToMatrix();
  return mesh;
}

TriangleMesh MakeCylinder(double radius, double height, int around, int along)
{
  TriangleMesh mesh;
  mesh.V.resize((along + 1) * around, 3);
  for (int i = 0; i <= along; ++i)
  {
    for (int j = 0; j < around; ++j)
    {
      const double angle = 2.0 * Pi * j / around;
      mesh.V.row(i * around + j) << radius * std::cos(angle), radius * std::sin(angle),
        height * i / along;
    }
  }
  FaceList faces;
  AddGridFaces(faces, along + 1, around, true, false, true);
  mesh.F = faces.ToMatrix();
  return mesh;
}

TriangleMesh MakeClosedTube(double height, int around)
{
  const int along = static_cast<int>(std::lround(height * around / (2.0 * Pi)));
  TriangleMesh mesh = MakeCylinder(1.0, height, around, along);
  MeshTopology topology(mesh.NumberOfVertices(), mesh.F);
  // The loop of the top ring (z = height).
  std::vector<int> top;
  for (const std::vector<int>& loop : topology.BoundaryLoops())
  {
    if (mesh.V(loop[0], 2) > 0.5 * height)
    {
      top = loop;
    }
  }
  const int centre = mesh.NumberOfVertices();
  mesh.V.conservativeResize(centre + 1, Eigen::NoChange);
  mesh.V.row(centre) << 0.0, 0.0, height + 0.5;
  const Eigen::Index faces = mesh.F.rows();
  mesh.F.conservativeResize(faces + static_cast<Eigen::Index>(top.size()), Eigen::NoChange);
  for (size_t t = 0; t < top.size(); ++t)
  {
    // The loop runs a -> b with the tube on its left: the cap is on its right.
    mesh.F.row(faces + static_cast<Eigen::Index>(t)) << top[(t + 1) % top.size()], top[t], centre;
  }
  return mesh;
}

TriangleMesh MakeIcosphere(int subdivisions, double radius)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> points = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 },
    { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 },
    { -t, 0, -1 }, { -t, 0, 1 } };
  std::vector<Eigen::Vector3i> faces = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 },
    { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 },
    { 8, 6, 7 }, { 9, 8, 1 } };
  for (int s = 0; s < subdivisions; ++s)
  {
    // One midpoint per edge, shared by both faces of the edge.
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b)
    {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto found = midpoints.find(key);
      if (found != midpoints.end())
      {
        return found->second;
      }
      points.push_back(0.5 * (points[a] + points[b]));
      const int id = static_cast<int>(points.size()) - 1;
      midpoints.emplace(key, id);
      return id;
    };
    std::vector<Eigen::Vector3i> refined;
    for (const Eigen::Vector3i& f : faces)
    {
      const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      refined.emplace_back(f[0], ab, ca);
      refined.emplace_back(f[1], bc, ab);
      refined.emplace_back(f[2], ca, bc);
      refined.emplace_back(ab, bc, ca);
    }
    faces.swap(refined);
  }
  TriangleMesh mesh;
  mesh.V.resize(points.size(), 3);
  for (size_t v = 0; v < points.size(); ++v)
  {
    mesh.V.row(v) = radius * points[v].normalized().transpose();
  }
  mesh.F.resize(faces.size(), 3);
  for (size_t f = 0; f < faces.size(); ++f)
  {
    mesh.F.row(f) = faces[f].transpose();
  }
  OrientFacesOutward(mesh, [](const Eigen::Vector3d& p) { return p; });
  return mesh;
}

TriangleMesh MakeTorus(double majorRadius, double minorRadius, int around, int tube)
{
  TriangleMesh mesh;
  mesh.V.resize(around * tube, 3);
  for (int i = 0; i < around; ++i)
  {
    const double theta = 2.0 * Pi * i / around;
    for (int j = 0; j < tube; ++j)
    {
      const double phi = 2.0 * Pi * j / tube;
      const double rho = majorRadius + minorRadius * std::cos(phi);
      mesh.V.row(i * tube + j) << rho * std::cos(theta), rho * std::sin(theta),
        minorRadius * std::sin(phi);
    }
  }
  // Rows = theta, columns = phi: d(theta) x d(phi) points out of the tube.
  FaceList faces;
  AddGridFaces(faces, around, tube, true, true, false);
  mesh.F = faces.ToMatrix();
  return mesh;
}

TriangleMesh MakeTwoDisjointDisks(int rings)
{
  const TriangleMesh disk = MakeDisk(rings);
  return AppendMeshes(disk, Translated(disk, 3.0, 0.0, 0.0));
}

TriangleMesh MakeNonManifoldFan()
{
  TriangleMesh mesh;
  mesh.V.resize(5, 3);
  mesh.V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1;
  mesh.F.resize(3, 3);
  mesh.F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  return mesh;
}

TriangleMesh MakePinchedDisks(int rings)
{
  const TriangleMesh disk = MakeDisk(rings);
  TriangleMesh mesh = AppendMeshes(disk, Translated(disk, 2.0, 0.0, 0.0));
  // Outer ring starts at index 1 + 3 rings (rings - 1) with angle 0; angle pi is 3 rings later.
  const int outerStart = 1 + 3 * rings * (rings - 1);
  const int touchingFirst = outerStart;
  const int touchingSecond = disk.NumberOfVertices() + outerStart + 3 * rings;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (mesh.F(f, k) == touchingSecond)
      {
        mesh.F(f, k) = touchingFirst;
      }
    }
  }
  return RemoveUnreferencedVertices(mesh);
}

TriangleMesh MakeColonTube(const ColonTubeParameters& p)
{
  TriangleMesh mesh;
  mesh.V.resize((p.Along + 1) * p.Around, 3);
  for (int i = 0; i <= p.Along; ++i)
  {
    const double t = static_cast<double>(i) / p.Along;
    const Eigen::Vector3d centre(p.Length * t, p.BendAmplitude * std::sin(2.0 * Pi * t), 0.0);
    const Eigen::Vector3d tangent =
      Eigen::Vector3d(p.Length, 2.0 * Pi * p.BendAmplitude * std::cos(2.0 * Pi * t), 0.0)
        .normalized();
    // The centreline is planar, so (in-plane normal, z) is a twist-free frame.
    const Eigen::Vector3d normal(-tangent.y(), tangent.x(), 0.0);
    const Eigen::Vector3d binormal(0.0, 0.0, 1.0);
    const double fold = 1.0 + p.FoldDepth * std::sin(2.0 * Pi * p.Haustra * t);
    for (int j = 0; j < p.Around; ++j)
    {
      const double theta = 2.0 * Pi * j / p.Around;
      double crease = 0.0;
      for (int k = 0; k < p.Taeniae; ++k)
      {
        // Angular distance to the crease, wrapped to [-pi, pi].
        double d = std::remainder(theta - 2.0 * Pi * k / p.Taeniae, 2.0 * Pi);
        crease += std::exp(-(d / p.TaeniaWidth) * (d / p.TaeniaWidth));
      }
      const double r = p.Radius * fold * (1.0 - p.TaeniaDepth * crease);
      mesh.V.row(i * p.Around + j) =
        (centre + r * (std::cos(theta) * normal + std::sin(theta) * binormal)).transpose();
    }
  }
  // d(theta) x d(t) = cos(theta) normal + sin(theta) binormal: outward.
  FaceList faces;
  AddGridFaces(faces, p.Along + 1, p.Around, true, false, true);
  mesh.F = faces.ToMatrix();
  return mesh;
}

void FlipFaces(TriangleMesh& mesh, const std::vector<int>& faces)
{
  for (int f : faces)
  {
    std::swap(mesh.F(f, 1), mesh.F(f, 2));
  }
}

TriangleMesh AppendMeshes(const TriangleMesh& a, const TriangleMesh& b)
{
  TriangleMesh mesh;
  mesh.V.resize(a.V.rows() + b.V.rows(), 3);
  mesh.V << a.V, b.V;
  mesh.F.resize(a.F.rows() + b.F.rows(), 3);
  mesh.F << a.F, (b.F.array() + a.NumberOfVertices()).matrix();
  return mesh;
}

TriangleMesh Translated(const TriangleMesh& mesh, double dx, double dy, double dz)
{
  TriangleMesh moved = mesh;
  moved.V.rowwise() += Eigen::RowVector3d(dx, dy, dz);
  return moved;
}

TriangleMesh RigidlyMovedAndScaled(const TriangleMesh& mesh, double scale)
{
  TriangleMesh out = mesh;
  const Eigen::Matrix3d R =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  const Eigen::RowVector3d t(12.0, -3.5, 40.0);
  for (Eigen::Index i = 0; i < out.V.rows(); ++i)
  {
    out.V.row(i) = scale * (R * mesh.V.row(i).transpose()).transpose() + t;
  }
  return out;
}

TriangleMesh SplitFacesAtCentroids(const TriangleMesh& mesh, const std::vector<int>& faces)
{
  TriangleMesh out = mesh;
  const Eigen::Index nv = mesh.V.rows(), nf = mesh.F.rows();
  const Eigen::Index count = static_cast<Eigen::Index>(faces.size());
  out.V.conservativeResize(nv + count, Eigen::NoChange);
  out.F.conservativeResize(nf + 2 * count, Eigen::NoChange);
  for (Eigen::Index k = 0; k < count; ++k)
  {
    const int f = faces[k];
    const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
    const int centre = static_cast<int>(nv + k);
    out.V.row(centre) = (mesh.V.row(a) + mesh.V.row(b) + mesh.V.row(c)) / 3.0;
    out.F.row(f) << a, b, centre;
    out.F.row(nf + 2 * k) << b, c, centre;
    out.F.row(nf + 2 * k + 1) << c, a, centre;
  }
  return out;
}

TriangleMesh RemoveFaces(const TriangleMesh& mesh, const std::vector<int>& faces)
{
  std::vector<bool> removed(static_cast<std::size_t>(mesh.F.rows()), false);
  for (int f : faces)
  {
    removed[f] = true;
  }
  TriangleMesh out;
  out.V = mesh.V;
  out.F.resize(
    mesh.F.rows() - static_cast<Eigen::Index>(std::count(removed.begin(), removed.end(), true)), 3);
  for (Eigen::Index f = 0, row = 0; f < mesh.F.rows(); ++f)
  {
    if (!removed[f])
    {
      out.F.row(row++) = mesh.F.row(f);
    }
  }
  return out;
}

TriangleMesh RemoveUnreferencedVertices(const TriangleMesh& mesh)
{
  std::vector<int> newIndex(mesh.V.rows(), -1);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      newIndex[mesh.F(f, k)] = 0;
    }
  }
  int count = 0;
  for (int& index : newIndex)
  {
    if (index == 0)
    {
      index = count++;
    }
  }
  TriangleMesh compact;
  compact.V.resize(count, mesh.V.cols());
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    if (newIndex[v] >= 0)
    {
      compact.V.row(newIndex[v]) = mesh.V.row(v);
    }
  }
  compact.F.resize(mesh.F.rows(), 3);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      compact.F(f, k) = newIndex[mesh.F(f, k)];
    }
  }
  return compact;
}

} // namespace synthetic
} // namespace omtparam
