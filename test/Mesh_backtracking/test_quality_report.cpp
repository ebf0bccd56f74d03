// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

// Tests of <CGAL/Mesh_backtracking/Quality_report.h> and <CGAL/Mesh_backtracking/IO/report_output.h>:
// every figure of the reports of a Mesh_3 mesh (two nested spheres, no perturbation, no
// exudation), of the triangulations made from it (`convert_to_triangulation_3`, a remeshing
// triangulation with bare points), of its boundary surface and of small ranges is compared with a
// recomputation done here with CGAL's own constructions; the CSV and JSON outputs are parsed back.
// The JSON strings (control characters escaped), the list of the statistics (for_each_statistic,
// every field of Backtracking_statistics) and their JSON and CSV output, and the names of the
// return codes are checked too.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Tetrahedral_remeshing/Remeshing_triangulation_3.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/tetrahedral_remeshing.h>

#include <CGAL/Mesh_backtracking/IO/report_output.h>
#include <CGAL/Mesh_backtracking/Quality_report.h>
#include <CGAL/Mesh_backtracking/Statistics.h>

#include <reference_quality.h>
#include <test_check.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <type_traits>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef K::Point_2 Point_2;
typedef std::array<Point_3, 4> Tet;

typedef CGAL::Labeled_mesh_domain_3<K> Mesh_domain;
typedef CGAL::Mesh_triangulation_3<Mesh_domain>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
typedef CGAL::Mesh_criteria_3<Tr> Mesh_criteria;

namespace MB = CGAL::Mesh_backtracking;
using MB::Quality_report;
using MB::Quality_report_options;

// ------------------------------------------------------------------------------------------------
// The mesh: two nested spheres (subdomain 2 inside radius 0.5, subdomain 1 up to radius 1)
// ------------------------------------------------------------------------------------------------

int nested_spheres(const Point_3& p)
{
  const double r2 = CGAL::to_double(CGAL::squared_distance(p, Point_3(CGAL::ORIGIN)));
  return r2 < 0.25 ? 2 : (r2 < 1. ? 1 : 0);
}

C3t3 make_mesh()
{
  CGAL::get_default_random() = CGAL::Random(0);
  const Mesh_domain domain(std::function<int(const Point_3&)>(nested_spheres),
                           K::Sphere_3(CGAL::ORIGIN, 4.));
  namespace params = CGAL::parameters;
  const Mesh_criteria criteria(params::facet_angle = 30, params::facet_size = 0.12,
                               params::facet_distance = 0.02, params::cell_radius_edge_ratio = 2,
                               params::cell_size = 0.12);
  return CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude());
}

// ------------------------------------------------------------------------------------------------
// Reference figures, recomputed here
// ------------------------------------------------------------------------------------------------

struct Reference
{
  std::size_t count = 0;
  std::map<std::string, std::vector<double> > values; // measure key -> value of each element
  double min_angle = 180., max_angle = 0.;
  std::vector<double> alphas;
  std::vector<double> min_angles;
  std::map<int, double> volumes;
};

Reference reference_of_tetrahedra(const std::vector<std::pair<Tet, int> >& cells)
{
  Reference ref;
  for(const auto& c : cells) {
    const Tet& t = c.first;
    ++ref.count;
    const double alpha = reference::alpha(t);
    ref.values["normalized_gamma"].push_back(reference::gamma(t));
    ref.values["radius_ratio"].push_back(alpha);
    ref.values["minimum_dihedral_angle"].push_back(reference::min_dihedral_normalized(t));
    ref.values["mean_ratio"].push_back(reference::mean_ratio(t));
    double mn, mx;
    reference::dihedral_angles(t, mn, mx);
    ref.min_angle = (std::min)(ref.min_angle, mn);
    ref.max_angle = (std::max)(ref.max_angle, mx);
    ref.alphas.push_back(alpha);
    ref.min_angles.push_back(mn);
    ref.volumes[c.second] += reference::volume(t);
  }
  return ref;
}

Reference reference_of_triangles(const std::vector<std::array<Point_3, 3> >& triangles)
{
  Reference ref;
  for(const auto& t : triangles) {
    ++ref.count;
    const double alpha = reference::triangle_radius_ratio(t[0], t[1], t[2]);
    double mn, mx;
    reference::triangle_angles(t[0], t[1], t[2], mn, mx);
    ref.values["radius_ratio"].push_back(alpha);
    ref.values["minimum_angle"].push_back(mn / 60.);
    ref.values["mean_ratio"].push_back(reference::triangle_mean_ratio(t[0], t[1], t[2]));
    ref.min_angle = (std::min)(ref.min_angle, mn);
    ref.max_angle = (std::max)(ref.max_angle, mx);
    ref.alphas.push_back(alpha);
    ref.min_angles.push_back(mn);
    ref.volumes[1] += reference::triangle_area(t[0], t[1], t[2]);
  }
  return ref;
}

