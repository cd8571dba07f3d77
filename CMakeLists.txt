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
option(SHADELAB_BUILD_ORACLE "Build the Mesa (OSMesa) oracle tests" ON)

# ---- dependencies: all from Debian 12 packages (see .ci/install-deps) ----
find_package(PkgConfig REQUIRED)
# OpenImageIO's own CMake config names /usr/include/opencv4, absent on Debian: use pkg-config.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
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
  target_compile_options(shadelab_fp INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(shadelab_fp INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(src)       # shadelab::core: scene, lighting model, camera, images, comparison
add_subdirectory(raster)    # shadelab::raster: the scanline rasterizer
add_subdirectory(tracer)    # shadelab::tracer: the Embree ground truth
add_subdirectory(src/cli)   # the shadelab executable (thin: parses and prints)

if(SHADELAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
