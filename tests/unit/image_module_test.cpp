// OpenImageIO stays out of a process until an image of a format other than PNG and OpenEXR is
// read or written (src/core/image/oiio_module_abi.h): writing or reading PNG and OpenEXR does
// not load it, in this process or in whole `render`, `verify` and `diff` runs; reading a TIFF or
// a JPEG does, and works; the shadelab executable does not link it, and a module that cannot be
// found is a clear error, not a crash. This binary links the core only, never OpenImageIO, so
// what it finds loaded, the core loaded.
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

std::string scene() {
  return std::string(SHADELAB_SOURCE_DIR) + "/scenes/tvertex-patch-lit.gltf";
}

// `shadelab render` of the scene to `out` (any format), in its own process.
void renderTo(const std::string& out, const std::string& size = "16x16") {
  const CommandResult r = runCommand(shellQuote(SHADELAB_BINARY) + " render " + shellQuote(scene()) +
                                     " --method gouraud --size " + size + " -o " + shellQuote(out));
  ASSERT_EQ(r.exitCode, 0) << r.err;
}

// One test, in this order: once the module is in, it stays.
TEST(ImageModule, PngAndExrNeverLoadOpenImageIoTiffAndJpegDo) {
  ASSERT_FALSE(loaded("libOpenImageIO")) << "this binary must not link OpenImageIO";
  const fs::path dir = tempDir("image-module");
  Image img = Image::rgb(5, 4, 0.25f);
  img.at(1, 2, 0) = 1.0f;
  const std::string png = (dir / "direct.png").string(), exr = (dir / "direct.exr").string();
  writeImage(png, img);
  writeImage(exr, img);
  EXPECT_FALSE(loaded("libOpenImageIO")) << "writing PNG or OpenEXR loaded OpenImageIO";
  const Image backPng = readImage(png), backExr = readImage(exr);
  EXPECT_FALSE(loaded("libshadelab_oiio")) << "reading PNG or OpenEXR loaded the module";
  EXPECT_FALSE(loaded("libOpenImageIO")) << "reading PNG or OpenEXR loaded OpenImageIO";
  ASSERT_EQ(backPng.width(), 5);
  EXPECT_EQ(backPng.at(1, 2, 0), 1.0f);
  EXPECT_EQ(backPng.at(0, 0, 1), 64.0f * (1.0f / 255.0f));
  EXPECT_EQ(backExr.data(), img.data());
  // A TIFF and a JPEG, written by another process: reading them loads the module, and works.
  const std::string tif = (dir / "render.tif").string(), jpg = (dir / "render.jpg").string();
  renderTo(tif);
  renderTo(jpg);
  EXPECT_FALSE(loaded("libOpenImageIO"));
  const Image backTif = readImage(tif);
  EXPECT_TRUE(loaded("libshadelab_oiio"));
  EXPECT_TRUE(loaded("libOpenImageIO"));
  const Image backJpg = readImage(jpg);
  EXPECT_EQ(backTif.width(), 16);
  EXPECT_EQ(backTif.channels(), 3);
  EXPECT_EQ(backJpg.width(), 16);
  EXPECT_EQ(backJpg.channels(), 3);
}

// The whole process: the dynamic loader's own list of what it loads (LD_DEBUG=files).
CommandResult runListingLibraries(const std::string& arguments) {
  return runCommand("LD_DEBUG=files " + shellQuote(SHADELAB_BINARY) + " " + arguments);
}

TEST(ImageModule, APngRenderNeverLoadsOpenImageIo) {
  const std::string out = (tempDir("image-module") / "render.png").string();
  const CommandResult r = runListingLibraries("render " + shellQuote(scene()) +
                                              " --method gouraud --size 16x16 -o " + shellQuote(out));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("libtbb"), std::string::npos) << "LD_DEBUG gave no list:\n" << r.err;
  EXPECT_EQ(r.err.find("libOpenImageIO"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out));
}

