// The manipulation planner (paper steps 1-5) on the default scenario with the default top grasp:
// the action sequence, the approach and task poses reached by FK, per-grasp failures as values,
// and the selection among grasps.
#include "planning/manipulation_planner.h"

#include <gtest/gtest.h>

#include <iostream>

#include "core/plan.h"
#include "core/scenario.h"

namespace wg::planning {
namespace {

const std::string kScenario = std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml";

class Manipulation : public ::testing::Test {
 protected:
  Manipulation()
      : scenario_(core::LoadScenario(kScenario)),
        arm_([] {
          robot::ArmModelConfig c;
          c.hand_required = true;
          return robot::ArmModel(c);
        }()),
        world_(CollisionWorld::FromScenario(arm_, scenario_)),
        ik_(arm_),
        planner_(world_, ik_) {}

  core::Scenario scenario_;
  robot::ArmModel arm_;
  CollisionWorld world_;
  LwrIk ik_;
  ManipulationPlanner planner_;
};

TEST_F(Manipulation, DefaultScenarioWithTopGraspYieldsThePaperPlan) {
  const SelectedGrasp g = TopGrasp(world_, 0);
  const ManipulationProblem problem = ProblemFromScenario(scenario_, world_, {g});
  const ManipulationResult r = planner_.Plan(problem);
  ASSERT_TRUE(r.status.ok) << r.status.reason;
  ASSERT_EQ(r.best, 0);
  const GraspOutcome& o = r.outcomes[0];
  EXPECT_EQ(o.failed_step, PlanStep::kNone);
  EXPECT_GE(o.ik_cost, 0);

  const std::vector<core::PlanAction>& a = r.plan.actions;
  ASSERT_EQ(a.size(), 7u);
  const std::vector<std::string> names = {"MoveGripper", "MoveJoint", "MoveTask", "MoveGripper",
                                          "MoveGripper", "Grasp",     "MoveTask"};
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(core::ActionName(a[i]), names[i]) << i;

  const auto& preshape = std::get<core::MoveGripperAction>(a[0]);
  EXPECT_TRUE(preshape.q.isApprox(g.q_pre));
  // the joint path ends at the pre-grasp configuration, at rest, and E is retreated there
  const auto& move = std::get<core::MoveJointAction>(a[1]);
  ASSERT_FALSE(move.s_q.empty());
  EXPECT_TRUE(move.s_q.back().q.isApprox(o.q_pregrasp));
  EXPECT_TRUE(move.s_q.back().qdot.isZero());
  EXPECT_LE(PeakVelocityRatio(scenario_.robot.q0, move.s_q, arm_.velocity_limits()), 0.5 + 1e-9);
  const core::Pose X_WE_grasp = world_.objects()[0].X_WO * g.X_OE;
  const core::Pose X_WE_pre = world_.HandPose(o.q_pregrasp);
  EXPECT_NEAR((X_WE_pre.translation() - X_WE_grasp.translation()).norm(), 0.08, 1e-6);
  EXPECT_NEAR((X_WE_grasp.inverse() * X_WE_pre).translation().z(), -0.08, 1e-6);
  // the approach reaches the grasp pose, and the grasp configuration's FK is that pose
  const auto& approach = std::get<core::MoveTaskAction>(a[2]);
  ASSERT_EQ(approach.s_r.size(), 1u);
  EXPECT_LT(core::ComparePoses(approach.s_r[0].X_WE, X_WE_grasp).position, 1e-9);
  EXPECT_LT(core::ComparePoses(world_.HandPose(o.q_grasp), X_WE_grasp).position, 1e-6);
  EXPECT_GE(approach.s_r[0].t, 0.08 / 0.05 - 1e-9);  // at most 5 cm/s
  // closing: first to 0.1 rad short of q_gr, every finger arriving at once, then the squeeze
  // beyond q_gr at one speed, below the breakaway current
  const auto& reach = std::get<core::MoveGripperAction>(a[3]);
  const auto& close = std::get<core::MoveGripperAction>(a[4]);
  for (int f = 1; f < 4; ++f) {
    EXPECT_NEAR(reach.q(f), g.q_gr(f) - 0.1, 1e-9);
    EXPECT_NEAR((reach.q(f) - g.q_pre(f)) / reach.qdot(f),
                (reach.q(1) - g.q_pre(1)) / reach.qdot(1), 1e-9);
    EXPECT_LE(reach.qdot(f), 0.5 + 1e-12);
    EXPECT_NEAR(close.q(f), g.q_gr(f) + 0.35, 1e-9);
    EXPECT_EQ(close.qdot(f), 0.5);
    EXPECT_LT(close.current(f), 1.0);
    EXPECT_LT(reach.current(f), 1.0);
  }
  // the task: every waypoint is X_WO_k X_OE, and the IK-checked configurations' FK reaches it
  const auto& carry = std::get<core::MoveTaskAction>(a[6]);
  const std::vector<core::Pose> X_WO_task = problem.X_WO_task;
  ASSERT_EQ(carry.s_r.size(), X_WO_task.size());
  for (std::size_t k = 0; k < X_WO_task.size(); ++k) {
    const core::PoseError e = core::ComparePoses(carry.s_r[k].X_WE, X_WO_task[k] * g.X_OE);
    EXPECT_LT(e.position, 1e-9);
    EXPECT_LT(e.rotation, 1e-9);
  }
  ASSERT_GE(o.q_task.size(), 2u);
  const core::PoseError end =
      core::ComparePoses(world_.HandPose(o.q_task.back()), X_WO_task.back() * g.X_OE);
  EXPECT_LT(end.position, 1e-6);
  EXPECT_LT(end.rotation, 1e-6);
  // the lift is 0.1 m at most 5 cm/s
  EXPECT_GE(carry.s_r[0].t, 0.1 / 0.05 - 1e-9);

  // the plan survives the file format
  const core::Plan back = core::ParsePlan(core::PlanToYaml(r.plan), "test");
  EXPECT_EQ(back.actions.size(), a.size());
}

TEST_F(Manipulation, SameSeedSamePlan) {
  const ManipulationProblem p = ProblemFromScenario(scenario_, world_, {TopGrasp(world_, 0)});
  EXPECT_EQ(core::PlanToYaml(planner_.Plan(p).plan), core::PlanToYaml(planner_.Plan(p).plan));
}

TEST_F(Manipulation, FailingGraspsAreDiscardedWithStepAndReasonAndTheBestPlanWins) {
  SelectedGrasp top = TopGrasp(world_, 0);
  top.id = 1;
  top.M = 0.5;
  // E deep inside the table below the object: unreachable without collision
  SelectedGrasp below = top;
  below.id = 2;
  below.X_OE.translation() << 0, 0, -0.3;
  // the same grasp again with a higher M: equal IK cost, so M decides
  SelectedGrasp better = top;
  better.id = 3;
  better.M = 0.9;
  // every grasp planned, for the report (by default planning stops once none left can win)
  ManipulationOptions all;
  all.extra_alternatives = -1;
  const ManipulationResult r =
      ManipulationPlanner(world_, ik_, all)
          .Plan(ProblemFromScenario(scenario_, world_, {top, below, better}));
  ASSERT_TRUE(r.status.ok) << r.status.reason;
  ASSERT_EQ(r.outcomes.size(), 3u);
  EXPECT_TRUE(r.outcomes[0].status.ok);
  EXPECT_FALSE(r.outcomes[1].status.ok);
  EXPECT_EQ(r.outcomes[1].failed_step, PlanStep::kGraspIk) << r.outcomes[1].status.reason;
  EXPECT_FALSE(r.outcomes[1].status.reason.empty());
  EXPECT_TRUE(r.outcomes[1].plan.actions.empty());
  EXPECT_TRUE(r.outcomes[2].status.ok);
  EXPECT_EQ(r.outcomes[0].ik_cost, r.outcomes[2].ik_cost);
  EXPECT_EQ(r.best, 2);

  // only the failing grasp: no plan, the reason names the grasp and the step
  const ManipulationResult none = planner_.Plan(ProblemFromScenario(scenario_, world_, {below}));
  EXPECT_FALSE(none.status.ok);
  EXPECT_NE(none.status.reason.find("grasp 2: grasp_ik"), std::string::npos) << none.status.reason;
  EXPECT_TRUE(none.plan.actions.empty());
}

TEST_F(Manipulation, PlanningStopsWhenNoGraspLeftCanWinAndChoosesAsIfAllWerePlanned) {
  // grasps about the box's top at several rolls and a side grasp: their IK costs differ
  std::vector<SelectedGrasp> grasps;
  for (int k = 0; k < 6; ++k) {
    SelectedGrasp g = TopGrasp(world_, 0);
    g.id = k + 1;
    g.M = 0.5 + 0.05 * k;
    g.X_OE.linear() = g.X_OE.linear() * Eigen::AngleAxisd(0.5 * k, Eigen::Vector3d::UnitZ());
    grasps.push_back(g);
  }
  const ManipulationProblem problem = ProblemFromScenario(scenario_, world_, grasps);
  ManipulationOptions all_options;
  all_options.extra_alternatives = -1;
  const ManipulationPlanner all_planner(world_, ik_, all_options);
  const ManipulationResult all = all_planner.Plan(problem);
  const ManipulationResult needed = planner_.Plan(problem);
  ASSERT_TRUE(all.status.ok) << all.status.reason;
  ASSERT_TRUE(needed.status.ok) << needed.status.reason;
  // the paper's rule picks the same grasp and the same plan either way
  EXPECT_EQ(needed.best, all.best);
  EXPECT_EQ(core::PlanToJson(needed.plan), core::PlanToJson(all.plan));
  int planned = 0, skipped = 0;
  for (size_t k = 0; k < needed.outcomes.size(); ++k) {
    const GraspOutcome& o = needed.outcomes[k];
    EXPECT_EQ(o.grasp_id, grasps[k].id);
    if (o.planned) {
      ++planned;
      EXPECT_EQ(o.status.ok, all.outcomes[k].status.ok) << k;
      EXPECT_EQ(o.ik_cost, all.outcomes[k].ik_cost) << k;
    } else {
      ++skipped;
      EXPECT_FALSE(o.status.ok);
      EXPECT_NE(o.status.reason.find("not planned"), std::string::npos) << o.status.reason;
      // a skipped grasp could not have beaten the chosen one
      EXPECT_GE(all.outcomes[k].ik_cost, all.outcomes[all.best].ik_cost) << k;
    }
  }
  EXPECT_GE(planned, 1);
  std::cout << planned << " of " << grasps.size() << " grasps planned, " << skipped << " skipped\n";
  for (const GraspOutcome& o : all.outcomes) EXPECT_TRUE(o.planned);
}

// A task with a user wrench holds the hand still at each task pose while it acts (a dwell of the
// window's length after the task-pose waypoint); everything else of the plan is the gravity-only
// plan's, and a gravity-only task gets no dwell.
TEST_F(Manipulation, UserWrenchesAddADwellAtEachTaskPoseAndNothingElse) {
  const SelectedGrasp g = TopGrasp(world_, 0);
  const ManipulationResult plain = planner_.Plan(ProblemFromScenario(scenario_, world_, {g}));
  core::Scenario pushed = scenario_;
  core::TaskWrenchSpec push;
  push.wrench << 0, 10, 0, 0, 0, 0;
  pushed.task->wrenches.push_back(push);
  const ManipulationResult dwelling = planner_.Plan(ProblemFromScenario(pushed, world_, {g}));
  ASSERT_TRUE(plain.status.ok) << plain.status.reason;
  ASSERT_TRUE(dwelling.status.ok) << dwelling.status.reason;
  const auto& a = plain.plan.actions;
  const auto& b = dwelling.plan.actions;
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i + 1 < a.size(); ++i) {
    core::Plan pa, pb;
    pa.actions = {a[i]};
    pb.actions = {b[i]};
    EXPECT_EQ(core::PlanToJson(pa), core::PlanToJson(pb)) << i;
  }
  const auto& carry = std::get<core::MoveTaskAction>(a.back());
  const auto& carry_pushed = std::get<core::MoveTaskAction>(b.back());
  ASSERT_EQ(carry.s_r.size(), scenario_.task->poses.size());
  ASSERT_EQ(carry_pushed.s_r.size(), 2 * scenario_.task->poses.size());
  EXPECT_EQ(carry_pushed.s_r[0].t, carry.s_r[0].t);
  EXPECT_TRUE(carry_pushed.s_r[0].X_WE.isApprox(carry.s_r[0].X_WE));
  EXPECT_TRUE(carry_pushed.s_r[1].X_WE.isApprox(carry.s_r[0].X_WE));
  EXPECT_DOUBLE_EQ(carry_pushed.s_r[1].t, 2.0);  // ramp on 0.5 s, hold 1 s, ramp off 0.5 s
}

// A regrasp's placement (agent/regrasp.h): up, turned a quarter about world z, set down. With
// `release` the plan goes on where the carry ends: the hand opens to its preshape, backs away along
// -z_E and the arm returns to where it started; without it, the plan is the same up to the carry.
TEST_F(Manipulation, AReleasingPlanOpensBacksAwayAndReturnsToTheStart) {
  core::TaskSpec place;
  place.object = scenario_.task->object;
  place.poses = {{Eigen::Vector3d(0, 0, 0.03), Eigen::Vector3d::UnitZ(), 0, 0},
                 {Eigen::Vector3d(0, 0, 0.03), Eigen::Vector3d::UnitZ(), 90, 0},
                 {Eigen::Vector3d(0, 0, 0.002), Eigen::Vector3d::UnitZ(), 90, 0}};
  place.wrenches = scenario_.task->wrenches;
  const SelectedGrasp g = TopGrasp(world_, 0);
  ManipulationProblem problem = ProblemFromTask(scenario_.file, place, world_, {g});
  problem.q_start = scenario_.robot.q0;
  problem.hand_start = scenario_.robot.hand_q0;
  const ManipulationResult kept = planner_.Plan(problem);
  problem.release = true;
  const ManipulationResult released = planner_.Plan(problem);
  ASSERT_TRUE(kept.status.ok) << kept.status.reason;
  ASSERT_TRUE(released.status.ok) << released.status.reason;
  const auto& a = kept.plan.actions;
  const auto& b = released.plan.actions;
  ASSERT_EQ(b.size(), a.size() + 3);
  for (size_t i = 0; i < a.size(); ++i) {
    core::Plan pa, pb;
    pa.actions = {a[i]};
    pb.actions = {b[i]};
    EXPECT_EQ(core::PlanToJson(pa), core::PlanToJson(pb)) << i;
  }
  const auto& open = std::get<core::MoveGripperAction>(b[a.size()]);
  EXPECT_TRUE(open.q.isApprox(g.q_pre));
  const auto& carry = std::get<core::MoveTaskAction>(a.back());
  const auto& back_off = std::get<core::MoveTaskAction>(b[a.size() + 1]);
  ASSERT_EQ(back_off.s_r.size(), 1u);
  const core::Pose X_end_E = carry.s_r.back().X_WE.inverse() * back_off.s_r[0].X_WE;
  EXPECT_TRUE(X_end_E.translation().isApprox(Eigen::Vector3d(0, 0, -0.08), 1e-9))
      << X_end_E.translation().transpose();
  EXPECT_TRUE(X_end_E.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-9));
  // the arm reaches the back-off pose, then goes home at rest
  ASSERT_TRUE(back_off.s_r[0].q.has_value());
  const core::Pose X_WE_reached = world_.X_WB() * arm_.HandPose(*back_off.s_r[0].q);
  EXPECT_LT(core::ComparePoses(X_WE_reached, back_off.s_r[0].X_WE).position, 1e-6);
  const auto& home = std::get<core::MoveJointAction>(b.back());
  ASSERT_FALSE(home.s_q.empty());
  EXPECT_TRUE(home.s_q.back().q.isApprox(scenario_.robot.q0, 1e-9));
  EXPECT_TRUE(home.s_q.back().qdot.isZero());
  // the carry's end turned the box a quarter about z, 2 mm above where it stood
  const core::Pose X_WO_end = carry.s_r.back().X_WE * g.X_OE.inverse();
  const core::Pose& X_WO0 = scenario_.objects[0].X_WO;
  EXPECT_NEAR(X_WO_end.translation().z() - X_WO0.translation().z(), 0.002, 1e-9);
}

TEST_F(Manipulation, TaskPathThroughTheTableFailsAtStepFive) {
  core::Scenario s = scenario_;
  s.task->poses = {core::TaskPoseSpec{}};
  s.task->poses[0].translate << 0, 0, -0.05;  // push the box into the table
  const ManipulationResult r = planner_.Plan(ProblemFromScenario(s, world_, {TopGrasp(world_, 0)}));
  ASSERT_FALSE(r.status.ok);
  EXPECT_EQ(r.outcomes[0].failed_step, PlanStep::kTaskPath) << r.outcomes[0].status.reason;
  EXPECT_NE(r.outcomes[0].status.reason.find("table_top"), std::string::npos)
      << r.outcomes[0].status.reason;
}

}  // namespace
}  // namespace wg::planning
