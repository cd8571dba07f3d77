#include "scene/gltf_loader.h"

#include "util/error.h"

namespace shadelab {

Scene loadScene(const std::string& path, const LoadOptions&) {
  throw InputError(path, "", "the loader is not built yet");
}

}  // namespace shadelab
