// The core's own PNG and OpenEXR readers (src/core/image/png_reader.h, exr_reader.h) against
// OpenImageIO's module, which read every file before them: on a corpus of every layout
// (tests/support/image_corpus.h) the same size, channel names, channel order and floats, bit
// for bit; the same refusals; and for broken files, an InputError that names the file and what
// is wrong with it, with the lying headers refused before anything is allocated for them.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <gtest/gtest.h>
#include <half.h>
#include <png.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <tuple>
#include <vector>

#include "src/core/image/image_io.h"
#include "src/core/util/error.h"
#include "tests/support/files.h"
#include "tests/support/image_corpus.h"
#include "tests/support/temp_dir.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::tempDir;
using test::writeFile;

// Why `a` (the core's read) is not `b` (the module's), or "".
std::string difference(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height())
    return "size " + std::to_string(a.width()) + "x" + std::to_string(a.height()) + " vs " +
           std::to_string(b.width()) + "x" + std::to_string(b.height());
  if (a.channelNames() != b.channelNames()) {
    std::string s = "channels";
    for (const auto& n : a.channelNames()) s += " " + n;
    s += " vs";
    for (const auto& n : b.channelNames()) s += " " + n;
    return s;
  }
  for (std::size_t i = 0; i < a.data().size(); ++i)
    if (std::memcmp(&a.data()[i], &b.data()[i], sizeof(float)) != 0) {
      const std::size_t c = i % std::size_t(a.channels()), p = i / std::size_t(a.channels());
      return "pixel (" + std::to_string(p % std::size_t(a.width())) + ", " +
             std::to_string(p / std::size_t(a.width())) + ") channel " + a.channelNames()[c] + ": " +
             std::to_string(a.data()[i]) + " vs " + std::to_string(b.data()[i]);
    }
  return "";
}

const std::vector<test::CorpusFile>& corpus() {
  static const std::vector<test::CorpusFile> files =
      test::writeImageCorpus(tempDir("image-readers") / "corpus");
  return files;
}

TEST(ImageReaders, CorpusReadsBitForBitAsOpenImageIoDid) {
  int compared = 0, refused = 0;
  for (const test::CorpusFile& file : corpus()) {
    SCOPED_TRACE(file.path);
    if (!file.readable) {
      EXPECT_THROW(readImageThroughModule(file.path), InputError) << "OpenImageIO reads it now";
      EXPECT_THROW(readImage(file.path), InputError);
      ++refused;
      continue;
    }
    const Image viaModule = readImageThroughModule(file.path);
    const Image direct = readImage(file.path);
    EXPECT_EQ(difference(direct, viaModule), "");
    ++compared;
  }
  EXPECT_GE(compared, 120);
  EXPECT_EQ(refused, 2);
}

// The fuzz seeds of tests/fuzz/corpus/image, OpenImageIO's oiiotool wrote some of them (its own
// attributes, a MIP map with a moved window, a two-part file): read as the module reads them,
// or refused by both.
TEST(ImageReaders, FuzzSeedsReadAsOpenImageIoDid) {
  int compared = 0;
  for (const auto& entry :
       fs::directory_iterator(fs::path(SHADELAB_SOURCE_DIR) / "tests/fuzz/corpus/image")) {
    const std::string path = entry.path().string();
    const std::string ext = entry.path().extension().string();
    if (ext != ".png" && ext != ".exr") continue;
    SCOPED_TRACE(path);
    bool moduleRead = false;
    Image viaModule;
    try {
      viaModule = readImageThroughModule(path);
      moduleRead = true;
    } catch (const InputError&) {
    }
    if (!moduleRead) {
      EXPECT_THROW(readImage(path), InputError);
      continue;
    }
    EXPECT_EQ(difference(readImage(path), viaModule), "");
    ++compared;
  }
  EXPECT_GE(compared, 20);
}

// The format is the file's content, as OpenImageIO found it: a PNG named .exr or .tif, an
// OpenEXR named .png.
TEST(ImageReaders, TheContentNotTheNameChoosesTheReader) {
  const fs::path dir = tempDir("image-readers") / "renamed";
  fs::create_directories(dir);
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{{"rgba8-pairs-gamma2.2.png", "png-named.exr"},
                                                        {"palette4-adam7-trns.png", "png-named.tif"},
                                                        {"mixed-piz.exr", "exr-named.png"},
                                                        {"names1.exr", "exr-named.jpg"}}) {
    const fs::path source = tempDir("image-readers") / "corpus" / from;
    ASSERT_TRUE(fs::exists(source)) << source;
    (void)corpus();
    const std::string renamed = writeFile(dir / to, readFile(source));
    EXPECT_EQ(difference(readImage(renamed), readImage(source.string())), "") << to;
    EXPECT_EQ(difference(readImage(renamed), readImageThroughModule(renamed)), "") << to;
  }
}

