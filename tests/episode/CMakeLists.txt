# RunEpisode on the shipped lift-up scenario, with the grasp set the scenario tests make
# (scenario_lift_up sets up the box_grasps fixture in build/scenario_grasps).
wg_test(episode_test SOURCES episode_test.cc LIBS wg_episode LABELS episode
        PROPERTIES FIXTURES_REQUIRED box_grasps TIMEOUT 300)
target_compile_definitions(episode_test
                           PRIVATE WG_SCENARIO_GRASPS="${PROJECT_BINARY_DIR}/scenario_grasps")

# The task's user wrenches in physics (lift_up_push and copies with other pushes).
wg_test(episode_task_wrench_test SOURCES task_wrench_test.cc LIBS wg_episode
        LABELS episode task_wrenches PROPERTIES FIXTURES_REQUIRED box_grasps TIMEOUT 300)
target_compile_definitions(episode_task_wrench_test
                           PRIVATE WG_SCENARIO_GRASPS="${PROJECT_BINARY_DIR}/scenario_grasps")

# The load-data determination and the in-hand correction in physics (lift_up at two masses,
# lift_rotate).
wg_test(episode_load_test SOURCES load_compensation_test.cc LIBS wg_episode
        LABELS episode agent PROPERTIES FIXTURES_REQUIRED box_grasps TIMEOUT 600)
target_compile_definitions(episode_load_test
                           PRIVATE WG_SCENARIO_GRASPS="${PROJECT_BINARY_DIR}/scenario_grasps")
