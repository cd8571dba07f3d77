// A small builder of glTF 2.0 JSON for generated scenes (docs/SCENE_FORMAT.md).
//
// It appends typed arrays to one binary buffer (each in its own 4-byte aligned buffer view),
// creates the accessors that describe them (POSITION accessors carry the exact float32
// min/max the glTF rules require) and collects meshes, materials, nodes, cameras and
// KHR_lights_punctual lights. finish() embeds the buffer as a base64 data URI, so a scene is
// one self-contained .gltf file; finishParts() gives the JSON and the buffer bytes apart, and
// encodeGlb() packs them as a binary glTF (glTF 2.0, "GLB File Format").
//
// What it does not do: decide anything about a scene (that is scenes.h), write files (the
// caller writes the bytes atomically), sparse or interleaved accessors, textures.
#pragma once

#include <cstdint>
#include <optional>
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
// The inverse of base64Encode; nothing when `text` is not padded base64.
std::optional<std::vector<std::uint8_t>> base64Decode(const std::string& text);

// An asset whose single buffer (if any) is given as bytes: buffers[0] has its byteLength and
// no uri, as the BIN chunk of a GLB wants.
struct GltfParts {
  nlohmann::json json;
  std::vector<std::uint8_t> buffer;
};

// A GLB container: the 12-byte header (magic "glTF", version 2, total length), the JSON chunk
// (compact JSON padded with spaces to 4 bytes) and, when `buffer` is not empty, the BIN chunk
// (padded with zeros to 4 bytes). `json` must describe buffers[0] without a uri.
std::vector<std::uint8_t> encodeGlb(const nlohmann::json& json, const std::vector<std::uint8_t>& buffer);

// The parts of an asset as finish() returns it (at most one buffer, an embedded base64 data
// URI): the JSON without the uri, and the decoded bytes. SHADELAB_CHECKs that shape.
GltfParts splitEmbeddedBuffer(nlohmann::json gltf);

class GltfWriter {
 public:
  explicit GltfWriter(std::string generator);

  // Vertex attributes (buffer view target ARRAY_BUFFER). Values are stored as float32; the
  // double inputs are rounded once, here.
  int addPositions(const std::vector<glm::dvec3>& positions);  // with min/max
  int addNormals(const std::vector<glm::dvec3>& normals);
  int addColors(const std::vector<glm::dvec3>& colors);  // COLOR_0, VEC3 float
  int addColors(const std::vector<glm::dvec4>& colors);  // COLOR_0, VEC4 float (RGBA)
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

  // The complete asset, its buffer embedded as a data URI. The writer is left empty.
  nlohmann::json finish();
  // The complete asset with its buffer apart (for a GLB). The writer is left empty.
  GltfParts finishParts();

 private:
  int addBufferView(const void* data, std::size_t byteLength, int target);
  int addVec3Floats(const std::vector<glm::dvec3>& values, int target, bool minMax);
  nlohmann::json assemble() const;  // everything but buffers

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
