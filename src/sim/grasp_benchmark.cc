#include "sim/grasp_benchmark.h"

#include <cmath>

#include "grasp/quality.h"

namespace wg::sim {

GraspTrial RunGraspTrial(HandSimulation& hs, const grasp::GraspRecord& g,
                         const Eigen::Vector3d& pull_O, const GraspTrialParams& p) {
  GraspTrial trial;
  trial.grasp_id = g.id;
  const double dt = hs.model()->opt.timestep;
  hs.PlaceHand(g.X_OE, g.q_pre);
  HandCommand close;
  close.target << g.q_pre(0), kProximalMax, kProximalMax, kProximalMax;
  close.max_velocity.setConstant(p.close_velocity);
  close.max_current.setConstant(p.close_current);
  hs.hand().SetCommand(close);
  // close until every finger has stalled
  double still = 0;
  Eigen::Vector4d q_prev = hs.hand_state().q;
  for (double t = 0; t < p.close_timeout && still < p.stall_time; t += dt) {
    hs.Step();
    const Eigen::Vector4d q = hs.hand_state().q;
    still = (q - q_prev).cwiseAbs().maxCoeff() / dt < p.stall_speed ? still + dt : 0;
    q_prev = q;
  }
  for (double t = 0; t < p.settle_time; t += dt) hs.Step();
  trial.normal_force = hs.TotalContactForce();
  const core::Pose X_EO0 = hs.HandPose().inverse() * hs.ObjectPose();
  if (trial.normal_force < 0.05 || X_EO0.translation().norm() > 1.0) {
    trial.reason = "the object was lost while the fingers closed";
    return trial;
  }
  trial.valid = true;
  core::Wrench w = core::Wrench::Zero();
  w.head<3>() = pull_O.normalized();
  trial.wq_unit = grasp::WrenchQuality(g.gws, w);
  trial.predicted_force = trial.wq_unit * trial.normal_force;
  // pull with a rising force, fixed in the object frame, until the object slips in the hand
  for (double t = 0;; t += dt) {
    const double f = p.ramp * t;
    if (f >= p.max_force) {
      trial.slip_force = p.max_force;
      trial.held_to_max = true;
      break;
    }
    hs.PushObject(hs.ObjectPose().linear() * pull_O.normalized() * f);
    hs.Step();
    const auto drift = core::ComparePoses(X_EO0, hs.HandPose().inverse() * hs.ObjectPose());
    if (drift.position > p.slip_distance || drift.rotation > p.slip_angle_deg * M_PI / 180) {
      trial.slip_force = f;
      break;
    }
  }
  hs.PushObject(Eigen::Vector3d::Zero());
  return trial;
}

}  // namespace wg::sim
