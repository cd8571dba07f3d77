// The corpus as data: its core covers every pair of its axes, its names are unique, valid and
// say what each case sets, it stays a few hundred cases within GL 2.1's limits, every scene
// loads without an error (and, but for the extremes, without a warning), and the same version
// writes the same bytes.
#include <filesystem>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "src/analysis/suite/corpus.h"
#include "src/core/scene/caselist.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/error.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace shadelab::suite {
namespace {

namespace fs = std::filesystem;

const std::vector<CorpusCase>& corpus() {
  static const std::vector<CorpusCase> cases = generateCorpus({});
  return cases;
}

std::vector<std::string> components(const std::string& name) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t dot; (dot = name.find('.', start)) != std::string::npos; start = dot + 1)
    parts.push_back(name.substr(start, dot - start));
  parts.push_back(name.substr(start));
  return parts;
}

TEST(Corpus, CoreCoversEveryPairOfItsAxes) {
  std::vector<int> sizes;
  for (const CorpusAxis& a : coreAxes()) sizes.push_back(int(a.values.size()));
  std::vector<DesignRow> rows;
  for (const CorpusCase& c : corpus())
    if (c.group == "core") rows.push_back(c.core);
  ASSERT_EQ(rows, coreDesign());
  const auto missing = uncoveredPairs(sizes, rows);
  EXPECT_TRUE(missing.empty()) << describePair(missing.front());
  // Without its first case the core misses a pair (each case is there for some pair).
  bool someCaseNeeded = false;
  for (std::size_t r = 0; r < rows.size() && !someCaseNeeded; ++r) {
    std::vector<DesignRow> fewer = rows;
    fewer.erase(fewer.begin() + long(r));
    someCaseNeeded = !uncoveredPairs(sizes, fewer).empty();
  }
  EXPECT_TRUE(someCaseNeeded);
}

TEST(Corpus, NamesAreUniqueValidAndSayTheAxes) {
  std::set<std::string> names;
  for (const CorpusCase& c : corpus()) {
    EXPECT_TRUE(isValidCaseName(c.name)) << c.name;
    EXPECT_TRUE(names.insert(c.name).second) << "repeated: " << c.name;
    EXPECT_EQ(components(c.name).front(), c.group) << c.name;
    // The shade model the case is drawn with is in its name.
    const std::vector<std::string> parts = components(c.name);
    const bool saysMethod = std::count(parts.begin(), parts.end(), c.method) > 0 ||
                            (c.method == "gouraud" && std::count(parts.begin(), parts.end(), "smooth") > 0);
    EXPECT_TRUE(saysMethod) << c.name << " is drawn " << c.method;
    if (c.group != "core") continue;
    ASSERT_EQ(c.core.size(), coreAxes().size());
    for (std::size_t a = 0; a < coreAxes().size(); ++a)
      EXPECT_EQ(parts[a + 1], coreAxes()[a].values[c.core[a]]) << c.name << ": axis " << coreAxes()[a].name;
  }
  EXPECT_FALSE(isValidCaseName(""));
  EXPECT_FALSE(isValidCaseName("a b"));
  EXPECT_FALSE(isValidCaseName("a/b"));
}

TEST(Corpus, IsAFewHundredCasesOfEveryGroup) {
  std::map<std::string, int> groups;
  for (const CorpusCase& c : corpus()) ++groups[c.group];
  EXPECT_GE(corpus().size(), 150u);
  EXPECT_LE(corpus().size(), 500u);
  for (const char* g :
       {"core", "spot", "atten", "fog", "sides", "colormaterial", "prim", "normals", "extreme"})
    EXPECT_GT(groups[g], 0) << g;
  EXPECT_EQ(groups.size(), 9u);
  for (const CorpusCase& c : corpus()) {
    EXPECT_TRUE(c.method == "flat" || c.method == "gouraud") << c.name;
    EXPECT_GE(c.width, 64) << c.name;
    EXPECT_LE(c.width, 256) << c.name;
    EXPECT_GE(c.height, 64) << c.name;
    EXPECT_LE(c.height, 256) << c.name;
  }
}

// Writes the corpus once per test process, for the tests that read the files.
const fs::path& writtenCorpus() {
  static const fs::path dir = [] {
    const fs::path d = test::tempDir("corpus-a", test::TempDirState::Absent);
    writeCorpus(d.string(), {});
    return d;
  }();
  return dir;
}

TEST(Corpus, SameVersionWritesTheSameBytes) {
  const fs::path a = writtenCorpus();
  const fs::path b = test::tempDir("corpus-b", test::TempDirState::Absent);
  writeCorpus(b.string(), {});
  std::set<std::string> filesA, filesB;
  for (const auto& e : fs::recursive_directory_iterator(a))
    if (e.is_regular_file()) filesA.insert(fs::relative(e.path(), a).string());
  for (const auto& e : fs::recursive_directory_iterator(b))
    if (e.is_regular_file()) filesB.insert(fs::relative(e.path(), b).string());
  ASSERT_EQ(filesA, filesB);
  EXPECT_EQ(filesA.size(), corpus().size() + 1);
  for (const std::string& f : filesA) EXPECT_EQ(test::readFile(a / f), test::readFile(b / f)) << f;
}

