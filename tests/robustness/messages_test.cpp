// The messages of a new user's first mistakes: each names what is wrong and what to do.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/robustness/robustness_support.h"

namespace shadelab::test {
namespace {

struct Mistake {
  std::string args;
  std::vector<std::string> says;  // every one must be in the message
};

TEST(Messages, CommonMistakesSayWhatToFix) {
  const std::string scene = shellQuote(smallScene());
  const std::string out =
      shellQuote((tempDir("robust-messages", TempDirState::Emptied) / "out.png").string());
  const std::vector<Mistake> mistakes = {
      {"scene bogus", {"'bogus' is not a kind of 'scene'", "sphere", "grid", "shadelab scene --help"}},
      {"scene", {"give a kind of 'scene'", "sphere"}},
      {"bogus", {"'bogus' is not a command", "render", "diff", "shadelab --help"}},
      {"", {"give a command", "render"}},
      // With --help too: a script probing `shadelab NAME --help` must not see a command that is not.
      {"bogus --help", {"'bogus' is not a command", "render", "shadelab --help"}},
      {"suite bogus --help", {"'bogus' is not a kind of 'suite'", "generate", "shadelab suite --help"}},
      {"scene bogus -h", {"'bogus' is not a kind of 'scene'", "sphere"}},
      {"render " + scene, {"shadelab render: error:", "--output is required"}},
      {"render " + scene + " -o " + out + " --size", {"--size needs a value"}},
      {"render " + scene + " -o " + out + " --bogus", {"unknown option --bogus", "shadelab render --help"}},
      {"render " + scene + " -o " + out + " --size 0x0", {"--size", "'0x0'", "1 to 32768"}},
      {"render " + scene + " -o " + out + " --size big", {"'big' is not a size", "512x512"}},
      {"render /nonexistent/scene.gltf -o " + out, {"/nonexistent/scene.gltf", "No such file"}},
      {"render " + scene + " -o " + out + " --method gurad", {"--method", "gouraud"}},
      {"diff only-one.png", {"shadelab diff: error:", "test is required"}},
      // An empty argument before an option hung CLI11's parser (tests/fuzz/crashes/cli).
      {"render " + scene + " -o " + out + " '' --spp", {"argument 5 is empty", "--name="}},
  };
  for (const Mistake& m : mistakes) {
    const CommandResult r = runShadelab(m.args);
    EXPECT_EQ(r.exitCode, 2) << m.args << "\n" << r.err;
    for (const std::string& s : m.says)
      EXPECT_NE(r.err.find(s), std::string::npos) << m.args << ": no '" << s << "' in\n" << r.err;
    EXPECT_EQ(r.err.find(" : error"), std::string::npos) << m.args << ": a blank command name\n" << r.err;
  }
}

// The help of what exists still answers, exit 0.
TEST(Messages, HelpOfARealCommandOrKindExitsZero) {
  for (const std::string args : {"--help", "-h", "render --help", "suite --help", "suite run --help",
                                 "scene --help", "scene sphere --help", "artefacts --help"}) {
    const CommandResult r = runShadelab(args);
    EXPECT_EQ(r.exitCode, 0) << args << "\n" << r.err;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << args << "\n" << r.out;
  }
}

}  // namespace
}  // namespace shadelab::test
