// Every file in tests/data/broken/ breaks one rule of the scene contract. Loading it must
// throw InputError (never crash, never succeed) whose message names the file and the JSON
// path listed for it in tests/data/broken/EXPECTED.tsv (written by make_broken_corpus.py).
// Each line there also names the section of docs/SCENE_FORMAT.md whose rule the file breaks;
// that section must exist as a heading, so the corpus and the contract cannot drift apart.
// A line whose fourth column is "warned" is a flaw the contract loads with a warning (it
// changes no image): the file must load, and one warning must name the file and the path.
// (Paths are built from SHADELAB_SOURCE_DIR.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "src/core/scene/gltf_loader.h"
#include "src/core/util/error.h"

namespace shadelab {
namespace {

const std::filesystem::path kBroken =
    std::filesystem::path(SHADELAB_SOURCE_DIR) / "tests" / "data" / "broken";
const std::filesystem::path kContract =
    std::filesystem::path(SHADELAB_SOURCE_DIR) / "docs" / "SCENE_FORMAT.md";

// One line of EXPECTED.tsv: file, JSON path, section ("§2.1"), and optionally "warned". A
// line with only two columns keeps an empty section, which SectionProblems reports.
struct ExpectedRow {
  std::string file, path, section;
  bool warned = false;
};

std::vector<ExpectedRow> parseExpected(std::istream& in) {
  std::vector<ExpectedRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    // file <TAB> JSON path <TAB> the contract section
    const auto tab = line.find('\t');
    if (tab == std::string::npos) continue;
    ExpectedRow row;
    row.file = line.substr(0, tab);
    const auto tab2 = line.find('\t', tab + 1);
    row.path = line.substr(tab + 1, tab2 == std::string::npos ? std::string::npos : tab2 - tab - 1);
    if (tab2 != std::string::npos) {
      const auto tab3 = line.find('\t', tab2 + 1);
      row.section = line.substr(tab2 + 1, tab3 == std::string::npos ? std::string::npos : tab3 - tab2 - 1);
      const std::string outcome = tab3 == std::string::npos ? "" : line.substr(tab3 + 1);
      // Anything but "warned" (a typo too) is read as a refusal, which such a file then fails.
      row.warned = outcome == "warned";
    }
    rows.push_back(row);
  }
  return rows;
}

std::vector<ExpectedRow> expectedRows() {
  std::ifstream in(kBroken / "EXPECTED.tsv");
  return parseExpected(in);
}

std::map<std::string, ExpectedRow> expectedByFile() {
  std::map<std::string, ExpectedRow> out;
  for (const ExpectedRow& row : expectedRows()) out[row.file] = row;
  return out;
}

// The numbers of the numbered headings of a Markdown file: "## 2. Geometry" gives "2",
// "### 2.1 Polygons" gives "2.1". Headings without a leading number are skipped.
std::set<std::string> sectionHeadings(std::istream& in) {
  std::set<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    std::size_t i = 0;
    while (i < line.size() && line[i] == '#') ++i;
    if (i < 2 || i >= line.size() || line[i] != ' ') continue;
    while (i < line.size() && line[i] == ' ') ++i;
    std::string number;
    while (i < line.size() && (std::isdigit(static_cast<unsigned char>(line[i])) || line[i] == '.'))
      number += line[i++];
    while (!number.empty() && number.back() == '.') number.pop_back();
    if (!number.empty() && std::isdigit(static_cast<unsigned char>(number[0]))) out.insert(number);
  }
  return out;
}

// What is wrong with the rows' sections: a row that names none, one that does not start with
// "§", or one that names a section the contract has no heading for.
std::vector<std::string> sectionProblems(const std::vector<ExpectedRow>& rows,
                                         const std::set<std::string>& headings) {
  static const std::string kSign = "§";
  std::vector<std::string> problems;
  for (const ExpectedRow& row : rows) {
    if (row.section.empty())
      problems.push_back(row.file + ": no section (third column) given");
    else if (row.section.rfind(kSign, 0) != 0)
      problems.push_back(row.file + ": section '" + row.section + "' does not start with " + kSign);
    else if (!headings.count(row.section.substr(kSign.size())))
      problems.push_back(row.file + ": section '" + row.section +
                         "' is not a heading of docs/SCENE_FORMAT.md");
  }
  return problems;
}

std::set<std::string> corpusFiles() {
  std::set<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(kBroken))
    if (e.is_regular_file() && e.path().filename() != "EXPECTED.tsv")
      out.insert(e.path().filename().string());
  return out;
}

