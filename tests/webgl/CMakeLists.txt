# verify against an independent GL implementation: fixed-function GL 2.1 written as a WebGL 2
# page (fixed_function.js), drawn by Google's SwiftShader through ANGLE in Debian's headless
# Chromium, driven by playwright-core (tests/node). Every gallery scene and every oracle scene,
# flat, Gouraud and Phong, at sizes from 64 to 512, must verify with zero violating pixels.
# It must fail, not skip, when node, the package, the browser or SwiftShader is missing.

# The draw-list exporter: what a GL application hands its driver (drawlist.h).
add_executable(shadelab-webgl-drawlist drawlist_main.cpp drawlist.cpp)
target_link_libraries(shadelab-webgl-drawlist PRIVATE shadelab::core shadelab::generate shadelab_warnings)
if(SHADELAB_BUILD_ORACLE)
  target_sources(shadelab-webgl-drawlist PRIVATE scene_file.cpp)
  target_link_libraries(shadelab-webgl-drawlist PRIVATE shadelab_mesa_oracle)
  target_compile_definitions(shadelab-webgl-drawlist PRIVATE SHADELAB_WEBGL_WITH_ORACLE=1)
else()
  target_compile_definitions(shadelab-webgl-drawlist PRIVATE SHADELAB_WEBGL_WITH_ORACLE=0)
endif()

find_program(SHADELAB_NODE NAMES node nodejs)
find_program(SHADELAB_CHROMIUM NAMES chromium chromium-browser)
add_test(NAME verify_webgl_swiftshader
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_webgl_test.sh
    $<TARGET_FILE:shadelab> $<TARGET_FILE:shadelab-webgl-drawlist> "${SHADELAB_NODE}"
    ${PROJECT_SOURCE_DIR}/tests/node "${SHADELAB_CHROMIUM}" ${CMAKE_CURRENT_BINARY_DIR}/out
    ${PROJECT_SOURCE_DIR}/scenes $<BOOL:${SHADELAB_BUILD_ORACLE}>)
set_tests_properties(verify_webgl_swiftshader PROPERTIES LABELS "browser" TIMEOUT 900 COST 85)
