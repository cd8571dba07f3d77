// The mesh-file path of loadScene (gltf_loader.h), for gltf_loader.cpp: a user's mesh file
// (mesh_import.h) made into a Scene with the camera, lights, material and scene state of
// LoadOptions::sceneStatePath, or the defaults of docs/MESH_INPUT.md.
//
// What this does not do: the GL-limit warnings (loadScene adds them), or the unlit-state
// warning for a state file without lights (loadScene's, shared with the glTF path).
#pragma once

#include <string>

#include "src/core/scene/gltf_loader.h"

namespace shadelab {

Scene loadMeshScene(const std::string& path, const LoadOptions& options);

}  // namespace shadelab
