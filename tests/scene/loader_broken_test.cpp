// Every file in tests/data/broken/ breaks one rule of the scene contract. Loading it must
// throw InputError (never crash, never succeed) whose message names the file and the JSON
// path listed for it in tests/data/broken/EXPECTED.tsv (written by make_broken_corpus.py).
// (Paths are built from SHADELAB_SOURCE_DIR.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "src/core/scene/gltf_loader.h"
#include "src/core/util/error.h"

namespace shadelab {
namespace {

const std::filesystem::path kBroken = std::filesystem::path(SHADELAB_SOURCE_DIR) / "tests" / "data" / "broken";

std::map<std::string, std::string> expectedPaths() {
  std::map<std::string, std::string> out;
  std::ifstream in(kBroken / "EXPECTED.tsv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    // file <TAB> JSON path [<TAB> more columns, e.g. the contract section]
    const auto tab = line.find('\t');
    if (tab == std::string::npos) continue;
    const auto end = line.find('\t', tab + 1);
    out[line.substr(0, tab)] = line.substr(tab + 1, end == std::string::npos ? end : end - tab - 1);
  }
  return out;
}

std::set<std::string> corpusFiles() {
  std::set<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(kBroken))
    if (e.is_regular_file() && e.path().filename() != "EXPECTED.tsv")
      out.insert(e.path().filename().string());
  return out;
}

TEST(scene_broken, CorpusIsLargeAndEveryFileHasAnExpectedPath) {
  const auto expected = expectedPaths();
  const auto files = corpusFiles();
  EXPECT_GE(files.size(), 30u);
  for (const auto& f : files) EXPECT_TRUE(expected.count(f)) << f << " has no line in EXPECTED.tsv";
  for (const auto& [f, path] : expected) EXPECT_TRUE(files.count(f)) << f << " is listed but missing";
}

class BrokenFile : public ::testing::TestWithParam<std::string> {};

TEST_P(BrokenFile, IsRefusedNamingFileAndJsonPath) {
  const auto expected = expectedPaths();
  const std::string name = GetParam();
  ASSERT_TRUE(expected.count(name));
  const std::string path = (kBroken / name).string();
  try {
    (void)loadScene(path);
    ADD_FAILURE() << name << " loaded without an error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_EQ(e.file(), path);
    // The path is the error's own `where` (or starts it), not just somewhere in the text.
    EXPECT_EQ(e.where().rfind(expected.at(name), 0), 0u)
        << name << ": expected the path '" << expected.at(name) << "', got '" << e.where()
        << "' in: " << msg;
    EXPECT_FALSE(e.problem().empty());
  }
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string s;
  for (char c : info.param) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(scene_broken, BrokenFile,
                         ::testing::ValuesIn([] {
                           const std::set<std::string> files = corpusFiles();
                           return std::vector<std::string>(files.begin(), files.end());
                         }()),
                         testName);

}  // namespace
}  // namespace shadelab
