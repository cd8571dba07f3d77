// Every command that writes, against destinations it cannot write: a full device (/dev/full,
// through a symlink with the extension the command wants), a folder that refuses new files
// (/sys, which even root cannot write; and a chmod 0555 folder, root's override dropped), a
// folder given as the file, and a path under a file (/dev/null/x). Each must exit 2 with the
// path and the operating system's reason, and leave nothing behind: neither in the folder it
// was to write into nor in its temporary folder (TMPDIR, private to each run).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/robustness/robustness_support.h"

namespace shadelab::test {
namespace {

namespace fs = std::filesystem;

struct Writer {
  std::string name;     // for the failure message
  std::string command;  // shadelab arguments with {OUT} where the output path goes
  std::string extension;
  bool folder;  // the output is a folder (artefacts, report)
};

std::vector<Writer> writers() {
  const std::string scene = shellQuote(smallScene()), image = shellQuote(smallRender());
  return {
      {"render", "render " + scene + " --size 16x16 -o {OUT}", ".png", false},
      {"render --aov", "render " + scene + " --size 16x16 --aov depth -o {OUT}", ".exr", false},
      {"diff -o", "diff " + image + " " + image + " -o {OUT}", ".png", false},
      {"diff --heatmap", "diff " + image + " " + image + " --heatmap {OUT}", ".png", false},
      {"diff --json", "diff " + image + " " + image + " --json {OUT}", ".json", false},
      {"verify --json", "verify " + scene + " " + image + " --method gouraud --no-diagnosis -q --json {OUT}",
       ".json", false},
      {"verify --heatmap",
       "verify " + scene + " " + image + " --method gouraud --no-diagnosis -q --heatmap {OUT}", ".png",
       false},
      {"tradeoff --json",
       "tradeoff " + scene +
           " --size 16x16 --tessellations 3 --spp 1 --methods flat --repeat 1 -q --json {OUT}",
       ".json", false},
      {"tradeoff --svg",
       "tradeoff " + scene +
           " --size 16x16 --tessellations 3 --spp 1 --methods flat --repeat 1 -q --svg {OUT}",
       ".svg", false},
      {"scene", "scene sphere -o {OUT}", ".gltf", false},
      {"artefacts", "artefacts perspective --size 16x16 --lengths 1 -o {OUT}", "", true},
      {"report", "report " + scene + " --size 16x16 --no-tradeoff --no-artefacts -q -o {OUT}", "", true},
  };
}

struct Outcome {
  CommandResult result;
  std::set<std::string> tmpLeft;  // what the run left in its private TMPDIR
};

// prefix: what runs the command (a privilege drop), "" for the command itself.
Outcome runWith(const Writer& w, const std::string& out, const std::string& prefix = "") {
  const fs::path tmp = tempDir("robust-tmp", TempDirState::Emptied);
  std::string args = w.command;
  args.replace(args.find("{OUT}"), 5, shellQuote(out));
  Outcome o;
  o.result = runCommand("TMPDIR=" + shellQuote(tmp.string()) + " " + prefix + shellQuote(SHADELAB_BINARY) +
                        " " + args);
  o.tmpLeft = listing(tmp);
  return o;
}

// reasons: the message must hold one of them (files and folders fail at different calls:
// open gives EACCES where mkdir gives EPERM).
void expectRefused(const Writer& w, const std::string& out, const std::vector<std::string>& reasons,
                   const fs::path& watched, const std::set<std::string>& before,
                   const std::string& prefix = "") {
  const Outcome o = runWith(w, out, prefix);
  EXPECT_EQ(o.result.exitCode, 2) << w.name << " -> " << out << "\n" << o.result.err;
  EXPECT_NE(o.result.err.find(out), std::string::npos) << w.name << ": the path is not named\n"
                                                       << o.result.err;
  bool reasonGiven = false;
  for (const std::string& reason : reasons)
    reasonGiven = reasonGiven || o.result.err.find(reason) != std::string::npos;
  EXPECT_TRUE(reasonGiven) << w.name << ": the reason '" << reasons.front() << "' is not given\n"
                           << o.result.err;
  EXPECT_EQ(o.result.err.find("Success"), std::string::npos) << w.name << "\n" << o.result.err;
  EXPECT_TRUE(o.tmpLeft.empty()) << w.name << ": left " << *o.tmpLeft.begin() << " in TMPDIR";
  EXPECT_EQ(listing(watched), before) << w.name << ": left files in " << watched;
}

TEST(Outputs, AFullDeviceSaysNoSpaceAndLeavesNothing) {
  const fs::path dir = tempDir("robust-full", TempDirState::Emptied);
  for (const Writer& w : writers()) {
    if (w.folder) continue;  // a folder cannot be a device
    const fs::path link = dir / ("full" + w.extension);
    fs::remove(link);
    fs::create_symlink("/dev/full", link);
    const std::set<std::string> before = listing(dir);
    expectRefused(w, link.string(), {"No space left on device"}, dir, before);
  }
}

TEST(Outputs, AFolderThatRefusesFilesSaysPermissionDenied) {
  // sysfs refuses new files to everyone, root included.
  ASSERT_TRUE(fs::is_directory("/sys"));
  const std::set<std::string> before = listing("/sys");
  for (const Writer& w : writers())
    expectRefused(w, "/sys/shadelab-out" + w.extension, {"Permission denied", "Operation not permitted"},
                  "/sys", before);
}

// A chmod 0555 folder. Root may write into it anyway (CAP_DAC_OVERRIDE), so as root the
// command runs through util-linux's setpriv with that capability (and DAC_READ_SEARCH) taken
// out of its bounding set: still root, now bound by the folder's mode like any user.
TEST(Outputs, AReadOnlyFolderSaysPermissionDenied) {
  const fs::path dir = tempDir("robust-readonly", TempDirState::Emptied);
  ASSERT_EQ(::chmod(dir.c_str(), 0555), 0);
  std::string prefix;
  if (::access(dir.c_str(), W_OK) == 0) {
    ASSERT_EQ(runCommand("command -v setpriv").exitCode, 0)
        << "setpriv (util-linux) is missing: run .ci/install-deps";
    prefix = "setpriv --bounding-set=-dac_override,-dac_read_search ";
    ASSERT_NE(runCommand(prefix + "touch " + shellQuote((dir / "probe").string())).exitCode, 0)
        << "setpriv did not take the override away: the folder is still writable";
  }
  for (const Writer& w : writers())
    expectRefused(w, (dir / ("out" + w.extension)).string(), {"Permission denied", "Operation not permitted"},
                  dir, {}, prefix);
  ::chmod(dir.c_str(), 0755);
}

TEST(Outputs, AFolderGivenAsTheFileIsRefused) {
  const fs::path dir = tempDir("robust-folder", TempDirState::Emptied);
  for (const Writer& w : writers()) {
    if (w.folder) continue;
    const fs::path target = dir / ("taken" + w.extension);
    fs::create_directories(target);
    const std::set<std::string> before = listing(dir);
    expectRefused(w, target.string(), {"is a folder"}, dir, before);
    EXPECT_TRUE(listing(target).empty()) << w.name << ": wrote into the folder";
  }
}

TEST(Outputs, APathUnderAFileSaysNotAFolder) {
  for (const Writer& w : writers())
    expectRefused(w, "/dev/null/x" + w.extension, {"not a folder", "Not a directory"}, "/dev",
                  listing("/dev"));
}

}  // namespace
}  // namespace shadelab::test
