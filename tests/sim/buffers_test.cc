// MuJoCo 2.2 only warns when its contact or constraint buffers overflow and goes on with contacts
// dropped; the simulation must stop instead, naming the buffer. A workcell with tiny maxima
// provokes each overflow with the shipped lift-up scene (the box resting on the table).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/workcell_edits.h"
#include "core/scenario.h"
#include "sim/simulation.h"

namespace wg::sim {
namespace {

namespace fs = std::filesystem;

// The shipped scenario with its workcell's <size> replaced.
core::Scenario WithBufferSizes(const std::string& size_element, const fs::path& dir) {
  core::Scenario s = core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
  const std::string original = testing::ReadText(s.workcell);
  const std::string xml = testing::WithBufferSizes(original, size_element);
  EXPECT_NE(xml, original) << "the workcell has no <size> element";
  fs::create_directories(dir);
  s.workcell = (dir / "workcell.xml").string();
  std::ofstream(s.workcell) << xml;
  return s;
}

// The error of composing and stepping: an initial state that already overflows fails in the
// constructor, before any caller spends time on it.
std::string ErrorOfStepping(const core::Scenario& s) {
  try {
    Simulation sim(s);
    sim.StepFor(0.2);
  } catch (const SimulationError& e) {
    return e.what();
  }
  return "";
}

class Buffers : public ::testing::Test {
 protected:
  fs::path dir_ =
      fs::temp_directory_path() /
      ("wg_buffers_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       "_" + std::to_string(std::rand()));
  void TearDown() override { fs::remove_all(dir_); }
};

TEST_F(Buffers, ContactOverflowStopsTheSimulationNamingNconmax) {
  const std::string error =
      ErrorOfStepping(WithBufferSizes(R"(<size njmax="500" nconmax="1"/>)", dir_));
  EXPECT_NE(error.find("nconmax exceeded"), std::string::npos) << error;
}

TEST_F(Buffers, ConstraintOverflowStopsTheSimulationNamingNjmax) {
  const std::string error =
      ErrorOfStepping(WithBufferSizes(R"(<size njmax="6" nconmax="100"/>)", dir_));
  EXPECT_NE(error.find("njmax exceeded"), std::string::npos) << error;
}

TEST_F(Buffers, TheShippedSizesHoldTheRestingSceneWithRoomToSpare) {
  Simulation sim(core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml"));
  sim.StepFor(0.2);
  EXPECT_GT(sim.peak_contacts(), 0);
  EXPECT_LT(sim.peak_contacts() * 10, sim.model()->nconmax);
  EXPECT_LT(sim.peak_constraint_rows() * 10, sim.model()->njmax);
}

}  // namespace
}  // namespace wg::sim
