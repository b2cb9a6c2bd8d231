#include "grasp_bench/bench_grasps.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include "core/atomic_file.h"
#include "core/error.h"
#include "episode/run_services.h"
#include "grasp_bench/case_runner.h"
#include "grasp_bench/results_log.h"
#include "grasp_bench/summary.h"
#include "grasp_bench/videos.h"

namespace wg::grasp_bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Bumped whenever a line's fields change, so that old folders are refused rather than misread.
constexpr int kResultsVersion = 1;

std::string PathIn(const std::string& dir, const char* name) {
  return (fs::path(dir) / name).string();
}

json ReadJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::InputError(path, "", "missing (not a bench grasps folder?)");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw core::InputError(path, "", std::string("not JSON: ") + e.what());
  }
}

// Claims the folder for this suite and shard, or checks an earlier claim.
void ClaimFolder(const std::string& out, const json& identity) {
  fs::create_directories(out);
  const std::string path = PathIn(out, "suite.json");
  if (fs::exists(path)) {
    const json before = ReadJson(path);
    if (before != identity)
      throw core::InputError(path, "",
                             "the folder holds results of another suite or shard: " +
                                 before.dump() + "; use another --out");
    return;
  }
  core::WriteFileAtomically(path, identity.dump(2) + "\n", "--out");
}

// The grasp set of each distinct object, generated when missing, one object at a time.
std::map<std::string, std::vector<grasp::GraspRecord>> LoadGraspSets(
    const std::vector<const Case*>& cases, const BenchGraspsOptions& o, const std::string& db_dir,
    BenchGraspsResult& result) {
  std::map<std::string, core::ObjectSpec> objects;
  const episode::DatabaseGraspSource naming(db_dir, sim::GeneratorParams{}, 1, {});
  for (const Case* c : cases) {
    const core::ObjectSpec& object = *c->scenario.FindObject(c->scenario.task->object);
    objects.emplace(naming.DatabasePath(object), object);
  }
  std::map<std::string, std::vector<grasp::GraspRecord>> sets;
  int k = 0;
  for (const auto& [path, object] : objects) {
    const std::string label = "grasp set " + std::to_string(++k) + "/" +
                              std::to_string(objects.size()) + " " +
                              fs::path(path).filename().string();
    // every grasp's M is predicted: every plane is needed
    episode::DatabaseGraspSource source(
        db_dir, sim::GeneratorParams{}, o.jobs,
        o.generation_progress ? o.generation_progress(label) : sim::ProgressFn{},
        grasp::PlaneLoading::kNow);
    agent::GraspSet set = source.Load(object, [](int, int) {});
    if (!set.status.ok) throw std::runtime_error(label + ": " + set.status.reason);
    result.grasp_sets_generated += set.generated;
    sets[path] = std::move(set.grasps);
  }
  result.grasp_sets = int(sets.size());
  return sets;
}

void RunCases(const Suite& suite, const std::vector<const Case*>& todo,
              const std::map<std::string, std::vector<grasp::GraspRecord>>& sets,
              const std::string& db_dir, const BenchGraspsOptions& o, PartialResults& partial) {
  const episode::DatabaseGraspSource naming(db_dir, sim::GeneratorParams{}, 1, {});
  std::atomic<int> next{0};
  int done = 0;
  std::mutex progress_mutex;
  std::exception_ptr failure;
  const auto start = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (int i = next++; i < int(todo.size()); i = next++) {
      const Case& c = *todo[i];
      try {
        const core::ObjectSpec& object = *c.scenario.FindObject(c.scenario.task->object);
        partial.Append(c.index, RunCase(suite, c, sets.at(naming.DatabasePath(object))));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        if (!failure) failure = std::current_exception();
        next = int(todo.size());  // the others finish their case and stop
        return;
      }
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (o.progress) o.progress(done, int(todo.size()), elapsed, c.name);
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < std::max(1, o.jobs); ++t) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

void WriteOutputs(const std::map<int, CaseLines>& cases, const json& suite, const std::string& out,
                  json& summary) {
  WriteResults(cases, PathIn(out, "results.jsonl"));
  try {
    summary = SummariseResults(cases, suite);
  } catch (const json::exception& e) {
    throw core::InputError(PathIn(out, "results.jsonl"), "",
                           std::string("a line is not a result of this version (") + e.what() +
                               "); run the suite again into a new folder");
  }
  core::WriteFileAtomically(PathIn(out, "summary.json"), summary.dump(2) + "\n", "--out");
  DrawResults(cases, summary, out);
}

}  // namespace

