#include "src/core/image/image_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <vector>

#include "src/core/image/exr_reader.h"
#include "src/core/image/exr_writer.h"
#include "src/core/image/oiio_module_loader.h"
#include "src/core/image/png_reader.h"
#include "src/core/image/png_writer.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"

namespace shadelab {

namespace fs = std::filesystem;

unsigned char quantize8(float c) {
  if (!(c > 0.0f)) return 0;
  if (c >= 1.0f) return 255;
  return static_cast<unsigned char>(std::lround(double(c) * 255.0));
}

namespace {
std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return char(std::tolower(ch)); });
  return ext;
}

}  // namespace

bool isFloatFormat(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".exr" || ext == ".hdr" || ext == ".pfm" || ext == ".tif" || ext == ".tiff";
}

namespace {

std::vector<unsigned char> codes8(const Image& image) {
  std::vector<unsigned char> bytes(image.data().size());
  std::transform(image.data().begin(), image.data().end(), bytes.begin(), quantize8);
  return bytes;
}

// Writes `bytes` into the (already created) temporary file `tmp` of destination `path`.
void writeBytes(const std::string& tmp, const std::string& path, const std::vector<unsigned char>& bytes) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) throw InputError(path, "", std::string("cannot open for writing: ") + std::strerror(errno));
  int error = 0;
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      error = errno;
      break;
    }
    done += std::size_t(n);
  }
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error) throw InputError(path, "", std::string("writing failed: ") + std::strerror(error));
}

void writePng(const std::string& tmp, const std::string& path, const Image& image) {
  // Refused as OpenImageIO's writer refused it, when it opened the file.
  const std::string layout = pngLayoutError(image.width(), image.height(), image.channels());
  if (!layout.empty()) throw InputError(path, "", "cannot open for writing: " + layout);
  std::vector<unsigned char> png;
  const std::string error = encodePng8(image.width(), image.height(), image.channels(), codes8(image), png);
  if (!error.empty()) throw InputError(path, "", "writing failed: " + error);
  writeBytes(tmp, path, png);
}

void writeExr(const std::string& tmp, const std::string& path, const Image& image) {
  const std::string error = writeExrFloat(tmp, image);
  if (!error.empty()) throw InputError(path, "", "writing failed: " + error);
}

// Any other format, through the OpenImageIO module.
void writeThroughModule(const std::string& tmp, const std::string& path, const std::string& ext,
                        const Image& image) {
  const ShadelabOiioModule& oiio = oiioModule(path);
  const bool asFloat = isFloatFormat(path);
  std::vector<const char*> names;
  for (const std::string& name : image.channelNames()) names.push_back(name.c_str());
  const std::vector<unsigned char> codes = asFloat ? std::vector<unsigned char>() : codes8(image);
  const int status = oiio.write(tmp.c_str(), image.width(), image.height(), image.channels(), names.data(),
                                image.data().data(), codes.data(), asFloat);
  switch (status) {
    case SHADELAB_OIIO_OK: break;
    case SHADELAB_OIIO_NO_WRITER:
      throw InputError(path, "",
                       "no image writer for '" + ext + "'; use .png or .exr (" + oiio.lastError() + ")");
    case SHADELAB_OIIO_OPEN_FAILED:
      throw InputError(path, "", std::string("cannot open for writing: ") + oiio.lastError());
    case SHADELAB_OIIO_OUT_OF_MEMORY: throw std::bad_alloc();
    case SHADELAB_OIIO_WRITE_FAILED:
      throw InputError(path, "", std::string("writing failed: ") + oiio.lastError());
    default:
      throw InputError(path, "", std::string("writing failed inside OpenImageIO: ") + oiio.lastError());
  }
}

}  // namespace

void writeImage(const std::string& path, const Image& image) {
  const std::string ext = lowerExtension(path);
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, "", "is a folder; give a file name inside it");
  if (ext.empty()) throw InputError(path, "", "the output file has no extension; use .png or .exr");
  writeFileAtomically(path, [&](const std::string& tmp) {
    if (ext == ".png")
      writePng(tmp, path, image);
    else if (ext == ".exr")
      writeExr(tmp, path, image);
    else
      writeThroughModule(tmp, path, ext, image);
  });
}

