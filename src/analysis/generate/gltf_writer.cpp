#include "src/analysis/generate/gltf_writer.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "src/core/util/check.h"

namespace shadelab::generate {

namespace {
// glTF enumerations used here.
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kNoTarget = 0;
constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;
}  // namespace

std::string base64Encode(const std::vector<std::uint8_t>& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t n =
        (std::uint32_t(bytes[i]) << 16) | (std::uint32_t(bytes[i + 1]) << 8) | std::uint32_t(bytes[i + 2]);
    out += alphabet[(n >> 18) & 63];
    out += alphabet[(n >> 12) & 63];
    out += alphabet[(n >> 6) & 63];
    out += alphabet[n & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    std::uint32_t n = std::uint32_t(bytes[i]) << 16;
    if (rest == 2) n |= std::uint32_t(bytes[i + 1]) << 8;
    out += alphabet[(n >> 18) & 63];
    out += alphabet[(n >> 12) & 63];
    out += rest == 2 ? alphabet[(n >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::optional<std::vector<std::uint8_t>> base64Decode(const std::string& text) {
  if (text.size() % 4 != 0) return std::nullopt;
  const auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::vector<std::uint8_t> out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    const bool last = i + 4 == text.size();
    const int pad = last ? (text[i + 3] == '=') + (text[i + 2] == '=') : 0;
    if (pad == 1 && text[i + 2] == '=') return std::nullopt;  // "x=y=" is not padding
    std::uint32_t n = 0;
    for (int k = 0; k < 4; ++k) {
      const int v = k >= 4 - pad ? 0 : value(text[i + k]);
      if (v < 0) return std::nullopt;
      n = (n << 6) | std::uint32_t(v);
    }
    out.push_back(std::uint8_t(n >> 16));
    if (pad < 2) out.push_back(std::uint8_t(n >> 8));
    if (pad < 1) out.push_back(std::uint8_t(n));
  }
  return out;
}

namespace {
void appendUint32(std::vector<std::uint8_t>& out, std::uint32_t v) {  // little-endian, as GLB is
  for (int k = 0; k < 4; ++k) out.push_back(std::uint8_t(v >> (8 * k)));
}
}  // namespace

std::vector<std::uint8_t> encodeGlb(const nlohmann::json& json, const std::vector<std::uint8_t>& buffer) {
  std::string text = json.dump();
  while (text.size() % 4 != 0) text += ' ';
  std::vector<std::uint8_t> bin = buffer;
  while (bin.size() % 4 != 0) bin.push_back(0);
  const std::size_t total = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size());
  SHADELAB_CHECK(total < (std::size_t(1) << 32));
  std::vector<std::uint8_t> out;
  out.reserve(total);
  out.insert(out.end(), {'g', 'l', 'T', 'F'});
  appendUint32(out, 2);
  appendUint32(out, std::uint32_t(total));
  appendUint32(out, std::uint32_t(text.size()));
  out.insert(out.end(), {'J', 'S', 'O', 'N'});
  out.insert(out.end(), text.begin(), text.end());
  if (!bin.empty()) {
    appendUint32(out, std::uint32_t(bin.size()));
    out.insert(out.end(), {'B', 'I', 'N', 0});
    out.insert(out.end(), bin.begin(), bin.end());
  }
  SHADELAB_CHECK_EQ(out.size(), total);
  return out;
}

GltfParts splitEmbeddedBuffer(nlohmann::json gltf) {
  GltfParts parts;
  if (gltf.contains("buffers")) {
    nlohmann::json& buffers = gltf["buffers"];
    SHADELAB_CHECK_EQ(buffers.size(), std::size_t(1));
    const std::string uri = buffers[0]["uri"].get<std::string>();
    const std::string prefix = "data:application/octet-stream;base64,";
    SHADELAB_CHECK(uri.rfind(prefix, 0) == 0);
    std::optional<std::vector<std::uint8_t>> bytes = base64Decode(uri.substr(prefix.size()));
    SHADELAB_CHECK(bytes.has_value());
    SHADELAB_CHECK_EQ(bytes->size(), buffers[0]["byteLength"].get<std::size_t>());
    buffers[0].erase("uri");
    parts.buffer = std::move(*bytes);
  }
  parts.json = std::move(gltf);
  return parts;
}

nlohmann::json jsonArray(const glm::dvec3& v) {
  return {v.x, v.y, v.z};
}
nlohmann::json jsonArray(const glm::dvec4& v) {
  return {v.x, v.y, v.z, v.w};
}

GltfWriter::GltfWriter(std::string generator) : generator_(std::move(generator)) {}

int GltfWriter::addBufferView(const void* data, std::size_t byteLength, int target) {
  SHADELAB_CHECK(byteLength > 0);
  // Every element type here is 4 bytes wide, so 4-byte alignment of each view satisfies the
  // glTF rule that an accessor's offset be a multiple of its component size.
  while (buffer_.size() % 4 != 0) buffer_.push_back(0);
  const std::size_t offset = buffer_.size();
  buffer_.resize(offset + byteLength);
  std::memcpy(buffer_.data() + offset, data, byteLength);
  nlohmann::json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", byteLength}};
  if (target != kNoTarget) view["target"] = target;
  bufferViews_.push_back(std::move(view));
  return int(bufferViews_.size()) - 1;
}

int GltfWriter::addVec3Floats(const std::vector<glm::dvec3>& values, int target, bool minMax) {
  SHADELAB_CHECK(!values.empty());
  std::vector<float> floats;
  floats.reserve(values.size() * 3);
  for (const glm::dvec3& v : values)
    for (int c = 0; c < 3; ++c) floats.push_back(float(v[c]));
  const int view = addBufferView(floats.data(), floats.size() * sizeof(float), target);
  nlohmann::json accessor = {
      {"bufferView", view}, {"componentType", kFloat}, {"count", values.size()}, {"type", "VEC3"}};
  if (minMax) {
    // The bounds of the stored float32 values, written as the exact doubles of those floats,
    // so a validator comparing them with the buffer finds them equal.
    float lo[3], hi[3];
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::numeric_limits<float>::infinity();
      hi[c] = -std::numeric_limits<float>::infinity();
    }
    for (std::size_t i = 0; i < values.size(); ++i)
      for (int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], floats[i * 3 + c]);
        hi[c] = std::max(hi[c], floats[i * 3 + c]);
      }
    accessor["min"] = {double(lo[0]), double(lo[1]), double(lo[2])};
    accessor["max"] = {double(hi[0]), double(hi[1]), double(hi[2])};
  }
  accessors_.push_back(std::move(accessor));
  return int(accessors_.size()) - 1;
}

