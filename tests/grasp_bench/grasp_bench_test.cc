// The physics benchmark's pure parts: the suite file and its cases, the strategies, the results
// file's resume rules and the summary, against hand-made inputs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "grasp_bench/results_log.h"
#include "grasp_bench/strategies.h"
#include "grasp_bench/suite.h"
#include "grasp_bench/summary.h"

namespace wg::grasp_bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / (name + "." + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string WriteSuite(const fs::path& dir, const std::string& body) {
  const fs::path p = dir / "suite.yaml";
  std::ofstream(p) << "base: " << WG_SOURCE_DIR << "/scenes/lift_up.yaml\n" << body;
  return p.string();
}

std::string ErrorOf(const std::string& path) {
  try {
    LoadSuite(path);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Suite, RejectsBadFieldsNamingThem) {
  const fs::path d = TempDir("wg_suite_test");
  EXPECT_NE(ErrorOf(WriteSuite(d, "objcts: 3\n")).find("objects"), std::string::npos);
  EXPECT_NE(ErrorOf(WriteSuite(d, "families: [lift, spin]\n")).find("spin"), std::string::npos);
  EXPECT_NE(ErrorOf(WriteSuite(d, "objects: 0\n")).find("objects"), std::string::npos);
  EXPECT_NE(ErrorOf(WriteSuite(d, "object_mode: odd\n")).find("object_mode"), std::string::npos);
  EXPECT_NE(ErrorOf(WriteSuite(d, "seed: x\n")).find("seed"), std::string::npos);
  EXPECT_NE(ErrorOf((d / "none.yaml").string()).find("none.yaml"), std::string::npos);
  std::ofstream(d / "nobase.yaml") << "base: nowhere.yaml\n";
  EXPECT_NE(ErrorOf((d / "nobase.yaml").string()).find("nowhere.yaml"), std::string::npos);
  fs::remove_all(d);
}

TEST(Suite, CasesShareEachObjectAcrossFamiliesAndRepeat) {
  const fs::path d = TempDir("wg_suite_cases_test");
  const Suite s = LoadSuite(
      WriteSuite(d, "objects: 3\nfamilies: [lift, push]\ntasks_per_family: 2\nseed: 5\n"));
  const std::vector<Case> a = SuiteCases(s), b = SuiteCases(s);
  ASSERT_EQ(a.size(), 12u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].index, int(i));
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_EQ(a[i].family, i < 6 ? "lift" : "push");
  }
  // object k is one cuboid in both families
  const auto object = [](const Case& c) { return *c.scenario.FindObject(c.scenario.task->object); };
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(a[k].object_index, a[k + 6].object_index);
    EXPECT_EQ(object(a[k]).size, object(a[k + 6]).size);
    EXPECT_EQ(object(a[k]).mass, object(a[k + 6]).mass);
  }
  EXPECT_NE(object(a[0]).size, object(a[1]).size);
  fs::remove_all(d);
}

Candidate C(int64_t id, double M, double eps, double vol) {
  Candidate c;
  c.grasp_id = id;
  c.M = M;
  c.epsilon = eps;
  c.volume = vol;
  return c;
}

TEST(Strategies, EachRuleChoosesItsBestWithTiesToTheLowerId) {
  const std::vector<Candidate> c = {C(3, 0.1, 0.02, 5), C(7, 0.4, 0.01, 9), C(9, 0.4, 0.05, 1)};
  const StaticChoices s = ChooseStatic(c, {1, 2}, 11);  // G_best as SelectForTask orders it
  EXPECT_EQ(s.task, 1);
  EXPECT_EQ(s.epsilon, 2);
  EXPECT_EQ(s.volume, 1);
  EXPECT_EQ(s.first, 0);
  EXPECT_EQ(s.random, ChooseStatic(c, {1, 2}, 11).random);
  EXPECT_EQ(ChooseStatic(c, {}, 11).task, 0);  // nothing resists: the first
  EXPECT_EQ(ChooseStatic({}, {}, 1).task, -1);
}

