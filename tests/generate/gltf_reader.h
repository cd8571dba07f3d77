// Reads generated glTF back for the tests, independently of the code that wrote it: parses
// the JSON text, decodes the base64 data URI and reads accessors through their buffer views.
// Only what the generator emits is supported (tightly packed float VEC3 and uint SCALAR).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/base64.h"

namespace shadelab::test {

using Json = nlohmann::json;

struct GltfDoc {
  Json json;
  std::vector<std::uint8_t> buffer;

  // Through the text form, as a file would be read.
  explicit GltfDoc(const Json& written) : json(Json::parse(written.dump(1))) {
    const std::string uri = json.at("buffers").at(0).at("uri");
    const std::string prefix = "data:application/octet-stream;base64,";
    EXPECT_EQ(uri.substr(0, prefix.size()), prefix);
    buffer = base64Decode(uri.substr(prefix.size()));
    EXPECT_EQ(buffer.size(), json["buffers"][0]["byteLength"].get<std::size_t>());
  }

  const Json& accessor(int index) const { return json.at("accessors").at(index); }

  const std::uint8_t* data(int accessorIndex, std::size_t elementBytes) const {
    const Json& a = accessor(accessorIndex);
    const Json& view = json.at("bufferViews").at(a.at("bufferView").get<int>());
    const std::size_t offset = view.value("byteOffset", 0) + a.value("byteOffset", 0);
    const std::size_t bytes = a.at("count").get<std::size_t>() * elementBytes;
    EXPECT_LE(bytes, view.at("byteLength").get<std::size_t>());
    EXPECT_LE(offset + bytes, buffer.size());
    EXPECT_EQ(offset % 4, 0u);
    return buffer.data() + offset;
  }

  std::vector<glm::dvec3> vec3s(int accessorIndex) const {
    EXPECT_EQ(accessor(accessorIndex)["componentType"], 5126);
    EXPECT_EQ(accessor(accessorIndex)["type"], "VEC3");
    const std::size_t n = accessor(accessorIndex)["count"];
    const std::uint8_t* p = data(accessorIndex, 12);
    std::vector<glm::dvec3> out(n);
    for (std::size_t i = 0; i < n; ++i) {
      float f[3];
      std::memcpy(f, p + 12 * i, 12);
      out[i] = glm::dvec3(f[0], f[1], f[2]);
    }
    return out;
  }

  std::vector<std::uint32_t> uints(int accessorIndex) const {
    EXPECT_EQ(accessor(accessorIndex)["componentType"], 5125);
    EXPECT_EQ(accessor(accessorIndex)["type"], "SCALAR");
    const std::size_t n = accessor(accessorIndex)["count"];
    std::vector<std::uint32_t> out(n);
    if (n > 0) std::memcpy(out.data(), data(accessorIndex, 4), 4 * n);
    return out;
  }

  // The single primitive every generated scene has.
  const Json& primitive() const { return json.at("meshes").at(0).at("primitives").at(0); }
  bool hasAttribute(const std::string& name) const { return primitive()["attributes"].contains(name); }
  std::vector<glm::dvec3> attribute(const std::string& name) const {
    return vec3s(primitive()["attributes"].at(name).get<int>());
  }
  std::vector<std::uint32_t> indices() const { return uints(primitive().at("indices").get<int>()); }
  const Json* nodeNamed(const std::string& name) const {
    for (const Json& n : json.at("nodes"))
      if (n.value("name", "") == name) return &n;
    return nullptr;
  }
  const Json& rootState() const { return json.at("extensions").at("SHADELAB_fixed_function"); }
};

// The world-space direction a node's -Z points to, from its rotation quaternion (x, y, z, w).
inline glm::dvec3 nodeForward(const Json& node) {
  if (!node.contains("rotation")) return {0.0, 0.0, -1.0};
  const Json& r = node["rotation"];
  const double x = r[0], y = r[1], z = r[2], w = r[3];
  // Third column of the rotation matrix, negated.
  const glm::dvec3 zAxis(2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y));
  return -zAxis;
}

inline glm::dvec3 vec3Of(const Json& a) {
  return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
}

}  // namespace shadelab::test
