// Shared by the command-line tests of outputs: running the binary, a per-test folder, and
// scenarios whose workcell copy provokes what the physics must not survive.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "common/run_command.h"
#include "common/workcell_edits.h"

namespace wg::testing {

namespace fs = std::filesystem;

inline const std::string kScenes = std::string(WG_SOURCE_DIR) + "/scenes/";

struct CliRun {
  int code;
  std::string output;  // stdout and stderr
  double seconds;
};

inline CliRun Exec(const std::string& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = wg::testing::RunCommand(std::string(WG_BINARY) + " " + args + " 2>&1");
  return {r.code, r.output,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}

inline std::string ReadFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class OutputsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("wg_outputs_cli_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Everything below dir_, relative to it, sorted.
  std::vector<std::string> Entries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir_))
      out.push_back(fs::relative(e.path(), dir_).string());
    std::sort(out.begin(), out.end());
    return out;
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  // The lift-up scenario in dir_ (as <name>.yaml) on a copy of the workcell edited by `edit`, so
  // that a scenario file alone provokes what the physics must not survive.
  std::string ScenarioWithWorkcell(const std::string& name,
                                   const std::function<std::string(std::string)>& edit) const {
    const fs::path sub = dir_ / name;
    fs::create_directories(sub);
    std::ofstream(sub / "workcell.xml") << edit(ReadFile(kScenes + "workcell.xml"));
    fs::copy_file(kScenes + "lift_up.yaml", sub / "scenario.yaml");
    return (sub / "scenario.yaml").string();
  }
  // Contact buffer of one contact: the box resting on the table overflows it at once.
  std::string OverflowingScenario() const {
    return ScenarioWithWorkcell("overflow", [](const std::string& xml) {
      return wg::testing::WithBufferSizes(xml, R"(<size njmax="500" nconmax="1"/>)");
    });
  }
  // A hidden stiff spring: the first steps of physics diverge.
  std::string DivergingScenario() const {
    return ScenarioWithWorkcell("diverge", wg::testing::WithUnstableSpring);
  }

  fs::path dir_;
};

// No temporary or partial output anywhere below dir_: only the scenario folders the test made.
inline void ExpectOnlyScenarioFiles(const std::vector<std::string>& entries,
                                    const std::string& context) {
  for (const std::string& e : entries)
    EXPECT_TRUE(e.rfind("overflow", 0) == 0 || e.rfind("diverge", 0) == 0)
        << "left behind: " << e << "\n"
        << context;
}

}  // namespace wg::testing
