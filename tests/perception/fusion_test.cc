// B_env without MuJoCo: frame conversions, the weighted pose mean, gates, outliers and statuses on
// synthetic observations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "perception/environment_model.h"
#include "perception/image_noise.h"
#include "perception/marker_pose.h"

namespace wg::perception {
namespace {

constexpr double kDeg = M_PI / 180.0;

core::Pose MakeX(const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  core::Pose X = core::Pose::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}
Eigen::Matrix3d Rz(double deg) {
  return Eigen::AngleAxisd(deg * kDeg, Eigen::Vector3d::UnitZ()).matrix();
}
Eigen::Matrix3d Rx(double deg) {
  return Eigen::AngleAxisd(deg * kDeg, Eigen::Vector3d::UnitX()).matrix();
}

TEST(FrameConversion, OpticalAndTagFramesAreHalfTurnsAboutX) {
  const core::Pose X_CK = MujocoCameraFromOptical();
  // the optical axis (z_K) is the MuJoCo camera's viewing direction -z_C; image down is -y_C
  EXPECT_TRUE(X_CK.linear().col(2).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(X_CK.linear().col(1).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(X_CK.linear().col(0).isApprox(Eigen::Vector3d::UnitX()));
  const core::Pose X_AM = AprilTagFromMarker();
  // z_M (out of the face) is -z_A (into the tag); y_M (up) is -y_A (down)
  EXPECT_TRUE(X_AM.linear().col(2).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(X_AM.linear().col(1).isApprox(-Eigen::Vector3d::UnitY()));
}

// libapriltag's fronto-parallel upright tag (R_KA = I, t = (0, 0, d)) is a marker facing the camera
// squarely, its x along the camera's x and its y along the camera's up.
TEST(FrameConversion, FrontoParallelTagFacesTheCamera) {
  const core::Pose X_WC = MakeX(Eigen::Vector3d(1, -0.3, 1.5), Rz(30) * Rx(50));
  const core::Pose X_KA = MakeX(Eigen::Vector3d(0, 0, 0.8), Eigen::Matrix3d::Identity());
  const core::Pose X_WM = WorldFromAprilTagPose(X_WC, X_KA);
  EXPECT_TRUE(X_WM.translation().isApprox(X_WC * Eigen::Vector3d(0, 0, -0.8)));
  EXPECT_TRUE(X_WM.linear().col(0).isApprox(X_WC.linear().col(0)));
  EXPECT_TRUE(X_WM.linear().col(1).isApprox(X_WC.linear().col(1)));
  EXPECT_TRUE(X_WM.linear().col(2).isApprox(X_WC.linear().col(2)));
  EXPECT_NEAR(ViewingAngle(X_WM, X_WC.translation()), 0, 1e-9);
}

TEST(FrameConversion, RoundTripOfArbitraryPoses) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Quaterniond qc(n(rng), n(rng), n(rng), n(rng)), qm(n(rng), n(rng), n(rng), n(rng));
    const core::Pose X_WC =
        MakeX(Eigen::Vector3d(n(rng), n(rng), n(rng)), qc.normalized().matrix());
    const core::Pose X_WM =
        MakeX(Eigen::Vector3d(n(rng), n(rng), n(rng)), qm.normalized().matrix());
    const core::Pose X_KA =
        (X_WC * MujocoCameraFromOptical()).inverse() * X_WM * AprilTagFromMarker().inverse();
    EXPECT_TRUE(WorldFromAprilTagPose(X_WC, X_KA).isApprox(X_WM, 1e-12));
  }
}

TEST(FrameConversion, ProjectionAndViewingAngle) {
  core::CameraIntrinsics k = core::CameraIntrinsics::FromFovy(640, 480, 40);
  const Eigen::Vector2d c = Project(k, Eigen::Vector3d(0, 0, 1));
  EXPECT_DOUBLE_EQ(c.x(), k.cx);
  EXPECT_DOUBLE_EQ(c.y(), k.cy);
  // a world point above the optical axis of a MuJoCo camera appears above the centre (smaller v)
  const core::Pose X_WC = core::Pose::Identity();  // looks along -z_W, up = +y_W
  Eigen::Vector2d px;
  ASSERT_TRUE(ProjectWorldPoint(k, X_WC, Eigen::Vector3d(0.1, 0.1, -1), &px));
  EXPECT_GT(px.x(), k.cx);
  EXPECT_LT(px.y(), k.cy);
  EXPECT_FALSE(ProjectWorldPoint(k, X_WC, Eigen::Vector3d(0, 0, 1), &px));
  // viewing angle: 60 deg tilt of the normal away from the camera direction
  const core::Pose X_WM = MakeX(Eigen::Vector3d::Zero(), Rx(60));
  EXPECT_NEAR(ViewingAngle(X_WM, Eigen::Vector3d(0, 0, 2)), 60 * kDeg, 1e-9);
  EXPECT_NEAR(ViewingAngle(X_WM, Eigen::Vector3d(0, 0, -2)), 120 * kDeg, 1e-9);
}

TEST(WeightedMeanPose, ProperRotationAverage) {
  // two rotations about z, weights 3:1: the Markley average turns by 2 phi with
  // tan(2 phi) = w2 sin(theta) / (w1 + w2 cos(theta)) (eigenvector of a 2-D quaternion scatter)
  const core::Pose a = MakeX(Eigen::Vector3d(0, 0, 0), Rz(0));
  const core::Pose b = MakeX(Eigen::Vector3d(0.4, 0, 0), Rz(20));
  const core::Pose m = WeightedMeanPose({a, b}, {3, 1});
  const double expected = std::atan2(std::sin(20 * kDeg), 3 + std::cos(20 * kDeg));
  EXPECT_NEAR(core::RotationDistance(m.linear(), Rz(0)), expected, 1e-9);
  EXPECT_NEAR(m.translation().x(), 0.1, 1e-12);
  // sign of the quaternion does not matter: q and -q are the same rotation
  const core::Pose c = MakeX(Eigen::Vector3d::Zero(), Rz(179));
  const core::Pose d = MakeX(Eigen::Vector3d::Zero(), Rz(-179));  // quaternion of opposite sign
  const core::Pose cd = WeightedMeanPose({c, d}, {1, 1});
  EXPECT_NEAR(core::RotationDistance(cd.linear(), Rz(180)), 0, 1e-9);
  // an element-wise matrix mean of +-90 deg would be singular; this stays a proper rotation
  const core::Pose e =
      WeightedMeanPose({MakeX({0, 0, 0}, Rz(90)), MakeX({0, 0, 0}, Rz(-90))}, {1, 2});
  EXPECT_NEAR(e.linear().determinant(), 1, 1e-12);
  EXPECT_TRUE((e.linear() * e.linear().transpose()).isIdentity(1e-12));
  // opposite rotations (180 deg apart): the formula above gives the heavier one
  EXPECT_NEAR(core::RotationDistance(e.linear(), Rz(-90)), 0, 1e-9);
}

TEST(WeightedMeanPose, RejectsBadInput) {
  EXPECT_THROW(WeightedMeanPose({}, {}), std::invalid_argument);
  EXPECT_THROW(WeightedMeanPose({core::Pose::Identity()}, {0}), std::invalid_argument);
  EXPECT_THROW(WeightedMeanPose({core::Pose::Identity()}, {-1}), std::invalid_argument);
  EXPECT_THROW(WeightedMeanPose({core::Pose::Identity()}, {1, 1}), std::invalid_argument);
}

TEST(MarkerWeight, FavoursSquareViews) {
  EXPECT_DOUBLE_EQ(MarkerWeight(0), 1);
  EXPECT_NEAR(MarkerWeight(60 * kDeg), 0.25, 1e-12);
  EXPECT_GT(MarkerWeight(10 * kDeg), MarkerWeight(40 * kDeg));
  EXPECT_EQ(MarkerWeight(95 * kDeg), 0);
}

// A cuboid with five face markers, seen from a camera above and in front of it.
class FusionTest : public ::testing::Test {
 protected:
  FusionTest() {
    box_.name = "box";
    box_.size = Eigen::Vector3d(0.06, 0.06, 0.2);
    int id = 0;
    for (const char* face : {"+x", "+z", "-y", "-x", "+y"}) {
      core::MarkerSpec m;
      m.id = id++;
      m.size = 0.045;
      m.face = face;
      m.X_OM = core::MarkerPoseOnFace(face, box_.size, "test", face);
      box_.markers.push_back(m);
    }
    X_WO_ = MakeX(Eigen::Vector3d(0.6, 0, 0.85), Rz(-20));
  }

  // An observation of marker `id` whose object-pose estimate is the truth moved by dp, turned by
  // dR.
  MarkerObservation Observe(int id, double view_deg,
                            const Eigen::Vector3d& dp = Eigen::Vector3d::Zero(),
                            const Eigen::Matrix3d& dR = Eigen::Matrix3d::Identity()) const {
    MarkerObservation o;
    o.id = id;
    o.size = 0.045;
    const core::Pose X_WO = MakeX(X_WO_.translation() + dp, dR * X_WO_.linear());
    o.X_WM = X_WO * box_.markers[id].X_OM;
    o.viewing_angle = view_deg * kDeg;
    o.decision_margin = 80;
    o.reprojection_error = 0.2;
    return o;
  }

  core::ObjectSpec box_;
  core::Pose X_WO_;
};

TEST_F(FusionTest, ExactMarkersGiveTheTruth) {
  const ObjectEstimate e = LocaliseObject(box_, {Observe(0, 20), Observe(1, 45), Observe(2, 50)});
  ASSERT_TRUE(e.localised()) << e.status.reason;
  EXPECT_TRUE(e.X_WO.isApprox(X_WO_, 1e-9));
  EXPECT_EQ(e.UsedIds(), (std::vector<int>{0, 1, 2}));
}

TEST_F(FusionTest, WeightsFavourTheMarkerFacingTheCamera) {
  // marker 0 square (0 deg) and exact; marker 1 at 55 deg, 10 mm off
  const ObjectEstimate e =
      LocaliseObject(box_, {Observe(0, 0), Observe(1, 55, Eigen::Vector3d(0.01, 0, 0))});
  ASSERT_TRUE(e.localised());
  const double w1 = MarkerWeight(55 * kDeg);
  EXPECT_NEAR((e.X_WO.translation() - X_WO_.translation()).x(), 0.01 * w1 / (1 + w1), 1e-9);
  EXPECT_LT((e.X_WO.translation() - X_WO_.translation()).norm(), 0.003);
}

TEST_F(FusionTest, OutliersBeyondTheBoundsAreRejected) {
  const ObjectEstimate e =
      LocaliseObject(box_, {Observe(0, 10), Observe(1, 30, Eigen::Vector3d(0.001, 0, 0)),
                            Observe(2, 20, Eigen::Vector3d(0, 0.05, 0)),        // 50 mm off
                            Observe(3, 25, Eigen::Vector3d::Zero(), Rx(20))});  // 20 deg off
  ASSERT_TRUE(e.localised());
  EXPECT_EQ(e.UsedIds(), (std::vector<int>{0, 1}));
  for (const auto& m : e.markers)
    if (m.id >= 2) {
      EXPECT_EQ(m.verdict, MarkerVerdict::kOutlier);
      EXPECT_NE(m.reason.find("consensus"), std::string::npos);
      EXPECT_EQ(m.weight, 0);
    }
  EXPECT_LT(core::ComparePoses(e.X_WO, X_WO_).position, 0.001);
  // within the bounds (30 mm, 10 deg): kept
  const ObjectEstimate k =
      LocaliseObject(box_, {Observe(0, 10), Observe(2, 20, Eigen::Vector3d(0, 0.03, 0), Rx(10))});
  EXPECT_EQ(k.UsedIds(), (std::vector<int>{0, 2}));
}

TEST_F(FusionTest, TwoDisagreeingMarkersKeepTheSquarerOne) {
  const ObjectEstimate e =
      LocaliseObject(box_, {Observe(0, 50, Eigen::Vector3d(0.1, 0, 0)), Observe(1, 15)});
  ASSERT_TRUE(e.localised());
  EXPECT_EQ(e.UsedIds(), std::vector<int>{1});
  EXPECT_TRUE(e.X_WO.isApprox(X_WO_, 1e-9));
}

TEST_F(FusionTest, QualityGatesRejectWithReasons) {
  MarkerObservation grazing = Observe(0, 72);
  MarkerObservation low = Observe(1, 10);
  low.decision_margin = 5;
  MarkerObservation corrected = Observe(2, 10);
  corrected.hamming = 1;
  MarkerObservation bad_fit = Observe(3, 10);
  bad_fit.reprojection_error = 4;
  const ObjectEstimate e = LocaliseObject(box_, {grazing, low, corrected, bad_fit, Observe(4, 30)});
  ASSERT_TRUE(e.localised());
  EXPECT_EQ(e.UsedIds(), std::vector<int>{4});
  ASSERT_EQ(e.markers.size(), 5u);
  EXPECT_EQ(e.markers[0].verdict, MarkerVerdict::kGrazing);
  EXPECT_NE(e.markers[0].reason.find("72.0 deg"), std::string::npos) << e.markers[0].reason;
  EXPECT_EQ(e.markers[1].verdict, MarkerVerdict::kLowMargin);
  EXPECT_EQ(e.markers[2].verdict, MarkerVerdict::kHamming);
  EXPECT_EQ(e.markers[3].verdict, MarkerVerdict::kBadFit);
  EXPECT_STREQ(ToString(e.markers[0].verdict), "grazing");
}

TEST_F(FusionTest, NotLocalisedWithoutUsableMarkers) {
  const ObjectEstimate none = LocaliseObject(box_, {});
  EXPECT_FALSE(none.localised());
  EXPECT_NE(none.status.reason.find("none of its 5 markers was seen"), std::string::npos)
      << none.status.reason;
  // a tag of another object (id 42) is ignored, not used
  MarkerObservation other = Observe(0, 10);
  other.id = 42;
  EXPECT_FALSE(LocaliseObject(box_, {other}).localised());
  const ObjectEstimate rejected = LocaliseObject(box_, {Observe(0, 80), Observe(3, 75)});
  EXPECT_FALSE(rejected.localised());
  EXPECT_NE(rejected.status.reason.find("every seen marker was rejected"), std::string::npos);
  EXPECT_NE(rejected.status.reason.find("0: viewing angle 80.0"), std::string::npos)
      << rejected.status.reason;
  EXPECT_TRUE(rejected.UsedIds().empty());
}

TEST_F(FusionTest, EnvironmentKeepsScenarioOrderAndFindsByName) {
  core::ObjectSpec other = box_;
  other.name = "other";
  for (auto& m : other.markers) m.id += 10;
  const EnvironmentModel env = EstimateEnvironment({box_, other}, {Observe(0, 10)});
  ASSERT_EQ(env.objects.size(), 2u);
  EXPECT_EQ(env.objects[0].name, "box");
  EXPECT_TRUE(env.Find("box")->localised());
  EXPECT_FALSE(env.Find("other")->localised());
  EXPECT_EQ(env.Find("nothing"), nullptr);
}

TEST(ImageNoise, SeededAndGaussian) {
  core::Image a(200, 100, 3);
  for (auto& v : a.data) v = 128;
  core::Image b = a, c = a;
  AddGaussianNoise(a, 5, 42);
  AddGaussianNoise(b, 5, 42);
  AddGaussianNoise(c, 5, 43);
  EXPECT_EQ(a.data, b.data);
  EXPECT_NE(a.data, c.data);
  double sum = 0, sum2 = 0;
  for (auto v : a.data) {
    sum += v - 128.0;
    sum2 += (v - 128.0) * (v - 128.0);
  }
  const double n = a.data.size();
  EXPECT_NEAR(sum / n, 0, 0.1);
  EXPECT_NEAR(std::sqrt(sum2 / n), 5, 0.15);  // rounding adds 1/12 grey level^2
  core::Image d(4, 4, 1);
  AddGaussianNoise(d, 0, 1);
  EXPECT_EQ(d.data, std::vector<std::uint8_t>(16, 0));
}

}  // namespace
}  // namespace wg::perception
