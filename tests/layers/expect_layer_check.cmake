# Runs the layer check (cmake/check_layers.cmake) on a fixture tree and checks its verdict:
#   cmake -DCHECK=<check_layers.cmake> -DROOT=<fixture> -DEXPECT=fail|pass
#         [-DOFFENDERS=<file>,<file>...] -P expect_layer_check.cmake
# EXPECT=fail passes only if the check fails, says "layer check failed" and names every
# OFFENDERS file as including what it may not; EXPECT=pass only if the check succeeds on a tree
# that has files for it to read (the check passes an empty or missing tree without a word).
foreach(var CHECK ROOT EXPECT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "expect_layer_check.cmake: pass -D${var}=...")
  endif()
endforeach()
get_filename_component(ROOT "${ROOT}" ABSOLUTE)
file(GLOB_RECURSE checked "${ROOT}/src/*.h" "${ROOT}/src/*.cpp" "${ROOT}/raster/*.h" "${ROOT}/raster/*.cpp"
  "${ROOT}/tracer/*.h" "${ROOT}/tracer/*.cpp")
if(NOT checked)
  message(FATAL_ERROR "${ROOT} has no file under src/, raster/ or tracer/ for the layer check to read")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${ROOT} -P ${CHECK}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(said "${out}${err}")
if(EXPECT STREQUAL "pass")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the layer check refused the clean tree ${ROOT} (exit ${rc}):\n${said}")
  endif()
  return()
endif()
if(NOT EXPECT STREQUAL "fail")
  message(FATAL_ERROR "expect_layer_check.cmake: EXPECT must be fail or pass, not '${EXPECT}'")
endif()
if(rc EQUAL 0)
  message(FATAL_ERROR "the layer check passed ${ROOT}, which has back-edges:\n${said}")
endif()
if(NOT said MATCHES "layer check failed")
  message(FATAL_ERROR "the layer check failed without saying \"layer check failed\" (exit ${rc}):\n${said}")
endif()
string(REPLACE "," ";" offenders "${OFFENDERS}")
foreach(file IN LISTS offenders)
  string(FIND "${said}" "${file} includes \"" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the layer check did not name ${file} as an offender:\n${said}")
  endif()
endforeach()
message(STATUS "the layer check refused ${ROOT} as expected:\n${said}")
