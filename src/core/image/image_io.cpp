#include "src/core/image/image_io.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"

namespace shadelab {

namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

unsigned char quantize8(float c) {
  if (!(c > 0.0f)) return 0;
  if (c >= 1.0f) return 255;
  return static_cast<unsigned char>(std::lround(double(c) * 255.0));
}

namespace {
std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
  return ext;
}
}  // namespace

bool isFloatFormat(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".exr" || ext == ".hdr" || ext == ".pfm" || ext == ".tif" || ext == ".tiff";
}

void writeImage(const std::string& path, const Image& image) {
  const std::string ext = lowerExtension(path);
  if (ext.empty())
    throw InputError(path, "", "the output file has no extension; use .png or .exr");
  writeFileAtomically(path, [&](const std::string& tmp) {
    auto out = OIIO::ImageOutput::create(tmp);
    if (!out)
      throw InputError(path, "", "no image writer for '" + ext + "'; use .png or .exr (" +
                                     OIIO::geterror() + ")");
    const bool asFloat = isFloatFormat(path);
    OIIO::ImageSpec spec(image.width(), image.height(), image.channels(),
                         asFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    spec.channelnames = image.channelNames();
    if (ext == ".exr") spec.attribute("compression", "zip");
    if (!out->open(tmp, spec))
      throw InputError(path, "", "cannot open for writing: " + out->geterror());
    bool ok;
    if (asFloat) {
      ok = out->write_image(OIIO::TypeDesc::FLOAT, image.data().data());
    } else {
      std::vector<unsigned char> bytes(image.data().size());
      std::transform(image.data().begin(), image.data().end(), bytes.begin(), quantize8);
      ok = out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
    }
    if (!ok || !out->close()) throw InputError(path, "", "writing failed: " + out->geterror());
  });
}

Image readImage(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "", "no such file");
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw InputError(path, "", "cannot read the image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<std::string> names = spec.channelnames;
  names.resize(std::size_t(spec.nchannels));
  for (int c = 0; c < spec.nchannels; ++c)
    if (names[std::size_t(c)].empty()) names[std::size_t(c)] = "channel" + std::to_string(c);
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw InputError(path, "", "the image has no pixels");
  Image image(spec.width, spec.height, names);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.data().data()))
    throw InputError(path, "", "reading the pixels failed: " + in->geterror());
  in->close();
  return image;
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
