cmake_minimum_required(VERSION 3.25)
project(shadelab VERSION 0.1.0 LANGUAGES C CXX)

# Release unless told otherwise: every figure the tools print is meant to be a real one.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(SHADELAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHADELAB_BUILD_TESTS "Build the tests" ON)
option(SHADELAB_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(SHADELAB_BUILD_GL "Build shadelab-gl, the OpenGL driver harness (EGL)" ON)
option(SHADELAB_BUILD_ORACLE "Build the Mesa (OSMesa) oracle tests (needs SHADELAB_BUILD_GL)" ON)
# The libFuzzer tree (clang only): every library instrumented for coverage, with
# AddressSanitizer and UndefinedBehaviorSanitizer (SHADELAB_FUZZ implies SHADELAB_SANITIZE), and
# the fuzz targets of tests/fuzz linked with libFuzzer. `make sanitize` and `make fuzz` share
# one such tree: the sanitized tests and the fuzz targets are built from the same objects
# (`make fuzz` alone builds just the targets and what they link).
option(SHADELAB_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(SHADELAB_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SHADELAB_FUZZ needs clang (libFuzzer): configure with CC=clang-14 CXX=clang++-14")
endif()
if(SHADELAB_FUZZ)
  set(SHADELAB_SANITIZE ON CACHE BOOL "Build with AddressSanitizer and UndefinedBehaviorSanitizer" FORCE)
endif()

# ---- dependencies: all from Debian 12 packages (see .ci/install-deps) ----
find_package(PkgConfig REQUIRED)
# OpenImageIO's own CMake config names /usr/include/opencv4, absent on Debian: use pkg-config.
# Only the module src/core/image/oiio_module.cpp links it (src/core/CMakeLists.txt says why);
# the core writes PNG and OpenEXR itself, through libpng and OpenEXR.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(PNG REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# ---- project-wide flags as INTERFACE targets, linked PRIVATE ----
add_library(shadelab_warnings INTERFACE)
target_compile_options(shadelab_warnings INTERFACE -Wall -Wextra -Werror
  # GCC 12 reports std::string concatenation as overlapping memcpy at -O2 (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
add_library(shadelab_fp INTERFACE)
# Results must not change with the compiler's choice of fused multiply-adds.
target_compile_options(shadelab_fp INTERFACE -ffp-contract=off)
target_link_libraries(shadelab_fp INTERFACE glm::glm)
target_compile_definitions(shadelab_fp INTERFACE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
if(SHADELAB_SANITIZE)
  # GCC 12 at -O1 with the sanitizers reports libstdc++'s own <regex> automaton states as
  # maybe-uninitialized in every file that builds a std::regex: a false positive inside the
  # library. The -O2 build (make build, make test) keeps the warning.
  target_compile_options(shadelab_warnings INTERFACE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_compile_options(shadelab_fp INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(shadelab_fp INTERFACE -fsanitize=address,undefined)
endif()
if(SHADELAB_FUZZ)
  # Coverage for libFuzzer; binaries that do not link libFuzzer (the tests) get the sanitizer
  # runtime's no-op coverage hooks.
  target_compile_options(shadelab_fp INTERFACE -fsanitize=fuzzer-no-link)
endif()

# One include root, the top of the tree: every project include names its file's path from
# here ("src/core/scene/scene.h", "raster/rasterizer.h"), so an include says where it lives.
add_library(shadelab_root INTERFACE)
target_include_directories(shadelab_root INTERFACE ${PROJECT_SOURCE_DIR})

# ---- the layers, lowest first (docs/ARCHITECTURE.md) ----
# Each is one library that links only the layers below it; cmake/ShadelabLayers.cmake makes an
# include against that order (a back-edge, raster/ including tracer/) fail the build.
include(ShadelabLayers)
add_subdirectory(src/core)      # shadelab::core      util, math, camera, image, scene, shading
add_subdirectory(raster)        # shadelab::raster    the scanline rasterizer          -> core
add_subdirectory(tracer)        # shadelab::tracer    the Embree ground truth          -> core
add_subdirectory(src/render)    # shadelab::render    the front door to both renderers -> raster, tracer
add_subdirectory(src/analysis)  # shadelab::compare, ::generate, ::artefacts, ::report
add_subdirectory(src/cli)       # the shadelab executable (thin: parses and prints)
if(SHADELAB_BUILD_GL)
  add_subdirectory(src/gl)      # shadelab-gl and the scene -> GL calls the Mesa oracle shares -> core
endif()
shadelab_check_layers()
if(SHADELAB_FUZZ)
  # -Werror is kept clean for gcc, the compiler of every other tree. clang also warns of
  # by-reference captures a lambda does not use, which the verify catalogue's uniform capture
  # lists have on purpose; only there is the warning off, and only in this tree.
  set_source_files_properties(src/analysis/verify/catalogue.cpp DIRECTORY src/analysis
    PROPERTIES COMPILE_OPTIONS -Wno-unused-lambda-capture)
endif()

if(SHADELAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)  # with SHADELAB_FUZZ, tests/fuzz holds the libFuzzer targets
elseif(SHADELAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
