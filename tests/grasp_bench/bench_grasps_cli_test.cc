// `bench grasps` and `bench merge` end to end on the ctest suite (bench/suites/small.yaml, 2
// cuboids x 2 task families): outputs, determinism across --jobs, shards merged equal one process,
// a kill then resume equals an uninterrupted run, a finished folder is not run again, and folders
// of another suite or missing shards are refused. The grasp sets are kept in
// build/bench_grasps_sets, so only the first run generates them (about a minute).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/probe_video.h"
#include "common/run_command.h"
#include "common/without_timings.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSuite = std::string(WG_SOURCE_DIR) + "/bench/suites/small.yaml";

wg::testing::CommandResult Wg(const std::string& args) {
  return wg::testing::RunCommand(std::string(WG_BINARY) + " " + args + " 2>&1");
}

std::string Grasps(const fs::path& out, const std::string& extra = "") {
  return "bench grasps " + kSuite + " --out " + out.string() + " --grasp-db-dir " +
         WG_BENCH_GRASP_SETS + " " + extra;
}

using wg::testing::WithoutTimings;

// The results file's lines with their timings removed, in file order.
std::vector<json> Results(const fs::path& dir) {
  std::ifstream in(dir / "results.jsonl");
  std::vector<json> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(WithoutTimings(json::parse(line)));
  return lines;
}

json Summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return WithoutTimings(json::parse(in));
}

// The reference run (`--jobs 2`) is made once, by the ctest fixture bench_grasps_reference, in
// WG_BENCH_REFERENCE; every test compares against it and works on copies, so the tests can run in
// parallel. Run alone (outside ctest), the suite makes the reference itself when it is missing.
class BenchGrasps : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_dir_ = WG_BENCH_REFERENCE;
    if (!fs::exists(reference_dir_ / "results.jsonl")) {
      const auto r = Wg(Grasps(reference_dir_, "--jobs 2"));
      ASSERT_EQ(r.code, 0) << r.output;
    }
    reference_ = Results(reference_dir_);
    dir_ = fs::temp_directory_path() / ("wg_bench_grasps_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  // A copy of the reference folder that a test may run commands on.
  static fs::path CopyOfReference(const std::string& name) {
    const fs::path copy = dir_ / name;
    fs::copy(reference_dir_, copy, fs::copy_options::recursive);
    return copy;
  }
  static fs::path dir_, reference_dir_;
  static std::vector<json> reference_;
};
fs::path BenchGrasps::dir_, BenchGrasps::reference_dir_;
std::vector<json> BenchGrasps::reference_;

TEST_F(BenchGrasps, WritesResultsSummaryAndPlots) {
  for (const char* f : {"results.jsonl", "summary.json", "strategies.png", "predictors.png"})
    EXPECT_TRUE(fs::exists(reference_dir_ / f)) << f;
  int cases = 0, trials = 0;
  for (const json& j : reference_) {
    cases += j["kind"] == "case";
    trials += j["kind"] == "trial";
  }
  EXPECT_EQ(cases, 4);
  EXPECT_GE(trials, 4 * 5);  // the sample of 4 plus at least one strategy's choice per case
  const json s = Summary(reference_dir_);
  EXPECT_EQ(s["cases"], 4);
  for (const char* strategy :
       {"task", "task-verified", "epsilon", "volume", "random", "first", "oracle"})
    EXPECT_EQ(s["strategies"][strategy]["all"]["cases"], 4) << strategy;
  // the oracle takes the best measured k* of the trialed grasps, which include every choice
  EXPECT_GE(s["strategies"]["oracle"]["all"]["held_run"],
            s["strategies"]["task"]["all"]["held_run"]);
  // the summary's protocol counts agree with the trial lines, counted here
  int not_made = 0, unstable = 0;
  for (const json& j : reference_) {
    if (j["kind"] != "trial") continue;
    const json& c = j["measured"]["closed"];
    not_made += !c["stalled"].get<bool>() || c["normal_force"].get<double>() <= 0;
    unstable += c["unstable"].get<bool>();
  }
  EXPECT_EQ(s["protocol"]["grasp_not_made"], not_made);
  EXPECT_EQ(s["protocol"]["unstable_after_release"], unstable);
  EXPECT_EQ(s["protocol"]["trials"], trials);
}

