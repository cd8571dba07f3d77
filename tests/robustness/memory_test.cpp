// Every command that can be asked for more memory than the machine gives, under `ulimit -v`:
// it must say "out of memory" and exit 2, not abort or die on a signal. The limit is 1 GiB of
// address space, enough for the executable and its libraries to load (checked first, else the
// test is skipped) and far too little for a 16384x16384 trace (3 GiB of colour alone; an
// 8192x8192 one fits, now that OpenImageIO is not mapped at start-up).
//
// The sanitizer build cannot run under a virtual-memory limit (ASan reserves terabytes of
// shadow address space at start), so the test is skipped there.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/robustness/robustness_support.h"

namespace shadelab::test {
namespace {

constexpr const char* kLimitKiB = "1048576";

CommandResult underLimit(const std::string& args) {
  return runCommand(std::string("ulimit -v ") + kLimitKiB + "; " + shellQuote(SHADELAB_BINARY) + " " + args);
}

TEST(Memory, EveryCommandSaysOutOfMemoryAndExits2) {
#ifdef SHADELAB_SANITIZED_BUILD
  GTEST_SKIP() << "AddressSanitizer's shadow memory cannot be mapped under ulimit -v";
#endif
  const CommandResult start = underLimit("--version");
  if (start.exitCode != 0)
    GTEST_SKIP() << "shadelab does not even start under ulimit -v " << kLimitKiB << ": " << start.err;

  const std::string scene = shellQuote(smallScene());
  const std::string dir = tempDir("robust-memory", TempDirState::Emptied).string();
  // A large image for the commands that read one, written without the limit.
  const std::string big = dir + "/big.exr";
  ASSERT_EQ(runShadelab("render " + scene + " --method flat --size 4096x4096 -o " + shellQuote(big)).exitCode,
            0);

  const std::vector<std::string> commands = {
      "render " + scene + " --size 16384x16384 -o " + dir + "/trace.exr",
      "render " + scene + " --size 8192x8192 --method gouraud -o " + dir + "/gouraud.png",
      "render " + scene + " --size 4096x4096 --method phong --spp 16 -o " + dir + "/phong.png",
      "diff " + shellQuote(big) + " " + shellQuote(big) + " --metric flip",
      "verify " + scene + " " + shellQuote(big) + " --method flat -q",
      "artefacts perspective --size 8192x8192 -o " + dir + "/artefacts",
      "tradeoff " + scene + " --size 4096x4096 --tessellations 3 --spp 1 --methods flat -q",
      "report " + scene + " --size 4096x4096 -q -o " + dir + "/report",
  };
  for (const std::string& c : commands) {
    const CommandResult r = underLimit(c);
    EXPECT_EQ(r.exitCode, 2) << c << "\n" << r.err;
    EXPECT_NE(r.err.find("out of memory"), std::string::npos) << c << "\n" << r.err;
  }
}

}  // namespace
}  // namespace shadelab::test
