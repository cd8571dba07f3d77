// Synthetic images for the comparison tests (folders and commands: tests/support/).
#pragma once

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "src/core/image/image.h"

namespace shadelab::compare::testing {

// A smooth colourful gradient with values in [0, 1].
inline Image gradientImage(int w, int h, int channels = 3) {
  std::vector<std::string> names = {"R", "G", "B", "A"};
  names.resize(std::size_t(channels));
  if (channels == 1) names = {"Y"};
  Image img(w, h, names);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c)
        img.at(x, y, c) = float(0.1 + 0.8 * (0.5 + 0.5 * std::sin(0.11 * x * (c + 1) + 0.07 * y)));
  return img;
}

// img plus uniform noise in [-amplitude, amplitude], fixed seed.
inline Image withNoise(const Image& img, float amplitude, unsigned seed = 7) {
  Image out = img;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-amplitude, amplitude);
  for (float& v : out.data()) v += u(rng);
  return out;
}

}  // namespace shadelab::compare::testing
