// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

// Check macros of the Mesh_backtracking tests. Unlike `assert`, they are never compiled out
// (NDEBUG has no effect on them): a failed check prints the file, the line and the checked
// expression to `std::cerr` and ends the program with `EXIT_FAILURE`.
//
//   MB_CHECK(cond)                  fails when `cond` is false
//   MB_CHECK_MSG(cond, msg)         same, also prints `msg` (anything `operator<<` accepts,
//                                   e.g. `"n = " << n`)
//   MB_CHECK_CLOSE(a, b, tol)       fails unless |a - b| <= tol (fails on NaN), prints a and b
//   MB_CHECK_EQUAL(a, b)            fails unless a == b, prints a and b
//
// `CGAL::Mesh_backtracking::test::failure_context() = "..."` names what the test is doing
// (e.g. the seed of a random case); a failed check prints it too.

#ifndef CGAL_MESH_BACKTRACKING_TEST_CHECK_H
#define CGAL_MESH_BACKTRACKING_TEST_CHECK_H

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
#include <string>

namespace CGAL {
namespace Mesh_backtracking {
namespace test {

// What the test is doing (e.g. the seed of a random case), printed with a failed check.
inline std::string& failure_context()
{
  static std::string context;
  return context;
}

[[noreturn]] inline void check_failed(const char* file, int line, const char* expression)
{
  std::cerr << std::flush;
  std::cerr << file << ":" << line << ": check failed: " << expression << std::endl;
  if(!failure_context().empty()) std::cerr << "  while: " << failure_context() << std::endl;
  std::exit(EXIT_FAILURE);
}

inline bool is_close(double a, double b, double tol)
{
  return std::abs(a - b) <= tol; // false if a, b or tol is NaN
}

} // namespace test
} // namespace Mesh_backtracking
} // namespace CGAL

#define MB_CHECK(cond)                                                                          \
  do {                                                                                          \
    if(!(cond))                                                                                 \
      ::CGAL::Mesh_backtracking::test::check_failed(__FILE__, __LINE__, #cond);                 \
  } while(false)

#define MB_CHECK_MSG(cond, msg)                                                                 \
  do {                                                                                          \
    if(!(cond)) {                                                                               \
      std::cerr << std::setprecision(17) << "  message: " << msg << std::endl;                 \
      ::CGAL::Mesh_backtracking::test::check_failed(__FILE__, __LINE__, #cond);                 \
    }                                                                                           \
  } while(false)

#define MB_CHECK_CLOSE(a, b, tol)                                                               \
  do {                                                                                          \
    const double mb_check_a_ = static_cast<double>(a);                                          \
    const double mb_check_b_ = static_cast<double>(b);                                          \
    const double mb_check_tol_ = static_cast<double>(tol);                                      \
    if(!::CGAL::Mesh_backtracking::test::is_close(mb_check_a_, mb_check_b_, mb_check_tol_)) {   \
      std::cerr << std::setprecision(17) << "  " #a " = " << mb_check_a_ << ", " #b " = "       \
                << mb_check_b_ << ", difference " << std::abs(mb_check_a_ - mb_check_b_)        \
                << " > tolerance " << mb_check_tol_ << std::endl;                               \
      ::CGAL::Mesh_backtracking::test::check_failed(__FILE__, __LINE__,                         \
                                                    "MB_CHECK_CLOSE(" #a ", " #b ", " #tol ")"); \
    }                                                                                           \
  } while(false)

#define MB_CHECK_EQUAL(a, b)                                                                    \
  do {                                                                                          \
    const auto& mb_check_a_ = (a);                                                              \
    const auto& mb_check_b_ = (b);                                                              \
    if(!(mb_check_a_ == mb_check_b_)) {                                                         \
      std::cerr << std::setprecision(17) << "  " #a " = " << mb_check_a_ << ", " #b " = "       \
                << mb_check_b_ << std::endl;                                                    \
      ::CGAL::Mesh_backtracking::test::check_failed(__FILE__, __LINE__, #a " == " #b);          \
    }                                                                                           \
  } while(false)

#endif // CGAL_MESH_BACKTRACKING_TEST_CHECK_H