// Checks every figure of `r` against `ref`. Counts of values that fall within `eps` of a
// threshold or bin boundary (where the two computations may round differently) are allowed
// that much slack.
void check_report(const Quality_report& r, const Reference& ref, const Quality_report_options& options,
                  const std::vector<std::string>& measure_keys)
{
  const double eps = 1e-9;
  MB_CHECK_EQUAL(r.number_of_elements, ref.count);
  MB_CHECK_EQUAL(r.measures.size(), measure_keys.size());
  for(std::size_t i = 0; i < measure_keys.size(); ++i) {
    const std::string& key = measure_keys[i];
    MB_CHECK_EQUAL(r.measures[i].name, key);
    MB_CHECK(r.find_measure(key) == &r.measures[i]);
    const std::vector<double>& v = ref.values.at(key);
    double mn = v.front(), mx = v.front(), sum = 0.;
    for(double x : v) {
      mn = (std::min)(mn, x);
      mx = (std::max)(mx, x);
      sum += x;
    }
    // the dihedral angles of CGAL::approximate_dihedral_angle go through acos
    const double tol = (key == "minimum_dihedral_angle" || key == "minimum_angle") ? 1e-7 : 1e-9;
    MB_CHECK_CLOSE(r.measure(key).min, mn, tol);
    MB_CHECK_CLOSE(r.measure(key).max, mx, tol);
    MB_CHECK_CLOSE(r.measure(key).avg, sum / double(v.size()), tol);
    MB_CHECK(r.measure(key).min <= r.measure(key).avg && r.measure(key).avg <= r.measure(key).max);
  }
  MB_CHECK_CLOSE(r.min_angle, ref.min_angle, 1e-6);
  MB_CHECK_CLOSE(r.max_angle, ref.max_angle, 1e-6);

  std::size_t inverted = 0, flat = 0;
  for(double a : ref.alphas) {
    if(a < 0.) ++inverted;
    if(a == 0.) ++flat;
  }
  MB_CHECK_EQUAL(r.number_of_inverted, inverted);
  MB_CHECK_EQUAL(r.number_of_flat, flat);

  MB_CHECK_EQUAL(r.alpha_below.size(), options.alpha_thresholds.size());
  for(std::size_t i = 0; i < options.alpha_thresholds.size(); ++i) {
    const double t = options.alpha_thresholds[i];
    MB_CHECK_EQUAL(r.alpha_below[i].threshold, t);
    std::size_t below = 0, near = 0;
    for(double a : ref.alphas) {
      if(a < t) ++below;
      if(std::abs(a - t) < eps) ++near;
    }
    MB_CHECK_MSG(r.alpha_below[i].count + near >= below && r.alpha_below[i].count <= below + near,
                 "alpha < " << t << ": " << r.alpha_below[i].count << " vs " << below);
  }
  MB_CHECK_EQUAL(r.angle_below.size(), options.angle_thresholds.size());
  for(std::size_t i = 0; i < options.angle_thresholds.size(); ++i) {
    const double t = options.angle_thresholds[i];
    MB_CHECK_EQUAL(r.angle_below[i].threshold, t);
    std::size_t below = 0, near = 0;
    for(std::size_t k = 0; k < ref.min_angles.size(); ++k) {
      if(ref.alphas[k] <= 0. || ref.min_angles[k] < t) ++below;
      if(std::abs(ref.min_angles[k] - t) < 1e-6) ++near;
    }
    MB_CHECK_MSG(r.angle_below[i].count + near >= below && r.angle_below[i].count <= below + near,
                 "angle < " << t << ": " << r.angle_below[i].count << " vs " << below);
  }

  std::array<std::size_t, 10> bins{};
  std::size_t near_boundary = 0;
  for(double a : ref.alphas) {
    int b = a <= 0. ? 0 : int(std::floor(a * 10.));
    b = (std::max)(0, (std::min)(9, b));
    ++bins[std::size_t(b)];
    if(a > 0. && std::abs(a * 10. - std::round(a * 10.)) < 10. * eps) ++near_boundary;
  }
  std::size_t histogram_total = 0;
  for(std::size_t b = 0; b < 10; ++b) {
    histogram_total += r.alpha_histogram[b];
    const std::size_t lo = (std::min)(bins[b], r.alpha_histogram[b]);
    const std::size_t hi = (std::max)(bins[b], r.alpha_histogram[b]);
    MB_CHECK_MSG(hi - lo <= near_boundary,
                 "histogram bin " << b << ": " << r.alpha_histogram[b] << " vs " << bins[b]);
  }
  MB_CHECK_EQUAL(histogram_total, r.number_of_elements);

  MB_CHECK_EQUAL(r.volume_per_subdomain.size(), ref.volumes.size());
  double total = 0.;
  for(const auto& p : ref.volumes) {
    MB_CHECK(r.volume_per_subdomain.count(p.first) == 1);
    MB_CHECK_CLOSE(r.volume_per_subdomain.at(p.first), p.second, 1e-9 * (std::max)(1., std::abs(p.second)));
    total += p.second;
  }
  MB_CHECK_CLOSE(r.total_volume(), total, 1e-9 * (std::max)(1., std::abs(total)));
}

const std::vector<std::string> tetrahedron_keys = {"normalized_gamma", "radius_ratio",
                                                   "minimum_dihedral_angle", "mean_ratio"};
const std::vector<std::string> triangle_keys = {"radius_ratio", "minimum_angle", "mean_ratio"};

// ------------------------------------------------------------------------------------------------
// Parsing the CSV and JSON outputs back
// ------------------------------------------------------------------------------------------------

// "quantity,key" -> value
std::map<std::string, std::string> parse_csv(const std::string& text)
{
  std::map<std::string, std::string> rows;
  std::istringstream is(text);
  std::string line;
  MB_CHECK(std::getline(is, line));
  MB_CHECK_EQUAL(line, std::string("quantity,key,value"));
  while(std::getline(is, line)) {
    const std::size_t a = line.find(','), b = line.find(',', a + 1);
    MB_CHECK_MSG(a != std::string::npos && b != std::string::npos && line.find(',', b + 1) == std::string::npos,
                 "bad CSV line: " << line);
    const std::string id = line.substr(0, b);
    MB_CHECK_MSG(rows.count(id) == 0, "repeated CSV line: " << line);
    rows[id] = line.substr(b + 1);
  }
  return rows;
}

double number(const std::string& s)
{
  std::size_t used = 0;
  const double v = std::stod(s, &used);
  MB_CHECK_MSG(used == s.size(), "not a number: '" << s << "'");
  return v;
}

std::string threshold_key(double t)
{
  std::ostringstream os;
  os.precision(17);
  os << t;
  return os.str();
}

