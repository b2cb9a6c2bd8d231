// wrenchgrasp: the command line. Parses arguments and wires modules; holds no algorithm.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <exception>
#include <iostream>

#include "app/commands.h"
#include "core/error.h"
#include "sim/simulation_error.h"

int main(int argc, char** argv) {
  // logs go to stderr so that --json output on stdout stays one clean document
  spdlog::set_default_logger(spdlog::stderr_color_mt("wg"));
  spdlog::set_pattern("[%l] %v");

  CLI::App root{
      "wrenchgrasp: task-oriented grasp planning for a KUKA LWR 4+ with a BarrettHand, simulated "
      "headless in MuJoCo.\nExit codes: 0 success, 1 the run's outcome is failure, 2 bad input, "
      "3 internal error (also a diverging or overflowing simulation)."};
  root.require_subcommand(1);
  root.set_help_all_flag("--help-all", "Show help for every subcommand");
  bool verbose = false;
  root.add_flag("-v,--verbose", verbose, "Debug logging on stderr");

  wg::app::Registry registry;
  wg::app::RegisterRun(root, registry);
  wg::app::RegisterSim(root, registry);
  wg::app::RegisterRender(root, registry);
  wg::app::RegisterIk(root, registry);
  wg::app::RegisterGws(root, registry);
  wg::app::RegisterPlan(root, registry);
  wg::app::RegisterPerceive(root, registry);
  wg::app::RegisterGrasps(root, registry);
  wg::app::RegisterScenarios(root, registry);
  wg::app::RegisterBench(root, registry);

  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = root.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (verbose) spdlog::set_level(spdlog::level::debug);

  for (auto& [sub, action] : registry) {
    if (!sub->parsed()) continue;
    try {
      return action();
    } catch (const wg::core::InputError& e) {
      spdlog::error("{}", e.what());
      return 2;
    } catch (const wg::sim::SimulationError& e) {
      // never a result: outputs of the run were removed unfinished as the error unwound
      spdlog::error("simulation error: {}", e.what());
      return 3;
    } catch (const std::exception& e) {
      spdlog::error("internal error: {}", e.what());
      return 3;
    }
  }
  return 2;
}
