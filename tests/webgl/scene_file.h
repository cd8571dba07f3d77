// A render-ready Scene built in code (the oracle scenes, tests/oracle/oracle_scenes.h) written
// as a scene file (docs/SCENE_FORMAT.md), so that `shadelab verify` can read it and the
// draw-list exporter draws exactly what verify judges.
//
// The scene is in eye space, so the file puts the camera at the world origin with no
// rotation (world space = eye space) and every mesh on its own root node with no transform,
// in the scene's order (drawing order decides depth ties). Per mesh: positions, vertex normals
// where it has them, vertex colours, the triangles as TRIANGLES with each one's corners
// rotated so that its provoking vertex comes last (the format's default provoking vertex),
// or its polygons through the polygons extension. Materials carry both faces in the
// extension. Lights become nodes: a point light at its position, a spot or directional light
// rotated so its -Z (spot) or +Z (directional) axis is the GL direction. The scene state goes
// to the root extension.
//
// Colour material: the plain-glTF rule (Mesh::vertexColorDrivesMaterial) is written as a
// plain glTF material when the material is one (ambient = diffuse, no specular, same faces);
// otherwise, when every mesh with vertex colours follows the rule and the scene has no
// colour material of its own, as the scene's colorMaterial (front and back, ambient and
// diffuse), which lights those meshes the same.
//
// What it does not write (throws std::invalid_argument instead): area lights, exact surfaces,
// meshes with a non-identity eyeFromModel, a default camera, a colour-material combination
// neither form above can express. Vertex data is rounded to float; sceneDifference() says
// whether the file, loaded back, still is the scene.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "src/core/scene/scene.h"

namespace shadelab::webgl {

// The scene as a self-contained .gltf (its buffer embedded as a data URI).
nlohmann::json sceneAsGltf(const Scene& scene, const std::string& generator);

// "" when `loaded` (the file read back) draws as `original` does: same meshes, triangles in
// drawing order, positions, normals and colours within float rounding, the same resolved
// materials and colour-material decisions, lights, camera and state; else the first difference.
std::string sceneDifference(const Scene& original, const Scene& loaded, const Viewport& viewport);

}  // namespace shadelab::webgl
