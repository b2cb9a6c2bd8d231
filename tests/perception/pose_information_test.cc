// The corners' information about a pose against the pinhole model worked by hand, and the fusion
// of a prior with a measurement at its limits.
#include "perception/pose_information.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "perception/environment_model.h"
#include "perception/marker_pose.h"

namespace wg::perception {
namespace {

// A camera at the world origin looking along -z (MuJoCo's convention), and a marker of edge 2h
// facing it squarely at distance d, its centre the body's origin. With focal length f and corner
// noise sigma, the pinhole model gives (corners (+-h, +-h) in the image plane at depth d):
//   across the line of sight  I_vx = I_vy = 4 f^2 / (d^2 sigma^2)
//   along it                  I_vz = sum (f x / d^2)^2 + (f y / d^2)^2 = 8 f^2 h^2 / (d^4 sigma^2)
//   turning about it          I_wz = sum f^2 (x^2 + y^2) / d^2 = 8 f^2 h^2 / (d^2 sigma^2)
// and no coupling between translations (the corners are symmetric about the axis).
TEST(MarkerCornerInformation, AFrontoParallelTagMatchesThePinholeModel) {
  const core::CameraIntrinsics k = core::CameraIntrinsics::FromFovy(640, 480, 45);
  const double f = k.fx, d = 0.9, h = 0.02, sigma = 0.25;
  core::Pose X_WM = core::Pose::Identity();
  X_WM.translation() << 0, 0, -d;
  const PoseInformation I =
      MarkerCornerInformation(X_WM, 2 * h, X_WM.translation(), k, core::Pose::Identity(), sigma);
  const double s2 = sigma * sigma;
  EXPECT_NEAR(I(3, 3), 4 * f * f / (d * d * s2), 1e-6 * I(3, 3));
  EXPECT_NEAR(I(4, 4), 4 * f * f / (d * d * s2), 1e-6 * I(4, 4));
  EXPECT_NEAR(I(5, 5), 8 * f * f * h * h / (d * d * d * d * s2), 1e-6 * I(5, 5));
  EXPECT_NEAR(I(2, 2), 8 * f * f * h * h / (d * d * s2), 1e-6 * I(2, 2));
  EXPECT_NEAR(I(3, 5), 0, 1e-9 * I(3, 3));
  EXPECT_NEAR(I(4, 5), 0, 1e-9 * I(3, 3));
  EXPECT_NEAR(I(3, 4), 0, 1e-9 * I(3, 3));
  // a lone tag: depth known (d / (h sqrt 2)) ~ 32 times worse than the position across
  EXPECT_NEAR(std::sqrt(I(3, 3) / I(5, 5)), d / (h * std::sqrt(2.0)), 1e-6);
  // the information is symmetric and positive definite
  EXPECT_TRUE(I.isApprox(I.transpose(), 1e-12));
  EXPECT_EQ(I.ldlt().info(), Eigen::Success);
  EXPECT_GT(I.ldlt().vectorD().minCoeff(), 0);
}

// Moving the camera and the marker together changes nothing in the camera's frame: the
// information turns with the world, I' = Ad^T I Ad with Ad = blockdiag(R, R) for a pure rotation
// of everything about the body's origin.
TEST(MarkerCornerInformation, TurnsWithTheWorld) {
  const core::CameraIntrinsics k = core::CameraIntrinsics::FromFovy(640, 480, 30);
  core::Pose X_WC = core::Pose::Identity();
  X_WC.translation() << 0.3, -0.2, 1.1;
  X_WC.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 0.5).normalized()).matrix();
  core::Pose X_WM = X_WC;
  X_WM.translation() = X_WC * Eigen::Vector3d(0.05, -0.03, -0.8);
  X_WM.linear() = X_WC.linear() * Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY()).matrix();
  const Eigen::Vector3d p_WO = X_WM * Eigen::Vector3d(0, 0, -0.03);
  const PoseInformation I = MarkerCornerInformation(X_WM, 0.045, p_WO, k, X_WC, 0.25);

  core::Pose T = core::Pose::Identity();
  T.linear() = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -1, 0.2).normalized()).matrix();
  T.translation() = p_WO - T.linear() * p_WO;  // turns about p_WO
  const PoseInformation I_turned =
      MarkerCornerInformation(T * X_WM, 0.045, p_WO, k, T * X_WC, 0.25);
  Eigen::Matrix<double, 6, 6> Ad = Eigen::Matrix<double, 6, 6>::Zero();
  Ad.topLeftCorner<3, 3>() = T.linear();
  Ad.bottomRightCorner<3, 3>() = T.linear();
  EXPECT_TRUE((Ad.transpose() * I_turned * Ad).isApprox(I, 1e-9));
}

