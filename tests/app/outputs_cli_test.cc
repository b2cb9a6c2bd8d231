// The command line refuses bad flag values and unusable output paths before any work (exit 2,
// naming the flag and the value), writes its outputs whole or not at all, and ends a diverging or
// overflowing simulation with exit 3, leaving no report, video, log, plot or temporary file.
#include "app/outputs_cli.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace wg::testing {
namespace {

TEST_F(OutputsCli, BadFlagValuesExit2NamingTheFlagAndTheValue) {
  fs::create_directories(dir_ / "folder.json");
  std::ofstream(dir_ / "plain") << "x";
  const std::string s = kScenes + "lift_up.yaml";
  const std::string db = Path("grasps.sqlite");
  struct Case {
    std::string args, flag, value;
  };
  const Case cases[] = {
      {"run " + s + " --jobs 0", "--jobs", "0"},
      {"run " + s + " --jobs 65", "--jobs", "65"},
      {"run " + s + " --max-time -1", "--max-time", "-1"},
      {"run " + s + " --max-time 0", "--max-time", "0"},
      {"run " + s + " --hold nan", "--hold", "nan"},
      {"run " + s + " --noise nan", "--noise", "nan"},
      {"run " + s + " --noise -1", "--noise", "-1"},
      {"run " + s + " --seed -1", "--seed", "-1"},
      {"run " + s + " --seed 18446744073709551615", "--seed", "18446744073709551615"},
      {"run " + s + " --fps inf", "--fps", "inf"},
      {"run " + s + " --width 0", "--width", "0"},
      {"run " + s + " --height 1e9", "--height", "1e9"},
      {"run " + s + " --report " + Path("x.txt"), "--report", "x.txt"},
      {"run " + s + " --report " + Path("folder.json"), "--report", "folder.json"},
      {"run " + s + " --report " + Path("plain/sub/r.json"), "--report", "plain"},
      {"run " + s + " --video " + Path("v.avi"), "--video", "v.avi"},
      {"run " + s + " --grasp-db-dir " + Path("plain"), "--grasp-db-dir", "plain"},
      {"grasps generate --scenario " + s + " --db " + db + " --jobs 0", "--jobs", "0"},
      {"grasps generate --scenario " + s + " --db " + db + " --spacing nan", "--spacing", "nan"},
      {"grasps generate --scenario " + s + " --db " + db + " --spacing 0", "--spacing", "0"},
      {"grasps generate --scenario " + s + " --db " + db + " --rolls 0 nan", "--rolls", "nan"},
      {"grasps generate --scenario " + s + " --db " + db + " --standoffs -0.1", "--standoffs",
       "-0.1"},
      {"grasps generate --scenario " + s + " --db " + db + " --close-velocity inf",
       "--close-velocity", "inf"},
      {"grasps generate --scenario " + s + " --db " + db + " --close-current 0", "--close-current",
       "0"},
      {"grasps generate --scenario " + s + " --db " + db + " --limit -1", "--limit", "-1"},
      {"grasps generate --scenario " + s + " --db " + db + " --batch 0", "--batch", "0"},
      {"grasps show --db " + db + " --id -1", "--id", "-1"},
      {"grasps evaluate --db " + db + " --scenario " + s + " --plot " + Path("p.jpg"), "--plot",
       "p.jpg"},
      {"grasps evaluate --db " + db + " --scenario " + s + " --top -1", "--top", "-1"},
      {"grasps benchmark --db " + db + " --scenario " + s + " --samples 2", "--samples", "2"},
      {"plan " + s + " --seed -1", "--seed", "-1"},
      {"plan " + s + " --seed 4294967296", "--seed", "4294967296"},
      {"plan " + s + " --max-grasps 0", "--max-grasps", "0"},
      {"plan " + s + " --out " + Path("plan.txt"), "--out", "plan.txt"},
      {"plan " + s + " --out " + Path("folder.json"), "--out", "folder.json"},
      {"sim " + s + " --width 0", "--width", "0"},
      {"sim " + s + " --log-rate nan", "--log-rate", "nan"},
  };
  for (const Case& c : cases) {
    const CliRun r = Exec(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.flag), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.value), std::string::npos) << c.args << "\n" << r.output;
    // refused while parsing: no model was compiled, nothing simulated
    EXPECT_LT(r.seconds, 10) << c.args;
  }
  EXPECT_EQ(Entries(), (std::vector<std::string>{"folder.json", "plain"}));
}

TEST_F(OutputsCli, AFolderAsReportFailsBeforeAnySimulationAndLeavesNothing) {
  fs::create_directories(dir_ / "report_dir");
  const CliRun r = Exec("run " + kScenes + "lift_up.yaml --grasp-db-dir " + Path("grasps") +
                        " --report " + Path("report_dir"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--report"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("is a folder"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("B_env"), std::string::npos) << r.output;
  EXPECT_LT(r.seconds, 10);
  EXPECT_EQ(Entries(), std::vector<std::string>{"report_dir"});
}

TEST_F(OutputsCli, ADivergingSimExits3NamingTheTimeAndLeavesNoVideoLogOrPlot) {
  const std::string scenario = DivergingScenario();
  const CliRun r = Exec("sim " + scenario + " --duration 1 --video " + Path("out/v.mp4") +
                        " --log " + Path("out/log.csv") + " --plot " + Path("out/plot.png"));
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("simulation error"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("diverged"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("t = 0.00"), std::string::npos) << r.output;
  ExpectOnlyScenarioFiles(Entries(), r.output);
}

TEST_F(OutputsCli, AContactBufferOverflowExits3ForSimAndRunAndLeavesNothing) {
  const std::string scenario = OverflowingScenario();
  const CliRun sim = Exec("sim " + scenario + " --duration 0.2 --video " + Path("out/v.mp4"));
  EXPECT_EQ(sim.code, 3) << sim.output;
  EXPECT_NE(sim.output.find("nconmax exceeded"), std::string::npos) << sim.output;
  EXPECT_NE(sim.output.find("t = 0"), std::string::npos) << sim.output;
  const CliRun run = Exec("run " + scenario + " --grasp-db-dir " + Path("grasps") + " --report " +
                          Path("out/report.json") + " --video " + Path("out/run.mp4"));
  EXPECT_EQ(run.code, 3) << run.output;
  EXPECT_NE(run.output.find("nconmax exceeded"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("success"), std::string::npos) << run.output;
  ExpectOnlyScenarioFiles(Entries(), sim.output + run.output);
}

TEST_F(OutputsCli, AFailedPlanWritesNoPlanFile) {
  // the shipped out-of-reach scenario: no grasp of it yields a plan (exit 1)
  const CliRun r = Exec("plan " + kScenes + "out_of_reach.yaml --out " + Path("out/plan.yaml"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(Entries().empty()) << r.output;
  // a successful one writes it whole, and nothing else
  const CliRun ok = Exec("plan " + kScenes + "lift_up.yaml --out " + Path("out/plan.json"));
  ASSERT_EQ(ok.code, 0) << ok.output;
  EXPECT_EQ(Entries(), (std::vector<std::string>{"out", "out/plan.json"}));
  EXPECT_NE(ReadFile(dir_ / "out" / "plan.json").find("\"actions\""), std::string::npos);
}

}  // namespace
}  // namespace wg::testing
