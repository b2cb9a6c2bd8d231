wg_module(planning
  SOURCES ik_lwr.cc
  DEPS wg_robot wg_core)
