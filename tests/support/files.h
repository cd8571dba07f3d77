// Whole files as strings, for tests: read what a command or library wrote, write a fixture.
//
// What this does not do: atomic writes (the product's src/core/util/atomic_file.h), temporary
// folders (tests/support/temp_dir.h), or parsing.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace shadelab::test {

// The bytes of the file; empty when it cannot be read.
inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `bytes` to the file (replacing it); returns the path as a string.
inline std::string writeFile(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
  return path.string();
}

}  // namespace shadelab::test
