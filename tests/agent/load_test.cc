// The load-data determination: the estimator on analytic wrenches, and the plan executor's still
// phase after the Grasp against fake hardware (no MuJoCo).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "agent/load_estimate.h"
#include "agent/plan_executor.h"
#include "agent/tactile_verification.h"
#include "fakes.h"

namespace wg::agent {
namespace {

constexpr double kDt = 0.001;

Eigen::Matrix3d Rot(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// the wrench a load exerts on E, written out by hand: weight m g down at c, moments about E
core::Wrench WeightOnE(double m, const Eigen::Vector3d& c_E, const Eigen::Matrix3d& R_WE) {
  const Eigen::Vector3d f_W(0, 0, -m * 9.81);
  const Eigen::Vector3d tau_W = (R_WE * c_E).cross(f_W);
  core::Wrench w;
  w << R_WE.transpose() * f_W, R_WE.transpose() * tau_W;
  return w;
}

TEST(EstimateLoad, OneOrientationGivesTheMassAndTheCentreOfMassAcrossGravity) {
  const Eigen::Matrix3d R_WE = Rot(2.5, Eigen::Vector3d(1, 0.3, 0));  // hand pointing down-ish
  const Eigen::Vector3d c_E(0.01, -0.02, 0.15);
  const LoadEstimate e = EstimateLoad({{R_WE, WeightOnE(0.7, c_E, R_WE)}});
  ASSERT_TRUE(e.ok) << e.reason;
  EXPECT_NEAR(e.mass, 0.7, 1e-9);
  EXPECT_EQ(e.observed_axes, 2);
  // along gravity nothing is seen: the estimate is c's projection across gravity
  const Eigen::Vector3d g_E = R_WE.transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d across = c_E - c_E.dot(g_E) * g_E;
  EXPECT_LT((e.com_E - across).norm(), 1e-9);
  // which makes the same gravity wrench in this orientation and turned about the vertical
  const Eigen::Matrix3d R_turned = Rot(0.8, Eigen::Vector3d::UnitZ()) * R_WE;
  EXPECT_LT((LoadWrench(e.mass, e.com_E, R_turned) - WeightOnE(0.7, c_E, R_turned)).norm(), 1e-9);
}

TEST(EstimateLoad, APriorFillsOnlyTheComponentAlongGravity) {
  const Eigen::Matrix3d R_WE = Rot(2.5, Eigen::Vector3d(1, 0.3, 0));
  const Eigen::Vector3d c_E(0.01, -0.02, 0.22);
  const Eigen::Vector3d g_E = R_WE.transpose() * Eigen::Vector3d::UnitZ();
  // a prior right along gravity but 3 cm off across it: the wrench decides across, the prior along
  const Eigen::Vector3d off_across = (g_E.cross(Eigen::Vector3d::UnitX())).normalized() * 0.03;
  const Eigen::Vector3d prior = c_E + off_across;
  const LoadEstimate e = EstimateLoad({{R_WE, WeightOnE(0.7, c_E, R_WE)}}, kMinLoadMass, prior);
  ASSERT_TRUE(e.ok) << e.reason;
  EXPECT_TRUE(e.prior_used);
  EXPECT_EQ(e.observed_axes, 2);
  EXPECT_LT((e.com_E - c_E).norm(), 1e-9);
  // so the gravity wrench is right after a tilt too, where the estimate without a prior is not
  const Eigen::Matrix3d R_tilted = Rot(M_PI / 2, Eigen::Vector3d::UnitX()) * R_WE;
  EXPECT_LT((LoadWrench(e.mass, e.com_E, R_tilted) - WeightOnE(0.7, c_E, R_tilted)).norm(), 1e-9);
  const LoadEstimate blind = EstimateLoad({{R_WE, WeightOnE(0.7, c_E, R_WE)}});
  EXPECT_FALSE(blind.prior_used);
  EXPECT_GT((LoadWrench(blind.mass, blind.com_E, R_tilted) - WeightOnE(0.7, c_E, R_tilted)).norm(),
            0.5);
  // with every axis seen the prior is not used
  const Eigen::Matrix3d B = Rot(M_PI / 2, Eigen::Vector3d::UnitY()) * R_WE;
  const LoadEstimate full = EstimateLoad(
      {{R_WE, WeightOnE(0.7, c_E, R_WE)}, {B, WeightOnE(0.7, c_E, B)}}, kMinLoadMass, prior);
  EXPECT_FALSE(full.prior_used);
  EXPECT_LT((full.com_E - c_E).norm(), 1e-9);
}

TEST(SeenComShift, ComparesOnlyWhatBothOrientationsSee) {
  const Eigen::Matrix3d down = Rot(M_PI, Eigen::Vector3d::UnitX());  // E's z points down
  const Eigen::Vector3d c_E(0.01, -0.02, 0.20);
  // the same orientation: the move across gravity counts, along it cannot be seen
  const Eigen::Vector3d seen0 = EstimateLoad({{down, WeightOnE(0.6, c_E, down)}}).com_E;
  const Eigen::Vector3d moved(0.01 + 0.015, -0.02, 0.20 + 0.05);
  const Eigen::Vector3d seen1 = EstimateLoad({{down, WeightOnE(0.6, moved, down)}}).com_E;
  EXPECT_NEAR(SeenComShift(seen0, down, seen1, down), 0.015, 1e-9);
  EXPECT_NEAR(SeenComShift(seen0, down, seen0, down), 0, 1e-12);
  // turned 90 deg about world x: only E's x axis is seen in both (gravity along E's z, then y)
  const Eigen::Matrix3d turned = Rot(M_PI / 2, Eigen::Vector3d::UnitX()) * down;
  const Eigen::Vector3d still = EstimateLoad({{turned, WeightOnE(0.6, c_E, turned)}}).com_E;
  EXPECT_NEAR(SeenComShift(seen0, down, still, turned), 0, 1e-9);      // it did not move
  const Eigen::Vector3d slid = c_E + Eigen::Vector3d(0.012, 0.03, 0);  // along x and y
  const Eigen::Vector3d seen_slid = EstimateLoad({{turned, WeightOnE(0.6, slid, turned)}}).com_E;
  EXPECT_NEAR(SeenComShift(seen0, down, seen_slid, turned), 0.012, 1e-9);
}

TEST(SeenComShift, ASmallTiltTakesTheFirstEstimatesPriorAlongGravity) {
  const Eigen::Matrix3d down = Rot(M_PI, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d c_E(0.01, -0.02, 0.20);  // 0.2 m down the line of action
  const Eigen::Vector3d prior_E(0, 0, 0.19);     // the object model's guess along it
  const LoadEstimate first =
      EstimateLoad({{down, WeightOnE(0.6, c_E, down)}}, kMinLoadMass, prior_E);
  // the carry ends with the hand tilted 5 deg: without the prior, the 0.2 m along the first
  // gravity would show as 0.2 sin(5 deg) = 17 mm across the second
  const Eigen::Matrix3d tilted = Rot(5 * M_PI / 180, Eigen::Vector3d::UnitY()) * down;
  const Eigen::Vector3d still = EstimateLoad({{tilted, WeightOnE(0.6, c_E, tilted)}}).com_E;
  const Eigen::Vector3d first_seen = EstimateLoad({{down, WeightOnE(0.6, c_E, down)}}).com_E;
  EXPECT_GT(SeenComShift(first_seen, down, still, tilted), 0.015);
  // with it, only the prior's 1 cm error enters, by sin(5 deg)
  EXPECT_NEAR(SeenComShift(first.com_E, down, still, tilted), 0.01 * std::sin(5 * M_PI / 180),
              1e-6);
  const Eigen::Vector3d moved = c_E + Eigen::Vector3d(0, 0.012, 0);  // across both gravities
  const Eigen::Vector3d seen_moved = EstimateLoad({{tilted, WeightOnE(0.6, moved, tilted)}}).com_E;
  EXPECT_NEAR(SeenComShift(first.com_E, down, seen_moved, tilted), 0.012, 1e-3);
}

TEST(LoadRecheckVerdict, FailsForALostOrMovedLoadOnly) {
  EXPECT_TRUE(LoadRecheckVerdict(std::nullopt, 0.01).ok);  // no recheck ran: nothing to say
  LoadRecheck r;
  r.estimate.ok = true;
  r.hanging_free = true;
  r.com_shift_m = 0.004;
  EXPECT_TRUE(LoadRecheckVerdict(r, 0.01).ok);
  EXPECT_TRUE(WristJudgesHold(r, 0.01));
  r.com_shift_m = 0.021;
  // the default bound is the hold criterion's
  EXPECT_FALSE(LoadRecheckVerdict(r, VerificationParams{}.max_load_shift).ok);
  const core::Status moved = LoadRecheckVerdict(r, 0.01);
  EXPECT_FALSE(moved.ok);
  EXPECT_NE(moved.reason.find("21.0 mm from where it was at the grasp (at most 10.0 mm)"),
            std::string::npos)
      << moved.reason;
  // a load that does not hang free (something else touches) says nothing of where it is
  r.hanging_free = false;
  EXPECT_TRUE(LoadRecheckVerdict(r, 0.01).ok);
  EXPECT_FALSE(WristJudgesHold(r, 0.01));
  // nor does an infinite bound
  r.hanging_free = true;
  EXPECT_FALSE(WristJudgesHold(r, std::numeric_limits<double>::infinity()));
  r.estimate.ok = false;
  r.estimate.reason = "the hand carries 0.0010 kg, below 0.0200 kg: no load";
  EXPECT_FALSE(WristJudgesHold(r, 0.01));
  EXPECT_NE(LoadRecheckVerdict(r, 0.01).reason.find("the object is lost"), std::string::npos);
  r.hanging_free = false;
  EXPECT_FALSE(LoadRecheckVerdict(r, 0.01).ok);  // lost is lost, touching or not
}

TEST(HangsFree, AWeightAloneDoesAPushFromBelowDoesNot) {
  const Eigen::Matrix3d down = Rot(M_PI, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d c_E(0.01, -0.02, 0.15);
  const core::Wrench weight = WeightOnE(0.6, c_E, down);
  EXPECT_TRUE(HangsFree(EstimateLoad({{down, weight}}), 0.01));
  // the box's bottom corner still on the table: 2 N up and 0.5 N of friction sideways at a point
  // of its base, which a weight cannot make
  const Eigen::Vector3d corner_E(0.03, 0.02, 0.25);
  const Eigen::Vector3d f_W(0.5, 0, 2.0);
  const Eigen::Vector3d f_E = down.transpose() * f_W;
  core::Wrench table;
  table << f_E, corner_E.cross(f_E);
  const LoadEstimate touched = EstimateLoad({{down, weight + table}});
  ASSERT_TRUE(touched.ok);
  EXPECT_FALSE(HangsFree(touched, 0.01))
      << touched.force_residual << " " << touched.moment_residual;
  EXPECT_FALSE(HangsFree(LoadEstimate{}, 0.01));  // no estimate, no judgement
}

TEST(EstimateLoad, TwoOrientationsGiveTheWholeCentreOfMass) {
  const Eigen::Vector3d c_E(0.02, 0.01, 0.12);
  const Eigen::Matrix3d A = Rot(M_PI, Eigen::Vector3d::UnitX());
  const Eigen::Matrix3d B = Rot(M_PI / 2, Eigen::Vector3d::UnitX()) * A;
  const LoadEstimate e = EstimateLoad({{A, WeightOnE(1.3, c_E, A)}, {B, WeightOnE(1.3, c_E, B)}});
  ASSERT_TRUE(e.ok) << e.reason;
  EXPECT_NEAR(e.mass, 1.3, 1e-9);
  EXPECT_EQ(e.observed_axes, 3);
  EXPECT_LT((e.com_E - c_E).norm(), 1e-9);
  EXPECT_LT(e.moment_residual, 1e-9);
}

TEST(EstimateLoad, AveragesNoiseAndRefusesAnEmptyHand) {
  const Eigen::Matrix3d R = Rot(M_PI, Eigen::Vector3d::UnitY());
  std::vector<LoadSample> samples;
  for (int i = 0; i < 200; ++i) {
    core::Wrench w = WeightOnE(0.4, Eigen::Vector3d(0, 0, 0.1), R);
    w(2) += (i % 2 ? 0.3 : -0.3);  // a zero-mean oscillation of the force along gravity
    samples.push_back({R, w});
  }
  const LoadEstimate e = EstimateLoad(samples);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.mass, 0.4, 1e-9);
  EXPECT_NEAR(e.force_residual, 0.3, 1e-9);

  const LoadEstimate none = EstimateLoad({{R, core::Wrench::Zero()}});
  EXPECT_FALSE(none.ok);
  EXPECT_NE(none.reason.find("no load"), std::string::npos) << none.reason;
  EXPECT_FALSE(EstimateLoad({}).ok);
}

// A fake arm whose joint torques carry a load's weight: tau_measured - tau_model = -J^T w_W of
// the load at its current orientation, less what the commanded load data compensates.
class LoadedArm : public testing::FakeArm {
 public:
  LoadedArm(double mass, const Eigen::Vector3d& c_E) : mass_(mass), c_E_(c_E) {
    Eigen::Matrix<double, 6, 7> J;
    J << 1, 0, 0, 0.2, 0, 0, 0.1, 0, 1, 0, 0, 0.3, 0, 0, 0, 0, 1, 0, 0, 0.5, 0, 0, 0, 0, 1, 0, 0,
        0.2, 0.1, 0, 0, 0, 1, 0, 0, 0, 0.1, 0, 0, 0, 1, 0.3;
    reading().J_WE = J;
    reading().X_WE.linear() = Rot(M_PI, Eigen::Vector3d::UnitX());  // approach down
  }
  void Step(double dt) {
    Advance(dt);
    const Eigen::Matrix3d& R = reading().X_WE.linear();
    core::Wrench on_E =
        WeightOnE(mass_, c_E_, R) - WeightOnE(setpoint().load_mass, setpoint().load_com_E, R);
    // the table carries 40 % of the weight at the box's base, with some friction, while the
    // impedance sags under a load it does not model (or always)
    if (table_ == Table::kAlways || (table_ == Table::kUntilLoaded && setpoint().load_mass == 0)) {
      const Eigen::Vector3d f_E = R.transpose() * Eigen::Vector3d(0.3, 0, 0.4 * mass_ * 9.81);
      const Eigen::Vector3d base_E = c_E_ + Eigen::Vector3d(0.02, 0.01, 0.1);
      on_E.head<3>() += f_E;
      on_E.tail<3>() += base_E.cross(f_E);
    }
    core::Wrench w_W;
    w_W << R * on_E.head<3>(), R * on_E.tail<3>();
    reading().tau_measured = reading().tau_model - reading().J_WE.transpose() * w_W;
  }
  void MoveLoad(const Eigen::Vector3d& c_E) { c_E_ = c_E; }  // the object slides in the hand
  enum class Table { kNone, kUntilLoaded, kAlways };
  void TouchTable(Table t) { table_ = t; }

 private:
  Table table_ = Table::kNone;
  double mass_;
  Eigen::Vector3d c_E_;
};

core::MoveTaskAction MoveTo(const core::Pose& X, double t) {
  core::MoveTaskAction a;
  a.s_r = {{X, t, std::nullopt}};
  return a;
}

// The hand at (0.6, 0, 1.0) pointing down: close, Grasp, then a 10 cm lift in 2 s.
core::Plan GraspAndLift(LoadedArm* arm) {
  core::Pose X_grasp = arm->reading().X_WE;
  X_grasp.translation() << 0.6, 0, 1.0;
  arm->reading().X_WE = X_grasp;
  core::Pose X_carry = X_grasp;
  X_carry.translation().z() += 0.1;
  core::MoveGripperAction close;
  close.q << 0, 1.5, 1.5, 1.5;
  core::Plan plan;
  plan.actions = {MoveTo(X_grasp, 0.2), close, core::GraspAction{}, MoveTo(X_carry, 2.0)};
  return plan;
}

struct ExecutedRun {
  ExecutionStatus status;
  double t = 0;
};

ExecutedRun Execute(PlanExecutor& exec, LoadedArm& arm, testing::FakeHand& hand) {
  ExecutedRun r;
  for (int i = 0; i < 20000; ++i) {
    r.status = exec.Step(r.t);
    if (r.status.state != ExecutionState::kRunning) break;
    arm.Step(kDt);
    hand.Advance(kDt);
    r.t += kDt;
  }
  return r;
}

TEST(PlanExecutor, EstimatesTheLoadAfterTheGraspAndCorrectsTheCarryToTheObjectSeen) {
  const Eigen::Vector3d c_E(0.005, -0.01, 0.12);
  LoadedArm arm(0.9, c_E);
  testing::FakeHand hand;
  hand.obstacle_ << 1.0, 1.0, 1.0;  // every finger closes on the object
  ManipulatorEffector e_man(arm);
  GripperEffector e_gr(hand);
  PlanExecutor exec(e_man, e_gr);

  const core::Plan plan = GraspAndLift(&arm);
  const core::Pose X_carry = std::get<core::MoveTaskAction>(plan.actions[3]).s_r[0].X_WE;
  // the hand sits 1 cm off and 3 degrees turned from the planned grasp in the object
  core::Pose X_OE_planned = core::Pose::Identity();
  X_OE_planned.translation() << 0, 0, 0.15;
  core::Pose X_OE_seen = X_OE_planned;
  X_OE_seen.translation().x() += 0.01;
  X_OE_seen.linear() = Rot(3 * M_PI / 180, Eigen::Vector3d::UnitZ()) * X_OE_seen.linear();
  int located = 0;
  const ObjectLocator locate = [&]() -> std::optional<SeenObject> {
    ++located;
    // a camera that pins the pose down to a nanometre outweighs the prior
    return SeenObject{arm.reading().X_WE * X_OE_seen.inverse(),
                      perception::IsotropicPoseInformation(1e-9, 1e-9)};
  };
  exec.Start(plan, 0.0, X_OE_planned, locate);
  const ExecutedRun r = Execute(exec, arm, hand);
  ASSERT_EQ(r.status.state, ExecutionState::kSucceeded) << r.status.reason;

  ASSERT_TRUE(exec.load().has_value());
  const LoadIdentification& l = *exec.load();
  ASSERT_TRUE(l.attempted) << l.reason;
  ASSERT_TRUE(l.estimate.ok) << l.estimate.reason;
  EXPECT_NEAR(l.estimate.mass, 0.9, 1e-6);
  EXPECT_NEAR(l.estimate.com_E.x(), c_E.x(), 1e-6);  // across gravity (E's z points down)
  EXPECT_NEAR(l.estimate.com_E.y(), c_E.y(), 1e-6);
  // the still phase came after the lift of 2 cm along the carry (0.4 s of its 2 s) and a settle
  const LoadIdentificationConfig config;
  EXPECT_NEAR(l.t_start - exec.grasp_time(), 0.2 * 2.0 + config.settle, 2e-3);
  EXPECT_NEAR(l.X_WE.translation().z(), 1.0 + config.lift, 1e-3);
  // the controller got the load data
  EXPECT_NEAR(arm.setpoint().load_mass, 0.9, 1e-6);
  EXPECT_LT((e_man.EstimatedToolWrench()).head<3>().norm(), 1e-6);  // compensated

  // the carry now brings the object, not the hand, to the planned object pose
  EXPECT_EQ(located, 1);
  ASSERT_TRUE(exec.in_hand().has_value());
  EXPECT_TRUE(exec.in_hand()->corrected) << exec.in_hand()->reason;
  EXPECT_NEAR(exec.in_hand()->correction.position, 0.01, 1e-9);
  const core::Pose X_WE_end =
      std::get<core::MoveTaskAction>(exec.plan().actions[3]).s_r.back().X_WE;
  const core::Pose X_WO_goal = X_carry * X_OE_planned.inverse();
  const core::PoseError e = core::ComparePoses(X_WE_end * X_OE_seen.inverse(), X_WO_goal);
  EXPECT_LT(e.position, 1e-9);
  EXPECT_LT(e.rotation, 1e-9);

  // after the carry the wrist looked again: the same load, where it was in the hand
  ASSERT_TRUE(exec.load_recheck().has_value());
  const LoadRecheck& again = *exec.load_recheck();
  ASSERT_TRUE(again.estimate.ok) << again.estimate.reason;
  EXPECT_NEAR(again.estimate.mass, 0.9, 1e-6);
  EXPECT_LT(again.com_shift_m, 1e-6);
  EXPECT_NEAR(again.t_end - again.t_start, config.sample, 2e-3);
  EXPECT_TRUE(LoadRecheckVerdict(exec.load_recheck(), 0.01).ok);
}

// The load's centre of mass c_E is the object's origin: the planned grasp holds the object at
// X_OE_planned with its origin at c_E (E's z points down, to the object).
core::Pose PlannedGraspAt(const Eigen::Vector3d& c_E) {
  core::Pose X_EO = core::Pose::Identity();
  X_EO.translation() = c_E;
  return X_EO.inverse();
}

// An arm carrying 0.5 kg with its centre of mass at c_E, a hand whose fingers all close on it,
// and the executor of a grasp and lift with the in-hand look.
struct InHandRig {
  explicit InHandRig(const Eigen::Vector3d& c_E, const LoadIdentificationConfig& config = {})
      : arm(0.5, c_E), e_man(arm), e_gr(hand), exec(e_man, e_gr, config) {
    hand.obstacle_ << 1.0, 1.0, 1.0;
  }
  // What the look made of the object, after a successful run.
  InHandLocalisation Run(
      const core::Pose& X_OE_planned, ObjectLocator locate,
      const perception::PoseInformation& planned_from = perception::PoseInformation::Zero()) {
    exec.Start(GraspAndLift(&arm), 0.0, X_OE_planned, std::move(locate), planned_from);
    const ExecutedRun r = Execute(exec, arm, hand);
    EXPECT_EQ(r.status.state, ExecutionState::kSucceeded) << r.status.reason;
    EXPECT_TRUE(exec.in_hand().has_value());
    return exec.in_hand().value_or(InHandLocalisation{});
  }
  // A camera that sees the object off_W from the planned grasp, with this information.
  ObjectLocator CameraSeeing(const core::Pose& X_OE_planned, const Eigen::Vector3d& off_W,
                             const perception::PoseInformation& information) {
    return [this, X_OE_planned, off_W, information]() -> std::optional<SeenObject> {
      core::Pose X_WO = arm.reading().X_WE * X_OE_planned.inverse();
      X_WO.translation() += off_W;
      return SeenObject{X_WO, information};
    };
  }

  LoadedArm arm;
  testing::FakeHand hand;
  ManipulatorEffector e_man;
  GripperEffector e_gr;
  PlanExecutor exec;
};

// A lone tag fixes the pose across its line of sight, not along it: the correction follows the
// camera across and keeps the planned grasp along, whatever the camera says there.
TEST(PlanExecutor, TheInHandCorrectionTakesWhatTheCameraPinsDownAndKeepsTheRest) {
  const Eigen::Vector3d c_E(0, 0, 0.12);
  InHandRig rig(c_E);
  const core::Pose X_OE_planned = PlannedGraspAt(c_E);
  // seen 4 mm off along world x (well measured) and 6 mm along world z (the line of sight here,
  // along gravity, which the wrist cannot see either)
  const Eigen::Vector3d off_W(0.004, 0, 0.006);
  perception::PoseInformation info = perception::IsotropicPoseInformation(1e-6, 1e-6);
  info(5, 5) = 0;  // nothing about z
  const InHandLocalisation h = rig.Run(X_OE_planned, rig.CameraSeeing(X_OE_planned, off_W, info));
  EXPECT_TRUE(h.corrected) << h.reason;
  EXPECT_TRUE(h.wrist_used);
  // the camera alone said 7.2 mm
  EXPECT_NEAR(core::ComparePoses(h.X_OE_camera, X_OE_planned).position, off_W.norm(), 1e-9);
  // the believed object, in the world, moved along x only: the camera's 1e-6 m outweighs the
  // wrist's 0.5 mm (which says 0 across gravity) and the prior's 3 mm
  const core::Pose X_WE = rig.exec.load()->X_WE;
  const Eigen::Vector3d moved =
      (X_WE * h.X_OE_seen.inverse()).translation() - (X_WE * X_OE_planned.inverse()).translation();
  EXPECT_NEAR(moved.x(), 0.004, 1e-6);
  EXPECT_NEAR(moved.y(), 0, 1e-6);
  EXPECT_NEAR(moved.z(), 0, 1e-6);
  EXPECT_NEAR(h.correction.position, 0.004, 1e-6);
}

// Fingers over every tag: the wrist alone moves the carry across gravity, by the share of its
// information in the whole, 3 mm * sigma_p^2 / (sigma_p^2 + sigma_w^2).
TEST(PlanExecutor, TheWristCorrectsTheCarryWhenTheCameraSeesNothing) {
  InHandRig rig(Eigen::Vector3d(0.003, 0, 0.12));  // the object sits 3 mm off the planned grasp
  const InHandLocalisation h = rig.Run(PlannedGraspAt(Eigen::Vector3d(0, 0, 0.12)),
                                       [] { return std::optional<SeenObject>(); });
  EXPECT_FALSE(h.located);
  EXPECT_TRUE(h.wrist_used);
  EXPECT_TRUE(h.corrected);
  const LoadIdentificationConfig config;
  const double sp2 = std::pow(config.in_hand_prior_position_m, 2);
  const double sw2 = std::pow(config.in_hand_wrist_com_sigma_m, 2);
  const Eigen::Vector3d c_seen = h.X_OE_seen.inverse().translation();  // the object's origin in E
  EXPECT_NEAR(c_seen.x(), 0.003 * sp2 / (sp2 + sw2), 1e-6);
  EXPECT_NEAR(c_seen.y(), 0, 1e-6);
  EXPECT_NEAR(c_seen.z(), 0.12, 1e-6);  // along gravity: the planned grasp
}

// What the hand sees may be closing's shift or B_env's error, and only the shift is the carry's
// to make up: equally uncertain, half of it is taken (a perfect camera sees the object 4 mm off,
// the carry moves by 2 mm).
TEST(PlanExecutor, TheCarryTakesTheShiftsShareOfWhatTheHandSees) {
  const Eigen::Vector3d c_E(0, 0, 0.12);
  LoadIdentificationConfig config;
  config.in_hand_wrist_com_sigma_m = 1e3;  // the wrist's view weighs nothing here
  InHandRig rig(c_E, config);
  const core::Pose X_OE_planned = PlannedGraspAt(c_E);
  const perception::PoseInformation b_env = perception::IsotropicPoseInformation(
      config.in_hand_prior_rotation_deg * M_PI / 180, config.in_hand_prior_position_m);
  const InHandLocalisation h =
      rig.Run(X_OE_planned,
              rig.CameraSeeing(X_OE_planned, Eigen::Vector3d(0.004, 0, 0),
                               perception::IsotropicPoseInformation(1e-9, 1e-9)),
              b_env);
  EXPECT_TRUE(h.corrected);
  EXPECT_NEAR(h.correction.position, 0.002, 1e-7);
}

// An object seen, or believed with the wrist's view, more than 4 cm off the planned grasp is a
// perception error: the carry stays as planned.
TEST(PlanExecutor, AnObjectFarOffThePlannedGraspIsNotFollowed) {
  const Eigen::Vector3d c_E(0, 0, 0.12);
  const core::Pose X_OE_planned = PlannedGraspAt(c_E);
  InHandRig camera(c_E);
  const InHandLocalisation seen = camera.Run(
      X_OE_planned, camera.CameraSeeing(X_OE_planned, Eigen::Vector3d(0.06, 0, 0),
                                        perception::IsotropicPoseInformation(1e-6, 1e-6)));
  EXPECT_TRUE(seen.located);
  EXPECT_FALSE(seen.corrected);
  EXPECT_NE(seen.reason.find("seen 0.0600 m"), std::string::npos) << seen.reason;
  EXPECT_NE(seen.reason.find("perception error"), std::string::npos) << seen.reason;

  InHandRig wrist(Eigen::Vector3d(0.06, 0, 0.12));  // the load's centre 6 cm off
  const InHandLocalisation believed =
      wrist.Run(X_OE_planned, [] { return std::optional<SeenObject>(); });
  EXPECT_TRUE(believed.wrist_used);
  EXPECT_FALSE(believed.corrected);
  EXPECT_NE(believed.reason.find("believed"), std::string::npos) << believed.reason;
}

TEST(PlanExecutor, TheRecheckAfterTheCarrySeesALoadThatMovedInTheHand) {
  const Eigen::Vector3d c_E(0.005, -0.01, 0.12);
  LoadedArm arm(0.7, c_E);
  testing::FakeHand hand;
  hand.obstacle_ << 1.0, 1.0, 1.0;
  ManipulatorEffector e_man(arm);
  GripperEffector e_gr(hand);
  PlanExecutor exec(e_man, e_gr);
  const core::Plan plan = GraspAndLift(&arm);
  exec.Start(plan, 0.0);
  ExecutedRun r;
  for (int i = 0; i < 20000; ++i) {
    r.status = exec.Step(r.t);
    if (r.status.state != ExecutionState::kRunning) break;
    // once the load is known, the object slides 15 mm along E's x and 30 mm along its z
    if (exec.load()) arm.MoveLoad(c_E + Eigen::Vector3d(0.015, 0, 0.03));
    arm.Step(kDt);
    hand.Advance(kDt);
    r.t += kDt;
  }
  ASSERT_EQ(r.status.state, ExecutionState::kSucceeded) << r.status.reason;
  ASSERT_TRUE(exec.load_recheck().has_value());
  // the hand points down throughout: the slide across gravity is seen, the one along it is not
  EXPECT_NEAR(exec.load_recheck()->com_shift_m, 0.015, 1e-6);
  EXPECT_FALSE(LoadRecheckVerdict(exec.load_recheck(), 0.01).ok);
}

TEST(PlanExecutor, ALoadStillOnTheTableIsSampledAgainOnceTheArmCarriesTheEstimate) {
  const Eigen::Vector3d c_E(0.005, -0.01, 0.12);
  for (const LoadedArm::Table table : {LoadedArm::Table::kUntilLoaded, LoadedArm::Table::kAlways}) {
    LoadedArm arm(0.8, c_E);
    arm.TouchTable(table);
    testing::FakeHand hand;
    hand.obstacle_ << 1.0, 1.0, 1.0;
    ManipulatorEffector e_man(arm);
    GripperEffector e_gr(hand);
    PlanExecutor exec(e_man, e_gr);
    exec.Start(GraspAndLift(&arm), 0.0);
    const ExecutedRun r = Execute(exec, arm, hand);
    ASSERT_EQ(r.status.state, ExecutionState::kSucceeded) << r.status.reason;
    ASSERT_TRUE(exec.load() && exec.load()->estimate.ok);
    const LoadIdentification& l = *exec.load();
    const LoadIdentificationConfig config;
    if (table == LoadedArm::Table::kUntilLoaded) {
      // the first pass saw 60 % of the weight and a push no weight makes; the second, carrying
      // that, hung free
      EXPECT_EQ(l.passes, 2);
      EXPECT_TRUE(l.hanging_free);
      EXPECT_NEAR(l.estimate.mass, 0.8, 1e-6);
      EXPECT_NEAR(l.estimate.com_E.x(), c_E.x(), 1e-6);
      EXPECT_NEAR(l.estimate.com_E.y(), c_E.y(), 1e-6);
      // each pass settles and samples again
      EXPECT_NEAR(l.t_start - exec.grasp_time(), 0.2 * 2.0 + 2 * config.settle + config.sample,
                  3e-3);
    } else {
      EXPECT_EQ(l.passes, config.passes);  // it never hung free: the last estimate is kept
      EXPECT_FALSE(l.hanging_free);
      ASSERT_TRUE(exec.load_recheck().has_value());
      EXPECT_FALSE(exec.load_recheck()->hanging_free);
      EXPECT_TRUE(LoadRecheckVerdict(exec.load_recheck(), 0.01).ok);  // the pads decide
      EXPECT_FALSE(WristJudgesHold(exec.load_recheck(), 0.01));
    }
  }
}

TEST(PlanExecutor, SkipsTheLoadAndTheLookWhenTheCarryDoesNotLift) {
  LoadedArm arm(0.5, Eigen::Vector3d(0, 0, 0.1));
  testing::FakeHand hand;
  hand.obstacle_ << 1.0, 1.0, 1.0;
  ManipulatorEffector e_man(arm);
  GripperEffector e_gr(hand);
  PlanExecutor exec(e_man, e_gr);
  core::Pose X = arm.reading().X_WE;
  core::Pose X_side = X;
  X_side.translation().x() += 0.1;  // a carry along the table
  core::MoveGripperAction close;
  close.q << 0, 1.5, 1.5, 1.5;
  core::Plan plan;
  plan.actions = {MoveTo(X, 0.2), close, core::GraspAction{}, MoveTo(X_side, 1.0)};
  exec.Start(plan, 0.0, core::Pose::Identity(), [] { return std::optional<SeenObject>(); });
  const ExecutedRun r = Execute(exec, arm, hand);
  ASSERT_EQ(r.status.state, ExecutionState::kSucceeded) << r.status.reason;
  ASSERT_TRUE(exec.load().has_value());
  EXPECT_FALSE(exec.load()->attempted);
  EXPECT_NE(exec.load()->reason.find("rises"), std::string::npos) << exec.load()->reason;
  EXPECT_EQ(arm.setpoint().load_mass, 0);
  EXPECT_FALSE(exec.in_hand().has_value());  // no still phase, so no look at the object
}

}  // namespace
}  // namespace wg::agent
