// A human-readable summary of a render-ready scene, as `shadelab inspect` prints it: counts,
// camera, eye-space lights, materials, state, feature mask and the loader's warnings.
#pragma once

#include <string>

#include "src/core/scene/scene.h"

namespace shadelab {

std::string describeScene(const Scene& scene, const Viewport& viewport);

}  // namespace shadelab
