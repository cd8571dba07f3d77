#include "src/core/image/exr_writer.h"

#include <ImfChannelList.h>
#include <ImfCompression.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <exception>
#include <new>

namespace shadelab {

std::string writeExrFloat(const std::string& file, const Image& image) {
  if (image.width() < 1 || image.height() < 1 || image.channels() < 1)
    return "an OpenEXR image needs at least one pixel and one channel (this one is " +
           std::to_string(image.width()) + " x " + std::to_string(image.height()) + " with " +
           std::to_string(image.channels()) + " channels)";
  for (std::size_t i = 0; i < image.channelNames().size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (image.channelNames()[i] == image.channelNames()[j])
        return "the channel name '" + image.channelNames()[i] +
               "' appears twice; OpenEXR names each channel once";
  try {
    Imf::Header header(image.width(), image.height());
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const std::string& name : image.channelNames())
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    Imf::FrameBuffer frame;
    const std::size_t xStride = sizeof(float) * std::size_t(image.channels());
    const std::size_t yStride = xStride * std::size_t(image.width());
    // OpenEXR's slices take a writable pointer but only read from it when writing.
    char* base = reinterpret_cast<char*>(const_cast<float*>(image.data().data()));
    for (int c = 0; c < image.channels(); ++c)
      frame.insert(image.channelNames()[std::size_t(c)],
                   Imf::Slice(Imf::FLOAT, base + sizeof(float) * std::size_t(c), xStride, yStride));
    Imf::OutputFile out(file.c_str(), header);
    out.setFrameBuffer(frame);
    out.writePixels(image.height());
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace shadelab