void check_csv(const Quality_report& r)
{
  std::ostringstream os;
  MB::IO::write_quality_report_csv(os, r);
  const std::map<std::string, std::string> rows = parse_csv(os.str());
  MB_CHECK_EQUAL(rows.at("element_kind,"), r.element_name());
  MB_CHECK_EQUAL(number(rows.at("number_of_elements,")), double(r.number_of_elements));
  for(const auto& m : r.measures) {
    // 17 significant digits: the numbers read back exactly
    MB_CHECK_EQUAL(number(rows.at(m.name + ",min")), m.min);
    MB_CHECK_EQUAL(number(rows.at(m.name + ",avg")), m.avg);
    MB_CHECK_EQUAL(number(rows.at(m.name + ",max")), m.max);
  }
  MB_CHECK_EQUAL(number(rows.at("angle_degrees,min")), r.min_angle);
  MB_CHECK_EQUAL(number(rows.at("angle_degrees,max")), r.max_angle);
  MB_CHECK_EQUAL(number(rows.at("number_of_inverted,")), double(r.number_of_inverted));
  MB_CHECK_EQUAL(number(rows.at("number_of_flat,")), double(r.number_of_flat));
  for(const auto& t : r.alpha_below)
    MB_CHECK_EQUAL(number(rows.at("alpha_below," + threshold_key(t.threshold))), double(t.count));
  for(const auto& t : r.angle_below)
    MB_CHECK_EQUAL(number(rows.at("angle_below," + threshold_key(t.threshold))), double(t.count));
  for(std::size_t b = 0; b < 10; ++b)
    MB_CHECK_EQUAL(number(rows.at("alpha_histogram," + std::to_string(b))), double(r.alpha_histogram[b]));
  for(const auto& p : r.volume_per_subdomain)
    MB_CHECK_EQUAL(number(rows.at("volume," + std::to_string(p.first))), p.second);
  MB_CHECK_EQUAL(number(rows.at("total_volume,")), r.total_volume());
  const std::size_t expected_rows = 2 + 3 * r.measures.size() + 2 + 2 + r.alpha_below.size() +
                                    r.angle_below.size() + 10 + r.volume_per_subdomain.size() + 1;
  MB_CHECK_EQUAL(rows.size(), expected_rows);
}

// A small JSON reader: enough for the reports.
struct Json
{
  enum Type { NUL, BOOL, NUMBER, STRING, ARRAY, OBJECT } type = NUL;
  double num = 0.;
  bool boolean = false;
  std::string str;
  std::vector<Json> arr;
  std::map<std::string, Json> obj;

  const Json& operator[](const std::string& k) const
  {
    MB_CHECK_MSG(type == OBJECT && obj.count(k) == 1, "no JSON member " << k);
    return obj.at(k);
  }
  const Json& operator[](std::size_t i) const
  {
    MB_CHECK(type == ARRAY && i < arr.size());
    return arr[i];
  }
  double number() const
  {
    MB_CHECK(type == NUMBER);
    return num;
  }
};

class Json_parser
{
public:
  explicit Json_parser(const std::string& s) : m_s(s) {}

  Json parse_document()
  {
    Json v = parse();
    skip();
    MB_CHECK_MSG(m_i == m_s.size(), "trailing characters after JSON at " << m_i);
    return v;
  }

private:
  void skip()
  {
    while(m_i < m_s.size() && std::isspace(static_cast<unsigned char>(m_s[m_i]))) ++m_i;
  }
  void expect(char c)
  {
    skip();
    MB_CHECK_MSG(m_i < m_s.size() && m_s[m_i] == c, "JSON: expected '" << c << "' at " << m_i);
    ++m_i;
  }
  bool accept(char c)
  {
    skip();
    if(m_i < m_s.size() && m_s[m_i] == c) {
      ++m_i;
      return true;
    }
    return false;
  }
  // A JSON string, decoded: no raw control character (below 0x20) may appear in it, and only the
  // escapes of JSON (\uXXXX below 0x80 here).
  std::string parse_string()
  {
    expect('"');
    std::string out;
    while(m_i < m_s.size() && m_s[m_i] != '"') {
      const char c = m_s[m_i++];
      MB_CHECK_MSG(static_cast<unsigned char>(c) >= 0x20, "JSON: raw control character " << int(c) << " in a string at " << m_i - 1);
      if(c != '\\') {
        out += c;
        continue;
      }
      MB_CHECK(m_i < m_s.size());
      const char e = m_s[m_i++];
      switch(e) {
      case '"': case '\\': case '/': out += e; break;
      case 'b': out += '\b'; break;
      case 'f': out += '\f'; break;
      case 'n': out += '\n'; break;
      case 'r': out += '\r'; break;
      case 't': out += '\t'; break;
      case 'u': {
        MB_CHECK_MSG(m_i + 4 <= m_s.size(), "JSON: truncated \\u escape");
        const unsigned long code = std::stoul(m_s.substr(m_i, 4), nullptr, 16);
        MB_CHECK_MSG(code < 0x80, "JSON: \\u escape beyond ASCII in a test string");
        out += static_cast<char>(code);
        m_i += 4;
        break;
      }
      default: MB_CHECK_MSG(false, "JSON: bad escape \\" << e);
      }
    }
    expect('"');
    return out;
  }
  bool accept_word(const char* w)
  {
    const std::string word(w);
    if(m_s.compare(m_i, word.size(), word) == 0) {
      m_i += word.size();
      return true;
    }
    return false;
  }
  Json parse()
  {
    skip();
    MB_CHECK_MSG(m_i < m_s.size(), "JSON: unexpected end");
    Json v;
    const char c = m_s[m_i];
    if(c == '{') {
      v.type = Json::OBJECT;
      ++m_i;
      if(!accept('}')) {
        do {
          skip();
          const std::string k = parse_string();
          expect(':');
          MB_CHECK_MSG(v.obj.count(k) == 0, "JSON: repeated member " << k);
          v.obj[k] = parse();
        } while(accept(','));
        expect('}');
      }
    } else if(c == '[') {
      v.type = Json::ARRAY;
      ++m_i;
      if(!accept(']')) {
        do {
          v.arr.push_back(parse());
        } while(accept(','));
        expect(']');
      }
    } else if(c == '"') {
      v.type = Json::STRING;
      v.str = parse_string();
    } else if(accept_word("null")) {
      v.type = Json::NUL;
    } else if(accept_word("true") || accept_word("false")) {
      v.type = Json::BOOL;
      v.boolean = (m_s[m_i - 1] == 'e' && m_s[m_i - 2] == 'u');
    } else {
      v.type = Json::NUMBER;
      const char* begin = m_s.c_str() + m_i;
      char* end = nullptr;
      v.num = std::strtod(begin, &end);
      MB_CHECK_MSG(end != begin, "JSON: bad value at " << m_i);
      m_i += std::size_t(end - begin);
    }
    return v;
  }

