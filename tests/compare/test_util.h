// Helpers for the comparison tests: temporary folders, synthetic images, running commands.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "src/core/image/image.h"

namespace shadelab::compare::testing {

// A folder unique to this process, removed when the test binary exits (each CTest test is
// its own process, so parallel runs do not share folders).
inline std::filesystem::path tempDir(const std::string& name) {
  struct Cleanup {
    std::vector<std::filesystem::path> dirs;
    ~Cleanup() {
      std::error_code ec;
      for (const auto& d : dirs) std::filesystem::remove_all(d, ec);
    }
  };
  static Cleanup cleanup;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("shadelab_compare_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  cleanup.dirs.push_back(dir);
  return dir;
}

struct CommandOutput {
  std::string out;
  int exitCode = -1;
};

// Runs a shell command, capturing stdout (stderr goes to stdout too when mergeStderr).
inline CommandOutput run(const std::string& command, bool mergeStderr = false) {
  CommandOutput r;
  FILE* p = ::popen((command + (mergeStderr ? " 2>&1" : " 2>/dev/null")).c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = ::pclose(p);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string quote(const std::string& s) { return "'" + s + "'"; }

// A smooth colourful gradient with values in [0, 1].
inline Image gradientImage(int w, int h, int channels = 3) {
  std::vector<std::string> names = {"R", "G", "B", "A"};
  names.resize(std::size_t(channels));
  if (channels == 1) names = {"Y"};
  Image img(w, h, names);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c)
        img.at(x, y, c) = float(0.1 + 0.8 * (0.5 + 0.5 * std::sin(0.11 * x * (c + 1) + 0.07 * y)));
  return img;
}

// img plus uniform noise in [-amplitude, amplitude], fixed seed.
inline Image withNoise(const Image& img, float amplitude, unsigned seed = 7) {
  Image out = img;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-amplitude, amplitude);
  for (float& v : out.data()) v += u(rng);
  return out;
}

}  // namespace shadelab::compare::testing
