// TagDetector + EstimateMarkerPose on tags rendered in software by exact ray casting (no MuJoCo, no
// OpenGL): pins libapriltag's pixel convention (pixel u covers [u, u + 1), its centre is u + 0.5)
// and the tag frame, independently of the renderer.
#include <apriltag/apriltag.h>
#include <apriltag/common/image_u8.h>
#include <apriltag/tag36h11.h>
#include <gtest/gtest.h>

#include <cmath>

#include "perception/marker_pose.h"
#include "perception/tag_detector.h"

namespace wg::perception {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The printed tag's 10 x 10 cells, 0 = black, 255 = white, row 0 at the top.
std::vector<std::uint8_t> TagCells(int id) {
  apriltag_family_t* family = tag36h11_create();
  image_u8_t* im = apriltag_to_image(family, id);
  std::vector<std::uint8_t> cells(100);
  for (int r = 0; r < 10; ++r)
    for (int c = 0; c < 10; ++c) cells[r * 10 + c] = im->buf[r * im->stride + c];
  image_u8_destroy(im);
  tag36h11_destroy(family);
  return cells;
}

// Renders tag `id` (black square edge `tag_size`) at pose X_KA in the optical frame with 4 x 4
// supersampling; pixel (u, v) covers [u, u + 1) x [v, v + 1) of the intrinsics' coordinates.
core::Image RenderTag(int id, double tag_size, const core::Pose& X_KA,
                      const core::CameraIntrinsics& k) {
  const std::vector<std::uint8_t> cells = TagCells(id);
  const double cell = tag_size / 8.0;
  const Eigen::Matrix3d R = X_KA.linear();
  const Eigen::Vector3d t = X_KA.translation(), n = R.col(2);
  core::Image image(k.width, k.height, 1);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      int sum = 0;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          const double x = u + (j + 0.5) / 4, y = v + (i + 0.5) / 4;
          const Eigen::Vector3d d((x - k.cx) / k.fx, (y - k.cy) / k.fy, 1);
          const Eigen::Vector3d p_A = R.transpose() * (n.dot(t) / n.dot(d) * d - t);
          // frame A: x right and y down as printed, so columns follow x and rows follow y
          const int c = int(std::floor(p_A.x() / cell + 5)),
                    r = int(std::floor(p_A.y() / cell + 5));
          sum += (c >= 0 && c < 10 && r >= 0 && r < 10) ? cells[r * 10 + c] : 150;
        }
      image.Row(v)[u] = std::uint8_t((sum + 8) / 16);
    }
  return image;
}

