# The Slurm path of gyrophase sweep --emit slurm (label slurm, opt-in with
# GYROPHASE_SLURM_TEST=1; skipped otherwise): see slurm_test.sh.
add_test(NAME SweepSlurm.JobArrayAndMergeAreTheSingleRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:gyrophase>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(SweepSlurm.JobArrayAndMergeAreTheSingleRun PROPERTIES
                     LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 300)
