// OpenImageIO stays out of a process until an image is read (src/core/image/oiio_module_abi.h):
// writing a PNG does not load it, reading does, the shadelab executable does not link it, and a
// module that cannot be found is a clear error, not a crash. This binary links the core only,
// never OpenImageIO, so what it finds loaded, the core loaded.
#include <gtest/gtest.h>
#include <link.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "src/core/image/image_io.h"
#include "src/core/util/error.h"
#include "tests/support/cli_run.h"
#include "tests/support/temp_dir.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using namespace shadelab::test;

// The file names of the shared objects loaded in this process.
std::vector<std::string> loadedObjects() {
  std::vector<std::string> names;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* out) {
        if (info->dlpi_name && *info->dlpi_name)
          static_cast<std::vector<std::string>*>(out)->push_back(
              fs::path(info->dlpi_name).filename().string());
        return 0;
      },
      &names);
  return names;
}

bool loaded(const std::string& prefix) {
  for (const std::string& name : loadedObjects())
    if (name.rfind(prefix, 0) == 0) return true;
  return false;
}

// One test, in this order: once the module is in, it stays.
TEST(ImageModule, WritingPngDoesNotLoadOpenImageIoReadingDoes) {
  ASSERT_FALSE(loaded("libOpenImageIO")) << "this binary must not link OpenImageIO";
  Image img = Image::rgb(5, 4, 0.25f);
  img.at(1, 2, 0) = 1.0f;
  const std::string path = (tempDir("image-module") / "direct.png").string();
  writeImage(path, img);
  EXPECT_FALSE(loaded("libOpenImageIO")) << "writing a PNG loaded OpenImageIO";
  EXPECT_FALSE(loaded("libshadelab_oiio")) << "writing a PNG loaded the module";
  const Image back = readImage(path);
  EXPECT_TRUE(loaded("libshadelab_oiio"));
  EXPECT_TRUE(loaded("libOpenImageIO"));
  ASSERT_EQ(back.width(), 5);
  EXPECT_EQ(back.at(1, 2, 0), 1.0f);
  EXPECT_EQ(back.at(0, 0, 1), 64.0f / 255.0f);
}

std::string scene() {
  return std::string(SHADELAB_SOURCE_DIR) + "/scenes/tvertex-patch-lit.gltf";
}

// The whole process: the dynamic loader's own list of what it loads (LD_DEBUG=files).
TEST(ImageModule, APngRenderNeverLoadsOpenImageIo) {
  const std::string out = (tempDir("image-module") / "render.png").string();
  const CommandResult r =
      runCommand("LD_DEBUG=files " + shellQuote(SHADELAB_BINARY) + " render " + shellQuote(scene()) +
                 " --method gouraud --size 16x16 -o " + shellQuote(out));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("libtbb"), std::string::npos) << "LD_DEBUG gave no list:\n" << r.err;
  EXPECT_EQ(r.err.find("libOpenImageIO"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out));
}

TEST(ImageModule, AMissingModuleIsAClearErrorNamingThePath) {
  const fs::path dir = tempDir("image-module");
  const std::string bad = (dir / "no-such-module.so").string();
  const std::string env = "SHADELAB_OIIO_MODULE=" + shellQuote(bad) + " ";
  const std::string png = (dir / "made-without-module.png").string();
  // A PNG render needs no module at all.
  CommandResult r = runCommand(env + shellQuote(SHADELAB_BINARY) + " render " + shellQuote(scene()) +
                               " --method gouraud --size 16x16 -o " + shellQuote(png));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // Reading one does; verify exits 4, its code for an image it cannot read.
  r = runCommand(env + shellQuote(SHADELAB_BINARY) + " verify " + shellQuote(scene()) + " " +
                 shellQuote(png) + " --method gouraud --no-diagnosis -q");
  EXPECT_EQ(r.exitCode, 4) << r.err;
  for (const std::string& part : {png, bad, std::string("no such file"), std::string("SHADELAB_OIIO_MODULE"),
                                  std::string("--target shadelab_oiio")})
    EXPECT_NE(r.err.find(part), std::string::npos) << "'" << part << "' missing from:\n" << r.err;
  // A file that is not a module at all.
  r = runCommand("SHADELAB_OIIO_MODULE=" + shellQuote(png) + " " + shellQuote(SHADELAB_BINARY) + " verify " +
                 shellQuote(scene()) + " " + shellQuote(png) + " --method gouraud --no-diagnosis -q");
  EXPECT_EQ(r.exitCode, 4) << r.err;
  EXPECT_NE(r.err.find("invalid ELF header"), std::string::npos) << r.err;  // dlopen's reason
  EXPECT_NE(r.err.find("cannot load shadelab's OpenImageIO module"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace shadelab
