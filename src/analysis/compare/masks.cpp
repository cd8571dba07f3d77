#include "src/analysis/compare/masks.h"

#include <filesystem>

#include "src/core/util/error.h"

namespace shadelab::compare {

namespace fs = std::filesystem;

std::string aovSidePath(const std::string& imagePath) {
  const fs::path p(imagePath);
  return (p.parent_path() / (p.stem().string() + ".aov.exr")).string();
}

std::optional<MaskKind> parseMaskKind(const std::string& text) {
  if (text == "silhouette") return MaskKind::Silhouette;
  if (text == "interior") return MaskKind::Interior;
  if (text == "edges") return MaskKind::Edges;
  return std::nullopt;
}

PixelMask maskFromImage(const Image& image, int width, int height, const std::string& file) {
  if (image.width() != width || image.height() != height)
    throw InputError(file, "--mask",
                     "the mask is " + std::to_string(image.width()) + "x" + std::to_string(image.height()) +
                         " but the images are " + std::to_string(width) + "x" + std::to_string(height) +
                         "; give a mask of the images' size");
  PixelMask m{width, height, std::vector<std::uint8_t>(std::size_t(width) * std::size_t(height))};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      m.include[std::size_t(y) * std::size_t(width) + std::size_t(x)] = image.at(x, y, 0) > 0.5f;
  return m;
}

namespace {

int requireChannel(const Image& aov, const std::string& file, const std::string& name) {
  const int c = aov.channelIndex(name);
  if (c < 0)
    throw InputError(
        file, "--mask",
        "the AOV file has no '" + name + "' channel; render both images with --aov coverage,primid");
  return c;
}

// 1 where the primid differs from a 4-neighbour.
std::vector<std::uint8_t> primidEdges(const Image& aov, int c) {
  const int w = aov.width(), h = aov.height();
  std::vector<std::uint8_t> e(std::size_t(w) * std::size_t(h), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float id = aov.at(x, y, c);
      const bool edge = (x > 0 && aov.at(x - 1, y, c) != id) || (x + 1 < w && aov.at(x + 1, y, c) != id) ||
                        (y > 0 && aov.at(x, y - 1, c) != id) || (y + 1 < h && aov.at(x, y + 1, c) != id);
      e[std::size_t(y) * std::size_t(w) + std::size_t(x)] = edge;
    }
  return e;
}

}  // namespace

PixelMask maskFromAovs(MaskKind kind, const Image& refAov, const std::string& refAovFile,
                       const Image& testAov, const std::string& testAovFile) {
  if (refAov.width() != testAov.width() || refAov.height() != testAov.height())
    throw InputError(testAovFile, "--mask",
                     "the AOV files differ in size (" + refAovFile + " is " + std::to_string(refAov.width()) +
                         "x" + std::to_string(refAov.height()) + "); render both images at the same --size");
  const int w = refAov.width(), h = refAov.height();
  const int covR = requireChannel(refAov, refAovFile, "coverage");
  const int covT = requireChannel(testAov, testAovFile, "coverage");
  const int idR = requireChannel(refAov, refAovFile, "primid");
  const int idT = requireChannel(testAov, testAovFile, "primid");
  PixelMask m{w, h, std::vector<std::uint8_t>(std::size_t(w) * std::size_t(h), 0)};
  auto at = [w](int x, int y) { return std::size_t(y) * std::size_t(w) + std::size_t(x); };
  if (kind == MaskKind::Silhouette) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float a = refAov.at(x, y, covR), b = testAov.at(x, y, covT);
        m.include[at(x, y)] = a != b || (a > 0 && a < 1) || (b > 0 && b < 1);
      }
    return m;
  }
  std::vector<std::uint8_t> edges = primidEdges(refAov, idR);
  const std::vector<std::uint8_t> edgesT = primidEdges(testAov, idT);
  for (std::size_t i = 0; i < edges.size(); ++i) edges[i] = edges[i] || edgesT[i];
  if (kind == MaskKind::Edges) {
    m.include = std::move(edges);
    return m;
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (refAov.at(x, y, covR) != 1.0f || testAov.at(x, y, covT) != 1.0f) continue;
      bool nearEdge = false;
      for (int dy = -1; dy <= 1 && !nearEdge; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx >= 0 && yy >= 0 && xx < w && yy < h && edges[at(xx, yy)]) nearEdge = true;
        }
      m.include[at(x, y)] = !nearEdge;
    }
  return m;
}

}  // namespace shadelab::compare
