# bench agent: the scenario list, shards and the summary (no simulation), then the command end to
# end on two variants of lift_up sharing one object. Its grasp set is kept in
# build/bench_agent_grasps, so only the first run of the test generates it (about 20-60 s).
wg_test(bench_summary_test SOURCES summary_test.cc LIBS wg_benchmark wg_variants wg_core
        LABELS bench_agent)
wg_test(bench_agent_cli_test SOURCES bench_agent_cli_test.cc LIBS wg_core nlohmann_json::nlohmann_json
        LABELS bench_agent PROPERTIES TIMEOUT 600)
if(TARGET bench_agent_cli_test)
  target_compile_definitions(bench_agent_cli_test PRIVATE WG_BINARY="$<TARGET_FILE:wrenchgrasp>"
                             WG_BENCH_GRASPS="${PROJECT_BINARY_DIR}/bench_agent_grasps")
  add_dependencies(bench_agent_cli_test wrenchgrasp)
endif()
