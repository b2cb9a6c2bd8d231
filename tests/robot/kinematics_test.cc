#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "core/error.h"
#include "robot/arm_model.h"
#include "robot/chain.h"
#include "robot/kinematic_tree.h"

namespace wg::robot {
namespace {

constexpr double kFlangeZ = 0.11 + 0.2005 + 0.2 + 0.2 + 0.2 + 0.19 + 0.078;  // 1.1785

// Writes text to a unique file under the build's temp dir and removes it at scope end.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& text)
      : path_(testing::TempDir() + "/" + name) {
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

core::Vector7 RandomQ(const ArmModel& arm, std::mt19937* rng) {
  core::Vector7 q;
  for (int i = 0; i < 7; ++i) {
    q(i) = std::uniform_real_distribution<double>(arm.lower()(i), arm.upper()(i))(*rng);
  }
  return q;
}

Eigen::Matrix3d Ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).matrix(); }
Eigen::Matrix3d Rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix(); }

void ExpectPose(const core::Pose& X, const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  EXPECT_LT((X.translation() - p).norm(), 1e-12) << X.translation().transpose();
  EXPECT_LT((X.linear() - R).norm(), 1e-12);
}

TEST(ArmModel, TreeOrderLimitsAndPrimitivesFromTheUrdf) {
  const ArmModel arm;
  const KinematicTree& t = arm.tree();
  ASSERT_EQ(t.num_dofs(), 7);
  const std::vector<std::string> expected = {"arm_0_joint", "arm_1_joint", "arm_2_joint",
                                             "arm_3_joint", "arm_4_joint", "arm_5_joint",
                                             "arm_6_joint"};
  EXPECT_EQ(t.DofNames(), expected);
  EXPECT_EQ(arm.chain().joint_names(), expected);
  EXPECT_EQ(t.links().front().name, "arm_base_link");
  // +-170 / +-120 deg limits as in every public LWR URDF; KUKA's velocity and torque tables
  EXPECT_NEAR(arm.upper()(0), 170 * M_PI / 180, 1e-8);
  EXPECT_NEAR(arm.lower()(3), -120 * M_PI / 180, 1e-8);
  EXPECT_NEAR(arm.velocity_limits()(4), 204 * M_PI / 180, 1e-5);
  EXPECT_DOUBLE_EQ(arm.effort_limits()(6), 38);
  EXPECT_EQ(t.joint("arm_3_joint").axis, Eigen::Vector3d(0, -1, 0));
  const Link& base = t.link("arm_base_link");
  ASSERT_EQ(base.collisions.size(), 3u);
  EXPECT_EQ(base.collisions[0].type, ShapeType::kCylinder);
  EXPECT_DOUBLE_EQ(base.collisions[0].radius, 0.07);
  EXPECT_DOUBLE_EQ(base.collisions[0].length, 0.11);
  EXPECT_DOUBLE_EQ(base.collisions[0].X_LG.translation().z(), 0.055);
  ASSERT_TRUE(base.inertial.has_value());
  EXPECT_DOUBLE_EQ(base.inertial->mass, 2.0);
  EXPECT_EQ(t.link("arm_6_link").collisions.at(0).type, ShapeType::kSphere);
  EXPECT_TRUE(t.link("flange").collisions.empty());
  EXPECT_FALSE(t.link("flange").inertial.has_value());
}

