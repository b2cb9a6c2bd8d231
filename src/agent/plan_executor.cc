#include "agent/plan_executor.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <cstdio>

#include "core/interpolation.h"
#include "core/task_wrench_schedule.h"

namespace wg::agent {

PlanExecutor::PlanExecutor(ManipulatorEffector& manipulator, GripperEffector& gripper,
                           LoadIdentificationConfig load)
    : manipulator_(manipulator), gripper_(gripper), load_config_(load) {}

void PlanExecutor::Start(const core::Plan& plan, double t_now, const core::Pose& X_OE_planned,
                         ObjectLocator locate, const perception::PoseInformation& planned_from) {
  Start(plan, t_now);
  X_OE_planned_ = X_OE_planned;
  locate_ = std::move(locate);
  planned_from_ = planned_from;
}

void PlanExecutor::Start(const core::Plan& plan, double t_now) {
  X_OE_planned_.reset();
  locate_ = nullptr;
  in_hand_.reset();
  plan_ = plan;
  grasp_.reset();
  grasp_time_ = -1;
  action_start_time_ = -1;
  manipulator_.SetGrasping(false);
  manipulator_.SetLoad(0, Eigen::Vector3d::Zero());
  load_.reset();
  load_recheck_.reset();
  load_samples_.clear();
  grasp_phase_ = GraspPhase::kCheck;
  status_ = {ExecutionState::kRunning, 0, ""};
  action_started_ = false;
  if (plan_.actions.empty())
    status_ = {ExecutionState::kSucceeded, -1, ""};
  else
    StartAction(t_now);
}

void PlanExecutor::Fail(const std::string& why) {
  status_.state = ExecutionState::kFailed;
  status_.reason = "action " + std::to_string(status_.action) + " (" +
                   core::ActionName(plan_.actions[status_.action]) + "): " + why;
}

void PlanExecutor::StartAction(double t_now) {
  const core::PlanAction& a = plan_.actions[status_.action];
  action_started_ = true;
  action_start_time_ = t_now;
  if (const auto* mj = std::get_if<core::MoveJointAction>(&a))
    manipulator_.StartJoint(*mj, t_now);
  else if (const auto* mt = std::get_if<core::MoveTaskAction>(&a))
    manipulator_.StartTask(*mt, t_now);
  else if (const auto* mg = std::get_if<core::MoveGripperAction>(&a)) {
    if (grasp_) {
      // after the Grasp a gripper motion lets go (a placement): the arm no longer carries a load
      manipulator_.SetGrasping(false);
      manipulator_.SetLoad(0, Eigen::Vector3d::Zero());
    }
    gripper_.StartMove(*mg, t_now);
  }
}

ExecutionStatus PlanExecutor::Step(double t_now) {
  const EffectorStatus man = manipulator_.Step(t_now);
  const EffectorStatus gr = gripper_.Step(t_now);
  if (status_.state != ExecutionState::kRunning) return status_;
  const core::PlanAction& a = plan_.actions[status_.action];
  bool done = false;
  if (man.state == EffectorState::kError) {
    Fail(man.reason);
    return status_;
  }
  if (std::holds_alternative<core::MoveJointAction>(a) ||
      std::holds_alternative<core::MoveTaskAction>(a)) {
    done = man.state == EffectorState::kDone;
    if (done && status_.action == core::CarryActionIndex(plan_)) done = RecheckStep(t_now);
  } else if (std::holds_alternative<core::MoveGripperAction>(a)) {
    done = gr.state == EffectorState::kDone;
  } else {
    done = GraspStep(t_now);
    if (status_.state == ExecutionState::kFailed) return status_;
  }
  if (done) {
    if (++status_.action >= int(plan_.actions.size())) {
      status_.state = ExecutionState::kSucceeded;
      status_.action = int(plan_.actions.size()) - 1;
    } else {
      StartAction(t_now);
    }
  }
  return status_;
}

bool PlanExecutor::GraspStep(double t_now) {
  switch (grasp_phase_) {
    case GraspPhase::kCheck:
      // read psi, store it (alpha), verify every finger has contact
      grasp_ = gripper_.Grasp();
      grasp_time_ = t_now;
      if (!grasp_->ok) {
        Fail(grasp_->reason);
        return false;
      }
      manipulator_.SetGrasping(true);
      return !StartLoadIdentification(t_now);
    case GraspPhase::kLift:
      if (t_now < t_sample_start_) return false;
      grasp_phase_ = GraspPhase::kStill;
      [[fallthrough]];
    case GraspPhase::kStill:
      load_samples_.push_back(SampleWrist());
      if (t_now < t_sample_end_) return false;
      return FinishLoadIdentification(t_now);
  }
  return true;
}

bool PlanExecutor::StartLoadIdentification(double t_now) {
  const auto skip = [this](const std::string& why) {
    load_ = LoadIdentification{};
    load_->reason = why;
    return false;
  };
  const int carry = core::CarryActionIndex(plan_);
  if (!load_config_.enabled) return skip("load identification is off");
  if (carry <= status_.action) return skip("no carry after the grasp");
  const auto& move = std::get<core::MoveTaskAction>(plan_.actions[carry]);
  const ArmSetpoint& sp = manipulator_.setpoint();
  const core::Pose X0 =
      sp.mode == ArmControlMode::kCartesianImpedance ? sp.X_WE_d : manipulator_.reading().X_WE;
  const core::TaskWaypoint& first = move.s_r.front();
  const double rise = first.X_WE.translation().z() - X0.translation().z();
  if (!(rise >= load_config_.lift)) {
    char msg[120];
    std::snprintf(msg, sizeof(msg), "the carry's first segment rises %.4f m, less than %.4f m",
                  rise, load_config_.lift);
    return skip(msg);
  }
  // rise along the carry's own first segment, then hold still there
  const double u = load_config_.lift / rise;
  X_lift_ = core::InterpolatePose(X0, first.X_WE, u);
  manipulator_.SetLoad(0, Eigen::Vector3d::Zero());
  pending_load_ = LoadIdentification{};
  pending_load_.attempted = true;
  HoldStillAndSample(t_now, u * first.t);
  return true;
}

void PlanExecutor::HoldStillAndSample(double t_now, double rise_time) {
  core::MoveTaskAction hold;
  hold.s_r = {{X_lift_, rise_time, std::nullopt},
              {X_lift_, load_config_.settle + load_config_.sample, std::nullopt}};
  manipulator_.StartTask(hold, t_now);
  t_sample_start_ = t_now + rise_time + load_config_.settle;
  t_sample_end_ = t_sample_start_ + load_config_.sample;
  load_samples_.clear();
  grasp_phase_ = GraspPhase::kLift;
}

bool PlanExecutor::FinishLoadIdentification(double t_now) {
  LoadIdentification& l = pending_load_;
  // the object's centre where the plan holds it: the centre of mass of a uniform cuboid, for the
  // component along gravity that holding still cannot show
  const auto& carry = std::get<core::MoveTaskAction>(plan_.actions[core::CarryActionIndex(plan_)]);
  l.estimate = EstimateLoad(load_samples_, kMinLoadMass, carry.pivot_E);
  load_samples_.clear();
  l.t_start = t_sample_start_;
  l.t_end = t_sample_end_;
  l.X_WE = manipulator_.reading().X_WE;
  ++l.passes;
  l.hanging_free = HangsFree(l.estimate, load_config_.max_residual_per_newton);
  if (l.estimate.ok) {
    manipulator_.SetLoad(l.estimate.mass, l.estimate.com_E);
    if (!l.hanging_free && l.passes < load_config_.passes) {
      HoldStillAndSample(t_now, 0);  // again, now carrying the estimate
      return false;
    }
  } else {
    l.reason = l.estimate.reason;
  }
  load_ = l;
  grasp_phase_ = GraspPhase::kCheck;
  CorrectCarry();
  return true;
}

core::Status LoadRecheckVerdict(const std::optional<LoadRecheck>& recheck, double max_load_shift) {
  if (!recheck) return core::Status::Ok();
  char msg[200];
  if (!recheck->estimate.ok) {
    std::snprintf(msg, sizeof(msg),
                  "the wrist feels no load after the task (%s): the object is lost",
                  recheck->estimate.reason.c_str());
    return core::Status::Fail(msg);
  }
  if (!recheck->hanging_free) return core::Status::Ok();  // the pads decide alone
  if (recheck->com_shift_m > max_load_shift) {
    std::snprintf(msg, sizeof(msg),
                  "the wrist sees the load's centre of mass %.1f mm from where it was at the grasp "
                  "(at most %.1f mm): the object moved in the hand",
                  1e3 * recheck->com_shift_m, 1e3 * max_load_shift);
    return core::Status::Fail(msg);
  }
  return core::Status::Ok();
}

bool WristJudgesHold(const std::optional<LoadRecheck>& recheck, double max_load_shift) {
  return recheck && recheck->estimate.ok && recheck->hanging_free && std::isfinite(max_load_shift);
}

bool PlanExecutor::RecheckStep(double t_now) {
  if (load_recheck_ || !load_ || !load_->estimate.ok) return true;  // done, or nothing to compare
  if (load_samples_.empty()) t_recheck_start_ = t_now;
  // the carry has settled at its last pose (the effector's settle time): sample as after the grasp
  load_samples_.push_back(SampleWrist());
  if (t_now < t_recheck_start_ + load_config_.sample) return false;
  LoadRecheck r;
  r.estimate = EstimateLoad(load_samples_);
  load_samples_.clear();
  r.t_start = t_recheck_start_;
  r.t_end = t_now;
  r.X_WE = manipulator_.reading().X_WE;
  r.hanging_free = HangsFree(r.estimate, load_config_.max_residual_per_newton);
  if (r.estimate.ok)
    r.com_shift_m = SeenComShift(load_->estimate.com_E, load_->X_WE.linear(), r.estimate.com_E,
                                 r.X_WE.linear());
  load_recheck_ = r;
  return true;
}

LoadSample PlanExecutor::SampleWrist() const {
  const Eigen::Matrix3d R_WE = manipulator_.reading().X_WE.linear();
  const ArmSetpoint& sp = manipulator_.setpoint();
  return {R_WE, manipulator_.EstimatedToolWrench() + LoadWrench(sp.load_mass, sp.load_com_E, R_WE)};
}

namespace {

using Covariance = Eigen::Matrix<double, 6, 6>;

// The covariance an information stands for; zero (exactly known) when it is not positive
// definite, as for a pose that came with no information.
Covariance CovarianceOf(const perception::PoseInformation& information) {
  const Eigen::LDLT<perception::PoseInformation> ldlt(information);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0)) return Covariance::Zero();
  return ldlt.solve(Covariance::Identity());
}

}  // namespace