core::Pose MakeX(const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  core::Pose X = core::Pose::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

Eigen::Matrix3d RotationXY(double roll_deg, double pitch_deg) {
  return (Eigen::AngleAxisd(roll_deg * kDeg, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(pitch_deg * kDeg, Eigen::Vector3d::UnitY()))
      .matrix();
}

struct Case {
  int id;
  double tag_size, roll, pitch, spin, x, y, z;
};

TEST(SyntheticTag, PoseAndCornerConvention) {
  core::CameraIntrinsics k = core::CameraIntrinsics::FromFovy(640, 480, 40);
  // principal point at w/2, h/2: the image centre in pixel-edge coordinates (measured: with the
  // pixel-centre convention, libapriltag's corners came out shifted by +0.5 px in x and y)
  TagDetector detector;
  const Case cases[] = {{3, 0.045, 25, 5, 10, 0, 0, 0.6},
                        {17, 0.045, 20, -10, 37, 0.05, -0.03, 0.7},
                        {0, 0.06, -30, 15, 160, -0.1, 0.05, 0.9},
                        {586, 0.045, 10, 35, -80, 0.08, 0.06, 0.8}};
  for (const Case& c : cases) {
    const core::Pose X_KA = MakeX(Eigen::Vector3d(c.x, c.y, c.z),
                                  (Eigen::AngleAxisd(c.roll * kDeg, Eigen::Vector3d::UnitX()) *
                                   Eigen::AngleAxisd(c.pitch * kDeg, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(c.spin * kDeg, Eigen::Vector3d::UnitZ()))
                                      .matrix());
    const std::vector<TagDetection> dets = detector.Detect(RenderTag(c.id, c.tag_size, X_KA, k));
    ASSERT_EQ(dets.size(), 1u) << "id " << c.id;
    EXPECT_EQ(dets[0].id, c.id);
    EXPECT_EQ(dets[0].hamming, 0);
    // the detected corners sit on the projected true corners, in libapriltag's order
    const double s = c.tag_size / 2;
    const Eigen::Vector3d corners_A[4] = {{-s, s, 0}, {s, s, 0}, {s, -s, 0}, {-s, -s, 0}};
    Eigen::Vector2d bias = Eigen::Vector2d::Zero();
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector2d truth = Project(k, X_KA * corners_A[i]);
      EXPECT_LT((dets[0].corners[i] - truth).norm(), 0.3) << "id " << c.id << " corner " << i;
      bias += (dets[0].corners[i] - truth) / 4;
    }
    EXPECT_LT(bias.norm(), 0.15) << "corner bias " << bias.transpose();
    const MarkerObservation obs =
        EstimateMarkerPose(dets[0], c.tag_size, k, core::Pose::Identity());
    const core::PoseError e = core::ComparePoses(obs.X_KA, X_KA);
    std::printf("synthetic id %3d: %.3f mm %.3f deg, corner bias (%.3f, %.3f) px, reproj %.3f px\n",
                c.id, e.position * 1e3, e.rotation / kDeg, bias.x(), bias.y(),
                obs.reprojection_error);
    // a 0.045 m tag spans 35-50 px here: the pose is good to ~1-2 mm and ~1 deg; a wrong frame or
    // corner order would be off by 90 or 180 deg
    EXPECT_LT(e.position, 0.003);
    EXPECT_LT(e.rotation, 2 * kDeg);
    EXPECT_LT(obs.reprojection_error, 0.3);
  }
}

// Two tags side by side in one image; b's pixels where it differs from the background.
core::Image TwoTags(const core::Image& a, const core::Image& b) {
  core::Image both = a;
  for (std::size_t i = 0; i < both.data.size(); ++i)
    if (b.data[i] != 150) both.data[i] = b.data[i];
  return both;
}

// The default two passes (search on the image decimated by 2, corners at full resolution in a
// window around each tag) give the corners of one full-resolution pass.
TEST(SyntheticTag, TwoPassesGiveTheCornersOfOneFullPass) {
  const core::CameraIntrinsics k = core::CameraIntrinsics::FromFovy(640, 480, 40);
  DetectorConfig one_pass;
  one_pass.search_decimate = 1.0f;
  TagDetector full(one_pass), two_pass;
  ASSERT_GT(two_pass.config().search_decimate, two_pass.config().quad_decimate);
  const core::Pose X_1 = MakeX({-0.06, 0.02, 0.7}, RotationXY(25, -10));
  const core::Pose X_2 = MakeX({0.07, -0.04, 0.8}, RotationXY(-15, 30));
  const core::Image image = TwoTags(RenderTag(5, 0.045, X_1, k), RenderTag(9, 0.05, X_2, k));
  const std::vector<TagDetection> a = full.Detect(image), b = two_pass.Detect(image);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (int t = 0; t < 2; ++t) {
    EXPECT_EQ(b[t].id, a[t].id);
    for (int i = 0; i < 4; ++i)
      EXPECT_LT((b[t].corners[i] - a[t].corners[i]).norm(), 0.02) << "tag " << a[t].id;
    // the homography maps the ideal tag's corners to the detected corners, in whole-image pixels
    const Eigen::Vector3d c = b[t].H * Eigen::Vector3d(1, -1, 1);
    EXPECT_LT((c.hnormalized() - b[t].corners[2]).norm(), 0.05);
  }
}

// A tag too small for the search pass is found when it lies in a found tag's window or when the
// search found no tag at all; elsewhere it is lost (the price of the search).
TEST(SyntheticTag, TheSearchPassBoundsWhatIsFound) {
  const core::CameraIntrinsics k = core::CameraIntrinsics::FromFovy(640, 480, 40);
  DetectorConfig coarse;
  coarse.search_decimate = 4.0f;  // finds the 66 px tag, not the 17 px ones
  TagDetector detector(coarse);
  const core::Image big = RenderTag(12, 0.06, MakeX({0, 0, 0.6}, RotationXY(0, 0)), k);
  const core::Image small_near = RenderTag(40, 0.016, MakeX({0.047, 0, 0.6}, RotationXY(0, 0)), k);
  const core::Image small_far =
      RenderTag(41, 0.016, MakeX({-0.25, 0.15, 0.6}, RotationXY(0, 0)), k);
  // the search alone (one pass at decimation 4) finds only the big tag
  DetectorConfig search_only = coarse;
  search_only.quad_decimate = coarse.search_decimate;
  ASSERT_EQ(TagDetector(search_only).Detect(TwoTags(big, small_near)).size(), 1u);
  std::vector<TagDetection> d = detector.Detect(TwoTags(big, small_near));
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].id, 12);
  EXPECT_EQ(d[1].id, 40);
  d = detector.Detect(TwoTags(big, small_far));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].id, 12);
  DetectorConfig one_pass;
  one_pass.search_decimate = 1.0f;
  EXPECT_EQ(TagDetector(one_pass).Detect(TwoTags(big, small_far)).size(), 2u);
  ASSERT_TRUE(TagDetector(search_only).Detect(small_far).empty());
  d = detector.Detect(small_far);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].id, 41);
}

