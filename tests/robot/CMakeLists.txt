wg_test(robot_test SOURCES kinematics_test.cc LIBS wg_robot)
