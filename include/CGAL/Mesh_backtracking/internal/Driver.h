// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_INTERNAL_DRIVER_H
#define CGAL_MESH_BACKTRACKING_INTERNAL_DRIVER_H

#include <CGAL/Mesh_backtracking/Statistics.h>
#include <CGAL/Mesh_optimization_return_code.h>
#include <CGAL/Real_timer.h>

#include <algorithm>
#include <functional>
#include <iostream>
#include <limits>
#include <queue>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {

/// Options the driver reads (filled once from the named parameters by the entry points).
struct Driver_options
{
  double threshold = 0.;
  std::size_t maximum_number_of_passes = 1;
  double maximum_running_time = 0.; // 0: no limit
  bool requeue_new_elements = false;
  bool verbose = false;
};

struct Handle_hash
{
  template <class H>
  std::size_t operator()(const H& h) const { return std::hash<const void*>()(static_cast<const void*>(&*h)); }
};

/*
  The driver of the back-tracking procedure, shared by every kind of mesh. It knows nothing of
  the mesh: the `Engine` (one per mesh kind) scans the elements, grows and re-meshes a region
  around one element, and reports deleted and created elements through the callbacks the driver
  gives it.

  Engine concept:
    typedef Element_handle;
    template <class F> void for_each_element(F f);      // f(h, quality) for every changeable element
    double quality(Element_handle h);
    double worst_quality();                               // over every changeable element
    template <class OnRemoved, class OnCreated>
    std::pair<bool, Refusal_reason> try_region(Element_handle seed, Region_info& info,
                                               OnRemoved on_removed, OnCreated on_created);
        // on_removed(h) before an element is deleted, on_created(h, quality) after one is created
    std::size_t number_of_elements();
*/
template <class Engine, class Visitor>
class Driver
{
  typedef typename Engine::Element_handle Element_handle;

public:
  Driver(Engine& engine, Visitor& visitor, const Driver_options& options)
    : m_engine(engine), m_visitor(visitor), m_options(options)
  {}

