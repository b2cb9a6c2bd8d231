// wrenchgrasp bench agent: the agent on many scenarios, as child processes, then a summary
// (src/benchmark).
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/flags.h"
#include "app/progress.h"
#include "benchmark/bench_agent.h"
#include "core/error.h"

namespace wg::app {
namespace {

struct BenchAgentCli {
  benchmark::BenchAgentOptions o;
  std::string shard = "1/1";
};

void PrintResult(const benchmark::BenchAgentOptions& o, const benchmark::BenchAgentResult& r) {
  if (o.summarise_only)
    std::cout << "bench agent: " << r.scenarios << " scenarios, summarised from their reports in "
              << o.out << "/reports\n";
  else
    std::cout << "bench agent: " << r.scenarios << " scenarios, " << r.selected
              << " in this shard, " << r.already_done << " already had a report, " << r.ran
              << " run (" << r.errors << " ended in an error), " << r.grasp_sets << " grasp sets ("
              << r.grasp_sets_generated << " generated)\n";
  if (o.generate_only) return;
  if (!r.summary_written) {
    std::cout << "  " << r.missing_reports.size()
              << " scenarios of the list have no report yet: no summary (run the other shards, "
                 "then --summarise-only)\n";
    return;
  }
  for (const auto& [family, f] : r.summary["families"].items()) {
    char interval[64];
    std::snprintf(interval, sizeof(interval), "[%.2f, %.2f]", f["wilson95"][0].get<double>(),
                  f["wilson95"][1].get<double>());
    std::cout << "  " << family << ": " << f["successes"] << "/" << f["runs"]
              << " success, 95 % Wilson " << interval;
    if (f["regrasps"]["runs"].get<int>() > 0)
      std::cout << "; " << f["regrasps"]["successes"] << " of " << f["regrasps"]["runs"]
                << " regrasps succeeded";
    std::cout << "\n";
  }
  const auto& c = r.summary["all"]["confusion"];
  std::cout << "  agent vs physics: success_held " << c["success_held"] << ", success_not_held "
            << c["success_not_held"] << ", failure_held " << c["failure_held"]
            << ", failure_not_held " << c["failure_not_held"] << "\n  summary: " << o.out
            << "/summary.json, " << o.out << "/summary.png\n";
}

int BenchAgent(BenchAgentCli c) {
  c.o.shard = benchmark::ParseShard(c.shard);
  c.o.binary = SelfPath();
  c.o.generation_progress = [](const std::string& label) -> sim::ProgressFn {
    return ProgressPrinter(label);
  };
  c.o.run_progress = TaskProgressPrinter("bench agent");
  const benchmark::BenchAgentResult r = benchmark::BenchAgent(c.o);
  PrintResult(c.o, r);
  if (r.stopped > 0) {
    // the shard is incomplete: a scheduler must see this task as failed, and a resubmission runs
    // just the scenarios that have no report
    spdlog::error("{} runs were stopped from outside before they finished; run again to complete",
                  r.stopped);
    return 3;
  }
  return 0;
}

void RegisterBenchAgent(CLI::App& group, Registry& registry) {
  auto c = std::make_shared<BenchAgentCli>();
  CLI::App* sub = group.add_subcommand(
      "agent",
      "Run the agent on every scenario (the *.yaml of each DIR, *.plan.yaml left out, sorted by "
      "scenario name), each as a child process `wrenchgrasp run SCEN --report "
      "OUT/reports/NAME.json --grasp-db-dir D` (its output in OUT/logs/NAME.log), --jobs at a "
      "time. First the missing grasp sets are made here, one object at a time with --jobs "
      "threads, so no database has two writers. A child ending with exit 2, 3 or a signal gets an "
      "error record as its report. A scenario with a report is not run again (resume). When every "
      "scenario of the list has a report: OUT/summary.json and OUT/summary.png (success rate per "
      "family with 95 % Wilson intervals, failure classes by behaviour and normalised reason, wall "
      "time per run, agent outcome vs the physics verdict, expected vs actual). Family: from the "
      "folder's variants.json, else from the task. Exit 0 when done (the agent's failures are "
      "results), 2 for bad input.");
  sub->add_option("inputs", c->o.inputs, "Scenario files and folders")->required();
  sub->add_option("--out", c->o.out, "Output folder (OUT)")->required()->check(OutputFolder());
  sub->add_option("--jobs", c->o.jobs, "Runs at a time; threads of grasp generation")
      ->capture_default_str()
      ->check(IntegerIn(1, kMaxJobs));
  sub->add_option("--grasp-db-dir", c->o.grasp_db_dir,
                  "Folder of the grasp databases shared by the runs (default OUT/grasps)")
      ->check(OutputFolder());
  sub->add_option("--shard", c->shard,
                  "i/n (1-based): only the scenarios whose index in the sorted list is i-1 mod n "
                  "(with --generate-only: the grasp sets whose index in the sorted list of "
                  "database files is i-1 mod n). Run --generate-only first when shards run at the "
                  "same time, so that no two shards write one database")
      ->capture_default_str();
  sub->add_flag("--generate-only", c->o.generate_only, "Make the missing grasp sets, run nothing");
  sub->add_flag("--summarise-only", c->o.summarise_only,
                "Run nothing; write the summary from OUT/reports (exit 2 naming every scenario "
                "without a report)");
  registry.emplace_back(sub, [c] { return BenchAgent(*c); });
}

}  // namespace

std::string SelfPath() {
  std::vector<char> buf(4096);
  const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  return n > 0 ? std::string(buf.data(), size_t(n)) : std::string("/proc/self/exe");
}

void RegisterBench(CLI::App& root, Registry& registry) {
  CLI::App* group = root.add_subcommand(
      "bench", "Benchmarks over many runs: `bench agent`, `bench grasps`, `bench merge`");
  group->require_subcommand(1);
  RegisterBenchAgent(*group, registry);
  RegisterBenchGraspsCommands(*group, registry);
}

}  // namespace wg::app
