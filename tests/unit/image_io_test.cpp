// Image files: 8-bit quantisation, float EXR round trips, atomic writes.
#include "src/core/image/image_io.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>

#include "src/core/util/error.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

using test::readFile;
using test::tempDir;

TEST(ImageIo, QuantizeRoundsAndClamps) {
  EXPECT_EQ(quantize8(0.0f), 0);
  EXPECT_EQ(quantize8(1.0f), 255);
  EXPECT_EQ(quantize8(-3.0f), 0);
  EXPECT_EQ(quantize8(7.0f), 255);
  EXPECT_EQ(quantize8(0.5f), 128);  // round(127.5) = 128
  EXPECT_EQ(quantize8(0.499f / 255.0f), 0);
  EXPECT_EQ(quantize8(0.501f / 255.0f), 1);
  EXPECT_EQ(quantize8(std::nanf("")), 0);
}

TEST(ImageIo, PngHasNoGamma) {
  Image img = Image::rgb(2, 1);
  img.at(0, 0, 0) = 0.5f;
  img.at(1, 0, 2) = 0.2f;
  const std::string path = (tempDir("image-io") / "nogamma.png").string();
  writeImage(path, img);
  const Image back = readImage(path);
  EXPECT_NEAR(back.at(0, 0, 0), 128.0f / 255.0f, 1e-6);
  EXPECT_NEAR(back.at(1, 0, 2), 51.0f / 255.0f, 1e-6);
}

TEST(ImageIo, ExrRoundTripsFloatsAndChannelNames) {
  Image img(3, 2, {"R", "G", "B", "Z"});
  for (std::size_t i = 0; i < img.data().size(); ++i) img.data()[i] = float(i) * 0.37f - 1.0f;
  const std::string path = (tempDir("image-io") / "round.exr").string();
  writeImage(path, img);
  const Image back = readImage(path);
  ASSERT_EQ(back.channels(), 4);
  EXPECT_EQ(back.channelIndex("Z"), 3);
  EXPECT_EQ(back.data(), img.data());
  EXPECT_EQ(back.at(2, 1, 3), img.at(2, 1, 3));  // rows keep their order
}

TEST(ImageIo, FailedWriteLeavesNothingBehind) {
  const fs::path dir = tempDir("image-io") / "atomic";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Image img = Image::rgb(2, 2, 0.25f);
  EXPECT_THROW(writeImage((dir / "out.unknownext").string(), img), InputError);
  EXPECT_THROW(writeImage((dir / "missing" / "out.png").string(), img), InputError);
  EXPECT_TRUE(fs::is_empty(dir));
}

// Identical pixels give identical bytes: nothing time-dependent is written. Instead of sleeping
// past a clock tick, the header is checked for every attribute that holds a time.
TEST(ImageIo, WritesAreByteIdenticalAndCarryNoTime) {
  Image img(37, 41, {"R", "G", "B", "coverage"});  // 41 rows: several zip chunks
  for (std::size_t i = 0; i < img.data().size(); ++i) img.data()[i] = float(i % 97) / 96.0f;
  for (const char* ext : {".exr", ".png"}) {
    const std::string a = (tempDir("image-io") / (std::string("same_a") + ext)).string();
    const std::string b = (tempDir("image-io") / (std::string("same_b") + ext)).string();
    writeImage(a, img);
    writeImage(b, img);
    EXPECT_EQ(readFile(a), readFile(b)) << ext;
    auto in = OIIO::ImageInput::open(a);
    ASSERT_TRUE(in) << ext;
    for (const char* attr :
         {"DateTime", "capDate", "openexr:capDate", "DateTimeOriginal", "DateTimeDigitized"})
      EXPECT_EQ(in->spec().find_attribute(attr), nullptr) << ext << " has " << attr;
    in->close();
    EXPECT_EQ(readFile(a).find("capDate"), std::string::npos) << ext;
    EXPECT_EQ(readFile(a).find("tIME"), std::string::npos) << ext;  // PNG's time chunk
    // Removing the attribute kept the file readable, pixels intact.
    const Image back = readImage(a);
    if (std::string(ext) == ".exr") {
      EXPECT_EQ(back.data(), img.data());
    }
  }
}

// A 16-bit PNG (what GPUs' and browsers' captures often are) reads as value / 65535.
TEST(ImageIo, SixteenBitPngReadsAsValueOver65535) {
  const std::string path = (tempDir("image-io") / "sixteen.png").string();
  const std::uint16_t px[6] = {0, 1, 257, 32768, 65534, 65535};
  {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(2, 1, 3, OIIO::TypeDesc::UINT16);
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, px));
    ASSERT_TRUE(out->close());
  }
  const Image back = readImage(path);
  ASSERT_EQ(back.channels(), 3);
  for (int i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(back.data()[std::size_t(i)], float(px[i]) / 65535.0f) << i;
}

TEST(ImageIo, MissingFileIsAnInputError) {
  EXPECT_THROW(readImage("/nonexistent/file.exr"), InputError);
}

}  // namespace
}  // namespace shadelab
