// The tracer's film (film.h): the box filter over a pixel's primary samples.
#include "tracer/film.h"

#include <algorithm>

#include "src/core/camera/camera.h"

namespace shadelab::tracer {

double windowDepthOf(const glm::dmat4& clipFromEye, const Viewport& vp, const glm::dvec3& pEye) {
  const glm::dvec4 clip = clipFromEye * glm::dvec4(pEye, 1.0);
  return std::clamp(windowFromNdc(glm::dvec3(clip) / clip.w, vp).z, 0.0, 1.0);
}

Film::Film(const Scene& scene, const TraceOptions& o)
    : layout_(o.aovs),
      viewport_(o.viewport),
      spp_(int(samplePattern(o.spp).size())),
      background_(scene.state.background),
      clipFromEye_(scene.camera.clipFromEye(o.viewport)),
      colorDouble_(o.colorDouble) {
  const int W = viewport_.width, H = viewport_.height;
  out_.color = Image::rgb(W, H);
  if (o.aovs.any()) out_.aovs = Image(W, H, o.aovs.channelNames());
  if (colorDouble_) colorDouble_->assign(std::size_t(W) * H, glm::dvec3(0.0));
}

void Film::addPixel(int x, int glRow, const SurfaceSample* hits, const std::uint8_t* isHit,
                    const ShadeResult* shaded) {
  const bool aovs = !out_.aovs.empty();
  glm::dvec3 colorSum(0.0);
  PixelAovSums sums;
  double windowDepthSum = 0.0;
  for (int s = 0; s < spp_; ++s) {
    if (!isHit[s]) {
      colorSum += background_;
      windowDepthSum += 1.0;  // the cleared depth
      continue;
    }
    colorSum += shaded[s].color;
    if (!aovs) continue;
    sums.normalSum += shaded[s].normalUsed;
    if (layout_.depth >= 0) sums.eyeDistanceSum += glm::length(hits[s].pEye);
    if (layout_.windowDepth >= 0) windowDepthSum += windowDepthOf(clipFromEye_, viewport_, hits[s].pEye);
    if (sums.hits == 0) sums.firstPrimid = hits[s].sceneTriangle;
    ++sums.hits;
  }
  const int fileRow = fileRowFromGlRow(glRow, viewport_.height);
  float* c = out_.color.pixel(x, fileRow);
  const glm::dvec3 mean = colorSum / double(spp_);
  c[0] = float(mean.x);
  c[1] = float(mean.y);
  c[2] = float(mean.z);
  if (colorDouble_)
    (*colorDouble_)[std::size_t(fileRow) * std::size_t(viewport_.width) + std::size_t(x)] = mean;
  if (!aovs) return;
  sums.coverage = double(sums.hits) / double(spp_);
  sums.windowDepth = windowDepthSum / double(spp_);
  writePixelAovs(layout_, sums, out_.aovs.pixel(x, fileRow));
}

RenderOutput Film::takeOutput() {
  return std::move(out_);
}

}  // namespace shadelab::tracer
