// The commands behind the render front door (src/render/render.h): a refused request exits 2
// naming the option, leaves no output and does not read the scene.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/cli_run.h"
#include "tests/support/temp_dir.h"

namespace shadelab::render {
namespace {

TEST(render_request, CommandsRefuseBeforeAnyWork) {
  const std::string scene = std::string(SHADELAB_SOURCE_DIR) + "/scenes/term-diffuse.gltf";
  const std::filesystem::path out = test::tempDir("render-request") / "out.png";
  struct Case {
    std::string args, option;
  } cases[] = {
      {"render " + scene + " --method gouraud --shadows -o " + out.string(), "--shadows"},
      {"render " + scene + " --method trace --interp screen -o " + out.string(), "--interp"},
      {"render " + scene + " --threads -1 -o " + out.string(), "--threads"},
      {"render " + scene + " --size 40000x16 -o " + out.string(), "--size"},
      {"render " + scene + " --spp 3 -o " + out.string(), "--spp"},
      // Refused before the scene is read: the file does not exist, yet the option is named.
      {"render /nonexistent.gltf --method flat --subpixel-bits 20 -o " + out.string(), "--subpixel-bits"},
      {"inspect /nonexistent.gltf --threads -1", "--threads"},
  };
  for (const Case& c : cases) {
    const test::CommandResult r = test::runShadelab(c.args);
    EXPECT_EQ(r.exitCode, 2) << c.args;
    EXPECT_NE(r.err.find(c.option), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
  }
}

}  // namespace
}  // namespace shadelab::render
