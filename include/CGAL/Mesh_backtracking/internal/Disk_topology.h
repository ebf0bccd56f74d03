// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_INTERNAL_DISK_TOPOLOGY_H
#define CGAL_MESH_BACKTRACKING_INTERNAL_DISK_TOPOLOGY_H

#include <CGAL/Mesh_backtracking/internal/Cavity_engine.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {

// The disk check's results and buffers, for the triangle adaptors: the boundary of the cavity as
// one cycle (facet k goes from `cycle_vertices[k]` to `cycle_vertices[k + 1]`), its interior
// vertices, and the vertices where it is pinched.
template <class Element, class Vertex>
struct Disk_topology
{
  std::vector<std::pair<Element, int>> cycle;
  std::vector<Vertex> cycle_vertices, vertices, interior, pinched; // `vertices`: the cycle's, each once
};

/*
  Whether a cavity of triangles (facet (f, i): the edge of `f` opposite its vertex `i`, from vertex
  i + 1 to vertex i + 2, counter-clockwise) is a topological disk: its boundary is one simple
  cycle and its Euler characteristic is 1 (on a surface, a cavity with a handle has one boundary
  cycle too), with no vertex that may not be removed inside. A cavity whose boundary is pinched
  or made of several cycles may become a disk by growing (`REPAIRABLE`). Orders the boundary
  into `t.cycle` and collects the interior vertices.
*/
template <class Adaptor, class Element, class Vertex>
Cavity_topology check_disk(const Adaptor& ad, const std::vector<Element>& cells,
                           const std::vector<std::pair<Element, int>>& boundary, Disk_topology<Element, Vertex>& t)
{
  auto source = [&](const std::pair<Element, int>& e) { return ad.vertex(e.first, (e.second + 1) % 3); };
  auto target = [&](const std::pair<Element, int>& e) { return ad.vertex(e.first, (e.second + 2) % 3); };
  const std::size_t B = boundary.size();
  t.cycle.clear();
  t.pinched.clear();
  t.interior.clear();
  t.cycle_vertices.clear();
  t.vertices.clear();
  if(B < 3) return Cavity_topology::REPAIRABLE;
  for(std::size_t i = 0; i < B; ++i) {
    const Vertex s = source(boundary[i]);
    for(std::size_t j = i + 1; j < B; ++j)
      if(source(boundary[j]) == s) {
        if(std::find(t.pinched.begin(), t.pinched.end(), s) == t.pinched.end()) t.pinched.push_back(s);
        break;
      }
  }
  if(!t.pinched.empty()) return Cavity_topology::REPAIRABLE;
  std::size_t cur = 0;
  for(std::size_t steps = 0; steps < B; ++steps) {
    t.cycle.push_back(boundary[cur]);
    const Vertex v = target(boundary[cur]);
    std::size_t next = B;
    for(std::size_t j = 0; j < B; ++j)
      if(source(boundary[j]) == v) {
        next = j;
        break;
      }
    if(next == B) return Cavity_topology::REPAIRABLE;
    cur = next;
    if(cur == 0) break;
  }
  if(cur != 0 || t.cycle.size() != B) return Cavity_topology::REPAIRABLE; // several cycles
  for(std::size_t j = 0; j < B; ++j) t.cycle_vertices.push_back(source(t.cycle[j]));
  t.vertices = t.cycle_vertices;
  for(Element f : cells)
    for(int k = 0; k < 3; ++k) {
      const Vertex v = ad.vertex(f, k);
      if(std::find(t.cycle_vertices.begin(), t.cycle_vertices.end(), v) == t.cycle_vertices.end() &&
         std::find(t.interior.begin(), t.interior.end(), v) == t.interior.end())
        t.interior.push_back(v);
    }
  const std::size_t F = cells.size();
  if((3 * F + B) % 2 != 0) return Cavity_topology::NOT_A_BALL;
  const std::size_t E = (3 * F + B) / 2, V = B + t.interior.size();
  if(V + F != E + 1) return Cavity_topology::NOT_A_BALL;
  if(ad.has_vertex_constraints())
    for(Vertex v : t.interior)
      if(!ad.is_vertex_removable(v)) return Cavity_topology::NOT_A_BALL;
  return Cavity_topology::BALL;
}

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_DISK_TOPOLOGY_H