const test::CorpusFile& corpusFile(const std::string& name) {
  for (const test::CorpusFile& f : corpus())
    if (fs::path(f.path).filename() == name) return f;
  throw std::runtime_error("no corpus file " + name);
}

// What OpenImageIO did that the readers copy (png_reader.h, exr_reader.h), spelled out: these
// would pass against any reader that matches the module, and fail against the obvious readings.
TEST(ImageReaders, TheSurprisesOfOpenImageIoAreKept) {
  // 8-bit codes: float(k) * (1.0f / 255), which is not k / 255.0f for every k.
  const Image grey = readImage(corpusFile("greyalpha8-pairs.png").path);  // colour by column, alpha by row
  int notQuotient = 0;
  for (int k = 0; k < 256; ++k) {
    const float v = grey.at(k, 255, 0);  // alpha 255: colour unchanged
    EXPECT_EQ(v, float(k) * (1.0f / 255.0f)) << k;
    notQuotient += v != float(k) / 255.0f;
  }
  EXPECT_GT(notQuotient, 50);
  // Alpha associated in integers: c * a / 255, truncated.
  EXPECT_EQ(grey.at(200, 100, 0), float(200 * 100 / 255) * (1.0f / 255.0f));
  EXPECT_EQ(grey.at(200, 100, 1), 100.0f * (1.0f / 255.0f));
  // With a gAMA chunk of 1/2.2: c * (a / 255)^2.2, truncated.
  const Image gamma = readImage(corpusFile("greyalpha8-pairs-gamma2.2.png").path);
  EXPECT_EQ(gamma.at(200, 128, 0),
            float(int(200.0f * std::pow(128.0f * float(1.0 / 255.0), 2.2f))) * (1.0f / 255.0f));
  EXPECT_LT(gamma.at(200, 128, 0), grey.at(200, 128, 0) * 0.5f);
  // With an sRGB chunk beside gAMA, sRGB wins: the integer association again.
  EXPECT_EQ(difference(readImage(corpusFile("greyalpha8-pairs-srgb-and-gamma.png").path), grey), "");
  // A palette with tRNS becomes RGBA; 1-bit grey becomes 0 or 1.
  EXPECT_EQ(readImage(corpusFile("palette2-trns.png").path).channelNames(),
            (std::vector<std::string>{"R", "G", "B", "A"}));
  EXPECT_EQ(readImage(corpusFile("grey1-trns.png").path).channelNames(),
            (std::vector<std::string>{"Y", "A"}));
  const Image bits = readImage(corpusFile("grey1.png").path);
  for (float v : bits.data()) EXPECT_TRUE(v == 0.0f || v == 1.0f) << v;
  // OpenEXR uint: float(u) * 2^-32, so a small id is tiny.
  const Image ids = readImage(corpusFile("uint.exr").path);
  EXPECT_EQ(ids.at(3, 0, 0), 5.0f * 0x1p-32f);
  EXPECT_EQ(ids.at(12, 0, 0), 1.0f);  // 4294967295
  // OpenEXR channel order: by layer, special names first (the file stores them alphabetically).
  EXPECT_EQ(readImage(corpusFile("names0.exr").path).channelNames(),
            (std::vector<std::string>{"Z", "coverage", "primid", "windowdepth", "N.X", "N.Y", "N.Z"}));
  EXPECT_EQ(readImage(corpusFile("names1.exr").path).channelNames(),
            (std::vector<std::string>{"Y", "A", "P.X", "P.Y", "P.Z", "diffuse.R", "diffuse.G", "diffuse.B",
                                      "spec.A"}));
  // The data window's pixels, its origin dropped.
  const Image window = readImage(corpusFile("window-far.exr").path);
  EXPECT_EQ(window.width(), 37);
  EXPECT_EQ(window.height(), 23);
}

// ---- broken files ----

std::uint32_t be32(const std::string& b, std::size_t at) {
  return (std::uint32_t(std::uint8_t(b[at])) << 24) | (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(b[at + 2])) << 8) | std::uint8_t(b[at + 3]);
}

void putBe32(std::string& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + std::size_t(i)] = char(v >> (24 - 8 * i));
}

void putLe32(std::string& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + std::size_t(i)] = char(v >> (8 * i));
}

