// The control subsystem's FSM against fake effectors, receptor, grasp source and planner: every
// transition and every error path, without MuJoCo.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "agent/control_subsystem.h"
#include "core/plan.h"
#include "fakes.h"
#include "grasp/wrench_space.h"

namespace wg::agent {
namespace {

constexpr double kDt = 0.001;

core::Scenario MakeScenario() {
  core::Scenario s;
  s.name = "fsm";
  core::ObjectSpec box;
  box.name = "box";
  box.size << 0.06, 0.06, 0.2;
  box.mass = 0.5;
  box.X_WO.translation() << 0.6, 0, 0.85;
  core::MarkerSpec m;
  m.id = 7;
  m.size = 0.045;
  m.X_OM = core::MarkerPoseOnFace("+x", box.size, "", "");
  box.markers = {m};
  s.objects = {box};
  core::TaskSpec task;
  task.object = "box";
  task.poses = {{Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d::UnitX(), 0, 0}};
  task.wrenches = {{true, core::Wrench::Zero(), "world"}};
  s.task = task;
  s.verify_d_max = 1.0;
  return s;
}

// The rig's box (square to the world) turned a quarter about world z: x_O along world y.
bool QuarterTurned(const core::Pose& X_WO) { return std::abs(X_WO.linear()(1, 0)) > 0.9; }

class FakeReceptor : public MarkerReceptor {
 public:
  explicit FakeReceptor(const core::Scenario& s) : s_(s) {}
  std::vector<perception::MarkerObservation> Sense() override {
    ++calls;
    if (!visible) return {};
    perception::MarkerObservation o{};
    o.id = 7;
    o.size = 0.045;
    o.X_WM = (pose ? pose() : s_.objects[0].X_WO) * s_.objects[0].markers[0].X_OM;
    o.decision_margin = 80;
    o.viewing_angle = 0.3;
    o.reprojection_error = 0.2;
    return {o};
  }
  bool visible = true;
  int calls = 0;
  std::function<core::Pose()> pose;  // where the box is seen; the scenario's pose when unset

