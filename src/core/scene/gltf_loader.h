// Loads a .gltf or .glb scene (docs/SCENE_FORMAT.md, sections 1 to 5) into the render-ready Scene;
// or, by the extension (.obj, .ply, .stl, .off, any case), a user's mesh through mesh_import.h,
// with the camera, lights, material and scene state of LoadOptions::sceneStatePath or the
// defaults of docs/MESH_INPUT.md.
//
// The loader is the only code that sees glTF. It validates everything the contract says can
// break and throws InputError with the file, the JSON path and what to fix; it never crashes
// on any input, and writes nothing. It works in three steps:
//   1. the JSON alone (gltf_json.h path-aware reads): structure, types, index ranges, every
//      byte range against the declared buffer lengths (gltf_accessor.h), the extension objects
//      with their defaults (gltf_fixed_function.h);
//   2. the buffer bytes, each decoded once: the loader reads the GLB BIN chunk and decodes
//      base64 data URIs itself (a data URI is cut out of the JSON text before it is parsed, so
//      the parser never reads it character by character), and tinygltf reads the document
//      with those buffers handed to it in memory, reading external .bin files and judging the
//      rest of the file as it always has; when the loader's decoding would differ from
//      tinygltf's or tinygltf refuses, tinygltf loads the original file, for its own verdict
//      and message. Images are not decoded;
//   3. the data: accessors decoded and checked (finite, indices in range, polygons planar and
//      convex: gltf_polygon.h), then everything flattened into eye space.
//
// It resolves: node hierarchy (matrix or TRS), the camera (by node name, else the first
// depth-first, else a framing default camera), eye-space lights (KHR_lights_punctual with or
// without the extension, area lights), materials with all defaults, primitives of modes 4, 5
// and 6 with every accessor type the contract lists (interleaved, sparse), polygons, exact
// surfaces, and the root scene state; then the feature mask. Nodes whose world transform
// mirrors (negative determinant) have their triangles rewound so front faces stay
// counter-clockwise, as glTF prescribes.
//
// What it does not do: textures, animation, skins, morph targets (ignored with a warning where
// the file has them), KHR_mesh_quantization, Draco, meshopt (refused when required).
//
// The steps live by concept, one file each (gltf_loader_state.h lists them): the bytes
// (gltf_container.cpp), the JSON alone (gltf_validate.cpp), the accessors (gltf_decode.cpp),
// eye space (gltf_assemble.cpp), the mesh-file path (mesh_scene.cpp); gltf_loader.cpp orders
// them.
#pragma once

#include <functional>
#include <string>

#include "src/core/scene/scene.h"

namespace shadelab {

struct LoadOptions {
  std::string cameraName;  // "" = the first camera depth-first over the default scene
  Viewport viewport;       // the image size, for the aspect-ratio check and the default camera
  // When set, called with the file's scene state (§5) before anything uses it: the scene
  // loads as if its extension said what this leaves there (verify renders its catalogue of
  // wrong behaviours this way: provokingVertex, normalize).
  std::function<void(SceneState&)> adjustState;
  // A .gltf or .glb whose camera (by cameraName, else the first), lights, area lights and root
  // scene state replace the input's, and whose first material a mesh file's meshes take; its
  // own meshes are ignored (docs/MESH_INPUT.md, "--scene-state"). "" = none.
  std::string sceneStatePath{};
};

Scene loadScene(const std::string& path, const LoadOptions& options = {});

}  // namespace shadelab
