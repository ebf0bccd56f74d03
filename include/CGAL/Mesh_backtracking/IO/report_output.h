// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_IO_REPORT_OUTPUT_H
#define CGAL_MESH_BACKTRACKING_IO_REPORT_OUTPUT_H

#include <CGAL/Mesh_backtracking/Quality_report.h>
#include <CGAL/Mesh_backtracking/Statistics.h>
#include <CGAL/Mesh_optimization_return_code.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iomanip>
#include <locale>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

/// \file report_output.h
/// The output of the package's reports: quality reports (`Quality_report`) as a table, as CSV or
/// as JSON, several side by side; the statistics of a run (`Backtracking_statistics`) as JSON or
/// CSV; the names of the return codes; and the JSON strings and numbers they are written with.

namespace CGAL {
namespace Mesh_backtracking {
namespace IO {

/*!
\ingroup PkgMeshBacktrackingQuality
`s` as a JSON string, with its quotes: `"` and `\` are escaped, and so are the control
characters: `\b`, `\f`, `\n`, `\r` and `\t` by these escapes, the others (below 0x20) as
`\u00XX`. Other bytes are copied (UTF-8 text stays UTF-8).
*/
inline std::string json_string(std::string_view s)
{
  std::string out;
  out.reserve(s.size() + 2);
  out += '"';
  for(const char c : s) {
    switch(c) {
    case '"': out += "\\\""; break;
    case '\\': out += "\\\\"; break;
    case '\b': out += "\\b"; break;
    case '\f': out += "\\f"; break;
    case '\n': out += "\\n"; break;
    case '\r': out += "\\r"; break;
    case '\t': out += "\\t"; break;
    default:
      if(static_cast<unsigned char>(c) < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof(buf), "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
        out += buf;
      } else {
        out += c;
      }
    }
  }
  out += '"';
  return out;
}

namespace internal {

inline std::string format_fixed(double v, int digits)
{
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

inline std::string format_general(double v, int digits)
{
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

inline std::string format_percentage(std::size_t n, std::size_t total)
{
  if(total == 0)
    return "";
  std::ostringstream os;
  os << "(" << std::fixed << std::setprecision(2) << 100. * double(n) / double(total) << "%)";
  return os.str();
}

inline std::string format_threshold(double t)
{
  std::ostringstream os;
  os << t;
  return os.str();
}

// A number with all the digits needed to read it back exactly (17 significant digits).
inline std::string exact_number(double v)
{
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(17);
  os << v;
  return os.str();
}

inline std::string angle_name(Element_kind kind)
{
  return kind == Element_kind::TETRAHEDRA ? "dihedral angle" : "angle";
}

// One row of a side-by-side table.
struct Report_row
{
  std::string label;
  std::string text;    // shown
  double value = 0.;   // for the change column
  bool numeric = true;
  bool integer = false;
  int digits = 6;      // decimals of the change column
};

inline std::vector<Report_row> report_rows(const Quality_report& r)
{
  std::vector<Report_row> rows;
  auto add_text = [&rows](const std::string& label, const std::string& text) {
    Report_row row;
    row.label = label;
    row.text = text;
    row.numeric = false;
    rows.push_back(row);
  };
  auto add_count = [&rows](const std::string& label, std::size_t n) {
    Report_row row;
    row.label = label;
    row.text = std::to_string(n);
    row.value = double(n);
    row.integer = true;
    rows.push_back(row);
  };
  auto add_value = [&rows](const std::string& label, double v, int digits) {
    Report_row row;
    row.label = label;
    row.text = format_fixed(v, digits);
    row.value = v;
    row.digits = digits;
    rows.push_back(row);
  };

  add_text("elements", r.element_name());
  add_count("number of " + r.element_name(), r.number_of_elements);
  for(const Quality_measure_statistics& m : r.measures) {
    add_value(m.label + " min", m.min, 6);
    add_value(m.label + " avg", m.avg, 6);
    add_value(m.label + " max", m.max, 6);
  }
  add_value("min " + angle_name(r.element_kind) + " (deg)", r.min_angle, 4);
  add_value("max " + angle_name(r.element_kind) + " (deg)", r.max_angle, 4);
  add_count("inverted", r.number_of_inverted);
  add_count("flat", r.number_of_flat);
  for(const Threshold_count& t : r.alpha_below)
    add_count("alpha < " + format_threshold(t.threshold), t.count);
  for(const Threshold_count& t : r.angle_below)
    add_count("min " + angle_name(r.element_kind) + " < " + format_threshold(t.threshold) + " deg",
              t.count);
  for(std::size_t i = 0; i < Quality_report::number_of_histogram_bins; ++i)
    add_count("alpha in " + Quality_report::histogram_bin_label(i), r.alpha_histogram[i]);
  const std::string volume = r.element_kind == Element_kind::TETRAHEDRA ? "volume" : "area";
  for(const auto& p : r.volume_per_subdomain) {
    Report_row row;
    row.label = volume + " of subdomain " + std::to_string(p.first);
    row.text = format_general(p.second, 8);
    row.value = p.second;
    row.digits = 8;
    rows.push_back(row);
  }
  Report_row total;
  total.label = "total " + volume;
  total.text = format_general(r.total_volume(), 8);
  total.value = r.total_volume();
  total.digits = 8;
  rows.push_back(total);
  return rows;
}

} // namespace internal

/*!
\ingroup PkgMeshBacktrackingQuality
`v` as a JSON number with 17 significant digits (it reads back to the same `double`), or `null`
when `v` is not finite.
*/
inline std::string json_number(double v)
{
  return std::isfinite(v) ? internal::exact_number(v) : std::string("null");
}

/// \ingroup PkgMeshBacktrackingQuality
/// The name of a return code of the optimizers, e.g. `"BOUND_REACHED"` (`"UNKNOWN"` for a value
/// that is not one of `CGAL::Mesh_optimization_return_code`).
inline const char* return_code_name(CGAL::Mesh_optimization_return_code c)
{
  switch(c) {
  case CGAL::MESH_OPTIMIZATION_UNKNOWN_ERROR: return "MESH_OPTIMIZATION_UNKNOWN_ERROR";
  case CGAL::BOUND_REACHED: return "BOUND_REACHED";
  case CGAL::TIME_LIMIT_REACHED: return "TIME_LIMIT_REACHED";
  case CGAL::CANT_IMPROVE_ANYMORE: return "CANT_IMPROVE_ANYMORE";
  case CGAL::CONVERGENCE_REACHED: return "CONVERGENCE_REACHED";
  case CGAL::MAX_ITERATION_NUMBER_REACHED: return "MAX_ITERATION_NUMBER_REACHED";
  case CGAL::ALL_VERTICES_FROZEN: return "ALL_VERTICES_FROZEN";
  }
  return "UNKNOWN";
}

/*!
\ingroup PkgMeshBacktrackingQuality
writes the report `r` as an aligned, human-readable table.
*/
inline void print_quality_report(std::ostream& os, const Quality_report& r)
{
  using namespace internal;
  const std::size_t n = r.number_of_elements;
  const int lw = 34; // label width
  const int vw = 13; // value width
  const std::ios_base::fmtflags old_flags = os.flags();

  os << "Mesh quality report: " << n << " " << r.element_name() << "\n";
  if(n == 0) {
    os << "  (no element)" << std::endl;
    return;
  }
  os << "  " << std::left << std::setw(lw) << "measure" << std::right << std::setw(vw) << "min"
     << std::setw(vw) << "avg" << std::setw(vw) << "max" << "\n";
  for(const Quality_measure_statistics& m : r.measures)
    os << "  " << std::left << std::setw(lw) << m.label << std::right << std::setw(vw)
       << format_fixed(m.min, 6) << std::setw(vw) << format_fixed(m.avg, 6) << std::setw(vw)
       << format_fixed(m.max, 6) << "\n";
  os << "  " << std::left << std::setw(lw) << (angle_name(r.element_kind) + " (degrees)")
     << std::right << std::setw(vw) << format_fixed(r.min_angle, 4) << std::setw(vw) << ""
     << std::setw(vw) << format_fixed(r.max_angle, 4) << "\n";

  auto count_line = [&](const std::string& label, std::size_t c) {
    os << "  " << std::left << std::setw(lw) << label << std::right << std::setw(vw) << c << "  "
       << format_percentage(c, n) << "\n";
  };
  count_line("inverted", r.number_of_inverted);
  count_line("flat", r.number_of_flat);
  for(const Threshold_count& t : r.alpha_below)
    count_line("alpha < " + format_threshold(t.threshold), t.count);
  for(const Threshold_count& t : r.angle_below)
    count_line("min " + angle_name(r.element_kind) + " < " + format_threshold(t.threshold) + " deg",
               t.count);

  os << "  radius ratio (alpha) histogram\n";
  const std::size_t largest = *std::max_element(r.alpha_histogram.begin(), r.alpha_histogram.end());
  for(std::size_t i = 0; i < Quality_report::number_of_histogram_bins; ++i) {
    const std::size_t c = r.alpha_histogram[i];
    const std::size_t bar = largest == 0 ? 0 : (c * 40 + largest - 1) / largest;
    os << "    " << std::left << std::setw(lw - 2) << Quality_report::histogram_bin_label(i) << std::right
       << std::setw(vw) << c << "  " << std::left << std::setw(10) << format_percentage(c, n)
       << " " << std::string(bar, '#') << std::right << "\n";
  }

  const std::string volume = r.element_kind == Element_kind::TETRAHEDRA ? "volume" : "area";
  os << "  " << volume << " per subdomain\n";
  for(const auto& p : r.volume_per_subdomain)
    os << "    " << std::left << std::setw(lw - 2) << p.first << std::right << std::setw(vw)
       << format_general(p.second, 8) << "\n";
  os << "    " << std::left << std::setw(lw - 2) << "total" << std::right << std::setw(vw)
     << format_general(r.total_volume(), 8) << "\n";
  os.flags(old_flags);
  os << std::flush;
}

/*!
\ingroup PkgMeshBacktrackingQuality
writes the report `r` as CSV with the header `quantity,key,value`, one figure a line, numbers
with 17 significant digits (they read back to the same `double`). The lines are:
`element_kind,,<tetrahedra|triangles>`, `number_of_elements,,<n>`,
`<measure>,<min|avg|max>,<value>` for each measure, `angle_degrees,<min|max>,<value>`,
`number_of_inverted,,<n>`, `number_of_flat,,<n>`, `alpha_below,<threshold>,<n>`,
`angle_below,<threshold>,<n>`, `alpha_histogram,<bin>,<n>`,
`volume,<subdomain index>,<value>` and `total_volume,,<value>`.
*/
inline void write_quality_report_csv(std::ostream& os, const Quality_report& r)
{
  using internal::exact_number;
  os << "quantity,key,value\n";
  os << "element_kind,," << r.element_name() << "\n";
  os << "number_of_elements,," << r.number_of_elements << "\n";
  for(const Quality_measure_statistics& m : r.measures)
    os << m.name << ",min," << exact_number(m.min) << "\n"
       << m.name << ",avg," << exact_number(m.avg) << "\n"
       << m.name << ",max," << exact_number(m.max) << "\n";
  os << "angle_degrees,min," << exact_number(r.min_angle) << "\n";
  os << "angle_degrees,max," << exact_number(r.max_angle) << "\n";
  os << "number_of_inverted,," << r.number_of_inverted << "\n";
  os << "number_of_flat,," << r.number_of_flat << "\n";
  for(const Threshold_count& t : r.alpha_below)
    os << "alpha_below," << exact_number(t.threshold) << "," << t.count << "\n";
  for(const Threshold_count& t : r.angle_below)
    os << "angle_below," << exact_number(t.threshold) << "," << t.count << "\n";
  for(std::size_t i = 0; i < Quality_report::number_of_histogram_bins; ++i)
    os << "alpha_histogram," << i << "," << r.alpha_histogram[i] << "\n";
  for(const auto& p : r.volume_per_subdomain)
    os << "volume," << p.first << "," << exact_number(p.second) << "\n";
  os << "total_volume,," << exact_number(r.total_volume()) << "\n" << std::flush;
}

/*!
\ingroup PkgMeshBacktrackingQuality
writes the report `r` as a JSON object with the members `element_kind`,
`number_of_elements`, `measures` (an object: measure key to `{"min","avg","max"}`),
`angle_degrees` (`{"min","max"}`), `number_of_inverted`, `number_of_flat`,
`alpha_below` and `angle_below` (arrays of `{"threshold","count"}`), `alpha_histogram`
(an array of 10 counts), `volume_per_subdomain` (an object: subdomain index, as a string,
to volume) and `total_volume`. Strings are written by `json_string()`, numbers by
`json_number()` (a non-finite number is written as `null`).
*/
inline void write_quality_report_json(std::ostream& os, const Quality_report& r)
{
  os << "{\n";
  os << "  \"element_kind\": " << json_string(r.element_name()) << ",\n";
  os << "  \"number_of_elements\": " << r.number_of_elements << ",\n";
  os << "  \"measures\": {";
  for(std::size_t i = 0; i < r.measures.size(); ++i) {
    const Quality_measure_statistics& m = r.measures[i];
    os << (i == 0 ? "\n" : ",\n") << "    " << json_string(m.name) << ": {\"min\": " << json_number(m.min)
       << ", \"avg\": " << json_number(m.avg) << ", \"max\": " << json_number(m.max) << "}";
  }
  os << "\n  },\n";
  os << "  \"angle_degrees\": {\"min\": " << json_number(r.min_angle) << ", \"max\": " << json_number(r.max_angle)
     << "},\n";
  os << "  \"number_of_inverted\": " << r.number_of_inverted << ",\n";
  os << "  \"number_of_flat\": " << r.number_of_flat << ",\n";
  auto write_thresholds = [&os](const char* name, const std::vector<Threshold_count>& v) {
    os << "  " << json_string(name) << ": [";
    for(std::size_t i = 0; i < v.size(); ++i)
      os << (i == 0 ? "" : ", ") << "{\"threshold\": " << json_number(v[i].threshold) << ", \"count\": " << v[i].count
         << "}";
    os << "],\n";
  };
  write_thresholds("alpha_below", r.alpha_below);
  write_thresholds("angle_below", r.angle_below);
  os << "  \"alpha_histogram\": [";
  for(std::size_t i = 0; i < Quality_report::number_of_histogram_bins; ++i)
    os << (i == 0 ? "" : ", ") << r.alpha_histogram[i];
  os << "],\n";
  os << "  \"volume_per_subdomain\": {";
  bool first = true;
  for(const auto& p : r.volume_per_subdomain) {
    os << (first ? "" : ", ") << json_string(std::to_string(p.first)) << ": " << json_number(p.second);
    first = false;
  }
  os << "},\n";
  os << "  \"total_volume\": " << json_number(r.total_volume()) << "\n}\n" << std::flush;
}

/*!
\ingroup PkgMeshBacktrackingQuality
prints the reports as columns of one table, headed by `names` (missing names are replaced by
`report 1`, `report 2`, ...). A row that a report does not have (for example a measure of the
other element kind) is shown as `-`. With exactly two reports, a last column gives the change of
each number (second minus first).
*/
inline void print_side_by_side(std::ostream& os, const std::vector<Quality_report>& reports,
                              const std::vector<std::string>& names = std::vector<std::string>())
{
  using internal::Report_row;
  const std::ios_base::fmtflags old_flags = os.flags();
  const std::size_t k = reports.size();
  std::vector<std::vector<Report_row> > rows(k);
  for(std::size_t i = 0; i < k; ++i)
    rows[i] = internal::report_rows(reports[i]);

  // The union of the row labels, in order of first appearance.
  std::vector<std::string> labels;
  for(const std::vector<Report_row>& rs : rows)
    for(const Report_row& row : rs)
      if(std::find(labels.begin(), labels.end(), row.label) == labels.end())
        labels.push_back(row.label);

  auto find_row = [&rows](std::size_t i, const std::string& label) -> const Report_row* {
    for(const Report_row& row : rows[i])
      if(row.label == label)
        return &row;
    return nullptr;
  };

  std::vector<std::string> headers(k);
  for(std::size_t i = 0; i < k; ++i)
    headers[i] = (i < names.size() && !names[i].empty()) ? names[i]
                                                         : "report " + std::to_string(i + 1);
  const bool with_change = (k == 2);

  std::size_t lw = 6;
  for(const std::string& l : labels)
    lw = (std::max)(lw, l.size());
  std::size_t vw = 12;
  for(const std::string& h : headers)
    vw = (std::max)(vw, h.size());
  for(const std::vector<Report_row>& rs : rows)
    for(const Report_row& row : rs)
      vw = (std::max)(vw, row.text.size());
  vw += 2;

  os << "  " << std::left << std::setw(int(lw)) << "" << std::right;
  for(const std::string& h : headers)
    os << std::setw(int(vw)) << h;
  if(with_change)
    os << std::setw(int(vw)) << "change";
  os << "\n";

  for(const std::string& label : labels) {
    os << "  " << std::left << std::setw(int(lw)) << label << std::right;
    for(std::size_t i = 0; i < k; ++i) {
      const Report_row* row = find_row(i, label);
      os << std::setw(int(vw)) << (row ? row->text : std::string("-"));
    }
    if(with_change) {
      const Report_row* a = find_row(0, label);
      const Report_row* b = find_row(1, label);
      std::string change;
      if(a && b && a->numeric && b->numeric) {
        const double d = b->value - a->value;
        std::ostringstream s;
        if(d == 0.)
          s << "0";
        else if(a->integer)
          s << std::showpos << static_cast<long long>(std::llround(d));
        else if(a->digits == 8)
          s << std::showpos << std::setprecision(3) << d;
        else
          s << std::showpos << std::fixed << std::setprecision(a->digits) << d;
        change = s.str();
      }
      os << std::setw(int(vw)) << change;
    }
    os << "\n";
  }
  os.flags(old_flags);
  os << std::flush;
}


/*!
\ingroup PkgMeshBacktrackingQuality
prints `before` and `after` side by side, with the change of each number; the same as
`print_side_by_side(os, {before, after}, {before_name, after_name})`.
*/
inline void print_side_by_side(std::ostream& os, const Quality_report& before, const Quality_report& after,
                               const std::string& before_name = "before", const std::string& after_name = "after")
{
  print_side_by_side(os, std::vector<Quality_report>{before, after}, std::vector<std::string>{before_name, after_name});
}

/*!
\ingroup PkgMeshBacktrackingRef
writes the statistics `s` as a JSON object, one member a line, in the order and with the names of
`for_each_statistic()`: counts as integers, the other figures by `json_number()`. The members are
indented by `indent + 2` spaces and the closing brace by `indent`; nothing follows it.
*/
inline void write_statistics_json(std::ostream& os, const Backtracking_statistics& s, int indent = 0)
{
  const std::string member_indent(static_cast<std::size_t>(indent + 2), ' ');
  bool first = true;
  os << "{";
  for_each_statistic(s, [&](const char* name, auto value) {
    os << (first ? "\n" : ",\n") << member_indent << json_string(name) << ": ";
    if constexpr(std::is_integral<decltype(value)>::value)
      os << value;
    else
      os << json_number(value);
    first = false;
  });
  os << "\n" << std::string(static_cast<std::size_t>(indent), ' ') << "}";
}

/*!
\ingroup PkgMeshBacktrackingRef
writes the statistics `s` as CSV with the header `quantity,key,value` (the columns of
`write_quality_report_csv()`), one line `<name>,,<value>` a figure, in the order and with the
names of `for_each_statistic()`.
*/
inline void write_statistics_csv(std::ostream& os, const Backtracking_statistics& s)
{
  os << "quantity,key,value\n";
  for_each_statistic(s, [&](const char* name, auto value) {
    os << name << ",,";
    if constexpr(std::is_integral<decltype(value)>::value)
      os << value;
    else
      os << internal::exact_number(value);
    os << "\n";
  });
  os << std::flush;
}

/*!
\ingroup PkgMeshBacktrackingRef
writes the reports of a run as one CSV table with the header `stage,quantity,key,value`: the
lines of `write_quality_report_csv()` for `before` (stage `before`) and for `after` (stage
`after`), then those of `write_statistics_csv()` for `s` (stage `statistics`).
*/
inline void write_run_csv(std::ostream& os, const Quality_report& before, const Quality_report& after,
                          const Backtracking_statistics& s)
{
  os << "stage,quantity,key,value\n";
  auto lines = [&os](const char* stage, const std::string& csv) {
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line); // the header
    while(std::getline(in, line))
      if(!line.empty()) os << stage << "," << line << "\n";
  };
  std::ostringstream b, a, st;
  write_quality_report_csv(b, before);
  write_quality_report_csv(a, after);
  write_statistics_csv(st, s);
  lines("before", b.str());
  lines("after", a.str());
  lines("statistics", st.str());
  os << std::flush;
}

} // namespace IO
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_IO_REPORT_OUTPUT_H
