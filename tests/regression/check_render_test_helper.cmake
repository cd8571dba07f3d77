# CTest render_test_helper: drives cmake/run_render_test.cmake (what shadelab_add_render_test
# registers) through its three outcomes. Inputs: SHADELAB, SCENE, OTHER_GOLDEN (a golden of
# SCENE rendered with another method), OUTDIR, SCRIPT.
file(REMOVE_RECURSE "${OUTDIR}")
function(run_helper outdir method golden update resultVar)
  if(update)
    set(envArgs SHADELAB_UPDATE_GOLDENS=1)
  else()
    set(envArgs --unset=SHADELAB_UPDATE_GOLDENS)
  endif()
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env ${envArgs}
      ${CMAKE_COMMAND} -DSHADELAB=${SHADELAB} -DSCENE=${SCENE} -DMETHOD=${method} -DGOLDEN=${golden}
        -DOUTDIR=${outdir} "-DTHRESHOLDS=--fail;0.004" "-DRENDER_ARGS=--size;128x128" -P ${SCRIPT}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${resultVar} ${rc} PARENT_SCOPE)
  set(${resultVar}_log "${out}${err}" PARENT_SCOPE)
endfunction()

# 1. A flat render against a Gouraud golden must fail and leave the three files side by side.
run_helper(${OUTDIR}/mismatch flat ${OTHER_GOLDEN} OFF rc)
if(rc EQUAL 0)
  message(FATAL_ERROR "a flat render passed against a Gouraud golden:\n${rc_log}")
endif()
foreach(f render.png golden.png heatmap.png)
  if(NOT EXISTS ${OUTDIR}/mismatch/${f})
    message(FATAL_ERROR "the failing test left no ${f} in ${OUTDIR}/mismatch:\n${rc_log}")
  endif()
endforeach()
if(NOT rc_log MATCHES "evidence in")
  message(FATAL_ERROR "the failure message does not say where the evidence is:\n${rc_log}")
endif()

# 2. Update mode writes a missing golden; the same render then passes against it.
set(golden ${OUTDIR}/update/golden-new.png)
run_helper(${OUTDIR}/update flat ${golden} ON rc)
if(NOT rc EQUAL 0 OR NOT EXISTS ${golden})
  message(FATAL_ERROR "SHADELAB_UPDATE_GOLDENS=1 did not write ${golden} (exit ${rc}):\n${rc_log}")
endif()
run_helper(${OUTDIR}/update flat ${golden} OFF rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "a render failed against the golden it had just written:\n${rc_log}")
endif()
if(EXISTS ${OUTDIR}/update/heatmap.png)
  message(FATAL_ERROR "a passing test left a heatmap behind in ${OUTDIR}/update")
endif()

# 3. A golden that does not exist (and no update) must fail with the file error, not pass.
run_helper(${OUTDIR}/missing flat ${OUTDIR}/missing/none.png OFF rc)
if(rc EQUAL 0)
  message(FATAL_ERROR "a test with a missing golden passed:\n${rc_log}")
endif()
message(STATUS "render test helper: mismatch fails with evidence, update writes, missing golden fails")
