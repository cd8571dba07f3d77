# The layer check itself (cmake/check_layers.cmake): it must refuse a tree with back-edges,
# naming every offending file, and accept a clean one. The fixtures under back_edge/ and clean/
# are never compiled; they only have to be read.
set(_check ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set(_expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_layer_check.cmake)
add_test(NAME layer_check_refuses_back_edges
  COMMAND ${CMAKE_COMMAND} -DCHECK=${_check} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/back_edge -DEXPECT=fail
    -DOFFENDERS=raster/bad.cpp,src/core/scene/bad.h -P ${_expect})
add_test(NAME layer_check_passes_a_clean_tree
  COMMAND ${CMAKE_COMMAND} -DCHECK=${_check} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/clean -DEXPECT=pass -P ${_expect})
# The driver can fail: asked to see back-edges in the clean tree, it must (WILL_FAIL).
add_test(NAME layer_check_expectation_can_fail
  COMMAND ${CMAKE_COMMAND} -DCHECK=${_check} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/clean -DEXPECT=fail
    -DOFFENDERS=raster/good.cpp -P ${_expect})
set_tests_properties(layer_check_refuses_back_edges layer_check_passes_a_clean_tree layer_check_expectation_can_fail
  PROPERTIES LABELS unit)
set_tests_properties(layer_check_expectation_can_fail PROPERTIES WILL_FAIL TRUE)
