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
#include <CGAL/Mesh_backtracking/Visitor.h>
#include <CGAL/Mesh_backtracking/parameters.h>
#include <CGAL/Mesh_optimization_return_code.h>
#include <CGAL/Real_timer.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/blocked_range.h>
#  include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <functional>
#include <iostream>
#include <limits>
#include <queue>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {

/// Options the driver reads (filled once from the named parameters by `run_backtracking()`).
struct Driver_options
{
  double threshold = 0.;
  // Raised rounds of passes up to this threshold (none when it is not above `threshold`), by
  // steps of `threshold_step`.
  double final_threshold = 0.;
  // Rounds of passes below the threshold first, from this one up (none when it is not below
  // `threshold`, or not a number), by the same steps.
  double initial_threshold = std::numeric_limits<double>::quiet_NaN();
  double threshold_step = Default_settings::threshold_step;
  std::size_t maximum_number_of_passes = Default_settings::number_of_iterations; // in each round
  double maximum_running_time = Default_settings::maximum_running_time; // 0: no limit
  bool requeue_new_elements = Default_settings::do_requeue_new_elements;
  // Sequential mode, engines whose decisions are local: a seed refused again while nothing it read
  // changed gets its last refusal without a new growth (see `Driver::m_memo`).
  bool reuse_refusals = Default_settings::do_reuse_refusals;
  // Engines that can remove vertices: the vertex removals after the passes.
  bool remove_vertices = Default_settings::do_remove_vertices;
  bool verbose = false;
};

// `f(i)` for every `i` in [0, n): concurrently with TBB, else in order.
template <class F>
void for_each_index_concurrently(std::size_t n, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1), [&](const tbb::blocked_range<std::size_t>& r) {
    for(std::size_t i = r.begin(); i != r.end(); ++i) f(i);
  });
#else
  for(std::size_t i = 0; i < n; ++i) f(i);
#endif
}

// The number of ill-shaped elements whose regions are grown concurrently in one step of the
// parallel mode. It is a constant, not a function of the number of threads, so that the result
// of a run does not depend on the number of threads.
constexpr std::size_t concurrent_batch_size = 32;

// Whether the decision on a region grown concurrently with the other regions of its batch may no
// longer hold when its turn comes, after the earlier regions of the batch were applied (`deleted`:
// the cells they deleted, `created`: the cells they created). An accepted region stands as long
// as its cells are all there. A refused region stands only if no attempt of its seed could now
// decide otherwise: no cell that any of its attempts grew (`grower.cells_read()`) was deleted, and
// none of them has a new neighbour.
template <class Engine, class Grower, class Set>
bool is_stale_region(const Engine& engine, const Grower& grower, bool accepted, const Set& deleted, const Set& created)
{
  if(accepted) {
    for(const auto& c : grower.cells())
      if(deleted.count(c) > 0) return true;
    return false;
  }
  if(deleted.empty()) return false;
  for(const auto& c : grower.cells_read())
    if(deleted.count(c) > 0) return true;
  for(const auto& c : grower.cells_read())
    for(int j = 0; j < Engine::number_of_neighbors; ++j)
      if(created.count(engine.neighbor(c, j)) > 0) return true;
  return false;
}

