#include "src/core/image/image.h"

#include "src/core/util/check.h"

namespace shadelab {

Image::Image(int width, int height, std::vector<std::string> channelNames, float fill)
    : width_(width), height_(height), names_(std::move(channelNames)) {
  SHADELAB_CHECK_GE(width, 0);
  SHADELAB_CHECK_GE(height, 0);
  data_.assign(std::size_t(width) * std::size_t(height) * names_.size(), fill);
}

int Image::channelIndex(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return int(i);
  return -1;
}

}  // namespace shadelab
