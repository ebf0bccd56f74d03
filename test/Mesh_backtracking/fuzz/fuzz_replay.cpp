// Copyright (c) 2026 The Mesh_backtracking project.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Runs the fuzz targets on files, without libFuzzer: the committed corpus and every input that
// ever made a target fail are regression tests of the suite.
//
//   fuzz_replay medit_reader|optimizer PATH...    (a PATH may be a folder: every file in it)
#include "fuzz_targets.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
  if(argc < 3) {
    std::cerr << "usage: fuzz_replay medit_reader|optimizer PATH..." << std::endl;
    return EXIT_FAILURE;
  }
  const std::string target = argv[1];
  if(target != "medit_reader" && target != "optimizer") {
    std::cerr << "fuzz_replay: unknown target '" << target << "'" << std::endl;
    return EXIT_FAILURE;
  }
  std::vector<std::filesystem::path> files;
  for(int i = 2; i < argc; ++i) {
    const std::filesystem::path p(argv[i]);
    if(std::filesystem::is_directory(p)) {
      for(const auto& e : std::filesystem::recursive_directory_iterator(p))
        if(e.is_regular_file() && e.path().filename() != "README.md") files.push_back(e.path());
    } else if(std::filesystem::is_regular_file(p)) {
      files.push_back(p);
    } else {
      std::cerr << "fuzz_replay: no file or folder '" << p.string() << "'" << std::endl;
      return EXIT_FAILURE;
    }
  }
  std::sort(files.begin(), files.end());
  for(const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CGAL::Mesh_backtracking::test::failure_context() = "fuzz input " + f.string();
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
    if(target == "medit_reader") mb_fuzz::fuzz_medit_reader(data, bytes.size());
    else mb_fuzz::fuzz_optimizer(data, bytes.size());
  }
  std::cout << files.size() << " inputs of " << target << " replayed" << std::endl;
  return EXIT_SUCCESS;
}