namespace {

// Closes an open module reader on every path out of readImageThroughModule.
struct ReaderCloser {
  const ShadelabOiioModule& oiio;
  ShadelabOiioReader* reader;
  ~ReaderCloser() { oiio.close(reader); }
};

// OpenImageIO 2.4's PNM reader takes a maximum value of 0 as "every sample is white" and reads
// any number of rows from no data, so a 117-byte PPM can declare 566 GB of floats (found by
// tests/fuzz: crashes/image/ppm-height-lies.ppm). A PNM file holds at least one bit per sample
// (P1, P4) or one byte (the rest), and its maximum value is 1 to 65535. "" when the file is no
// PNM file or its header is sound; OpenImageIO judges the rest.
std::string pnmHeaderError(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string b(4096, '\0');
  in.read(b.data(), std::streamsize(b.size()));
  b.resize(std::size_t(in.gcount()));
  if (b.size() < 2 || b[0] != 'P' || !std::strchr("123456fF", b[1])) return "";
  const char kind = b[1];
  std::size_t pos = 2;
  // The next number, saturated at 2^62; false when the header ends first.
  const auto next = [&](std::uint64_t& value) {
    for (;;) {
      while (pos < b.size() && std::isspace(static_cast<unsigned char>(b[pos]))) ++pos;
      if (pos < b.size() && b[pos] == '#') {
        while (pos < b.size() && b[pos] != '\n') ++pos;
        continue;
      }
      break;
    }
    if (pos < b.size() && (b[pos] == '+' || b[pos] == '-')) {
      if (b[pos] == '-') {  // OpenImageIO's parser takes a sign; no size or maximum is negative
        value = 0;
        return true;
      }
      ++pos;
    }
    if (pos >= b.size() || !std::isdigit(static_cast<unsigned char>(b[pos]))) return false;
    value = 0;
    for (; pos < b.size() && std::isdigit(static_cast<unsigned char>(b[pos])); ++pos)
      value = std::min<std::uint64_t>(std::uint64_t(1) << 62, value * 10 + std::uint64_t(b[pos] - '0'));
    return true;
  };
  std::uint64_t width = 0, height = 0, maxValue = 1;
  if (!next(width) || !next(height)) return "";
  if (kind != '1' && kind != '4' && kind != 'f' && kind != 'F') {
    if (!next(maxValue)) return "";
    if (maxValue == 0 || maxValue > 65535)
      return "its PNM header declares a maximum value of " + std::to_string(maxValue) +
             "; it must be 1 to 65535";
  }
  const std::uint64_t channels = (kind == '3' || kind == '6' || kind == 'F') ? 3 : 1;
  const std::uint64_t bitsPerSample = (kind == '1' || kind == '4') ? 1 : 8;
  std::error_code ec;
  const std::uintmax_t fileSize = fs::file_size(path, ec);
  const long double bits = (long double)width * (long double)height * channels * bitsPerSample;
  if (ec || bits <= (long double)fileSize * 8) return "";
  return "its PNM header declares " + std::to_string(width) + " x " + std::to_string(height) +
         " pixels, more than a file of " + std::to_string(fileSize) + " bytes holds (truncated or corrupt)";
}

// Above this many bytes of floats, an image read through the module is read once in bands of
// rows before its memory is taken: a header can declare any size, and a small file that lies
// must not take a large allocation its data does not back.
constexpr std::uint64_t kProveDataAboveBytes = std::uint64_t(256) << 20;
// The band it is read in; a large image whose rows are wider than this is refused.
constexpr std::size_t kProveBandBytes = std::size_t(64) << 20;

struct OpenedImage {
  ShadelabOiioReader* reader = nullptr;
  int width = 0, height = 0, channels = 0;
};

OpenedImage openThroughModule(const ShadelabOiioModule& oiio, const std::string& path) {
  OpenedImage opened;
  const int status = oiio.open(path.c_str(), &opened.reader, &opened.width, &opened.height, &opened.channels);
  if (status == SHADELAB_OIIO_OUT_OF_MEMORY) throw std::bad_alloc();
  if (status != SHADELAB_OIIO_OK)
    throw InputError(path, "", std::string("cannot read the image: ") + oiio.lastError());
  return opened;
}

void throwIfReadFailed(const ShadelabOiioModule& oiio, const std::string& path, int status) {
  if (status == SHADELAB_OIIO_OUT_OF_MEMORY) throw std::bad_alloc();
  if (status != SHADELAB_OIIO_OK)
    throw InputError(path, "", std::string("reading the pixels failed: ") + oiio.lastError());
}

}  // namespace