/*
  The driver of the back-tracking procedure, shared by every kind of mesh. It knows nothing of
  the mesh: the `Engine` (one per mesh kind) scans the elements, grows and re-meshes a region
  around one element, and reports deleted and created elements through the callbacks the driver
  gives it.

  The engine is a `Cavity_engine` (its interface to the driver):
    typedef Element_handle; typedef Element_hash; static constexpr int number_of_neighbors;
    template <class F> void for_each_element(F f);      // f(h, quality) for every changeable element
    template <class F> void for_each_changeable_element(F f);   // f(h), for concurrent scans
    double quality(Element_handle h) const;
    Element_handle neighbor(Element_handle h, int j) const;
    template <class OnRemoved, class OnCreated>
    std::pair<bool, Refusal_reason> try_region(Element_handle seed, Region_info& info,
                                               OnRemoved on_removed, OnCreated on_created);
        // on_removed(h) before an element is deleted, on_created(h, quality) after one is created
    void set_threshold(double);                           // between rounds of passes
    the counters number_of_elements_deleted(), ..._created(), number_of_vertices_created(),
    ..._removed(), number_of_regions_without_new_vertex(), number_of_relocations(),
    number_of_edge_removals(), number_of_multi_face_removals(), number_of_vertex_removals(),
    number_of_boundary_vertex_moves();
    static constexpr bool can_remove_vertices;  // with it, the vertex removals after the passes:
        // template <class Stop, class OnRemoved, class OnCreated>
        // void remove_vertices(const std::vector<Element_handle>& around, Stop stop, OnRemoved,
        //                      OnCreated) (the vertices of `around`; stop() -> bool: the time limit)
    static constexpr bool has_local_decisions;  // with it, const std::vector<Element_handle>&
        // last_cells_read() const (the elements the last try_region() read), for the reuse of
        // refusals in the sequential mode (see `remember_refusal()`);
    and, for the parallel mode, region growers that only read the mesh, so that several regions
    can be grown at the same time:
    Region_grower make_grower() const;
    // grower.grow(seed, info) -> std::pair<bool, Refusal_reason>, grower.cells() (the region
    // decided), grower.cells_read() (the elements of every region its attempts grew)
    template <class OnRemoved, class OnCreated>
    void apply(Region_grower& g, Region_info& info, OnRemoved on_removed, OnCreated on_created);

  The parallel mode takes the next `concurrent_batch_size` ill-shaped elements of the queue (worst
  first), grows and decides their regions concurrently on the same mesh, then goes through them
  sequentially in queue order: an accepted region is applied unless an earlier region of the batch
  deleted one of its cells; a refused region stands unless an earlier region of the batch changed
  a cell of one of its attempts or a neighbour of one (`is_stale_region()`). The others are put
  back in the queue, to be grown again on the current mesh. The outcome depends only on the mesh
  and the options, not on the number of threads or their timing.
*/
template <class Engine, class Visitor, class ConcurrencyTag = CGAL::Sequential_tag>
class Driver
{
  static constexpr bool is_parallel = std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value;

  typedef typename Engine::Element_handle Element_handle;

public:
  Driver(Engine& engine, Visitor& visitor, const Driver_options& options)
    : m_engine(engine), m_visitor(visitor), m_options(options)
  {}

  // Called at the end of `run()` for every element still below the threshold, with its quality,
  // whether a region was grown from it (since it was created) and why its last region was refused.
  void set_remaining_output(std::function<void(Element_handle, double, bool, Refusal_reason)> f)
  {
    m_remaining = std::move(f);
  }