TEST(ArmModel, FlangeAtZeroAndAnalyticConfigurations) {
  const ArmModel arm;
  const double l = 0.4 + 0.39 + 0.078;  // shoulder -> flange when straight
  const Eigen::Vector3d S(0, 0, 0.3105);
  core::Vector7 q = core::Vector7::Zero();
  ExpectPose(arm.FlangePose(q), {0, 0, kFlangeZ}, Eigen::Matrix3d::Identity());
  // joint 2 (+y) at 90 deg lays the arm along +x
  q << 0, M_PI / 2, 0, 0, 0, 0, 0;
  ExpectPose(arm.FlangePose(q), S + Eigen::Vector3d(l, 0, 0), Ry(M_PI / 2));
  // then joint 1 turns it to +y
  q << M_PI / 2, M_PI / 2, 0, 0, 0, 0, 0;
  ExpectPose(arm.FlangePose(q), S + Eigen::Vector3d(0, l, 0), Rz(M_PI / 2) * Ry(M_PI / 2));
  // joint 4 has axis -y: +90 deg bends the forearm towards -x
  q << 0, 0, 0, M_PI / 2, 0, 0, 0;
  ExpectPose(arm.FlangePose(q), {-(0.39 + 0.078), 0, 0.7105}, Ry(-M_PI / 2));
  // joint 4 at 90 deg after joint 3 at 90 deg: the bend turns to +y
  q << 0, 0, M_PI / 2, M_PI / 2, 0, 0, 0;
  ExpectPose(arm.FlangePose(q), {0, -(0.39 + 0.078), 0.7105}, Rz(M_PI / 2) * Ry(-M_PI / 2));
  // joint 6 (+y) at 90 deg swings only the last 0.078 m
  q << 0, 0, 0, 0, 0, M_PI / 2, 0;
  ExpectPose(arm.FlangePose(q), {0.078, 0, 1.1005}, Ry(M_PI / 2));
  // joint 7 spins the flange about its own axis
  q << 0, 0, 0, 0, 0, 0, 0.3;
  ExpectPose(arm.FlangePose(q), {0, 0, kFlangeZ}, Rz(0.3));
}

TEST(ArmModel, TreeFkAgreesWithChainFkAndLinkHeightsAtZero) {
  const ArmModel arm;
  const KinematicTree& t = arm.tree();
  const std::vector<core::Pose> X0 = t.LinkPoses(Eigen::VectorXd::Zero(7));
  const double heights[] = {0, 0.11, 0.3105, 0.5105, 0.7105, 0.9105, 1.1005, kFlangeZ, kFlangeZ};
  const char* names[] = {"arm_base_link", "arm_1_link", "arm_2_link", "arm_3_link", "arm_4_link",
                         "arm_5_link",    "arm_6_link", "arm_7_link", "flange"};
  for (int i = 0; i < 9; ++i) {
    EXPECT_NEAR(X0[t.LinkIndex(names[i])].translation().z(), heights[i], 1e-12) << names[i];
  }
  std::mt19937 rng(3);
  for (int k = 0; k < 100; ++k) {
    const core::Vector7 q = RandomQ(arm, &rng);
    const core::PoseError e = core::ComparePoses(t.LinkPose(q, "flange"), arm.FlangePose(q));
    EXPECT_LT(e.position, 1e-12);
    EXPECT_LT(e.rotation, 1e-9);
    EXPECT_LT(core::ComparePoses(t.LinkPoses(q)[t.LinkIndex("flange")], arm.FlangePose(q)).position,
              1e-12);
  }
}

TEST(Chain, JacobianMatchesFiniteDifferencesAndHandValuesAtZero) {
  const ArmModel arm;
  // at q = 0 every axis passes through the z axis: hand-computable columns
  const ArmJacobian J0 = arm.FlangeJacobian(core::Vector7::Zero());
  const double below[] = {kFlangeZ, kFlangeZ - 0.3105, 0, kFlangeZ - 0.7105, 0, 0.078, 0};
  for (int i = 0; i < 7; ++i) {
    const Eigen::Vector3d w =
        i % 2 == 0 ? Eigen::Vector3d(0, 0, 1) : Eigen::Vector3d(0, i == 3 ? -1 : 1, 0);
    // v = w x (p_tip - p_joint), p_tip - p_joint = below_i z
    const Eigen::Vector3d v = w.cross(Eigen::Vector3d(0, 0, below[i]));
    EXPECT_LT((J0.col(i).head<3>() - v).norm(), 1e-12) << i;
    EXPECT_LT((J0.col(i).tail<3>() - w).norm(), 1e-12) << i;
  }
  std::mt19937 rng(11);
  const double h = 1e-6;
  for (int k = 0; k < 50; ++k) {
    const core::Vector7 q = RandomQ(arm, &rng);
    const ArmJacobian J = arm.FlangeJacobian(q);
    for (int i = 0; i < 7; ++i) {
      core::Vector7 qp = q, qm = q;
      qp(i) += h;
      qm(i) -= h;
      const core::Pose Xp = arm.FlangePose(qp), Xm = arm.FlangePose(qm);
      const Eigen::Vector3d v = (Xp.translation() - Xm.translation()) / (2 * h);
      // angular velocity in B from the relative rotation R(q+h) R(q-h)^T
      const Eigen::AngleAxisd aa(Xp.linear() * Xm.linear().transpose());
      const Eigen::Vector3d w = aa.axis() * aa.angle() / (2 * h);
      EXPECT_LT((J.col(i).head<3>() - v).norm(), 1e-7) << "joint " << i;
      EXPECT_LT((J.col(i).tail<3>() - w).norm(), 1e-7) << "joint " << i;
    }
  }
}

