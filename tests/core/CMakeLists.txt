wg_test(core_test SOURCES pose_test.cc wrench_test.cc LIBS wg_core)
