wg_test(core_test SOURCES pose_test.cc wrench_test.cc plan_test.cc scenario_test.cc known_keys_test.cc
                  statistics_test.cc scenario_mutation_test.cc atomic_file_test.cc
                  task_wrench_schedule_test.cc scenario_writer_test.cc data_dir_test.cc interpolation_test.cc
                  finger_closing_test.cc parallel_for_test.cc
                  LIBS wg_core)