  const std::string& m_s;
  std::size_t m_i = 0;
};

void check_json(const Quality_report& r)
{
  std::ostringstream os;
  MB::IO::write_quality_report_json(os, r);
  const std::string text = os.str();
  const Json j = Json_parser(text).parse_document();
  MB_CHECK(j.type == Json::OBJECT);
  MB_CHECK_EQUAL(j["element_kind"].str, r.element_name());
  MB_CHECK_EQUAL(j["number_of_elements"].number(), double(r.number_of_elements));
  MB_CHECK_EQUAL(j["measures"].obj.size(), r.measures.size());
  for(const auto& m : r.measures) {
    MB_CHECK_EQUAL(j["measures"][m.name]["min"].number(), m.min);
    MB_CHECK_EQUAL(j["measures"][m.name]["avg"].number(), m.avg);
    MB_CHECK_EQUAL(j["measures"][m.name]["max"].number(), m.max);
  }
  MB_CHECK_EQUAL(j["angle_degrees"]["min"].number(), r.min_angle);
  MB_CHECK_EQUAL(j["angle_degrees"]["max"].number(), r.max_angle);
  MB_CHECK_EQUAL(j["number_of_inverted"].number(), double(r.number_of_inverted));
  MB_CHECK_EQUAL(j["number_of_flat"].number(), double(r.number_of_flat));
  MB_CHECK_EQUAL(j["alpha_below"].arr.size(), r.alpha_below.size());
  for(std::size_t i = 0; i < r.alpha_below.size(); ++i) {
    MB_CHECK_EQUAL(j["alpha_below"][i]["threshold"].number(), r.alpha_below[i].threshold);
    MB_CHECK_EQUAL(j["alpha_below"][i]["count"].number(), double(r.alpha_below[i].count));
  }
  MB_CHECK_EQUAL(j["angle_below"].arr.size(), r.angle_below.size());
  for(std::size_t i = 0; i < r.angle_below.size(); ++i) {
    MB_CHECK_EQUAL(j["angle_below"][i]["threshold"].number(), r.angle_below[i].threshold);
    MB_CHECK_EQUAL(j["angle_below"][i]["count"].number(), double(r.angle_below[i].count));
  }
  MB_CHECK_EQUAL(j["alpha_histogram"].arr.size(), std::size_t(10));
  for(std::size_t b = 0; b < 10; ++b)
    MB_CHECK_EQUAL(j["alpha_histogram"][b].number(), double(r.alpha_histogram[b]));
  MB_CHECK_EQUAL(j["volume_per_subdomain"].obj.size(), r.volume_per_subdomain.size());
  for(const auto& p : r.volume_per_subdomain)
    MB_CHECK_EQUAL(j["volume_per_subdomain"][std::to_string(p.first)].number(), p.second);
  MB_CHECK_EQUAL(j["total_volume"].number(), r.total_volume());
}

void check_outputs(const Quality_report& r)
{
  check_csv(r);
  check_json(r);
  std::ostringstream os;
  MB::IO::print_quality_report(os, r);
  const std::string text = os.str();
  MB_CHECK(text.find("Mesh quality report: " + std::to_string(r.number_of_elements) + " " +
                     r.element_name()) == 0);
  if(r.number_of_elements > 0) {
    for(const auto& m : r.measures)
      MB_CHECK(text.find(m.label) != std::string::npos);
    MB_CHECK(text.find("histogram") != std::string::npos);
    MB_CHECK(text.find("[0.9, 1.0]") != std::string::npos);
  }
}

bool same_counts(const Quality_report& a, const Quality_report& b)
{
  if(a.number_of_elements != b.number_of_elements || a.alpha_histogram != b.alpha_histogram ||
     a.number_of_inverted != b.number_of_inverted || a.number_of_flat != b.number_of_flat ||
     a.alpha_below.size() != b.alpha_below.size() || a.angle_below.size() != b.angle_below.size())
    return false;
  for(std::size_t i = 0; i < a.alpha_below.size(); ++i)
    if(a.alpha_below[i].count != b.alpha_below[i].count) return false;
  for(std::size_t i = 0; i < a.angle_below.size(); ++i)
    if(a.angle_below[i].count != b.angle_below[i].count) return false;
  return true;
}

void check_same_report(const Quality_report& a, const Quality_report& b)
{
  MB_CHECK(same_counts(a, b));
  MB_CHECK_EQUAL(a.measures.size(), b.measures.size());
  for(std::size_t i = 0; i < a.measures.size(); ++i) {
    MB_CHECK_EQUAL(a.measures[i].name, b.measures[i].name);
    MB_CHECK_EQUAL(a.measures[i].min, b.measures[i].min);
    MB_CHECK_EQUAL(a.measures[i].max, b.measures[i].max);
    MB_CHECK_CLOSE(a.measures[i].avg, b.measures[i].avg, 1e-12);
  }
  MB_CHECK_EQUAL(a.min_angle, b.min_angle);
  MB_CHECK_EQUAL(a.max_angle, b.max_angle);
  MB_CHECK_EQUAL(a.volume_per_subdomain.size(), b.volume_per_subdomain.size());
  for(const auto& p : a.volume_per_subdomain)
    MB_CHECK_CLOSE(b.volume_per_subdomain.at(p.first), p.second, 1e-12);
}

// ------------------------------------------------------------------------------------------------