 private:
  const core::Scenario& s_;
};

// Two grasps: a three-finger force-closure grasp and a one-contact grasp that resists nothing
// but a push (M = 0 under gravity pulling away from it).
grasp::GraspRecord Record(int id, std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> contacts,
                          double mu = 0.8) {
  grasp::GraspRecord g;
  g.id = id;
  g.object = "box";
  grasp::ContactSet set;
  set.params.mu = mu;
  for (auto& [p, n] : contacts) set.contacts.push_back({p, n, std::nullopt, std::nullopt});
  g.contacts = set;
  g.gws = grasp::BuildWrenchSpace(set);
  g.q_gr << 0, 1.2, 1.2, 1.2;
  return g;
}

class FakeGrasps : public GraspSource {
 public:
  GraspSet Load(const core::ObjectSpec&, const std::function<void(int, int)>& progress) override {
    ++calls;
    if (fail) return {core::Status::Fail("database refused"), {}, false};
    progress(1, 1);
    GraspSet set;
    set.grasps.push_back(
        Record(1, {{{0, 0, 0.1}, {0, 0, -1}}}));  // pushes down on top: useless against gravity
    if (only_useless) return set;
    set.grasps.push_back(Record(2, {{{0.03, 0, 0}, {-1, 0, 0}},
                                    {{-0.03, 0.01, 0}, {1, 0, 0}},
                                    {{-0.03, -0.01, 0}, {1, 0, 0}}}));
    // the same pinch on a slipperier surface model: a lower M, outside G_best at gamma 0.9
    for (int k = 0; k < weaker; ++k)
      set.grasps.push_back(Record(3 + k,
                                  {{{0.03, 0, 0}, {-1, 0, 0}},
                                   {{-0.03, 0.01, 0}, {1, 0, 0}},
                                   {{-0.03, -0.01, 0}, {1, 0, 0}}},
                                  0.5 - 0.1 * k));
    // the same pinch: the same M, in G_best with grasp 2
    for (int k = 0; k < twins; ++k)
      set.grasps.push_back(Record(10 + k, {{{0.03, 0, 0}, {-1, 0, 0}},
                                           {{-0.03, 0.01, 0}, {1, 0, 0}},
                                           {{-0.03, -0.01, 0}, {1, 0, 0}}}));
    return set;
  }
  int calls = 0;
  bool fail = false;
  bool only_useless = false;
  int weaker = 0;  // further force-closure grasps, ids 3, 4, ... in decreasing M
  int twins = 0;   // copies of grasp 2, ids 10, 11, ...
};

class FakePlanner : public TaskPlanner {
 public:
  planning::ManipulationResult Plan(const perception::EnvironmentModel& env,
                                    const core::TaskSpec& task, bool release,
                                    const std::vector<planning::SelectedGrasp>& grasps,
                                    const core::Vector7&, const Eigen::Vector4d&) override {
    seen_grasps = grasps;
    seen_pose = env.Find("box")->X_WO;
    seen_tasks.push_back(task);
    seen_release.push_back(release);
    ++calls;
    planning::ManipulationResult r;
    r.best = -1;
    for (std::size_t k = 0; k < grasps.size() && r.best < 0; ++k)
      if ((plannable.empty() || std::count(plannable.begin(), plannable.end(), grasps[k].id)) &&
          (!can_plan || can_plan(seen_pose, task, release, grasps[k].id)))
        r.best = int(k);
    if (can_plan && r.best < 0) {
      r.status = core::Status::Fail("grasp 2: task_path: beyond reach");
      return r;
    }
    if (fail || r.best < 0) {
      r.status = core::Status::Fail("grasp 2: grasp_ik: no IK solution");
      r.best = -1;
      return r;
    }
    r.plan = core::ParsePlan(
        "actions:\n  - MoveGripper: {q: [0, 1.5, 1.5, 1.5], qdot: [2, 2, 2, 2]}\n  - Grasp: {}\n"
        "  - MoveJoint: {s_q: [{q: [0.1, 0, 0, 0, 0, 0, 0], t: 0.3}]}\n",
        "fake");
    return r;
  }
  std::vector<core::Status> CheckGrasps(
      const perception::EnvironmentModel&, const std::string&,
      const std::vector<planning::SelectedGrasp>& grasps) override {
    std::vector<core::Status> out;
    for (const planning::SelectedGrasp& g : grasps)
      out.push_back(std::count(in_the_table.begin(), in_the_table.end(), g.id)
                        ? core::Status::Fail("hand in the workcell at the grasp: palm vs table")
                        : core::Status::Ok());
    return out;
  }
  bool fail = false;
  std::vector<int> plannable;  // ids that yield a plan (empty: every grasp does)
  int calls = 0;
  std::vector<int> in_the_table;  // ids of the grasps whose hand CheckGrasps puts in the table
  std::vector<planning::SelectedGrasp> seen_grasps;
  core::Pose seen_pose;
  std::vector<core::TaskSpec> seen_tasks;
  std::vector<bool> seen_release;
  // whether grasp `id` can move the box at X_WO through the task; unset: it can
  std::function<bool(const core::Pose& X_WO, const core::TaskSpec& task, bool release, int64_t id)>
      can_plan;
};

struct Rig {
  core::Scenario scenario = MakeScenario();
  testing::FakeArm arm;
  testing::FakeHand hand;
  FakeReceptor r_cam{scenario};
  FakeGrasps grasps;
  FakePlanner planner;
  ManipulatorEffector e_man{arm};
  GripperEffector e_gr{hand};
  std::unique_ptr<ControlSubsystem> c;
  double t = 0;
  Rig() { hand.obstacle_ << 1.0, 1.0, 1.0; }
  GraspTrialRunner* trials = nullptr;
  ControlConfig config;
  void Run(double max_time = 10) {
    c = std::make_unique<ControlSubsystem>(scenario, r_cam, grasps, planner, e_man, e_gr, config,
                                           trials);
    while (!c->finished() && t < max_time) {
      c->Step(t);
      arm.Advance(kDt);
      hand.Advance(kDt);
      t += kDt;
    }
  }
  // The fake world puts the box where a regrasp's placement meant it to go, once it is placed.
  void SeeTheBoxWhereItIsPlaced() {
    const core::Pose X_WO0 = scenario.objects[0].X_WO;
    r_cam.pose = [this, X_WO0]() {
      const std::optional<RegraspRecord>& r = c->memory().regrasp;
      return r && r->placed ? r->X_WO_target() : X_WO0;
    };
  }
  std::vector<std::string> Sequence() const {
    std::vector<std::string> seq;
    for (const auto& r : c->history()) seq.push_back(BehaviourName(r.behaviour));
    return seq;
  }
};

TEST(Fsm, SuccessRunsEveryBehaviourInOrder) {
  Rig rig;
  rig.Run();
  ASSERT_TRUE(rig.c->succeeded()) << (rig.c->failure() ? rig.c->failure()->reason() : "");
  EXPECT_EQ(rig.Sequence(),
            (std::vector<std::string>{"B_env", "B_gengr", "B_plan", "B_tkex", "B_grver"}));
  for (const auto& r : rig.c->history()) {
    ASSERT_TRUE(r.status.has_value());
    EXPECT_TRUE(r.status->ok) << r.status->reason;
    EXPECT_STREQ(r.StatusName(), "ok");
    EXPECT_GE(r.t_end, r.t_start);
  }
  // B_env, B_gengr and B_plan take no simulated time; B_tkex does
  EXPECT_EQ(rig.c->history()[0].t_end, rig.c->history()[0].t_start);
  EXPECT_EQ(rig.c->history()[2].t_end, 0.0);
  EXPECT_EQ(rig.c->history()[3].t_start, 0.0);
  EXPECT_GT(rig.c->history()[3].t_end, 0.3);
  const Memory& m = rig.c->memory();
  // G_ev: the one-contact grasp cannot hold the weight; G_best holds the three-finger grasp only
  ASSERT_EQ(m.M.size(), 2u);
  EXPECT_EQ(m.M[0], 0.0);
  EXPECT_GT(m.M[1], 0.0);
  EXPECT_EQ(m.G_best, std::vector<int>{1});
  ASSERT_EQ(rig.planner.seen_grasps.size(), 1u);
  EXPECT_EQ(rig.planner.seen_grasps[0].id, 2);
  // the planner saw the perceived pose; verification compared alpha and beta
  EXPECT_LT(core::ComparePoses(rig.planner.seen_pose, rig.scenario.objects[0].X_WO).position, 1e-9);
  ASSERT_TRUE(m.alpha && m.beta);
  EXPECT_LT(m.tactile_distance, rig.scenario.verify_d_max);
  EXPECT_EQ(m.chosen, 1);
}

TEST(Fsm, WhenNoGraspOfGbestYieldsAPlanTheNextGraspsOfGInOrderOfMAreTried) {
  Rig rig;
  rig.grasps.weaker = 3;        // ids 3, 4, 5 with M decreasing
  rig.planner.plannable = {4};  // only the second best of them can be planned
  rig.Run();
  ASSERT_TRUE(rig.c->succeeded()) << (rig.c->failure() ? rig.c->failure()->reason() : "");
  const Memory& m = rig.c->memory();
  EXPECT_EQ(m.G_best, std::vector<int>{1});  // grasp 2 alone is within gamma of M_best
  EXPECT_GT(m.M[2], m.M[3]);
  EXPECT_GT(m.M[3], m.M[4]);
  EXPECT_EQ(m.G[m.chosen].id, 4);
  // G_best, then one batch of the others (ids 3, 4, 5: grasp 1 has M = 0 and is never tried)
  EXPECT_EQ(rig.planner.calls, 2);
  EXPECT_EQ(m.fallback_tried, (std::vector<int>{2, 3, 4}));
}

TEST(Fsm, NoPlanWithinTheFallbackBudgetFailsNamingIt) {
  Rig rig;
  rig.grasps.weaker = 3;
  rig.planner.plannable = {99};
  rig.config.fallback_budget = 2;
  rig.Run();
  ASSERT_NE(rig.c->failure(), nullptr);
  EXPECT_EQ(rig.c->failure()->behaviour, Behaviour::kPlan);
  EXPECT_NE(rig.c->failure()->reason().find("nor for the 2 next grasps of G in order of M (the "
                                            "fallback budget)"),
            std::string::npos)
      << rig.c->failure()->reason();
}

TEST(Fsm, NoPlanForAnyGraspOfGSaysTheTaskIsBeyondTheSet) {
  Rig rig;
  rig.grasps.weaker = 3;
  rig.planner.plannable = {99};
  rig.Run();
  ASSERT_NE(rig.c->failure(), nullptr);
  EXPECT_NE(rig.c->failure()->reason().find("nor for any of the 3 other grasps of G with M > 0: "
                                            "no grasp of the set can carry out the task"),
            std::string::npos)
      << rig.c->failure()->reason();
  EXPECT_EQ(rig.c->memory().fallback_tried.size(), 3u);
}

// A trial runner that fails the grasps it is told to, with a margin below the safety factor, and
// leaves every pad untouched after closing on the `blind` ones (F1's pad pressed on the others).
class FakeTrials : public GraspTrialRunner {
 public:
  TrialVerdict Trial(const core::ObjectSpec&, const core::Pose&, const core::TaskSpec&,
                     const grasp::GraspRecord& g, const core::Wrench& weakest_O) override {
    tried.push_back(int(g.id));
    weakest.push_back(weakest_O);
    TrialVerdict v;
    v.passed = !std::count(failing.begin(), failing.end(), int(g.id)) &&
               !std::count(slipping.begin(), slipping.end(), int(g.id));
    v.held_task = !std::count(slipping.begin(), slipping.end(), int(g.id));
    v.k_star = v.passed ? 3.0 : 1.1;
    v.safety_factor = 1.5;
    if (!v.passed) v.reason = "held the task but slipped at k = 1.10 < safety factor 1.50";
    if (std::count(drifting.begin(), drifting.end(), int(g.id))) v.drift_deg = 2.0;
    v.psi_closed = TactileVector::Zero();
    if (!std::count(blind.begin(), blind.end(), int(g.id)))
      v.psi_closed->segment<robot::tactile::kCellsPerPad>(robot::tactile::kCellsPerPad)
          .setConstant(2.0);
    return v;
  }
  std::vector<int> failing, tried, blind;
  std::vector<int> slipping;  // lose the object in the task itself
  std::vector<int> drifting;  // pass, the object turned 2 deg in the hand through the task
  std::vector<core::Wrench> weakest;
};

// A rig with a FakeTrials runner; G holds `weaker` grasps after the best.
struct TrialRig {
  Rig rig;
  FakeTrials trials;
  void RunToSuccess(int weaker) {
    rig.grasps.weaker = weaker;
    rig.trials = &trials;
    rig.Run();
    ASSERT_TRUE(rig.c->succeeded()) << (rig.c->failure() ? rig.c->failure()->reason() : "");
  }
  const Memory& memory() const { return rig.c->memory(); }
  int64_t chosen_id() const { return memory().G[memory().chosen].id; }
};

TEST(Fsm, APlannedGraspThatFailsItsTrialIsSetAsideAndThePlannerChoosesAgain) {
  TrialRig t;
  t.trials.failing = {2};
  ASSERT_NO_FATAL_FAILURE(t.RunToSuccess(2));
  EXPECT_EQ(t.trials.tried, (std::vector<int>{2, 3}));
  EXPECT_EQ(t.chosen_id(), 3);
  ASSERT_EQ(t.memory().trials.size(), 2u);
  EXPECT_FALSE(t.memory().trials[0].second.passed);
  // the weakest wrench of a lift is gravity: -m g along world z, in O (the box is not rotated)
  EXPECT_NEAR(t.trials.weakest[0](2), -0.5 * 9.81, 1e-9);
}

TEST(Fsm, AGraspThatLeavesEveryPadUntouchedIsSetAsideUnderThePadTest) {
  TrialRig t;
  t.trials.blind = {2};
  ASSERT_NO_FATAL_FAILURE(t.RunToSuccess(2));
  EXPECT_EQ(t.trials.tried, (std::vector<int>{2, 3}));
  EXPECT_EQ(t.chosen_id(), 3);
  ASSERT_EQ(t.memory().trials.size(), 2u);
  const TrialVerdict& blind = t.memory().trials[0].second;
  EXPECT_FALSE(blind.passed);
  EXPECT_TRUE(blind.held_task);  // still a candidate when no other grasp passes
  EXPECT_NE(blind.reason.find("no tactile pad touches the object"), std::string::npos);
}

TEST(Fsm, ThePaperDistanceTestKeepsAGraspThePadsCannotSee) {
  TrialRig t;
  t.rig.scenario.verify_method = "distance";
  t.trials.blind = {2};
  ASSERT_NO_FATAL_FAILURE(t.RunToSuccess(2));
  EXPECT_EQ(t.trials.tried, (std::vector<int>{2}));
  EXPECT_EQ(t.chosen_id(), 2);
}

// The one grasp plannable from where the box stands slips in its trial; from a quarter turn
// another can be planned: the agent regrasps, and never plans the grasp that slipped again.
TEST(Fsm, WhenThePlannableGraspsSlipInTheirTrialTheAgentRegrasps) {
  TrialRig t;
  t.trials.slipping = {2};
  t.rig.planner.can_plan = [](const core::Pose& X, const core::TaskSpec&, bool release,
                              int64_t id) {
    return release || (QuarterTurned(X) ? id == 3 : id == 2);
  };
  t.rig.SeeTheBoxWhereItIsPlaced();
  t.rig.grasps.weaker = 2;
  t.rig.trials = &t.trials;
  t.rig.Run(20);
  ASSERT_TRUE(t.rig.c->succeeded()) << (t.rig.c->failure() ? t.rig.c->failure()->reason() : "");
  ASSERT_TRUE(t.memory().regrasp.has_value());
  EXPECT_NE(t.memory().regrasp->why.find("held the task"), std::string::npos)
      << t.memory().regrasp->why;
  EXPECT_EQ(t.chosen_id(), 3);
  EXPECT_EQ(t.trials.tried, (std::vector<int>{2, 3}));
  EXPECT_EQ(t.memory().refused, std::vector<int>{1});  // grasp id 2
  for (size_t k = 0; k < t.rig.planner.seen_tasks.size(); ++k)
    if (t.rig.planner.seen_tasks[k].poses.size() == 3) {
      EXPECT_TRUE(t.rig.planner.seen_release[k]);  // the placement's three poses
    }
}

// Grasps that slip whichever is tried (too heavy, too slippery) spend the trial budget: no
// regrasp, which could not help.
TEST(Fsm, WhenTheTrialBudgetIsSpentThereIsNoRegrasp) {
  TrialRig t;
  t.trials.slipping = {2, 3, 4};
  t.rig.config.max_trials = 3;
  t.rig.grasps.weaker = 3;
  t.rig.trials = &t.trials;
  t.rig.Run();
  ASSERT_NE(t.rig.c->failure(), nullptr);
  EXPECT_EQ(t.rig.c->failure()->behaviour, Behaviour::kPlan);
  EXPECT_EQ(t.rig.c->failure()->reason().find("regrasp"), std::string::npos)
      << t.rig.c->failure()->reason();
  EXPECT_EQ(t.trials.tried.size(), 3u);
  EXPECT_FALSE(t.memory().regrasp.has_value());
}

// A grasp that holds but lets the object turn 2 deg in the hand would end the task 2 deg off its
// goal (the default tolerance is 0.5 deg): the planner chooses again, and the next grasp, which
// keeps the object still, is taken.
TEST(Fsm, AGraspWhoseObjectTurnsInTheHandBeyondTheToleranceIsSetAside) {
  TrialRig t;
  t.rig.grasps.twins = 1;
  t.trials.drifting = {2};
  ASSERT_NO_FATAL_FAILURE(t.RunToSuccess(0));
  EXPECT_EQ(t.trials.tried, (std::vector<int>{2, 10}));
  EXPECT_EQ(t.chosen_id(), 10);
  ASSERT_EQ(t.memory().trials.size(), 2u);
  EXPECT_TRUE(t.memory().trials[0].second.passed);
  EXPECT_FALSE(t.memory().trials[0].second.within_tolerance);
  EXPECT_TRUE(t.memory().trials[1].second.within_tolerance);
}

// When every grasp of the batch that passes moves the object beyond the tolerance, the first of
// them is taken (the paper's lowest IK cost among those that hold), not one that failed its
// trial, and the fallback's grasps are not planned in search of a better one.
TEST(Fsm, WhenNoGraspStaysWithinTheToleranceTheFirstThatHoldsIsTaken) {
  TrialRig t;
  t.rig.grasps.twins = 2;
  t.trials.drifting = {2, 11};
  t.trials.failing = {10};
  ASSERT_NO_FATAL_FAILURE(t.RunToSuccess(2));
  EXPECT_EQ(t.trials.tried, (std::vector<int>{2, 10, 11}));
  EXPECT_EQ(t.chosen_id(), 2);
  EXPECT_TRUE(t.memory().fallback_tried.empty());
  EXPECT_FALSE(t.memory().regrasp.has_value());
}

// The scenario's tolerance decides: at 3 deg, the 2 deg turn is within it.
TEST(Fsm, TheScenarioToleranceDecidesWhatIsPrecise) {
  TrialRig t;
  t.rig.scenario.task->tolerance.deg = 3;
  t.rig.grasps.twins = 1;
  t.trials.drifting = {2};
  ASSERT_NO_FATAL_FAILURE(t.RunToSuccess(0));
  EXPECT_EQ(t.trials.tried, (std::vector<int>{2}));
  EXPECT_EQ(t.chosen_id(), 2);
}

TEST(Fsm, WhenEveryTrialFailsTheGraspWithTheLargestMarginIsTaken) {
  TrialRig t;
  t.trials.failing = {2, 3};
  ASSERT_NO_FATAL_FAILURE(t.RunToSuccess(1));
  EXPECT_EQ(t.trials.tried, (std::vector<int>{2, 3}));
  EXPECT_EQ(t.chosen_id(), 2);  // both k* 1.1: the first kept
}

TEST(Fsm, NoMarkerSeenFailsInBenv) {
  Rig rig;
  rig.r_cam.visible = false;
  rig.Run();
  ASSERT_EQ(rig.c->state(), Behaviour::kFailure);
  ASSERT_NE(rig.c->failure(), nullptr);
  EXPECT_EQ(rig.c->failure()->behaviour, Behaviour::kEnv);
  EXPECT_NE(rig.c->failure()->reason().find("not localised"), std::string::npos)
      << rig.c->failure()->reason();
  EXPECT_EQ(rig.Sequence().size(), 1u);
}

TEST(Fsm, MissingGraspSetFailsInBgengr) {
  Rig rig;
  rig.grasps.fail = true;
  rig.Run();
  ASSERT_NE(rig.c->failure(), nullptr);
  EXPECT_EQ(rig.c->failure()->behaviour, Behaviour::kGenGrasps);
  EXPECT_NE(rig.c->failure()->reason().find("database refused"), std::string::npos);
}

TEST(Fsm, PlannerFindingNoPlanFailsInBplan) {
  Rig rig;
  rig.planner.fail = true;
  rig.Run();
  ASSERT_NE(rig.c->failure(), nullptr);
  EXPECT_EQ(rig.c->failure()->behaviour, Behaviour::kPlan);
  EXPECT_NE(rig.c->failure()->reason().find("no plan for any of the 1 grasps of G_best"),
            std::string::npos)
      << rig.c->failure()->reason();
  EXPECT_NE(rig.c->failure()->reason().find("no IK solution"), std::string::npos);
}

TEST(Fsm, NoGraspResistingTheTaskFailsSelectionInBplan) {
  Rig rig;
  rig.grasps.only_useless = true;  // a finger pushing down on the top cannot hold the weight
  rig.Run();
  ASSERT_NE(rig.c->failure(), nullptr);
  EXPECT_EQ(rig.c->failure()->behaviour, Behaviour::kPlan);
  EXPECT_NE(rig.c->failure()->reason().find("task-oriented selection"), std::string::npos)
      << rig.c->failure()->reason();
  EXPECT_TRUE(rig.planner.seen_grasps.empty());  // the planner is never asked
}

TEST(Fsm, AGraspThatCannotBeExecutedTakesNoPartInTheSelection) {
  Rig rig;
  rig.planner.in_the_table = {2};  // the only grasp that holds the weight
  rig.Run();
  ASSERT_NE(rig.c->failure(), nullptr);
  EXPECT_EQ(rig.c->failure()->behaviour, Behaviour::kPlan);
  EXPECT_NE(rig.c->failure()->reason().find("task-oriented selection"), std::string::npos)
      << rig.c->failure()->reason();
  const Memory& m = rig.c->memory();
  ASSERT_EQ(m.M.size(), 2u);
  EXPECT_GT(m.M[1], 0.0);  // G_ev keeps its M, but it cannot set M_best
  EXPECT_EQ(m.M_best, 0.0);
  ASSERT_EQ(m.feasible.size(), 2u);
  EXPECT_EQ(m.feasible[1].reason, "hand in the workcell at the grasp: palm vs table");
  EXPECT_TRUE(rig.planner.seen_grasps.empty());
}

TEST(Fsm, NoExecutableGraspFailsInBplanWithAReason) {
  Rig rig;
  rig.planner.in_the_table = {1, 2};
  rig.Run();
  ASSERT_NE(rig.c->failure(), nullptr);
  EXPECT_EQ(rig.c->failure()->behaviour, Behaviour::kPlan);
  // the box stands square to the world: the regrasp's turns are a quarter each way, and from
  // neither can the hands leave the table
  EXPECT_EQ(rig.c->failure()->reason(),
            "none of the 2 grasps can be executed here (e.g. hand in the workcell at the grasp: "
            "palm vs table); nor after a regrasp (turned 90.0 deg: no plan for the task from "
            "there, turned -90.0 deg: no plan for the task from there)");
  EXPECT_FALSE(rig.c->memory().regrasp.has_value());
}

// A box whose task no grasp can carry out from where it stands, but can once the box stands a
// quarter turn about world z further: B_plan plans the placement, B_tkex sets the box down, and
// the FSM perceives it again and plans the task from there, its goal where it was.
TEST(Fsm, ATaskBeyondEveryGraspIsPlannedAgainAfterARegrasp) {
  Rig rig;
  const core::Pose X_WO0 = rig.scenario.objects[0].X_WO;
  rig.planner.can_plan = [](const core::Pose& X, const core::TaskSpec&, bool release, int64_t) {
    return release || QuarterTurned(X);
  };
  rig.SeeTheBoxWhereItIsPlaced();
  rig.Run(20);
  ASSERT_TRUE(rig.c->succeeded()) << (rig.c->failure() ? rig.c->failure()->reason() : "");
  EXPECT_EQ(rig.Sequence(),
            (std::vector<std::string>{"B_env", "B_gengr", "B_plan", "B_tkex", "B_env", "B_gengr",
                                      "B_plan", "B_tkex", "B_grver"}));
  const Memory& m = rig.c->memory();
  ASSERT_TRUE(m.regrasp.has_value());
  EXPECT_TRUE(m.regrasp->placed);
  EXPECT_DOUBLE_EQ(m.regrasp->turn_deg(), 90.0);  // the smaller of the two quarter turns first
  EXPECT_EQ(m.regrasp->turns_tried, std::vector<double>{90.0});
  EXPECT_NE(m.regrasp->why.find("beyond reach"), std::string::npos) << m.regrasp->why;
  ASSERT_TRUE(m.regrasp->X_WO_placed.has_value());
  EXPECT_LT(core::ComparePoses(*m.regrasp->X_WO_placed, m.regrasp->X_WO_target()).position, 1e-6);
  EXPECT_EQ(rig.grasps.calls, 1);  // G is loaded once
  // the placement was the one plan that lets go; the last plan is the task's from the turned
  // pose, which ends at the task's goal in the world
  ASSERT_EQ(std::count(rig.planner.seen_release.begin(), rig.planner.seen_release.end(), true), 1);
  EXPECT_FALSE(rig.planner.seen_release.back());
  ASSERT_TRUE(m.task.has_value());
  const core::Pose goal = core::TaskObjectPoses(X_WO0, *rig.scenario.task).back();
  const core::Pose reached = core::TaskObjectPoses(*m.regrasp->X_WO_placed, *m.task).back();
  EXPECT_LT(core::ComparePoses(reached, goal).position, 1e-9);
  EXPECT_LT(core::ComparePoses(reached, goal).rotation, 1e-9);
  // the task's own grasp took its own snapshot, after the placement
  ASSERT_TRUE(m.alpha.has_value());
  EXPECT_GT(m.alpha_time, rig.c->history()[3].t_end);
}

TEST(Fsm, ARegraspWhoseTaskCannotBePlannedFromAnyTurnFailsNamingTheTurns) {
  Rig rig;
  rig.planner.can_plan = [](const core::Pose&, const core::TaskSpec&, bool release, int64_t) {
    return release;  // the placement could be done, but from nowhere the task
  };
  rig.Run();
  ASSERT_NE(rig.c->failure(), nullptr);
  EXPECT_EQ(rig.c->failure()->behaviour, Behaviour::kPlan);
  EXPECT_NE(rig.c->failure()->reason().find("nor after a regrasp (turned 90.0 deg: no plan for "
                                            "the task from there, turned -90.0 deg: no plan for "
                                            "the task from there)"),
            std::string::npos)
      << rig.c->failure()->reason();
  EXPECT_FALSE(rig.c->memory().regrasp.has_value());
  EXPECT_EQ(std::count(rig.planner.seen_release.begin(), rig.planner.seen_release.end(), true), 0);
  // the report keeps the selection of the task itself, not of a turn tried
  EXPECT_EQ(rig.c->memory().task->poses.size(), rig.scenario.task->poses.size());
  EXPECT_EQ(rig.c->memory().chosen, -1);
}

TEST(Fsm, WithTheRegraspOffABoxBeyondEveryGraspFailsInBplan) {
  Rig rig;
  rig.config.regrasp.enabled = false;
  rig.planner.can_plan = [](const core::Pose& X, const core::TaskSpec&, bool release, int64_t) {
    return release || QuarterTurned(X);  // as above
  };
  rig.Run();
  ASSERT_NE(rig.c->failure(), nullptr);
  EXPECT_EQ(rig.c->failure()->behaviour, Behaviour::kPlan);
  EXPECT_EQ(rig.c->failure()->reason().find("regrasp"), std::string::npos)
      << rig.c->failure()->reason();
  EXPECT_FALSE(rig.c->memory().regrasp.has_value());
  for (const core::TaskSpec& t : rig.planner.seen_tasks)
    EXPECT_EQ(t.poses.size(), rig.scenario.task->poses.size());  // the scenario's task alone
}

TEST(Fsm, FingerWithoutContactFailsInBtkex) {
  Rig rig;
  rig.hand.obstacle_ << 1.0, 10.0, 1.0;  // F2 closes in the air
  rig.Run();
  ASSERT_NE(rig.c->failure(), nullptr);
  EXPECT_EQ(rig.c->failure()->behaviour, Behaviour::kTaskExecution);
  EXPECT_NE(rig.c->failure()->reason().find("action 1 (Grasp): finger F2 has no contact"),
            std::string::npos)
      << rig.c->failure()->reason();
  EXPECT_GT(rig.c->failure()->t_end, 0.0);  // failed at the simulated time of the Grasp
}

// A hand whose pads lose pressure after the Grasp (the object slipped): verification fails.
class SlippingHand : public testing::FakeHand {
 public:
  HandReading Read() const override {
    HandReading r = FakeHand::Read();
    if (slipped) r.tactile.setZero();
    return r;
  }
  bool slipped = false;
};

void RunSlippingHand(const std::string& method, const std::string& expected_reason) {
  Rig rig;
  rig.scenario.verify_method = method;
  SlippingHand hand;
  hand.obstacle_ << 1.0, 1.0, 1.0;
  GripperEffector e_gr(hand);
  ControlSubsystem c(rig.scenario, rig.r_cam, rig.grasps, rig.planner, rig.e_man, e_gr);
  double t = 0;
  while (!c.finished() && t < 10) {
    c.Step(t);
    if (c.memory().alpha) hand.slipped = true;  // after the Grasp action
    rig.arm.Advance(kDt);
    hand.Advance(kDt);
    t += kDt;
  }
  ASSERT_NE(c.failure(), nullptr);
  EXPECT_EQ(c.failure()->behaviour, Behaviour::kGraspVerification);
  EXPECT_NE(c.failure()->reason().find(expected_reason), std::string::npos)
      << c.failure()->reason();
  EXPECT_GT(c.memory().tactile_distance, 1.0);
}

TEST(Fsm, ChangedTactileReadingFailsInBgrver) {
  // the pads that pressed at the grasp are empty at the end: the pad test names the first one
  RunSlippingHand("pads", "pad F1 lost its contact");
}

TEST(Fsm, ThePapersDistanceTestIsKeptAsAnOption) {
  RunSlippingHand("distance", "||alpha - beta||");
}

TEST(Fsm, ScenarioWithoutTaskFailsAtOnce) {
  Rig rig;
  rig.scenario.task.reset();
  rig.Run();
  ASSERT_NE(rig.c->failure(), nullptr);
  EXPECT_EQ(rig.c->failure()->reason(), "the scenario has no task");
  EXPECT_EQ(rig.r_cam.calls, 0);
}

}  // namespace
}  // namespace wg::agent