std::optional<SeenObject> PlanExecutor::WristSeesObject(const core::Pose& X_WO_now) const {
  if (!load_ || !load_->estimate.ok || !load_->hanging_free) return std::nullopt;
  // the object's frame is at its centre of mass: the load's, seen across gravity from one
  // orientation (along it the estimate holds the planned grasp's prior), fully from several
  Eigen::Matrix3d seen = Eigen::Matrix3d::Identity();
  if (load_->estimate.observed_axes < 3) seen(2, 2) = 0;  // gravity is along world z
  SeenObject wrist{X_WO_now, perception::PoseInformation::Zero()};
  wrist.X_WO.translation() = load_->X_WE * load_->estimate.com_E;
  const double s = load_config_.in_hand_wrist_com_sigma_m;
  wrist.information.bottomRightCorner<3, 3>() = seen / (s * s);
  return wrist;
}

std::string PlanExecutor::TooFarOff(const char* how, const core::PoseError& e) const {
  if (e.position <= load_config_.max_correction_m &&
      e.rotation * 180 / M_PI <= load_config_.max_correction_deg)
    return "";
  char msg[160];
  std::snprintf(msg, sizeof(msg),
                "the object %s %.4f m / %.2f deg from the planned grasp: taken for a perception "
                "error",
                how, e.position, e.rotation * 180 / M_PI);
  return msg;
}

