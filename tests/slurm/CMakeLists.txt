# The Slurm recipe on a one-node cluster (slurm_test.sh); skipped (exit 77) where Slurm cannot run.
# It needs the box's grasp set that the scenario tests make (fixture box_grasps).
add_test(NAME slurm_arrays
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 $<TARGET_FILE:report_compare> ${PROJECT_BINARY_DIR}/scenario_grasps)
set_tests_properties(slurm_arrays PROPERTIES LABELS slurm TIMEOUT 600 SKIP_RETURN_CODE 77
                     PROCESSORS 2 FIXTURES_REQUIRED box_grasps)