TEST(SyntheticTag, DetectorConfigIsValidated) {
  DetectorConfig bad;
  bad.quad_decimate = 0.5f;
  EXPECT_THROW(TagDetector{bad}, std::invalid_argument);
  bad = DetectorConfig();
  bad.search_decimate = 0.0f;
  EXPECT_THROW(TagDetector{bad}, std::invalid_argument);
  bad = DetectorConfig();
  bad.max_bits_corrected = 3;
  EXPECT_THROW(TagDetector{bad}, std::invalid_argument);
  TagDetector ok;
  EXPECT_TRUE(ok.Detect(core::Image()).empty());
  EXPECT_TRUE(ok.Detect(core::Image(64, 48, 3)).empty());
}

TEST(SyntheticTag, EstimatorRejectsCallerBugs) {
  TagDetection d;
  core::CameraIntrinsics k = core::CameraIntrinsics::FromFovy(640, 480, 40);
  EXPECT_THROW(EstimateMarkerPose(d, 0, k, core::Pose::Identity()), std::invalid_argument);
  k.fx = 0;
  EXPECT_THROW(EstimateMarkerPose(d, 0.04, k, core::Pose::Identity()), std::invalid_argument);
}

// Corners projected exactly from a known pose X_KA: the estimate gives that pose back, with no
// reprojection or object-space error; a corner moved by 2 px shows in both errors.
TEST(MarkerPose, ExactCornersGiveThePoseBack) {
  const core::CameraIntrinsics k = core::CameraIntrinsics::FromFovy(640, 480, 30);
  const double size = 0.045, h = 0.5 * size;
  const auto Rot = [](const Eigen::Vector3d& axis, double angle) {
    return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  };
  const Eigen::Vector3d corners_A[4] = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  const core::Pose poses[] = {
      MakeX({0, 0, 0.8}, Eigen::Matrix3d::Identity()),
      MakeX({0.05, -0.03, 0.9}, Rot(Eigen::Vector3d::UnitX(), 40 * kDeg)),
      MakeX({-0.1, 0.08, 0.7}, Rot(Eigen::Vector3d(1, 2, 0.5).normalized(), 55 * kDeg)),
      MakeX({0.02, 0.1, 1.1}, Rot(Eigen::Vector3d(-0.3, 1, 0.2).normalized(), -65 * kDeg))};
  for (const core::Pose& X_KA : poses) {
    TagDetection d;
    d.id = 3;
    for (int i = 0; i < 4; ++i) d.corners[i] = Project(k, X_KA * corners_A[i]);
    const MarkerObservation obs = EstimateMarkerPose(d, size, k, core::Pose::Identity());
    EXPECT_LT((obs.X_KA.translation() - X_KA.translation()).norm(), 1e-9);
    EXPECT_LT((obs.X_KA.linear() - X_KA.linear()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT(obs.reprojection_error, 1e-6);
    EXPECT_LT(obs.object_space_error, 1e-15);
    d.corners[2].x() += 2;
    const MarkerObservation moved = EstimateMarkerPose(d, size, k, core::Pose::Identity());
    EXPECT_GT(moved.reprojection_error, 0.1);
    EXPECT_GT(moved.object_space_error, 1e-9);
  }
}

}  // namespace
}  // namespace wg::perception
