// `bench agent` end to end on two variants of lift_up sharing one object: the grasp pre-pass, the
// runs as child processes with their reports and logs, the summary and its PNG, resume, shards and
// --summarise-only. The agent may fail a variant: this checks the tool, not the success rate.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "common/run_command.h"
#include "common/without_timings.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

wg::testing::CommandResult Wg(const std::string& args) {
  return wg::testing::RunCommand(std::string(WG_BINARY) + " " + args + " 2>&1");
}

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

using wg::testing::WithoutTimings;

bool IsPngOfSize(const fs::path& p, uint32_t w, uint32_t h) {
  const std::string s = Read(p);
  if (s.size() < 24 || s.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || s.compare(12, 4, "IHDR") != 0)
    return false;
  const auto be = [&](int at) {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = v << 8 | uint8_t(s[at + i]);
    return v;
  };
  return be(16) == w && be(20) == h;
}

TEST(BenchAgent, RunsResumesShardsAndSummarises) {
  const fs::path dir = fs::temp_directory_path() / ("wg_bench_agent_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string v = (dir / "v").string(), out = (dir / "b").string(), db = WG_BENCH_GRASPS;
  const std::string base = std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml";
  auto r = Wg("scenarios vary " + base + " --n 2 --objects 1 --seed 1 --families lift --out " + v);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string bench = "bench agent " + v + " --out " + out + " --grasp-db-dir " + db;

  // the pre-pass alone: one grasp set for the two variants
  r = Wg(bench + " --generate-only --jobs 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("1 grasp sets"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out + "/reports"));

  r = Wg(bench + " --jobs 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("(0 generated)"), std::string::npos) << r.output;
  EXPECT_TRUE(std::regex_search(
      r.output, std::regex(R"(lift: \d/2 success, 95 % Wilson \[0\.\d\d, [01]\.\d\d\])")))
      << r.output;
  for (const char* name : {"lift_0000", "lift_0001"}) {
    const json report = json::parse(Read(out + "/reports/" + name + ".json"));
    EXPECT_TRUE(report.contains("physics")) << name;
    EXPECT_TRUE(fs::exists(out + "/logs/" + name + ".log")) << name;
    EXPECT_FALSE(fs::exists(out + "/logs/" + name + ".log.part")) << name;
  }
  const json summary = json::parse(Read(out + "/summary.json"));
  EXPECT_EQ(summary["scenarios"], 2);
  EXPECT_EQ(summary["families"]["lift"]["runs"], 2);
  EXPECT_EQ(summary["all"]["expected"]["success"]["runs"], 2);
  EXPECT_TRUE(IsPngOfSize(out + "/summary.png", 1200, 600));

  // resume: nothing left to run, the reports stay as they were
  const std::string report0 = Read(out + "/reports/lift_0000.json");
  r = Wg(bench + " --jobs 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("2 already had a report, 0 run"), std::string::npos) << r.output;
  EXPECT_EQ(Read(out + "/reports/lift_0000.json"), report0);

  // shards: 2/2 runs lift_0001 only and leaves the summary to the list's last report
  fs::remove_all(out);
  r = Wg(bench + " --shard 2/2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out + "/reports/lift_0001.json"));
  EXPECT_FALSE(fs::exists(out + "/reports/lift_0000.json"));
  EXPECT_FALSE(fs::exists(out + "/summary.json"));
  r = Wg(bench + " --summarise-only");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("lift_0000"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out + "/summary.json"));
  r = Wg(bench + " --shard 1/2");
  ASSERT_EQ(r.code, 0) << r.output;
  const json sharded = json::parse(Read(out + "/summary.json"));
  EXPECT_EQ(WithoutTimings(sharded), WithoutTimings(summary)) << "jobs and shards change nothing";
  r = Wg(bench + " --summarise-only");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("2 scenarios, summarised from their reports"), std::string::npos)
      << r.output;
  EXPECT_EQ(json::parse(Read(out + "/summary.json")), sharded);
  fs::remove_all(dir);
}

TEST(BenchAgent, BadInputExits2) {
  auto r = Wg("bench agent /nonexistent_dir --out /tmp/wg_bench_bad");
  EXPECT_EQ(r.code, 2) << r.output;
  r = Wg("bench agent " + std::string(WG_SOURCE_DIR) +
         "/scenes --out /tmp/wg_bench_bad --shard 3/2");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--shard"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists("/tmp/wg_bench_bad"));
}

}  // namespace
