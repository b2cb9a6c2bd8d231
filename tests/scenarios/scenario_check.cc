// A scenario test: runs `wrenchgrasp run` on a scenario file and checks its report against the
// scenario's expect: block. Usage: scenario_check WRENCHGRASP SCENARIO GRASP_DB_DIR REPORT
// Exit 0 when every expectation holds; 1 with one line per unmet expectation otherwise.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/error.h"
#include "core/scenario.h"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: scenario_check WRENCHGRASP SCENARIO GRASP_DB_DIR REPORT\n";
    return 2;
  }
  const std::string binary = argv[1], file = argv[2], db = argv[3], report = argv[4];
  wg::core::Scenario s;
  try {
    s = wg::core::LoadScenario(file);
  } catch (const wg::core::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  if (!s.expect) {
    std::cerr << file << ": no expect: block\n";
    return 2;
  }
  const std::string cmd = binary + " run " + file + " --grasp-db-dir " + db + " --report " + report;
  std::cout << cmd << "\n" << std::flush;
  const int status = std::system(cmd.c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == 2 || code == 3 || code < 0) {
    std::cerr << "run ended with exit code " << code << "\n";
    return 1;
  }
  std::ifstream in(report);
  if (!in) {
    std::cerr << "no report written at " << report << "\n";
    return 1;
  }
  const nlohmann::json r = nlohmann::json::parse(in);
  const wg::core::ExpectSpec& x = *s.expect;
  int failures = 0;
  auto check = [&](bool ok, const std::string& what) {
    std::cout << (ok ? "  ok     " : "  FAILED ") << what << "\n";
    failures += !ok;
  };
  const std::string outcome = r.at("outcome");
  check(outcome == x.outcome,
        "outcome " + outcome + " (expected " + x.outcome + ")" +
            (r.contains("reason") ? ": " + r["reason"].get<std::string>() : ""));
  check(code == (x.outcome == "success" ? 0 : 1), "exit code " + std::to_string(code));
  if (!x.failed_behaviour.empty()) {
    const std::string b = r.value("failed_behaviour", "none");
    check(b == x.failed_behaviour,
          "failed behaviour " + b + " (expected " + x.failed_behaviour + ")");
  }
  if (x.held) {
    const bool held = r.at("physics").at("held");
    check(held == *x.held, std::string("physics verdict held = ") + (held ? "true" : "false"));
  }
  // the estimate against the truth when B_env last looked (after a regrasp: the placed object):
  // bounds that catch a wrong truth or a wrong object, not the accuracy (perception_bench's); a
  // box 1.1 m from the camera is 28 mm off
  for (const nlohmann::json& p : r.at("perception")) {
    if (!p.value("localised", false)) continue;
    const double error_m = p["error"]["m"], error_deg = p["error"]["deg"];
    check(error_m < 0.05 && error_deg < 2, "perception error of " + p["object"].get<std::string>() +
                                               " " + std::to_string(1e3 * error_m) + " mm / " +
                                               std::to_string(error_deg) +
                                               " deg (under 50 mm / 2 deg)");
  }
  if (x.max_final_pose_error_m || x.max_final_pose_error_deg) {
    const nlohmann::json& e = r.at("physics").at("final_pose_error");
    const double m = e.at("m"), deg = e.at("deg");
    if (x.max_final_pose_error_m)
      check(m <= *x.max_final_pose_error_m,
            "final pose error " + std::to_string(1e3 * m) + " mm (at most " +
                std::to_string(1e3 * *x.max_final_pose_error_m) + " mm)");
    if (x.max_final_pose_error_deg)
      check(deg <= *x.max_final_pose_error_deg,
            "final pose error " + std::to_string(deg) + " deg (at most " +
                std::to_string(*x.max_final_pose_error_deg) + " deg)");
  }
  if (x.regrasp) {
    const bool regrasped = r.contains("regrasp") && r["regrasp"].value("placed", false);
    check(regrasped == *x.regrasp, std::string("regrasp ") +
                                       (regrasped ? "placed the object" : "none") + " (expected " +
                                       (*x.regrasp ? "one" : "none") + ")");
  }
  const bool chosen = r.contains("chosen_grasp");
  if (!x.grasp_face.empty() || !x.grasp_face_not.empty() || x.max_grasp_com_distance) {
    check(chosen, "a grasp was chosen");
    if (chosen) {
      const std::string face = r["chosen_grasp"]["face"];
      const double d = r["chosen_grasp"]["com_distance"];
      if (!x.grasp_face.empty())
        check(face == x.grasp_face,
              "chosen grasp on face " + face + " (expected " + x.grasp_face + ")");
      if (!x.grasp_face_not.empty())
        check(face != x.grasp_face_not,
              "chosen grasp on face " + face + " (expected not " + x.grasp_face_not + ")");
      if (x.max_grasp_com_distance)
        check(d <= *x.max_grasp_com_distance, "grasp centre " + std::to_string(d) +
                                                  " m from the centre of mass (max " +
                                                  std::to_string(*x.max_grasp_com_distance) + ")");
    }
  }
  return failures == 0 ? 0 : 1;
}
