// SSIM: its properties (1 for an image with itself, symmetric, falls as distortions grow), and
// its values against scikit-image's independent implementation on generated pairs.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "src/analysis/compare/ssim.h"
#include "tests/compare/test_util.h"
#include "tests/support/temp_dir.h"

namespace shadelab::compare {
namespace {

using namespace shadelab::compare::testing;

TEST(Ssim, IdenticalIsExactlyOne) {
  const Image g = gradientImage(40, 30);
  const SsimResult s = computeSsim(g, g);
  EXPECT_EQ(s.mean, 1.0);
  for (float v : s.map.data()) EXPECT_EQ(v, 1.0f);
}

TEST(Ssim, FallsWithNoise) {
  const Image g = gradientImage(64, 48);
  double previous = 1.0;
  for (float amplitude : {0.01f, 0.03f, 0.1f, 0.3f}) {
    const double s = computeSsim(g, withNoise(g, amplitude)).mean;
    EXPECT_LT(s, previous) << "amplitude " << amplitude;
    EXPECT_GT(s, -1.0);
    previous = s;
  }
  EXPECT_LT(previous, 0.5);
}

TEST(Ssim, SymmetricAndLuminanceShiftHurtsLessThanNoise) {
  const Image g = gradientImage(50, 50);
  Image shifted = g;
  for (float& v : shifted.data()) v += 0.02f;
  const Image noisy = withNoise(g, 0.1f);
  EXPECT_DOUBLE_EQ(computeSsim(g, noisy).mean, computeSsim(noisy, g).mean);
  // a small mean shift keeps the structure: SSIM stays near 1
  EXPECT_GT(computeSsim(g, shifted).mean, 0.99);
  EXPECT_GT(computeSsim(g, shifted).mean, computeSsim(g, noisy).mean);
}

TEST(Ssim, MaskPoolsOnlyIncludedPixels) {
  const Image g = gradientImage(40, 40);
  Image t = g;
  for (int y = 0; y < 40; ++y)
    for (int x = 30; x < 40; ++x)
      for (int c = 0; c < 3; ++c) t.at(x, y, c) = 0.0f;  // destroy the right quarter
  PixelMask left{40, 40, std::vector<std::uint8_t>(1600, 0)};
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 20; ++x) left.include[std::size_t(y) * 40 + std::size_t(x)] = 1;
  EXPECT_NEAR(computeSsim(g, t, left).mean, 1.0, 1e-9);
  EXPECT_LT(computeSsim(g, t).mean, 0.9);
}

// ---- against an independent implementation: scikit-image ----
//
// Pairs generated here (noise, blur, a one-pixel shift, a contrast change, a small brightness
// change of a dark image, in RGB and grey) go to tests/compare/ssim_reference.py, which
// computes their SSIM with scikit-image's structural_similarity (Wang et al. 2004's Gaussian
// window, sigma 1.5, K1 0.01, K2 0.03, population covariance) and, for the border convention,
// with scipy's Gaussian filter renormalised at the border. A different window, sigma, K1, K2,
// covariance or channel pooling moves the values by far more than the tolerance.
//
// The two border conventions differ (ssim.h: the window is cut and renormalised near a border;
// scikit-image, like the paper's reference code, averages only the pixels whose window lies
// inside the image). The map is the same wherever the window is inside the image, so the
// library's mean over the pixels at least 5 from every border (a mask) must equal
// scikit-image's figure; the unmasked mean is checked against the renormalised map.
//
// A missing python3, scikit-image or scipy fails the test: without them nothing shows the
// figures are SSIM's.

Image contrastChanged(const Image& img, float gain) {
  Image out = img;
  for (float& v : out.data()) v = 0.5f + gain * (v - 0.5f);
  return out;
}

Image boxBlurred(const Image& img) {
  Image out = img;
  const int w = img.width(), h = img.height();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < img.channels(); ++c) {
        float sum = 0;
        int n = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if (x + dx >= 0 && y + dy >= 0 && x + dx < w && y + dy < h) sum += img.at(x + dx, y + dy, c), ++n;
        out.at(x, y, c) = sum / float(n);
      }
  return out;
}

Image shiftedRight(const Image& img) {
  Image out = img;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 1; x < img.width(); ++x)
      for (int c = 0; c < img.channels(); ++c) out.at(x, y, c) = img.at(x - 1, y, c);
  return out;
}

// Values in [0.01, 0.11] with structure: the luminance term's C1 matters only this dark.
Image darkImage(int w, int h, int channels) {
  Image img = gradientImage(w, h, channels);
  for (float& v : img.data()) v = 0.01f + 0.125f * (v - 0.1f);
  return withNoise(img, 0.01f, 11);
}

