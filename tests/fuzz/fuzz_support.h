// What the fuzz targets share: a per-process scratch folder for the files a target hands to
// code that reads paths (the scene loader, OpenImageIO), and the writing of one input there.
//
// The folder is <dir>/shadelab-fuzz-<name>-<pid>, <dir> being /dev/shm when it exists (no disk
// writes at thousands of executions a second), else the system temp folder; it is removed when
// the process exits. Nothing here decides what an input means: each target does.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace shadelab::fuzz {

inline const std::filesystem::path& scratchDir(const std::string& name) {
  struct Dir {
    std::filesystem::path path;
    explicit Dir(const std::string& n) {
      std::error_code ec;
      const std::filesystem::path shm = "/dev/shm";
      const std::filesystem::path base =
          std::filesystem::is_directory(shm, ec) ? shm : std::filesystem::temp_directory_path();
      path = base / ("shadelab-fuzz-" + n + "-" + std::to_string(::getpid()));
      std::filesystem::create_directories(path);
    }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static Dir dir(name);
  return dir.path;
}

// Writes the input to `file` (a name inside scratchDir) and returns its path.
inline std::string writeInput(const std::filesystem::path& file, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return file.string();
}

}  // namespace shadelab::fuzz
