wg_test(ik_test SOURCES ik_lwr_test.cc LIBS wg_planning)
