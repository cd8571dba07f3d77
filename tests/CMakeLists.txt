# Every test is registered with CTest, so `ctest` (and `make test`) runs everything.
find_package(GTest REQUIRED)
include(GoogleTest)

# shadelab_add_gtest(NAME SOURCES... [LIBS libs...]): one GoogleTest binary registered as one
# CTest (the binary links OpenImageIO's ~260 shared libraries, so one process per test case
# would spend most of the suite in the dynamic loader), with SHADELAB_TEST_DATA pointing at
# tests/data. Run a single case with `NAME --gtest_filter=Suite.Case`.
function(shadelab_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE shadelab::core ${ARG_LIBS} shadelab_warnings GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SHADELAB_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHADELAB_BINARY="$<TARGET_FILE:shadelab>")
  add_test(NAME ${name} COMMAND ${name} --gtest_color=no)
  set_tests_properties(${name} PROPERTIES LABELS unit)
endfunction()

add_subdirectory(unit)
foreach(area scene generate tracer raster render compare oracle artefacts report browser regression cli)
  if(area STREQUAL "oracle" AND NOT SHADELAB_BUILD_ORACLE)
    continue()  # Mesa is not built with the sanitizers; its own leaks would drown ours
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
if(SHADELAB_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
