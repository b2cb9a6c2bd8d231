// Offscreen rendering of the default scenario: the camera image is not blank and libapriltag
// detects every marker that faces the camera.
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/scenario.h"
#include "render/scene_renderer.h"
#include "sim/simulation.h"

namespace wg::sim {
namespace {

TEST(Render, DefaultSceneIsNotBlankAndFacingMarkersAreDetected) {
  const core::Scenario s = core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
  Simulation sim(s);
  render::SceneRenderer renderer(sim.model(), s.camera.width, s.camera.height);
  const core::Image rgb = renderer.Render(sim.data(), s.camera.name);
  ASSERT_EQ(rgb.width, 640);
  ASSERT_EQ(rgb.height, 480);
  // not blank: the pixel values spread widely
  double mean = 0, var = 0;
  for (auto v : rgb.data) mean += v;
  mean /= rgb.data.size();
  for (auto v : rgb.data) var += (v - mean) * (v - mean);
  EXPECT_GT(std::sqrt(var / rgb.data.size()), 20.0);

  const core::Image gray = core::ToGray(rgb);
  image_u8_t im{gray.width, gray.height, gray.width, const_cast<uint8_t*>(gray.data.data())};
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* detector = apriltag_detector_create();
  apriltag_detector_add_family(detector, family);
  zarray_t* detections = apriltag_detector_detect(detector, &im);
  std::set<int> seen;
  for (int i = 0; i < zarray_size(detections); ++i) {
    apriltag_detection_t* det;
    zarray_get(detections, i, &det);
    seen.insert(det->id);
  }
  apriltag_detections_destroy(detections);
  apriltag_detector_destroy(detector);
  tag36h11_destroy(family);

  // which markers face the camera: angle between the outward normal and the direction to it
  const int cam = mj_name2id(sim.model(), mjOBJ_CAMERA, s.camera.name.c_str());
  const Eigen::Vector3d p_cam(sim.data()->cam_xpos[3 * cam], sim.data()->cam_xpos[3 * cam + 1],
                              sim.data()->cam_xpos[3 * cam + 2]);
  int facing = 0;
  for (const auto& m : s.objects[0].markers) {
    const core::Pose X_WM = sim.ObjectPose("box") * m.X_OM;
    const Eigen::Vector3d to_cam = (p_cam - X_WM.translation()).normalized();
    const double angle = std::acos(X_WM.linear().col(2).dot(to_cam)) * 180 / M_PI;
    if (angle < 60) {
      ++facing;
      EXPECT_TRUE(seen.count(m.id))
          << "marker " << m.id << " faces the camera at " << angle << " deg";
    } else if (angle > 90) {
      EXPECT_FALSE(seen.count(m.id)) << "marker " << m.id << " faces away but was detected";
    }
  }
  EXPECT_GE(facing, 2);
}

}  // namespace
}  // namespace wg::sim
