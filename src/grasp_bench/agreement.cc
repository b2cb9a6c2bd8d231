#include "grasp_bench/agreement.h"

#include <filesystem>
#include <fstream>

#include "benchmark/child_runner.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/scenario_writer.h"
#include "core/statistics.h"
#include "grasp_bench/results_log.h"
#include "grasp_bench/suite.h"

namespace wg::grasp_bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// `n` of `v`, evenly spread (all when n >= size).
std::vector<json> Spread(const std::vector<json>& v, int n) {
  if (n >= int(v.size())) return v;
  std::vector<json> out;
  for (int i = 0; i < n; ++i) out.push_back(v[size_t(i) * v.size() / size_t(n)]);
  return out;
}

std::vector<json> ChoosePairs(const std::map<int, CaseLines>& cases, int pairs) {
  std::vector<json> held, lost;
  for (const auto& [index, lines] : cases)
    for (const json& j : lines)
      if (j["kind"] == "trial") (j["measured"]["held_run"].get<bool>() ? held : lost).push_back(j);
  std::vector<json> chosen = Spread(held, pairs / 2);
  for (json& j : Spread(lost, pairs - int(chosen.size()))) chosen.push_back(std::move(j));
  return chosen;
}

json ReadReport(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return nullptr;
  }
}

}  // namespace

json MeasureAgreement(const AgreementOptions& o) {
  const Suite suite = LoadSuite(o.suite);
  const std::vector<Case> all = SuiteCases(suite);
  const std::string results = (fs::path(o.results) / "results.jsonl").string();
  const std::map<int, CaseLines> cases = ReadCases(results);
  if (cases.empty())
    throw core::InputError(results, "", "no finished cases (run bench grasps first)");
  for (const auto& [index, lines] : cases)
    if (index >= int(all.size()) || lines.back()["case"] != all[index].name)
      throw core::InputError(results, "case " + std::to_string(index),
                             "not a case of " + o.suite + " (another suite's results?)");
  const std::vector<json> pairs = ChoosePairs(cases, o.pairs);
  for (const char* sub : {"scenarios", "reports", "logs"})
    fs::create_directories(fs::path(o.out) / sub);
  std::vector<benchmark::ChildJob> jobs;
  std::vector<std::string> reports;
  for (const json& p : pairs) {
    const Case& c = all[p["case_index"].get<int>()];
    const std::string scenario = (fs::path(o.out) / "scenarios" / (c.name + ".yaml")).string();
    core::WriteFileAtomically(scenario, core::ScenarioToYaml(c.scenario), "--out");
    const std::string id = std::to_string(p["grasp_id"].get<int64_t>());
    const std::string stem = c.name + "_grasp_" + id;
    reports.push_back((fs::path(o.out) / "reports" / (stem + ".json")).string());
    fs::remove(reports.back());
    jobs.push_back({{o.binary, "run", scenario, "--grasp-id", id, "--report", reports.back(),
                     "--grasp-db-dir", o.grasp_db_dir},
                    (fs::path(o.out) / "logs" / (stem + ".log")).string()});
  }
  benchmark::RunChildren(jobs, o.jobs, [](int, const benchmark::ChildResult&) {});
  json rows = json::array();
  int comparable = 0, agree = 0;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const json r = ReadReport(reports[i]);
    json row = {{"case", pairs[i]["case"]},
                {"grasp_id", pairs[i]["grasp_id"]},
                {"trial_held", pairs[i]["measured"]["held_run"]},
                {"report", reports[i]}};
    bool carried = false;
    if (!r.is_null()) {
      const std::string behaviour = r.value("failed_behaviour", "");
      // a grasp that missed also ends in B_tkex: carried only when the physics saw it grasped
      carried = r["outcome"] == "success" ||
                (behaviour == "B_tkex" && r["physics"].value("grasped", false));
      row["agent_outcome"] = r["outcome"];
      row["failed_behaviour"] = behaviour;
      row["run_held"] = r["physics"]["held"];
    }
    row["comparable"] = carried;
    if (carried) {
      ++comparable;
      const bool same = row["run_held"] == row["trial_held"];
      agree += same;
      row["agree"] = same;
    }
    rows.push_back(row);
  }
  const core::ProportionInterval w = core::WilsonInterval(agree, comparable);
  json out = {
      {"pairs", pairs.size()},    {"comparable", comparable},
      {"agree", agree},           {"agreement", comparable ? double(agree) / comparable : 0.0},
      {"wilson95", {w.lo, w.hi}}, {"rows", rows}};
  core::WriteFileAtomically((fs::path(o.out) / "agreement.json").string(), out.dump(2) + "\n",
                            "--out");
  return out;
}

}  // namespace wg::grasp_bench
