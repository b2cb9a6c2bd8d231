// wrenchgrasp bench grasps / bench merge: the physics benchmark of grasp measures and selection
// strategies (src/grasp_bench).
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/flags.h"
#include "app/progress.h"
#include "grasp_bench/agreement.h"
#include "grasp_bench/bench_grasps.h"
#include "grasp_bench/strategies.h"
#include "grasp_bench/summary.h"

namespace wg::app {
namespace {

struct BenchGraspsCli {
  grasp_bench::BenchGraspsOptions o;
  std::string shard = "1/1";
};

struct MergeCli {
  std::vector<std::string> dirs;
  std::string out;
};

void PrintSummary(const nlohmann::json& s, const std::string& out) {
  const auto& p = s["protocol"];
  std::cout << "  " << p["trials"] << " trials, " << p["held_run"] << " held the task, "
            << p["unstable_after_release"] << " unstable after release; "
            << p["wall_seconds_trials_per_core_second"].get<double>() << " trials/s per core\n";
  for (const std::string& name : grasp_bench::StrategyNames()) {
    if (!s["strategies"].contains(name)) continue;
    const auto& r = s["strategies"][name]["all"];
    std::cout << "  " << name << ": " << r["held_run"] << "/" << r["cases"] << " held, 95 % ["
              << r["wilson95_run"][0].get<double>() << ", " << r["wilson95_run"][1].get<double>()
              << "]\n";
  }
  for (const std::string& name : grasp_bench::PredictorNames()) {
    const auto& r = s["predictors"][name];
    std::cout << "  " << name << ": Spearman vs k* " << r["spearman_k_star"].get<double>()
              << ", AUC " << r["auc_held"].get<double>() << "\n";
  }
  std::cout << "  " << out << "/results.jsonl, summary.json, strategies.png, predictors.png\n";
}

int BenchGrasps(BenchGraspsCli c) {
  c.o.shard = benchmark::ParseShard(c.shard);
  c.o.generation_progress = [](const std::string& label) -> sim::ProgressFn {
    return ProgressPrinter(label);
  };
  c.o.progress = TaskProgressPrinter("bench grasps");
  const grasp_bench::BenchGraspsResult r = grasp_bench::BenchGrasps(c.o);
  std::cout << "bench grasps: " << r.cases << " cases, " << r.selected << " in this shard, "
            << r.already_done << " already done, " << r.ran << " run; " << r.grasp_sets
            << " grasp sets (" << r.grasp_sets_generated << " generated)\n";
  PrintSummary(r.summary, c.o.out);
  for (const std::string& v : r.videos) std::cout << "  video: " << v << "\n";
  return 0;
}

void RegisterBenchGrasps(CLI::App& group, Registry& registry) {
  auto c = std::make_shared<BenchGraspsCli>();
  CLI::App* sub = group.add_subcommand(
      "grasps",
      "The physics benchmark: for each case of SUITE (a task family x an object x a task, as "
      "`scenarios vary` draws them), the object's feasible grasps (hand clear of the table) get "
      "every predictor (M, epsilon, volume, M x squeeze, the preload-bounded soft-finger "
      "multiplier); the strategies task, task-verified, epsilon, volume, random, first choose one "
      "each; the chosen grasps and a seeded sample are tried in the hand-only model (object held "
      "while the fingers close, released, carried through the task with its wrenches, then the "
      "breakaway multiplier k*), the chosen ones also in DexGraspBench's 6-direction test. "
      "Results: OUT/results.jsonl (a line per trial and per case), OUT/summary.json, "
      "OUT/strategies.png, OUT/predictors.png. Resumes after a kill (cases already in "
      "OUT/results.partial.jsonl are not run again). Exit 0 when done, 2 for bad input, 3 when "
      "the physics diverges.");
  sub->add_option("suite", c->o.suite, "Suite file (YAML, see bench/suites/)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", c->o.out, "Output folder (OUT)")->required()->check(OutputFolder());
  sub->add_option("--jobs", c->o.jobs, "Cases at a time (threads); threads of grasp generation")
      ->capture_default_str()
      ->check(IntegerIn(1, kMaxJobs));
  sub->add_option("--grasp-db-dir", c->o.grasp_db_dir,
                  "Folder of the grasp databases (default OUT/grasps)")
      ->check(OutputFolder());
  sub->add_option("--videos", c->o.videos,
                  "Then record videos of the K most surprising trials (lost with the highest M, "
                  "held with the lowest, alternately) in OUT/videos: contact forces and the "
                  "applied wrench as arrows, the tactile pads as an inset")
      ->capture_default_str()
      ->check(IntegerIn(0, 1000));
  sub->add_option("--shard", c->shard,
                  "i/n (1-based): only the cases whose index is i-1 mod n; merge the shards' "
                  "folders with `bench merge`")
      ->capture_default_str();
  registry.emplace_back(sub, [c] { return BenchGrasps(*c); });
}

void RegisterBenchMerge(CLI::App& group, Registry& registry) {
  auto c = std::make_shared<MergeCli>();
  CLI::App* sub = group.add_subcommand(
      "merge",
      "Merge the folders of `bench grasps --shard i/n` runs of one suite into OUT: the same "
      "results.jsonl, summary and plots as one process would write (timings aside). Exit 2 when "
      "the folders are of different suites or a case is in none of them.");
  sub->add_option("dirs", c->dirs, "The shards' output folders")->required();
  sub->add_option("--out", c->out, "Output folder")->required()->check(OutputFolder());
  registry.emplace_back(sub, [c] {
    const nlohmann::json s = grasp_bench::MergeResults(c->dirs, c->out);
    std::cout << "bench merge: " << s["cases"] << " cases\n";
    PrintSummary(s, c->out);
    return 0;
  });
}

void RegisterBenchAgree(CLI::App& group, Registry& registry) {
  auto o = std::make_shared<grasp_bench::AgreementOptions>();
  CLI::App* sub = group.add_subcommand(
      "agree",
      "Does the hand-only trial predict the whole agent? For --pairs trials of a finished `bench "
      "grasps` folder (half that held the task, half not), the case is written as a scenario "
      "(OUT/scenarios) and `wrenchgrasp run` executes it with only that grasp (--grasp-id), "
      "--jobs children at a time. Pairs where the agent carried the object through the task are "
      "compared: the run's physics verdict `held` against the trial's. OUT/agreement.json.");
  sub->add_option("suite", o->suite, "The suite the results are of")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--results", o->results, "The `bench grasps` output folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", o->out, "Output folder")->required()->check(OutputFolder());
  sub->add_option("--pairs", o->pairs, "Trials to replay")
      ->capture_default_str()
      ->check(IntegerIn(1, 100000));
  sub->add_option("--jobs", o->jobs, "Runs at a time")
      ->capture_default_str()
      ->check(IntegerIn(1, kMaxJobs));
  sub->add_option("--grasp-db-dir", o->grasp_db_dir,
                  "The folder of grasp databases the results used")
      ->required()
      ->check(CLI::ExistingDirectory);
  registry.emplace_back(sub, [o] {
    o->binary = SelfPath();
    const nlohmann::json a = grasp_bench::MeasureAgreement(*o);
    std::cout << "bench agree: " << a["pairs"] << " pairs, " << a["comparable"]
              << " where the agent carried the object through the task, " << a["agree"]
              << " agree (" << a["agreement"].get<double>() << ", 95 % Wilson ["
              << a["wilson95"][0].get<double>() << ", " << a["wilson95"][1].get<double>() << "]); "
              << o->out << "/agreement.json\n";
    return 0;
  });
}

}  // namespace

void RegisterBenchGraspsCommands(CLI::App& group, Registry& registry) {
  RegisterBenchGrasps(group, registry);
  RegisterBenchMerge(group, registry);
  RegisterBenchAgree(group, registry);
}

}  // namespace wg::app