// `verify` and `diff` of PNG and OpenEXR files, as whole processes: they read their images
// without OpenImageIO, and give their usual verdicts. A `diff` of TIFFs or JPEGs loads it.
TEST(ImageModule, VerifyAndDiffOfPngAndExrNeverLoadOpenImageIo) {
  const fs::path dir = tempDir("image-module");
  const std::string png = (dir / "verify.png").string(), exr = (dir / "verify.exr").string();
  const std::string tif = (dir / "diff.tif").string(), jpg = (dir / "diff.jpg").string();
  renderTo(png);
  renderTo(exr);
  renderTo(tif);
  renderTo(jpg);
  for (const std::string& arguments :
       {"verify " + shellQuote(scene()) + " " + shellQuote(png) + " --method gouraud --no-diagnosis -q",
        "verify " + shellQuote(scene()) + " " + shellQuote(exr) + " --method gouraud --no-diagnosis -q",
        "diff " + shellQuote(png) + " " + shellQuote(png),
        "diff " + shellQuote(exr) + " " + shellQuote(exr)}) {
    const CommandResult r = runListingLibraries(arguments);
    EXPECT_EQ(r.exitCode, 0) << arguments << "\n"
                             << r.out << r.err.substr(r.err.size() > 4000 ? r.err.size() - 4000 : 0);
    EXPECT_NE(r.err.find("libtbb"), std::string::npos) << "LD_DEBUG gave no list for " << arguments;
    EXPECT_EQ(r.err.find("libOpenImageIO"), std::string::npos) << arguments << " loaded OpenImageIO";
    EXPECT_EQ(r.err.find("libshadelab_oiio"), std::string::npos) << arguments << " loaded the module";
  }
  for (const std::string& image : {tif, jpg}) {
    const CommandResult r = runListingLibraries("diff " + shellQuote(image) + " " + shellQuote(image));
    EXPECT_EQ(r.exitCode, 0) << image << "\n" << r.out;
    EXPECT_NE(r.err.find("libOpenImageIO"), std::string::npos)
        << "a diff of " << image << " did not load OpenImageIO";
  }
}

TEST(ImageModule, AMissingModuleIsAClearErrorNamingThePath) {
  const fs::path dir = tempDir("image-module");
  const std::string bad = (dir / "no-such-module.so").string();
  const std::string env = "SHADELAB_OIIO_MODULE=" + shellQuote(bad) + " ";
  const std::string png = (dir / "made-without-module.png").string();
  const std::string tif = (dir / "made-with-module.tif").string();
  renderTo(tif);
  // A PNG render, and a verify or diff of PNG files, need no module at all.
  CommandResult r = runCommand(env + shellQuote(SHADELAB_BINARY) + " render " + shellQuote(scene()) +
                               " --method gouraud --size 16x16 -o " + shellQuote(png));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = runCommand(env + shellQuote(SHADELAB_BINARY) + " verify " + shellQuote(scene()) + " " +
                 shellQuote(png) + " --method gouraud --no-diagnosis -q");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  r = runCommand(env + shellQuote(SHADELAB_BINARY) + " diff " + shellQuote(png) + " " + shellQuote(png));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  // Reading a TIFF does; verify exits 4, its code for an image it cannot read.
  r = runCommand(env + shellQuote(SHADELAB_BINARY) + " verify " + shellQuote(scene()) + " " +
                 shellQuote(tif) + " --method gouraud --no-diagnosis -q");
  EXPECT_EQ(r.exitCode, 4) << r.err;
  for (const std::string& part : {tif, bad, std::string("no such file"), std::string("SHADELAB_OIIO_MODULE"),
                                  std::string("--target shadelab_oiio")})
    EXPECT_NE(r.err.find(part), std::string::npos) << "'" << part << "' missing from:\n" << r.err;
  // A file that is not a module at all.
  r = runCommand("SHADELAB_OIIO_MODULE=" + shellQuote(png) + " " + shellQuote(SHADELAB_BINARY) + " verify " +
                 shellQuote(scene()) + " " + shellQuote(tif) + " --method gouraud --no-diagnosis -q");
  EXPECT_EQ(r.exitCode, 4) << r.err;
  EXPECT_NE(r.err.find("invalid ELF header"), std::string::npos) << r.err;  // dlopen's reason
  EXPECT_NE(r.err.find("cannot load shadelab's OpenImageIO module"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace shadelab
