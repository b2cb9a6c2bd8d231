#include "agent/regrasp.h"

#include <algorithm>
#include <cmath>

namespace wg::agent {
namespace {

double Degrees(double rad) { return rad * 180 / M_PI; }

// wraps to (-180, 180]
double Wrap(double deg) {
  double w = std::fmod(deg, 360.0);
  if (w <= -180) w += 360;
  if (w > 180) w -= 360;
  return w;
}

}  // namespace

std::vector<double> PlacementTurns(const core::Pose& X_WO, double min_turn_deg) {
  const Eigen::Matrix3d& R = X_WO.linear();
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(R(2, k)) < std::abs(R(2, axis))) axis = k;
  const double yaw = Degrees(std::atan2(R(1, axis), R(0, axis)));
  std::vector<double> turns;
  for (int k = 0; k < 4; ++k) {
    const double turn = Wrap(90.0 * k - yaw);
    if (std::abs(turn) >= min_turn_deg) turns.push_back(turn);
  }
  std::stable_sort(turns.begin(), turns.end(),
                   [](double a, double b) { return std::abs(a) < std::abs(b); });
  return turns;
}

core::Pose TurnedAboutZ(const core::Pose& X_WO, double turn_deg) {
  core::Pose X = X_WO;
  X.linear() =
      Eigen::AngleAxisd(turn_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      X_WO.linear();
  return X;
}

core::TaskSpec PlacementTask(const std::string& object, double turn_deg,
                             const RegraspParams& params) {
  core::TaskSpec t;
  t.object = object;
  const Eigen::Vector3d up(0, 0, params.lift), down(0, 0, params.set_down);
  t.poses.push_back({up, Eigen::Vector3d::UnitZ(), 0, 0});
  t.poses.push_back({up, Eigen::Vector3d::UnitZ(), turn_deg, 0});
  t.poses.push_back({down, Eigen::Vector3d::UnitZ(), turn_deg, 0});
  core::TaskWrenchSpec gravity;
  gravity.gravity = true;
  t.wrenches.push_back(gravity);
  return t;
}

core::TaskSpec TaskFromPlacedPose(const core::TaskSpec& task, const core::Pose& X_WO0,
                                  const core::Pose& X_WO_now) {
  core::TaskSpec out = task;
  const std::vector<core::Pose> goal = core::TaskObjectPoses(X_WO0, task);
  for (size_t k = 0; k < out.poses.size(); ++k) {
    core::TaskPoseSpec& p = out.poses[k];
    p.translate = goal[k].translation() - X_WO_now.translation();
    if (k + 1 < out.poses.size()) continue;
    // the turn that takes X_WO_now's orientation to the goal's
    const Eigen::AngleAxisd turn(goal[k].linear() * X_WO_now.linear().transpose());
    p.axis = turn.angle() > 0 ? turn.axis() : Eigen::Vector3d::UnitX();
    p.angle_deg = Degrees(turn.angle());
  }
  return out;
}

}  // namespace wg::agent