// The offset of the first chunk of `type` in PNG bytes.
std::size_t pngChunk(const std::string& b, const std::string& type) {
  for (std::size_t pos = 8; pos + 8 <= b.size(); pos += 12 + be32(b, pos))
    if (b.compare(pos + 4, 4, type) == 0) return pos;
  throw std::runtime_error("no " + type + " chunk");
}

// Recomputes the CRC of the chunk at `pos`, so that libpng reads what was changed in it.
void fixCrc(std::string& b, std::size_t pos) {
  const std::uint32_t length = be32(b, pos);
  const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(b.data() + pos + 4), uInt(length + 4));
  putBe32(b, pos + 8 + length, std::uint32_t(crc));
}

// The offset of the value of the header attribute `name` in OpenEXR bytes.
std::size_t exrAttribute(const std::string& b, const std::string& name) {
  const std::size_t at = b.find(name + '\0');
  if (at == std::string::npos) throw std::runtime_error("no attribute " + name);
  const std::size_t typeEnd = b.find('\0', at + name.size() + 1);
  return typeEnd + 5;
}

struct Broken {
  std::string name;
  std::string bytes;
  std::string says;           // a part of the message
  bool moduleRefuses = true;  // checked against OpenImageIO too (not for lying headers: it would allocate)
};

std::vector<Broken> brokenFiles() {
  const std::string png = readFile(corpusFile("rgb8-large.png").path);
  const std::string adam7 = readFile(corpusFile("rgba16-adam7.png").path);
  const std::string exr = readFile(corpusFile("rgba-half-zip.exr").path);
  const std::string tiled = readFile(corpusFile("tiled.exr").path);
  std::vector<Broken> broken;
  const std::size_t idat = pngChunk(png, "IDAT");
  broken.push_back(
      {"png-cut-in-signature.png", png.substr(0, 6), "the file ends at byte 6, inside the PNG signature"});
  broken.push_back(
      {"png-cut-in-IHDR.png", png.substr(0, 20), "the PNG chunk 'IHDR' at byte 8 declares 13 bytes"});
  broken.push_back({"png-cut-in-IDAT.png", png.substr(0, idat + 100), "the PNG chunk 'IDAT' at byte"});
  broken.push_back(
      {"png-adam7-cut-in-IDAT.png", adam7.substr(0, pngChunk(adam7, "IDAT") + 5000), "the PNG chunk 'IDAT'"});
  // Cut after whole chunks: no image data at all, or the next chunk's header missing.
  broken.push_back(
      {"png-cut-after-IHDR.png", png.substr(0, idat), "more than its 0 bytes of compressed image data"});
  const std::size_t secondIdat = idat + 12 + be32(png, idat);
  broken.push_back({"png-cut-after-IDAT.png", png.substr(0, secondIdat),
                    "the file ends at byte " + std::to_string(secondIdat)});
  {
    std::string b = png;  // CR LF made LF, as a text-mode transfer does
    b.erase(4, 1);
    broken.push_back({"png-ascii-transfer.png", b, "PNG file corrupted by ASCII conversion"});
    b = png;
    b[idat + 8 + 50] = char(b[idat + 8 + 50] ^ 0x55);
    broken.push_back({"png-idat-crc.png", b, "IDAT: CRC error"});
    b[idat + 8 + 2] = char(0xff);  // deflate data that is no deflate data, CRC fixed
    b[idat + 8 + 3] = char(0xff);
    fixCrc(b, idat);
    broken.push_back({"png-idat-zlib.png", b, "the PNG data is corrupt (libpng: "});
    b = png;
    putBe32(b, 16, 0);  // width 0
    fixCrc(b, 8);
    broken.push_back({"png-width-zero.png", b, "the PNG data is corrupt (libpng: Invalid IHDR data)"});
    b = png;
    b[24] = 3;  // bit depth 3
    fixCrc(b, 8);
    broken.push_back({"png-bit-depth.png", b, "the PNG data is corrupt (libpng: "});
    b = png;
    b[25] = 5;  // colour type 5
    fixCrc(b, 8);
    broken.push_back({"png-colour-type.png", b, "the PNG data is corrupt (libpng: "});
    b = png;
    putBe32(b, 20, 400);  // more rows than the data holds (and plausible for it)
    fixCrc(b, 8);
    broken.push_back({"png-too-few-rows.png", b, "the PNG data is corrupt (libpng: Not enough image data)"});
    b = png;
    putBe32(b, idat, 0x7ffffff0u);  // a chunk longer than the file
    broken.push_back(
        {"png-chunk-length.png", b, "declares 2147483632 bytes, more than the file holds", false});
    b = png;
    putBe32(b, 16, 1000000);  // a million by a million pixels in a few hundred kilobytes
    putBe32(b, 20, 1000000);
    fixCrc(b, 8);
    broken.push_back(
        {"png-bomb.png", b, "its header declares 1000000 x 1000000 pixels, more than its", false});
  }
  {
    std::string b = exr.substr(0, 3);
    const std::size_t window = exrAttribute(exr, "dataWindow");
    const std::size_t headerEnd =
        exr.find(std::string("\0\0", 2), exrAttribute(exr, "screenWindowWidth")) + 1;
    broken.push_back(
        {"exr-cut-in-header.exr", exr.substr(0, window + 3),
         "the file ends at byte " + std::to_string(window + 3) + ", inside its header (truncated?)"});
    broken.push_back({"exr-cut-in-offsets.exr", exr.substr(0, headerEnd + 9),
                      "whose offset table alone takes more than the", false});
    broken.push_back({"exr-cut-in-pixels.exr", exr.substr(0, exr.size() - 40), "OpenEXR cannot read it: "});
    b = exr;
    b[4] = 3;  // version 3
    broken.push_back({"exr-version.exr", b, "OpenEXR cannot read it: "});
    b = exr;
    b.replace(exr.size() - 200, 150, std::string(150, '\x5a'));  // pixel data that is no ZIP data
    broken.push_back({"exr-pixels-garbage.exr", b, "OpenEXR cannot read it: "});
    b = exr;
    putLe32(b, window + 8, 1 << 30);  // a data window of 2^30 x 23 pixels
    broken.push_back({"exr-bomb-width.exr", b,
                      "its header declares 1073741825 x 23 pixels of 8 bytes, more than a file of", false});
    b = exr;
    putLe32(b, window + 12, 1 << 30);  // 2^30 rows
    broken.push_back({"exr-bomb-height.exr", b, "its header declares 37 x 1073741825 pixels", false});
    b = tiled;
    const std::size_t tiles = exrAttribute(tiled, "tiles");
    putLe32(b, tiles, 1 << 15);  // tiles of 32768 x 32768 pixels for a 37 x 23 image
    putLe32(b, tiles + 4, 1 << 15);
    broken.push_back({"exr-bomb-tile.exr", b, "in tiles of 32768 x 32768 pixels, whose buffer", false});
    b = exr;
    b.insert(8, std::string("comment\0string\0\0\0\xff\x7f", 19));  // 2 GiB of string to allocate
    broken.push_back({"exr-attribute-size.exr", b,
                      "the OpenEXR header attribute 'comment' declares 2147418112 bytes", false});
    broken.push_back({"exr-deep.exr", readFile(corpusFile("deep.exr").path), "it holds deep data"});
    broken.push_back({"exr-subsampled.exr", readFile(corpusFile("subsampled.exr").path),
                      "its channel 'BY' is subsampled (one sample every 2 columns and 2 rows)"});
  }
  return broken;
}

