target_link_libraries(wrenchgrasp PRIVATE wg_core CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json wg_grasp)
