#include "raster/vertex_stage.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "src/core/util/check.h"

namespace shadelab::raster {

VertexStage::VertexStage(const Scene& scene, const RasterOptions& options)
    : scene_(scene),
      options_(options),
      clipFromEye_(scene.camera.clipFromEye(options.viewport)),
      lighting_(makeLightingParams<double>(scene, /*includeAreaEmulation=*/true)),
      shade_(gl::selectShade<double>(featuresOf(scene).bits)),
      fog_(makeFogParams<double>(scene.state.fog)) {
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

  for (const Mesh& mesh : scene.meshes) {
    MeshShading m;
    ColorMaterialMode mode;
    m.materialPerVertex = colorMaterialApplies(scene.state, mesh, Face::Front, &mode) ||
                          colorMaterialApplies(scene.state, mesh, Face::Back, &mode);
    m.front = resolveMaterial<double>(scene, mesh, Face::Front, glm::dvec4(1.0));
    m.back = resolveMaterial<double>(scene, mesh, Face::Back, glm::dvec4(1.0));
    m.doubleSided = materialOf(scene, mesh).doubleSided;
    meshes_.push_back(m);
  }
}

gl::MaterialParams<double> VertexStage::material(std::size_t mesh, Face face,
                                                 const glm::dvec3& color) const {
  const MeshShading& m = meshes_[mesh];
  if (!m.materialPerVertex) return face == Face::Back ? m.back : m.front;
  return resolveMaterial<double>(scene_, scene_.meshes[mesh], face, glm::dvec4(color, 1.0));
}

VertexColors VertexStage::colors(std::size_t mesh, const glm::dvec3& pEye, const glm::dvec3& nEye,
                                 const glm::dvec4& vertexColor) const {
  VertexColors c;
  if (!scene_.state.lighting) {
    c.front = c.back = unlitColor<double>(scene_, scene_.meshes[mesh], vertexColor);
    return c;
  }
  const glm::dvec3 rgb(vertexColor);
  c.front = shade_(lighting_, material(mesh, Face::Front, rgb), pEye, nEye);
  c.back = scene_.state.twoSide ? shade_(lighting_, material(mesh, Face::Back, rgb), pEye, -nEye)
                                : c.front;
  return c;
}

ClipVertex VertexStage::vertex(std::size_t mesh, const glm::dvec3& pEye, const glm::dvec3& nEye,
                               const glm::dvec4& vertexColor) const {
  ClipVertex v;
  v.clip = clipFromEye_ * glm::dvec4(pEye, 1.0);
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
  if (l.fog >= 0) v.attr[l.fog] = gl::fogDistance(fog_, pEye);
  if (l.pEye >= 0) put3(l.pEye, pEye);
  if (l.nEye >= 0) put3(l.nEye, nEye);
  if (l.vertexColor >= 0) put3(l.vertexColor, unlitColor<double>(scene_, scene_.meshes[mesh], vertexColor));
  return v;
}

void VertexCache::build(const VertexStage& stage, std::size_t mesh) {
  const Mesh& m = stage.scene().meshes[mesh];
  stride_ = 0;
  data_.clear();
  colors_.clear();
  if (!m.hasVertexNormals()) return;
  stride_ = 4 + std::size_t(stage.layout().count);
  const std::size_t n = m.positionsEye.size();
  data_.resize(n * stride_);
  const bool flat = stage.shading() == Shading::Flat;
  if (flat) colors_.resize(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      const glm::dvec4 color = vertexColorOf(m, std::uint32_t(v));
      const ClipVertex c = stage.vertex(mesh, m.positionsEye[v], m.normalsEye[v], color);
      double* d = &data_[v * stride_];
      d[0] = c.clip.x;
      d[1] = c.clip.y;
      d[2] = c.clip.z;
      d[3] = c.clip.w;
      for (std::size_t i = 4; i < stride_; ++i) d[i] = c.attr[i - 4];
      if (flat) colors_[v] = stage.colors(mesh, m.positionsEye[v], m.normalsEye[v], color);
    }
  });
}

}  // namespace shadelab::raster
