// The command line end to end: exit codes, messages naming the file and field, video frame counts.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/run_command.h"

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code;
  std::string output;  // stdout (and stderr unless merge_stderr is false)
};

CliRun Exec(const std::string& args, bool merge_stderr = true) {
  const auto r =
      wg::testing::RunCommand(std::string(WG_BINARY) + " " + args + (merge_stderr ? " 2>&1" : ""));
  return {r.code, r.output};
}

fs::path TempDir() {
  const fs::path d = fs::temp_directory_path() / ("wg_cli_test_" + std::to_string(getpid()));
  fs::create_directories(d);
  return d;
}

std::string Write(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

const std::string kScenes = std::string(WG_SOURCE_DIR) + "/scenes/";

std::string DefaultWith(const std::string& from, const std::string& to) {
  std::ifstream in(kScenes + "lift_up.yaml");
  std::string s((std::istreambuf_iterator<char>(in)), {});
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(Cli, BadScenariosExit2NamingTheFileAndTheField) {
  const fs::path d = TempDir();
  // scenarios written to the temp folder refer to the workcell by absolute path
  auto scenario = [&](const std::string& name, const std::string& text) {
    std::string t = text;
    const size_t at = t.find("workcell: workcell.xml");
    if (at != std::string::npos) t.replace(at, 22, "workcell: " + kScenes + "workcell.xml");
    return Write(d, name, t);
  };
  struct Case {
    std::string file, expect;
  };
  const Case cases[] = {
      {(d / "missing.yaml").string(), "missing.yaml: cannot open the scenario file"},
      {scenario("syntax.yaml", "name: [broken\n"), "syntax.yaml: YAML syntax error at line"},
      {scenario("no_mass.yaml", DefaultWith("    mass: 0.5\n", "")),
       "objects[0].mass: missing required field"},
      {scenario("typed.yaml", DefaultWith("mass: 0.5", "mass: heavy")),
       "objects[0].mass: has the wrong type"},
      {scenario("face.yaml", DefaultWith("face: +z", "face: top")),
       "objects[0].markers[1].face: unknown face 'top'"},
      {scenario("negative.yaml", DefaultWith("mass: 0.5", "mass: -0.5")),
       "objects[0].mass: must be a positive number"},
  };
  for (const Case& c : cases) {
    const CliRun r = Exec("sim " + c.file + " --duration 0.01");
    EXPECT_EQ(r.code, 2) << c.file << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.file << "\n" << r.output;
    EXPECT_NE(r.output.find(fs::path(c.file).filename().string()), std::string::npos) << r.output;
  }
  fs::remove_all(d);
}

TEST(Cli, BadPlansExit2NamingTheActionAndField) {
  const fs::path d = TempDir();
  struct Case {
    std::string text, expect;
  };
  const Case cases[] = {
      {"actions:\n  - Fly: {}\n", "actions[0]: unknown action 'Fly'"},
      {"actions:\n  - MoveJoint: {s_q: [{q: [0, 0, 0], t: 1}]}\n",
       "actions[0].MoveJoint.s_q[0].q: must be a list of 7"},
      {"actions:\n  - Grasp: {}\n  - MoveJoint: {s_q: [{q: [0,0,0,0,0,0,0], t: 1}, {q: "
       "[0,0,0,0,0,0,0], t: -1}]}\n",
       "actions[1].MoveJoint.s_q[1].t: segment durations must be positive"},
      {"actions:\n  - MoveTask: {s_r: [{pose: [0.5, 0, 1, 0, 0, 0, 0], t: 1}]}\n",
       "actions[0].MoveTask.s_r[0].pose: quaternion has zero norm"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const std::string plan = Write(d, "plan" + std::to_string(i++) + ".yaml", c.text);
    const CliRun r = Exec("sim " + kScenes + "lift_up.yaml --script " + plan);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << r.output;
  }
  fs::remove_all(d);
}

TEST(Cli, ScriptOutcomeIsTheExitCode) {
  const fs::path d = TempDir();
  const std::string in_air =
      Write(d, "air.yaml",
            "actions:\n  - MoveGripper: {q: [0, 1, 1, 1], qdot: [2, 2, 2, 2]}\n  - Grasp: {}\n");
  const CliRun fail = Exec("sim " + kScenes + "lift_up.yaml --script " + in_air + " --hold 0.1");
  EXPECT_EQ(fail.code, 1) << fail.output;
  EXPECT_NE(fail.output.find("action 1 (Grasp): finger F1 has no contact"), std::string::npos)
      << fail.output;
  const std::string move = Write(
      d, "move.yaml", "actions:\n  - MoveGripper: {q: [0, 0.5, 0.5, 0.5], qdot: [2, 2, 2, 2]}\n");
  const std::string log = (d / "log.csv").string();
  const CliRun ok =
      Exec("sim " + kScenes + "lift_up.yaml --script " + move + " --hold 0.2 --log " + log);
  EXPECT_EQ(ok.code, 0) << ok.output;
  std::ifstream in(log);
  std::string header;
  std::getline(in, header);
  for (const char* column :
       {"t,q0", "q_d6", "tracking_error", "hand_f3", "pad_palm", "est_fz", "true_tz", "obj_qz"})
    EXPECT_NE(header.find(column), std::string::npos) << column;
  fs::remove_all(d);
}

TEST(Cli, SimVideoHasDurationTimesFpsFrames) {
  const fs::path d = TempDir();
  const std::string video = (d / "v.mp4").string();
  const CliRun r = Exec("sim " + kScenes + "lift_up.yaml --duration 1.5 --fps 20 --video " + video);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto probe = wg::testing::RunCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height "
      "-of csv=p=0 " +
      video + " 2>&1");
  EXPECT_EQ(probe.output, "640,480,30\n");
  fs::remove_all(d);
}

TEST(Cli, PlannedDefaultScenarioIsExecutedBySimScriptAndLiftsTheBox) {
  // `plan` with the true object pose and the default top grasp, executed open-loop
  const fs::path d = TempDir();
  const std::string plan = (d / "plan.yaml").string(), report = (d / "sim.json").string();
  const CliRun p = Exec("plan " + kScenes + "lift_up.yaml --out " + plan);
  ASSERT_EQ(p.code, 0) << p.output;
  // --json: stdout is one JSON document and nothing else (logs go to stderr)
  const CliRun r =
      Exec("sim " + kScenes + "lift_up.yaml --script " + plan + " --json 2>/dev/null > " + report,
           false);
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(report);
  const nlohmann::json j = nlohmann::json::parse(in);  // throws (fails the test) on anything else
  EXPECT_EQ(j["plan"]["outcome"], "success");
  // 0.1 m asked, less the impedance sag under the load
  EXPECT_GT(j["objects"]["box"]["lifted_m"].get<double>(), 0.08) << j.dump();
  fs::remove_all(d);
}

TEST(Cli, HelpExplainsEverySubcommand) {
  const CliRun r = Exec("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* sub : {"run", "sim", "render", "perceive", "gws", "grasps", "ik", "plan"})
    EXPECT_NE(r.output.find(std::string("  ") + sub + " "), std::string::npos) << sub;
  const CliRun s = Exec("sim --help");
  EXPECT_NE(s.output.find("--script"), std::string::npos);
  EXPECT_EQ(Exec("no-such-command").code, 2);
}

}  // namespace