TEST(Corpus, EveryFileCarriesTheVersion) {
  const Caselist list = readCaselist((writtenCorpus() / "caselist.txt").string());
  EXPECT_EQ(list.corpusVersion, kCorpusVersion);
  ASSERT_EQ(list.cases.size(), corpus().size());
  for (std::size_t i = 0; i < list.cases.size(); ++i) {
    const SuiteCase& s = list.cases[i];
    EXPECT_EQ(s.name, corpus()[i].name);
    EXPECT_EQ(s.scene, "cases/" + s.name + ".gltf");
    const nlohmann::json j = nlohmann::json::parse(test::readFile(s.scenePath));
    EXPECT_EQ(j["asset"]["extras"]["shadelab_corpus_version"], kCorpusVersion) << s.name;
    EXPECT_EQ(j["buffers"].size(), 1u) << s.name;
    EXPECT_EQ(j["buffers"][0]["uri"].get<std::string>().rfind("data:application/octet-stream;base64,", 0), 0u)
        << s.name;
  }
  // Another version is written everywhere too, and a version a caselist cannot hold is refused.
  CorpusOptions v2;
  v2.version = "2b";
  const std::vector<CorpusCase> other = generateCorpus(v2);
  EXPECT_EQ(other.front().gltf["asset"]["extras"]["shadelab_corpus_version"], "2b");
  EXPECT_NE(formatCaselist(caselistOf(other), "2b").find("# shadelab-corpus-version: 2b"), std::string::npos);
  v2.version = "two words";
  EXPECT_THROW(generateCorpus(v2), InputError);
}

TEST(Corpus, RefusesAFolderThatIsNotACorpus) {
  const fs::path d = test::tempDir("corpus-foreign", test::TempDirState::Emptied);
  test::writeFile(d / "notes.txt", "mine\n");
  EXPECT_THROW(writeCorpus(d.string(), {}), InputError);
  EXPECT_EQ(test::readFile(d / "notes.txt"), "mine\n");
  EXPECT_FALSE(fs::exists(d / "cases"));
  // An earlier corpus is rewritten, and its cases that are gone are removed.
  const fs::path again = test::tempDir("corpus-again", test::TempDirState::Absent);
  writeCorpus(again.string(), {});
  test::writeFile(again / "cases" / "old.case.gltf", "{}");
  EXPECT_NO_THROW(writeCorpus(again.string(), {}));
  EXPECT_FALSE(fs::exists(again / "cases" / "old.case.gltf"));
}

TEST(Corpus, EveryCaseLoadsWithinGlLimits) {
  const Caselist list = readCaselist((writtenCorpus() / "caselist.txt").string());
  for (const SuiteCase& s : list.cases) {
    LoadOptions o;
    o.viewport = {s.width, s.height};
    Scene scene;
    try {
      scene = loadScene(s.scenePath, o);
    } catch (const std::exception& e) {
      ADD_FAILURE() << s.name << ": " << e.what();
      continue;
    }
    // The loader's GL-limit warnings (scene_lint.h) are what some extremes are for (float32
    // arithmetic far from the origin, depth bits lost to a close near plane); elsewhere none.
    if (s.name.rfind("extreme.", 0) != 0)
      for (const std::string& w : scene.warnings) ADD_FAILURE() << s.name << ": warning: " << w;
    // GL 2.1 fixed function: GL_MAX_LIGHTS is at least 8, and the corpus uses no more.
    std::size_t lights = scene.lights.size();
    for (const AreaLight& a : scene.areaLights) lights += std::size_t(a.emulationM) * a.emulationN;
    EXPECT_LE(lights, 8u) << s.name;
    std::vector<Light> all = scene.lights;
    for (const AreaLight& a : scene.areaLights) all.push_back(a.pointLight);
    for (const Light& l : all) {
      EXPECT_GE(l.spotExponent, 0.0) << s.name;
      EXPECT_LE(l.spotExponent, 128.0) << s.name;
      EXPECT_TRUE((l.spotCutoffDegrees >= 0.0 && l.spotCutoffDegrees <= 90.0) || l.spotCutoffDegrees == 180.0)
          << s.name;
    }
    for (const Material& m : scene.materials)
      for (const MaterialFace* f : {&m.front, &m.back}) {
        EXPECT_GE(f->shininess, 0.0) << s.name;
        EXPECT_LE(f->shininess, 128.0) << s.name;
      }
    EXPECT_EQ(scene.state.specular, SpecularModel::Blinn) << s.name;
    EXPECT_NE(scene.state.fog.mode, FogMode::DepthCue) << s.name;
    EXPECT_GT(scene.triangleCount(), 0u) << s.name;
  }
}

}  // namespace
}  // namespace shadelab::suite
