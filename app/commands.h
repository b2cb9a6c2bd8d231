// The wrenchgrasp subcommands. Each Register* function adds one subcommand to the root app,
// binds its options to state it owns, and returns the action run when that subcommand is chosen.
// An action returns the exit code: 0 success, 1 a valid run whose outcome is failure; it throws
// core::InputError for bad input (exit 2); anything else escaping is an internal error (exit 3).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <utility>
#include <vector>

namespace wg::app {

using Action = std::function<int()>;
using Registry = std::vector<std::pair<CLI::App*, Action>>;

void RegisterRun(CLI::App& root, Registry& registry);
void RegisterSim(CLI::App& root, Registry& registry);
void RegisterRender(CLI::App& root, Registry& registry);
void RegisterIk(CLI::App& root, Registry& registry);
void RegisterGws(CLI::App& root, Registry& registry);
void RegisterPlan(CLI::App& root, Registry& registry);
void RegisterPerceive(CLI::App& root, Registry& registry);
void RegisterGrasps(CLI::App& root, Registry& registry);
void RegisterScenarios(CLI::App& root, Registry& registry);
// The running binary (/proc/self/exe), so that child processes are the same program whatever
// the working directory (cmd_bench.cc).
std::string SelfPath();

// bench grasps, bench merge and bench agree (cmd_bench_grasps.cc), under the bench group.
void RegisterBenchGraspsCommands(CLI::App& group, Registry& registry);
void RegisterBench(CLI::App& root, Registry& registry);

}  // namespace wg::app
