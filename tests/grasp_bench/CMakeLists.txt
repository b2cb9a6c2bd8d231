# bench grasps: the pure parts (suite, strategies, results file, summary), then the command end to
# end on bench/suites/small.yaml. Its grasp sets are kept in build/bench_grasps_sets, so only the
# first run of the test generates them (about a minute). The reference run that every end-to-end
# test compares against is made once, by the fixture test bench_grasps_reference.
wg_test(grasp_bench_test SOURCES grasp_bench_test.cc LIBS wg_grasp_bench wg_core LABELS grasp_bench)
set(WG_BENCH_REFERENCE ${PROJECT_BINARY_DIR}/bench_grasps_reference)
set(WG_BENCH_GRASP_SETS ${PROJECT_BINARY_DIR}/bench_grasps_sets)
wg_test(bench_grasps_cli_test SOURCES bench_grasps_cli_test.cc
        LIBS wg_core nlohmann_json::nlohmann_json LABELS grasp_bench
        PROPERTIES TIMEOUT 900 FIXTURES_REQUIRED bench_grasps_reference)
if(TARGET bench_grasps_cli_test)
  target_compile_definitions(bench_grasps_cli_test PRIVATE WG_BINARY="$<TARGET_FILE:wrenchgrasp>"
                             WG_BENCH_GRASP_SETS="${WG_BENCH_GRASP_SETS}"
                             WG_BENCH_REFERENCE="${WG_BENCH_REFERENCE}")
  add_dependencies(bench_grasps_cli_test wrenchgrasp)
endif()
add_test(NAME bench_grasps_reference
         COMMAND sh -c "rm -rf \"$1\" && \"$2\" bench grasps \"$3\" --out \"$1\" --grasp-db-dir \"$4\" --jobs 2"
                 bench_grasps_reference ${WG_BENCH_REFERENCE} $<TARGET_FILE:wrenchgrasp>
                 ${PROJECT_SOURCE_DIR}/bench/suites/small.yaml ${WG_BENCH_GRASP_SETS})
set_tests_properties(bench_grasps_reference PROPERTIES LABELS grasp_bench TIMEOUT 900 PROCESSORS 2
                     FIXTURES_SETUP bench_grasps_reference)
