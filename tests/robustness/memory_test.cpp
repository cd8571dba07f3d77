// Every command that can be asked for more memory than the machine gives, under `ulimit -v`:
// it must say "out of memory" and exit 2, not abort or die on a signal. The limit is 1 GiB of
// address space, enough for the executable and its libraries to load (checked first: a
// shadelab that no longer starts under it has grown its start-up memory, a failure) and far too little for a
// 16384x16384 trace (3 GiB of colour alone; an 8192x8192 one fits, now that OpenImageIO is not mapped at
// start-up).
//
// An image whose header declares more pixels than its file can hold is refused before they are
// allocated: exit 4, not 2.
//
// The sanitizer build cannot run under a virtual-memory limit (ASan reserves terabytes of
// shadow address space at start), so this file is not built there (tests/robustness/CMakeLists.txt).
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

#include "tests/support/files.h"

#include "tests/robustness/robustness_support.h"

namespace shadelab::test {
namespace {

constexpr const char* kLimitKiB = "1048576";

CommandResult underLimit(const std::string& args) {
  return runCommand(std::string("ulimit -v ") + kLimitKiB + "; " + shellQuote(SHADELAB_BINARY) + " " + args);
}

// shadelab must start under the limit: if it no longer does, its start-up memory has grown
// (a library mapped eagerly, a static table), which is the regression this limit watches.
void expectStartsUnderTheLimit() {
  const CommandResult start = underLimit("--version");
  ASSERT_EQ(start.exitCode, 0) << "shadelab does not even start under ulimit -v " << kLimitKiB
                               << " KiB: its start-up memory grew\n"
                               << start.err;
}

TEST(Memory, EveryCommandSaysOutOfMemoryAndExits2) {
  ASSERT_NO_FATAL_FAILURE(expectStartsUnderTheLimit());

  const std::string scene = shellQuote(smallScene());
  const std::string dir = tempDir("robust-memory", TempDirState::Emptied).string();
  // A large image for the commands that read one, written without the limit.
  const std::string big = dir + "/big.exr";
  ASSERT_EQ(runShadelab("render " + scene + " --method flat --size 4096x4096 -o " + shellQuote(big)).exitCode,
            0);

  const std::vector<std::string> commands = {
      "render " + scene + " --size 16384x16384 -o " + dir + "/trace.exr",
      "render " + scene + " --size 8192x8192 --method gouraud -o " + dir + "/gouraud.png",
      "render " + scene + " --size 4096x4096 --method phong --spp 16 -o " + dir + "/phong.png",
      "diff " + shellQuote(big) + " " + shellQuote(big) + " --metric flip",
      "verify " + scene + " " + shellQuote(big) + " --method flat -q",
      "artefacts perspective --size 8192x8192 -o " + dir + "/artefacts",
      "tradeoff " + scene + " --size 4096x4096 --tessellations 3 --spp 1 --methods flat -q",
      "report " + scene + " --size 4096x4096 -q -o " + dir + "/report",
  };
  for (const std::string& c : commands) {
    const CommandResult r = underLimit(c);
    EXPECT_EQ(r.exitCode, 2) << c << "\n" << r.err;
    EXPECT_NE(r.err.find("out of memory"), std::string::npos) << c << "\n" << r.err;
  }
}

// ---- image files whose headers promise more than they hold ----

void appendBe32(std::string& b, std::uint32_t v) {
  for (int i = 3; i >= 0; --i) b += char(v >> (8 * i));
}

void appendLe(std::string& b, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) b += char(v >> (8 * i));
}

void appendPngChunk(std::string& b, const std::string& type, const std::string& data) {
  appendBe32(b, std::uint32_t(data.size()));
  const std::string body = type + data;
  b += body;
  appendBe32(b, std::uint32_t(crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()))));
}

std::string noise(std::size_t n, std::uint32_t seed) {
  std::string s(n, '\0');
  for (char& c : s) {
    seed = seed * 1664525u + 1013904223u;
    c = char(seed >> 24);
  }
  return s;
}

