target_link_libraries(wrenchgrasp PRIVATE wg_core wg_episode wg_agent wg_sim wg_render CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json wg_grasp wg_planning wg_robot wg_perception)