TEST_F(BenchGrasps, VideosOfTheMostSurprisingTrials) {
  const fs::path a = CopyOfReference("videos");
  const auto r = Wg(Grasps(a, "--videos 2"));
  ASSERT_EQ(r.code, 0) << r.output;
  int videos = 0;
  for (const auto& e : fs::directory_iterator(a / "videos")) {
    ++videos;
    // an independent reader finds an H.264 stream of at least a second at 30 frames/s
    const wg::testing::VideoProbe probe = wg::testing::ProbeVideo(e.path().string());
    EXPECT_EQ(probe.codec, "h264") << probe.output;
    EXPECT_EQ(probe.width, 640);
    EXPECT_GT(probe.frames, 30);
  }
  EXPECT_EQ(videos, 2);
  EXPECT_EQ(Results(a), reference_);  // recording changes no result
}

TEST_F(BenchGrasps, OneJobGivesTheSameResults) {
  ASSERT_EQ(Wg(Grasps(dir_ / "one", "--jobs 1")).code, 0);
  EXPECT_EQ(Results(dir_ / "one"), reference_);
  EXPECT_EQ(Summary(dir_ / "one"), Summary(reference_dir_));
}

TEST_F(BenchGrasps, ShardsMergedEqualOneProcess) {
  ASSERT_EQ(Wg(Grasps(dir_ / "s1", "--shard 1/2 --jobs 2")).code, 0);
  ASSERT_EQ(Wg(Grasps(dir_ / "s2", "--shard 2/2 --jobs 2")).code, 0);
  const auto partial =
      Wg("bench merge " + (dir_ / "s1").string() + " --out " + (dir_ / "m1").string());
  EXPECT_EQ(partial.code, 2) << partial.output;
  EXPECT_NE(partial.output.find("in none of the folders"), std::string::npos) << partial.output;
  const auto r = Wg("bench merge " + (dir_ / "s2").string() + " " + (dir_ / "s1").string() +
                    " --out " + (dir_ / "m").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(Results(dir_ / "m"), reference_);
  EXPECT_EQ(Summary(dir_ / "m"), Summary(reference_dir_));
}

TEST_F(BenchGrasps, AKillThenResumeEqualsAnUninterruptedRun) {
  const fs::path k = dir_ / "k";
  // kill -9 once the first case is in the partial file
  const std::string cmd = "(" + std::string(WG_BINARY) + " " + Grasps(k, "--jobs 1") +
                          " >/dev/null 2>&1 & pid=$!; while ! grep -q '\"kind\":\"case\"' " +
                          (k / "results.partial.jsonl").string() +
                          " 2>/dev/null; do sleep 0.05; done; kill -9 $pid; wait $pid; echo $?)";
  const auto killed = wg::testing::RunCommand(cmd);
  EXPECT_NE(killed.output.find("137"), std::string::npos) << killed.output;
  EXPECT_FALSE(fs::exists(k / "results.jsonl"));
  const auto r = Wg(Grasps(k, "--jobs 2"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("already done"), std::string::npos);
  EXPECT_EQ(Results(k), reference_);
}

TEST_F(BenchGrasps, AFinishedFolderRunsNothingAndAnotherSuiteIsRefused) {
  const fs::path a = CopyOfReference("finished");
  const auto again = Wg(Grasps(a, "--jobs 2"));
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("4 already done, 0 run"), std::string::npos) << again.output;
  EXPECT_EQ(Results(a), reference_);
  const fs::path other = dir_ / "other.yaml";
  {
    std::ifstream in(kSuite);
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    s.replace(s.find("seed: 7"), 7, "seed: 8");
    s.replace(s.find("../../scenes"), 12, std::string(WG_SOURCE_DIR) + "/scenes");
    std::ofstream(other) << "# a copy with another seed\n" << s;
  }
  const auto r = Wg("bench grasps " + other.string() + " --out " + (a).string() +
                    " --grasp-db-dir " + WG_BENCH_GRASP_SETS);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("another suite"), std::string::npos) << r.output;
}

}  // namespace
