# RunEpisode on the shipped lift-up scenario, with the grasp set the scenario tests make
# (scenario_lift_up sets up the box_grasps fixture in build/scenario_grasps).
wg_test(episode_test SOURCES episode_test.cc LIBS wg_episode LABELS episode
        PROPERTIES FIXTURES_REQUIRED box_grasps TIMEOUT 300)
target_compile_definitions(episode_test
                           PRIVATE WG_SCENARIO_GRASPS="${PROJECT_BINARY_DIR}/scenario_grasps")
