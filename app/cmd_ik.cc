// `wrenchgrasp ik`: every closed-form IK solution of the LWR for one target pose.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/flags.h"
#include "core/error.h"
#include "core/number_list.h"
#include "core/pose.h"
#include "planning/ik_lwr.h"
#include "robot/arm_model.h"

namespace wg::app {
namespace {

struct IkArgs {
  std::string pose;
  std::string frame = "flange";
  std::string in = "base";
  std::string base = "0 0 0 1 0 0 0";
  double free_increment = 0.01;
  double free_value = NAN;  // set: solve at this value only
  bool json = false;
};

nlohmann::json ToJson(const core::Vector7& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < 7; ++i) a.push_back(v(i));
  return a;
}

int Run(const IkArgs& args) {
  const core::Pose X_in = core::ParsePoseText(args.pose, "--pose");
  const core::Pose X_WB = core::ParsePoseText(args.base, "--base");
  const bool hand = args.frame == "hand";

  robot::ArmModelConfig config;
  config.hand_required = hand;
  const robot::ArmModel arm(config);
  planning::LwrIkOptions options;
  options.free_increment = args.free_increment;
  const planning::LwrIk ik(arm, options);

  // the target of the chosen frame in the arm base B
  const core::Pose X_Btarget = args.in == "world" ? X_WB.inverse() * X_in : X_in;
  const planning::IkFrame frame = hand ? planning::IkFrame::kHand : planning::IkFrame::kFlange;
  const core::Pose X_BF = ik.FlangeTarget(X_Btarget, frame);
  const planning::IkResult result =
      std::isnan(args.free_value) ? ik.SolveSweep(X_BF) : ik.Solve(X_BF, args.free_value);
  const std::string free_name = arm.chain().joint_names()[options.free_joint];

  if (args.json) {
    nlohmann::json out;
    out["ok"] = result.status.ok;
    out["reason"] = result.status.reason;
    out["frame"] = args.frame;
    out["in"] = args.in;
    out["X_WB"] = ToJson(core::Vector7FromPose(X_WB));
    out["target_in_base"] = ToJson(core::Vector7FromPose(X_Btarget));
    out["X_BF"] = ToJson(core::Vector7FromPose(X_BF));
    out["free_joint"] = free_name;
    out["free_increment"] = args.free_increment;
    if (!std::isnan(args.free_value)) out["free_value"] = args.free_value;
    out["joint_names"] = arm.chain().joint_names();
    nlohmann::json sols = nlohmann::json::array();
    for (const planning::IkSolution& s : result.solutions) {
      sols.push_back({{"q", ToJson(s.q)},
                      {"free_value", s.free_value},
                      {"cost", s.cost},
                      {"branch", s.branch}});
    }
    out["count"] = result.solutions.size();
    out["solutions"] = sols;
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "target (" << args.frame << ") in the arm base: ["
              << core::Vector7FromPose(X_Btarget).transpose() << "]  (x y z qw qx qy qz)\n"
              << "flange target X_BF: [" << core::Vector7FromPose(X_BF).transpose() << "]\n"
              << "free joint " << free_name
              << (std::isnan(args.free_value)
                      ? ", swept at " + std::to_string(args.free_increment) + " rad"
                      : " at " + std::to_string(args.free_value) + " rad")
              << "\n";
    if (!result.status.ok) {
      std::cout << "no solution: " << result.status.reason << "\n";
    } else {
      std::cout << result.solutions.size() << " solutions\n"
                << "    free     cost  branch  q [rad]\n";
      std::cout << std::fixed;
      for (const planning::IkSolution& s : result.solutions) {
        std::cout << std::setprecision(4) << std::setw(8) << s.free_value << " " << std::setw(8)
                  << s.cost << "  " << std::setw(6) << s.branch << " ";
        for (int i = 0; i < 7; ++i)
          std::cout << " " << std::setprecision(6) << std::setw(10) << s.q(i);
        std::cout << "\n";
      }
    }
  }
  return result.status.ok ? 0 : 1;
}

}  // namespace

void RegisterIk(CLI::App& root, Registry& registry) {
  auto args = std::make_shared<IkArgs>();
  CLI::App* sub = root.add_subcommand(
      "ik",
      "All closed-form IK solutions of the LWR 4+ for one pose, with the free joint arm_2_joint\n"
      "swept over its range (or fixed with --free-value). Prints each solution's free-joint "
      "value,\n"
      "IK cost (0 well inside the limits and away from the wrist singularity) and branch bits\n"
      "(1 elbow, 2 shoulder, 4 wrist). Exit 1 when there is no solution.");
  sub->add_option("--pose", args->pose, "target pose \"x y z qw qx qy qz\" [m, unit quaternion]")
      ->required();
  sub->add_option("--frame", args->frame,
                  "the frame the pose is of: flange (default) or hand (E, via X_FE)")
      ->check(CLI::IsMember({"flange", "hand"}));
  sub->add_option("--in", args->in, "the pose is in the arm base (default) or the world")
      ->check(CLI::IsMember({"base", "world"}));
  sub->add_option("--base", args->base,
                  "arm base pose in the world X_WB \"x y z qw qx qy qz\" for --in world; the "
                  "workcell does not supply it yet (default identity)");
  sub->add_option("--free-increment", args->free_increment, "free-joint step [rad] (default 0.01)")
      ->check(FiniteAbove(0, 1));
  sub->add_option("--free-value", args->free_value, "solve at this arm_2_joint value only [rad]")
      ->check(FiniteIn(-M_PI, M_PI));
  sub->add_flag("--json", args->json, "print one JSON document on stdout");
  registry.emplace_back(sub, [args] { return Run(*args); });
}

}  // namespace wg::app
