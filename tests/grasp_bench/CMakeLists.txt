# bench grasps: the pure parts (suite, strategies, results file, summary), then the command end to
# end on bench/suites/small.yaml. Its grasp sets are kept in build/bench_grasps_sets, so only the
# first run of the test generates them (about a minute).
wg_test(grasp_bench_test SOURCES grasp_bench_test.cc LIBS wg_grasp_bench wg_core LABELS grasp_bench)
wg_test(bench_grasps_cli_test SOURCES bench_grasps_cli_test.cc
        LIBS wg_core nlohmann_json::nlohmann_json LABELS grasp_bench PROPERTIES TIMEOUT 900)
if(TARGET bench_grasps_cli_test)
  target_compile_definitions(bench_grasps_cli_test PRIVATE WG_BINARY="$<TARGET_FILE:wrenchgrasp>"
                             WG_BENCH_GRASP_SETS="${PROJECT_BINARY_DIR}/bench_grasps_sets")
  add_dependencies(bench_grasps_cli_test wrenchgrasp)
endif()