Image readImageThroughModule(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "", "no such file");
  // The allocations OpenImageIO would make for a lying header, refused first (png_reader.h,
  // exr_reader.h).
  for (const std::string& error : {exrHeaderError(path), pngChunkLayoutError(path), pnmHeaderError(path)})
    if (!error.empty()) throw InputError(path, "", "cannot read the image: " + error);
  const ShadelabOiioModule& oiio = oiioModule(path);
  OpenedImage opened = openThroughModule(oiio, path);
  ReaderCloser closer{oiio, opened.reader};
  if (opened.width <= 0 || opened.height <= 0 || opened.channels <= 0)
    throw InputError(path, "", "the image has no pixels");
  const std::size_t rowFloats = std::size_t(opened.width) * std::size_t(opened.channels);
  if (double(rowFloats) * double(opened.height) * sizeof(float) > double(kProveDataAboveBytes)) {
    if (rowFloats * sizeof(float) > kProveBandBytes)
      throw InputError(path, "",
                       "cannot read the image: its header declares rows of " + std::to_string(opened.width) +
                           " pixels of " + std::to_string(opened.channels) +
                           " channels, wider than shadelab reads in a large image (" +
                           std::to_string(kProveBandBytes / sizeof(float)) + " samples a row)");
    const int bandRows = int(kProveBandBytes / (rowFloats * sizeof(float)));
    std::vector<float> band(rowFloats * std::size_t(std::min(bandRows, opened.height)));
    for (int y = 0; y < opened.height; y += bandRows)
      throwIfReadFailed(oiio, path,
                        oiio.readRows(opened.reader, y, std::min(opened.height, y + bandRows), band.data()));
    // Opened anew for the whole read: some readers read their rows only once, in order.
    oiio.close(closer.reader);
    closer.reader = nullptr;
    const OpenedImage again = openThroughModule(oiio, path);
    closer.reader = again.reader;
    if (again.width != opened.width || again.height != opened.height || again.channels != opened.channels)
      throw InputError(path, "", "the image changed while it was read");
  }
  std::vector<std::string> names(static_cast<std::size_t>(opened.channels));
  for (int c = 0; c < opened.channels; ++c) {
    names[std::size_t(c)] = oiio.channelName(closer.reader, c);
    if (names[std::size_t(c)].empty()) names[std::size_t(c)] = "channel" + std::to_string(c);
  }
  Image image(opened.width, opened.height, names);
  throwIfReadFailed(oiio, path, oiio.read(closer.reader, image.data().data()));
  return image;
}

Image readImage(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "", "no such file");
  if (fs::is_directory(path, ec)) throw InputError(path, "", "is a folder, not an image file");
  // The format is the file's content, not its name, as OpenImageIO found it (it tried every
  // reader on a file its extension's reader refused): a PNG named .exr reads as PNG.
  unsigned char magic[4] = {};
  std::size_t got = 0;
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    got = std::fread(magic, 1, sizeof magic, f);
    std::fclose(f);
  } else {
    throw InputError(path, "", std::string("cannot open it: ") + std::strerror(errno));
  }
  if (looksLikePng(magic, got) || looksLikeExr(magic, got)) {
    Image image;
    const std::string error = looksLikePng(magic, got) ? readPng(path, image) : readExr(path, image);
    if (!error.empty()) throw InputError(path, "", "cannot read the image: " + error);
    return image;
  }
  return readImageThroughModule(path);
}

std::string writeRenderOutput(const std::string& path, const RenderOutput& output) {
  writeImage(path, output.color);
  if (output.aovs.empty()) return "";
  const fs::path p(path);
  const std::string side = (p.parent_path() / (p.stem().string() + ".aov.exr")).string();
  writeImage(side, output.aovs);
  return side;
}

}  // namespace shadelab
