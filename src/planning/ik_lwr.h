// Closed-form inverse kinematics of the KUKA LWR 4+ as an S-R-S arm with no offsets, with one
// free joint (the paper's IkFast set-up: arm_2_joint), and the IK cost used to rank solutions.
//
// Geometry (read from the URDF and checked by the constructor): shoulder S = (0, 0, d_bs) in the
// base B, where axes 1-3 meet; elbow at joint 4, d_se from S; wrist W, where axes 5-7 meet, d_ew
// from the elbow; flange F d_wf beyond W along the flange z. LWR: 0.3105, 0.40, 0.39, 0.078.
//
// With the free joint q3 fixed, the closed form is (theta_i = s_i q_i, s_i the URDF axis sign, so
// theta_4 = -q4 for the LWR's -y axis):
//   1. W = p_BF - d_wf z_BF, w = W - S; cos theta_4 = (|w|^2 - d_se^2 - d_ew^2) / (2 d_se d_ew),
//      theta_4 = +-acos(.)                                                     (elbow branch)
//   2. v = d_se z + Rz(theta_3) Ry(theta_4) d_ew z is the wrist in frame 2 before theta_1, theta_2;
//      w = Rz(theta_1) Ry(theta_2) v gives theta_2 = -atan2(v_x, v_z) +- acos(w_z / |v_xz|)
//      (shoulder branch), then theta_1 = atan2(w_y, w_x) - atan2(u_y, u_x), u = Ry(theta_2) v.
//   3. R_47 = R_B4^T R_BF = Rz(theta_5) Ry(theta_6) Rz(theta_7) (ZYZ): theta_6 =
//      atan2(+-|(M02, M12)|, M22) (wrist branch), theta_5 = atan2(+-M12, +-M02), theta_7 from
//      the remaining rotation so that the product is exact even close to theta_6 = 0.
// That is 2 x 2 x 2 = 8 solutions per free value at a generic pose: each branch is an independent
// sign choice of an acos/atan2 root, and all 8 satisfy the same equations. Fewer when a square
// root's argument is at its bound (stretched elbow, shoulder boundary), when a joint limit cuts a
// branch, or at the wrist singularity |sin theta_6| < 1e-10, where only the q5 = 0 solution is
// returned (q5 + q7 is what matters there). When the wrist lies on the base z axis (shoulder
// singularity) q1 is arbitrary and the value atan2 gives is returned.
//
// IK cost (IkCost below), with d_i = min(q_i - lower_i, upper_i - q_i) the distance to the nearest
// limit and p(x) = x^2 for x > 0, else 0:
//   cost(q) = sum_i p((m_l - d_i) / m_l) + p((m_s - |q_6|) / m_s)     (q_6 = arm_5_joint, index 5)
// Each term is 0 outside its margin, rises smoothly (C1) and monotonically inside it and is 1 at
// the limit (resp. at q_6 = 0), so the cost is exactly 0 for every configuration at least m_l from
// all limits with |q_6| >= m_s. Defaults m_l = 0.26 rad (Velma's limit_range), m_s = 0.2 rad
// (Velma's +-0.2 rad exclusion band on joint 6).
#pragma once

#include <optional>
#include <vector>

#include "core/pose.h"
#include "core/status.h"
#include "robot/arm_model.h"

