#include "benchmark/bench_agent.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "benchmark/child_runner.h"
#include "benchmark/summary.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "episode/run_services.h"

namespace wg::benchmark {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string DbDir(const BenchAgentOptions& o) {
  return o.grasp_db_dir.empty() ? (fs::path(o.out) / "grasps").string() : o.grasp_db_dir;
}
std::string LogPath(const std::string& out, const std::string& name) {
  return (fs::path(out) / "logs" / (name + ".log")).string();
}

std::vector<BenchScenario> Select(const std::vector<BenchScenario>& all, const Shard& shard) {
  std::vector<BenchScenario> out;
  for (const int k : ShardIndices(int(all.size()), shard)) out.push_back(all[k]);
  return out;
}

int MakeGraspSets(const std::vector<GraspSetNeed>& sets, const BenchAgentOptions& o) {
  int generated = 0;
  for (size_t i = 0; i < sets.size(); ++i) {
    const std::string label = "grasp set " + std::to_string(i + 1) + "/" +
                              std::to_string(sets.size()) + " " +
                              fs::path(sets[i].path).filename().string();
    episode::DatabaseGraspSource source(
        DbDir(o), sim::GeneratorParams{}, o.jobs,
        o.generation_progress ? o.generation_progress(label) : sim::ProgressFn{});
    const agent::GraspSet set = source.Load(sets[i].object, [](int, int) {});
    if (!set.status.ok) throw std::runtime_error(label + ": " + set.status.reason);
    generated += set.generated;
    spdlog::info("{}: {} grasps{}", label, set.grasps.size(), set.generated ? " (generated)" : "");
  }
  return generated;
}

// The last line of the child's log that reports an error, else its last line.
std::string LastErrorLine(const std::string& log) {
  std::ifstream in(log);
  std::string line, last, last_error;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    last = line;
    if (line.find("[error]") != std::string::npos) last_error = line;
  }
  return last_error.empty() ? last : last_error;
}

void WriteErrorRecord(const std::string& out, const BenchScenario& s, const ChildResult& r) {
  const std::string log = LogPath(out, s.scenario.name);
  const json j = {{"scenario", s.scenario.name},  {"outcome", "error"},
                  {"exit_code", r.exit_code},     {"signal", r.signal},
                  {"reason", LastErrorLine(log)}, {"log", log}};
  core::WriteFileAtomically(ReportPath(out, s.scenario.name), j.dump(2) + "\n", "bench agent");
}

void RunScenarios(const std::vector<BenchScenario>& todo, const BenchAgentOptions& o,
                  BenchAgentResult& result) {
  std::vector<ChildJob> jobs;
  for (const BenchScenario& s : todo)
    jobs.push_back({{o.binary, "run", s.path, "--report", ReportPath(o.out, s.scenario.name),
                     "--grasp-db-dir", DbDir(o)},
                    LogPath(o.out, s.scenario.name)});
  const auto start = std::chrono::steady_clock::now();
  int done = 0;
  RunChildren(jobs, o.jobs, [&](int i, const ChildResult& r) {
    const BenchScenario& s = todo[i];
    const bool result_code = r.signal == 0 && (r.exit_code == 0 || r.exit_code == 1);
    if (StoppedFromOutside(r)) {
      ++result.stopped;
      spdlog::warn("{}: stopped by signal {} before it finished: no report, run again to complete",
                   s.scenario.name, r.signal);
    } else if (!result_code || !fs::exists(ReportPath(o.out, s.scenario.name))) {
      ++result.errors;
      WriteErrorRecord(o.out, s, r);
      spdlog::warn("{}: exit {}{}; see {}", s.scenario.name, r.exit_code,
                   r.signal ? ", signal " + std::to_string(r.signal) : "",
                   LogPath(o.out, s.scenario.name));
    }
    ++done;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (o.run_progress) o.run_progress(done, int(todo.size()), elapsed, s.scenario.name);
  });
  result.ran = int(todo.size());
}

