// Image files: 8-bit quantisation, float EXR round trips, atomic writes, and the core's own PNG
// writer (src/core/image/png_writer.h) against OpenImageIO's: the same pixels and the same bytes.
#include "src/core/image/image_io.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <utility>
#include <vector>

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

// The way writeImage wrote PNG files before the core had its own writer: the 8-bit codes
// through OpenImageIO's PNG writer.
void writePngThroughOiio(const std::string& path, const Image& image) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(image.width(), image.height(), image.channels(), OIIO::TypeDesc::UINT8);
  spec.channelnames = image.channelNames();
  ASSERT_TRUE(out->open(path, spec)) << out->geterror();
  std::vector<unsigned char> codes(image.data().size());
  for (std::size_t i = 0; i < codes.size(); ++i) codes[i] = quantize8(image.data()[i]);
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, codes.data())) << out->geterror();
  ASSERT_TRUE(out->close());
}

// Every layout PNG holds (gray, gray + alpha, RGB, RGBA), with codes on every value 0..255,
// out-of-range and NaN values, alpha 0 and partial alpha (OpenImageIO divides colour by alpha
// on writing and multiplies on reading; the core's writer must do what it did), and a size of
// several zlib blocks and IDAT chunks.
TEST(ImageIo, DirectPngWriterGivesOiiosPixelsAndBytes) {
  const std::vector<std::vector<std::string>> layouts = {
      {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}, {"coverage"}};
  for (const auto& names : layouts) {
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {7, 3}, {301, 257}}) {
      Image img(w, h, names);
      std::uint32_t state = 12345u + std::uint32_t(names.size() * 7 + std::size_t(w));
      for (std::size_t i = 0; i < img.data().size(); ++i) {
        state = state * 1664525u + 1013904223u;
        // Smooth ramps (what renders are, so filters matter) with noise, and every code.
        float v = float((i / std::size_t(img.channels()) + (state >> 29)) % 256) / 255.0f;
        if (i % 5 == 0) v = float(i % 256) / 255.0f;
        if (i % 97 == 0) v = 1.7f;
        if (i % 89 == 0) v = -0.3f;
        if (i % 83 == 0) v = std::nanf("");
        img.data()[i] = v;
      }
      if (names.back() == "A")  // some fully transparent pixels
        for (int x = 0; x < w; x += 3) img.at(x, 0, img.channels() - 1) = 0.0f;
      const std::string label =
          std::to_string(names.size()) + " channels, " + std::to_string(w) + "x" + std::to_string(h);
      const fs::path dir = tempDir("image-io");
      const std::string direct = (dir / "direct.png").string(), viaOiio = (dir / "oiio.png").string();
      writeImage(direct, img);
      writePngThroughOiio(viaOiio, img);
      const Image a = readImage(direct), b = readImage(viaOiio);
      EXPECT_EQ(a.width(), w) << label;
      EXPECT_EQ(a.channels(), img.channels()) << label;
      EXPECT_EQ(a.data(), b.data()) << label;
      EXPECT_TRUE(readFile(direct) == readFile(viaOiio)) << label << ": the bytes differ";
      if (names.size() == 3) {  // no alpha: the codes themselves come back
        for (std::size_t i = 0; i < img.data().size(); ++i)
          ASSERT_EQ(std::lround(a.data()[i] * 255.0f), quantize8(img.data()[i])) << label << " value " << i;
      }
    }
  }
}

// The way writeImage wrote OpenEXR files before the core had its own writer.
void writeExrThroughOiio(const std::string& path, const Image& image) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(image.width(), image.height(), image.channels(), OIIO::TypeDesc::FLOAT);
  spec.channelnames = image.channelNames();
  spec.attribute("compression", "zip");
  ASSERT_TRUE(out->open(path, spec)) << out->geterror();
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, image.data().data())) << out->geterror();
  ASSERT_TRUE(out->close());
}

// Bit for bit the same floats (infinities, NaN, negative zero, denormals included) and channel
// names, in the order OpenImageIO reads them, as files OpenImageIO wrote; for the layouts the
// commands write (colour, RGBA, the AOV side file's channels) at sizes of one and several ZIP
// blocks.
TEST(ImageIo, DirectExrWriterGivesOiiosPixels) {
  const std::vector<std::vector<std::string>> layouts = {
      {"R", "G", "B"},
      {"R", "G", "B", "A"},
      {"Z", "N.X", "N.Y", "N.Z", "primid", "coverage", "windowdepth"},
      {"coverage"}};
  for (const auto& names : layouts) {
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {33, 17}, {64, 70}}) {
      Image img(w, h, names);
      for (std::size_t i = 0; i < img.data().size(); ++i) img.data()[i] = float(i % 1013) * 0.731f - 40.0f;
      img.data()[0] = std::numeric_limits<float>::infinity();
      if (img.data().size() > 4) {
        img.data()[1] = -0.0f;
        img.data()[2] = std::nanf("");
        img.data()[3] = std::numeric_limits<float>::denorm_min();
        img.data()[4] = -std::numeric_limits<float>::max();
      }
      const std::string label =
          std::to_string(names.size()) + " channels, " + std::to_string(w) + "x" + std::to_string(h);
      const fs::path dir = tempDir("image-io");
      const std::string direct = (dir / "direct.exr").string(), viaOiio = (dir / "oiio.exr").string();
      writeImage(direct, img);
      writeExrThroughOiio(viaOiio, img);
      const Image a = readImage(direct), b = readImage(viaOiio);
      EXPECT_EQ(a.channelNames(), b.channelNames()) << label;
      ASSERT_EQ(a.data().size(), b.data().size()) << label;
      EXPECT_EQ(std::memcmp(a.data().data(), b.data().data(), a.data().size() * sizeof(float)), 0) << label;
      for (const std::string& name : names) {  // every value under its own name
        const int ca = a.channelIndex(name), ci = img.channelIndex(name);
        ASSERT_GE(ca, 0) << label << " " << name;
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            const float va = a.at(x, y, ca), vi = img.at(x, y, ci);
            ASSERT_EQ(std::memcmp(&va, &vi, sizeof va), 0) << label << " " << name << " at " << x << "," << y;
          }
      }
    }
  }
}

TEST(ImageIo, ExrRefusesAChannelNamedTwice) {
  const std::string path = (tempDir("image-io") / "twice.exr").string();
  EXPECT_THROW(writeImage(path, Image(2, 2, {"R", "R"})), InputError);
  EXPECT_FALSE(fs::exists(path));
}

TEST(ImageIo, PngRefusesWhatItCannotHoldAsOiioDid) {
  const std::string path = (tempDir("image-io") / "five.png").string();
  try {
    writeImage(path, Image(2, 2, {"R", "G", "B", "A", "Z"}));
    ADD_FAILURE() << "a 5-channel PNG was written";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": cannot open for writing: PNG only supports 1-4 channels, not 5");
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_THROW(writeImage(path, Image()), InputError);
}

TEST(ImageIo, MissingFileIsAnInputError) {
  EXPECT_THROW(readImage("/nonexistent/file.exr"), InputError);
}

}  // namespace
}  // namespace shadelab
