#include "planning/ik_lwr.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

#include "core/error.h"
#include "robot/arm_model.h"

namespace wg::planning {
namespace {

using robot::ArmModel;

core::Vector7 RandomQ(const core::Vector7& lo, const core::Vector7& hi, std::mt19937* rng) {
  core::Vector7 q;
  for (int i = 0; i < 7; ++i) q(i) = std::uniform_real_distribution<double>(lo(i), hi(i))(*rng);
  return q;
}

double MaxJointError(const core::Vector7& a, const core::Vector7& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// FK is the URDF chain (robot::Chain), independent of the IK's closed form.
void ExpectReaches(const ArmModel& arm, const IkSolution& s, const core::Pose& X_BF) {
  const core::PoseError e = core::ComparePoses(arm.FlangePose(s.q), X_BF);
  EXPECT_LT(e.position, 1e-9) << s.q.transpose();
  EXPECT_LT(e.rotation, 1e-9) << s.q.transpose();
}

class LwrIkTest : public testing::Test {
 protected:
  ArmModel arm_;
  LwrIk ik_{arm_};
};

TEST_F(LwrIkTest, LengthsAndSignsComeFromTheUrdf) {
  EXPECT_NEAR(ik_.d_bs(), 0.3105, 1e-12);
  EXPECT_NEAR(ik_.d_se(), 0.40, 1e-12);
  EXPECT_NEAR(ik_.d_ew(), 0.39, 1e-12);
  EXPECT_NEAR(ik_.d_wf(), 0.078, 1e-12);
  const std::vector<double> v = ik_.FreeValues();
  // +-170 deg at 0.01 rad: floor(5.934 / 0.01) + 1 samples
  EXPECT_EQ(v.size(), 594u);
  EXPECT_DOUBLE_EQ(v.front(), arm_.lower()(2));
  EXPECT_LE(v.back(), arm_.upper()(2));
}

// The issue's acceptance test: 10,000 seeded configurations within limits, IK with the free joint
// at q's own value must return q (100 %), and every returned solution must reach the pose and
// respect the limits.
TEST_F(LwrIkTest, RoundTripTenThousandRandomConfigurations) {
  std::mt19937 rng(20240606);
  int found = 0, total_solutions = 0;
  const int n = 10000;
  std::vector<IkSolution> sols;
  for (int k = 0; k < n; ++k) {
    const core::Vector7 q = RandomQ(arm_.lower(), arm_.upper(), &rng);
    const core::Pose X = arm_.FlangePose(q);
    sols.clear();
    ik_.SolveInto(X, q(2), &sols);
    bool has_q = false;
    for (const IkSolution& s : sols) {
      has_q = has_q || MaxJointError(s.q, q) < 1e-6;
      ExpectReaches(arm_, s, X);
      EXPECT_TRUE(arm_.WithinLimits(s.q)) << s.q.transpose();
      EXPECT_EQ(s.q(2), q(2));
      EXPECT_EQ(s.free_value, q(2));
    }
    found += has_q;
    total_solutions += static_cast<int>(sols.size());
    if (!has_q) ADD_FAILURE() << "q not recovered: " << q.transpose();
    if (::testing::Test::HasFailure()) break;  // one clear report, not ten thousand
  }
  EXPECT_EQ(found, n);
  RecordProperty("mean_solutions", std::to_string(double(total_solutions) / n));
}

TEST_F(LwrIkTest, EightDistinctBranchesAtGenericPosesAndLimitsCutThemExactly) {
  LwrIkOptions unlimited_options;
  unlimited_options.enforce_limits = false;
  const LwrIk unlimited(arm_, unlimited_options);
  std::mt19937 rng(5);
  int all_eight_inside = 0;
  for (int k = 0; k < 2000; ++k) {
    const core::Vector7 q = RandomQ(arm_.lower(), arm_.upper(), &rng);
    const core::Pose X = arm_.FlangePose(q);
    const IkResult all = unlimited.Solve(X, q(2));
    // 2 elbow x 2 shoulder x 2 wrist roots, pairwise distinct, every one reaching X
    ASSERT_EQ(all.solutions.size(), 8u) << q.transpose();
    int mask = 0;
    for (size_t i = 0; i < all.solutions.size(); ++i) {
      ExpectReaches(arm_, all.solutions[i], X);
      mask |= 1 << all.solutions[i].branch;
      for (size_t j = 0; j < i; ++j) {
        EXPECT_GT(MaxJointError(all.solutions[i].q, all.solutions[j].q), 1e-3);
      }
    }
    EXPECT_EQ(mask, 0xff);
    // with limits: exactly those of the 8 that lie inside the limits
    int inside = 0;
    for (const IkSolution& s : all.solutions) inside += arm_.WithinLimits(s.q);
    const IkResult limited = ik_.Solve(X, q(2));
    EXPECT_EQ(static_cast<int>(limited.solutions.size()), inside);
    EXPECT_EQ(limited.status.ok, inside > 0);
    all_eight_inside += inside == 8;
  }
  // poses with all 8 branches inside the limits exist and are returned in full
  EXPECT_GT(all_eight_inside, 10);
}

TEST_F(LwrIkTest, SweepSolutionsReachThePoseAndCarryTheirFreeValue) {
  std::mt19937 rng(17);
  const std::vector<double> grid = ik_.FreeValues();
  for (int k = 0; k < 20; ++k) {
    const core::Vector7 q = RandomQ(arm_.lower() * 0.8, arm_.upper() * 0.8, &rng);
    const core::Pose X = arm_.FlangePose(q);
    const IkResult r = ik_.SolveSweep(X);
    ASSERT_TRUE(r.status.ok) << r.status.reason;
    EXPECT_GT(r.solutions.size(), 8u);
    for (const IkSolution& s : r.solutions) {
      ExpectReaches(arm_, s, X);
      EXPECT_TRUE(arm_.WithinLimits(s.q));
      EXPECT_EQ(s.q(2), s.free_value);
      const double steps = (s.free_value - grid.front()) / ik_.options().free_increment;
      EXPECT_NEAR(steps, std::round(steps), 1e-9);
      EXPECT_NEAR(s.cost, ik_.Cost(s.q), 0);
    }
  }
}

TEST_F(LwrIkTest, HandFrameTargetsGoThroughXFE) {
  std::mt19937 rng(23);
  for (int k = 0; k < 200; ++k) {
    const core::Vector7 q = RandomQ(arm_.lower(), arm_.upper(), &rng);
    const IkResult r = ik_.Solve(arm_.HandPose(q), IkFrame::kHand, q(2));
    bool has_q = false;
    for (const IkSolution& s : r.solutions) {
      has_q = has_q || MaxJointError(s.q, q) < 1e-6;
      EXPECT_LT(core::ComparePoses(arm_.HandPose(s.q), arm_.HandPose(q)).position, 1e-9);
    }
    EXPECT_TRUE(has_q) << q.transpose();
  }
}

TEST_F(LwrIkTest, WristSingularityReturnsTheQ5ZeroSolution) {
  core::Vector7 q;
  q << 0.4, 0.7, -0.3, 1.1, 0.6, 0.0, -0.2;  // q6 = 0: only q5 + q7 matters
  const core::Pose X = arm_.FlangePose(q);
  const IkResult r = ik_.Solve(X, q(2));
  ASSERT_FALSE(r.solutions.empty());
  bool has_convention = false;
  for (const IkSolution& s : r.solutions) {
    ExpectReaches(arm_, s, X);
    core::Vector7 expected = q;
    expected(4) = 0;
    expected(6) = q(4) + q(6);
    has_convention = has_convention || MaxJointError(s.q, expected) < 1e-9;
  }
  EXPECT_TRUE(has_convention);
  // at a singular wrist only the q5 = 0 solution is returned, not its flip (q5 + pi, q7 - pi);
  // other elbow/shoulder branches see a regular wrist and keep both wrist roots
  int singular_per_branch[4] = {0, 0, 0, 0};
  for (const IkSolution& s : r.solutions) {
    if (std::abs(s.q(5)) > 1e-9) continue;
    EXPECT_EQ(s.q(4), 0.0);
    ++singular_per_branch[s.branch & 3];
  }
  for (int n : singular_per_branch) EXPECT_LE(n, 1);
}

TEST_F(LwrIkTest, UnreachablePosesReturnNoSolutionQuickly) {
  const core::Pose far = core::MakePose({1.5, 0.2, 0.4}, Eigen::Quaterniond::Identity());
  const IkResult r = ik_.SolveSweep(far);
  EXPECT_TRUE(r.solutions.empty());
  EXPECT_FALSE(r.status.ok);
  EXPECT_NE(r.status.reason.find("reach"), std::string::npos) << r.status.reason;
  // wrist inside the inner reach sphere |d_se - d_ew| = 0.01 m around the shoulder
  core::Pose near = core::Pose::Identity();
  near.translation() = Eigen::Vector3d(0, 0, 0.3105 + 0.078 + 0.001);
  EXPECT_TRUE(ik_.SolveSweep(near).solutions.empty());
  // the out-of-reach test runs before the free-joint loop; the time is printed, not asserted
  // (a loaded machine makes any bound flaky; bench/ik_bench measures the speed)
  const auto t0 = std::chrono::steady_clock::now();
  int count = 0;
  for (int k = 0; k < 10000; ++k) count += static_cast<int>(ik_.SolveSweep(far).solutions.size());
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(count, 0);
  std::cout << "10,000 unreachable sweeps: " << ms << " ms\n";
  // a free value outside arm_2_joint's limits gives nothing, with a reason
  const IkResult outside = ik_.Solve(arm_.FlangePose(core::Vector7::Zero()), 3.0);
  EXPECT_TRUE(outside.solutions.empty());
  EXPECT_FALSE(outside.status.reason.empty());
}

TEST_F(LwrIkTest, CostIsZeroInsideTheMarginsAndRisesTowardsLimitsAndTheWristSingularity) {
  core::Vector7 central;
  central << 0, 0, 0, 0, 0, 1.0, 0;
  EXPECT_EQ(ik_.Cost(central), 0.0);
  const core::Vector7 lo = arm_.lower(), hi = arm_.upper();
  // towards the upper limit of each joint: 0 until the margin, then strictly rising, 1 at the limit
  for (int i = 0; i < 7; ++i) {
    if (i == 5) continue;  // joint 6 is checked below, its move from 1.0 crosses no singularity
    double previous = -1;
    for (int step = 50; step >= 0; --step) {
      const double d = 0.01 * step;
      core::Vector7 q = central;
      q(i) = hi(i) - d;
      const double c = ik_.Cost(q);
      if (d >= 0.26) {
        EXPECT_EQ(c, 0.0) << "joint " << i << " d " << d;
      } else {
        EXPECT_GT(c, previous) << "joint " << i << " d " << d;
      }
      previous = c;
    }
    EXPECT_NEAR(previous, 1.0, 1e-9);
    core::Vector7 q = central;
    q(i) = lo(i) + 0.13;  // half the margin from the lower limit: (1/2)^2
    EXPECT_NEAR(ik_.Cost(q), 0.25, 1e-9);
  }
  // towards q6 = 0 from either side
  for (double sign : {1.0, -1.0}) {
    double previous = -1;
    for (int step = 40; step >= 0; --step) {
      const double a = 0.01 * step;
      core::Vector7 q = central;
      q(5) = sign * a;
      const double c = ik_.Cost(q);
      if (a >= 0.2) {
        EXPECT_EQ(c, 0.0);
      } else {
        EXPECT_GT(c, previous) << a;
      }
      previous = c;
    }
    EXPECT_NEAR(previous, 1.0, 1e-9);
  }
  core::Vector7 q = central;
  q(5) = 0.1;
  EXPECT_NEAR(ik_.Cost(q), 0.25, 1e-12);
}

TEST_F(LwrIkTest, SelectClosestHonoursTheJumpBound) {
  std::mt19937 rng(31);
  const double inc = ik_.options().free_increment;
  for (int k = 0; k < 50; ++k) {
    core::Vector7 q = RandomQ(arm_.lower() * 0.9, arm_.upper() * 0.9, &rng);
    // q3 on the sweep grid, so q itself is one of the sweep's solutions
    q(2) = arm_.lower()(2) + inc * std::round((q(2) - arm_.lower()(2)) / inc);
    const IkResult r = ik_.SolveSweep(arm_.FlangePose(q));
    ASSERT_TRUE(r.status.ok);
    const std::optional<IkSolution> exact = SelectClosest(r.solutions, q, 1e-6);
    ASSERT_TRUE(exact.has_value()) << q.transpose();
    EXPECT_LT(MaxJointError(exact->q, q), 1e-6);
    // from a perturbed previous configuration: the nearest (Euclidean) among those within the bound
    core::Vector7 q_prev = q;
    for (int i = 0; i < 7; ++i)
      q_prev(i) += std::uniform_real_distribution<double>(-0.02, 0.02)(rng);
    const std::optional<IkSolution> best = SelectClosest(r.solutions, q_prev, 0.05);
    ASSERT_TRUE(best.has_value());
    double min_jump = 1e9;
    for (const IkSolution& s : r.solutions) {
      const double jump = MaxJointError(s.q, q_prev);
      min_jump = std::min(min_jump, jump);
      if (jump <= 0.05) {
        EXPECT_LE((best->q - q_prev).norm(), (s.q - q_prev).norm() + 1e-12);
      }
    }
    EXPECT_LE(MaxJointError(best->q, q_prev), 0.05);
    // a bound below the smallest jump on offer selects nothing
    EXPECT_FALSE(SelectClosest(r.solutions, q_prev, 0.999 * min_jump).has_value());
  }
  EXPECT_FALSE(SelectClosest({}, core::Vector7::Zero(), 10).has_value());
}

// A URDF with the PIAGGIO axis signs (z, -y, z, +y, z, -y, z) and a 0.05 m tool on the flange:
// the closed form must follow the signs and lengths it reads.
constexpr char kMirroredArm[] = R"(<?xml version="1.0"?>
<robot name="mirrored">
  <link name="arm_base_link"/>
  <joint name="j0" type="revolute"><parent link="arm_base_link"/><child link="l1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-2.9" upper="2.9" velocity="1" effort="1"/></joint>
  <link name="l1"/>
  <joint name="j1" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.2"/><axis xyz="0 -1 0"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <link name="l2"/>
  <joint name="j2" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0 0 0.25"/><axis xyz="0 0 1"/><limit lower="-2.9" upper="2.9" velocity="1" effort="1"/></joint>
  <link name="l3"/>
  <joint name="j3" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="0 0 0.2"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <link name="l4"/>
  <joint name="j4" type="revolute"><parent link="l4"/><child link="l5"/><origin xyz="0 0 0.2"/><axis xyz="0 0 1"/><limit lower="-2.9" upper="2.9" velocity="1" effort="1"/></joint>
  <link name="l5"/>
  <joint name="j5" type="revolute"><parent link="l5"/><child link="l6"/><origin xyz="0 0 0.15"/><axis xyz="0 -1 0"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <link name="l6"/>
  <joint name="j6" type="revolute"><parent link="l6"/><child link="l7"/><origin xyz="0 0 0.07"/><axis xyz="0 0 1"/><limit lower="-2.9" upper="2.9" velocity="1" effort="1"/></joint>
  <link name="l7"/>
  <joint name="tool" type="fixed"><parent link="l7"/><child link="flange"/><origin xyz="0 0 0.05" rpy="0 0 0.3"/></joint>
  <link name="flange"/>
</robot>)";

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(LwrIkStructure, FollowsAxisSignsAndLengthsOfTheUrdf) {
  robot::ArmModelConfig config;
  config.arm_urdf = WriteTemp("wg_mirrored_arm.urdf", kMirroredArm);
  config.hand_urdf.clear();
  const ArmModel arm(config);
  const LwrIk ik(arm);
  std::remove(config.arm_urdf.c_str());
  EXPECT_NEAR(ik.d_bs(), 0.3, 1e-12);
  EXPECT_NEAR(ik.d_se(), 0.45, 1e-12);
  EXPECT_NEAR(ik.d_ew(), 0.35, 1e-12);
  EXPECT_NEAR(ik.d_wf(), 0.12, 1e-12);
  std::mt19937 rng(41);
  for (int k = 0; k < 1000; ++k) {
    const core::Vector7 q = RandomQ(arm.lower(), arm.upper(), &rng);
    const core::Pose X = arm.FlangePose(q);
    bool has_q = false;
    for (const IkSolution& s : ik.Solve(X, q(2)).solutions) {
      has_q = has_q || MaxJointError(s.q, q) < 1e-6;
      ExpectReaches(arm, s, X);
    }
    ASSERT_TRUE(has_q) << q.transpose();
  }
}

TEST(LwrIkStructure, RejectsNonSrsArmsAndUnsupportedOptions) {
  std::string offset_arm = kMirroredArm;
  const std::string from =
      R"(name="j3" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="0 0 0.2"/>)";
  const std::string to =
      R"(name="j3" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="0.02 0 0.2"/>)";
  offset_arm.replace(offset_arm.find(from), from.size(), to);
  robot::ArmModelConfig config;
  config.arm_urdf = WriteTemp("wg_offset_arm.urdf", offset_arm);
  config.hand_urdf.clear();
  const ArmModel arm(config);
  std::remove(config.arm_urdf.c_str());
  try {
    LwrIk ik(arm);
    ADD_FAILURE() << "an elbow offset must be rejected";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("j3"), std::string::npos) << e.what();
  }
  const ArmModel lwr;
  LwrIkOptions o;
  o.free_joint = 0;
  EXPECT_THROW(LwrIk(lwr, o), core::InputError);
  o.free_joint = 2;
  o.free_increment = 0;
  EXPECT_THROW(LwrIk(lwr, o), core::InputError);
}

}  // namespace
}  // namespace wg::planning