  Mesh_optimization_return_code run(Backtracking_statistics& stats)
  {
    stats = Backtracking_statistics();
    CGAL::Real_timer timer;
    timer.start();

    stats.worst_quality_before = (std::numeric_limits<double>::max)();
    std::vector<std::pair<double, Element_handle>> queue;
    m_engine.for_each_element([&](Element_handle h, double q) {
      ++stats.number_of_elements_scanned;
      stats.worst_quality_before = (std::min)(stats.worst_quality_before, q);
      if(q < m_options.threshold) {
        queue.emplace_back(q, h);
        m_pending.insert(h);
      }
    });
    if(stats.number_of_elements_scanned == 0) stats.worst_quality_before = 0.;
    stats.number_of_ill_shaped_elements = queue.size();
    stats.scan_time = timer.time();
    if(m_options.verbose)
      std::cerr << "[backtracking] " << stats.number_of_elements_scanned << " elements, "
                << queue.size() << " below " << m_options.threshold << ", scan "
                << stats.scan_time << " s\n";

    Mesh_optimization_return_code code = BOUND_REACHED;
    bool stop = false;

    // Worst first: a min-heap on quality; ties broken by the order of the scan (sequence
    // number), so that runs are deterministic.
    typedef std::pair<std::pair<double, std::size_t>, Element_handle> Entry;
    auto cmp = [](const Entry& a, const Entry& b) { return a.first > b.first; };
    std::priority_queue<Entry, std::vector<Entry>, decltype(cmp)> heap(cmp);
    std::size_t seq = 0;
    for(const auto& e : queue) heap.push(Entry(std::make_pair(e.first, seq++), e.second));
    queue.clear();
    queue.shrink_to_fit();

    auto on_removed = [&](Element_handle h) { m_pending.erase(h); };
    auto on_created = [&](Element_handle h, double q) {
      if(m_options.requeue_new_elements && q < m_options.threshold) {
        heap.push(Entry(std::make_pair(q, seq++), h));
        m_pending.insert(h);
      }
    };

    const std::size_t max_passes = (std::max<std::size_t>)(1, m_options.maximum_number_of_passes);
    for(std::size_t pass = 0; pass < max_passes && !stop && !heap.empty(); ++pass) {
      ++stats.number_of_passes;
      std::size_t remeshed_in_pass = 0;
      while(!heap.empty()) {
        if(m_options.maximum_running_time > 0 && timer.time() > m_options.maximum_running_time) {
          code = TIME_LIMIT_REACHED;
          stop = true;
          break;
        }
        const Element_handle h = heap.top().second;
        heap.pop();
        auto it = m_pending.find(h);
        if(it == m_pending.end()) {
          ++stats.number_of_elements_already_removed;
          continue;
        }
        m_pending.erase(it);
        // The handle may denote an element created later at the same place: use its own quality.
        const double q = m_engine.quality(h);
        if(!(q < m_options.threshold)) continue;

        Region_info info;
        info.seed_quality = q;
        info.pass = pass;
        if(!m_visitor.region_attempted(info)) { code = TIME_LIMIT_REACHED; stop = true; break; }
        ++stats.number_of_regions_tried;

        std::pair<bool, Refusal_reason> res = m_engine.try_region(h, info, on_removed, on_created);
        if(res.first) {
          ++stats.number_of_regions_remeshed;
          ++remeshed_in_pass;
          if(info.size > stats.largest_cavity) stats.largest_cavity = info.size;
          if(!m_visitor.region_accepted(info)) { code = TIME_LIMIT_REACHED; stop = true; break; }
        } else {
          stats.count_refusal(res.second);
          if(!m_visitor.region_refused(info, res.second)) { code = TIME_LIMIT_REACHED; stop = true; break; }
        }
      }
      if(m_options.verbose)
        std::cerr << "[backtracking] pass " << pass << ": " << remeshed_in_pass << " re-meshed, "
                  << timer.time() << " s\n";
      if(!stop && !m_visitor.pass_done(pass, remeshed_in_pass)) { code = TIME_LIMIT_REACHED; stop = true; }
      if(stop || remeshed_in_pass == 0 || pass + 1 >= max_passes) break;

      // Next pass: every element still ill-shaped (the neighbourhood of a refused region may
      // have changed since it was tried).
      m_pending.clear();
      seq = 0;
      m_engine.for_each_element([&](Element_handle h2, double q2) {
        if(q2 < m_options.threshold) {
          heap.push(Entry(std::make_pair(q2, seq++), h2));
          m_pending.insert(h2);
        }
      });
    }
    m_pending.clear();

    // Final figures.
    stats.number_of_elements_deleted = m_engine.number_of_elements_deleted();
    stats.number_of_elements_created = m_engine.number_of_elements_created();
    stats.number_of_vertices_created = m_engine.number_of_vertices_created();
    stats.number_of_vertices_removed = m_engine.number_of_vertices_removed();
    stats.number_of_regions_remeshed_without_new_vertex = m_engine.number_of_regions_without_new_vertex();
    double worst = (std::numeric_limits<double>::max)();
    std::size_t ill = 0, n = 0;
    m_engine.for_each_element([&](Element_handle, double q) {
      ++n;
      worst = (std::min)(worst, q);
      if(q < m_options.threshold) ++ill;
    });
    stats.worst_quality_after = n == 0 ? 0. : worst;
    stats.number_of_ill_shaped_elements_after = ill;
    if(code == BOUND_REACHED && ill > 0)
      code = (stats.number_of_passes >= max_passes && max_passes > 1) ? MAX_ITERATION_NUMBER_REACHED
                                                                       : CANT_IMPROVE_ANYMORE;
    stats.time = timer.time();
    if(m_options.verbose) stats.print(std::cerr);
    return code;
  }

private:
  Engine& m_engine;
  Visitor& m_visitor;
  Driver_options m_options;
  std::unordered_set<Element_handle, Handle_hash> m_pending;
};

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_DRIVER_H
