wg_test(sim_model_test SOURCES model_agreement_test.cc LIBS wg_sim wg_robot LABELS sim)
wg_test(sim_hold_test SOURCES hold_test.cc LIBS wg_sim LABELS sim)
wg_test(sim_hand_test SOURCES hand_test.cc LIBS wg_sim LABELS sim)
wg_test(sim_execution_test SOURCES execution_test.cc LIBS wg_sim wg_agent LABELS sim)