namespace wg::planning {

struct IkCostParams {
  double limit_margin = 0.26;       // m_l [rad]
  double singularity_margin = 0.2;  // m_s [rad]
  int singular_joint = 5;           // the wrist joint whose 0 is singular (arm_5_joint)
};

// Precondition: margins > 0, 0 <= singular_joint < 7.
double IkCost(const core::Vector7& q, const core::Vector7& lower, const core::Vector7& upper,
              const IkCostParams& params = {});

struct IkSolution {
  core::Vector7 q;
  double free_value = 0;  // the free joint's value (== q(free_joint))
  double cost = 0;
  int branch = 0;  // bit 0: elbow theta_4 < 0, bit 1: second shoulder root, bit 2: theta_6 < 0
};

// An empty solution set is an expected outcome: status says why.
struct IkResult {
  std::vector<IkSolution> solutions;
  core::Status status;
};

enum class IkFrame { kFlange, kHand };  // target is X_BF, or X_BE converted with X_FE

struct LwrIkOptions {
  // Index of the free joint. Only 2 (arm_2_joint) is supported; others throw InputError.
  int free_joint = 2;
  double free_increment = 0.01;  // [rad] step of SolveSweep over the free joint's range
  // false: return every branch without the limit check (diagnostics and tests).
  bool enforce_limits = true;
  IkCostParams cost;
};

class LwrIk {
 public:
  static constexpr int kMaxSolutionsPerSample = 8;

  // Reads lengths, axis signs, limits and X_FE from `arm` (copied; `arm` may go away).
  // Throws core::InputError when the arm's chain is not an offset-free S-R-S arm with axes
  // z, +-y, z, +-y, z, +-y, z, when free_joint is unsupported, or free_increment <= 0.
  explicit LwrIk(const robot::ArmModel& arm, LwrIkOptions options = {});

  // All solutions with the free joint at `free_value` [rad].
  IkResult Solve(const core::Pose& X_BF, double free_value) const;
  // The same without a status: appends to *out and returns the number appended. The hot path
  // of the sweep; allocates only if *out lacks capacity.
  int SolveInto(const core::Pose& X_BF, double free_value, std::vector<IkSolution>* out) const;
  // Every solution for free values lower, lower + inc, ... <= upper of the free joint.
  IkResult SolveSweep(const core::Pose& X_BF) const;

  // Target in B of the given frame (flange F or hand E).
  IkResult Solve(const core::Pose& X_Btarget, IkFrame frame, double free_value) const;
  IkResult SolveSweep(const core::Pose& X_Btarget, IkFrame frame) const;
  core::Pose FlangeTarget(const core::Pose& X_Btarget, IkFrame frame) const;

  std::vector<double> FreeValues() const;
  double Cost(const core::Vector7& q) const { return IkCost(q, lower_, upper_, options_.cost); }
  const LwrIkOptions& options() const { return options_; }
  const core::Vector7& lower() const { return lower_; }
  const core::Vector7& upper() const { return upper_; }
  double d_bs() const { return d_bs_; }
  double d_se() const { return d_se_; }
  double d_ew() const { return d_ew_; }
  double d_wf() const { return d_wf_; }

 private:
  // Pose-dependent quantities shared by all free values of a sweep.
  struct Target {
    Eigen::Vector3d w;  // wrist relative to the shoulder, in B
    Eigen::Matrix3d R;  // flange rotation with the tip rotation removed
    double theta4[2];   // elbow roots
    int num_elbow = 0;  // 0 when the wrist is out of reach
  };
  Target Prepare(const core::Pose& X_BF) const;
  int SolveSample(const Target& t, double free_value, std::vector<IkSolution>* out) const;
  bool Fit(int joint, double* q) const;

  LwrIkOptions options_;
  double d_bs_ = 0, d_se_ = 0, d_ew_ = 0, d_wf_ = 0;
  double sign_[7] = {1, 1, 1, 1, 1, 1, 1};
  Eigen::Matrix3d R_tip_ = Eigen::Matrix3d::Identity();  // flange in the last joint frame
  core::Vector7 lower_, upper_;
  core::Pose X_FE_ = core::Pose::Identity();
};

// For trajectory checking: among the solutions whose largest joint jump max_i |q_i - q_prev_i|
// is <= max_jump [rad], the one with the smallest Euclidean joint distance to q_prev (ties to
// the lower cost); nullopt when none qualifies.
std::optional<IkSolution> SelectClosest(const std::vector<IkSolution>& solutions,
                                        const core::Vector7& q_prev, double max_jump);

}  // namespace wg::planning