json ReadReport(const std::string& path) {
  std::ifstream in(path);
  json j;
  try {
    in >> j;
  } catch (const json::exception& e) {
    throw core::InputError(path, "", std::string("not a JSON report: ") + e.what());
  }
  if (!j.is_object() || !j.contains("outcome"))
    throw core::InputError(path, "outcome", "not a run report (no outcome)");
  return j;
}

std::vector<std::string> MissingReports(const std::vector<BenchScenario>& all,
                                        const std::string& out) {
  std::vector<std::string> missing;
  for (const BenchScenario& s : all)
    if (!fs::exists(ReportPath(out, s.scenario.name))) missing.push_back(s.scenario.name);
  return missing;
}

void WriteSummary(const std::vector<BenchScenario>& all, const std::string& out,
                  BenchAgentResult& result) {
  std::vector<RunRecord> records;
  for (const BenchScenario& s : all)
    records.push_back({s, ReadReport(ReportPath(out, s.scenario.name))});
  result.summary = Summarise(records);
  core::WriteFileAtomically((fs::path(out) / "summary.json").string(),
                            result.summary.dump(2) + "\n", "--out");
  DrawSummary(result.summary, (fs::path(out) / "summary.png").string());
  result.summary_written = true;
}

}  // namespace

std::string ReportPath(const std::string& out, const std::string& scenario_name) {
  return (fs::path(out) / "reports" / (scenario_name + ".json")).string();
}

std::vector<GraspSetNeed> GraspSetsOf(const std::vector<BenchScenario>& scenarios,
                                      const std::string& db_dir) {
  const episode::DatabaseGraspSource source(db_dir, sim::GeneratorParams{}, 1, {});
  std::map<std::string, core::ObjectSpec> sets;
  for (const BenchScenario& s : scenarios) {
    const core::ObjectSpec& object = *s.scenario.FindObject(s.scenario.task->object);
    sets.emplace(source.DatabasePath(object), object);
  }
  std::vector<GraspSetNeed> out;
  for (const auto& [path, object] : sets) out.push_back({path, object});
  return out;
}

BenchAgentResult BenchAgent(const BenchAgentOptions& o) {
  if (o.generate_only && o.summarise_only)
    throw core::InputError("--generate-only", "", "cannot be combined with --summarise-only");
  const std::vector<BenchScenario> all = ListScenarios(o.inputs);
  BenchAgentResult result;
  result.scenarios = int(all.size());
  if (o.summarise_only) {
    result.missing_reports = MissingReports(all, o.out);
    if (!result.missing_reports.empty()) {
      std::string names;
      for (const std::string& n : result.missing_reports) names += (names.empty() ? "" : ", ") + n;
      throw core::InputError((fs::path(o.out) / "reports").string(), "",
                             std::to_string(result.missing_reports.size()) + " of " +
                                 std::to_string(all.size()) +
                                 " scenarios have no report (a shard did not finish?): " + names);
    }
    WriteSummary(all, o.out, result);
    return result;
  }
  // --generate-only shards the distinct sets of the whole list; a run makes the sets its own
  // scenarios need
  const std::vector<BenchScenario> selected = Select(all, o.shard);
  result.selected = int(selected.size());
  std::vector<GraspSetNeed> sets = GraspSetsOf(o.generate_only ? all : selected, DbDir(o));
  if (o.generate_only) {
    std::vector<GraspSetNeed> mine;
    for (const int k : ShardIndices(int(sets.size()), o.shard)) mine.push_back(sets[k]);
    sets = mine;
  }
  std::vector<BenchScenario> todo;
  for (const BenchScenario& s : selected)
    if (fs::exists(ReportPath(o.out, s.scenario.name)))
      ++result.already_done;
    else
      todo.push_back(s);
  // sets only runs still to do need (all of them with --generate-only)
  if (!o.generate_only) sets = GraspSetsOf(todo, DbDir(o));
  result.grasp_sets = int(sets.size());
  result.grasp_sets_generated = MakeGraspSets(sets, o);
  if (o.generate_only) return result;
  RunScenarios(todo, o, result);
  result.missing_reports = MissingReports(all, o.out);
  if (result.missing_reports.empty()) WriteSummary(all, o.out, result);
  return result;
}

}  // namespace wg::benchmark
