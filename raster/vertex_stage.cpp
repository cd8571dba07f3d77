#include "raster/vertex_stage.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "src/core/util/check.h"

namespace shadelab::raster {

VertexStage::VertexStage(const Scene& scene, const RasterOptions& options)
    : scene_(scene),
      options_(options),
      clipFromEye_(scene.camera.clipFromEye(options.viewport)),
      shader_(scene, /*includeAreaEmulation=*/true) {
  AttributeLayout& l = layout_;
  auto take = [&l](int n) {
    const int at = l.count;
    l.count += n;
    return at;
  };
  const bool phong = options.shading == Shading::Phong;
  if (options.shading == Shading::Gouraud) {
    l.colorFront = take(3);
    if (scene.state.twoSide && scene.state.lighting) l.colorBack = take(3);
  }
  if (!phong && fogEnabled()) l.fog = take(1);
  if (phong || options.aovs.depth) l.pEye = take(3);
  if (phong || options.aovs.normal) l.nEye = take(3);
  if (phong) l.vertexColor = take(3);
  SHADELAB_CHECK_LE(l.count, kMaxAttributes);

  for (const Mesh& mesh : scene.meshes) doubleSided_.push_back(materialOf(scene, mesh).doubleSided);
}

VertexColors VertexStage::colors(std::size_t mesh, const glm::dvec3& pEye, const glm::dvec3& nEye,
                                 const glm::dvec4& vertexColor) const {
  SurfacePoint<double> p{&scene_.meshes[mesh], pEye, nEye, /*frontFacing=*/true, vertexColor};
  VertexColors c;
  c.front = shadeSurfacePoint(shader_, p, FogHere::No).color;
  if (scene_.state.twoSide && scene_.state.lighting) {
    p.frontFacing = false;
    c.back = shadeSurfacePoint(shader_, p, FogHere::No).color;
  } else {
    c.back = c.front;
  }
  return c;
}

ClipVertex VertexStage::vertex(std::size_t mesh, const glm::dvec3& pEye, const glm::dvec3& nEye,
                               const glm::dvec4& vertexColor) const {
  ClipVertex v;
  v.clip = clip(pEye);
  const AttributeLayout& l = layout_;
  auto put3 = [&v](int at, const glm::dvec3& x) {
    v.attr[at] = x.x;
    v.attr[at + 1] = x.y;
    v.attr[at + 2] = x.z;
  };
  if (l.colorFront >= 0) {
    const VertexColors c = colors(mesh, pEye, nEye, vertexColor);
    put3(l.colorFront, c.front);
    if (l.colorBack >= 0) put3(l.colorBack, c.back);
  }
  if (l.fog >= 0) {
    const double c = gl::fogDistance(shader_.fog(), pEye);
    v.attr[l.fog] =
        options_.fogInterpolation == FogInterpolation::Factor ? gl::fogFactor(shader_.fog(), c) : c;
  }
  if (l.pEye >= 0) put3(l.pEye, pEye);
  if (l.nEye >= 0) put3(l.nEye, nEye);
  if (l.vertexColor >= 0) put3(l.vertexColor, unlitColor<double>(scene_, scene_.meshes[mesh], vertexColor));
  return v;
}

void VertexCache::build(const VertexStage& stage, std::size_t mesh) {
  buildPositions(stage, mesh);
  shade(stage, mesh, nullptr);
}

void VertexCache::buildPositions(const VertexStage& stage, std::size_t mesh) {
  const Mesh& m = stage.scene().meshes[mesh];
  stride_ = 0;
  size_ = 0;
  colors_.clear();
  window_.clear();
  if (!m.hasVertexNormals()) return;
  stride_ = 4 + std::size_t(stage.layout().count);
  const std::size_t n = m.positionsEye.size();
  size_ = n;
  if (n * stride_ > capacity_) {
    data_.reset(new double[n * stride_]);
    capacity_ = n * stride_;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v) {
                        const glm::dvec4 c = stage.clip(m.positionsEye[v]);
                        double* d = &data_[v * stride_];
                        d[0] = c.x;
                        d[1] = c.y;
                        d[2] = c.z;
                        d[3] = c.w;
                      }
                    });
}

void VertexCache::shade(const VertexStage& stage, std::size_t mesh,
                        const std::vector<unsigned char>* needed) {
  if (empty()) return;
  const Mesh& m = stage.scene().meshes[mesh];
  SHADELAB_CHECK(!needed || needed->size() == size_);
  const bool flat = stage.shading() == Shading::Flat;
  if (flat) colors_.resize(size_);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, size_, 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v) {
                        if (needed && !(*needed)[v]) continue;
                        const glm::dvec4 color = vertexColorOf(m, std::uint32_t(v));
                        const ClipVertex c = stage.vertex(mesh, m.positionsEye[v], m.normalsEye[v], color);
                        double* d = &data_[v * stride_];
                        for (std::size_t i = 4; i < stride_; ++i) d[i] = c.attr[i - 4];
                        if (flat) colors_[v] = stage.colors(mesh, m.positionsEye[v], m.normalsEye[v], color);
                      }
                    });
}

}  // namespace shadelab::raster
