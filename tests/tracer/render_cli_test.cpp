// `shadelab render --method trace` as a user runs it: --geometry exact on a scene that declares
// no exact surface says so (and still renders), and stays quiet on one that declares a sphere.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/cli_run.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

// Renders scenes/SCENE with the tracer on exact geometry; the image must be written.
shadelab::test::CommandResult renderExact(const std::string& scene) {
  const fs::path dir = shadelab::test::tempDir("render-cli"), image = dir / "out.png";
  const std::string args = "render " + std::string(SHADELAB_SOURCE_DIR) + "/scenes/" + scene +
                           " --method trace --geometry exact --size 16x16 -o " + image.string();
  const shadelab::test::CommandResult r = shadelab::test::runShadelab(args);
  EXPECT_TRUE(fs::exists(image)) << args;
  fs::remove_all(dir);
  return r;
}

TEST(RenderCommand, ExactGeometryOnAPlainMeshWarns) {
  const shadelab::test::CommandResult plain = renderExact("perspective-receding.gltf");
  EXPECT_EQ(plain.exitCode, 0);
  EXPECT_NE(plain.err.find("declares no exact surface"), std::string::npos) << plain.err;
  const shadelab::test::CommandResult sphere = renderExact("term-diffuse.gltf");
  EXPECT_EQ(sphere.exitCode, 0);
  EXPECT_EQ(sphere.err.find("warning"), std::string::npos) << sphere.err;
}

}  // namespace