TEST(ImageReaders, BrokenFilesAreInputErrorsThatSayWhatIsWrong) {
  const fs::path dir = tempDir("image-readers") / "broken";
  fs::create_directories(dir);
  for (const Broken& b : brokenFiles()) {
    const std::string path = writeFile(dir / b.name, b.bytes);
    SCOPED_TRACE(b.name);
    try {
      (void)readImage(path);
      ADD_FAILURE() << "read without an error";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(path + ": cannot read the image: ", 0), 0u) << message;
      EXPECT_NE(message.find(b.says), std::string::npos) << "'" << b.says << "' missing from: " << message;
    }
    if (b.moduleRefuses) {
      EXPECT_THROW(readImageThroughModule(path), InputError) << "OpenImageIO read it";
    }
  }
}

// What OpenImageIO read the core reads too: files that end where nothing more is needed.
TEST(ImageReaders, FilesEndingAfterTheImageDataReadAsTheModuleReadsThem) {
  const fs::path dir = tempDir("image-readers") / "ends";
  fs::create_directories(dir);
  const std::string png = readFile(corpusFile("rgb8-large.png").path);
  const std::string noEnd = writeFile(dir / "no-iend.png", png.substr(0, pngChunk(png, "IEND")));
  EXPECT_EQ(difference(readImage(noEnd), readImageThroughModule(noEnd)), "");
  EXPECT_EQ(difference(readImage(noEnd), readImage(corpusFile("rgb8-large.png").path)), "");
}