Image brighter(const Image& img, float by) {
  Image out = img;
  for (float& v : out.data()) v += by;
  return out;
}

void writeRaw(const Image& img, const std::filesystem::path& path) {
  std::ofstream f(path, std::ios::binary);
  static_assert(sizeof(float) == 4);
  f.write(reinterpret_cast<const char*>(img.data().data()),
          std::streamsize(img.data().size() * sizeof(float)));
}

TEST(Ssim, AgreesWithScikitImageOnGeneratedPairs) {
  struct Pair {
    std::string name;
    Image a, b;
  };
  const int w = 48, h = 40;
  const Image rgb = gradientImage(w, h, 3), grey = gradientImage(w, h, 1);
  std::vector<Pair> pairs;
  pairs.push_back({"rgb_noise", rgb, withNoise(rgb, 0.05f)});
  pairs.push_back({"rgb_strong_noise", rgb, withNoise(rgb, 0.3f, 3)});
  pairs.push_back({"rgb_blur", rgb, boxBlurred(withNoise(rgb, 0.1f, 5))});
  pairs.push_back({"rgb_shift", rgb, shiftedRight(rgb)});
  pairs.push_back({"rgb_contrast", rgb, contrastChanged(rgb, 0.6f)});
  pairs.push_back({"rgb_dark_brighter", darkImage(w, h, 3), brighter(darkImage(w, h, 3), 0.02f)});
  pairs.push_back({"grey_noise", grey, withNoise(grey, 0.08f, 9)});
  pairs.push_back({"grey_contrast", grey, contrastChanged(withNoise(grey, 0.02f, 4), 1.3f)});
  pairs.push_back({"grey_dark_brighter", darkImage(w, h, 1), brighter(darkImage(w, h, 1), 0.03f)});

  const std::filesystem::path dir = test::tempDir("ssim-reference");
  std::ofstream list(dir / "pairs.txt");
  for (const Pair& p : pairs) {
    writeRaw(p.a, dir / (p.name + "_a.f32"));
    writeRaw(p.b, dir / (p.name + "_b.f32"));
    list << p.name << " " << w << " " << h << " " << p.a.channels() << " "
         << (dir / (p.name + "_a.f32")).string() << " " << (dir / (p.name + "_b.f32")).string() << "\n";
  }
  list.close();

  const std::string python = SHADELAB_PYTHON3;
  ASSERT_FALSE(python.empty() || python.find("NOTFOUND") != std::string::npos)
      << "python3 not found at configure time: run .ci/install-deps (it installs python3-skimage) and "
         "re-run cmake";
  const std::string command = "'" + python + "' '" + std::string(SHADELAB_SOURCE_DIR) +
                              "/tests/compare/ssim_reference.py' '" + (dir / "pairs.txt").string() + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr) << command;
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  ASSERT_EQ(status, 0) << command << "\n"
                       << output << "\nscikit-image is the reference: run .ci/install-deps (python3-skimage)";

  std::map<std::string, std::pair<double, double>> reference;
  std::istringstream lines(output);
  std::string name;
  double interior = 0, full = 0;
  while (lines >> name >> interior >> full) reference[name] = {interior, full};
  ASSERT_EQ(reference.size(), pairs.size()) << output;

  // Float planes (ssim.h) against scikit-image's double: the measured gaps are below 2e-7; the
  // smallest mutation tried (K1 0.01 -> 0.011) moves the dark pairs' values by 1e-3.
  constexpr double kTolerance = 2e-6;
  for (const Pair& p : pairs) {
    PixelMask inside{w, h, std::vector<std::uint8_t>(std::size_t(w) * h, 0)};
    for (int y = 5; y < h - 5; ++y)
      for (int x = 5; x < w - 5; ++x) inside.include[std::size_t(y) * w + std::size_t(x)] = 1;
    const double ours = computeSsim(p.a, p.b, inside).mean, oursFull = computeSsim(p.a, p.b).mean;
    const auto [skimage, renormalised] = reference.at(p.name);
    std::printf(
        "%-20s interior: shadelab %.7f scikit-image %.7f (%+.1e); whole image: shadelab %.7f "
        "renormalised %.7f (%+.1e)\n",
        p.name.c_str(), ours, skimage, ours - skimage, oursFull, renormalised, oursFull - renormalised);
    EXPECT_NEAR(ours, skimage, kTolerance) << p.name;
    EXPECT_NEAR(oursFull, renormalised, kTolerance) << p.name;
    EXPECT_LT(skimage, 0.9999) << p.name << ": the pair must differ for the comparison to mean anything";
  }
}

}  // namespace
}  // namespace shadelab::compare
