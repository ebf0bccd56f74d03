// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_INTERNAL_FACE_GRAPH_ADAPTOR_H
#define CGAL_MESH_BACKTRACKING_INTERNAL_FACE_GRAPH_ADAPTOR_H

#include <CGAL/Mesh_backtracking/internal/Cavity_engine.h>
#include <CGAL/Mesh_backtracking/internal/Disk_topology.h>
#include <CGAL/Mesh_backtracking/internal/Element_set.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/assertions.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/enum.h>
#include <CGAL/version.h>

#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(6, 0, 0)
#include <CGAL/AABB_traits_3.h>
#include <CGAL/AABB_triangle_primitive_3.h>
#else
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>
#endif

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {

// Free BGL functions called through ADL, from outside the adaptor whose members of the same names
// would hide them (and so that the graph traits may be included after this file).
template <class H, class G> auto bgl_source(H h, const G& g) { return source(h, g); }
template <class H, class G> auto bgl_target(H h, const G& g) { return target(h, g); }
template <class H, class G> auto bgl_face(H h, const G& g) { return face(h, g); }
template <class H, class G> auto bgl_edge(H h, const G& g) { return edge(h, g); }
template <class H, class G> bool bgl_is_border(H h, const G& g) { return is_border(h, g); }

// The key of a face graph descriptor: its index plus one when it has one (`Surface_mesh`), else
// its address (`Polyhedron_3`).
template <class D, class = void>
struct Has_index : std::false_type {};
template <class D>
struct Has_index<D, std::void_t<decltype(std::declval<const D&>().idx())>> : std::true_type {};

template <class D>
std::uint64_t descriptor_key(const D& d)
{
  if constexpr(Has_index<D>::value) return static_cast<std::uint64_t>(d.idx()) + 1;
  else return address_key(d);
}

/*
  The adaptor of `Cavity_engine` for a triangle mesh (a model of `MutableFaceGraph`:
  `Surface_mesh`, `Polyhedron_3`, ...). A region is a surface patch (`face_patch_map`); border
  edges and edges of `EdgeMap` are constraints, and so are patch boundaries (the faces on the
  other side belong to another region); vertices of `VertexMap` are never removed. The local
  vertex k of a face is the source of the k-th halfedge from `halfedge(f)`; facet i, the edge
  opposite vertex i, is the halfedge from vertex i + 1 to vertex i + 2.

  Geometry: the plane of a cavity (its `Frame`) goes through the average of its vertices,
  orthogonal to its area-weighted average normal; the cavity is refused when its normals are too
  spread out for a plane to represent it (the resultant of the area-weighted unit normals is
  shorter than cos(max angle) times the area). Points are projected onto that plane in double and
  the exact `Orientation_2` of the kernel decides on the projected doubles. The new vertex is the
  point of the plane lifted to 3D and moved to the closest point of the input surface (an AABB
  tree of a copy of the input triangles), unless the input triangle there faces away from the
  plane by more than the maximum angle (the closest point may be on another sheet of the surface,
  across a thin part); its image in the plane is computed again from its final coordinates. Each new triangle's normal must be within the maximum angle of the plane's normal
  and of the average normal of the replaced triangles it overlaps in the plane (weighted by the
  overlapping area), so that the star neither folds over nor tilts away from the surface; the star
  must turn once around its apex; and the centroid of each new triangle and the midpoint of each
  new edge must be within the maximum relative deviation times the triangle's longest edge (the
  edge's length) of the input surface, so that the star does not cut across a curved or creased
  part of it. The frame is the grower's, so that regions can be grown concurrently. The star is
  built with CGAL's Euler operations (see `commit()`).
*/
template <class TriangleMesh, class VertexPointMap, class GeomTraits, class EdgeMap, class VertexMap, class PatchMap>
class Face_graph_adaptor
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;

public:
  typedef typename Graph_traits::face_descriptor Element;
  typedef typename Graph_traits::face_descriptor Face;
  typedef typename Graph_traits::halfedge_descriptor Halfedge;
  typedef typename Graph_traits::vertex_descriptor Vertex;
  typedef typename Graph_traits::edge_descriptor Mesh_edge;
  typedef typename boost::property_traits<PatchMap>::value_type Region_index;
  typedef typename GeomTraits::Point_3 Point;
  typedef typename GeomTraits::Point_2 Plane_point;
  typedef typename GeomTraits::Triangle_3 Triangle_3;
  typedef std::pair<Element, int> Edge;
  typedef Key_hash<Face_graph_adaptor> Element_hash;
  typedef Disk_topology<Element, Vertex> Topology;

  static constexpr int dimension = 2;
  static constexpr int number_of_ridges = 3; // the vertices
  static constexpr bool has_plane_map = true;
  static constexpr bool checks_stars = true;

private:
  typedef typename std::vector<Triangle_3>::const_iterator Triangle_iterator;
#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(6, 0, 0)
  typedef CGAL::AABB_triangle_primitive_3<GeomTraits, Triangle_iterator> Primitive;
  typedef CGAL::AABB_traits_3<GeomTraits, Primitive> AABB_traits;
#else
  typedef CGAL::AABB_triangle_primitive<GeomTraits, Triangle_iterator> Primitive;
  typedef CGAL::AABB_traits<GeomTraits, Primitive> AABB_traits;
#endif
  typedef CGAL::AABB_tree<AABB_traits> Tree;

  struct V3
  {
    double x, y, z;
  };
  static V3 sub(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  static double dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
  static V3 cross(const V3& a, const V3& b)
  {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  }
  static double norm(const V3& a) { return std::sqrt(dot(a, a)); }
  static V3 v3(const Point& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}; }

  struct Old_face
  {
    std::array<std::array<double, 2>, 3> p; // counter-clockwise in the plane
    V3 n;                                   // unit normal (0 if degenerate)
  };

public:
  // The plane of a region, and the replaced triangles seen in it.
  struct Frame
  {
    V3 o = {0, 0, 0}, n = {0, 0, 1}, u = {1, 0, 0}, v = {0, 1, 0};
    std::vector<Old_face> old;
  };

  Face_graph_adaptor(TriangleMesh& tm, VertexPointMap vpm, const GeomTraits& gt, EdgeMap edges, VertexMap vertices,
                     PatchMap patches, bool has_vertices, double maximum_normal_angle_degrees,
                     double maximum_relative_deviation)
    : m_tm(tm), m_vpm(vpm), m_gt(gt), m_edges(edges), m_vertices(vertices), m_patches(patches),
      m_has_vertices(has_vertices), m_cos_max(std::cos(maximum_normal_angle_degrees * CGAL_PI / 180.)),
      m_max_deviation(maximum_relative_deviation)
  {
    for(Face f : faces(m_tm)) {
      const Halfedge h = halfedge(f, m_tm);
      m_triangles.push_back(Triangle_3(point(bgl_source(h, m_tm)), point(bgl_target(h, m_tm)),
                                       point(bgl_target(next(h, m_tm), m_tm))));
    }
    if(!m_triangles.empty()) {
      m_tree.insert(m_triangles.begin(), m_triangles.end());
      m_tree.build();
      m_tree.accelerate_distance_queries();
    }
  }

  Element null_element() const { return Graph_traits::null_face(); }
  Vertex null_vertex() const { return Graph_traits::null_vertex(); }
  static std::uint64_t element_key(Element f) { return descriptor_key(f); }
  static std::uint64_t vertex_key(Vertex v) { return descriptor_key(v); }

  template <class F>
  void for_each_element(F f) const
  {
    for(Face fh : faces(m_tm)) f(fh);
  }

  bool is_changeable(Element f) const { return f != null_element(); }
  Region_index region(Element f) const { return get(m_patches, f); }

  // The halfedge of `f` from its vertex k to its vertex k + 1.
  Halfedge halfedge_from(Element f, int k) const
  {
    Halfedge h = halfedge(f, m_tm);
    for(int i = 0; i < k; ++i) h = next(h, m_tm);
    return h;
  }
  // The halfedge of facet i (opposite vertex i).
  Halfedge facet_halfedge(Element f, int i) const { return halfedge_from(f, (i + 1) % 3); }

  Vertex vertex(Element f, int k) const { return bgl_source(halfedge_from(f, k), m_tm); }
  Element neighbor(Element f, int i) const { return bgl_face(opposite(facet_halfedge(f, i), m_tm), m_tm); }
  Point point(Vertex v) const { return get(m_vpm, v); }
  CGAL::Comparison_result compare(const Point& p, const Point& q) const { return m_gt.compare_xyz_3_object()(p, q); }
  CGAL::Orientation orientation(const std::array<Plane_point, 3>& p) const
  {
    return m_gt.orientation_2_object()(p[0], p[1], p[2]);
  }

  bool is_facet_constrained(Element f, int i) const { return get(m_edges, bgl_edge(facet_halfedge(f, i), m_tm)); }
  bool has_vertex_constraints() const { return m_has_vertices; }
  bool is_vertex_removable(Vertex v) const { return !m_has_vertices || !get(m_vertices, v); }
  // The ridges of a triangle are its vertices: their constraints are the vertex constraints.
  bool has_ridge_constraints() const { return false; }
  bool is_ridge_constrained(Element, int) const { return false; }

  // The faces around vertex `k` of `f`, from `f`, null in a border gap.
  void ring(Element f, int k, std::vector<Element>& out) const
  {
    out.clear();
    const Vertex v = vertex(f, k);
    Halfedge h = halfedge(f, m_tm);
    while(bgl_target(h, m_tm) != v) h = next(h, m_tm);
    for(Halfedge g : halfedges_around_target(h, m_tm)) out.push_back(bgl_face(g, m_tm));
  }

  Cavity_topology check_topology(const std::vector<Element>& cells, const std::vector<Edge>& boundary,
                                 Topology& t) const
  {
    return check_disk(*this, cells, boundary, t);
  }

  bool set_frame(const std::vector<Element>& cavity, Frame& fr) const
  {
    V3 n = {0, 0, 0}, o = {0, 0, 0}, r = {0, 0, 0};
    double area = 0;
    for(Face f : cavity) {
      const V3 a = v3(point(vertex(f, 0))), b = v3(point(vertex(f, 1))), c = v3(point(vertex(f, 2)));
      const V3 nf = cross(sub(b, a), sub(c, a));
      const double l = norm(nf);
      n = {n.x + nf.x, n.y + nf.y, n.z + nf.z};
      area += l;
      if(l > 0) r = {r.x + nf.x, r.y + nf.y, r.z + nf.z};
      o = {o.x + a.x + b.x + c.x, o.y + a.y + b.y + c.y, o.z + a.z + b.z + c.z};
    }
    const double ln = norm(n);
    if(!(area > 0) || !(ln > 0) || !std::isfinite(ln) || norm(r) < m_cos_max * area) return false;
    const double k = 1. / (3. * static_cast<double>(cavity.size()));
    fr.o = {o.x * k, o.y * k, o.z * k};
    fr.n = {n.x / ln, n.y / ln, n.z / ln};
    // u: orthogonal to n, built from the axis least aligned with n; v = n x u.
    const double ax = std::abs(fr.n.x), ay = std::abs(fr.n.y), az = std::abs(fr.n.z);
    const V3 e = (ax <= ay && ax <= az) ? V3{1, 0, 0} : (ay <= az ? V3{0, 1, 0} : V3{0, 0, 1});
    V3 u = cross(fr.n, e);
    const double lu = norm(u);
    fr.u = {u.x / lu, u.y / lu, u.z / lu};
    fr.v = cross(fr.n, fr.u);

    fr.old.clear();
    for(Face f : cavity) {
      Old_face of;
      V3 p3[3];
      for(int i = 0; i < 3; ++i) {
        p3[i] = v3(point(vertex(f, i)));
        const V3 d = sub(p3[i], fr.o);
        of.p[i] = {dot(d, fr.u), dot(d, fr.v)};
      }
      if(signed_area(of.p[0], of.p[1], of.p[2]) < 0) std::swap(of.p[1], of.p[2]);
      const V3 nf = cross(sub(p3[1], p3[0]), sub(p3[2], p3[0]));
      const double l = norm(nf);
      of.n = l > 0 ? V3{nf.x / l, nf.y / l, nf.z / l} : V3{0, 0, 0};
      fr.old.push_back(of);
    }
    return true;
  }

  Plane_point to_plane(const Frame& fr, const Point& p) const
  {
    const V3 d = sub(v3(p), fr.o);
    return Plane_point(dot(d, fr.u), dot(d, fr.v));
  }

  bool realize(const Frame& fr, const Plane_point& c, Point& p, Plane_point& c2) const
  {
    if(m_triangles.empty()) return false;
    const double x = CGAL::to_double(c.x()), y = CGAL::to_double(c.y());
    const Point lifted(fr.o.x + x * fr.u.x + y * fr.v.x, fr.o.y + x * fr.u.y + y * fr.v.y,
                       fr.o.z + x * fr.u.z + y * fr.v.z);
    const auto closest = m_tree.closest_point_and_primitive(lifted);
    // The input triangle the point lands on must face the way the region does: the closest point
    // may lie on another sheet of the surface (the other side of a thin blade), where a vertex
    // would make the surface cross itself.
    const Triangle_3& t = *closest.second;
    const V3 nt = cross(sub(v3(t[1]), v3(t[0])), sub(v3(t[2]), v3(t[0])));
    const double lt = norm(nt);
    if(!(lt > 0) || dot(nt, fr.n) < m_cos_max * lt) return false;
    p = closest.first;
    c2 = to_plane(fr, p);
    return true;
  }

  // The normals of the new triangles, and one turn around the apex.
  template <class Star>
  bool is_star_valid(const Frame& fr, const Star& star) const
  {
    double turn = 0.;
    for(std::size_t k = 0; k < star.size(); ++k) {
      const int a = star.apex_index(k);
      const std::array<Point, 3> p = star.points(k);
      const std::array<Plane_point, 3> q = star.plane_points(k);
      const V3 pa = v3(p[a]), pb = v3(p[(a + 1) % 3]), pc = v3(p[(a + 2) % 3]);
      const V3 nt = cross(sub(pb, pa), sub(pc, pa));
      const double lt = norm(nt);
      if(!(lt > 0) || dot(nt, fr.n) < m_cos_max * lt) return false;
      std::array<std::array<double, 2>, 3> t;
      for(int j = 0; j < 3; ++j)
        t[j] = {CGAL::to_double(q[(a + j) % 3].x()), CGAL::to_double(q[(a + j) % 3].y())};
      V3 w = {0, 0, 0};
      for(const Old_face& of : fr.old) {
        const double ar = overlap_area(t, of.p);
        w = {w.x + ar * of.n.x, w.y + ar * of.n.y, w.z + ar * of.n.z};
      }
      const double lw = norm(w);
      if(!(lw > 0) || dot(nt, w) < m_cos_max * lt * lw) return false;
      // The angle at the apex, in (0, pi) for a counter-clockwise triangle.
      const double ux = t[1][0] - t[0][0], uy = t[1][1] - t[0][1], vx = t[2][0] - t[0][0], vy = t[2][1] - t[0][1];
      turn += std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
    }
    // The fan of a boundary vertex turns by less than a full turn, the star of a new vertex once.
    return turn < (star.is_new_vertex() ? 3. : 2.) * CGAL_PI;
  }

  // Distance to the input surface: the centroid of every new triangle, and the midpoint of its
  // edge from the apex, within a fraction of the triangle's (the edge's) length.
  template <class Star>
  bool is_star_close(const Frame&, const Star& star) const
  {
    const double k2 = m_max_deviation * m_max_deviation;
    for(std::size_t k = 0; k < star.size(); ++k) {
      const int i = star.apex_index(k);
      const std::array<Point, 3> p = star.points(k);
      const V3 pa = v3(p[i]), a = v3(p[(i + 1) % 3]), b = v3(p[(i + 2) % 3]);
      const double la = dot(sub(a, pa), sub(a, pa)), lb = dot(sub(b, pa), sub(b, pa)), lab = dot(sub(a, b), sub(a, b));
      const Point c((pa.x + a.x + b.x) / 3., (pa.y + a.y + b.y) / 3., (pa.z + a.z + b.z) / 3.);
      if(CGAL::to_double(m_tree.squared_distance(c)) > k2 * (std::max)(la, (std::max)(lb, lab))) return false;
      const Point m((pa.x + a.x) / 2., (pa.y + a.y) / 2., (pa.z + a.z) / 2.);
      if(CGAL::to_double(m_tree.squared_distance(m)) > k2 * la) return false;
    }
    return true;
  }

  // A diagonal a-b of the fan must not duplicate an edge kept outside the cavity.
  bool can_connect(Vertex a, Vertex b, const std::vector<Element>& cavity) const
  {
    const auto h = halfedge(a, b, m_tm);
    if(!h.second) return true;
    const Face f = bgl_face(h.first, m_tm), g = bgl_face(opposite(h.first, m_tm), m_tm);
    return std::find(cavity.begin(), cavity.end(), f) != cavity.end() &&
           std::find(cavity.begin(), cavity.end(), g) != cavity.end();
  }

  /*
    Replaces the cavity by the star of `new_point` (apex null) or of the cycle vertex `apex`, with
    CGAL's Euler operations. Returns the number of vertices removed.
    1. each interior vertex is removed with `Euler::remove_center_vertex()`, which merges the
       faces around it. The vertices are removed farthest from the cycle first (distance in edges
       of the cavity): then the faces around each are distinct when it is removed. (Were a merged
       face, the union of the stars of a connected set C of removed vertices, around `v` twice, a
       cycle through `v` and C would enclose a neighbour of `v` that is not removed yet although
       it is farther from the cycle than `v`: every path from it to the cycle goes through `v` or
       C, whose vertices are no closer to the cycle than `v`.)
    2. the interior edges left join two cycle vertices: they cut the disk into faces whose
       adjacency is a tree, and `Euler::join_face()` across each of them (never a face with
       itself) leaves one face bounded by the cycle.
    3. `Euler::add_center_vertex()` puts the new vertex in that face, or a fan of
       `Euler::split_face()` from the apex cuts it into triangles.
    These operations remove only interior edges of the cavity and create only spokes and
    diagonals: the halfedges of the cycle stay (so do their edges' values in the user's edge maps)
    and each new triangle is the face of one of them. The edge and vertex maps are not written: a
    new element may reuse the index (the address) of a removed one, even one removed by this
    commit; a `Surface_mesh` then resets its properties to their default value, and a map keyed by
    descriptors (the dynamic maps of a `Polyhedron_3`) may give the value of the removed element,
    an interior edge or vertex of a cavity, which was not constrained (the engine never lets a
    constrained edge or vertex become interior to a cavity). The new faces get the patch of the
    cavity.
  */
  std::size_t commit(const std::vector<Face>& cavity, const std::vector<Edge>&, const Topology& t, Vertex apex,
                     const Point& new_point, std::vector<Face>& new_faces)
  {
    m_cycle.clear();
    for(const Edge& e : t.cycle) m_cycle.push_back(facet_halfedge(e.first, e.second));
    const std::vector<Halfedge>& cycle = m_cycle;
    const std::vector<Vertex>& interior = t.interior;
    const std::size_t B = cycle.size(), I = interior.size();
    std::size_t apex_index = B; // B: a new vertex
    for(std::size_t b = 0; b < B && apex != null_vertex(); ++b)
      if(bgl_source(cycle[b], m_tm) == apex) apex_index = b;
    const Region_index r = region(cavity.front());
    auto in_cavity = [&](Face f) { return std::find(cavity.begin(), cavity.end(), f) != cavity.end(); };
    auto interior_index = [&](Vertex v) {
      return static_cast<std::size_t>(std::find(interior.begin(), interior.end(), v) - interior.begin());
    };

    // Read before anything changes: the interior edges between two cycle vertices (one halfedge
    // each), and the halfedge of each cycle vertex if it is not on an interior edge.
    m_chords.clear();
    for(Face f : cavity)
      for(Halfedge h : halfedges_around_face(halfedge(f, m_tm), m_tm)) {
        const Halfedge o = opposite(h, m_tm);
        if(in_cavity(bgl_face(o, m_tm)) && interior_index(bgl_source(h, m_tm)) == I &&
           interior_index(bgl_target(h, m_tm)) == I && std::find(m_chords.begin(), m_chords.end(), o) == m_chords.end())
          m_chords.push_back(h);
      }
    m_vertex_halfedges.resize(B);
    for(std::size_t b = 0; b < B; ++b) {
      const Halfedge h = halfedge(bgl_target(cycle[b], m_tm), m_tm);
      m_vertex_halfedges[b] = std::make_pair(
        h, !(in_cavity(bgl_face(h, m_tm)) && in_cavity(bgl_face(opposite(h, m_tm), m_tm))));
    }

    // 1. The interior vertices, farthest from the cycle first (breadth-first levels; the cavity
    // is connected, so every interior vertex is reached).
    m_distance.assign(I, 0);
    std::size_t reached = 0;
    for(int d = 1; reached < I; ++d) {
      const std::size_t reached_before = reached;
      for(std::size_t i = 0; i < I; ++i) {
        if(m_distance[i] != 0) continue;
        for(Halfedge g : halfedges_around_target(halfedge(interior[i], m_tm), m_tm)) {
          const std::size_t j = interior_index(bgl_source(g, m_tm));
          if(j == I ? d == 1 : d > 1 && m_distance[j] == d - 1) { // 0: not reached yet
            m_distance[i] = d;
            ++reached;
            break;
          }
        }
      }
      CGAL_assertion(reached > reached_before);
      if(reached == reached_before) break;
    }
    m_removal_order.resize(I);
    for(std::size_t i = 0; i < I; ++i) m_removal_order[i] = i;
    std::stable_sort(m_removal_order.begin(), m_removal_order.end(),
                     [&](std::size_t a, std::size_t b) { return m_distance[a] > m_distance[b]; });
    for(std::size_t i : m_removal_order) {
      const Vertex v = interior[i];
      CGAL_assertion(has_distinct_faces(v));
      CGAL::Euler::remove_center_vertex(halfedge(v, m_tm), m_tm);
    }

    // 2. One face bounded by the cycle.
    for(Halfedge h : m_chords) {
      CGAL_assertion(bgl_face(h, m_tm) != bgl_face(opposite(h, m_tm), m_tm));
      CGAL::Euler::join_face(h, m_tm);
    }
#if !defined(CGAL_NO_ASSERTIONS)
    for(std::size_t b = 0; b < B; ++b) {
      CGAL_assertion(next(cycle[b], m_tm) == cycle[(b + 1) % B]);
      CGAL_assertion(bgl_face(cycle[b], m_tm) == bgl_face(cycle[0], m_tm));
    }
#endif

    // 3. The star.
    if(apex_index == B) {
      const Halfedge h = CGAL::Euler::add_center_vertex(cycle[0], m_tm);
      put(m_vpm, bgl_target(h, m_tm), new_point);
    } else {
      const Halfedge into_apex = cycle[(apex_index + B - 1) % B];
      for(std::size_t k = 1; k + 2 < B; ++k) CGAL::Euler::split_face(cycle[(apex_index + k) % B], into_apex, m_tm);
    }

    // Cycle vertices: the halfedge they had if it is still there, else an incoming border
    // halfedge if they are on the border (as `Surface_mesh` expects), else `cycle[b]`.
    for(std::size_t b = 0; b < B; ++b) {
      const Vertex v = bgl_target(cycle[b], m_tm);
      if(m_vertex_halfedges[b].second) {
        set_halfedge(v, m_vertex_halfedges[b].first, m_tm);
        continue;
      }
      set_halfedge(v, cycle[b], m_tm);
      for(Halfedge g : halfedges_around_target(cycle[b], m_tm))
        if(bgl_is_border(g, m_tm)) {
          set_halfedge(v, g, m_tm);
          break;
        }
    }

    // The new faces, in the order of the cycle, each with its cycle halfedge as its halfedge.
    for(std::size_t b = 0; b < B; ++b) {
      if(apex_index < B && (b == apex_index || (b + 1) % B == apex_index)) continue;
      const Face f = bgl_face(cycle[b], m_tm);
      CGAL_assertion(next(next(next(cycle[b], m_tm), m_tm), m_tm) == cycle[b]);
      set_halfedge(f, cycle[b], m_tm);
      put(m_patches, f, r);
      new_faces.push_back(f);
    }
    return I;
  }

private:
  // Are the faces around the vertex `v` distinct (no face around it twice)?
  bool has_distinct_faces(Vertex v) const
  {
    std::vector<Face> around;
    for(Halfedge g : halfedges_around_target(halfedge(v, m_tm), m_tm)) {
      const Face f = bgl_face(g, m_tm);
      if(f == null_element() || std::find(around.begin(), around.end(), f) != around.end()) return false;
      around.push_back(f);
    }
    return true;
  }

  static double signed_area(const std::array<double, 2>& a, const std::array<double, 2>& b,
                            const std::array<double, 2>& c)
  {
    return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
  }

  // Area of the intersection of two counter-clockwise triangles (the first clipped by the
  // half-planes of the second).
  static double overlap_area(const std::array<std::array<double, 2>, 3>& t,
                             const std::array<std::array<double, 2>, 3>& clip)
  {
    std::array<std::array<double, 2>, 9> poly, out;
    int n = 3;
    for(int i = 0; i < 3; ++i) poly[i] = t[i];
    for(int e = 0; e < 3 && n > 0; ++e) {
      const std::array<double, 2>& a = clip[e];
      const std::array<double, 2>& b = clip[(e + 1) % 3];
      auto side = [&](const std::array<double, 2>& p) { return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]); };
      int m = 0;
      for(int i = 0; i < n; ++i) {
        const std::array<double, 2>& p = poly[i];
        const std::array<double, 2>& q = poly[(i + 1) % n];
        const double sp = side(p), sq = side(q);
        if(sp >= 0) out[m++] = p;
        if((sp >= 0) != (sq >= 0) && m < 9) {
          const double s = sp / (sp - sq);
          out[m++] = {p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])};
        }
      }
      n = m;
      poly = out;
    }
    double a = 0;
    for(int i = 1; i + 1 < n; ++i) a += signed_area(poly[0], poly[i], poly[i + 1]);
    return a > 0 ? a : 0.;
  }

  TriangleMesh& m_tm;
  VertexPointMap m_vpm;
  GeomTraits m_gt;
  EdgeMap m_edges;
  VertexMap m_vertices;
  PatchMap m_patches;
  bool m_has_vertices;
  double m_cos_max;
  double m_max_deviation;

  std::vector<Triangle_3> m_triangles;
  Tree m_tree;

  // Buffers of `commit()`.
  std::vector<Halfedge> m_cycle, m_chords;
  std::vector<std::pair<Halfedge, bool>> m_vertex_halfedges;
  std::vector<int> m_distance;
  std::vector<std::size_t> m_removal_order;
};

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_FACE_GRAPH_ADAPTOR_H