int GltfWriter::addPositions(const std::vector<glm::dvec3>& positions) {
  return addVec3Floats(positions, kArrayBuffer, true);
}
int GltfWriter::addNormals(const std::vector<glm::dvec3>& normals) {
  return addVec3Floats(normals, kArrayBuffer, false);
}
int GltfWriter::addColors(const std::vector<glm::dvec3>& colors) {
  return addVec3Floats(colors, kArrayBuffer, false);
}

int GltfWriter::addColors(const std::vector<glm::dvec4>& colors) {
  SHADELAB_CHECK(!colors.empty());
  std::vector<float> floats;
  floats.reserve(colors.size() * 4);
  for (const glm::dvec4& c : colors)
    for (int k = 0; k < 4; ++k) floats.push_back(float(c[k]));
  const int view = addBufferView(floats.data(), floats.size() * sizeof(float), kArrayBuffer);
  accessors_.push_back(
      {{"bufferView", view}, {"componentType", kFloat}, {"count", colors.size()}, {"type", "VEC4"}});
  return int(accessors_.size()) - 1;
}

int GltfWriter::addIndices(const std::vector<std::uint32_t>& indices) {
  SHADELAB_CHECK(!indices.empty());
  const int view = addBufferView(indices.data(), indices.size() * sizeof(std::uint32_t), kElementArrayBuffer);
  accessors_.push_back(
      {{"bufferView", view}, {"componentType", kUnsignedInt}, {"count", indices.size()}, {"type", "SCALAR"}});
  return int(accessors_.size()) - 1;
}

