// What the verify tests share: their scenes (the gallery by name, tests/data/verify by
// "data:NAME", any file by its absolute path) loaded at kSize x kSize, the options of a
// verdict for a method, and the rasterizer's image of a scene with an optional request switch.
#pragma once

#include <functional>
#include <string>

#include "src/analysis/verify/verify.h"
#include "src/core/scene/gltf_loader.h"

namespace shadelab::verify::testing {

inline constexpr int kSize = 128;

inline std::string sceneFile(const std::string& name) {
  if (!name.empty() && name[0] == '/') return name;
  if (name.rfind("data:", 0) == 0)
    return std::string(SHADELAB_TEST_DATA) + "/verify/" + name.substr(5) + ".gltf";
  return std::string(SHADELAB_SOURCE_DIR) + "/scenes/" + name + ".gltf";
}

inline Scene load(const std::string& name, const std::function<void(SceneState&)>& adjust = {}) {
  LoadOptions o;
  o.viewport = {kSize, kSize};
  o.adjustState = adjust;
  return loadScene(sceneFile(name), o);
}

inline SceneReloader reloaderFor(const std::string& name) {
  return [name](const std::function<void(SceneState&)>& adjust) { return load(name, adjust); };
}

inline VerifyOptions optionsFor(render::Method method) {
  VerifyOptions o;
  o.envelope.method = method;
  o.envelope.viewport = {kSize, kSize};
  return o;
}

inline Image renderWith(const Scene& scene, render::Method method,
                        const std::function<void(render::Request&)>& change = {}) {
  render::Request r;
  r.method = method;
  r.viewport = {kSize, kSize};
  r.progress = false;
  if (change) change(r);
  return render::render(scene, r).color;
}

}  // namespace shadelab::verify::testing
