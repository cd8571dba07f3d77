// libshadelab_oiio.so: the OpenImageIO side of oiio_module_abi.h, the only code of shadelab
// that calls OpenImageIO. Every entry catches every exception and returns a status, with the
// message kept per thread for lastError().
#include <OpenImageIO/imageio.h>

#include <memory>
#include <new>
#include <string>
#include <vector>

#include "src/core/image/oiio_module_abi.h"

namespace {

namespace OIIO = OIIO_NAMESPACE;

thread_local std::string lastMessage;

int fail(int status, std::string message) {
  lastMessage = std::move(message);
  return status;
}

// Runs body (which returns a status), turning any exception into one.
template <class Body>
int guarded(Body&& body) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return fail(SHADELAB_OIIO_OUT_OF_MEMORY, "out of memory");
  } catch (const std::exception& e) {
    return fail(SHADELAB_OIIO_EXCEPTION, e.what());
  } catch (...) {
    return fail(SHADELAB_OIIO_EXCEPTION, "unknown exception inside OpenImageIO");
  }
}

const char* lastError() {
  return lastMessage.c_str();
}

int write(const char* path, int width, int height, int channels, const char* const* channelNames,
          const float* pixels, const unsigned char* codes8, int asFloat) {
  return guarded([&] {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return fail(SHADELAB_OIIO_NO_WRITER, OIIO::geterror());
    OIIO::ImageSpec spec(width, height, channels, asFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    spec.channelnames.assign(channelNames, channelNames + channels);
    if (!out->open(path, spec)) return fail(SHADELAB_OIIO_OPEN_FAILED, out->geterror());
    const bool ok = asFloat ? out->write_image(OIIO::TypeDesc::FLOAT, pixels)
                            : out->write_image(OIIO::TypeDesc::UINT8, codes8);
    if (!ok || !out->close()) return fail(SHADELAB_OIIO_WRITE_FAILED, out->geterror());
    return int(SHADELAB_OIIO_OK);
  });
}

}  // namespace

struct ShadelabOiioReader {
  std::unique_ptr<OIIO::ImageInput> in;
};

namespace {

int open(const char* path, ShadelabOiioReader** reader, int* width, int* height, int* channels) {
  *reader = nullptr;
  return guarded([&] {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return fail(SHADELAB_OIIO_READ_OPEN_FAILED, OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    *width = spec.width;
    *height = spec.height;
    *channels = spec.nchannels;
    *reader = new ShadelabOiioReader{std::move(in)};
    return int(SHADELAB_OIIO_OK);
  });
}

const char* channelName(ShadelabOiioReader* reader, int c) {
  const std::vector<std::string>& names = reader->in->spec().channelnames;
  return c >= 0 && std::size_t(c) < names.size() ? names[std::size_t(c)].c_str() : "";
}

int read(ShadelabOiioReader* reader, float* pixels) {
  return guarded([&] {
    const int n = reader->in->spec().nchannels;
    if (!reader->in->read_image(0, 0, 0, n, OIIO::TypeDesc::FLOAT, pixels))
      return fail(SHADELAB_OIIO_READ_FAILED, reader->in->geterror());
    return int(SHADELAB_OIIO_OK);
  });
}

int readRows(ShadelabOiioReader* reader, int yBegin, int yEnd, float* pixels) {
  return guarded([&] {
    const OIIO::ImageSpec& spec = reader->in->spec();
    if (!reader->in->read_scanlines(0, 0, spec.y + yBegin, spec.y + yEnd, 0, 0, spec.nchannels,
                                    OIIO::TypeDesc::FLOAT, pixels))
      return fail(SHADELAB_OIIO_READ_FAILED, reader->in->geterror());
    return int(SHADELAB_OIIO_OK);
  });
}

void close(ShadelabOiioReader* reader) {
  if (!reader) return;
  try {
    reader->in->close();
  } catch (...) {
  }
  delete reader;
}

const ShadelabOiioModule kModule = {
    SHADELAB_OIIO_MODULE_ABI, lastError, write, open, channelName, read, close, readRows};

}  // namespace

extern "C" __attribute__((visibility("default"))) const ShadelabOiioModule* shadelab_oiio_module() {
  return &kModule;
}
