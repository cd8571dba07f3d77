// What the robustness tests share: a small scene, renders of it, and the listing of a folder
// (to show that a failed command left nothing behind).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "tests/support/cli_run.h"
#include "tests/support/temp_dir.h"

namespace shadelab::test {

inline std::string smallScene() {
  return std::string(SHADELAB_SOURCE_DIR) + "/scenes/tvertex-patch-lit.gltf";
}

// Every name in the folder ("" when it does not exist).
inline std::set<std::string> listing(const std::filesystem::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(dir, ec);
       !ec && it != std::filesystem::directory_iterator(); it.increment(ec))
    names.insert(it->path().filename().string());
  return names;
}

// A gouraud render of smallScene() at 16x16, made once per test process.
inline std::string smallRender() {
  static const std::string path = [] {
    const std::string p = (tempDir("robust-inputs") / "gouraud.png").string();
    const CommandResult r = runShadelab("render " + shellQuote(smallScene()) +
                                        " --method gouraud --size 16x16 -o " + shellQuote(p));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return p;
  }();
  return path;
}

}  // namespace shadelab::test
