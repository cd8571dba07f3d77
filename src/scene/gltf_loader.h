// Loads a .gltf or .glb scene (SCENE_FORMAT.md, sections 1 to 5) into the render-ready Scene.
//
// The loader is the only code that sees tinygltf. It validates everything the contract says
// can break (see validate_* in gltf_loader.cpp) and throws InputError with the file, the JSON
// path and what to fix; it never crashes on any input, and writes nothing.
//
// It resolves: node hierarchy (matrix or TRS), the camera (by node name, else the first
// depth-first, else a framing default camera), eye-space lights (KHR_lights_punctual with or
// without the extension, area lights), materials with all defaults, primitives of modes 4, 5
// and 6 with every accessor type the contract lists (interleaved, sparse), polygons, exact
// surfaces, and the root scene state; then the feature mask.
#pragma once

#include <string>

#include "scene/scene.h"

namespace shadelab {

struct LoadOptions {
  std::string cameraName;  // "" = the first camera depth-first over the default scene
  Viewport viewport;       // the image size, for the aspect-ratio check and the default camera
};

Scene loadScene(const std::string& path, const LoadOptions& options = {});

}  // namespace shadelab
