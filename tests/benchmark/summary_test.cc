// The benchmark's bookkeeping without simulation: shards partition the list, families and
// expected outcomes come from variants.json or the task, reasons are normalised, the summary does
// not depend on the order of the reports, and --summarise-only names every missing report.
#include "benchmark/summary.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include "benchmark/bench_agent.h"
#include "benchmark/child_runner.h"
#include "benchmark/scenario_list.h"
#include "core/error.h"
#include "core/statistics.h"
#include "variants/variants.h"

namespace wg::benchmark {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kScenes = std::string(WG_SOURCE_DIR) + "/scenes/";

struct TempDir {
  explicit TempDir(const std::string& suffix = "")
      : path(fs::temp_directory_path() /
             ("wg_bench_" + std::to_string(getpid()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name() + suffix)) {
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  fs::path path;
};

TEST(Shards, PartitionTheList) {
  for (const int count : {0, 1, 7, 100})
    for (const int n : {1, 2, 3, 8}) {
      std::vector<int> all;
      for (int i = 1; i <= n; ++i) {
        const std::vector<int> part = ShardIndices(count, {i, n});
        for (const int k : part) EXPECT_EQ(k % n, i - 1);
        all.insert(all.end(), part.begin(), part.end());
      }
      std::sort(all.begin(), all.end());
      std::vector<int> expected(count);
      for (int k = 0; k < count; ++k) expected[k] = k;
      EXPECT_EQ(all, expected) << count << " over " << n;
    }
}

TEST(Shards, ParsesOnlyIOverN) {
  EXPECT_EQ(ParseShard("2/4").index, 2);
  EXPECT_EQ(ParseShard("2/4").count, 4);
  for (const char* bad : {"0/4", "5/4", "1/0", "-1/2", "1/", "/2", "a/b", "1/2/3", "", "12"})
    EXPECT_THROW(ParseShard(bad), core::InputError) << bad;
}

TEST(Reasons, NumbersBecomeHashesNamesStay) {
  EXPECT_EQ(NormaliseReason("approach: segment 0, sample 6/17: no IK solution within 0.150 rad"),
            "approach: segment #, sample #/#: no IK solution within # rad");
  EXPECT_EQ(NormaliseReason("||alpha - beta|| = 1.009 N/cm^2 >= D_max = 1.000"),
            "||alpha - beta|| = # N/cm^2 >= D_max = #");
  EXPECT_EQ(NormaliseReason("no contact on F1 and F2 of box-53a1c, 3e-05 m, -2.5e+3"),
            "no contact on F1 and F2 of box-53a1c, # m, -#");
}

TEST(Reasons, ALongListInParenthesesCollapsesShortDetailsStay) {
  std::string list;
  for (int g = 0; g < 4; ++g)
    list += "grasp " + std::to_string(100 + g) + ": task_path: segment " + std::to_string(g) +
            " (last: arm_6_link vs table_top); ";
  const std::string reason = "no plan for any of the 12 grasps of G_best (" + list +
                             ") nor for the 20 next grasps of G (the fallback budget)";
  EXPECT_EQ(NormaliseReason(reason),
            "no plan for any of the # grasps of G_best (...) nor for the # next grasps of G (the "
            "fallback budget)");
  // two runs whose grasps failed on different links fall into one class
  std::string other = reason;
  other.replace(other.find("arm_6_link"), 10, "arm_5_link");
  EXPECT_EQ(NormaliseReason(other), NormaliseReason(reason));
  // an unclosed parenthesis is left as it is
  EXPECT_EQ(NormaliseReason("first (" + list), "first (" + NormaliseReason(list));
}

core::TaskPoseSpec Pose(const Eigen::Vector3d& translate, const Eigen::Vector3d& axis,
                        double angle_deg) {
  core::TaskPoseSpec p;
  p.translate = translate;
  p.axis = axis;
  p.angle_deg = angle_deg;
  return p;
}

TEST(Families, OfEachKindOfTask) {
  const Eigen::Vector3d up(0, 0, 0.1), z = Eigen::Vector3d::UnitZ();
  core::TaskSpec t;
  t.poses = {Pose(up, z, 0)};
  EXPECT_EQ(FamilyOf(t), "lift");
  t.poses.push_back(Pose(Eigen::Vector3d(0.05, -0.02, 0.1), z, 0));
  EXPECT_EQ(FamilyOf(t), "carry");
  t.poses = {Pose(up, z, 0), Pose(up, -z, 60)};
  EXPECT_EQ(FamilyOf(t), "rotate_z") << "either sense of the axis";
  t.poses.back().axis = Eigen::Vector3d::UnitY();
  EXPECT_EQ(FamilyOf(t), "rotate_y");
  t.poses.back().axis = Eigen::Vector3d(1, 1, 0).normalized();
  EXPECT_EQ(FamilyOf(t), "rotate");
  // a push is told by its wrench, even when the object also moves across
  t.poses = {Pose(Eigen::Vector3d(0.05, 0, 0.1), z, 0)};
  core::TaskWrenchSpec push;
  push.wrench.head<3>() = Eigen::Vector3d(5, 0, 0);
  t.wrenches = {push};
  EXPECT_EQ(FamilyOf(t), "push");
}

TEST(Families, ComeFromTheTaskWithoutAnIndex) {
  const auto list = ListScenarios({kScenes});  // plan files are left out
  std::map<std::string, std::string> family, expected;
  for (const BenchScenario& s : list)
    family[s.scenario.name] = s.family, expected[s.scenario.name] = s.expected;
  EXPECT_EQ(family["lift_up"], "lift");
  EXPECT_EQ(family["lift_rotate"], "rotate_x");
  EXPECT_EQ(family["lift_up_push"], "push");
  EXPECT_EQ(expected["no_marker"], "failure");
  EXPECT_TRUE(std::is_sorted(list.begin(), list.end(), [](const auto& a, const auto& b) {
    return a.scenario.name < b.scenario.name;
  }));
  EXPECT_THROW(ListScenarios({kScenes + "lift_up.yaml", kScenes}), core::InputError)
      << "two scenarios named lift_up";
}

// Variants of lift_up in `dir`, listed as the benchmark lists them.
std::vector<BenchScenario> MakeVariants(const fs::path& dir, int n,
                                        std::vector<std::string> families) {
  const core::Scenario base = core::LoadScenario(kScenes + "lift_up.yaml");
  variants::VaryOptions o;
  o.n = n;
  o.objects = 1;
  o.families = std::move(families);
  variants::WriteVariants(base, kScenes + "lift_up.yaml", o, variants::GenerateVariants(base, o),
                          dir.string());
  return ListScenarios({dir.string()});
}

json Report(const std::string& outcome, bool held, const std::string& behaviour = "",
            const std::string& reason = "", double wall = 5) {
  json r = {{"outcome", outcome},
            {"physics", {{"held", held}}},
            {"timings", {{"total_wall_seconds", wall}}}};
  if (!behaviour.empty()) r["failed_behaviour"] = behaviour, r["reason"] = reason;
  return r;
}

TEST(Summary, CountsFamiliesConfusionAndExpectations) {
  TempDir dir;
  const auto list = MakeVariants(dir.path, 6, {"lift", "rotate_y", "slippery"});
  ASSERT_EQ(list.size(), 6u);
  // lift_0000, lift_0003, rotate_y_0001, rotate_y_0004, slippery_0002, slippery_0005
  std::map<std::string, json> reports = {
      {"lift_0000", Report("success", true, "", "", 4)},
      {"lift_0003", Report("failure", true, "B_grver", "||a - b|| = 1.2 >= 1", 6)},
      {"rotate_y_0001", Report("success", false, "", "", 8)},
      {"rotate_y_0004", {{"outcome", "error"}, {"exit_code", 3}, {"signal", 0}, {"reason", "x"}}},
      {"slippery_0002", Report("failure", false, "B_tkex", "slipped 3 cm", 2)},
      {"slippery_0005", Report("success", true, "", "", 10)}};
  // two runs set the box down turned and grasped it again; one planned a regrasp it never placed
  reports["lift_0000"]["regrasp"] = {{"placed", true}, {"turn_deg", 30}};
  reports["slippery_0005"]["regrasp"] = {{"placed", true}, {"turn_deg", -45}};
  reports["slippery_0002"]["regrasp"] = {{"placed", false}, {"turn_deg", 10}};
  std::vector<RunRecord> records;
  for (const BenchScenario& s : list) records.push_back({s, reports.at(s.scenario.name)});
  const json sum = Summarise(records);
  EXPECT_EQ(sum["scenarios"], 6);
  EXPECT_EQ(sum["families"]["lift"]["regrasps"], json({{"runs", 1}, {"successes", 1}}));
  EXPECT_EQ(sum["families"]["rotate_y"]["regrasps"], json({{"runs", 0}, {"successes", 0}}));
  EXPECT_EQ(sum["all"]["regrasps"], json({{"runs", 2}, {"successes", 2}}));
  for (const json& run : sum["runs"])
    EXPECT_EQ(run["regrasp"], run["name"] == "lift_0000" || run["name"] == "slippery_0005")
        << run["name"];
  const json& lift = sum["families"]["lift"];
  EXPECT_EQ(lift["runs"], 2);
  EXPECT_EQ(lift["successes"], 1);
  EXPECT_EQ(lift["failures"]["by_behaviour"]["B_grver"], 1);
  EXPECT_EQ(lift["failures"]["by_reason"]["B_grver: ||a - b|| = # >= #"], 1);
  EXPECT_EQ(lift["wall_seconds"]["median"], 5);
  const json& all = sum["all"];
  EXPECT_EQ(all["confusion"]["success_held"], 2);
  EXPECT_EQ(all["confusion"]["success_not_held"], 1);
  EXPECT_EQ(all["confusion"]["failure_held"], 1);
  EXPECT_EQ(all["confusion"]["failure_not_held"], 1);
  EXPECT_EQ(all["confusion"]["no_verdict"], 1);
  EXPECT_EQ(all["exit_codes"]["3"], 1);
  EXPECT_EQ(all["failures"]["by_behaviour"]["exit 3"], 1);
  // expected: lift and rotate_y succeed and hold, slippery fails and does not hold
  EXPECT_EQ(all["expected"]["success"]["runs"], 4);
  EXPECT_EQ(all["expected"]["success"]["matched"], 1);  // lift_0000 only (rotate_y_0001 not held)
  EXPECT_EQ(all["expected"]["failure"]["runs"], 2);
  EXPECT_EQ(all["expected"]["failure"]["matched"], 1);  // slippery_0002
  const core::ProportionInterval ci = core::WilsonInterval(3, 6);
  EXPECT_EQ(all["wilson95"][0], ci.lo);
  EXPECT_EQ(all["wall_seconds"]["max"], 10);

  // the same whatever the order of the reports
  std::mt19937 rng(3);
  for (int k = 0; k < 5; ++k) {
    std::shuffle(records.begin(), records.end(), rng);
    EXPECT_EQ(Summarise(records), sum);
  }
}

TEST(SummariseOnly, NamesEveryScenarioWithoutAReport) {
  TempDir dir, out("_out");
  const auto list = MakeVariants(dir.path, 4, {"lift", "push"});
  fs::create_directories(out.path / "reports");
  std::ofstream(ReportPath(out.path.string(), list[1].scenario.name)) << Report("success", true);
  std::ofstream(ReportPath(out.path.string(), list[2].scenario.name)) << Report("success", true);
  BenchAgentOptions o;
  o.inputs = {dir.path.string()};
  o.out = out.path.string();
  o.summarise_only = true;
  try {
    BenchAgent(o);
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("2 of 4"), std::string::npos) << what;
    EXPECT_NE(what.find(list[0].scenario.name), std::string::npos) << what;
    EXPECT_NE(what.find(list[3].scenario.name), std::string::npos) << what;
    EXPECT_EQ(what.find(list[1].scenario.name), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(out.path / "summary.json"));
  for (const int k : {0, 3})
    std::ofstream(ReportPath(out.path.string(), list[k].scenario.name))
        << Report("failure", false, "B_plan", "no plan");
  const BenchAgentResult r = BenchAgent(o);
  EXPECT_TRUE(r.summary_written);
  EXPECT_EQ(r.summary["all"]["runs"], 4);
  EXPECT_TRUE(fs::exists(out.path / "summary.json"));
  EXPECT_TRUE(fs::exists(out.path / "summary.png"));
}

TEST(GraspSets, VariantsSharingAnObjectShareASet) {
  TempDir dir;
  const auto list = MakeVariants(dir.path, 6, {"lift", "rotate_x", "heavy"});
  // one object: the heavy variants differ in mass only, which does not shape the grasps
  EXPECT_EQ(GraspSetsOf(list, "db").size(), 1u);
  TempDir other("_other");
  const auto slippery = MakeVariants(other.path, 4, {"lift", "slippery"});
  EXPECT_EQ(GraspSetsOf(slippery, "db").size(), 2u) << "friction shapes the grasps";
}

TEST(ChildRunner, AChildStoppedFromOutsideIsToldFromOneThatCrashedOrFailed) {
  // real children: killed by SIGTERM and SIGKILL (as a scheduler does), crashed by SIGSEGV, failed
  const std::string log =
      (fs::temp_directory_path() / ("wg_child_" + std::to_string(getpid()))).string();
  const std::vector<ChildJob> jobs = {{{"/bin/sh", "-c", "kill -TERM $$"}, log + "_0"},
                                      {{"/bin/sh", "-c", "kill -KILL $$"}, log + "_1"},
                                      {{"/bin/sh", "-c", "kill -SEGV $$"}, log + "_2"},
                                      {{"/bin/sh", "-c", "exit 3"}, log + "_3"}};
  std::vector<ChildResult> results(jobs.size());
  RunChildren(jobs, 2, [&](int i, const ChildResult& r) { results[i] = r; });
  EXPECT_TRUE(StoppedFromOutside(results[0])) << results[0].signal;
  EXPECT_TRUE(StoppedFromOutside(results[1])) << results[1].signal;
  EXPECT_FALSE(StoppedFromOutside(results[2])) << results[2].signal;
  EXPECT_FALSE(StoppedFromOutside(results[3]));
  EXPECT_EQ(results[3].exit_code, 3);
  for (std::size_t i = 0; i < jobs.size(); ++i) fs::remove(jobs[i].log_path);
}

}  // namespace
}  // namespace wg::benchmark
