// Offscreen rendering of the default scenario: the camera image is not blank and libapriltag
// detects every marker that faces the camera. The renderer draws planes after the other geoms
// (render/scene_renderer.cc): the picture must not depend on where the model lists its floor.
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <set>
#include <string>

#include "core/scenario.h"
#include "perception/gray_image.h"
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

  const core::Image gray = perception::ToGray(rgb);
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

// A red floor, a green box standing on it and a camera looking straight down at the box.
std::string FloorAndBox(bool floor_first) {
  const std::string floor = R"(<geom name="floor" type="plane" size="1 1 0.05" rgba="1 0 0 1"/>)";
  const std::string box =
      R"(<geom name="box" type="box" pos="0 0 0.1" size="0.1 0.1 0.1" rgba="0 1 0 1"/>)";
  return R"(<mujoco><visual><global offwidth="64" offheight="64"/><quality shadowsize="0"/>
    <headlight ambient="1 1 1" diffuse="0 0 0" specular="0 0 0"/></visual><worldbody>)" +
         (floor_first ? floor + box : box + floor) +
         R"(<camera name="down" pos="0 0 1" xyaxes="1 0 0 0 1 0" fovy="60"/></worldbody></mujoco>)";
}

core::Image RenderFloorAndBox(bool floor_first) {
  char error[500] = "";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const std::string xml = FloorAndBox(floor_first);
  EXPECT_EQ(mj_makeEmptyFileVFS(&vfs, "scene.xml", int(xml.size())), 0);
  std::memcpy(vfs.filedata[vfs.nfile - 1], xml.data(), xml.size());
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(mj_loadXML("scene.xml", &vfs, error, 500),
                                                 mj_deleteModel);
  mj_deleteVFS(&vfs);
  EXPECT_TRUE(m) << error;
  if (!m) return core::Image(1, 1, 3);
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
  mj_forward(m.get(), d.get());
  render::SceneRenderer renderer(m.get(), 64, 64);
  return renderer.Render(d.get(), "down");
}

TEST(Render, APlaneDrawnLastStaysBehindWhatStandsOnIt) {
  for (bool floor_first : {true, false}) {
    SCOPED_TRACE(floor_first ? "floor listed first" : "floor listed last");
    const core::Image image = RenderFloorAndBox(floor_first);
    ASSERT_EQ(image.width, 64);
    // the box's top covers the middle (a 0.2 m square seen from 0.8 m at 60 deg: 25 pixels), the
    // floor the corners
    const std::uint8_t* centre = image.Row(32) + 3 * 32;
    const std::uint8_t* corner = image.Row(2) + 3 * 2;
    EXPECT_LT(centre[0], 50);
    EXPECT_GT(centre[1], 200);
    EXPECT_GT(corner[0], 200);
    EXPECT_LT(corner[1], 50);
  }
  EXPECT_EQ(RenderFloorAndBox(true).data, RenderFloorAndBox(false).data);
}

// The renderer makes its textures' mipmaps on the CPU (render/textures.h); the pictures must be
// those of MuJoCo's own upload, where llvmpipe's glGenerateMipmap makes them: the shipped scenes'
// floor and tags, from every camera, within one grey level at a few pixels.
TEST(Render, CpuMipmapsDrawWhatGlMipmapsDraw) {
  for (const char* scene : {"lift_up", "lift_rotate", "out_of_reach"}) {
    const core::Scenario s =
        core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/" + scene + ".yaml");
    Simulation sim(s);
    ASSERT_GT(sim.model()->ntex, 1) << "the floor and at least one tag";
    render::SceneRenderer cpu(sim.model(), 640, 480, render::Mipmaps::kCpu);
    render::SceneRenderer gl(sim.model(), 640, 480, render::Mipmaps::kGl);
    for (const char* camera : {"scene_cam", "video_cam", "overview_cam"}) {
      SCOPED_TRACE(std::string(scene) + ", " + camera);
      const core::Image a = cpu.Render(sim.data(), camera), b = gl.Render(sim.data(), camera);
      ASSERT_EQ(a.data.size(), b.data.size());
      int differing = 0, worst = 0;
      for (size_t i = 0; i < a.data.size(); i += 3) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.data[i + c]) - b.data[i + c]));
        differing += d > 0;
        worst = std::max(worst, d);
      }
      EXPECT_LE(worst, 1);
      EXPECT_LT(differing, 640 * 480 / 1000) << "more than 0.1 % of the pixels";
    }
  }
}

}  // namespace
}  // namespace wg::sim
