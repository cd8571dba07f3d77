// `shadelab artefacts` end to end: the JSON it writes, its exit codes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "test_util.h"

namespace {

int runShadelab(const std::string& args) {
  const std::string cmd = std::string(SHADELAB_BINARY) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ArtefactsCommand, PerspectiveWritesItsJsonAndExitsZero) {
  const std::string dir = freshDir("cli");
  ASSERT_EQ(runShadelab("artefacts perspective --size 96x96 --lengths 1,4 -o " + dir), 0);
  std::ifstream in(dir + "/perspective.json");
  ASSERT_TRUE(in.good());
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("kind"), "perspective");
  ASSERT_EQ(j.at("series").size(), 2u);
  for (const auto& p : j.at("series")) {
    EXPECT_TRUE(p.contains("r"));
    EXPECT_TRUE(p.contains("measured"));
    EXPECT_TRUE(p.contains("bound"));
  }
  EXPECT_TRUE(std::ifstream(dir + "/perspective_L1_screen.png").good());
}

TEST(ArtefactsCommand, BadInputExitsTwo) {
  const std::string dir = freshDir("bad");
  EXPECT_EQ(runShadelab("artefacts perspective --lengths 1,-2 -o " + dir), 2);
  EXPECT_EQ(runShadelab("artefacts nosuchkind -o " + dir), 2);
  EXPECT_EQ(runShadelab("artefacts perspective --size 12 -o " + dir), 2);
  EXPECT_EQ(runShadelab("artefacts perspective --bogus -o " + dir), 2);
  // another kind's option is refused, not silently ignored
  EXPECT_EQ(runShadelab("artefacts perspective --angles 3 -o " + dir), 2);
  EXPECT_EQ(runShadelab("artefacts orientation --angles 1 -o " + dir), 2);
}

}  // namespace