void test_c3t3(const C3t3& c3t3, Quality_report& report)
{
  std::cout << "== report of the Mesh_3 complex" << std::endl;
  std::vector<std::pair<Tet, int> > cells;
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    const Tet t = {c->vertex(0)->point().point(), c->vertex(1)->point().point(),
                   c->vertex(2)->point().point(), c->vertex(3)->point().point()};
    MB_CHECK(CGAL::orientation(t[0], t[1], t[2], t[3]) == CGAL::POSITIVE);
    cells.push_back(std::make_pair(t, int(c3t3.subdomain_index(c))));
  }
  std::cout << "  " << cells.size() << " cells in the complex" << std::endl;
  MB_CHECK(cells.size() >= 5000 && cells.size() <= 20000);

  report = MB::compute_quality_report(c3t3);
  MB::IO::print_quality_report(std::cout, report);
  const Reference ref = reference_of_tetrahedra(cells);
  check_report(report, ref, Quality_report_options(), tetrahedron_keys);
  check_outputs(report);

  // What a Mesh_3 mesh of two nested unit spheres must look like.
  MB_CHECK(report.element_kind == MB::Element_kind::TETRAHEDRA);
  MB_CHECK_EQUAL(report.number_of_elements, std::size_t(c3t3.number_of_cells_in_complex()));
  MB_CHECK_EQUAL(report.number_of_inverted, std::size_t(0));
  MB_CHECK_EQUAL(report.number_of_flat, std::size_t(0));
  MB_CHECK_EQUAL(report.volume_per_subdomain.size(), std::size_t(2));
  const double ball = 4. / 3. * CGAL_PI;
  MB_CHECK_MSG(std::abs(report.volume_per_subdomain.at(2) - ball / 8.) < 0.06 * ball / 8.,
               report.volume_per_subdomain.at(2));
  MB_CHECK_MSG(std::abs(report.total_volume() - ball) < 0.03 * ball, report.total_volume());
  MB_CHECK(report.measure("radius_ratio").min > 0. && report.measure("radius_ratio").max <= 1.);
  MB_CHECK(report.measure("radius_ratio").avg > 0.5);
  MB_CHECK(report.min_angle > 0. && report.max_angle < 180.);
  MB_CHECK(report.angle_below.size() == 4 && report.alpha_below.size() == 1);
  for(std::size_t i = 1; i < report.angle_below.size(); ++i)
    MB_CHECK(report.angle_below[i - 1].count <= report.angle_below[i].count);

  // Other thresholds.
  Quality_report_options options;
  options.alpha_thresholds = {0.05, 0.2, 0.3, 0.5};
  options.angle_thresholds = {1., 30.};
  const Quality_report custom = MB::compute_quality_report(c3t3, options);
  check_report(custom, ref, options, tetrahedron_keys);
  check_outputs(custom);
  MB_CHECK(custom.alpha_histogram == report.alpha_histogram);
  MB_CHECK(custom.alpha_below[0].count <= custom.alpha_below[1].count);
  // bins 0 and 1 are the elements below alpha 0.2
  MB_CHECK_EQUAL(custom.alpha_below[1].count, custom.alpha_histogram[0] + custom.alpha_histogram[1]);

  // The same cells as a plain range, with and without subdomain indices.
  std::vector<Tet> tets;
  std::vector<int> ids;
  for(const auto& c : cells) {
    tets.push_back(c.first);
    ids.push_back(c.second);
  }
  const Quality_report from_range = MB::compute_quality_report_tetrahedra(tets, ids);
  check_same_report(report, from_range);
  const Quality_report from_range_options = MB::compute_quality_report_tetrahedra(tets, ids, options);
  check_same_report(custom, from_range_options);
  const Quality_report without_ids = MB::compute_quality_report_tetrahedra(tets);
  MB_CHECK(same_counts(report, without_ids));
  MB_CHECK_EQUAL(without_ids.volume_per_subdomain.size(), std::size_t(1));
  MB_CHECK_CLOSE(without_ids.volume_per_subdomain.at(1), report.total_volume(), 1e-9);
  const Quality_report without_ids_options = MB::compute_quality_report_tetrahedra(tets, options);
  MB_CHECK(same_counts(custom, without_ids_options));
}

void test_converted_triangulation(const C3t3& c3t3, const Quality_report& c3t3_report)
{
  std::cout << "== report of convert_to_triangulation_3(c3t3)" << std::endl;
  const auto tr = CGAL::convert_to_triangulation_3(c3t3); // a copy: c3t3 stays as it is
  MB_CHECK(tr.is_valid());
  std::vector<std::pair<Tet, int> > cells;
  std::size_t outside = 0;
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    if(c->subdomain_index() == 0) {
      ++outside;
      continue;
    }
    cells.push_back(std::make_pair(Tet{c->vertex(0)->point().point(), c->vertex(1)->point().point(),
                                       c->vertex(2)->point().point(), c->vertex(3)->point().point()},
                                   int(c->subdomain_index())));
  }
  std::cout << "  " << cells.size() << " cells in subdomains, " << outside << " outside" << std::endl;
  MB_CHECK(outside > 0);

  const Quality_report report = MB::compute_quality_report_triangulation_3(tr);
  check_report(report, reference_of_tetrahedra(cells), Quality_report_options(), tetrahedron_keys);
  check_same_report(c3t3_report, report);
  check_outputs(report);
}

void test_remeshing_triangulation(const C3t3& c3t3)
{
  std::cout << "== report of a remeshing triangulation with bare points" << std::endl;
  typedef CGAL::Tetrahedral_remeshing::Remeshing_triangulation_3<K> Remeshing_triangulation;
  std::vector<Point_3> points;
  for(auto v = c3t3.triangulation().finite_vertices_begin();
      v != c3t3.triangulation().finite_vertices_end(); ++v)
    points.push_back(v->point().point());
  Remeshing_triangulation tr;
  tr.insert(points.begin(), points.end());
  MB_CHECK(tr.dimension() == 3);

  // Subdomains by the centroid; the cells with x > 0.5 are left out (index 0).
  std::vector<std::pair<Tet, int> > cells;
  std::size_t outside = 0;
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    const Tet t = {c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(),
                   c->vertex(3)->point()};
    const Point_3 g = CGAL::centroid(t[0], t[1], t[2], t[3]);
    const int index = g.x() > 0.5 ? 0 : (nested_spheres(g) == 2 ? 2 : 1);
    c->set_subdomain_index(index);
    if(index == 0)
      ++outside;
    else
      cells.push_back(std::make_pair(t, index));
  }
  std::cout << "  " << cells.size() << " cells in subdomains, " << outside << " left out" << std::endl;
  MB_CHECK(outside > 0 && cells.size() > 1000);

  Quality_report_options options;
  options.alpha_thresholds = {0.1, 0.25};
  const Quality_report report = MB::compute_quality_report_triangulation_3(tr, options);
  check_report(report, reference_of_tetrahedra(cells), options, tetrahedron_keys);
  check_outputs(report);
  MB_CHECK_EQUAL(report.number_of_elements, cells.size());
}

