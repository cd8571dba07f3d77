// Folders for the files a test writes: tempDir(name) is <system temp>/shadelab-<name>-<pid>,
// one per name and test process, so parallel CTest runs (and the sanitizer build beside the
// plain one) never share a folder. Every folder handed out is removed when the test binary
// exits, unless SHADELAB_KEEP_TEST_FILES is set in the environment (to look at what a failing
// test wrote).
//
// What this does not do: name files inside the folder, or clean up a folder made any other way.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <set>
#include <system_error>

namespace shadelab::test {

enum class TempDirState {
  Kept,     // created if missing; what earlier calls wrote stays (files shared across tests)
  Emptied,  // emptied and created anew (a test that checks what it finds in the folder)
  Absent,   // removed, not created (for a command that must create its own output folder)
};

inline std::filesystem::path tempDir(const std::string& name, TempDirState state = TempDirState::Kept) {
  struct Cleanup {
    std::set<std::filesystem::path> dirs;
    ~Cleanup() {
      if (std::getenv("SHADELAB_KEEP_TEST_FILES")) return;
      std::error_code ec;
      for (const auto& d : dirs) std::filesystem::remove_all(d, ec);
    }
  };
  static Cleanup cleanup;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("shadelab-" + name + "-" + std::to_string(::getpid()));
  if (state != TempDirState::Kept) std::filesystem::remove_all(dir);
  if (state != TempDirState::Absent) std::filesystem::create_directories(dir);
  cleanup.dirs.insert(dir);
  return dir;
}

}  // namespace shadelab::test
