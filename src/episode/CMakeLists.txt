# A whole run of the agent on the simulated workcell and its report; above agent, sim and render.
wg_module(episode
  SOURCES episode.cc episode_report.cc physics_verdict.cc run_services.cc task_wrench_applier.cc
  DEPS wg_agent wg_sim wg_render wg_planning wg_grasp wg_perception wg_robot wg_core
       nlohmann_json::nlohmann_json spdlog::spdlog)