void test_face_graphs(const C3t3& c3t3)
{
  std::cout << "== report of the boundary surfaces (Surface_mesh) and of a Polyhedron_3" << std::endl;
  typedef CGAL::Surface_mesh<Point_3> Surface_mesh;
  Surface_mesh sm;
  CGAL::facets_in_complex_3_to_triangle_mesh(c3t3, sm);
  MB_CHECK(CGAL::is_triangle_mesh(sm));
  std::vector<std::array<Point_3, 3> > triangles;
  for(auto f : sm.faces()) {
    const auto h = sm.halfedge(f);
    triangles.push_back({sm.point(sm.source(h)), sm.point(sm.target(h)),
                         sm.point(sm.target(sm.next(h)))});
  }
  std::cout << "  " << triangles.size() << " triangles" << std::endl;
  MB_CHECK(triangles.size() > 1000);

  const Quality_report report = MB::compute_quality_report_face_graph(sm);
  MB::IO::print_quality_report(std::cout, report);
  check_report(report, reference_of_triangles(triangles), Quality_report_options(), triangle_keys);
  check_outputs(report);
  MB_CHECK(report.element_kind == MB::Element_kind::TRIANGLES);
  // the spheres of radius 1 and 0.5
  MB_CHECK_MSG(std::abs(report.total_volume() - 5. * CGAL_PI) < 0.03 * 5. * CGAL_PI, report.total_volume());
  MB_CHECK_EQUAL(report.number_of_inverted, std::size_t(0));
  // Mesh_3's facet angle criterion is 30 degrees
  MB_CHECK(report.min_angle > 25.);

  Quality_report_options options;
  options.angle_thresholds = {29., 35.};
  const Quality_report with_map = MB::compute_quality_report_face_graph(sm, sm.points(), options);
  check_report(with_map, reference_of_triangles(triangles), options, triangle_keys);
  MB_CHECK_EQUAL(with_map.measure("mean_ratio").min, report.measure("mean_ratio").min);

  const Quality_report from_range = MB::compute_quality_report_triangles(triangles);
  check_same_report(report, from_range);

  typedef CGAL::Polyhedron_3<K> Polyhedron;
  Polyhedron poly;
  const double h = std::sqrt(2.) / 2.;
  poly.make_tetrahedron(Point_3(1, 0, -h), Point_3(-1, 0, -h), Point_3(0, 1, h), Point_3(0, -1, h));
  const Quality_report regular = MB::compute_quality_report_face_graph(poly);
  MB_CHECK_EQUAL(regular.number_of_elements, std::size_t(4));
  for(const auto& m : regular.measures) {
    MB_CHECK_CLOSE(m.min, 1., 1e-12);
    MB_CHECK_CLOSE(m.max, 1., 1e-12);
  }
  MB_CHECK_CLOSE(regular.min_angle, 60., 1e-9);
  MB_CHECK_CLOSE(regular.total_volume(), 4. * std::sqrt(3.), 1e-12); // 4 triangles of side 2
  MB_CHECK_EQUAL(regular.alpha_histogram[9], std::size_t(4));
  check_outputs(regular);
}

void test_small_ranges()
{
  std::cout << "== small ranges: empty, inverted, flat, 2D triangles" << std::endl;
  const Quality_report empty = MB::compute_quality_report_tetrahedra(std::vector<Tet>());
  MB_CHECK_EQUAL(empty.number_of_elements, std::size_t(0));
  MB_CHECK(empty.volume_per_subdomain.empty());
  for(const auto& m : empty.measures)
    MB_CHECK(m.min == 0. && m.avg == 0. && m.max == 0.);
  check_outputs(empty);

  const double h = std::sqrt(2.) / 2.;
  const Tet regular = {Point_3(-1, 0, -h), Point_3(1, 0, -h), Point_3(0, 1, h), Point_3(0, -1, h)};
  MB_CHECK(CGAL::orientation(regular[0], regular[1], regular[2], regular[3]) == CGAL::POSITIVE);
  const Tet inverted = {regular[1], regular[0], regular[2], regular[3]};
  const Tet flat = {Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(1, 1, 0)};
  const Tet corner = {Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0, 0, 1)};
  const std::vector<Tet> tets = {regular, inverted, flat, corner};
  const std::vector<int> ids = {3, 3, 5, 7};
  const Quality_report r = MB::compute_quality_report_tetrahedra(tets, ids);
  MB::IO::print_quality_report(std::cout, r);
  std::vector<std::pair<Tet, int> > cells;
  for(std::size_t i = 0; i < tets.size(); ++i)
    cells.push_back(std::make_pair(tets[i], ids[i]));
  MB_CHECK_EQUAL(r.number_of_elements, std::size_t(4));
  MB_CHECK_EQUAL(r.number_of_inverted, std::size_t(1));
  MB_CHECK_EQUAL(r.number_of_flat, std::size_t(1));
  MB_CHECK_CLOSE(r.measure("radius_ratio").min, -1., 1e-12);
  MB_CHECK_CLOSE(r.measure("radius_ratio").max, 1., 1e-12);
  MB_CHECK_CLOSE(r.measure("radius_ratio").avg, (std::sqrt(3.) - 1.) / 4., 1e-12);
  MB_CHECK_EQUAL(r.alpha_histogram[0], std::size_t(2)); // inverted and flat
  MB_CHECK_EQUAL(r.alpha_histogram[7], std::size_t(1)); // corner: sqrt(3) - 1
  MB_CHECK_EQUAL(r.alpha_histogram[9], std::size_t(1)); // regular: exactly 1
  MB_CHECK_EQUAL(r.alpha_below[0].count, std::size_t(2));
  for(const auto& t : r.angle_below)
    MB_CHECK_EQUAL(t.count, std::size_t(2)); // inverted and flat count below every threshold
  MB_CHECK_CLOSE(r.volume_per_subdomain.at(3), 0., 1e-12); // +V and -V
  MB_CHECK_EQUAL(r.volume_per_subdomain.at(5), 0.);
  MB_CHECK_CLOSE(r.volume_per_subdomain.at(7), 1. / 6., 1e-15);
  MB_CHECK_EQUAL(r.min_angle, 0.);
  MB_CHECK_CLOSE(r.max_angle, 180., 1e-9);
  check_outputs(r);

  // 2D triangles: a clockwise triangle is inverted
  const std::vector<std::array<Point_2, 3> > triangles = {
    {Point_2(0, 0), Point_2(2, 0), Point_2(1, std::sqrt(3.))},
    {Point_2(2, 0), Point_2(0, 0), Point_2(1, std::sqrt(3.))},
    {Point_2(0, 0), Point_2(1, 0), Point_2(0, 1)}};
  const Quality_report t = MB::compute_quality_report_triangles(triangles);
  MB_CHECK(t.element_kind == MB::Element_kind::TRIANGLES);
  MB_CHECK_EQUAL(t.number_of_elements, std::size_t(3));
  MB_CHECK_EQUAL(t.number_of_inverted, std::size_t(1));
  MB_CHECK_CLOSE(t.measure("radius_ratio").min, -1., 1e-12);
  MB_CHECK_CLOSE(t.measure("minimum_angle").max, 1., 1e-12);
  MB_CHECK_CLOSE(t.min_angle, 45., 1e-9);
  MB_CHECK_CLOSE(t.max_angle, 90., 1e-9);
  MB_CHECK_CLOSE(t.total_volume(), 0.5, 1e-12); // signed areas: +A, -A, 1/2
  MB_CHECK_EQUAL(t.alpha_histogram[0], std::size_t(1));
  MB_CHECK_EQUAL(t.alpha_histogram[8], std::size_t(1)); // 2 (sqrt(2) - 1) = 0.828
  MB_CHECK_EQUAL(t.alpha_histogram[9], std::size_t(1));
  check_outputs(t);

  // histogram bins
  MB_CHECK_EQUAL(Quality_report::histogram_bin(-0.5), std::size_t(0));
  MB_CHECK_EQUAL(Quality_report::histogram_bin(0.), std::size_t(0));
  MB_CHECK_EQUAL(Quality_report::histogram_bin(0.05), std::size_t(0));
  MB_CHECK_EQUAL(Quality_report::histogram_bin(0.15), std::size_t(1));
  MB_CHECK_EQUAL(Quality_report::histogram_bin(0.95), std::size_t(9));
  MB_CHECK_EQUAL(Quality_report::histogram_bin(1.), std::size_t(9));
  MB_CHECK_EQUAL(Quality_report::histogram_bin_label(0), std::string("[0.0, 0.1)"));
  MB_CHECK_EQUAL(Quality_report::histogram_bin_label(9), std::string("[0.9, 1.0]"));

  bool thrown = false;
  try {
    r.measure("no such measure");
  } catch(const std::out_of_range&) {
    thrown = true;
  }
  MB_CHECK(thrown);
  MB_CHECK(r.find_measure("minimum_angle") == nullptr);
  MB_CHECK(t.find_measure("minimum_angle") != nullptr);
}

