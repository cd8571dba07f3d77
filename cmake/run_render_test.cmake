# Runs one render regression test; see ShadelabRenderTest.cmake.
file(MAKE_DIRECTORY "${OUTDIR}")
get_filename_component(ext "${GOLDEN}" LAST_EXT)
set(fresh "${OUTDIR}/render${ext}")
set(heatmap "${OUTDIR}/heatmap.png")
execute_process(
  COMMAND "${SHADELAB}" render "${SCENE}" --method ${METHOD} ${RENDER_ARGS} -o "${fresh}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "render failed (exit ${rc}):\n${out}${err}")
endif()
if("$ENV{SHADELAB_UPDATE_GOLDENS}")
  file(COPY_FILE "${fresh}" "${GOLDEN}")
  message(STATUS "updated golden ${GOLDEN}")
  return()
endif()
execute_process(
  COMMAND "${SHADELAB}" diff "${GOLDEN}" "${fresh}" ${THRESHOLDS} --heatmap "${heatmap}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(rc EQUAL 0 OR rc EQUAL 1)
  file(REMOVE "${heatmap}")
  return()
endif()
file(COPY_FILE "${GOLDEN}" "${OUTDIR}/golden${ext}")
message(FATAL_ERROR "render differs from its golden (diff exit ${rc}); evidence in ${OUTDIR}: "
                    "render${ext}, golden${ext}, heatmap.png")
