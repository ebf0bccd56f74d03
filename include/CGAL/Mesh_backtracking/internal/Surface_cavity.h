// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_INTERNAL_SURFACE_CAVITY_H
#define CGAL_MESH_BACKTRACKING_INTERNAL_SURFACE_CAVITY_H

#include <CGAL/Mesh_backtracking/internal/Triangle_cavity.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/assertions.h>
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
#include <deque>
#include <tuple>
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

/*
  Adaptor of a triangle mesh (a model of `MutableFaceGraph`: `Surface_mesh`, `Polyhedron_3`, ...)
  for `Triangle_cavity_engine`. A region is a surface patch (`face_patch_map`); border edges and
  edges of `EdgeMap` are constraints, and so are patch boundaries (the faces on the other side
  belong to another region); vertices of `VertexMap` are never removed.

  Geometry: the plane of a cavity goes through the average of its vertices, orthogonal to its
  area-weighted average normal; the cavity is refused when its normals are too spread out for a
  plane to represent it (the resultant of the area-weighted unit normals is shorter than
  cos(max angle) times the area). Points are projected onto that plane in double and the exact
  `Orientation_2` of the kernel decides on the projected doubles. The new vertex is the point of
  the plane lifted to 3D and moved to the closest point of the input surface (an AABB tree of a
  copy of the input triangles); its image in the plane is computed again from its final
  coordinates. Each new triangle's normal must be within the maximum angle of the plane's normal
  and of the average normal of the replaced triangles it overlaps in the plane (weighted by the
  overlapping area), so that the star neither folds over nor tilts away from the surface; and the
  centroid of each new triangle and the midpoint of each new edge must be within the maximum
  relative deviation times the triangle's longest edge (the edge's length) of the input surface,
  so that the star does not cut across a curved or creased part of it.

  The star is built by halfedge surgery: the inner halfedges of the cavity's boundary cycle are
  kept and become halfedges of the new triangles; new edges are created for the spokes (or the
  diagonals of a fan); the cavity's faces, interior edges and interior vertices are removed.

  The driver keeps element handles in hash sets that hash their address, which not every face
  descriptor has (a `Surface_mesh` face is an index): an element handle is a pointer to a slot
  that holds the face, one slot per face ever seen, found through a dynamic face property map.
*/
template <class TriangleMesh, class VertexPointMap, class GeomTraits, class EdgeMap, class VertexMap, class PatchMap>
class Surface_mesh_adaptor
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;

