#include "core/scenario_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/scenario_compare.h"
#include "core/scenario.h"

namespace wg::core {
namespace {

namespace fs = std::filesystem;

// A fresh folder under the system's temporary folder, removed at the end of the test.
struct TempDir {
  fs::path path =
      fs::temp_directory_path() / ("wg_writer_" + std::to_string(getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

Scenario WriteAndLoad(const Scenario& s, const fs::path& file, const ScenarioYamlOptions& o = {}) {
  std::ofstream(file) << ScenarioToYaml(s, o);
  return LoadScenario(file.string());
}

TEST(ScenarioWriter, EveryShippedScenarioRoundTrips) {
  TempDir dir;
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(WG_SOURCE_DIR) / "scenes")) {
    const std::string file = e.path().filename().string();
    if (e.path().extension() != ".yaml" || file.find(".plan.") != std::string::npos) continue;
    SCOPED_TRACE(file);
    const Scenario s = LoadScenario(e.path().string());
    wg::testing::ExpectSameScenario(s, WriteAndLoad(s, dir.path / file));
    ++n;
  }
  EXPECT_GE(n, 7);
}

// Fields the shipped files leave at defaults: explicit marker poses, tilted objects, object-frame
// wrenches with torques, durations, an empty wrench list, every expect field, odd numbers.
TEST(ScenarioWriter, UnusualFieldsRoundTrip) {
  TempDir dir;
  Scenario s = LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_rotate.yaml");
  s.name = "odd name 1";
  s.seed = 2147483647;
  s.robot.hand_q0 = Eigen::Vector4d(0.1, 0.2, 1.0 / 3.0, 0);
  s.camera = {"overview_cam", 320, 240};
  ObjectSpec& o = s.objects[0];
  o.X_WO.linear() = RotationFromRpy(0.3, -0.2, 2.9);
  o.X_WO.translation() = Eigen::Vector3d(0.1 + 0.2, -1e-7, 0.85);
  o.markers[1].face.clear();
  o.markers[1].X_OM.translation() = Eigen::Vector3d(0.01, 0.0, 0.1);
  o.markers[1].X_OM.linear() = RotationFromRpy(0, 0, 0.5);
  s.task->poses[1].duration = 2.5;
  s.task->wrenches.push_back(
      {false, (Vector6() << 1, -2, 3.25, 0.1, 0, -0.3).finished(), "object"});
  s.planner = {0.95, 4, 0.02, 0};
  s.verify_d_max = 12.5;
  s.verify_method = "distance";
  s.expect = ExpectSpec{"failure", "B_plan", false, "+z", "-x", 0.025, true, 0.0021, 0.45};
  s.task->tolerance = {0.0015, 0.25};
  wg::testing::ExpectSameScenario(s, WriteAndLoad(s, dir.path / "odd.yaml"));
  s.task->wrenches.clear();
  s.expect.reset();
  wg::testing::ExpectSameScenario(s, WriteAndLoad(s, dir.path / "odd.yaml"));
}

TEST(ScenarioWriter, TheDefaultToleranceIsNotWritten) {
  Scenario s = LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
  EXPECT_EQ(ScenarioToYaml(s).find("tolerance"), std::string::npos);
  s.task->tolerance.deg = 1;
  EXPECT_NE(ScenarioToYaml(s).find("  tolerance: {m: 0.002, deg: 1}\n"), std::string::npos)
      << ScenarioToYaml(s);
}

TEST(ScenarioWriter, WorkcellInsideTheFolderIsWrittenRelativeSoTheFolderCanMove) {
  TempDir dir;
  Scenario s = LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
  fs::copy_file(s.workcell, dir.path / "cell.xml");
  s.workcell = (dir.path / "cell.xml").string();
  const std::string text = ScenarioToYaml(s, {"", dir.path.string()});
  EXPECT_NE(text.find("workcell: \"cell.xml\""), std::string::npos) << text;
  const fs::path moved = dir.path.string() + "_moved";
  fs::rename(dir.path, moved);
  std::ofstream(moved / "s.yaml") << text;
  const Scenario back = LoadScenario((moved / "s.yaml").string());
  fs::rename(moved, dir.path);
  EXPECT_EQ(fs::path(back.workcell).filename(), "cell.xml");
  EXPECT_EQ(fs::path(back.workcell).parent_path().filename(), moved.filename());
}

TEST(ScenarioWriter, ShortestNumbersReadBackExactly) {
  EXPECT_EQ(ShortestNumber(0.06), "0.06");
  EXPECT_EQ(ShortestNumber(-0.0), "0");
  EXPECT_EQ(ShortestNumber(1e-7), "1e-07");
  for (const double v : {0.1 + 0.2, 1.0 / 3.0, -123.456e-10, 6.02214076e23})
    EXPECT_EQ(std::stod(ShortestNumber(v)), v);
}

}  // namespace
}  // namespace wg::core