TEST(scene_broken, CorpusIsLargeAndEveryFileHasAnExpectedPath) {
  const auto expected = expectedByFile();
  const auto files = corpusFiles();
  EXPECT_GE(files.size(), 30u);
  for (const auto& f : files) EXPECT_TRUE(expected.count(f)) << f << " has no line in EXPECTED.tsv";
  for (const auto& [f, row] : expected) EXPECT_TRUE(files.count(f)) << f << " is listed but missing";
}

TEST(scene_broken, EveryFileNamesASectionOfTheContract) {
  std::ifstream doc(kContract);
  ASSERT_TRUE(doc) << "cannot open " << kContract;
  const std::set<std::string> headings = sectionHeadings(doc);
  // The sections other files cite ("docs/SCENE_FORMAT.md §2.2") must keep their numbers.
  for (const char* s : {"1", "2", "2.1", "2.2", "3", "4", "4.1", "5"})
    EXPECT_TRUE(headings.count(s)) << kContract << " has no heading numbered " << s;
  const std::vector<ExpectedRow> rows = expectedRows();
  EXPECT_FALSE(rows.empty());
  for (const std::string& p : sectionProblems(rows, headings)) ADD_FAILURE() << p;
}

// The check above can fail: rows with a missing, malformed or unknown section are reported.
TEST(scene_broken, SectionCheckReportsMissingAndUnknownSections) {
  std::istringstream doc(
      "# Title\n## 0. Files\n### 0.1 JSON\n## 2. Geometry\n### 2.1 Polygons\n"
      "#### not numbered\n##no space 3.\n");
  const std::set<std::string> headings = sectionHeadings(doc);
  EXPECT_EQ(headings, (std::set<std::string>{"0", "0.1", "2", "2.1"}));
  std::istringstream tsv(
      "# header\n"
      "ok.gltf\tasset\t§0.1\n"
      "two_columns.gltf\tasset\n"
      "empty.gltf\tasset\t\n"
      "no_sign.gltf\tasset\t2.1\n"
      "unknown.gltf\tasset\t§7\n"
      "warned.gltf\taccessors[7]\t§2\twarned\n");
  std::vector<ExpectedRow> rows = parseExpected(tsv);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0].path, "asset");
  EXPECT_FALSE(rows[0].warned);
  EXPECT_EQ(rows[1].path, "asset");
  EXPECT_EQ(rows[1].section, "");
  EXPECT_EQ(rows[5].section, "§2");
  EXPECT_TRUE(rows[5].warned);
  rows.pop_back();
  const std::vector<std::string> problems = sectionProblems(rows, headings);
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_NE(problems[0].find("two_columns.gltf"), std::string::npos);
  EXPECT_NE(problems[1].find("empty.gltf"), std::string::npos);
  EXPECT_NE(problems[2].find("no_sign.gltf"), std::string::npos);
  EXPECT_NE(problems[3].find("unknown.gltf"), std::string::npos);
}

class BrokenFile : public ::testing::TestWithParam<std::string> {};

TEST_P(BrokenFile, IsRefusedNamingFileAndJsonPath) {
  const auto expected = expectedByFile();
  const std::string name = GetParam();
  ASSERT_TRUE(expected.count(name));
  const std::string path = (kBroken / name).string();
  const ExpectedRow& row = expected.at(name);
  if (row.warned) {
    const Scene scene = loadScene(path);
    const std::string prefix = path + ": " + row.path;
    EXPECT_TRUE(std::any_of(scene.warnings.begin(), scene.warnings.end(),
                            [&](const std::string& w) { return w.rfind(prefix, 0) == 0; }))
        << name << ": no warning starts with '" << prefix << "'";
    return;
  }
  try {
    (void)loadScene(path);
    ADD_FAILURE() << name << " loaded without an error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_EQ(e.file(), path);
    // The path is the error's own `where` (or starts it), not just somewhere in the text.
    EXPECT_EQ(e.where().rfind(row.path, 0), 0u)
        << name << ": expected the path '" << row.path << "', got '" << e.where() << "' in: " << msg;
    EXPECT_FALSE(e.problem().empty());
  }
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string s;
  for (char c : info.param) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(scene_broken, BrokenFile, ::testing::ValuesIn([] {
                           const std::set<std::string> files = corpusFiles();
                           return std::vector<std::string>(files.begin(), files.end());
                         }()),
                         testName);

}  // namespace
}  // namespace shadelab