public:
  typedef typename Graph_traits::face_descriptor Face;
  typedef typename Graph_traits::halfedge_descriptor Edge;
  typedef typename Graph_traits::vertex_descriptor Vertex;
  typedef typename Graph_traits::edge_descriptor Mesh_edge;
  typedef typename boost::property_traits<PatchMap>::value_type Region_index;
  typedef typename GeomTraits::Point_3 Point;
  typedef typename GeomTraits::Point_2 Point_2;
  typedef typename GeomTraits::Triangle_3 Triangle_3;

  struct Face_slot
  {
    Face face;
  };
  typedef Face_slot* Element_handle;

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
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<Face_slot*>>::type Slot_map;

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
  Surface_mesh_adaptor(TriangleMesh& tm, VertexPointMap vpm, const GeomTraits& gt, EdgeMap edges, VertexMap vertices,
                       PatchMap patches, bool has_vertices, double maximum_normal_angle_degrees,
                       double maximum_relative_deviation)
    : m_tm(tm), m_vpm(vpm), m_gt(gt), m_edges(edges), m_vertices(vertices), m_patches(patches),
      m_has_vertices(has_vertices), m_cos_max(std::cos(maximum_normal_angle_degrees * CGAL_PI / 180.)),
      m_max_deviation(maximum_relative_deviation),
      m_slots_map(get(CGAL::dynamic_face_property_t<Face_slot*>(), tm))
  {
    for(Face f : faces(m_tm)) {
      m_slots.push_back(Face_slot{f});
      put(m_slots_map, f, &m_slots.back());
      const Edge h = halfedge(f, m_tm);
      m_triangles.push_back(Triangle_3(point(bgl_source(h, m_tm)), point(bgl_target(h, m_tm)),
                                       point(bgl_target(next(h, m_tm), m_tm))));
    }
    if(!m_triangles.empty()) {
      m_tree.insert(m_triangles.begin(), m_triangles.end());
      m_tree.build();
      m_tree.accelerate_distance_queries();
    }
  }

  Face null_face() const { return Graph_traits::null_face(); }
  Element_handle element(Face f) const { return get(m_slots_map, f); }
  Face face(Element_handle h) const { return h->face; }

  template <class F>
  void for_each_face(F f)
  {
    for(Face fh : faces(m_tm)) f(fh);
  }

  bool is_changeable(Face f) const { return f != null_face(); }
  Region_index region(Face f) const { return get(m_patches, f); }

  Edge edge(Face f, int k) const
  {
    Edge h = halfedge(f, m_tm);
    for(int i = 0; i < k; ++i) h = next(h, m_tm);
    return h;
  }
  Vertex vertex(Face f, int k) const { return bgl_source(edge(f, k), m_tm); }
  Vertex source(Edge h) const { return bgl_source(h, m_tm); }
  Vertex target(Edge h) const { return bgl_target(h, m_tm); }
  Face face(Edge h) const { return bgl_face(h, m_tm); }
  Face opposite_face(Edge h) const { return bgl_face(opposite(h, m_tm), m_tm); }
  bool is_constrained(Edge h) const { return get(m_edges, bgl_edge(h, m_tm)); }
  bool has_vertex_constraints() const { return m_has_vertices; }
  bool is_vertex_removable(Vertex v) const { return !m_has_vertices || !get(m_vertices, v); }

  void ring(Vertex v, Face start, std::vector<Face>& out) const
  {
    out.clear();
    Edge h = halfedge(start, m_tm);
    while(target(h) != v) h = next(h, m_tm);
    for(Edge g : halfedges_around_target(h, m_tm)) out.push_back(bgl_face(g, m_tm));
  }

  Point point(Vertex v) const { return get(m_vpm, v); }

  bool set_frame(const std::vector<Face>& cavity)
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
    m_o = {o.x * k, o.y * k, o.z * k};
    m_n = {n.x / ln, n.y / ln, n.z / ln};
    // u: orthogonal to n, built from the axis least aligned with n; v = n x u.
    const double ax = std::abs(m_n.x), ay = std::abs(m_n.y), az = std::abs(m_n.z);
    const V3 e = (ax <= ay && ax <= az) ? V3{1, 0, 0} : (ay <= az ? V3{0, 1, 0} : V3{0, 0, 1});
    V3 u = cross(m_n, e);
    const double lu = norm(u);
    m_u = {u.x / lu, u.y / lu, u.z / lu};
    m_v = cross(m_n, m_u);

    m_old.clear();
    for(Face f : cavity) {
      Old_face of;
      V3 p3[3];
      for(int i = 0; i < 3; ++i) {
        p3[i] = v3(point(vertex(f, i)));
        const V3 d = sub(p3[i], m_o);
        of.p[i] = {dot(d, m_u), dot(d, m_v)};
      }
      if(signed_area(of.p[0], of.p[1], of.p[2]) < 0) std::swap(of.p[1], of.p[2]);
      const V3 nf = cross(sub(p3[1], p3[0]), sub(p3[2], p3[0]));
      const double l = norm(nf);
      of.n = l > 0 ? V3{nf.x / l, nf.y / l, nf.z / l} : V3{0, 0, 0};
      m_old.push_back(of);
    }
    return true;
  }

  Point_2 to_plane(const Point& p) const
  {
    const V3 d = sub(v3(p), m_o);
    return Point_2(dot(d, m_u), dot(d, m_v));
  }

  bool realize(const Point_2& c, Point& p, Point_2& c2) const
  {
    if(m_triangles.empty()) return false;
    const double x = CGAL::to_double(c.x()), y = CGAL::to_double(c.y());
    const Point lifted(m_o.x + x * m_u.x + y * m_v.x, m_o.y + x * m_u.y + y * m_v.y, m_o.z + x * m_u.z + y * m_v.z);
    p = m_tree.closest_point(lifted);
    c2 = to_plane(p);
    return true;
  }

  CGAL::Orientation orientation(const Point_2& a, const Point_2& b, const Point_2& c) const
  {
    return m_gt.orientation_2_object()(a, b, c);
  }

  bool is_star_valid(const Point& apex, const Point_2& apex_2, const std::vector<Point>& ring,
                     const std::vector<Point_2>& ring_2, const std::vector<int>& triangles)
  {
    const std::size_t B = ring.size();
    const V3 pa = v3(apex);
    const std::array<double, 2> qa = {CGAL::to_double(apex_2.x()), CGAL::to_double(apex_2.y())};
    for(int j : triangles) {
      const std::size_t j1 = (static_cast<std::size_t>(j) + 1) % B;
      const V3 nt = cross(sub(v3(ring[j]), pa), sub(v3(ring[j1]), pa));
      const double lt = norm(nt);
      if(!(lt > 0) || dot(nt, m_n) < m_cos_max * lt) return false;
      const std::array<std::array<double, 2>, 3> t = {
        qa, std::array<double, 2>{CGAL::to_double(ring_2[j].x()), CGAL::to_double(ring_2[j].y())},
        std::array<double, 2>{CGAL::to_double(ring_2[j1].x()), CGAL::to_double(ring_2[j1].y())}};
      V3 w = {0, 0, 0};
      for(const Old_face& of : m_old) {
        const double a = overlap_area(t, of.p);
        w = {w.x + a * of.n.x, w.y + a * of.n.y, w.z + a * of.n.z};
      }
      const double lw = norm(w);
      if(!(lw > 0) || dot(nt, w) < m_cos_max * lt * lw) return false;
    }
    return true;
  }

  bool is_star_close(const Point& apex, const std::vector<Point>& ring, const std::vector<int>& triangles) const
  {
    const std::size_t B = ring.size();
    const V3 pa = v3(apex);
    // Distance to the input surface: the centroid of every new triangle, and the midpoint of its
    // edge from the apex, within a fraction of the triangle's (the edge's) length.
    const double k2 = m_max_deviation * m_max_deviation;
    for(int j : triangles) {
      const std::size_t j1 = (static_cast<std::size_t>(j) + 1) % B;
      const V3 a = v3(ring[j]), b = v3(ring[j1]);
      const double la = dot(sub(a, pa), sub(a, pa)), lb = dot(sub(b, pa), sub(b, pa)), lab = dot(sub(a, b), sub(a, b));
      const Point c((pa.x + a.x + b.x) / 3., (pa.y + a.y + b.y) / 3., (pa.z + a.z + b.z) / 3.);
      if(CGAL::to_double(m_tree.squared_distance(c)) > k2 * (std::max)(la, (std::max)(lb, lab))) return false;
      const Point m((pa.x + a.x) / 2., (pa.y + a.y) / 2., (pa.z + a.z) / 2.);
      if(CGAL::to_double(m_tree.squared_distance(m)) > k2 * la) return false;
    }
    return true;
  }

  // A diagonal a-b of the fan must not duplicate an edge kept outside the cavity.
  bool can_connect(Vertex a, Vertex b, const std::vector<Face>& cavity) const
  {
    const auto h = halfedge(a, b, m_tm);
    if(!h.second) return true;
    const Face f = bgl_face(h.first, m_tm), g = opposite_face(h.first);
    return std::find(cavity.begin(), cavity.end(), f) != cavity.end() &&
           std::find(cavity.begin(), cavity.end(), g) != cavity.end();
  }

  void commit(const std::vector<Face>& cavity, const std::vector<Edge>& cycle, const std::vector<Vertex>& interior,
              const Point& new_point, int apex_index, std::vector<Face>& new_faces)
  {
    const std::size_t B = cycle.size();
    const Region_index r = region(cavity.front());
    auto in_cavity = [&](Face f) { return std::find(cavity.begin(), cavity.end(), f) != cavity.end(); };

    // Interior edges, read before anything changes.
    m_removed_edges.clear();
    for(Face f : cavity)
      for(Edge h : halfedges_around_face(halfedge(f, m_tm), m_tm))
        if(in_cavity(opposite_face(h))) {
          const Mesh_edge e = bgl_edge(h, m_tm);
          if(std::find(m_removed_edges.begin(), m_removed_edges.end(), e) == m_removed_edges.end())
            m_removed_edges.push_back(e);
        }

    Vertex apex;
    if(apex_index < 0) {
      apex = add_vertex(m_tm);
      put(m_vpm, apex, new_point);
    } else {
      apex = source(cycle[apex_index]);
    }

    m_new_halfedges.clear();
    auto halfedge_from_to = [&](Vertex u, Vertex w) -> Edge {
      for(Edge b : cycle)
        if(source(b) == u && target(b) == w) return b;
      for(const auto& e : m_new_halfedges)
        if(std::get<0>(e) == u && std::get<1>(e) == w) return std::get<2>(e);
      const Edge h = halfedge(add_edge(m_tm), m_tm);
      set_target(h, w, m_tm);
      set_target(opposite(h, m_tm), u, m_tm);
      m_new_halfedges.emplace_back(u, w, h);
      m_new_halfedges.emplace_back(w, u, opposite(h, m_tm));
      return h;
    };

    for(std::size_t b = 0; b < B; ++b) {
      const Vertex s = source(cycle[b]), t = target(cycle[b]);
      if(s == apex || t == apex) continue;
      const Edge h0 = halfedge_from_to(apex, s), h1 = cycle[b], h2 = halfedge_from_to(t, apex);
      const Face f = add_face(m_tm);
      set_halfedge(f, h1, m_tm);
      set_face(h0, f, m_tm);
      set_face(h1, f, m_tm);
      set_face(h2, f, m_tm);
      set_next(h0, h1, m_tm);
      set_next(h1, h2, m_tm);
      set_next(h2, h0, m_tm);
      put(m_patches, f, r);
      m_slots.push_back(Face_slot{f});
      put(m_slots_map, f, &m_slots.back());
      new_faces.push_back(f);
      if(apex_index < 0 && b == 0) set_halfedge(apex, h2, m_tm);
    }

    // Vertices whose halfedge is about to be removed point to an incoming boundary halfedge (a
    // border halfedge if the vertex is on the border, as `Surface_mesh` expects).
    auto is_removed = [&](Edge h) {
      return std::find(m_removed_edges.begin(), m_removed_edges.end(), bgl_edge(h, m_tm)) != m_removed_edges.end();
    };
    for(std::size_t b = 0; b < B; ++b) {
      const Vertex v = target(cycle[b]);
      if(!is_removed(halfedge(v, m_tm))) continue;
      set_halfedge(v, cycle[b], m_tm);
      for(Edge g : halfedges_around_target(cycle[b], m_tm))
        if(bgl_is_border(g, m_tm)) { set_halfedge(v, g, m_tm); break; }
    }

    for(Face f : cavity) remove_face(f, m_tm);
    for(const Mesh_edge& e : m_removed_edges) remove_edge(e, m_tm);
    for(Vertex v : interior) remove_vertex(v, m_tm);
  }

private:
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

  std::deque<Face_slot> m_slots;
  Slot_map m_slots_map;
  std::vector<Triangle_3> m_triangles;
  Tree m_tree;

  V3 m_o = {0, 0, 0}, m_n = {0, 0, 1}, m_u = {1, 0, 0}, m_v = {0, 1, 0};
  std::vector<Old_face> m_old;
  std::vector<Mesh_edge> m_removed_edges;
  std::vector<std::tuple<Vertex, Vertex, Edge>> m_new_halfedges;
};

/// The surface engine: the triangle cavity machinery on a triangle mesh.
template <class TriangleMesh, class VertexPointMap, class GeomTraits, class EdgeMap, class VertexMap, class PatchMap,
          class QualityMeasure>
using Surface_cavity_engine =
  Triangle_cavity_engine<Surface_mesh_adaptor<TriangleMesh, VertexPointMap, GeomTraits, EdgeMap, VertexMap, PatchMap>,
                         QualityMeasure>;

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_SURFACE_CAVITY_H
