// `shadelab suite generate`: writes a corpus the caselist reader accepts, lists without
// writing, refuses a folder that is not a corpus, and answers --help.
#include <filesystem>

#include <gtest/gtest.h>

#include "src/core/scene/caselist.h"
#include "tests/support/cli_run.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using test::runShadelab;
using test::shellQuote;

TEST(SuiteGenerateCli, WritesACorpus) {
  const fs::path dir = test::tempDir("suite-cli", test::TempDirState::Absent);
  const auto r = runShadelab("suite generate -o " + shellQuote(dir.string()) + " --corpus-version 7");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("corpus version 7"), std::string::npos) << r.out;
  const Caselist list = readCaselist((dir / "caselist.txt").string());
  EXPECT_EQ(list.corpusVersion, "7");
  ASSERT_GT(list.cases.size(), 100u);
  for (const SuiteCase& c : list.cases) EXPECT_TRUE(fs::is_regular_file(c.scenePath)) << c.scenePath;
  // Again into the same folder: it is a corpus, so it is rewritten.
  EXPECT_EQ(runShadelab("suite generate -o " + shellQuote(dir.string())).exitCode, 0);
  EXPECT_EQ(readCaselist((dir / "caselist.txt").string()).corpusVersion, "1");
}

TEST(SuiteGenerateCli, ListsWithoutWriting) {
  const auto r = runShadelab("suite generate --list");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("core."), std::string::npos);
  EXPECT_NE(r.out.find("extreme.lights8.gouraud  64x64  gouraud"), std::string::npos) << r.out;
}

TEST(SuiteGenerateCli, RefusesAFolderThatIsNotACorpus) {
  const fs::path dir = test::tempDir("suite-cli-foreign", test::TempDirState::Emptied);
  test::writeFile(dir / "thesis.tex", "x");
  const auto r = runShadelab("suite generate -o " + shellQuote(dir.string()));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("holds no corpus"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "caselist.txt"));
  const auto noDir = runShadelab("suite generate");
  EXPECT_EQ(noDir.exitCode, 2);
  EXPECT_NE(noDir.err.find("-o"), std::string::npos) << noDir.err;
  const auto badVersion = runShadelab("suite generate --list --corpus-version 'a b'");
  EXPECT_EQ(badVersion.exitCode, 2);
  EXPECT_NE(badVersion.err.find("--corpus-version"), std::string::npos) << badVersion.err;
}

TEST(SuiteGenerateCli, HelpAnswers) {
  const auto r = runShadelab("suite generate --help");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("--corpus-version"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--list"), std::string::npos) << r.out;
  const auto parent = runShadelab("suite --help");
  EXPECT_EQ(parent.exitCode, 0);
  EXPECT_NE(parent.out.find("generate"), std::string::npos) << parent.out;
}

}  // namespace
}  // namespace shadelab
