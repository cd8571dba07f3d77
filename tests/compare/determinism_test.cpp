// Identical renders give byte-identical files: `shadelab render` run twice on the same scene
// writes the same EXR (colour and AOV side file) and PNG bytes, so outputs can be checked in,
// hashed or compared with cmp. The time of writing is the usual culprit (OIIO's DateTime / the
// EXR capDate attribute); image_io.cpp leaves it out.
#include <gtest/gtest.h>

#include "tests/compare/test_util.h"
#include "tests/support/cli_run.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace shadelab::compare {
namespace {

using namespace shadelab::compare::testing;
using namespace shadelab::test;  // tests/support/cli_run.h, files.h, temp_dir.h

TEST(Determinism, RenderingTwiceWritesTheSameBytes) {
  const auto dir = tempDir("compare-determinism");
  const std::string scene = std::string(SHADELAB_SOURCE_DIR) + "/scenes/term-diffuse.gltf";
  for (const char* name : {"a", "b"}) {
    for (const char* ext : {".exr", ".png"}) {
      const auto out = dir / (std::string(name) + ext);
      const CommandResult r =
          runShadelab("render " + shellQuote(scene) + " --size 32x32 --aov coverage,primid -o " +
                          shellQuote(out.string()),
                      Stderr::Merged);
      ASSERT_EQ(r.exitCode, 0) << r.out;
    }
  }
  for (const char* file : {".exr", ".aov.exr", ".png"}) {
    const std::string a = readFile(dir / (std::string("a") + file)),
                      b = readFile(dir / (std::string("b") + file));
    ASSERT_FALSE(a.empty()) << file;
    EXPECT_EQ(a, b) << file << " differs between two identical renders";
    EXPECT_EQ(a.find("capDate"), std::string::npos) << file;
  }
}

}  // namespace
}  // namespace shadelab::compare
