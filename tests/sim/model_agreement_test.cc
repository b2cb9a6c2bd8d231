// The URDF (planner) and MJCF (MuJoCo) models describe the same robot: same joint names, limits,
// masses and, for 1000 seeded random configurations, the same link poses.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "core/pose.h"
#include "robot/kinematic_tree.h"
#include "sim/mujoco_handle.h"

namespace wg::sim {
namespace {

ModelPtr LoadMjcf(const std::string& file) {
  char error[1000] = "";
  ModelPtr m(mj_loadXML((std::string(WG_SOURCE_DIR) + "/models/" + file).c_str(), nullptr, error,
                        sizeof(error)));
  EXPECT_TRUE(m) << error;
  return m;
}

core::Pose BodyPose(const mjModel* m, const mjData* d, const std::string& body) {
  const int b = RequireId(m, mjOBJ_BODY, body);
  core::Pose X = core::Pose::Identity();
  X.linear() = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
  X.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b);
  return X;
}

// Compares every URDF link that has a MuJoCo body of the same name over random configurations.
void ExpectSameKinematics(const std::string& urdf, const std::string& mjcf,
                          const std::string& root_link, int expected_bodies) {
  const auto tree =
      robot::KinematicTree::FromUrdfFile(std::string(WG_SOURCE_DIR) + "/models/" + urdf);
  ModelPtr m = LoadMjcf(mjcf);
  ASSERT_TRUE(m);
  DataPtr d(mj_makeData(m.get()));
  // joints: same names, same limits
  const auto names = tree.DofNames();
  ASSERT_EQ(int(names.size()), m->njnt);
  for (int i = 0; i < tree.num_dofs(); ++i) {
    const int j = mj_name2id(m.get(), mjOBJ_JOINT, names[i].c_str());
    ASSERT_GE(j, 0) << names[i] << " missing in " << mjcf;
    EXPECT_NEAR(m->jnt_range[2 * j], tree.LowerLimits()(i), 1e-6) << names[i];
    EXPECT_NEAR(m->jnt_range[2 * j + 1], tree.UpperLimits()(i), 1e-6) << names[i];
  }
  // mass: the URDF's links sum to the MJCF's bodies
  double urdf_mass = 0;
  for (const auto& l : tree.links()) urdf_mass += l.inertial ? l.inertial->mass : 0.0;
  double mjcf_mass = 0;
  for (int b = 1; b < m->nbody; ++b) mjcf_mass += m->body_mass[b];
  EXPECT_NEAR(urdf_mass, mjcf_mass, 1e-9);

  std::mt19937 rng(2024);
  int compared = 0;
  mj_kinematics(m.get(), d.get());
  const core::Pose X_WR = BodyPose(m.get(), d.get(), root_link);  // MJCF root in its world
  for (int trial = 0; trial < 1000; ++trial) {
    Eigen::VectorXd q(tree.num_dofs());
    for (int i = 0; i < q.size(); ++i) {
      std::uniform_real_distribution<double> u(tree.LowerLimits()(i), tree.UpperLimits()(i));
      q(i) = u(rng);
      d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, names[i].c_str())]] = q(i);
    }
    mj_kinematics(m.get(), d.get());
    const auto poses = tree.LinkPoses(q);
    compared = 0;
    for (size_t l = 0; l < tree.links().size(); ++l) {
      if (mj_name2id(m.get(), mjOBJ_BODY, tree.links()[l].name.c_str()) < 0) continue;
      const core::Pose X_mj = X_WR.inverse() * BodyPose(m.get(), d.get(), tree.links()[l].name);
      const auto err = core::ComparePoses(poses[l], X_mj);
      ASSERT_LT(err.position, 1e-6) << tree.links()[l].name << " trial " << trial;
      ASSERT_LT(err.rotation, 1e-6) << tree.links()[l].name << " trial " << trial;
      ++compared;
    }
  }
  EXPECT_EQ(compared, expected_bodies);
}

TEST(ModelAgreement, ArmUrdfAndMjcfAgreeOn1000Configurations) {
  // arm_base + 7 links + flange
  ExpectSameKinematics("lwr4plus.urdf", "lwr4plus.xml", "arm_base_link", 9);
}

TEST(ModelAgreement, HandUrdfAndMjcfAgreeOn1000Configurations) {
  // mount, palm, 2 knuckles, 3 proximal, 3 distal
  ExpectSameKinematics("barrett_hand.urdf", "barrett_hand.xml", "hand_mount_link", 10);
}

TEST(ModelAgreement, FlangeAtTheDatasheetHeightAndMassesAsStated) {
  const auto tree =
      robot::KinematicTree::FromUrdfFile(std::string(WG_SOURCE_DIR) + "/models/lwr4plus.urdf");
  const core::Pose X = tree.LinkPose(Eigen::VectorXd::Zero(7), "flange");
  // base to flange 1178.5 mm (RCPRG lwr_defs: 0.11 + 0.2005 + 0.2 + 0.2 + 0.2 + 0.19 + 0.078)
  EXPECT_NEAR(X.translation().z(), 1.1785, 1e-12);
  double arm_mass = 0;
  for (const auto& l : tree.links()) arm_mass += l.inertial ? l.inertial->mass : 0.0;
  EXPECT_NEAR(arm_mass, 16.0, 0.5);
  const auto hand =
      robot::KinematicTree::FromUrdfFile(std::string(WG_SOURCE_DIR) + "/models/barrett_hand.urdf");
  double hand_mass = 0;
  for (const auto& l : hand.links()) hand_mass += l.inertial ? l.inertial->mass : 0.0;
  // 1.235 kg hand (BH8-280 URDF link masses) + 0.25 kg adapter
  EXPECT_NEAR(hand_mass, 1.235 + 0.25, 0.01);
}

}  // namespace
}  // namespace wg::sim
