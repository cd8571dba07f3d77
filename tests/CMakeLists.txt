# Every test is registered with CTest, so `ctest` (and `make test`) runs everything. Each CTest
# carries one label saying what it costs, so a subset can be picked with `ctest -L`:
#   unit         GoogleTest binaries of library code in-process, fast (a fixture file in a
#                temporary folder is fine)
#   integration  GoogleTest binaries that run the shadelab binary (or idiff, node) or write the
#                output trees the commands write (artefact runs, the report)
#   oracle       the Mesa (OSMesa) oracle
#   render       the rasterizer's golden-image suite (tests/regression)
#   helper       the check of that suite's CMake helper (tests/regression)
#   browser      the report in headless Chromium (tests/browser); verify against SwiftShader's
#                WebGL 2 in headless Chromium (tests/webgl)
#   validator    generated scenes through the Khronos glTF validator (tests/generate)
#   slurm        the conformance suite sharded on a real one-node Slurm cluster (tests/slurm)
#   gl           shadelab-gl through headless EGL on llvmpipe and softpipe (tests/gl)
#   corpus       the whole generated corpus through shadelab's rasterizer and its mistakes
#                (tests/suite/run_mistakes_test.sh)
# (unit also labels the layer check's own tests, tests/layers: CMake scripts, no binary.)
# CTest starts the longest tests first once it has timed them (Testing/Temporary/
# CTestCostData.txt); a fresh clone has no such record, so the long ones declare a COST (their
# seconds on 2 cores) and start first rather than last, where they would set the wall time.
find_package(GTest REQUIRED)
include(GoogleTest)

# The main() of every GoogleTest binary: a skip exits 77 (CTest's "Skipped"), and fails under
# SHADELAB_REQUIRE_EVERY_TEST=1, as .ci/run sets (tests/support/gtest_main.cpp says why).
add_library(shadelab_gtest_main STATIC support/gtest_main.cpp)
target_link_libraries(shadelab_gtest_main PUBLIC GTest::gtest)
# ...and the check of those exit codes, on a probe whose cases skip or fail on request.
add_executable(gtest_main_probe support/gtest_main_probe.cpp)
target_link_libraries(gtest_main_probe PRIVATE shadelab_gtest_main)
add_test(NAME gtest_main_exit_codes COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/support/check_gtest_main.sh
                                            $<TARGET_FILE:gtest_main_probe>)
set_tests_properties(gtest_main_exit_codes PROPERTIES LABELS unit)

# shadelab_add_gtest(NAME LABEL unit|integration|oracle SOURCES... [LIBS libs...]): one
# GoogleTest binary registered as one CTest (a binary that reads images loads OpenImageIO's ~260
# shared libraries, so one process per test case would spend most of the suite in the dynamic
# loader),
# with SHADELAB_TEST_DATA pointing at tests/data, SHADELAB_SOURCE_DIR at the tree and
# SHADELAB_BINARY at the shadelab executable (tests/support/cli_run.h runs it; an integration
# binary depends on it, so building the test builds the command). Run a single case with
# `NAME --gtest_filter=Suite.Case`.
function(shadelab_add_gtest name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_LABEL MATCHES "^(unit|integration|oracle)$")
    message(FATAL_ERROR "shadelab_add_gtest(${name}): LABEL unit, integration or oracle is required "
                        "(got '${ARG_LABEL}'; see the label list at the top of tests/CMakeLists.txt)")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE shadelab::core ${ARG_LIBS} shadelab_warnings GTest::gtest shadelab_gtest_main)
  target_compile_definitions(${name} PRIVATE
    SHADELAB_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHADELAB_BINARY="$<TARGET_FILE:shadelab>")
  if(ARG_LABEL STREQUAL "integration")
    add_dependencies(${name} shadelab)
  endif()
  add_test(NAME ${name} COMMAND ${name} --gtest_color=no)
  set_tests_properties(${name} PROPERTIES LABELS ${ARG_LABEL} SKIP_RETURN_CODE 77)
endfunction()

add_subdirectory(unit)
add_subdirectory(layers)
add_subdirectory(scene)
add_subdirectory(generate)
add_subdirectory(tracer)
add_subdirectory(raster)
add_subdirectory(render)
add_subdirectory(compare)
if(SHADELAB_BUILD_ORACLE AND SHADELAB_BUILD_GL)  # Mesa is not built with the sanitizers; its own leaks would drown ours
  add_subdirectory(oracle)
  add_subdirectory(gl)  # shadelab-gl through EGL, against verify and the OSMesa oracle
endif()
add_subdirectory(artefacts)
add_subdirectory(verify)
add_subdirectory(suite)  # the corpus (suite generate), suite run and merge
add_subdirectory(report)
add_subdirectory(browser)
add_subdirectory(webgl)  # verify against SwiftShader through WebGL 2 (tests/webgl/README.md)
add_subdirectory(regression)
add_subdirectory(slurm)  # the suite as a Slurm job array and its merge (examples/slurm)
add_subdirectory(robustness)  # bad outputs, low memory, a new user's mistakes (tests/robustness)
add_subdirectory(fuzz)  # the fuzz targets' replay of their corpus and crashes (tests/fuzz/README.md)
if(SHADELAB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
