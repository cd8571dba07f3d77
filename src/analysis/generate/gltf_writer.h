// A small builder of glTF 2.0 JSON for generated scenes (docs/SCENE_FORMAT.md).
//
// It appends typed arrays to one binary buffer (each in its own 4-byte aligned buffer view),
// creates the accessors that describe them (POSITION accessors carry the exact float32
// min/max the glTF rules require) and collects meshes, materials, nodes, cameras and
// KHR_lights_punctual lights. finish() embeds the buffer as a base64 data URI, so a scene is
// one self-contained .gltf file.
//
// What it does not do: decide anything about a scene (that is scenes.h), write files (the
// caller writes the JSON atomically), GLB containers, sparse or interleaved accessors, textures.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace shadelab::generate {

// The extension name of docs/SCENE_FORMAT.md, and the KHR one it builds on.
inline constexpr const char* kFixedFunctionExtension = "SHADELAB_fixed_function";
inline constexpr const char* kLightsExtension = "KHR_lights_punctual";

// Base64 (RFC 4648, with padding) of a byte string; used for the data URI.
std::string base64Encode(const std::vector<std::uint8_t>& bytes);

class GltfWriter {
 public:
  explicit GltfWriter(std::string generator);

  // Vertex attributes (buffer view target ARRAY_BUFFER). Values are stored as float32; the
  // double inputs are rounded once, here.
  int addPositions(const std::vector<glm::dvec3>& positions);  // with min/max
  int addNormals(const std::vector<glm::dvec3>& normals);
  int addColors(const std::vector<glm::dvec3>& colors);  // COLOR_0, VEC3 float
  // Triangle indices (UNSIGNED_INT, target ELEMENT_ARRAY_BUFFER).
  int addIndices(const std::vector<std::uint32_t>& indices);
  // A SCALAR UNSIGNED_INT accessor without a buffer view target (the polygons extension).
  int addScalarUints(const std::vector<std::uint32_t>& values);

  int addMaterial(nlohmann::json material);
  int addMesh(nlohmann::json mesh);
  int addCamera(nlohmann::json camera);
  // A KHR_lights_punctual light object; returns its index in the root light list.
  int addLight(nlohmann::json light);
  // A node; `root` puts it in the default scene's node list.
  int addNode(nlohmann::json node, bool root = true);

  // The root SHADELAB_fixed_function object (scene state), created on first use.
  nlohmann::json& rootFixedFunction();

  // The complete asset. The writer is left empty.
  nlohmann::json finish();

 private:
  int addBufferView(const void* data, std::size_t byteLength, int target);
  int addVec3Floats(const std::vector<glm::dvec3>& values, int target, bool minMax);

  std::string generator_;
  std::vector<std::uint8_t> buffer_;
  nlohmann::json bufferViews_ = nlohmann::json::array();
  nlohmann::json accessors_ = nlohmann::json::array();
  nlohmann::json materials_ = nlohmann::json::array();
  nlohmann::json meshes_ = nlohmann::json::array();
  nlohmann::json cameras_ = nlohmann::json::array();
  nlohmann::json lights_ = nlohmann::json::array();
  nlohmann::json nodes_ = nlohmann::json::array();
  nlohmann::json rootNodes_ = nlohmann::json::array();
  nlohmann::json fixedFunction_ = nlohmann::json::object();
  bool usesFixedFunction_ = false;
};

// JSON arrays of GLM vectors, so scene code reads as the format does.
nlohmann::json jsonArray(const glm::dvec3& v);
nlohmann::json jsonArray(const glm::dvec4& v);

}  // namespace shadelab::generate