  Mesh_optimization_return_code run(Backtracking_statistics& stats)
  {
    stats = Backtracking_statistics();
    m_memo.clear();
    m_watchers.clear();
    CGAL::Real_timer timer;
    timer.start();

    // The threshold of the run (its ill-shaped elements, before and after), and of its first
    // round (an initial threshold below it starts the rounds lower).
    const double base_threshold = m_options.threshold;
    const double first_threshold =
      m_options.initial_threshold < base_threshold ? m_options.initial_threshold : base_threshold;
    stats.worst_quality_before = (std::numeric_limits<double>::max)();
    std::vector<std::pair<double, Element_handle>> queue;
    scan([&](Element_handle h, double q) {
      ++stats.number_of_elements_scanned;
      stats.worst_quality_before = (std::min)(stats.worst_quality_before, q);
      if(q < base_threshold) ++stats.number_of_ill_shaped_elements;
      if(q < first_threshold) queue.emplace_back(q, h);
    });
    if(stats.number_of_elements_scanned == 0) stats.worst_quality_before = 0.;
    stats.scan_time = timer.time();
    if(m_options.verbose)
      std::cerr << "[backtracking] " << stats.number_of_elements_scanned << " elements, "
                << stats.number_of_ill_shaped_elements << " below " << base_threshold << " (" << queue.size()
                << " below the first round's " << first_threshold << "), scan " << stats.scan_time << " s\n";
    if(first_threshold < base_threshold) set_threshold(first_threshold);

    Mesh_optimization_return_code code = BOUND_REACHED;
    bool stop = false;

    // Worst first: a min-heap on quality; ties broken by the order of the scan (sequence
    // number), so that runs are deterministic.
    Heap heap;
    std::size_t seq = 0;
    for(const auto& e : queue) push(heap, e.first, seq, e.second);
    queue.clear();
    queue.shrink_to_fit();

    const bool track_refusals = static_cast<bool>(m_remaining);
    // The cells the run created and that are still there: the vertex removals look around them.
    bool track_new = false;
    if constexpr(Engine::can_remove_vertices) track_new = m_options.remove_vertices;
    m_new_cells.clear();
    auto on_removed = [&](Element_handle h) {
      m_pending.erase(h);
      if(track_refusals) m_refused.erase(h);
      if(m_reuse) forget_refusals_that_read(h);
      if(track_new) m_new_cells.erase(h);
    };
    auto on_created = [&](Element_handle h, double q) {
      if constexpr(is_parallel) m_created.insert(h);
      if(track_new) m_new_cells.insert(h);
      if(track_refusals) m_refused.erase(h); // a handle reused for a new element
      if(m_options.requeue_new_elements && q < m_options.threshold) push(heap, q, seq, h);
    };

    // Rounds of passes: the first at the initial threshold (the threshold when there is none below
    // it), then, while the final threshold is above it, at thresholds raised by `threshold_step` up
    // to the final one, through the threshold itself, as long as each raised round above the
    // threshold with elements below its threshold re-meshes something. (Stopping as soon as a round
    // leaves the worst element as it was stops too early: the worst element is often one that no
    // region can improve yet, and the rounds at higher thresholds change its neighbourhood until
    // it can.)
    const std::size_t max_passes = (std::max<std::size_t>)(1, m_options.maximum_number_of_passes);
    const double final_threshold = (std::max)(base_threshold, m_options.final_threshold);
    std::size_t pass = 0;
    for(std::size_t round = 0; !stop; ++round) {
      const std::size_t remeshed_before_round = stats.number_of_regions_remeshed;
      const std::size_t passes_before_round = stats.number_of_passes;
      for(std::size_t pass_in_round = 0; pass_in_round < max_passes && !heap.empty(); ++pass_in_round, ++pass) {
        ++stats.number_of_passes;
        std::size_t remeshed_in_pass = 0;
        while(!heap.empty()) {
          if(m_options.maximum_running_time > 0 && timer.time() > m_options.maximum_running_time) {
            code = TIME_LIMIT_REACHED;
            stop = true;
            break;
          }
          if constexpr(is_parallel) {
            if(!run_batch(heap, seq, pass, remeshed_in_pass, stats, on_removed, on_created)) {
              code = TIME_LIMIT_REACHED;
              stop = true;
              break;
            }
            continue;
          }
          Element_handle h;
          double q;
          if(!pop_ill_shaped(heap, stats, h, q)) continue;

          Region_info info;
          info.seed_quality = q;
          info.pass = pass;
          if(!m_visitor.region_attempted(info)) { code = TIME_LIMIT_REACHED; stop = true; break; }
          ++stats.number_of_regions_tried;

          std::pair<bool, Refusal_reason> res;
          const auto memo = m_reuse ? m_memo.find(h) : m_memo.end();
          if(memo != m_memo.end()) {
            // Nothing the last refusal of `h` read has changed since: the growth would decide the same.
            res = std::make_pair(false, memo->second.second.reason);
            ++stats.number_of_refusals_reused;
            const Region_info& last = memo->second.second.info;
            info.size = last.size;
            info.expansions = last.expansions;
            info.worst_old_quality = last.worst_old_quality;
            info.worst_new_quality = last.worst_new_quality;
          } else {
            res = m_engine.try_region(h, info, on_removed, on_created);
            if(m_reuse && !res.first) remember_refusal(h, res.second, info);
          }
          if(!record(h, res, info, remeshed_in_pass, stats)) { code = TIME_LIMIT_REACHED; stop = true; break; }
        }
        if(m_options.verbose)
          std::cerr << "[backtracking] pass " << pass << " (threshold " << m_options.threshold << "): "
                    << remeshed_in_pass << " re-meshed, " << timer.time() << " s\n";
        if(!stop && !m_visitor.pass_done(pass, remeshed_in_pass)) { code = TIME_LIMIT_REACHED; stop = true; }
        if(stop || remeshed_in_pass == 0 || pass_in_round + 1 >= max_passes) {
          ++pass;
          break;
        }

        // Next pass: every element still ill-shaped (the neighbourhood of a refused region may
        // have changed since it was tried).
        refill(heap, seq);
      }
      if(stop || !(m_options.threshold < final_threshold)) break;

      // A raised round above the threshold that found elements below its threshold and re-meshed
      // none ends the raise (a round with none below its threshold goes on to the next one; the
      // rounds below the threshold always go on to it).
      if(round > 0 && m_options.threshold > base_threshold && stats.number_of_passes > passes_before_round &&
         stats.number_of_regions_remeshed == remeshed_before_round)
        break;

      // The next round, at a raised threshold (the last step reaches the final threshold exactly,
      // without a rounding residue, and a step across the threshold stops at it).
      const double step = m_options.threshold_step;
      double next = first_threshold + static_cast<double>(round + 1) * step;
      if(!(step > 0) || next > final_threshold - 1e-6 * step) next = final_threshold;
      if(m_options.threshold < base_threshold && next > base_threshold - 1e-6 * step) next = base_threshold;
      set_threshold(next);
      refill(heap, seq);
      if(m_options.verbose)
        std::cerr << "[backtracking] threshold raised to " << m_options.threshold << ": " << heap.size()
                  << " elements below\n";
    }
    // The vertex removals around the cells the run created (none when it created none: a run that
    // re-meshes nothing leaves the mesh as it was), at the thresholds of the last round.
    if constexpr(Engine::can_remove_vertices)
      if(!stop && m_options.remove_vertices) {
        const std::vector<Element_handle> around(m_new_cells.begin(), m_new_cells.end());
        m_engine.remove_vertices(
          around,
          [&]() {
            const bool over = m_options.maximum_running_time > 0 && timer.time() > m_options.maximum_running_time;
            if(over) code = TIME_LIMIT_REACHED;
            return over;
          },
          on_removed, on_created);
        m_new_cells.clear();
        if(m_options.verbose)
          std::cerr << "[backtracking] " << m_engine.number_of_vertex_removals() << " vertices removed, "
                    << timer.time() << " s\n";
      }
    set_threshold(base_threshold);
    m_pending.clear();

    // Final figures.
    stats.number_of_elements_deleted = m_engine.number_of_elements_deleted();
    stats.number_of_elements_created = m_engine.number_of_elements_created();
    stats.number_of_vertices_created = m_engine.number_of_vertices_created();
    stats.number_of_vertices_removed = m_engine.number_of_vertices_removed();
    stats.number_of_regions_remeshed_without_new_vertex = m_engine.number_of_regions_without_new_vertex();
    stats.number_of_vertex_relocations = m_engine.number_of_relocations();
    stats.number_of_edge_removals = m_engine.number_of_edge_removals();
    stats.number_of_multi_face_removals = m_engine.number_of_multi_face_removals();
    stats.number_of_vertex_removals = m_engine.number_of_vertex_removals();
    stats.number_of_boundary_vertex_moves = m_engine.number_of_boundary_vertex_moves();
    double worst = (std::numeric_limits<double>::max)();
    std::size_t ill = 0, n = 0;
    scan([&](Element_handle h, double q) {
      ++n;
      worst = (std::min)(worst, q);
      if(q < m_options.threshold) {
        ++ill;
        if(m_remaining) {
          const auto it = m_refused.find(h);
          if(it == m_refused.end()) m_remaining(h, q, false, Refusal_reason::NOT_BETTER);
          else m_remaining(h, q, true, it->second);
        }
      }
    });
    m_refused.clear();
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
  // Worst first: a min-heap on quality; ties broken by the order of the scan (sequence number),
  // so that runs are deterministic.
  typedef std::pair<std::pair<double, std::size_t>, Element_handle> Entry;
  struct Entry_greater
  {
    bool operator()(const Entry& a, const Entry& b) const { return a.first > b.first; }
  };
  typedef std::priority_queue<Entry, std::vector<Entry>, Entry_greater> Heap;

  // Queues `h` with the quality `q`: its entry is the one with the sequence number `seq`, the
  // others that name `h` are stale.
  void push(Heap& heap, double q, std::size_t& seq, Element_handle h)
  {
    m_pending[h] = seq;
    heap.push(Entry(std::make_pair(q, seq++), h));
  }

  // Pops the top of the queue; true if it is the current entry of a pending element, and that
  // element is ill-shaped, with its quality. A handle may be reused by the mesh for an element
  // created later: the entries queued for the deleted element are stale, so that every element
  // is taken at the place its own quality gives it in the queue, whatever the memory layout of
  // the mesh.
  bool pop_ill_shaped(Heap& heap, Backtracking_statistics& stats, Element_handle& h, double& q)
  {
    h = heap.top().second;
    const std::size_t entry = heap.top().first.second;
    heap.pop();
    auto it = m_pending.find(h);
    if(it == m_pending.end() || it->second != entry) {
      ++stats.number_of_elements_already_removed;
      return false;
    }
    m_pending.erase(it);
    q = m_engine.quality(h);
    return q < m_options.threshold;
  }

  // Refills the queue with every element below the threshold.
  void refill(Heap& heap, std::size_t& seq)
  {
    heap = Heap();
    m_pending.clear();
    seq = 0;
    scan([&](Element_handle h, double q) {
      if(q < m_options.threshold) push(heap, q, seq, h);
    });
  }

  void set_threshold(double t)
  {
    m_options.threshold = t;
    m_engine.set_threshold(t);
    // The decisions depend on the thresholds of the run.
    m_memo.clear();
    m_watchers.clear();
  }

  // A refusal kept for reuse: its reason, and the region's figures for the visitor.
  struct Refusal
  {
    Refusal_reason reason;
    Region_info info;
  };

  // Keeps the refusal of `seed`, valid as long as no element that its growth read
  // (`last_cells_read()`, which holds `seed`) or a neighbour of one is deleted: the decision is a
  // function of these elements (their vertices, points, neighbours and constraints) and of the
  // thresholds, and an element that gets a new neighbour lost its old one. (A handle reused for a
  // new element was deleted first, so its watchers were already told.)
  void remember_refusal(Element_handle seed, Refusal_reason reason, const Region_info& info)
  {
    if constexpr(Engine::has_local_decisions) {
      const std::size_t stamp = ++m_memo_stamp;
      m_memo[seed] = std::make_pair(stamp, Refusal{reason, info});
      auto watch = [&](Element_handle c) {
        std::vector<std::pair<Element_handle, std::size_t>>& w = m_watchers[c];
        if(w.empty() || w.back().first != seed || w.back().second != stamp) w.emplace_back(seed, stamp);
      };
      watch(seed);
      for(const Element_handle& c : m_engine.last_cells_read()) {
        watch(c);
        for(int j = 0; j < Engine::number_of_neighbors; ++j) watch(m_engine.neighbor(c, j));
      }
    }
  }

  // `h` is deleted: every refusal that read it, or a neighbour of it, no longer holds.
  void forget_refusals_that_read(Element_handle h)
  {
    auto it = m_watchers.find(h);
    if(it == m_watchers.end()) return;
    for(const auto& w : it->second) {
      auto m = m_memo.find(w.first);
      if(m != m_memo.end() && m->second.first == w.second) m_memo.erase(m);
    }
    m_watchers.erase(it);
  }

  // The statistics and the visitor after a decision; false stops the run.
  bool record(Element_handle seed, const std::pair<bool, Refusal_reason>& res, const Region_info& info,
              std::size_t& remeshed_in_pass, Backtracking_statistics& stats)
  {
    if(res.first) {
      ++stats.number_of_regions_remeshed;
      ++remeshed_in_pass;
      if(info.size > stats.largest_cavity) stats.largest_cavity = info.size;
      return m_visitor.region_accepted(info);
    }
    stats.count_refusal(res.second);
    if(m_remaining) m_refused[seed] = res.second;
    return m_visitor.region_refused(info, res.second);
  }

  // `f(h, quality)` for every changeable element, in the engine's order; in the parallel mode the
  // qualities are computed concurrently.
  template <class F>
  void scan(const F& f)
  {
    if constexpr(is_parallel) {
      m_scanned.clear();
      m_engine.for_each_changeable_element([&](Element_handle h) { m_scanned.push_back(h); });
      m_scanned_quality.resize(m_scanned.size());
      for_each_index_concurrently(m_scanned.size(), [&](std::size_t i) {
        m_scanned_quality[i] = m_engine.quality(m_scanned[i]);
      });
      for(std::size_t i = 0; i < m_scanned.size(); ++i) f(m_scanned[i], m_scanned_quality[i]);
      m_scanned.clear();
      m_scanned.shrink_to_fit();
      m_scanned_quality.clear();
      m_scanned_quality.shrink_to_fit();
    } else {
      m_engine.for_each_element(f);
    }
  }

  // One step of the parallel mode (see above); false stops the run.
  template <class OnRemoved, class OnCreated>
  bool run_batch(Heap& heap, std::size_t& seq, std::size_t pass, std::size_t& remeshed_in_pass,
                 Backtracking_statistics& stats, OnRemoved& on_removed, OnCreated& on_created)
  {
    m_batch.clear();
    while(m_batch.size() < concurrent_batch_size && !heap.empty()) {
      Element_handle h;
      double q;
      if(pop_ill_shaped(heap, stats, h, q)) m_batch.emplace_back(h, q);
    }
    const std::size_t n = m_batch.size();
    if(n == 0) return true;
    while(m_growers.size() < n) m_growers.push_back(m_engine.make_grower());
    m_infos.assign(n, Region_info());
    m_results.resize(n);
    for(std::size_t i = 0; i < n; ++i) {
      m_infos[i].seed_quality = m_batch[i].second;
      m_infos[i].pass = pass;
    }
    for_each_index_concurrently(n, [&](std::size_t i) {
      m_results[i] = m_growers[i].grow(m_batch[i].first, m_infos[i]);
    });

    m_deleted.clear();
    m_created.clear();
    for(std::size_t i = 0; i < n; ++i) {
      const Element_handle seed = m_batch[i].first;
      if(m_deleted.count(seed) > 0) {
        // Removed by an earlier region of the batch (its new elements were queued if ill-shaped).
        ++stats.number_of_elements_already_removed;
        continue;
      }
      if(is_stale_region(m_engine, m_growers[i], m_results[i].first, m_deleted, m_created)) {
        ++stats.number_of_regions_postponed;
        push(heap, m_batch[i].second, seq, seed);
        continue;
      }
      if(!m_visitor.region_attempted(m_infos[i])) return false;
      ++stats.number_of_regions_tried;
      if(m_results[i].first) {
        for(const Element_handle& c : m_growers[i].cells()) m_deleted.insert(c);
        m_engine.apply(m_growers[i], m_infos[i], on_removed, on_created);
      }
      if(!record(seed, m_results[i], m_infos[i], remeshed_in_pass, stats)) return false;
    }
    return true;
  }

  Engine& m_engine;
  Visitor& m_visitor;
  Driver_options m_options;
  // The pending elements, each with the sequence number of its current entry in the queue.
  std::unordered_map<Element_handle, std::size_t, typename Engine::Element_hash> m_pending;
  // Where the remaining ill-shaped elements go, and the reason of the last refused region of
  // each element (kept only when they go somewhere).
  std::function<void(Element_handle, double, bool, Refusal_reason)> m_remaining;
  std::unordered_map<Element_handle, Refusal_reason, typename Engine::Element_hash> m_refused;
  // The refusals kept for reuse (each with the stamp of its growth) and, per element, the
  // refusals (seed, stamp) that read it.
  const bool m_reuse = !is_parallel && Engine::has_local_decisions && m_options.reuse_refusals;
  std::unordered_map<Element_handle, std::pair<std::size_t, Refusal>, typename Engine::Element_hash> m_memo;
  std::unordered_map<Element_handle, std::vector<std::pair<Element_handle, std::size_t>>, typename Engine::Element_hash>
    m_watchers;
  std::size_t m_memo_stamp = 0;

  // The parallel mode's buffers.
  std::vector<std::pair<Element_handle, double>> m_batch;
  std::vector<Element_handle> m_scanned;
  std::vector<double> m_scanned_quality;
  std::vector<typename Engine::Region_grower> m_growers;
  std::vector<Region_info> m_infos;
  std::vector<std::pair<bool, Refusal_reason>> m_results;
  std::unordered_set<Element_handle, typename Engine::Element_hash> m_deleted, m_created;
  std::unordered_set<Element_handle, typename Engine::Element_hash> m_new_cells; // see `track_new`
};

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_DRIVER_H