// Against finite differences of the projected corners, the body (origin p_WO) moved along each
// tangent direction: p' = Exp(omega) (p - p_WO) + p_WO + v.
TEST(MarkerCornerInformation, MatchesFiniteDifferencesOfTheProjection) {
  const core::CameraIntrinsics k = core::CameraIntrinsics::FromFovy(640, 480, 30);
  core::Pose X_WC = core::Pose::Identity();
  X_WC.translation() << 1.1, -0.27, 1.47;
  X_WC.linear() = Eigen::AngleAxisd(0.9, Eigen::Vector3d(0.9, 0.45, 0.1).normalized()).matrix();
  core::Pose X_WM = X_WC;
  X_WM.translation() = X_WC * Eigen::Vector3d(0.1, 0.05, -0.95);
  X_WM.linear() =
      X_WC.linear() * Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 1, 0).normalized()).matrix();
  const Eigen::Vector3d p_WO = X_WM * Eigen::Vector3d(0.01, 0.02, -0.03);
  const double size = 0.04, h = 0.02, sigma = 0.3, eps = 1e-6;
  PoseInformation numeric = PoseInformation::Zero();
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(-h, -h), Eigen::Vector2d(h, -h),
                                   Eigen::Vector2d(h, h), Eigen::Vector2d(-h, h)}) {
    const Eigen::Vector3d p = X_WM * Eigen::Vector3d(c.x(), c.y(), 0);
    Eigen::Matrix<double, 2, 6> J;
    for (int i = 0; i < 6; ++i) {
      PoseTangent delta = PoseTangent::Zero();
      delta(i) = eps;
      core::Pose X_WO = core::Pose::Identity();
      X_WO.translation() = p_WO;
      const Eigen::Vector3d p_moved = RetractPose(X_WO, delta) * (p - p_WO);
      Eigen::Vector2d a, b;
      ASSERT_TRUE(ProjectWorldPoint(k, X_WC, p_moved, &a));
      delta(i) = -eps;
      ASSERT_TRUE(ProjectWorldPoint(k, X_WC, RetractPose(X_WO, delta) * (p - p_WO), &b));
      J.col(i) = (a - b) / (2 * eps);
    }
    numeric += J.transpose() * J / (sigma * sigma);
  }
  const PoseInformation I = MarkerCornerInformation(X_WM, size, p_WO, k, X_WC, sigma);
  EXPECT_TRUE(I.isApprox(numeric, 1e-6)) << I << "\n\n" << numeric;
}

TEST(FusePoses, ZeroOrOverwhelmingMeasurementsGiveThePriorOrTheMeasurement) {
  core::Pose X_prior = core::Pose::Identity();
  X_prior.translation() << 0.6, 0.1, 0.9;
  core::Pose X_meas = X_prior;
  X_meas.translation() += Eigen::Vector3d(0.004, -0.002, 0.003);
  X_meas.linear() = Eigen::AngleAxisd(0.02, Eigen::Vector3d(0, 0.6, 0.8)).matrix();
  const PoseInformation prior = IsotropicPoseInformation(M_PI / 180, 0.003);
  EXPECT_TRUE(FusePoses(X_prior, prior, X_meas, PoseInformation::Zero()).isApprox(X_prior, 1e-12));
  const core::Pose sure = FusePoses(X_prior, prior, X_meas, IsotropicPoseInformation(1e-9, 1e-9));
  EXPECT_LT(core::ComparePoses(sure, X_meas).position, 1e-9);
  EXPECT_LT(core::ComparePoses(sure, X_meas).rotation, 1e-9);
  // equally sure of both: halfway
  const core::Pose half = FusePoses(X_prior, prior, X_meas, prior);
  EXPECT_TRUE(
      half.translation().isApprox(0.5 * (X_prior.translation() + X_meas.translation()), 1e-12));
  EXPECT_NEAR(core::ComparePoses(half, X_prior).rotation, 0.01, 1e-12);
}

TEST(PoseDifference, RetractUndoesIt) {
  std::mt19937 rng(17);
  std::normal_distribution<double> n;
  for (int i = 0; i < 50; ++i) {
    core::Pose a = core::Pose::Identity(), b = core::Pose::Identity();
    a.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().matrix();
    b.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().matrix();
    a.translation() << n(rng), n(rng), n(rng);
    b.translation() << n(rng), n(rng), n(rng);
    EXPECT_TRUE(RetractPose(a, PoseDifference(a, b)).isApprox(b, 1e-9));
  }
}

// B_env's estimate carries the information of the markers it used, not of the ones it rejected.
TEST(LocaliseObject, TheEstimateCarriesItsInliersInformation) {
  core::ObjectSpec box;
  box.name = "box";
  box.size = Eigen::Vector3d(0.06, 0.06, 0.2);
  for (const char* face : {"+x", "+z", "-y"}) {
    core::MarkerSpec m;
    m.id = int(box.markers.size());
    m.size = 0.045;
    m.face = face;
    m.X_OM = core::MarkerPoseOnFace(face, box.size, "test", face);
    box.markers.push_back(m);
  }
  const core::CameraIntrinsics k = core::CameraIntrinsics::FromFovy(640, 480, 30);
  core::Pose X_WC = core::Pose::Identity();
  X_WC.translation() << 1.1, -0.27, 1.47;
  X_WC.linear() = Eigen::AngleAxisd(0.9, Eigen::Vector3d(0.9, 0.45, 0.1).normalized()).matrix();
  core::Pose X_WO = core::Pose::Identity();
  X_WO.translation() = X_WC * Eigen::Vector3d(0, 0, -0.9);
  std::vector<MarkerObservation> obs(3);
  for (int id : {0, 1, 2}) {
    MarkerObservation& o = obs[id];
    o.id = id;
    o.size = 0.045;
    o.X_WM = X_WO * box.markers[id].X_OM;
    if (id == 1) o.X_WM.translation().x() += 0.06;  // 60 mm off: an outlier
    o.viewing_angle = 20 * M_PI / 180;  // the gates pass; the information uses the geometry
    o.decision_margin = 80;
    o.intrinsics = k;
    o.X_WC = X_WC;
  }
  const FusionConfig config;
  const ObjectEstimate e = LocaliseObject(box, obs, config);
  ASSERT_TRUE(e.localised()) << e.status.reason;
  ASSERT_EQ(e.UsedIds(), (std::vector<int>{0, 2}));
  PoseInformation expected = PoseInformation::Zero();
  for (int id : {0, 2})
    expected += MarkerCornerInformation(obs[id].X_WM, 0.045, X_WO.translation(), k, X_WC,
                                        config.corner_sigma_px);
  EXPECT_TRUE(e.information.isApprox(expected, 1e-9));
  EXPECT_GT(e.information.norm(), 0);
}

}  // namespace
}  // namespace wg::perception
