// A GoogleTest binary with shadelab's main() (gtest_main.cpp) whose cases skip or fail on
// request, for check_gtest_main.sh: PROBE_SKIP=1 makes one case skip, PROBE_FAIL=1 another fail.
#include <gtest/gtest.h>

#include <cstdlib>

TEST(Probe, SkipsOnRequest) {
  if (std::getenv("PROBE_SKIP") != nullptr) GTEST_SKIP() << "asked to skip";
}

TEST(Probe, FailsOnRequest) {
  EXPECT_EQ(std::getenv("PROBE_FAIL"), nullptr) << "asked to fail";
}
