// "No input may crash": the committed base scene, mutated many times with a fixed seed, must
// either load into a consistent Scene or be refused with InputError; nothing else may escape.
// Structure-aware mutations (numbers, keys, array elements of the JSON) reach the deep
// validation; byte mutations of the .glb reach the container and buffer checks. Run under
// ASan/UBSan, this is where an unguarded index would show.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "tests/scene/loader_test_util.h"

namespace shadelab {
namespace {

using namespace test;

const std::string kScenes = std::string(SHADELAB_SOURCE_DIR) + "/tests/data/scenes/";

// Invariants every loaded scene must keep, whatever the input was.
void expectConsistent(const Scene& s) {
  for (const Mesh& m : s.meshes) {
    ASSERT_EQ(m.facetNormalsEye.size(), m.triangles.size());
    ASSERT_TRUE(m.normalsEye.empty() || m.normalsEye.size() == m.positionsEye.size());
    ASSERT_TRUE(m.colors.empty() || m.colors.size() == m.positionsEye.size());
    for (const Triangle& t : m.triangles) {
      ASSERT_LT(t.provoking, 3u);
      for (std::uint32_t v : t.v) ASSERT_LT(v, m.positionsEye.size());
    }
    for (const Polygon& p : m.polygons) {
      ASSERT_GE(p.count, 3u);
      ASSERT_LE(std::size_t(p.first) + p.count, m.polygonVertices.size());
      ASSERT_LE(std::size_t(p.firstTriangle) + p.count - 2, m.triangles.size());
    }
    for (const glm::dvec3& p : m.positionsEye) ASSERT_TRUE(std::isfinite(p.x + p.y + p.z));
  }
  for (const Light& l : s.lights) {
    ASSERT_TRUE(l.spotCutoffDegrees == 180.0 || (l.spotCutoffDegrees >= 0 && l.spotCutoffDegrees <= 90));
    ASSERT_NE(l.attenuation, glm::dvec3(0.0));
  }
}

// Every numeric or string leaf and every object member of the document, as JSON pointers.
void collect(const Json& j, const Json::json_pointer& at, std::vector<Json::json_pointer>& out) {
  out.push_back(at);
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) collect(*it, at / it.key(), out);
  else if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) collect(j[i], at / i, out);
}

TEST(scene_fuzz, MutatedJsonIsLoadedOrRefusedNeverCrashes) {
  const Json base = Json::parse(readFile(kScenes + "base_everything.gltf"));
  std::vector<Json::json_pointer> places;
  collect(base, Json::json_pointer(), places);
  const std::vector<Json> values = {-1,
                                    0,
                                    1,
                                    2,
                                    3,
                                    4,
                                    5,
                                    6,
                                    7,
                                    255,
                                    65536,
                                    4294967295u,
                                    -0.5,
                                    0.5,
                                    1e300,
                                    -1e300,
                                    1e-300,
                                    "x",
                                    "VEC3",
                                    true,
                                    Json::array(),
                                    Json::object(),
                                    Json::array({0, 0, 0}),
                                    nullptr};
  std::mt19937 rng(12345);
  int loaded = 0, refused = 0;
  for (int iter = 0; iter < 600; ++iter) {
    Json doc = base;
    const int edits = 1 + int(rng() % 3);
    for (int e = 0; e < edits; ++e) {
      const Json::json_pointer& p = places[rng() % places.size()];
      if (p.empty() || !doc.contains(p)) continue;
      if (p.back() == "uri") continue;  // keep the data in memory, not on disk
      if (rng() % 4 == 0) {
        doc[p.parent_pointer()].is_object() ? (void)doc[p.parent_pointer()].erase(p.back())
                                            : (void)(doc[p] = nullptr);
      } else {
        doc[p] = values[rng() % values.size()];
      }
    }
    const std::string path = writeText("fuzz_json.gltf", doc.dump());
    try {
      const Scene s = loadScene(path);
      expectConsistent(s);
      ++loaded;
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find(path), std::string::npos) << err.what();
      if (std::getenv("SHADELAB_FUZZ_VERBOSE")) std::fprintf(stderr, "%s\n", err.what());
      ++refused;
    } catch (const std::exception& other) {
      ADD_FAILURE() << "iteration " << iter << ": " << other.what() << "\n" << doc.dump();
    }
    if (HasFatalFailure()) return;
  }
  // The mutations must exercise both outcomes, or the test proves nothing.
  EXPECT_GT(loaded, 20);
  EXPECT_GT(refused, 200);
}

TEST(scene_fuzz, MutatedGlbBytesAreLoadedOrRefusedNeverCrash) {
  const std::string base = readFile(kScenes + "base_everything.glb");
  ASSERT_GT(base.size(), 100u);
  std::mt19937 rng(678);
  int refused = 0;
  for (int iter = 0; iter < 600; ++iter) {
    std::string bytes = base;
    const int edits = 1 + int(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      switch (rng() % 4) {
        case 0: bytes[rng() % bytes.size()] = char(rng() & 0xff); break;
        case 1: bytes.resize(rng() % bytes.size()); break;
        case 2: {  // a digit in the JSON chunk: keeps it valid JSON more often than not
          const std::size_t at = rng() % bytes.size();
          if (std::isdigit(static_cast<unsigned char>(bytes[at]))) bytes[at] = char('0' + rng() % 10);
          break;
        }
        default: {  // overwrite a 32-bit word of the binary chunk with a large value
          if (bytes.size() > 8) {
            const std::size_t at = (bytes.size() - 4) - rng() % std::min<std::size_t>(bytes.size() - 4, 400);
            const std::uint32_t v = rng();
            std::memcpy(bytes.data() + at, &v, 4);
          }
        }
      }
      if (bytes.empty()) bytes = "g";
    }
    const std::string path = writeText("fuzz_bytes.glb", bytes);
    try {
      const Scene s = loadScene(path);
      expectConsistent(s);
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find(path), std::string::npos) << err.what();
      ++refused;
    } catch (const std::exception& other) {
      ADD_FAILURE() << "iteration " << iter << ": " << other.what();
    }
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(refused, 100);
}

}  // namespace
}  // namespace shadelab