TEST(ArmModel, HandTransformFromTheProjectHandUrdf) {
  std::ifstream probe(DefaultHandUrdf());
  if (!probe) GTEST_SKIP() << "models/barrett_hand.urdf not written yet";
  const ArmModel arm;
  ASSERT_TRUE(arm.has_hand());
  // hand_adapter_joint: 0.035 m along the flange z; hand_grasp_link 0.12 m along E's z
  ExpectPose(arm.X_FE(), {0, 0, 0.035}, Eigen::Matrix3d::Identity());
  ExpectPose(arm.X_EG(), {0, 0, 0.12}, Eigen::Matrix3d::Identity());
  ExpectPose(arm.HandPose(core::Vector7::Zero()), {0, 0, kFlangeZ + 0.035},
             Eigen::Matrix3d::Identity());
  // the hand tree gives every finger link: 8 movable joints, finger 3's proximal joint origin
  const KinematicTree& hand = *arm.hand_tree();
  EXPECT_EQ(hand.num_dofs(), 8);
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(hand.num_dofs());
  EXPECT_LT((hand.RelativePose(q0, "hand_palm_link", "hand_f3_proximal_link").translation() -
             Eigen::Vector3d(0, -0.05, 0.0754))
                .norm(),
            1e-12);
  // closing finger 3's proximal joint moves its distal link but not finger 1's
  Eigen::VectorXd q = hand.PositionsFromMap({{"hand_f3_proximal_joint", 1.0}});
  const std::vector<core::Pose> X0 = hand.LinkPoses(q0), X1 = hand.LinkPoses(q);
  const int f3 = hand.LinkIndex("hand_f3_distal_link"), f1 = hand.LinkIndex("hand_f1_distal_link");
  EXPECT_GT((X1[f3].translation() - X0[f3].translation()).norm(), 0.01);
  EXPECT_LT((X1[f1].translation() - X0[f1].translation()).norm(), 1e-15);
}

constexpr char kHandUrdf[] = R"(<?xml version="1.0"?>
<robot name="test_hand">
  <link name="hand_mount_link"/>
  <joint name="hand_adapter_joint" type="fixed"><parent link="hand_mount_link"/>
    <child link="hand_palm_link"/><origin xyz="0.01 0 0.05" rpy="0 0 1.5707963267948966"/></joint>
  <link name="hand_palm_link"/>
  <joint name="hand_grasp_joint" type="fixed"><parent link="hand_palm_link"/>
    <child link="hand_grasp_link"/><origin xyz="0 0 0.12"/></joint>
  <link name="hand_grasp_link"/>
  <joint name="slide" type="prismatic"><parent link="hand_palm_link"/><child link="a"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 2 0"/><limit lower="0" upper="0.05" velocity="1" effort="10"/></joint>
  <link name="a"><collision><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><box size="0.1 0.2 0.3"/></geometry></collision></link>
  <joint name="spin" type="continuous"><parent link="a"/><child link="b"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 0 1"/><mimic joint="slide" multiplier="10" offset="0.5"/></joint>
  <link name="b"/>
</robot>)";

TEST(ArmModel, HandTransformFromATemporaryHandUrdf) {
  const TempFile hand("wg_test_hand.urdf", kHandUrdf);
  ArmModelConfig config;
  config.hand_urdf = hand.path();
  config.hand_required = true;
  const ArmModel arm(config);
  ExpectPose(arm.X_FE(), {0.01, 0, 0.05}, Rz(M_PI / 2));
  ExpectPose(arm.X_EG(), {0, 0, 0.12}, Eigen::Matrix3d::Identity());
  const core::Pose X_BF = arm.FlangePose(core::Vector7::Zero());
  EXPECT_LT(
      core::ComparePoses(arm.FlangeFromHand(arm.HandPose(core::Vector7::Zero())), X_BF).position,
      1e-12);
}

