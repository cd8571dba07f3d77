// The main() of every GoogleTest binary (tests/CMakeLists.txt links it instead of
// GTest::gtest_main), so that a skipped test is visible and, in CI, fatal.
//
// GoogleTest exits 0 when tests skip, and CTest then reports the binary as passed. Here:
//   * a failure exits 1, whatever else skipped (a failure is never hidden behind a skip);
//   * otherwise, when some test skipped, the exit code is kSkipExitCode (77, the automake
//     convention), which shadelab_add_gtest declares as the test's SKIP_RETURN_CODE, so CTest
//     lists the binary under "did not run (Skipped)";
//   * with SHADELAB_REQUIRE_EVERY_TEST=1 (.ci/run sets it) a skip is a failure instead: in CI
//     every dependency is installed by .ci/install-deps, so a skip there is an install bug.
// (CTest's SKIP_REGULAR_EXPRESSION is not used: a match marks the test skipped even when it
// also failed.)
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {
constexpr int kSkipExitCode = 77;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  const int failed = RUN_ALL_TESTS();
  if (failed != 0) return failed;
  const int skipped = testing::UnitTest::GetInstance()->skipped_test_count();
  if (skipped == 0) return 0;
  const char* require = std::getenv("SHADELAB_REQUIRE_EVERY_TEST");
  if (require != nullptr && std::strcmp(require, "1") == 0) {
    std::fprintf(stderr,
                 "%d test(s) skipped with SHADELAB_REQUIRE_EVERY_TEST=1: a skip here is a missing "
                 "dependency; run .ci/install-deps (the skip messages above say what is missing)\n",
                 skipped);
    return 1;
  }
  return kSkipExitCode;
}
