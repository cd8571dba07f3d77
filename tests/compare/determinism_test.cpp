// Identical renders give byte-identical files: `shadelab render` run twice on the same scene
// writes the same EXR (colour and AOV side file) and PNG bytes, so outputs can be checked in,
// hashed or compared with cmp. The time of writing is the usual culprit (OIIO's DateTime / the
// EXR capDate attribute); image_io.cpp leaves it out.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "test_util.h"

namespace shadelab::compare {
namespace {

using namespace shadelab::compare::testing;

std::string bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Determinism, RenderingTwiceWritesTheSameBytes) {
  const auto dir = tempDir("determinism");
  const std::string scene = std::string(SHADELAB_SOURCE_DIR) + "/scenes/term-diffuse.gltf";
  for (const char* name : {"a", "b"}) {
    for (const char* ext : {".exr", ".png"}) {
      const auto out = dir / (std::string(name) + ext);
      const CommandOutput r = run(std::string(SHADELAB_BINARY) + " render " + quote(scene) +
                                      " --size 32x32 --aov coverage,primid -o " + quote(out.string()),
                                  true);
      ASSERT_EQ(r.exitCode, 0) << r.out;
    }
  }
  for (const char* file : {".exr", ".aov.exr", ".png"}) {
    const std::string a = bytes(dir / (std::string("a") + file)), b = bytes(dir / (std::string("b") + file));
    ASSERT_FALSE(a.empty()) << file;
    EXPECT_EQ(a, b) << file << " differs between two identical renders";
    EXPECT_EQ(a.find("capDate"), std::string::npos) << file;
  }
}

}  // namespace
}  // namespace shadelab::compare
