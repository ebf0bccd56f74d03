// Copyright (c) 2026 The Mesh_backtracking project.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Proves that the checks of the test suite can fail. `test_check_fails <mode>` runs one failing
// check per mode (`check`, `msg`, `close`, `close_nan`, `equal`) and is registered with
// WILL_FAIL; mode `pass` runs checks that hold and must succeed. NDEBUG is defined on purpose:
// the checks must not depend on it.

#define NDEBUG 1
#include <test_check.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>

int main(int argc, char* argv[])
{
  const char* mode = (argc > 1) ? argv[1] : "check";
  std::cout << "mode: " << mode << std::endl;

  if(std::strcmp(mode, "pass") == 0) {
    MB_CHECK(1 + 1 == 2);
    MB_CHECK_MSG(true, "never printed");
    MB_CHECK_CLOSE(1.0, 1.0 + 1e-12, 1e-9);
    MB_CHECK_EQUAL(3, 3);
    std::cout << "all checks passed" << std::endl;
    return EXIT_SUCCESS;
  }

  if(std::strcmp(mode, "check") == 0)
    MB_CHECK(false);
  else if(std::strcmp(mode, "msg") == 0)
    MB_CHECK_MSG(1 > 2, "one is not greater than " << 2);
  else if(std::strcmp(mode, "close") == 0)
    MB_CHECK_CLOSE(1.0, 1.1, 1e-3);
  else if(std::strcmp(mode, "close_nan") == 0)
    MB_CHECK_CLOSE(std::numeric_limits<double>::quiet_NaN(), 0.0, 1e300);
  else if(std::strcmp(mode, "equal") == 0)
    MB_CHECK_EQUAL(2, 3);

  std::cout << "the failing check did not stop the program" << std::endl;
  return EXIT_SUCCESS;
}