void test_side_by_side(const Quality_report& a, const Quality_report& b, const Quality_report& tri)
{
  std::cout << "== side by side" << std::endl;
  std::ostringstream os;
  MB::IO::print_side_by_side(os, a, b);
  const std::string two = os.str();
  std::cout << two;
  MB_CHECK(two.find("before") != std::string::npos && two.find("after") != std::string::npos);
  MB_CHECK(two.find("change") != std::string::npos);
  MB_CHECK(two.find(std::to_string(a.number_of_elements)) != std::string::npos);
  MB_CHECK(two.find("radius ratio (alpha) min") != std::string::npos);

  // every line has the same layout: label, then one column per report and the change
  std::istringstream is(two);
  std::string line;
  std::size_t lines = 0;
  while(std::getline(is, line)) {
    ++lines;
    MB_CHECK(line.size() > 10);
  }
  MB_CHECK(lines > 30);

  std::ostringstream os3;
  MB::IO::print_side_by_side(os3, {a, b, tri}, {"c3t3", "triangulation", "surface"});
  const std::string three = os3.str();
  MB_CHECK(three.find("c3t3") != std::string::npos && three.find("surface") != std::string::npos);
  MB_CHECK(three.find("change") == std::string::npos);
  MB_CHECK(three.find("triangles") != std::string::npos);
  // rows of one kind only are shown as "-" for the others
  MB_CHECK(three.find("normalized gamma min") != std::string::npos);
  MB_CHECK(three.find(" -") != std::string::npos);

  std::ostringstream unnamed;
  MB::IO::print_side_by_side(unnamed, {a});
  MB_CHECK(unnamed.str().find("report 1") != std::string::npos);
}