TEST(KinematicTree, PrismaticContinuousMimicAndCollisionBox) {
  const KinematicTree t = KinematicTree::FromUrdfString(kHandUrdf, "inline");
  ASSERT_EQ(t.num_dofs(), 2);
  EXPECT_EQ(t.joint("spin").type, JointType::kContinuous);
  EXPECT_TRUE(std::isinf(t.joint("spin").limits.upper));
  EXPECT_EQ(t.joint("slide").axis, Eigen::Vector3d(0, 1, 0));  // normalised
  const Link& a = t.link("a");
  ASSERT_EQ(a.collisions.size(), 1u);
  EXPECT_EQ(a.collisions[0].box_size, Eigen::Vector3d(0.1, 0.2, 0.3));
  Eigen::VectorXd q = t.PositionsFromMap({{"slide", 0.04}});
  t.ApplyMimic(&q);
  EXPECT_DOUBLE_EQ(q(t.joint("spin").dof), 10 * 0.04 + 0.5);
  // b = palm * (0, 0.04, 0.1) * (0.1, 0, 0) rotated 0.9 about z, palm = mount * adapter
  const core::Pose X_Pb = t.RelativePose(q, "hand_palm_link", "b");
  EXPECT_LT((X_Pb.translation() - Eigen::Vector3d(0.1, 0.04, 0.1)).norm(), 1e-12);
  EXPECT_LT((X_Pb.linear() - Rz(0.9)).norm(), 1e-12);
  const Chain c(t, "hand_mount_link", "b");
  EXPECT_EQ(c.num_joints(), 2);
  EXPECT_LT(core::ComparePoses(c.Fk(q), t.LinkPose(q, "b")).position, 1e-12);
  // prismatic column: linear = axis in the base, angular = 0
  const Jacobian J = c.GeometricJacobian(q);
  EXPECT_LT((J.col(0) -
             (Eigen::Matrix<double, 6, 1>() << Rz(M_PI / 2) * Eigen::Vector3d::UnitY(), 0, 0, 0)
                 .finished())
                .norm(),
            1e-12);
}

TEST(KinematicTree, BadInputThrowsInputErrorNamingFileAndElement) {
  auto expect_error = [](auto&& f, const std::string& needle) {
    try {
      f();
      ADD_FAILURE() << "no exception, expected one mentioning " << needle;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error([] { KinematicTree::FromUrdfFile("/nonexistent/arm.urdf"); },
               "/nonexistent/arm.urdf");
  expect_error([] { KinematicTree::FromUrdfString("<robot name='x'><link", "broken.urdf"); },
               "broken.urdf");
  const KinematicTree t = KinematicTree::FromUrdfString(kHandUrdf, "inline.urdf");
  expect_error([&] { Chain(t, "hand_mount_link", "no_such_link"); }, "no_such_link");
  expect_error([&] { Chain(t, "b", "hand_mount_link"); }, "not a descendant");
  expect_error([&] { t.PositionsFromMap({{"bogus_joint", 1.0}}); }, "bogus_joint");
  expect_error([&] { t.PositionsFromMap({{"hand_adapter_joint", 1.0}}); }, "fixed joint");
  EXPECT_THROW(t.LinkPoses(Eigen::VectorXd::Zero(3)), std::invalid_argument);

  // arm: wrong tip; hand: missing adapter joint, movable joint between mount and E
  ArmModelConfig bad_tip;
  bad_tip.flange_link = "arm_9_link";
  expect_error([&] { ArmModel{bad_tip}; }, "arm_9_link");
  const TempFile hand("wg_test_hand_bad.urdf", kHandUrdf);
  ArmModelConfig no_adapter;
  no_adapter.hand_urdf = hand.path();
  no_adapter.hand_adapter_joint = "missing_adapter_joint";
  expect_error([&] { ArmModel{no_adapter}; }, "missing_adapter_joint");
  ArmModelConfig movable;
  movable.hand_urdf = hand.path();
  movable.hand_adapter_joint = "slide";
  expect_error([&] { ArmModel{movable}; }, "slide");
  ArmModelConfig required;
  required.hand_urdf = "/nonexistent/hand.urdf";
  required.hand_required = true;
  expect_error([&] { ArmModel{required}; }, "/nonexistent/hand.urdf");
  // not required and absent: no hand, identity X_FE
  required.hand_required = false;
  const ArmModel no_hand(required);
  EXPECT_FALSE(no_hand.has_hand());
  EXPECT_TRUE(no_hand.X_FE().isApprox(core::Pose::Identity()));
}

}  // namespace
}  // namespace wg::robot
