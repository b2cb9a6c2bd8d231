// `wrenchgrasp plan`: the manipulation planner (paper IV-C, steps 1-5) for a scenario, with the
// object poses the scenario gives (true poses; perception feeds them in `run`) and grasps from the
// command line, the grasp database (G_best by the task-oriented measure) or a default top grasp.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "agent/services.h"
#include "app/commands.h"
#include "app/flags.h"
#include "core/error.h"
#include "core/number_list.h"
#include "core/plan.h"
#include "core/scenario.h"
#include "grasp/grasp_database.h"
#include "grasp/task_selection.h"
#include "grasp/task_wrenches.h"
#include "planning/collision_world.h"
#include "planning/ik_lwr.h"
#include "planning/manipulation_planner.h"
#include "robot/arm_model.h"

namespace wg::app {
namespace {

using nlohmann::json;

struct PlanArgs {
  std::string scenario;
  std::string out;
  std::string grasp;  // X_OE "x y z qw qx qy qz"
  std::string q_pre, q_gr;
  std::string db;
  int max_grasps = 10;
  int seed = -1;  // < 0: the scenario's
  bool json = false;
};

planning::HandConfig ParseHand(const std::string& text, const std::string& option) {
  const std::vector<double> v = core::ParseNumberList(text, option, "", 4);
  return planning::HandConfig(v[0], v[1], v[2], v[3]);
}

json Vec(const Eigen::VectorXd& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

json Num(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

// G_best from the database by the task-oriented selection `run` makes (grasps whose hand would be
// in the workcell or out of reach take no part), best first, at most max_grasps.
std::vector<planning::SelectedGrasp> GraspsFromDatabase(const PlanArgs& a, const core::Scenario& s,
                                                        const core::ObjectSpec& o,
                                                        const planning::CollisionWorld& world,
                                                        const planning::LwrIk& ik) {
  grasp::GraspDatabase db(a.db, grasp::OpenMode::kReadOnly);
  db.RequireObject(o.name, o.size, o.friction);
  // only G_best is planned: the selection rebuilds the planes of the grasps that can reach it
  std::vector<grasp::GraspRecord> records = db.LoadGrasps(o.name, grasp::PlaneLoading::kDeferred);
  const core::Pose& X_WO = world.objects().at(world.FindObject(o.name)).X_WO;
  const grasp::WrenchMatrix W = grasp::ScenarioTaskWrenches(*s.task, o.mass, X_WO);
  const grasp::FeasibilityCheck feasibility = [&](const std::vector<grasp::GraspRecord>& G) {
    std::vector<core::Status> out;
    for (const grasp::GraspRecord& g : G)
      out.push_back(planning::CheckGraspInWorkcell(world, ik, X_WO, agent::PlannerGrasp(g, 0)));
    return out;
  };
  const grasp::TaskSelection sel = grasp::SelectForTask(records, W, s.planner.gamma, feasibility);
  spdlog::info("{}: {} grasps of '{}', G_best: {} with M >= {} x {:.4g}{}", a.db, records.size(),
               o.name, sel.G_best.size(), s.planner.gamma, sel.M_best,
               sel.status.ok ? "" : " (" + sel.status.reason + ")");
  std::vector<planning::SelectedGrasp> out;
  for (int i : sel.G_best) {
    if (static_cast<int>(out.size()) >= a.max_grasps) break;
    out.push_back(agent::PlannerGrasp(records[i], sel.M[i]));
  }
  return out;
}

int Run(const PlanArgs& a) {
  const core::Scenario scenario = core::LoadScenario(a.scenario);
  if (!scenario.task) throw core::InputError(scenario.file, "task", "the scenario has no task");
  const core::ObjectSpec* object = scenario.FindObject(scenario.task->object);
  if (!object)
    throw core::InputError(scenario.file, "task.object",
                           "'" + scenario.task->object + "' is not an object of the scenario");
  if (!a.db.empty() && !a.grasp.empty())
    throw core::InputError("--db", "", "give either --db or --grasp, not both");
  if (scenario.planner.free_joint != 2)
    throw core::InputError(scenario.file, "planner.free_joint",
                           "only 2 (arm_2_joint) is supported");

  robot::ArmModelConfig arm_config;
  arm_config.hand_required = true;
  const robot::ArmModel arm(arm_config);
  const planning::CollisionWorld world = planning::CollisionWorld::FromScenario(arm, scenario);
  planning::LwrIkOptions ik_options;
  ik_options.free_increment = scenario.planner.free_joint_increment;
  const planning::LwrIk ik(arm, ik_options);
  const int obj = world.FindObject(object->name);

  std::vector<planning::SelectedGrasp> grasps;
  std::string grasp_source;
  if (!a.db.empty()) {
    grasps = GraspsFromDatabase(a, scenario, *object, world, ik);
    grasp_source = "database";
  } else if (!a.grasp.empty()) {
    const std::vector<double> v = core::ParseNumberList(a.grasp, "--grasp", "", 7);
    const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
    if (!(q.norm() > 1e-9)) throw core::InputError("--grasp", "", "quaternion has zero norm");
    planning::SelectedGrasp g;
    g.X_OE = core::MakePose({v[0], v[1], v[2]}, q);
    g.q_pre << 0, 0.3, 0.3, 0.3;
    if (!a.q_pre.empty()) g.q_pre = ParseHand(a.q_pre, "--q-pre");
    g.q_gr = a.q_gr.empty() ? planning::ClosingContact(world, obj, g.X_OE, g.q_pre)
                            : ParseHand(a.q_gr, "--q-gr");
    grasps.push_back(g);
    grasp_source = "command line";
  } else {
    planning::SelectedGrasp g = planning::TopGrasp(world, obj);
    if (!a.q_pre.empty()) {
      g.q_pre = ParseHand(a.q_pre, "--q-pre");
      g.q_gr = planning::ClosingContact(world, obj, g.X_OE, g.q_pre);
    }
    if (!a.q_gr.empty()) g.q_gr = ParseHand(a.q_gr, "--q-gr");
    grasps.push_back(g);
    grasp_source = "default top grasp";
  }

  planning::ManipulationOptions options;
  options.seed = static_cast<unsigned>(a.seed >= 0 ? a.seed : scenario.seed);
  const planning::ManipulationPlanner planner(world, ik, options);
  const planning::ManipulationProblem problem =
      planning::ProblemFromScenario(scenario, world, grasps);
  const planning::ManipulationResult r = planner.Plan(problem);
  if (r.status.ok && !a.out.empty()) core::SavePlan(r.plan, a.out);

  if (a.json) {
    json out;
    out["ok"] = r.status.ok;
    out["reason"] = r.status.reason;
    out["scenario"] = scenario.name;
    out["object"] = object->name;
    out["grasp_source"] = grasp_source;
    out["seed"] = options.seed;
    out["best"] = r.best >= 0 ? json(r.outcomes[r.best].grasp_id) : json(nullptr);
    json outcomes = json::array();
    for (std::size_t k = 0; k < r.outcomes.size(); ++k) {
      const planning::GraspOutcome& o = r.outcomes[k];
      outcomes.push_back({{"id", o.grasp_id},
                          {"M", Num(o.M)},
                          {"ok", o.status.ok},
                          {"step", planning::StepName(o.failed_step)},
                          {"reason", o.status.reason},
                          {"ik_cost", Num(o.ik_cost)},
                          {"ik_solutions", o.ik_solutions},
                          {"ik_candidates_tried", o.candidates_tried},
                          {"X_OE", Vec(core::Vector7FromPose(grasps[k].X_OE))},
                          {"q_pre", Vec(grasps[k].q_pre)},
                          {"q_gr", Vec(grasps[k].q_gr)},
                          {"q_grasp", o.status.ok ? Vec(o.q_grasp) : json(nullptr)},
                          {"q_pregrasp", o.status.ok ? Vec(o.q_pregrasp) : json(nullptr)},
                          {"time",
                           {{"ik", o.time.ik},
                            {"rrt", o.time.rrt},
                            {"rrt_checks", o.time.rrt_checks},
                            {"checks", o.time.checks},
                            {"total", o.time.total}}}});
    }
    out["outcomes"] = outcomes;
    out["time"] = {{"ik", r.time.ik},
                   {"rrt", r.time.rrt},
                   {"rrt_checks", r.time.rrt_checks},
                   {"checks", r.time.checks},
                   {"total", r.time.total}};
    if (!a.out.empty() && r.status.ok) out["plan_file"] = a.out;
    out["plan"] = r.status.ok ? json::parse(core::PlanToJson(r.plan)) : json(nullptr);
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "scenario " << scenario.name << ", object " << object->name << ", "
              << grasps.size() << " grasp(s) from " << grasp_source << ", seed " << options.seed
              << "\n";
    std::cout << std::fixed << std::setprecision(3);
    for (const planning::GraspOutcome& o : r.outcomes) {
      std::cout << "  grasp " << o.grasp_id << " (M " << o.M << "): ";
      if (o.status.ok) {
        std::cout << "plan, IK cost " << o.ik_cost;
      } else {
        std::cout << "discarded at " << planning::StepName(o.failed_step) << ": "
                  << o.status.reason;
      }
      std::cout << "  [" << o.time.total * 1e3 << " ms: IK " << o.time.ik * 1e3 << ", RRT "
                << o.time.rrt * 1e3 << ", checks " << o.time.checks * 1e3 << "]\n";
    }
    if (r.status.ok) {
      std::cout << "best: grasp " << r.outcomes[r.best].grasp_id << ", " << r.plan.actions.size()
                << " actions:";
      for (const core::PlanAction& act : r.plan.actions) std::cout << " " << core::ActionName(act);
      std::cout << "\n";
      if (!a.out.empty()) std::cout << "plan written to " << a.out << "\n";
    } else {
      std::cout << "no plan: " << r.status.reason << "\n";
    }
  }
  return r.status.ok ? 0 : 1;
}

}  // namespace

void RegisterPlan(CLI::App& root, Registry& registry) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* sub = root.add_subcommand(
      "plan",
      "Manipulation planning (paper IV-C steps 1-5) for the scenario's task with the true object\n"
      "poses: per grasp, the best collision-free IK configuration at the grasp pose, a BiRRT\n"
      "joint path to a pre-grasp pose 8 cm back along the approach, the straight approach, "
      "closing\n"
      "with a squeeze, and the task path with the object attached. Prints each grasp's outcome\n"
      "(the failing step and why) and writes the plan with the lowest IK cost. Grasps: --grasp,\n"
      "--db (G_best by the task-oriented measure) or a default top grasp. Exit 1 when no grasp\n"
      "yields a plan.");
  sub->add_option("scenario", args->scenario, "scenario file (YAML)")->required();
  sub->add_option("--out", args->out, "write the plan here (YAML, or JSON for *.json)")
      ->check(OutputFile({".yaml", ".yml", ".json"}));
  sub->add_option("--grasp", args->grasp,
                  "one grasp: X_OE \"x y z qw qx qy qz\", the hand frame E in the object frame");
  sub->add_option("--q-pre", args->q_pre,
                  "preshape \"spread f1 f2 f3\" [rad] (default 0 0.3 0.3 0.3)");
  sub->add_option("--q-gr", args->q_gr,
                  "grasp configuration \"spread f1 f2 f3\" [rad] (default: where the closing "
                  "fingers first touch the object)");
  sub->add_option("--db", args->db,
                  "grasp database: G_best of the task object by M with the scenario's gamma");
  sub->add_option("--max-grasps", args->max_grasps, "plan at most this many of G_best (default 10)")
      ->check(IntegerIn(1, 100000));
  sub->add_option("--seed", args->seed, "RRT seed (default: the scenario's seed)")
      ->check(IntegerIn(0, kMaxSeed));
  sub->add_flag("--json", args->json, "print one JSON document on stdout");
  registry.emplace_back(sub, [args] { return Run(*args); });
}

}  // namespace wg::app
