# bench grasps / bench merge: the physics benchmark of grasp measures and selection strategies.
# Uses the simulator only through sim/bench_trial.h and episode's grasp source and trial runner.
wg_module(grasp_bench
  SOURCES suite.cc strategies.cc results_log.cc case_runner.cc bench_grasps.cc summary.cc
          summary_plot.cc agreement.cc videos.cc
  DEPS wg_benchmark wg_episode wg_render wg_variants wg_plot wg_grasp wg_core nlohmann_json::nlohmann_json
       spdlog::spdlog yaml-cpp)
