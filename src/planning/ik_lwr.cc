#include "planning/ik_lwr.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"

namespace wg::planning {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;
constexpr double kLimitTol = 1e-9;        // [rad] round-off allowed beyond a limit, then clamped
constexpr double kRootTol = 1e-12;        // acos argument slack, and where two roots coincide
constexpr double kWristSingular = 1e-10;  // |sin theta_6| below which the wrist is singular
constexpr double kStructureTol = 1e-9;

double Penalty(double x) { return x > 0 ? x * x : 0.0; }

Eigen::Matrix3d Rz(double c, double s) {
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

Eigen::Matrix3d Ry(double c, double s) {
  Eigen::Matrix3d R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}

}  // namespace

double IkCost(const core::Vector7& q, const core::Vector7& lower, const core::Vector7& upper,
              const IkCostParams& params) {
  double cost = 0;
  for (int i = 0; i < 7; ++i) {
    const double d = std::min(q(i) - lower(i), upper(i) - q(i));
    cost += Penalty((params.limit_margin - d) / params.limit_margin);
  }
  const double s = std::abs(q(params.singular_joint));
  cost += Penalty((params.singularity_margin - s) / params.singularity_margin);
  return cost;
}

LwrIk::LwrIk(const robot::ArmModel& arm, LwrIkOptions options) : options_(options) {
  const robot::Chain& chain = arm.chain();
  const std::string& src = arm.tree().source();
  if (options_.free_joint != 2) {
    throw core::InputError("", "free_joint",
                           "only 2 (arm_2_joint) is supported by the analytic IK, got " +
                               std::to_string(options_.free_joint));
  }
  if (!(options_.free_increment > 0)) {
    throw core::InputError("", "free_joint_increment", "must be > 0");
  }
  // the closed form needs every joint origin on the previous joint's z axis, unrotated, and the
  // axes alternating z, y
  double z[7];
  for (int i = 0; i < 7; ++i) {
    const robot::Joint& j = chain.joints()[i];
    const core::Pose& X = chain.JointOrigin(i);
    if (j.type == robot::JointType::kPrismatic ||
        !X.linear().isApprox(Eigen::Matrix3d::Identity(), kStructureTol) ||
        std::abs(X.translation().x()) > kStructureTol ||
        std::abs(X.translation().y()) > kStructureTol) {
      throw core::InputError(src, "joint " + j.name,
                             "not an offset-free S-R-S arm (origin must be a z translation)");
    }
    z[i] = X.translation().z();
    const Eigen::Vector3d nominal =
        i % 2 == 0 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    const double dot = chain.JointAxis(i).dot(nominal);
    if (std::abs(std::abs(dot) - 1) > kStructureTol) {
      throw core::InputError(
          src, "joint " + j.name,
          "not an S-R-S arm (axis must be +-" + std::string(i % 2 == 0 ? "z" : "y") + ")");
    }
    sign_[i] = dot > 0 ? 1 : -1;
  }
  const core::Pose& X_tip = chain.TipOffset();
  if (X_tip.translation().head<2>().norm() > kStructureTol) {
    throw core::InputError(src, "link " + chain.tip(), "tip must lie on the last joint's z axis");
  }
  R_tip_ = X_tip.linear();
  d_bs_ = z[0] + z[1];
  d_se_ = z[2] + z[3];
  d_ew_ = z[4] + z[5];
  d_wf_ = z[6] + X_tip.translation().z();
  if (!(d_se_ > 0 && d_ew_ > 0)) {
    throw core::InputError(src, "", "upper arm and forearm lengths must be positive");
  }
  lower_ = arm.lower();
  upper_ = arm.upper();
  X_FE_ = arm.X_FE();
}

LwrIk::Target LwrIk::Prepare(const core::Pose& X_BF) const {
  Target t;
  t.R = X_BF.linear() * R_tip_.transpose();
  t.w = X_BF.translation() - d_wf_ * t.R.col(2) - Eigen::Vector3d(0, 0, d_bs_);
  const double c4 = (t.w.squaredNorm() - d_se_ * d_se_ - d_ew_ * d_ew_) / (2.0 * d_se_ * d_ew_);
  if (!(std::abs(c4) <= 1.0 + kRootTol)) return t;  // out of reach (or NaN input)
  const double a = std::acos(std::clamp(c4, -1.0, 1.0));
  t.theta4[0] = a;
  t.theta4[1] = -a;
  // stretched or folded elbow: the two roots coincide
  t.num_elbow = (a < kRootTol || a > M_PI - kRootTol) ? 1 : 2;
  return t;
}

bool LwrIk::Fit(int joint, double* q) const {
  double a = std::remainder(*q, kTwoPi);
  if (!options_.enforce_limits) {
    *q = a;
    return true;
  }
  const double lo = lower_(joint), hi = upper_(joint);
  if (a < lo - kLimitTol) {
    a += kTwoPi;
  } else if (a > hi + kLimitTol) {
    a -= kTwoPi;
  }
  if (a < lo - kLimitTol || a > hi + kLimitTol) return false;
  *q = std::clamp(a, lo, hi);
  return true;
}

int LwrIk::SolveSample(const Target& t, double free_value, std::vector<IkSolution>* out) const {
  if (t.num_elbow == 0) return 0;
  const int fj = options_.free_joint;
  if (options_.enforce_limits &&
      (free_value < lower_(fj) - kLimitTol || free_value > upper_(fj) + kLimitTol)) {
    return 0;
  }
  const double th3 = sign_[2] * free_value;
  const double c3 = std::cos(th3), s3 = std::sin(th3);
  const double atan_w = std::atan2(t.w.y(), t.w.x());
  int count = 0;
  for (int e = 0; e < t.num_elbow; ++e) {
    const double th4 = t.theta4[e];
    const double c4 = std::cos(th4), s4 = std::sin(th4);
    // wrist in frame 2 (before joints 1, 2 rotate it)
    const double vx = d_ew_ * s4 * c3, vy = d_ew_ * s4 * s3, vz = d_se_ + d_ew_ * c4;
    const double r = std::hypot(vx, vz);
    if (r < kRootTol) continue;
    const double ratio = t.w.z() / r;
    if (!(std::abs(ratio) <= 1.0 + kRootTol)) continue;  // this free value cannot reach w_z
    const double alpha = std::atan2(vx, vz);
    const double b = std::acos(std::clamp(ratio, -1.0, 1.0));
    const int num_shoulder = (b < kRootTol || b > M_PI - kRootTol) ? 1 : 2;
    const Eigen::Matrix3d R_24 = Rz(c3, s3) * Ry(c4, s4);
    for (int sh = 0; sh < num_shoulder; ++sh) {
      const double th2 = -alpha + (sh == 0 ? b : -b);
      const double c2 = std::cos(th2), s2 = std::sin(th2);
      const double ux = vx * c2 + vz * s2;
      const double th1 = atan_w - std::atan2(vy, ux);
      const Eigen::Matrix3d R_B4 = Rz(std::cos(th1), std::sin(th1)) * Ry(c2, s2) * R_24;
      const Eigen::Matrix3d M = R_B4.transpose() * t.R;
      const double s6 = std::hypot(M(0, 2), M(1, 2));
      const bool singular = s6 < kWristSingular;
      for (int wr = 0; wr < (singular ? 1 : 2); ++wr) {
        const double sg = wr == 0 ? 1.0 : -1.0;
        const double th6 = singular ? (M(2, 2) > 0 ? 0.0 : M_PI) : std::atan2(sg * s6, M(2, 2));
        const double th5 = singular ? 0.0 : std::atan2(sg * M(1, 2), sg * M(0, 2));
        // theta_7 from Ry(-theta_6) Rz(-theta_5) M = Rz(theta_7): exact even near theta_6 = 0
        const double ca = std::cos(th5), sa = std::sin(th5);
        const double cb = std::cos(th6), sb = std::sin(th6);
        const double n00 = cb * (ca * M(0, 0) + sa * M(1, 0)) - sb * M(2, 0);
        const double n10 = -sa * M(0, 0) + ca * M(1, 0);
        const double th7 = std::atan2(n10, n00);

        IkSolution sol;
        const double theta[7] = {th1, th2, th3, th4, th5, th6, th7};
        bool ok = true;
        for (int i = 0; i < 7 && ok; ++i) {
          if (i == fj) {
            sol.q(i) = free_value;
            continue;
          }
          double qi = sign_[i] * theta[i];
          ok = Fit(i, &qi);
          sol.q(i) = qi;
        }
        if (!ok) continue;
        sol.free_value = free_value;
        sol.branch = (th4 < 0 ? 1 : 0) | (sh << 1) | (wr << 2);
        sol.cost = Cost(sol.q);
        out->push_back(sol);
        ++count;
      }
    }
  }
  return count;
}

int LwrIk::SolveInto(const core::Pose& X_BF, double free_value,
                     std::vector<IkSolution>* out) const {
  return SolveSample(Prepare(X_BF), free_value, out);
}

IkResult LwrIk::Solve(const core::Pose& X_BF, double free_value) const {
  IkResult result;
  const Target t = Prepare(X_BF);
  const int fj = options_.free_joint;
  if (t.num_elbow == 0) {
    result.status = core::Status::Fail("wrist point out of reach");
  } else if (options_.enforce_limits &&
             (free_value < lower_(fj) - kLimitTol || free_value > upper_(fj) + kLimitTol)) {
    result.status = core::Status::Fail("free joint value outside its limits");
  } else if (SolveSample(t, free_value, &result.solutions) == 0) {
    result.status = core::Status::Fail("no solution within joint limits at this free value");
  }
  return result;
}

std::vector<double> LwrIk::FreeValues() const {
  const int fj = options_.free_joint;
  const double lo = lower_(fj), hi = upper_(fj), inc = options_.free_increment;
  const int n = static_cast<int>(std::floor((hi - lo) / inc + 1e-9));
  std::vector<double> values(n + 1);
  for (int k = 0; k <= n; ++k) values[k] = lo + k * inc;
  return values;
}

IkResult LwrIk::SolveSweep(const core::Pose& X_BF) const {
  IkResult result;
  const Target t = Prepare(X_BF);
  if (t.num_elbow == 0) {
    std::ostringstream why;
    why << "wrist point out of reach: |W - S| = " << t.w.norm() << " m, reach ["
        << std::abs(d_se_ - d_ew_) << ", " << d_se_ + d_ew_ << "] m";
    result.status = core::Status::Fail(why.str());
    return result;
  }
  for (double v : FreeValues()) SolveSample(t, v, &result.solutions);
  if (result.solutions.empty()) {
    result.status = core::Status::Fail("no solution within joint limits over the free joint range");
  }
  return result;
}

core::Pose LwrIk::FlangeTarget(const core::Pose& X_Btarget, IkFrame frame) const {
  return frame == IkFrame::kHand ? X_Btarget * X_FE_.inverse() : X_Btarget;
}

IkResult LwrIk::Solve(const core::Pose& X_Btarget, IkFrame frame, double free_value) const {
  return Solve(FlangeTarget(X_Btarget, frame), free_value);
}

IkResult LwrIk::SolveSweep(const core::Pose& X_Btarget, IkFrame frame) const {
  return SolveSweep(FlangeTarget(X_Btarget, frame));
}

std::optional<IkSolution> SelectClosest(const std::vector<IkSolution>& solutions,
                                        const core::Vector7& q_prev, double max_jump) {
  std::optional<IkSolution> best;
  double best_dist = std::numeric_limits<double>::infinity();
  for (const IkSolution& s : solutions) {
    const core::Vector7 dq = s.q - q_prev;
    if (dq.cwiseAbs().maxCoeff() > max_jump) continue;
    const double dist = dq.norm();
    if (dist < best_dist - 1e-12 || (dist <= best_dist + 1e-12 && best && s.cost < best->cost)) {
      best = s;
      best_dist = std::min(dist, best_dist);
    }
  }
  return best;
}

}  // namespace wg::planning
