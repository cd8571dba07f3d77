// The glTF builder on its own: base64, buffer layout, accessor bounds, extension bookkeeping.
#include <cmath>

#include <gtest/gtest.h>

#include "src/analysis/generate/gltf_writer.h"
#include "tests/generate/gltf_reader.h"

namespace shadelab {
namespace {

using generate::GltfWriter;
using test::Json;

std::vector<std::uint8_t> bytes(const std::string& s) {
  return {s.begin(), s.end()};
}

TEST(GenerateWriter, Base64MatchesRfc4648Vectors) {
  EXPECT_EQ(generate::base64Encode(bytes("")), "");
  EXPECT_EQ(generate::base64Encode(bytes("f")), "Zg==");
  EXPECT_EQ(generate::base64Encode(bytes("fo")), "Zm8=");
  EXPECT_EQ(generate::base64Encode(bytes("foo")), "Zm9v");
  EXPECT_EQ(generate::base64Encode(bytes("foob")), "Zm9vYg==");
  EXPECT_EQ(generate::base64Encode(bytes("fooba")), "Zm9vYmE=");
  EXPECT_EQ(generate::base64Encode(bytes("foobar")), "Zm9vYmFy");
  const std::vector<std::uint8_t> all = [] {
    std::vector<std::uint8_t> v;
    for (int i = 0; i < 256; ++i) v.push_back(std::uint8_t(i));
    return v;
  }();
  EXPECT_EQ(test::base64Decode(generate::base64Encode(all)), all);
}

TEST(GenerateWriter, AccessorsViewsAndBounds) {
  GltfWriter w("test");
  // 0.1 is not a float: the bounds must be the stored float's value, not the double's.
  const int pos = w.addPositions({{0.1, -2.0, 3.0}, {-0.5, 7.25, 1.0 / 3.0}});
  const int idx = w.addIndices({0, 1, 0});
  const int counts = w.addScalarUints({3});
  const int mesh =
      w.addMesh({{"primitives", Json::array({{{"attributes", {{"POSITION", pos}}}, {"indices", idx}}})}});
  w.addNode({{"mesh", mesh}});
  w.addNode({{"name", "child"}}, false);
  const test::GltfDoc doc(w.finish());
  const Json& j = doc.json;
  EXPECT_EQ(j["asset"]["version"], "2.0");
  EXPECT_EQ(j["scenes"][0]["nodes"], Json::array({0}));
  EXPECT_EQ(j["nodes"].size(), 2u);
  EXPECT_FALSE(j.contains("extensionsUsed")) << "no extension used, none listed";
  EXPECT_EQ(doc.accessor(pos)["min"], Json({double(-0.5f), -2.0, double(float(1.0 / 3.0))}));
  EXPECT_EQ(doc.accessor(pos)["max"], Json({double(0.1f), 7.25, 3.0}));
  EXPECT_EQ(j["bufferViews"][doc.accessor(pos)["bufferView"].get<int>()]["target"], 34962);
  EXPECT_EQ(j["bufferViews"][doc.accessor(idx)["bufferView"].get<int>()]["target"], 34963);
  EXPECT_FALSE(j["bufferViews"][doc.accessor(counts)["bufferView"].get<int>()].contains("target"));
  for (const Json& view : j["bufferViews"]) EXPECT_EQ(view["byteOffset"].get<int>() % 4, 0);
  EXPECT_EQ(doc.uints(idx), (std::vector<std::uint32_t>{0, 1, 0}));
  EXPECT_EQ(doc.uints(counts), std::vector<std::uint32_t>{3});
  EXPECT_EQ(doc.vec3s(pos)[1], glm::dvec3(-0.5, 7.25, double(float(1.0 / 3.0))));
}

TEST(GenerateWriter, ExtensionsAreUsedNeverRequired) {
  GltfWriter w("test");
  w.addLight({{"type", "point"}});
  w.rootFixedFunction()["lighting"] = false;
  const Json j = w.finish();
  EXPECT_EQ(j["extensionsUsed"], Json({"KHR_lights_punctual", "SHADELAB_fixed_function"}));
  EXPECT_FALSE(j.contains("extensionsRequired"));
  EXPECT_EQ(j["extensions"]["KHR_lights_punctual"]["lights"].size(), 1u);
  EXPECT_EQ(j["extensions"]["SHADELAB_fixed_function"]["lighting"], false);
}

TEST(GenerateWriter, Base64DecodeInvertsEncode) {
  for (const char* text : {"", "f", "fo", "foo", "foob", "fooba", "foobar"}) {
    const std::optional<std::vector<std::uint8_t>> back =
        generate::base64Decode(generate::base64Encode(bytes(text)));
    ASSERT_TRUE(back.has_value()) << text;
    EXPECT_EQ(*back, bytes(text));
  }
  for (const char* bad : {"Zg=", "Z===", "Zm9v!A==", "=Zm9"})
    EXPECT_FALSE(generate::base64Decode(bad)) << bad;
}

TEST(GenerateWriter, FinishPartsKeepsTheBufferApart) {
  const auto build = [] {
    GltfWriter w("test");
    const int pos = w.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int col = w.addColors(std::vector<glm::dvec4>{{1, 0, 0, 0.5}, {0, 1, 0, 1}, {0, 0, 1, 1}});
    w.addMesh({{"primitives", Json::array({{{"attributes", {{"POSITION", pos}, {"COLOR_0", col}}}}})}});
    return w;
  };
  GltfWriter a = build(), b = build();
  const generate::GltfParts parts = a.finishParts();
  const Json embedded = b.finish();
  EXPECT_FALSE(parts.json["buffers"][0].contains("uri"));
  EXPECT_EQ(parts.json["accessors"][1]["type"], "VEC4");
  const generate::GltfParts split = generate::splitEmbeddedBuffer(embedded);
  EXPECT_EQ(split.json, parts.json) << "the same JSON but for the uri";
  EXPECT_EQ(split.buffer, parts.buffer);
  // The GLB's BIN chunk is padded to 4 bytes with zeros, its JSON chunk with spaces.
  const std::vector<std::uint8_t> glb = generate::encodeGlb(parts.json, {1, 2, 3, 4, 5});
  EXPECT_EQ(glb.size() % 4, 0u);
  EXPECT_EQ(std::vector<std::uint8_t>(glb.end() - 8, glb.end()),
            (std::vector<std::uint8_t>{1, 2, 3, 4, 5, 0, 0, 0}));
  const std::uint32_t jsonLength = glb[12] | glb[13] << 8 | glb[14] << 16 | std::uint32_t(glb[15]) << 24;
  EXPECT_EQ(glb[20 + jsonLength - 1] == ' ' || glb[20 + jsonLength - 1] == '}', true);
}

}  // namespace
}  // namespace shadelab
