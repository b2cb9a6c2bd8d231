wg_module(robot
  SOURCES kinematic_tree.cc chain.cc arm_model.cc
  DEPS wg_core urdfdom::urdfdom_model)
