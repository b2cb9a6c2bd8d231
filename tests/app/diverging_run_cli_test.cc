// A run whose physics diverges after the agent has planned: exit 3, and neither a report nor a
// video, nor a temporary file, is left. Needs the box's grasp set (the box_grasps fixture).
#include <gtest/gtest.h>

#include <string>

#include "app/outputs_cli.h"

namespace wg::testing {
namespace {

// With the box's grasp set at hand, the run gets through B_gengr and B_plan at t = 0 and the
// physics diverges in its first steps: exit 3, no report, no video, the database untouched.
TEST_F(OutputsCli, ADivergingRunWritesNoReportAndNoVideo) {
  const std::string scenario = DivergingScenario();
  const CliRun r = Exec("run " + scenario + " --grasp-db-dir " + WG_SCENARIO_GRASPS + " --report " +
                        Path("out/report.json") + " --video " + Path("out/run.mp4"));
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("simulation error"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("t = 0.00"), std::string::npos) << r.output;
  ExpectOnlyScenarioFiles(Entries(), r.output);
}

}  // namespace
}  // namespace wg::testing
