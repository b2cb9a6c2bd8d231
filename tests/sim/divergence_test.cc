// A diverging simulation stops with SimulationError naming the simulated time at which the failing
// step began (MuJoCo resets the state, and with it the time, when it finds a bad one), whether the
// state is corrupted through the API or the model itself is unstable.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "common/workcell_edits.h"
#include "core/scenario.h"
#include "sim/simulation.h"

namespace wg::sim {
namespace {

namespace fs = std::filesystem;

core::Scenario LiftUp() {
  return core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
}

// The error of stepping `sim` for up to `seconds`, or "" when it ran through.
std::string ErrorOfStepping(Simulation& sim, double seconds) {
  try {
    sim.StepFor(seconds);
  } catch (const SimulationError& e) {
    return e.what();
  }
  return "";
}

// The box's free joint velocities.
double* BoxQvel(Simulation& sim) {
  const int j = mj_name2id(sim.model(), mjOBJ_JOINT, "box_joint");
  EXPECT_GE(j, 0);
  return sim.data()->qvel + sim.model()->jnt_dofadr[j];
}

TEST(Divergence, ANanVelocityStopsTheStepNamingTheTime) {
  Simulation sim(LiftUp());
  sim.StepFor(0.05);
  BoxQvel(sim)[2] = std::numeric_limits<double>::quiet_NaN();
  const std::string error = ErrorOfStepping(sim, 0.01);
  EXPECT_NE(error.find("QVEL"), std::string::npos) << error;
  EXPECT_NE(error.find("t = 0.05"), std::string::npos) << error;
}

TEST(Divergence, AHugeVelocityStopsTheStep) {
  Simulation sim(LiftUp());
  sim.StepFor(0.01);
  BoxQvel(sim)[0] = 1e11;  // above MuJoCo's mjMAXVAL (1e10)
  const std::string error = ErrorOfStepping(sim, 0.01);
  EXPECT_NE(error.find("diverged"), std::string::npos) << error;
  EXPECT_NE(error.find("t = 0.01"), std::string::npos) << error;
}

TEST(Divergence, AnUnstableModelStopsWithinAFewSteps) {
  // a stiff spring integrated explicitly (omega dt of about 300) grows by orders of magnitude a
  // step; the same workcell drives the command-line tests of divergence
  const fs::path dir =
      fs::temp_directory_path() / ("wg_divergence_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  core::Scenario s = LiftUp();
  const std::string xml = testing::WithUnstableSpring(testing::ReadText(s.workcell));
  s.workcell = (dir / "workcell.xml").string();
  std::ofstream(s.workcell) << xml;
  Simulation sim(s);
  const std::string error = ErrorOfStepping(sim, 0.1);
  fs::remove_all(dir);
  EXPECT_NE(error.find("diverged"), std::string::npos) << error;
  EXPECT_NE(error.find("t = 0.00"), std::string::npos) << error;
}

}  // namespace
}  // namespace wg::sim
