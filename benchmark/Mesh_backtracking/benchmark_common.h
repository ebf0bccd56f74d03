// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers
//
// Shared pieces of the benchmark program: timers, memory figures, child processes, the records
// written for each (input, configuration) and tetrahedron soups with their boundary.

#ifndef MESH_BACKTRACKING_BENCHMARK_COMMON_H
#define MESH_BACKTRACKING_BENCHMARK_COMMON_H

#include <CGAL/Mesh_backtracking/IO/report_output.h>
#include <CGAL/Mesh_backtracking/Quality_report.h>
#include <CGAL/Mesh_backtracking/Statistics.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/enum.h>
#include <CGAL/Mesh_optimization_return_code.h>
#include <CGAL/backtrack_optimize_mesh_3.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace mb_bench {

namespace MB = CGAL::Mesh_backtracking;

// ---------------------------------------------------------------------------------------------
// Time and memory
// ---------------------------------------------------------------------------------------------

inline double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// User + system CPU time of this process, in seconds.
inline double cpu_time()
{
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

// A field of /proc/self/status in kB ("VmRSS", "VmHWM"), or -1.
inline long proc_status_kb(const char* field)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(field);
  while(std::getline(in, line))
    if(line.compare(0, n, field) == 0 && line.size() > n && line[n] == ':')
      return std::atol(line.c_str() + n + 1);
  return -1;
}

// Resets VmHWM to the current RSS (Linux >= 4.0); false when not possible.
inline bool reset_peak_rss()
{
  std::ofstream out("/proc/self/clear_refs");
  if(!out) return false;
  out << "5";
  out.flush();
  return bool(out);
}

// Peak memory of one step, measured in the process that runs it.
struct Memory_probe
{
  long rss_before_kb = -1;
  long peak_kb = -1;
  bool peak_was_reset = false;
  void start()
  {
    peak_was_reset = reset_peak_rss();
    rss_before_kb = proc_status_kb("VmRSS");
    if(!peak_was_reset) { // fall back on getrusage (peak of the whole process)
      struct rusage ru;
      getrusage(RUSAGE_SELF, &ru);
      rss_before_kb = (std::max)(rss_before_kb, long(ru.ru_maxrss));
    }
  }
  void stop() { peak_kb = peak_was_reset ? proc_status_kb("VmHWM") : [] { struct rusage ru; getrusage(RUSAGE_SELF, &ru); return long(ru.ru_maxrss); }(); }
  long delta_kb() const { return (peak_kb >= 0 && rss_before_kb >= 0) ? (std::max)(0L, peak_kb - rss_before_kb) : -1; }
};

// ---------------------------------------------------------------------------------------------
// Records: one JSON object per line
// ---------------------------------------------------------------------------------------------

// Strings and numbers are written by the package's JSON writer (IO/report_output.h).
using CGAL::Mesh_backtracking::IO::json_number;
using CGAL::Mesh_backtracking::IO::json_string;

class Record
{
public:
  Record& add(const std::string& key, const std::string& v) { return raw(key, json_string(v)); }
  Record& add(const std::string& key, const char* v) { return raw(key, json_string(v)); }
  Record& add(const std::string& key, double v) { return raw(key, json_number(v)); }
  Record& add(const std::string& key, int v) { return raw(key, std::to_string(v)); }
  Record& add(const std::string& key, long v) { return raw(key, std::to_string(v)); }
  Record& add(const std::string& key, std::size_t v) { return raw(key, std::to_string(v)); }
  Record& add(const std::string& key, bool v) { return raw(key, v ? "true" : "false"); }
  Record& raw(const std::string& key, const std::string& json)
  {
    m_fields.emplace_back(key, json);
    return *this;
  }
  std::string str() const
  {
    std::string s = "{";
    for(std::size_t i = 0; i < m_fields.size(); ++i)
      s += (i ? ", " : "") + json_string(m_fields[i].first) + ": " + m_fields[i].second;
    return s + "}";
  }
  // Appends the record as one line (one write(), so that processes never interleave).
  void append_to(const std::string& path) const
  {
    const std::string line = str() + "\n";
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if(fd < 0) throw std::runtime_error("cannot open " + path);
    const ssize_t n = ::write(fd, line.data(), line.size());
    ::close(fd);
    if(n != ssize_t(line.size())) throw std::runtime_error("cannot write " + path);
  }

private:
  std::vector<std::pair<std::string, std::string>> m_fields;
};