BenchGraspsResult BenchGrasps(const BenchGraspsOptions& o) {
  const Suite suite = LoadSuite(o.suite);
  const std::vector<Case> all = SuiteCases(suite);
  BenchGraspsResult result;
  result.cases = int(all.size());
  json identity = {{"results_version", kResultsVersion},
                   {"suite", SuiteJson(suite)},
                   {"shard", {o.shard.index, o.shard.count}},
                   {"cases", all.size()}};
  ClaimFolder(o.out, identity);
  std::vector<const Case*> selected;
  for (const int k : benchmark::ShardIndices(int(all.size()), o.shard)) selected.push_back(&all[k]);
  result.selected = int(selected.size());
  PartialResults partial(PathIn(o.out, "results.partial.jsonl"));
  std::vector<const Case*> todo;
  for (const Case* c : selected)
    if (partial.done().count(c->index))
      ++result.already_done;
    else
      todo.push_back(c);
  const std::string db_dir = o.grasp_db_dir.empty() ? PathIn(o.out, "grasps") : o.grasp_db_dir;
  const auto sets = LoadGraspSets(todo, o, db_dir, result);
  RunCases(suite, todo, sets, db_dir, o, partial);
  result.ran = int(todo.size());
  WriteOutputs(partial.done(), identity["suite"], o.out, result.summary);
  if (o.videos > 0) {
    const std::vector<json> trials = SurprisingTrials(partial.done(), o.videos);
    std::vector<const Case*> shown;
    for (const json& t : trials) shown.push_back(&all.at(t["case_index"].get<size_t>()));
    BenchGraspsResult ignored;
    const auto shown_sets = LoadGraspSets(shown, o, db_dir, ignored);
    const episode::DatabaseGraspSource naming(db_dir, sim::GeneratorParams{}, 1, {});
    result.videos = RecordTrialVideos(
        trials, all,
        [&](const Case& c, int64_t id) -> const grasp::GraspRecord& {
          const auto& set =
              shown_sets.at(naming.DatabasePath(*c.scenario.FindObject(c.scenario.task->object)));
          return *std::find_if(set.begin(), set.end(), [&](const auto& g) { return g.id == id; });
        },
        o.out);
  }
  return result;
}

json MergeResults(const std::vector<std::string>& dirs, const std::string& out) {
  if (dirs.empty()) throw core::InputError("bench merge", "DIR", "no folders given");
  json suite;
  int total = -1;
  std::map<int, CaseLines> merged;
  for (const std::string& dir : dirs) {
    const json identity = ReadJson(PathIn(dir, "suite.json"));
    if (identity.value("results_version", 0) != kResultsVersion)
      throw core::InputError(PathIn(dir, "suite.json"), "results_version",
                             "results of another version of wrenchgrasp: run the suite again");
    if (suite.is_null()) {
      suite = identity["suite"];
      total = identity["cases"].get<int>();
    } else if (identity["suite"] != suite) {
      throw core::InputError(PathIn(dir, "suite.json"), "suite",
                             "of another suite than " + PathIn(dirs.front(), "suite.json"));
    }
    for (auto& [index, lines] : ReadCases(PathIn(dir, "results.jsonl"))) {
      const auto it = merged.find(index);
      if (it != merged.end() && StripTimings(it->second) != StripTimings(lines))
        throw core::InputError(PathIn(dir, "results.jsonl"), "case " + std::to_string(index),
                               "also in another folder, with other results");
      merged[index] = std::move(lines);
    }
  }
  std::string missing;
  int n_missing = 0;
  for (int i = 0; i < total; ++i)
    if (!merged.count(i) && n_missing++ < 10) missing += " " + std::to_string(i);
  if (n_missing > 0)
    throw core::InputError("bench merge", "DIR",
                           std::to_string(n_missing) + " of " + std::to_string(total) +
                               " cases are in none of the folders (a shard did not finish?), "
                               "e.g. case" +
                               missing);
  fs::create_directories(out);
  core::WriteFileAtomically(PathIn(out, "suite.json"),
                            json{{"results_version", kResultsVersion},
                                 {"suite", suite},
                                 {"shard", {1, 1}},
                                 {"cases", total}}
                                    .dump(2) +
                                "\n",
                            "--out");
  json summary;
  WriteOutputs(merged, suite, out, summary);
  return summary;
}

}  // namespace wg::grasp_bench
