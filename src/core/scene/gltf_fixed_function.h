// The SHADELAB_fixed_function extension objects and KHR_lights_punctual, read from the JSON
// into the render-ready types with every default of docs/SCENE_FORMAT.md §3 to §5 applied.
//
// These readers see one JSON object each and know nothing of nodes or eye space: the loader
// (gltf_assemble.cpp) places lights and area lights, and decides which material a primitive uses.
//
// Of the KHR_materials_* extensions it reads only KHR_materials_emissive_strength (a factor on
// a plain material's emission). What this does not do: read textures (the caller warns once),
// the other KHR_materials_* extensions.
#pragma once

#include <string>
#include <vector>

#include "src/core/scene/gltf_json.h"
#include "src/core/scene/scene.h"

namespace shadelab::gltf {

inline constexpr const char* kExtension = "SHADELAB_fixed_function";
inline constexpr const char* kLightsExtension = "KHR_lights_punctual";
inline constexpr const char* kEmissiveStrengthExtension = "KHR_materials_emissive_strength";

// A glTF material resolved for both faces, plus its baseColorFactor (which scales COLOR_0).
struct MaterialInfo {
  Material material;
  glm::dvec4 baseColorFactor{1.0};
  bool usesTextures = false;
};
MaterialInfo readMaterial(const JsonNode& material, std::vector<std::string>& warnings);

// A KHR_lights_punctual light with its GL parameters resolved; position and directions are
// left for the loader to fill in eye space.
struct PunctualLightInfo {
  Light light;
  bool hasRange = false;
};
PunctualLightInfo readPunctualLight(const JsonNode& light, std::vector<std::string>& warnings);

// The area light of a node extension (§4.1); centre, edges and normal left to the loader.
struct AreaLightInfo {
  AreaLight areaLight;
  glm::dvec2 size{1.0};
};
AreaLightInfo readAreaLight(const JsonNode& areaLight, std::vector<std::string>& warnings);

Surface readSurface(const JsonNode& surface, std::vector<std::string>& warnings);

// The root extension (§5); an absent node gives the defaults.
SceneState readSceneState(const JsonNode& ext, std::vector<std::string>& warnings);

}  // namespace shadelab::gltf
