wg_module(core
  SOURCES pose.cc error.cc scenario.cc plan.cc interpolation.cc number_list.cc known_keys.cc
          statistics.cc atomic_file.cc task_wrench_schedule.cc scenario_writer.cc data_dir.cc
          finger_closing.cc parallel_for.cc
  DEPS Eigen3::Eigen spdlog::spdlog yaml-cpp nlohmann_json::nlohmann_json)
