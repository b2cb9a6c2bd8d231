wg_module(planning
  SOURCES ik_lwr.cc workcell_geometry.cc collision_world.cc joint_planner.cc task_path.cc
          task_path_search.cc
          manipulation_planner.cc reach.cc
  DEPS wg_robot wg_core fcl tinyxml2 ${OMPL_LIBRARIES})
target_include_directories(wg_planning SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
