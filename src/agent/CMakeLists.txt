# The hardware interfaces alone, for sim/ to implement (sim must not depend on the whole agent).
add_library(wg_agent_hardware INTERFACE)
target_include_directories(wg_agent_hardware INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wg_agent_hardware INTERFACE wg_core)

wg_module(agent
  SOURCES manipulator_effector.cc gripper_effector.cc plan_executor.cc load_estimate.cc
          tactile_verification.cc
          regrasp.cc control_subsystem.cc
  DEPS wg_agent_hardware wg_grasp wg_perception wg_planning wg_core)
