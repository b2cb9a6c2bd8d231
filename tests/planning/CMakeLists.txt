wg_test(ik_test SOURCES ik_lwr_test.cc LIBS wg_planning)
wg_test(collision_world_test SOURCES collision_world_test.cc LIBS wg_planning Threads::Threads)
wg_test(joint_planner_test SOURCES joint_planner_test.cc LIBS wg_planning)
wg_test(manipulation_planner_test SOURCES manipulation_planner_test.cc LIBS wg_planning)
