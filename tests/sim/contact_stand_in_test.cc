// Contact stand-ins (core::kContactStandInGroup): a plane that gives MuJoCo a cheaper shape for the
// face of a solid holds what rests on it within the plane's size, and a contact beyond that size,
// where the solid ends, stops the simulation naming both geoms. A plane of another group is not a
// stand-in, and the shipped workcell's table face is one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "common/workcell_edits.h"
#include "core/scenario.h"
#include "core/workcell_conventions.h"
#include "sim/mujoco_handle.h"
#include "sim/simulation.h"

namespace wg::sim {
namespace {

namespace fs = std::filesystem;

// A ball dropped from 2 mm onto a plane of group `group` and half-size 0.1 x 0.1 m, `x` m from the
// plane's centre: what StandInContactOutside says once it rests, and its height.
struct Drop {
  std::string outside;
  double z = 0;
};
Drop DropBall(double x, int group) {
  const std::string xml =
      R"(<mujoco><worldbody>
      <geom name="face" type="plane" pos="1 2 0.5" size="0.1 0.1 0.1" group=")" +
      std::to_string(group) + R"("/>
      <body name="ball_body" pos=")" +
      std::to_string(1 + x) +
      R"( 2 0.552"><freejoint/><geom name="ball" type="sphere" size="0.05"/></body>
    </worldbody></mujoco>)";
  ModelPtr m = CompileModel(xml, {}, "inline");
  DataPtr d(mj_makeData(m.get()));
  Drop out;
  for (int i = 0; i < 500 && out.outside.empty(); ++i) {
    mj_step(m.get(), d.get());
    out.outside = StandInContactOutside(m.get(), d.get());
  }
  out.z = d->qpos[2];
  return out;
}

TEST(ContactStandIn, APlaneHoldsWhatRestsWithinItsSize) {
  const Drop within = DropBall(0.08, core::kContactStandInGroup);
  EXPECT_EQ(within.outside, "");
  // resting on the face: the ball's centre one radius above it, to MuJoCo's contact softness
  EXPECT_NEAR(within.z, 0.55, 0.002);
}

TEST(ContactStandIn, AContactBeyondItsSizeIsNamedWithBothGeoms) {
  const Drop beyond = DropBall(0.15, core::kContactStandInGroup);
  EXPECT_NE(beyond.outside.find("geom 'ball' (body 'ball_body') touched 'face'"), std::string::npos)
      << beyond.outside;
  EXPECT_NE(beyond.outside.find("beyond its half-size of 0.1 x 0.1 m"), std::string::npos)
      << beyond.outside;
}

TEST(ContactStandIn, APlaneOfAnotherGroupIsNotAStandIn) {
  EXPECT_EQ(DropBall(0.15, 0).outside, "");
}

// The shipped workcell's table face, raised to 1 m, cuts the arm beside the pedestal, 0.62 m from
// the face's centre and beyond its 0.35 m: the simulation stops as it is made, naming the face.
TEST(ContactStandIn, TheRobotBeyondTheTablesFaceStopsTheSimulation) {
  core::Scenario s = core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
  const std::string original = testing::ReadText(s.workcell);
  const std::string raised = std::regex_replace(
      original, std::regex(R"re((name="table_top_surface" type="plane" pos=)"0.62 0 0.75")re"),
      R"($1"0.62 0 1.0")");
  ASSERT_NE(raised, original) << "the workcell has no table_top_surface at the table's height";
  const fs::path dir = fs::temp_directory_path() / "wg_contact_stand_in_test";
  fs::create_directories(dir);
  s.workcell = (dir / "workcell.xml").string();
  std::ofstream(s.workcell) << raised;
  std::string error;
  try {
    Simulation sim(s);
    sim.StepFor(0.01);
  } catch (const SimulationError& e) {
    error = e.what();
  }
  fs::remove_all(dir);
  EXPECT_NE(error.find("touched 'table_top_surface'"), std::string::npos) << error;
  EXPECT_NE(error.find("(body 'arm_"), std::string::npos) << error;
  EXPECT_NE(error.find("beyond its half-size of 0.35 x 0.5 m"), std::string::npos) << error;
}

}  // namespace
}  // namespace wg::sim
