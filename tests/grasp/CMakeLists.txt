wg_test(grasp_test
  SOURCES wrench_space_test.cc quality_test.cc quality_bound_test.cc lp_property_test.cc
          task_selection_test.cc contacts_json_test.cc candidate_symmetry_test.cc
  LIBS wg_grasp glpk)

wg_test(gws_cli_test SOURCES gws_cli_test.cc LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(gws_cli_test PRIVATE WG_BINARY="$<TARGET_FILE:wrenchgrasp>")
add_dependencies(gws_cli_test wrenchgrasp)

wg_test(grasp_database_test SOURCES grasp_database_test.cc LIBS wg_grasp SQLite::SQLite3 LABELS grasp)
wg_test(grasp_preload_quality_test SOURCES preload_quality_test.cc LIBS wg_grasp LABELS grasp grasp_bench)