// OpenEXR reads a value of a fixed-size type at its own size whatever the size field says, and
// the header walk must read as it reads (tests/fuzz, crashes/image/exr-float-attribute-size.exr):
// a float whose field says 260 bytes is read, as the module reads it.
TEST(ImageReaders, AFixedSizeAttributeReadsAtItsOwnSize) {
  std::string b = readFile(corpusFile("rgba-half-zip.exr").path);
  putLe32(b, exrAttribute(b, "pixelAspectRatio") - 4, 260);
  const std::string path = writeFile(tempDir("image-readers") / "float-size-field.exr", b);
  EXPECT_EQ(difference(readImage(path), readImageThroughModule(path)), "");
}

// Images of more than 256 MiB of floats are decoded once before their memory is taken
// (png_reader.h, exr_reader.h); the second decode must give what one decode gives: a 1-bit
// PNG of 8192 x 8200 pixels (256.3 MiB as floats) and a half RGBA OpenEXR of 4096 x 4352
// (272 MiB), patterned so that a row out of place shows.
TEST(ImageReaders, LargeImagesReadAsTheModuleReadsThem) {
  const fs::path dir = tempDir("image-readers") / "large";
  fs::create_directories(dir);
  const std::string png = (dir / "large.png").string(), exr = (dir / "large.exr").string();
  {
    const png_uint_32 width = 8192, height = 8200;
    std::FILE* f = std::fopen(png.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    png_structp write = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(write);
    if (setjmp(png_jmpbuf(write))) {
      png_destroy_write_struct(&write, &info);
      std::fclose(f);
      FAIL() << "libpng failed writing " << png;
    }
    png_init_io(write, f);
    png_set_IHDR(write, info, width, height, 1, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(write, info);
    std::vector<png_byte> row(width / 8);
    for (png_uint_32 y = 0; y < height; ++y) {
      for (std::size_t i = 0; i < row.size(); ++i) row[i] = png_byte((i * 37 + y * 11) % 256);
      png_write_row(write, row.data());
    }
    png_write_end(write, info);
    png_destroy_write_struct(&write, &info);
    std::fclose(f);
  }
  {
    const int width = 4096, height = 4352;
    std::vector<half> pixels(std::size_t(width) * std::size_t(height) * 4);
    for (std::size_t i = 0; i < pixels.size(); ++i)
      pixels[i] = half(float((i * 7 + i / 16384 * 13) % 509) / 64.0f);
    Imf::Header header(width, height);
    Imf::FrameBuffer frame;
    const char* names[4] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c) {
      header.channels().insert(names[c], Imf::Channel(Imf::HALF));
      frame.insert(names[c], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(pixels.data() + c),
                                        4 * sizeof(half), 4 * sizeof(half) * width));
    }
    Imf::OutputFile out(exr.c_str(), header);
    out.setFrameBuffer(frame);
    out.writePixels(height);
  }
  for (const std::string& path : {png, exr}) {
    const Image direct = readImage(path);
    EXPECT_GT(direct.data().size() * sizeof(float), std::size_t(256) << 20) << path;
    EXPECT_EQ(difference(direct, readImageThroughModule(path)), "") << path;
  }
}

// The module's path refuses what OpenImageIO's PNM reader would read from no data
// (src/core/image/image_io.cpp; tests/fuzz, crashes/image/ppm-height-lies.ppm), and still reads
// a sound PNM file.
TEST(ImageReaders, PnmHeadersThatLieAreRefusedBeforeOpenImageIoAllocates) {
  const fs::path dir = tempDir("image-readers") / "pnm";
  fs::create_directories(dir);
  const std::string sound = writeFile(dir / "sound.ppm", "P3\n# a comment\n2 1\n255\n0 128 255 255 128 0\n");
  const Image image = readImage(sound);
  ASSERT_EQ(image.width(), 2);
  EXPECT_EQ(image.at(1, 0, 0), 1.0f);
  for (const auto& [name, bytes, says] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"maxval0.ppm", "P3 2 2 0\n",
            "its PNM header declares a maximum value of 0; it must be 1 to 65535"},
           {"huge.pgm", "P5 100000 100000 255\n\x01\x02", "its PNM header declares 100000 x 100000 pixels"},
           {"huge.pbm", "P4 70000 70000\n\x01", "its PNM header declares 70000 x 70000 pixels"}}) {
    const std::string path = writeFile(dir / name, bytes);
    try {
      (void)readImage(path);
      ADD_FAILURE() << name << " was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  }
}

TEST(ImageReaders, MissingFileAndFolderAreInputErrors) {
  EXPECT_THROW(readImage((tempDir("image-readers") / "absent.png").string()), InputError);
  try {
    (void)readImage(tempDir("image-readers").string());
    ADD_FAILURE() << "a folder was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace shadelab
