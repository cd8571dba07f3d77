// A tiny glTF writer for the loader tests: accumulates one binary buffer, buffer views,
// accessors, meshes and nodes in a JSON document, and writes it as .gltf (base64 data URI) or
// .glb. Tests state the scene they mean in a few lines and then check what the loader made.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/base64.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace shadelab::test {

using Json = nlohmann::json;

// Writes `text` as file `name` in the scene tests' folder (one per process, shared by the
// tests, so a .gltf and the files it names can be written one after the other).
inline std::string writeText(const std::string& name, const std::string& text) {
  return writeFile(tempDir("scene-tests") / name, text);
}

class GltfBuilder {
 public:
  Json doc = {{"asset", {{"version", "2.0"}}}};

  // Appends raw bytes (4-aligned) and a view on them; returns the view index.
  int addView(const void* data, std::size_t bytes, std::size_t stride = 0) {
    while (bin_.size() % 4) bin_.push_back(0);
    const std::size_t offset = bin_.size();
    bin_.resize(offset + bytes);
    std::memcpy(bin_.data() + offset, data, bytes);
    Json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
    if (stride) v["byteStride"] = stride;
    doc["bufferViews"].push_back(v);
    return int(doc["bufferViews"].size() - 1);
  }
  int addAccessor(int view, int componentType, std::size_t count, const char* type, bool normalized = false,
                  std::size_t byteOffset = 0) {
    Json a = {{"componentType", componentType}, {"count", count}, {"type", type}};
    if (view >= 0) a["bufferView"] = view;
    if (normalized) a["normalized"] = true;
    if (byteOffset) a["byteOffset"] = byteOffset;
    doc["accessors"].push_back(a);
    return int(doc["accessors"].size() - 1);
  }
  template <typename T>
  int addData(const std::vector<T>& values, int componentType, const char* type, std::size_t components,
              bool normalized = false) {
    const int view = addView(values.data(), values.size() * sizeof(T));
    return addAccessor(view, componentType, values.size() / components, type, normalized);
  }
  int addVec3(const std::vector<float>& v) { return addData(v, 5126, "VEC3", 3); }
  int addVec4(const std::vector<float>& v) { return addData(v, 5126, "VEC4", 4); }
  int addIndices(const std::vector<std::uint16_t>& v) { return addData(v, 5123, "SCALAR", 1); }
  int addIndices32(const std::vector<std::uint32_t>& v) { return addData(v, 5125, "SCALAR", 1); }
  int addIndices8(const std::vector<std::uint8_t>& v) { return addData(v, 5121, "SCALAR", 1); }

  int addMesh(const Json& primitives, const std::string& name = "") {
    Json m = {{"primitives", primitives}};
    if (!name.empty()) m["name"] = name;
    doc["meshes"].push_back(m);
    return int(doc["meshes"].size() - 1);
  }
  // A node; root nodes are listed in scenes[0].
  int addNode(const Json& node, bool isRoot = true) {
    doc["nodes"].push_back(node);
    const int i = int(doc["nodes"].size() - 1);
    if (isRoot) {
      doc["scene"] = 0;
      doc["scenes"][0]["nodes"].push_back(i);
    }
    return i;
  }
  int addCamera(const Json& camera) {
    doc["cameras"].push_back(camera);
    return int(doc["cameras"].size() - 1);
  }
  int addMaterial(const Json& material) {
    doc["materials"].push_back(material);
    return int(doc["materials"].size() - 1);
  }
  int addLight(const Json& light) {
    doc["extensions"]["KHR_lights_punctual"]["lights"].push_back(light);
    return int(doc["extensions"]["KHR_lights_punctual"]["lights"].size() - 1);
  }
  Json& rootExtension() { return doc["extensions"]["SHADELAB_fixed_function"]; }

  // A unit right triangle in the z = 0 plane facing +Z; returns the primitive JSON.
  Json triangle() { return {{"attributes", {{"POSITION", addVec3({0, 0, 0, 1, 0, 0, 0, 1, 0})}}}}; }

  std::string gltfText() const {
    Json d = doc;
    if (!bin_.empty())
      d["buffers"] = Json::array({{{"byteLength", bin_.size()},
                                   {"uri", "data:application/octet-stream;base64," + base64Encode(bin_)}}});
    return d.dump(1);
  }
  std::string write(const std::string& name) const { return writeText(name, gltfText()); }

  std::string writeGlb(const std::string& name) const {
    Json d = doc;
    std::vector<unsigned char> bin = bin_;
    while (bin.size() % 4) bin.push_back(0);
    if (!bin.empty()) d["buffers"] = Json::array({{{"byteLength", bin_.size()}}});
    std::string json = d.dump();
    while (json.size() % 4) json += ' ';
    std::vector<unsigned char> out;
    auto u32 = [&](std::uint32_t v) {
      for (int i = 0; i < 4; ++i) out.push_back((v >> (8 * i)) & 0xff);
    };
    const std::uint32_t total =
        12 + 8 + std::uint32_t(json.size()) + (bin.empty() ? 0 : 8 + std::uint32_t(bin.size()));
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    u32(2);
    u32(total);
    u32(std::uint32_t(json.size()));
    u32(0x4E4F534A);
    out.insert(out.end(), json.begin(), json.end());
    if (!bin.empty()) {
      u32(std::uint32_t(bin.size()));
      u32(0x004E4942);
      out.insert(out.end(), bin.begin(), bin.end());
    }
    return writeText(name, std::string(out.begin(), out.end()));
  }

 private:
  std::vector<unsigned char> bin_;
};

}  // namespace shadelab::test