TEST(Strategies, RandomAndSampleAreUniformAndSeeded) {
  std::vector<int> hits(5);
  for (uint64_t seed = 0; seed < 5000; ++seed) ++hits[UniformIndex(CaseSeed(seed, "lift_0000"), 5)];
  for (const int h : hits) EXPECT_NEAR(h, 1000, 150);
  const std::vector<int> s = SampleIndices(100, 10, 3);
  EXPECT_EQ(s, SampleIndices(100, 10, 3));
  EXPECT_NE(s, SampleIndices(100, 10, 4));
  ASSERT_EQ(s.size(), 10u);
  EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
  EXPECT_EQ(std::adjacent_find(s.begin(), s.end()), s.end());
  EXPECT_EQ(SampleIndices(4, 10, 3), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_NE(CaseSeed(1, "lift_0000"), CaseSeed(1, "lift_0001"));
}

json Trial(int index, int64_t id, bool held, double k, double M, double wall, bool made = true) {
  return {
      {"kind", "trial"},
      {"case_index", index},
      {"grasp_id", id},
      {"predictors",
       {{"M", M}, {"epsilon", M}, {"volume", 1}, {"k_l1", M}, {"k_preload", k}, {"k_fingers", k}}},
      {"measured",
       {{"held_run", held},
        {"held_dex", held},
        {"k_star", k},
        {"simulated_seconds", 5.0},
        {"wall_seconds", wall},
        {"closed",
         {{"unstable", false},
          {"stalled", made},
          {"normal_force", made ? 20.0 : 0.0},
          {"finger_missing", ""}}}}},
      {"shake", nullptr}};
}

json CaseLine(int index, const std::string& family, int64_t task, int64_t random) {
  return {{"kind", "case"},
          {"case_index", index},
          {"family", family},
          {"choices", {{"task", task}, {"random", random}}},
          {"task_verified_cost", json::object()},
          {"wall_seconds", 1.0}};
}

TEST(ResultsLog, ResumeDropsTornLinesAndIncompleteCases) {
  const fs::path d = TempDir("wg_results_log_test");
  const std::string path = (d / "results.partial.jsonl").string();
  {
    PartialResults p(path);
    p.Append(1, {Trial(1, 5, true, 2, 1, 0.1), CaseLine(1, "lift", 5, 5)});
    p.Append(0, {Trial(0, 4, false, 0, 1, 0.1), CaseLine(0, "lift", 4, 4)});
  }
  // a kill in the middle of case 2: its trial is in, its case line torn
  std::ofstream(path, std::ios::app) << Trial(2, 1, true, 1, 1, 0.1).dump() << "\n{\"kind\": \"ca";
  const std::map<int, CaseLines> done = ReadCases(path);
  EXPECT_EQ(done.size(), 2u);
  EXPECT_EQ(done.count(2), 0u);
  PartialResults resumed(path);  // rewrites the file without case 2
  EXPECT_EQ(resumed.done().size(), 2u);
  resumed.Append(2, {Trial(2, 1, true, 1, 1, 0.1), CaseLine(2, "push", 1, 1)});
  EXPECT_EQ(ReadCases(path).size(), 3u);
  // the final file is in case order whatever the order of appending
  WriteResults(ReadCases(path), (d / "results.jsonl").string());
  std::ifstream in(d / "results.jsonl");
  std::string line;
  std::vector<int> order;
  while (std::getline(in, line)) order.push_back(json::parse(line)["case_index"].get<int>());
  EXPECT_EQ(order, (std::vector<int>{0, 0, 1, 1, 2, 2}));
  fs::remove_all(d);
}

TEST(Summary, RatesPerStrategyAndFamilyAndTimingsStripped) {
  std::map<int, CaseLines> cases;
  cases[0] = {Trial(0, 1, true, 3, 0.9, 0.2), Trial(0, 2, false, 0, 0.1, 0.2),
              CaseLine(0, "lift", 1, 2)};
  cases[1] = {Trial(1, 1, true, 2, 0.8, 0.3), Trial(1, 3, true, 1, 0.2, 0.3),
              Trial(1, 4, false, 0, 0.1, 0.3, false), CaseLine(1, "push", 1, 3)};
  const json s = SummariseResults(cases, json::object());
  EXPECT_EQ(s["strategies"]["task"]["all"]["held_run"], 2);
  EXPECT_EQ(s["strategies"]["random"]["all"]["held_run"], 1);
  EXPECT_EQ(s["strategies"]["random"]["lift"]["cases"], 1);
  EXPECT_EQ(s["strategies"]["random"]["lift"]["held_run"], 0);
  EXPECT_EQ(s["protocol"]["trials"], 5);
  EXPECT_EQ(s["protocol"]["grasp_not_made"], 1);
  EXPECT_EQ(s["protocol"]["fingers_not_stalled"], 1);
  EXPECT_NEAR(s["protocol"]["wall_seconds_trials_per_core_second"].get<double>(), 5 / 1.3, 1e-12);
  // M orders k* perfectly here: Spearman 1, AUC 1
  EXPECT_NEAR(s["predictors"]["M"]["spearman_k_star"].get<double>(), 1, 1e-12);
  EXPECT_NEAR(s["predictors"]["M"]["auc_held"].get<double>(), 1, 1e-12);
  const CaseLines stripped = StripTimings(cases[0]);
  EXPECT_FALSE(stripped.back().contains("wall_seconds"));
  EXPECT_FALSE(stripped.front()["measured"].contains("wall_seconds"));
  EXPECT_TRUE(stripped.front()["measured"].contains("simulated_seconds"));
}

}  // namespace
}  // namespace wg::grasp_bench