void PlanExecutor::CorrectCarry() {
  if (!X_OE_planned_ || !locate_) return;
  InHandLocalisation h;
  const core::Pose& X_WE = manipulator_.reading().X_WE;
  const core::Pose X_WO_planned = X_WE * X_OE_planned_->inverse();
  // Where the object is now differs from the planned pose by the shift of closing (what the
  // carry must make up for) and by B_env's error (which the carry cannot see: the goal is where
  // B_env put the object, moved by the task). The in-hand views measure both together.
  const Covariance shift =
      perception::IsotropicPoseInformation(load_config_.in_hand_prior_rotation_deg * M_PI / 180,
                                           load_config_.in_hand_prior_position_m)
          .inverse();
  const Covariance both = shift + CovarianceOf(planned_from_);
  core::Pose X_WO = X_WO_planned;
  perception::PoseInformation information = both.inverse();
  const auto fuse = [&](const SeenObject& o) {
    X_WO = perception::FusePoses(X_WO, information, o.X_WO, o.information);
    information += o.information;
  };
  if (const std::optional<SeenObject> seen = locate_()) {
    h.located = true;
    h.X_OE_camera = seen->X_WO.inverse() * X_WE;
    h.reason = TooFarOff("seen", core::ComparePoses(h.X_OE_camera, *X_OE_planned_));
    if (h.reason.empty()) fuse(*seen);
  } else {
    h.reason = "the camera did not locate the object in the hand";
  }
  // a perception error is not corrected by the wrist either: something is off with the grasp
  if (h.located && !h.reason.empty()) {
    h.X_OE_seen = h.X_OE_camera;
    h.correction = core::ComparePoses(h.X_OE_camera, *X_OE_planned_);
    in_hand_ = h;
    return;
  }
  if (const std::optional<SeenObject> wrist = WristSeesObject(X_WO)) {
    fuse(*wrist);
    h.wrist_used = true;
  }
  // the shift's share of what the views saw (the conditional mean of a Gaussian split in two)
  const perception::PoseTangent seen = perception::PoseDifference(X_WO_planned, X_WO);
  X_WO = perception::RetractPose(X_WO_planned, shift * both.ldlt().solve(seen));
  h.X_OE_seen = X_WO.inverse() * X_WE;
  h.correction = core::ComparePoses(h.X_OE_seen, *X_OE_planned_);
  if (!h.located && !h.wrist_used) {
    in_hand_ = h;
    return;
  }
  if (const std::string why = TooFarOff("believed", h.correction); !why.empty()) {
    h.reason = why;
    in_hand_ = h;
    return;
  }
  // X_WE_k' X_EO_seen = X_WO_k = X_WE_k X_EO_planned
  const core::Pose C = X_OE_planned_->inverse() * h.X_OE_seen;
  const int carry_index = core::CarryActionIndex(plan_);
  auto& carry = std::get<core::MoveTaskAction>(plan_.actions[carry_index]);
  carry.pivot_E = h.X_OE_seen.inverse().translation();  // the object turns about its centre
  // the carry and what follows it in the hand (a placement's back-off) move with the object
  for (size_t i = size_t(carry_index); i < plan_.actions.size(); ++i)
    if (auto* move = std::get_if<core::MoveTaskAction>(&plan_.actions[i]))
      for (core::TaskWaypoint& w : move->s_r) w.X_WE = w.X_WE * C;
  h.corrected = true;
  in_hand_ = h;
}

}  // namespace wg::agent
