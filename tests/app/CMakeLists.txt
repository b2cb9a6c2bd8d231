wg_test(cli_test SOURCES cli_test.cc LIBS wg_core nlohmann_json::nlohmann_json LABELS app)
if(TARGET cli_test)
  target_compile_definitions(cli_test PRIVATE WG_BINARY="$<TARGET_FILE:wrenchgrasp>")
  add_dependencies(cli_test wrenchgrasp)
endif()

# Flags and outputs: bad values refused before any work, outputs whole or absent, simulation errors
# exit 3 leaving nothing.
wg_test(outputs_cli_test SOURCES outputs_cli_test.cc LIBS wg_core LABELS app)
# A run diverging after planning, with the grasp set the scenario tests make (the box_grasps
# fixture in build/scenario_grasps).
wg_test(diverging_run_cli_test SOURCES diverging_run_cli_test.cc LIBS wg_core LABELS app
        PROPERTIES FIXTURES_REQUIRED box_grasps TIMEOUT 300)
foreach(t outputs_cli_test diverging_run_cli_test)
  if(TARGET ${t})
    target_compile_definitions(${t} PRIVATE WG_BINARY="$<TARGET_FILE:wrenchgrasp>")
    add_dependencies(${t} wrenchgrasp)
  endif()
endforeach()
target_compile_definitions(diverging_run_cli_test
                           PRIVATE WG_SCENARIO_GRASPS="${PROJECT_BINARY_DIR}/scenario_grasps")