void test_json_strings_and_statistics(const Quality_report& r)
{
  std::cout << "== JSON strings, statistics, return codes" << std::endl;
  // Every control character is escaped: the short escapes of JSON where there is one, \u00XX for
  // the others; quotes and backslashes too; other bytes (UTF-8) are copied.
  MB_CHECK_EQUAL(MB::IO::json_string("plain"), std::string("\"plain\""));
  MB_CHECK_EQUAL(MB::IO::json_string("a\"b\\c"), std::string("\"a\\\"b\\\\c\""));
  MB_CHECK_EQUAL(MB::IO::json_string("\b\f\n\r\t"), std::string("\"\\b\\f\\n\\r\\t\""));
  MB_CHECK_EQUAL(MB::IO::json_string(std::string("\x01\x1f\x7f", 3)), std::string("\"\\u0001\\u001f\x7f\""));
  MB_CHECK_EQUAL(MB::IO::json_string(std::string(1, '\0')), std::string("\"\\u0000\""));
  MB_CHECK_EQUAL(MB::IO::json_string("\xc3\xa9t\xc3\xa9"), std::string("\"\xc3\xa9t\xc3\xa9\""));
  for(int c = 0; c < 0x20; ++c) {
    const std::string text = MB::IO::json_string(std::string(1, char(c)));
    for(char d : text) MB_CHECK_MSG(static_cast<unsigned char>(d) >= 0x20, "control character " << c);
  }
  MB_CHECK_EQUAL(MB::IO::json_number(0.1), std::string("0.10000000000000001"));
  MB_CHECK_EQUAL(MB::IO::json_number(std::nan("")), std::string("null"));
  MB_CHECK_EQUAL(MB::IO::json_number(-std::numeric_limits<double>::infinity()), std::string("null"));

  // A measure whose name carries text of any kind (e.g. a user's): the report is still valid JSON,
  // and the name reads back as it was.
  Quality_report named = r;
  MB_CHECK(!named.measures.empty());
  const std::string name = "tab\there, line\nbreak \"quoted\" back\\slash \x01\x1f";
  named.measures[0].name = name;
  std::ostringstream os;
  MB::IO::write_quality_report_json(os, named);
  const Json j = Json_parser(os.str()).parse_document();
  MB_CHECK_EQUAL(j["measures"].obj.count(name), std::size_t(1));
  MB_CHECK_EQUAL(j["measures"][name]["min"].number(), named.measures[0].min);

  // The statistics: every field of Backtracking_statistics once (the bytes visited are the size of
  // the struct, which has no other member), with distinct names, number_of_regions_postponed among
  // them; the JSON and CSV outputs give each value back.
  MB::Backtracking_statistics st;
  std::size_t next = 1;
  std::size_t bytes = 0;
  std::vector<std::string> names;
  auto fill = [&](const char* field, auto value) {
    names.push_back(field);
    bytes += sizeof(value);
  };
  MB::for_each_statistic(st, fill);
  MB_CHECK_EQUAL(bytes, sizeof(MB::Backtracking_statistics));
  std::vector<std::string> sorted = names;
  std::sort(sorted.begin(), sorted.end());
  MB_CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
  MB_CHECK(std::find(names.begin(), names.end(), "number_of_regions_postponed") != names.end());
  MB_CHECK(std::find(names.begin(), names.end(), "number_of_regions_refused_faces_not_paired") != names.end());
  // Distinct values, set through the fields' addresses in the order of the visit (the order of the
  // declaration): the counts 1, 2, ..., the doubles k + 0.25.
  {
    unsigned char* base = reinterpret_cast<unsigned char*>(&st);
    std::size_t offset = 0;
    MB::for_each_statistic(MB::Backtracking_statistics(), [&](const char*, auto value) {
      typedef decltype(value) T;
      const T v = std::is_integral<T>::value ? T(next) : T(double(next) + 0.25);
      std::memcpy(base + offset, &v, sizeof(T));
      offset += sizeof(T);
      ++next;
    });
  }
  MB_CHECK_EQUAL(st.number_of_elements_scanned, std::size_t(1));
  MB_CHECK_EQUAL(st.scan_time, double(names.size()) + 0.25);
  std::ostringstream sj;
  MB::IO::write_statistics_json(sj, st);
  const Json js = Json_parser(sj.str()).parse_document();
  MB_CHECK_EQUAL(js.obj.size(), names.size());
  std::ostringstream sc;
  MB::IO::write_statistics_csv(sc, st);
  const std::map<std::string, std::string> rows = parse_csv(sc.str());
  MB_CHECK_EQUAL(rows.size(), names.size());
  std::size_t k = 0;
  MB::for_each_statistic(st, [&](const char* field, auto value) {
    MB_CHECK_EQUAL(js[field].number(), double(value));
    MB_CHECK_EQUAL(number(rows.at(std::string(field) + ",")), double(value));
    MB_CHECK_EQUAL(std::string(field), names[k]);
    ++k;
  });
  std::cout << "  " << names.size() << " statistics:\n" << sj.str() << std::endl;
  // Indented as a member of an object: the closing brace by the indentation, the members by two
  // more spaces.
  std::ostringstream indented;
  MB::IO::write_statistics_json(indented, st, 2);
  MB_CHECK(indented.str().find("\n    \"number_of_regions_postponed\": 5,\n") != std::string::npos);
  MB_CHECK(indented.str().size() > 3 && indented.str().compare(indented.str().size() - 4, 4, "\n  }") == 0);

  // The names of the return codes.
  MB_CHECK_EQUAL(std::string(MB::IO::return_code_name(CGAL::BOUND_REACHED)), std::string("BOUND_REACHED"));
  MB_CHECK_EQUAL(std::string(MB::IO::return_code_name(CGAL::TIME_LIMIT_REACHED)), std::string("TIME_LIMIT_REACHED"));
  MB_CHECK_EQUAL(std::string(MB::IO::return_code_name(CGAL::CANT_IMPROVE_ANYMORE)), std::string("CANT_IMPROVE_ANYMORE"));
  MB_CHECK_EQUAL(std::string(MB::IO::return_code_name(CGAL::CONVERGENCE_REACHED)), std::string("CONVERGENCE_REACHED"));
  MB_CHECK_EQUAL(std::string(MB::IO::return_code_name(CGAL::MAX_ITERATION_NUMBER_REACHED)),
                 std::string("MAX_ITERATION_NUMBER_REACHED"));
  MB_CHECK_EQUAL(std::string(MB::IO::return_code_name(CGAL::ALL_VERTICES_FROZEN)), std::string("ALL_VERTICES_FROZEN"));
  MB_CHECK_EQUAL(std::string(MB::IO::return_code_name(CGAL::MESH_OPTIMIZATION_UNKNOWN_ERROR)),
                 std::string("MESH_OPTIMIZATION_UNKNOWN_ERROR"));
}

int main()
{
  std::cout << "random seed: 0 (CGAL::get_default_random() is reset before meshing)" << std::endl;
  const C3t3 c3t3 = make_mesh();

  Quality_report c3t3_report;
  test_c3t3(c3t3, c3t3_report);
  test_converted_triangulation(c3t3, c3t3_report);
  test_remeshing_triangulation(c3t3);
  test_face_graphs(c3t3);
  test_small_ranges();

  const Quality_report tri = MB::compute_quality_report_triangles(
    std::vector<std::array<Point_3, 3> >{{Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0)}});
  test_side_by_side(c3t3_report, MB::compute_quality_report_triangulation_3(
                                   CGAL::convert_to_triangulation_3(c3t3)), tri);
  test_json_strings_and_statistics(c3t3_report);

  std::cout << "test_quality_report: all checks passed" << std::endl;
  return EXIT_SUCCESS;
}
