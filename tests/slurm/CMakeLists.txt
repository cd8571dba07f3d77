# The conformance suite on a real one-node Slurm (Debian's slurm-wlm and munge, .ci/install-deps),
# through the sbatch scripts of examples/slurm. It must fail, not skip, when Slurm is missing.
# The script's own deadline (SHADELAB_SLURM_TIMEOUT, 840 s) is below TIMEOUT so that it, not
# CTest, ends the run and its daemons are always stopped.
add_test(NAME suite_slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_slurm_test.sh $<TARGET_FILE:shadelab> ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(suite_slurm PROPERTIES LABELS "slurm" TIMEOUT 900 COST 35)
