wg_test(agent_test SOURCES effector_test.cc fsm_test.cc tactile_verification_test.cc load_test.cc
                           regrasp_test.cc
        LIBS wg_agent LABELS agent)
