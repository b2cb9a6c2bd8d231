// A scenario whose object starts inside the table, below the floor, behind a wall or inside another
// object is bad input naming the object and what it is inside; every shipped scenario starts clear.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "common/workcell_edits.h"
#include "core/error.h"
#include "core/plan.h"
#include "core/scenario.h"
#include "sim/simulation.h"

namespace wg::sim {
namespace {

core::Scenario LiftUp() {
  return core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
}

std::string ErrorOf(const core::Scenario& s) {
  try {
    Simulation sim(s);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneSanity, AnObjectInsideTheTableIsRejected) {
  core::Scenario s = LiftUp();
  // 2 cm into the 5 cm table top (the table touches an object's corner spheres, see
  // sim/scene_composer.cc ObjectContacts: sunk a whole table thickness they would be outside it)
  s.objects[0].X_WO.translation().z() -= 0.02;
  const std::string error = ErrorOf(s);
  EXPECT_NE(error.find("objects[0].pose: object 'box' starts"), std::string::npos) << error;
  EXPECT_NE(error.find("table_top"), std::string::npos) << error;
}

// A user's workcell may keep its table in the worldbody, as the shipped one did before its solids
// moved into static bodies: the check finds it there too.
TEST(SceneSanity, AnObjectInsideATableOfTheWorldbodyIsRejected) {
  core::Scenario s = LiftUp();
  const std::string original = testing::ReadText(s.workcell);
  const std::string flat = std::regex_replace(
      original, std::regex(R"(<body name="table_top_body">([\s\S]*?)</body>)"), "$1");
  ASSERT_NE(flat, original) << "the workcell has no table_top_body";
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "wg_scene_sanity_worldbody_table";
  std::filesystem::create_directories(dir);
  s.workcell = (dir / "workcell.xml").string();
  std::ofstream(s.workcell) << flat;
  s.objects[0].X_WO.translation().z() -= 0.02;
  const std::string error = ErrorOf(s);
  EXPECT_NE(error.find("objects[0].pose: object 'box' starts"), std::string::npos) << error;
  EXPECT_NE(error.find("table_top"), std::string::npos) << error;
  std::filesystem::remove_all(dir);
}

TEST(SceneSanity, AnObjectBelowTheFloorIsRejected) {
  core::Scenario s = LiftUp();
  s.objects[0].X_WO.translation() = Eigen::Vector3d(1.5, 0.5, -0.05);
  const std::string error = ErrorOf(s);
  EXPECT_NE(error.find("floor"), std::string::npos) << error;
}

// the walls are half-spaces (scenes/workcell.xml): behind one is inside it, however far
TEST(SceneSanity, AnObjectBehindAWallIsRejected) {
  for (const auto& [where, wall] : {std::pair{Eigen::Vector3d(0.3, 1.6, 0.2), "wall_side"},
                                    std::pair{Eigen::Vector3d(-2.5, 0, 0.2), "wall_back"}}) {
    core::Scenario s = LiftUp();
    s.objects[0].X_WO.translation() = where;
    const std::string error = ErrorOf(s);
    EXPECT_NE(error.find("objects[0].pose: object 'box' starts"), std::string::npos) << error;
    EXPECT_NE(error.find(wall), std::string::npos) << error;
  }
}

TEST(SceneSanity, OverlappingObjectsAreRejected) {
  core::Scenario s = LiftUp();
  core::ObjectSpec other = s.objects[0];
  other.name = "other";
  other.markers.clear();
  other.X_WO.translation().x() += 0.03;  // half a box width: the two overlap by 3 cm
  s.objects.push_back(other);
  const std::string error = ErrorOf(s);
  EXPECT_NE(error.find("starts"), std::string::npos) << error;
  EXPECT_TRUE(error.find("'box'") != std::string::npos ||
              error.find("'other'") != std::string::npos)
      << error;
}

TEST(SceneSanity, AnArmStartOutsideTheJointRangesIsRejected) {
  core::Scenario s = LiftUp();
  s.robot.q0(3) = 2.5;  // the LWR's fourth joint turns +-120 deg = +-2.094 rad
  const std::string error = ErrorOf(s);
  EXPECT_NE(error.find("robot.q0: element 3"), std::string::npos) << error;
  EXPECT_NE(error.find("outside its range"), std::string::npos) << error;
}

TEST(SceneSanity, PlanJointTargetsOutsideTheRangesAreRejectedBeforeRunning) {
  const Simulation sim(LiftUp());
  core::Plan plan = core::ParsePlan(
      "actions:\n  - MoveJoint: {s_q: [{q: [0, 0.5, 0, -1, 0, 1, 0], t: 1}, {q: [0, 0.5, 0, -1, "
      "10, 1, 0], t: 1}]}\n",
      "p.yaml");
  try {
    sim.CheckPlanJointTargets(plan, "p.yaml");
    FAIL() << "a joint target of 10 rad was accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field(), "actions[0].MoveJoint.s_q[1].q");
    EXPECT_NE(std::string(e.what()).find("element 4"), std::string::npos) << e.what();
  }
  // the shipped hand-written plans are within range
  for (const char* name : {"lift_up_top_grasp", "lift_rotate_side_grasp"}) {
    const std::string path = std::string(WG_SOURCE_DIR) + "/scenes/" + name + ".plan.yaml";
    EXPECT_NO_THROW(sim.CheckPlanJointTargets(core::LoadPlan(path), path)) << name;
  }
}

TEST(SceneSanity, EveryShippedScenarioStartsClear) {
  namespace fs = std::filesystem;
  int checked = 0;
  for (const auto& e : fs::directory_iterator(fs::path(WG_SOURCE_DIR) / "scenes")) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".yaml" || name.find(".plan.") != std::string::npos) continue;
    EXPECT_EQ(ErrorOf(core::LoadScenario(e.path().string())), "") << name;
    ++checked;
  }
  EXPECT_GE(checked, 7);
}

}  // namespace
}  // namespace wg::sim
