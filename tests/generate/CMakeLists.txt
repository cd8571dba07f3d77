# Tests of `shadelab scene`: geometry facts read back from the JSON, option parsing, loading
# every kind back with the scene loader, the command line, and the Khronos glTF validator.
shadelab_add_gtest(generate_tests LABEL unit SOURCES
  scenes_test.cpp
  options_test.cpp
  writer_test.cpp
  load_back_test.cpp
  kinds_test.cpp
  LIBS shadelab::generate)
shadelab_add_gtest(generate_cli_tests LABEL integration SOURCES cli_test.cpp wrap_cli_test.cpp)

# Every kind written by the built shadelab, then checked by the Khronos validator. It must
# fail, not skip, when node or the validator package is missing: find_program leaves
# SHADELAB_NODE-NOTFOUND, which the script reports.
find_program(SHADELAB_NODE NAMES node nodejs)
add_test(NAME generate_khronos_validator
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate_generated.sh
    $<TARGET_FILE:shadelab> "${SHADELAB_NODE}" ${PROJECT_SOURCE_DIR}/tests/node
    ${CMAKE_CURRENT_BINARY_DIR}/validated ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(generate_khronos_validator PROPERTIES LABELS "validator")

# The tracer's exact cylinder and torus against the rasterizer's fine tessellation, after an
# object transform.
shadelab_add_gtest(generate_render_tests LABEL unit SOURCES exact_render_test.cpp
  LIBS shadelab::generate shadelab::render)