int GltfWriter::addScalarUints(const std::vector<std::uint32_t>& values) {
  SHADELAB_CHECK(!values.empty());
  const int view = addBufferView(values.data(), values.size() * sizeof(std::uint32_t), kNoTarget);
  accessors_.push_back(
      {{"bufferView", view}, {"componentType", kUnsignedInt}, {"count", values.size()}, {"type", "SCALAR"}});
  return int(accessors_.size()) - 1;
}

int GltfWriter::addMaterial(nlohmann::json material) {
  if (material.contains("extensions") && material["extensions"].contains(kFixedFunctionExtension))
    usesFixedFunction_ = true;
  materials_.push_back(std::move(material));
  return int(materials_.size()) - 1;
}

int GltfWriter::addMesh(nlohmann::json mesh) {
  for (const auto& p : mesh["primitives"])
    if (p.contains("extensions") && p["extensions"].contains(kFixedFunctionExtension))
      usesFixedFunction_ = true;
  meshes_.push_back(std::move(mesh));
  return int(meshes_.size()) - 1;
}

int GltfWriter::addCamera(nlohmann::json camera) {
  cameras_.push_back(std::move(camera));
  return int(cameras_.size()) - 1;
}

int GltfWriter::addLight(nlohmann::json light) {
  if (light.contains("extensions") && light["extensions"].contains(kFixedFunctionExtension))
    usesFixedFunction_ = true;
  lights_.push_back(std::move(light));
  return int(lights_.size()) - 1;
}

int GltfWriter::addNode(nlohmann::json node, bool root) {
  if (node.contains("extensions") && node["extensions"].contains(kFixedFunctionExtension))
    usesFixedFunction_ = true;
  nodes_.push_back(std::move(node));
  const int index = int(nodes_.size()) - 1;
  if (root) rootNodes_.push_back(index);
  return index;
}

nlohmann::json& GltfWriter::rootFixedFunction() {
  usesFixedFunction_ = true;
  return fixedFunction_;
}

nlohmann::json GltfWriter::assemble() const {
  nlohmann::json gltf;
  gltf["asset"] = {{"version", "2.0"}, {"generator", generator_}};
  nlohmann::json used = nlohmann::json::array();
  if (!lights_.empty()) used.push_back(kLightsExtension);
  if (usesFixedFunction_) used.push_back(kFixedFunctionExtension);
  // Never extensionsRequired: a plain glTF viewer must still open every shadelab scene.
  if (!used.empty()) gltf["extensionsUsed"] = used;
  nlohmann::json extensions = nlohmann::json::object();
  if (!lights_.empty()) extensions[kLightsExtension] = {{"lights", lights_}};
  if (usesFixedFunction_) extensions[kFixedFunctionExtension] = fixedFunction_;
  if (!extensions.empty()) gltf["extensions"] = extensions;
  gltf["scene"] = 0;
  gltf["scenes"] = nlohmann::json::array({{{"nodes", rootNodes_}}});
  if (!nodes_.empty()) gltf["nodes"] = nodes_;
  if (!cameras_.empty()) gltf["cameras"] = cameras_;
  if (!meshes_.empty()) gltf["meshes"] = meshes_;
  if (!materials_.empty()) gltf["materials"] = materials_;
  if (!accessors_.empty()) gltf["accessors"] = accessors_;
  if (!bufferViews_.empty()) gltf["bufferViews"] = bufferViews_;
  return gltf;
}

nlohmann::json GltfWriter::finish() {
  nlohmann::json gltf = assemble();
  if (!buffer_.empty())
    gltf["buffers"] =
        nlohmann::json::array({{{"byteLength", buffer_.size()},
                                {"uri", "data:application/octet-stream;base64," + base64Encode(buffer_)}}});
  *this = GltfWriter(generator_);
  return gltf;
}

GltfParts GltfWriter::finishParts() {
  GltfParts parts;
  parts.json = assemble();
  if (!buffer_.empty()) parts.json["buffers"] = nlohmann::json::array({{{"byteLength", buffer_.size()}}});
  parts.buffer = std::move(buffer_);
  *this = GltfWriter(generator_);
  return parts;
}

}  // namespace shadelab::generate
