# bench agent: the scenario list, the grasp-set pre-pass, the child-process runner and the
# summary (JSON and PNG). Uses the simulator only through episode's grasp source.
wg_module(benchmark
  SOURCES scenario_list.cc summary.cc summary_plot.cc child_runner.cc bench_agent.cc
  DEPS wg_episode wg_plot wg_core nlohmann_json::nlohmann_json spdlog::spdlog)
