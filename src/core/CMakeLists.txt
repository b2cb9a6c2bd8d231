wg_module(core
  SOURCES pose.cc error.cc image.cc
  DEPS Eigen3::Eigen spdlog::spdlog)
