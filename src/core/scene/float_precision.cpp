#include "src/core/scene/float_precision.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace shadelab {

ScenePrecision floatPrecisionOf(const Scene& scene, const Viewport& viewport, bool perVertex) {
  ScenePrecision out;
  const glm::dmat4 worldFromEye = scene.camera.worldFromEye;
  const glm::dmat4 eyeFromWorld = glm::inverse(worldFromEye);
  const glm::dmat4 clipFromEye = scene.camera.clipFromEye(viewport);
  out.vertices.resize(scene.meshes.size());
  for (std::size_t mi = 0; mi < scene.meshes.size(); ++mi) {
    const Mesh& m = scene.meshes[mi];
    const glm::dmat4 modelFromEye = glm::inverse(m.eyeFromModel);
    const glm::dmat4 worldFromModel = worldFromEye * m.eyeFromModel;
    std::vector<FloatVertexError>& errors = out.vertices[mi];
    errors.resize(m.positionsEye.size());
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, errors.size(), 4096),
        [&](const tbb::blocked_range<std::size_t>& r) {
          for (std::size_t v = r.begin(); v != r.end(); ++v) {
            // The model-space position the file holds (float), recovered.
            const glm::dvec3 pModel(glm::vec3(modelFromEye * glm::dvec4(m.positionsEye[v], 1.0)));
            errors[v] = floatVertexError(eyeFromWorld, worldFromModel, pModel, clipFromEye, viewport);
          }
        });
    for (std::size_t v = 0; v < errors.size(); ++v) {
      out.maxEyeUnits = std::max(out.maxEyeUnits, errors[v].eyeUnits);
      if (std::isfinite(errors[v].windowPx) && errors[v].windowPx > out.maxWindowPx) {
        out.maxWindowPx = errors[v].windowPx;
        out.worstMesh = int(mi);
        out.worstVertex = v;
      }
    }
    if (!perVertex) std::vector<FloatVertexError>().swap(errors);
  }
  if (out.worstMesh >= 0) {
    const glm::dvec3 pEye = scene.meshes[std::size_t(out.worstMesh)].positionsEye[out.worstVertex];
    out.worstEyeDistance = glm::length(pEye);
    out.worstWorldDistance = glm::length(glm::dvec3(worldFromEye * glm::dvec4(pEye, 1.0)));
  }
  auto light = [&](const glm::dvec4& positionEye) {
    const double e = positionEye.w != 0.0 ? floatLightError(eyeFromWorld, worldFromEye * positionEye) : 0.0;
    out.lightEyeUnits.push_back(e);
    out.maxLightEyeUnits = std::max(out.maxLightEyeUnits, e);
  };
  for (const Light& l : scene.lights) light(l.positionEye);
  for (const AreaLight& a : scene.areaLights)
    for (const Light& l : a.emulation()) light(l.positionEye);
  return out;
}

}  // namespace shadelab