// The quality report as one line of JSON (IO::write_quality_report_json() without line breaks).
inline std::string report_json(const MB::Quality_report& r)
{
  std::ostringstream os;
  MB::IO::write_quality_report_json(os, r);
  std::string s = os.str();
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

// The parallel mode (CGAL::Parallel_tag) is measured when the program is linked with TBB.
inline bool benchmark_has_parallel_mode()
{
#ifdef CGAL_LINKED_WITH_TBB
  return true;
#else
  return false;
#endif
}

// The threads the parallel mode may use.
inline int benchmark_threads()
{
#ifdef CGAL_LINKED_WITH_TBB
  return tbb::this_task_arena::max_concurrency();
#else
  return 1;
#endif
}

// `backtrack_optimize_mesh_3<CGAL::Parallel_tag>()` (never called without TBB).
template <class Mesh, class NamedParameters>
CGAL::Mesh_optimization_return_code backtrack_in_parallel(Mesh& mesh, const NamedParameters& np)
{
#ifdef CGAL_LINKED_WITH_TBB
  return CGAL::backtrack_optimize_mesh_3<CGAL::Parallel_tag>(mesh, np);
#else
  return CGAL::backtrack_optimize_mesh_3(mesh, np);
#endif
}

// The statistics of a run: `bt_` and the name of each field (MB::for_each_statistic()), and
// `bt_regions_refused`, their sum over the reasons.
inline void add_statistics(Record& r, const MB::Backtracking_statistics& s)
{
  MB::for_each_statistic(s, [&r](const char* name, auto value) { r.add(std::string("bt_") + name, value); });
  r.add("bt_regions_refused", s.number_of_regions_refused());
}

// ---------------------------------------------------------------------------------------------
// Child processes
// ---------------------------------------------------------------------------------------------

// Runs `body` in a child process (a copy of this one, so with the very same mesh) and waits for
// it. Returns an empty string on success, else what went wrong (signal, exit code, exception).
inline std::string run_in_child(const std::function<void()>& body)
{
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = ::fork();
  if(pid < 0) return "fork failed";
  if(pid == 0) {
    int code = 0;
    try {
      body();
    } catch(const std::exception& e) {
      std::cerr << "error: " << e.what() << std::endl;
      code = 3;
    } catch(...) {
      std::cerr << "error: unknown exception" << std::endl;
      code = 3;
    }
    std::cout.flush();
    std::cerr.flush();
    ::_exit(code);
  }
  int status = 0;
  while(::waitpid(pid, &status, 0) < 0)
    if(errno != EINTR) return "waitpid failed";
  if(WIFSIGNALED(status)) return std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  if(WIFEXITED(status) && WEXITSTATUS(status) != 0) return "exit code " + std::to_string(WEXITSTATUS(status));
  return std::string();
}

// Writes (the same value) to every resident page of every private writable mapping of this
// process, so that a forked child owns its pages before a step is timed: otherwise the first
// write to each page inherited from the parent (the mesh, and the free slots of its containers
// that new cells reuse) costs a copy-on-write fault and a TLB flush, charged to the optimizer.
inline void own_all_pages()
{
  std::ifstream maps("/proc/self/maps");
  std::string line;
  std::vector<std::pair<std::uintptr_t, std::uintptr_t>> ranges;
  while(std::getline(maps, line)) {
    unsigned long lo = 0, hi = 0;
    char perms[8] = {0};
    if(std::sscanf(line.c_str(), "%lx-%lx %7s", &lo, &hi, perms) != 3) continue;
    if(perms[0] == 'r' && perms[1] == 'w' && perms[3] == 'p') ranges.emplace_back(lo, hi);
  }
  const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  std::vector<unsigned char> resident;
  for(const auto& r : ranges) {
    const std::size_t n = (r.second - r.first) / page;
    resident.assign(n, 0);
    if(::mincore(reinterpret_cast<void*>(r.first), r.second - r.first, resident.data()) != 0) continue;
    for(std::size_t i = 0; i < n; ++i)
      if(resident[i] & 1) {
        volatile char* p = reinterpret_cast<volatile char*>(r.first + i * page);
        *p = *p;
      }
  }
}

// Runs an external program; fills its wall-clock time and peak RSS (kB). Returns its exit status
// (or -1 when it could not be started, 128+signal when killed).
inline int run_program(const std::vector<std::string>& argv, double& seconds, long& max_rss_kb,
                       const std::string& workdir = std::string(), double* cpu_seconds = nullptr, bool quiet = true)
{
  std::vector<char*> args;
  for(const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::cout.flush();
  const double t0 = now();
  const pid_t pid = ::fork();
  if(pid < 0) return -1;
  if(pid == 0) {
    if(!workdir.empty() && ::chdir(workdir.c_str()) != 0) ::_exit(127);
    if(quiet) {
      const int fd = ::open("/dev/null", O_WRONLY);
      if(fd >= 0) { ::dup2(fd, 1); ::close(fd); }
    }
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  struct rusage ru;
  while(::wait4(pid, &status, 0, &ru) < 0)
    if(errno != EINTR) return -1;
  seconds = now() - t0;
  max_rss_kb = ru.ru_maxrss;
  if(cpu_seconds != nullptr)
    *cpu_seconds = double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  if(WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WEXITSTATUS(status);
}

// `perf record -g` attached to this process while an object of this class lives (when
// `output` is not empty).
class Perf_session
{
public:
  explicit Perf_session(const std::string& output)
  {
    if(output.empty()) return;
    // posix_spawn (vfork semantics), not fork(): a fork would make every page of this process
    // copy-on-write again, and the profile would be full of page faults.
    const std::string pid = std::to_string(::getpid());
    std::vector<std::string> argv = {"perf", "record", "-g", "-F", "999", "-o", output, "-p", pid};
    std::vector<char*> args;
    for(std::string& a : argv) args.push_back(&a[0]);
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    if(posix_spawnp(&m_pid, "perf", &actions, nullptr, args.data(), environ) != 0) m_pid = -1;
    posix_spawn_file_actions_destroy(&actions);
    if(m_pid > 0) ::usleep(700000); // let perf attach
  }
  ~Perf_session()
  {
    if(m_pid <= 0) return;
    ::kill(m_pid, SIGINT);
    int status = 0;
    ::waitpid(m_pid, &status, 0);
  }

private:
  pid_t m_pid = -1;
};

// ---------------------------------------------------------------------------------------------
// What a boundary triangle allows
// ---------------------------------------------------------------------------------------------

// The largest value of `value(a, b, c, d)` over the apexes d of tetrahedra standing on the
// triangle (a, b, c): a compass search from several starts. It does not depend on the side of the
// triangle (a reflection maps one side onto the other), and every mesh that keeps the triangle
// has a cell standing on it, so for a quality measure it bounds the quality of that cell.
template <class Point, class Value>
double best_apex_value(const Point& a, const Point& b, const Point& c, const Value& value)
{
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  typedef typename Kernel::Vector_3 Vector;
  const Kernel k;
  const auto orientation = k.orientation_3_object();
  const Vector n0 = k.construct_cross_product_vector_3_object()(b - a, c - a);
  if(n0 == CGAL::NULL_VECTOR) return 0.; // a flat triangle: only flat tetrahedra stand on it
  const Vector n = n0 / std::sqrt(CGAL::to_double(n0.squared_length()));
  const double len = std::sqrt((std::max)({CGAL::to_double((b - a).squared_length()),
                                           CGAL::to_double((c - a).squared_length()),
                                           CGAL::to_double((c - b).squared_length())}));
  auto f = [&](const Point& d) { return orientation(a, b, c, d) == CGAL::POSITIVE ? value(a, b, c, d) : -1.; };
  Point best = a + (1. / 3.) * (b - a) + (1. / 3.) * (c - a) + 0.8 * len * n;
  double fb = f(best);
  for(double h : {0.3, 0.8, 1.5})
    for(double u : {0.2, 0.33, 0.6})
      for(double v : {0.2, 0.33, 0.6}) {
        const Point d = a + u * (b - a) + v * (c - a) + h * len * n;
        const double fd = f(d);
        if(fd > fb) { fb = fd; best = d; }
      }
  const Vector dirs[6] = {Vector(1, 0, 0), Vector(-1, 0, 0), Vector(0, 1, 0),
                          Vector(0, -1, 0), Vector(0, 0, 1), Vector(0, 0, -1)};
  double step = 0.3 * len;
  for(int it = 0; it < 2000 && step > 1e-6 * len; ++it) {
    bool moved = false;
    for(const Vector& dir : dirs) {
      const Point d = best + step * dir;
      const double fd = f(d);
      if(fd > fb) { fb = fd; best = d; moved = true; }
    }
    if(!moved) step *= 0.5;
  }
  return fb;
}

// The largest radius ratio, and the largest minimum dihedral angle (degrees), of a tetrahedron
// standing on the triangle.
template <class Point>
double best_radius_ratio_on(const Point& a, const Point& b, const Point& c)
{
  return best_apex_value(a, b, c, [](const Point& p, const Point& q, const Point& r, const Point& s) {
    return MB::Radius_ratio_3()(p, q, r, s);
  });
}

template <class Point>
double best_dihedral_angle_on(const Point& a, const Point& b, const Point& c)
{
  return best_apex_value(a, b, c, [](const Point& p, const Point& q, const Point& r, const Point& s) {
    return MB::Minimum_dihedral_angle_3::degrees(p, q, r, s);
  });
}

// ---------------------------------------------------------------------------------------------
// Tetrahedron soups: quality report and boundary triangles as coordinate triples
// ---------------------------------------------------------------------------------------------

typedef std::array<double, 3> Coords;
typedef std::array<Coords, 4> Tet;
typedef std::array<Coords, 3> Tri_key; // sorted

struct Tet_soup
{
  std::vector<Tet> tets;
  std::vector<int> subdomains;
};

// The facets of exactly one tetrahedron of the soup, or between two subdomains, as sorted
// coordinate triples, sorted.
inline std::vector<Tri_key> boundary_triangles(const Tet_soup& soup)
{
  std::map<Tri_key, std::pair<int, int>> facets; // key -> (count, subdomain of the first)
  static const int faces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for(std::size_t t = 0; t < soup.tets.size(); ++t)
    for(const auto& f : faces) {
      Tri_key k = {soup.tets[t][f[0]], soup.tets[t][f[1]], soup.tets[t][f[2]]};
      std::sort(k.begin(), k.end());
      const int sd = soup.subdomains.empty() ? 1 : soup.subdomains[t];
      auto it = facets.find(k);
      if(it == facets.end())
        facets.emplace(k, std::make_pair(1, sd));
      else {
        ++it->second.first;
        if(it->second.second != sd) it->second.first = -1000; // interface: kept below
      }
    }
  std::vector<Tri_key> r;
  for(const auto& f : facets)
    if(f.second.first == 1 || f.second.first < 0) r.push_back(f.first);
  return r; // already sorted (map order)
}

// The smallest angle (degrees) at which a subdomain of the soup meets itself along an edge of its
// boundary: at each edge of a boundary triangle, the sum of the dihedral angles at the edge of the
// subdomain's tetrahedra around it (180 at most is reported; 180 when there is no such edge). A mesh
// that keeps the boundary keeps the edge, and the cells of the subdomain around it share that
// angle, so one of them has a dihedral angle of at most this much.
inline double boundary_wedge_bound(const Tet_soup& soup)
{
  const std::vector<Tri_key> boundary = boundary_triangles(soup);
  typedef std::pair<Coords, Coords> Edge_key;
  std::set<Edge_key> boundary_edges;
  for(const Tri_key& t : boundary)
    for(int i = 0; i < 3; ++i)
      for(int j = i + 1; j < 3; ++j) boundary_edges.insert(Edge_key((std::min)(t[i], t[j]), (std::max)(t[i], t[j])));
  std::map<std::pair<int, Edge_key>, double> wedge; // (subdomain, edge) -> angle
  static const int edges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  for(std::size_t t = 0; t < soup.tets.size(); ++t) {
    const Tet& c = soup.tets[t];
    const int sd = soup.subdomains.empty() ? 1 : soup.subdomains[t];
    for(const auto& e : edges) {
      const Edge_key k((std::min)(c[e[0]], c[e[1]]), (std::max)(c[e[0]], c[e[1]]));
      if(boundary_edges.count(k) == 0) continue;
      // The angle at edge (a, b) between the faces towards c and towards d.
      const Coords &a = c[e[0]], &b = c[e[1]], &p = c[e[2]], &q = c[e[3]];
      double ab[3], u[3], v[3];
      for(int i = 0; i < 3; ++i) { ab[i] = b[i] - a[i]; u[i] = p[i] - a[i]; v[i] = q[i] - a[i]; }
      const double l2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
      const double du = (u[0] * ab[0] + u[1] * ab[1] + u[2] * ab[2]) / l2, dv = (v[0] * ab[0] + v[1] * ab[1] + v[2] * ab[2]) / l2;
      for(int i = 0; i < 3; ++i) { u[i] -= du * ab[i]; v[i] -= dv * ab[i]; }
      const double cx = u[1] * v[2] - u[2] * v[1], cy = u[2] * v[0] - u[0] * v[2], cz = u[0] * v[1] - u[1] * v[0];
      const double angle = std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), u[0] * v[0] + u[1] * v[1] + u[2] * v[2]);
      wedge[std::make_pair(sd, k)] += angle * 180. / CGAL_PI;
    }
  }
  double bound = 180.;
  for(const auto& w : wedge) bound = (std::min)(bound, w.second);
  return bound;
}

// How many triangles of `before` are missing from `after` (both sorted).
inline std::size_t missing_triangles(const std::vector<Tri_key>& before, const std::vector<Tri_key>& after)
{
  std::vector<Tri_key> d;
  std::set_difference(before.begin(), before.end(), after.begin(), after.end(), std::back_inserter(d));
  return d.size();
}

template <class Point>
MB::Quality_report soup_report(const Tet_soup& soup)
{
  std::vector<std::array<Point, 4>> pts;
  pts.reserve(soup.tets.size());
  auto p = [](const Coords& c) { return Point(c[0], c[1], c[2]); };
  for(const Tet& t : soup.tets) pts.push_back({p(t[0]), p(t[1]), p(t[2]), p(t[3])});
  if(soup.subdomains.empty()) return MB::compute_quality_report_tetrahedra(pts);
  return MB::compute_quality_report_tetrahedra(pts, soup.subdomains);
}

// Command-line options: --key value pairs.
class Arguments
{
public:
  Arguments(int argc, char** argv, int first)
  {
    for(int i = first; i < argc; ++i) {
      std::string k = argv[i];
      if(k.rfind("--", 0) != 0) throw std::runtime_error("unexpected argument " + k);
      k = k.substr(2);
      if(i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0)
        m_values[k] = argv[++i];
      else
        m_values[k] = "1";
    }
  }
  bool has(const std::string& k) const { return m_values.count(k) != 0; }
  std::string get(const std::string& k, const std::string& def = std::string()) const
  {
    auto it = m_values.find(k);
    return it == m_values.end() ? def : it->second;
  }
  double number(const std::string& k, double def) const { return has(k) ? std::stod(get(k)) : def; }
  std::vector<double> numbers(const std::string& k) const
  {
    std::vector<double> r;
    std::stringstream ss(get(k));
    std::string item;
    while(std::getline(ss, item, ','))
      if(!item.empty()) r.push_back(std::stod(item));
    return r;
  }

private:
  std::map<std::string, std::string> m_values;
};

} // namespace mb_bench

int run_mesh_3_benchmark(const mb_bench::Arguments& args);
int run_scaling_benchmark(const mb_bench::Arguments& args);
int run_tetgen_benchmark(const mb_bench::Arguments& args);

#endif // MESH_BACKTRACKING_BENCHMARK_COMMON_H
