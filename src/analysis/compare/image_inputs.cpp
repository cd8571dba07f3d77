#include "src/analysis/compare/image_inputs.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "src/core/util/error.h"

namespace shadelab::compare {

void flipRows(Image& img) {
  for (int y = 0; y < img.height() / 2; ++y)
    for (int x = 0; x < img.width(); ++x)
      for (int c = 0; c < img.channels(); ++c) std::swap(img.at(x, y, c), img.at(x, img.height() - 1 - y, c));
}

namespace {
template <typename F>
void applyToColour(Image& img, F f) {
  const int alpha = img.channelIndex("A");
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      for (int c = 0; c < img.channels(); ++c)
        if (c != alpha) img.at(x, y, c) = float(f(double(img.at(x, y, c))));
}
}  // namespace

void decodeSrgb(Image& img) {
  applyToColour(img, [](double d) { return d <= 0.04045 ? d / 12.92 : std::pow((d + 0.055) / 1.055, 2.4); });
}

void encodeSrgb(Image& img) {
  applyToColour(img, [](double d) {
    d = std::clamp(d, 0.0, 1.0);
    return d <= 0.0031308 ? 12.92 * d : 1.055 * std::pow(d, 1.0 / 2.4) - 0.055;
  });
}

Image colourChannels(const Image& img, const std::string& file, const std::string& option) {
  std::vector<int> idx;
  for (const char* n : {"R", "G", "B"}) idx.push_back(img.channelIndex(n));
  if (std::find(idx.begin(), idx.end(), -1) != idx.end()) {
    if (img.channels() < 3)
      throw InputError(file, option,
                       "has " + std::to_string(img.channels()) + " channel(s); " + option +
                           " RGB needs channels R, G, B or at least three channels");
    idx = {0, 1, 2};
  }
  Image out(img.width(), img.height(), {"R", "G", "B"});
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = img.at(x, y, idx[std::size_t(c)]);
  return out;
}

}  // namespace shadelab::compare