// 16384 x 16384 pixels of a 1-bit palette with alpha, 4 GiB as RGBA floats; its image data
// (40 KiB, as much as deflate could expand to the 32 MiB of 1-bit rows) holds 20 rows.
std::string lyingPng() {
  std::string b("\x89PNG\r\n\x1a\n", 8), header;
  appendBe32(header, 16384);
  appendBe32(header, 16384);
  header += std::string("\x01\x03\x00\x00\x00", 5);  // 1 bit, palette, deflate, adaptive, no interlace
  appendPngChunk(b, "IHDR", header);
  appendPngChunk(b, "PLTE", std::string("\x00\x00\x00\xff\xff\xff", 6));
  appendPngChunk(b, "tRNS", std::string("\x00\x80", 2));
  std::string rows;
  for (int y = 0; y < 20; ++y) rows += '\0' + noise(2048, std::uint32_t(y));
  std::vector<Bytef> packed(compressBound(uLong(rows.size())));
  uLongf size = uLongf(packed.size());
  compress2(packed.data(), &size, reinterpret_cast<const Bytef*>(rows.data()), uLong(rows.size()), 6);
  appendPngChunk(b, "IDAT", std::string(reinterpret_cast<const char*>(packed.data()), size));
  appendPngChunk(b, "IEND", "");
  return b;
}

void appendExrAttribute(std::string& b, const std::string& name, const std::string& type,
                        const std::string& value) {
  b += name + '\0' + type + '\0';
  appendLe(b, value.size(), 4);
  b += value;
}

// 16384 x 16384 pixels of half RGBA in ZIP blocks of 16 rows, 4 GiB as floats; the file is as
// large as deflate would need (2 MiB) and its 1024 blocks are noise.
std::string lyingExr() {
  std::string b;
  appendLe(b, 20000630u, 4);
  appendLe(b, 2, 4);
  std::string channels, window, one, centre;
  for (const char* name : {"A", "B", "G", "R"}) {
    channels += std::string(name) + '\0';
    appendLe(channels, 1, 4);  // half
    appendLe(channels, 0, 4);  // linear flag, reserved
    appendLe(channels, 1, 4);
    appendLe(channels, 1, 4);
  }
  channels += '\0';
  for (std::uint64_t v : {0, 0, 16383, 16383}) appendLe(window, v, 4);
  appendLe(one, 0x3f800000u, 4);
  appendLe(centre, 0, 8);
  appendExrAttribute(b, "channels", "chlist", channels);
  appendExrAttribute(b, "compression", "compression", std::string(1, '\x03'));
  appendExrAttribute(b, "dataWindow", "box2i", window);
  appendExrAttribute(b, "displayWindow", "box2i", window);
  appendExrAttribute(b, "lineOrder", "lineOrder", std::string(1, '\0'));
  appendExrAttribute(b, "pixelAspectRatio", "float", one);
  appendExrAttribute(b, "screenWindowCenter", "v2f", centre);
  appendExrAttribute(b, "screenWindowWidth", "float", one);
  b += '\0';
  const std::size_t blocks = 1024, blockBytes = 2100;
  std::uint64_t at = b.size() + 8 * blocks;
  for (std::size_t i = 0; i < blocks; ++i, at += 8 + blockBytes) appendLe(b, at, 8);
  for (std::size_t i = 0; i < blocks; ++i) {
    appendLe(b, 16 * i, 4);
    appendLe(b, blockBytes, 4);
    b += noise(blockBytes, std::uint32_t(i));
  }
  return b;
}

// A header may declare more pixels than any memory holds; a file too small for them is refused
// before they are allocated (src/core/image/png_reader.h, exr_reader.h), so `diff` and `verify`
// exit 4 (an image they cannot read), not 2 (out of memory), under the same 1 GiB limit.
TEST(Memory, ImagesWhoseHeadersPromiseMoreThanTheyHoldAreRefusedNotAllocated) {
  ASSERT_NO_FATAL_FAILURE(expectStartsUnderTheLimit());
  const std::string dir = tempDir("robust-memory-bombs", TempDirState::Emptied).string();
  const std::string png = writeFile(dir + "/lying.png", lyingPng());
  const std::string exr = writeFile(dir + "/lying.exr", lyingExr());
  for (const std::string& image : {png, exr}) {
    for (const std::string& c :
         {"diff " + shellQuote(image) + " " + shellQuote(image),
          "verify " + shellQuote(smallScene()) + " " + shellQuote(image) + " --method flat -q"}) {
      const CommandResult r = underLimit(c);
      EXPECT_EQ(r.exitCode, 4) << c << "\n" << r.out << r.err;
      EXPECT_NE((r.out + r.err).find(image + ": cannot read the image"), std::string::npos) << c << "\n"
                                                                                            << r.out << r.err;
      EXPECT_EQ((r.out + r.err).find("out of memory"), std::string::npos) << c << "\n" << r.out << r.err;
    }
  }
}

}  // namespace
}  // namespace shadelab::test
