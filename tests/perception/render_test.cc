// r_cam + B_env on offscreen renders of the workcell: frame conventions, the principal point,
// the default scenario, seeded object poses on the table, hidden and grazing markers.
// Deterministic: fixed poses or a fixed-seed generator, no noise unless a test adds it seeded.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "core/scenario.h"
#include "perception/environment_model.h"
#include "perception/marker_pose.h"
#include "render/camera_receptor.h"
#include "sim/simulation.h"

namespace wg {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kPosTol = 0.005;       // the localisation goal: 5 mm
constexpr double kRotTol = 2.0 * kDeg;  // ... and 2 deg

core::Scenario DefaultScenario() { return core::LoadScenario("scenes/lift_up.yaml"); }

// Places a free object at X_WO and updates the kinematics (the camera does not move).
void SetObjectPose(sim::Simulation& sim, const std::string& name, const core::Pose& X_WO) {
  const int j = mj_name2id(sim.model(), mjOBJ_JOINT, (name + "_joint").c_str());
  ASSERT_GE(j, 0) << name;
  double* q = sim.data()->qpos + sim.model()->jnt_qposadr[j];
  const Eigen::Quaterniond r(X_WO.linear());
  for (int i = 0; i < 3; ++i) q[i] = X_WO.translation()(i);
  q[3] = r.w(), q[4] = r.x(), q[5] = r.y(), q[6] = r.z();
  mj_forward(sim.model(), sim.data());
}

core::Pose TrueMarkerPose(const sim::Simulation& sim, const core::ObjectSpec& o, int id) {
  for (const auto& m : o.markers)
    if (m.id == id) return sim.ObjectPose(o.name) * m.X_OM;
  ADD_FAILURE() << "no marker " << id;
  return core::Pose::Identity();
}

const perception::MarkerObservation* FindMarker(const render::CameraFrame& f, int id) {
  for (const auto& m : f.scan.markers)
    if (m.id == id) return &m;
  return nullptr;
}

const perception::MarkerUse* FindUse(const perception::ObjectEstimate& e, int id) {
  for (const auto& m : e.markers)
    if (m.id == id) return &m;
  return nullptr;
}

// A square plate carrying one large marker on +z, floating in front of the camera.
core::ObjectSpec Plate(int id, double tag) {
  core::ObjectSpec plate;
  plate.name = "plate";
  plate.size = Eigen::Vector3d(0.09, 0.09, 0.01);
  plate.mass = 0.1;
  core::MarkerSpec m;
  m.id = id;
  m.size = tag;
  m.face = "+z";
  m.X_OM = core::MarkerPoseOnFace("+z", plate.size, "test", "plate");
  plate.markers.push_back(m);
  plate.X_WO.translation() = Eigen::Vector3d(0, -1.5, 0.5);  // out of view until placed
  return plate;
}

// Frame conventions: the marker frame M (x right, y up as printed, z out) of a rendered tag at a
// known pose is recovered to 1 mm / 0.5 deg for several in-plane rotations and tilts, so a wrong
// texture orientation (90/180 deg), a mirrored texture (no decode) or a wrong camera/tag frame
// conversion fails here.
TEST(PerceptionRender, FrameConventionsPinned) {
  core::Scenario s = DefaultScenario();
  s.objects.push_back(Plate(11, 0.06));
  sim::Simulation sim(s);
  render::CameraReceptor receptor(sim.model(), s);
  const core::Pose X_WC = receptor.CameraPose(sim.data());
  const core::ObjectSpec& plate = *sim.scenario().FindObject("plate");
  // the default box stands on the camera's axis: move it out of the way
  SetObjectPose(sim, "box",
                core::MakePose(Eigen::Vector3d(0, -1.5, 0.2), Eigen::Quaterniond::Identity()));

  // oblique views: a fronto-parallel single tag leaves its tilt weakly constrained (measured
  // 0.6-0.8 deg), which is the estimator's limit, not a convention error
  struct View {
    double spin_deg, tilt_deg, tilt_axis_deg, distance;
  };
  const View views[] = {{0, 30, 0, 0.6},     {37, 35, 90, 0.6},   {-100, 25, 45, 0.7},
                        {160, 40, -60, 0.8}, {75, 30, 200, 0.65}, {-20, 45, 120, 0.7}};
  double worst_p = 0, worst_r = 0;
  for (const View& v : views) {
    // marker facing the camera (z_M = z_C), turned about its normal, then tilted about an axis
    // in the image plane
    const Eigen::Vector3d axis(std::cos(v.tilt_axis_deg * kDeg), std::sin(v.tilt_axis_deg * kDeg),
                               0);
    core::Pose X_WM = core::Pose::Identity();
    X_WM.linear() = X_WC.linear() * Eigen::AngleAxisd(v.tilt_deg * kDeg, axis) *
                    Eigen::AngleAxisd(v.spin_deg * kDeg, Eigen::Vector3d::UnitZ());
    X_WM.translation() = X_WC * Eigen::Vector3d(0.03, -0.02, -v.distance);
    SetObjectPose(sim, "plate", X_WM * plate.markers[0].X_OM.inverse());
    const render::CameraFrame frame = receptor.Sense(sim.data());
    const perception::MarkerObservation* obs = FindMarker(frame, 11);
    ASSERT_NE(obs, nullptr) << "spin " << v.spin_deg << " tilt " << v.tilt_deg;
    const core::PoseError e = core::ComparePoses(obs->X_WM, TrueMarkerPose(sim, plate, 11));
    std::printf(
        "frame: spin %6.1f tilt %5.1f d %.2f: %.3f mm %.3f deg (margin %.0f, reproj %.2f px)\n",
        v.spin_deg, v.tilt_deg, v.distance, e.position * 1e3, e.rotation / kDeg,
        obs->decision_margin, obs->reprojection_error);
    EXPECT_LT(e.position, 0.001) << "spin " << v.spin_deg << " tilt " << v.tilt_deg;
    EXPECT_LT(e.rotation, 0.5 * kDeg) << "spin " << v.spin_deg << " tilt " << v.tilt_deg;
    EXPECT_NEAR(obs->viewing_angle,
                perception::ViewingAngle(TrueMarkerPose(sim, plate, 11), X_WC.translation()),
                1.0 * kDeg);
    worst_p = std::max(worst_p, e.position);
    worst_r = std::max(worst_r, e.rotation);
  }
  RecordProperty("worst_position_mm", std::to_string(worst_p * 1e3));
  RecordProperty("worst_rotation_deg", std::to_string(worst_r / kDeg));
}

// The principal point convention: the true tag corners, projected with the configured shift
// (CameraReceptorConfig::principal_point_shift), sit on libapriltag's detected corners without a
// bias; with the other candidate (w/2 vs (w-1)/2) they are half a pixel off.
TEST(PerceptionRender, PrincipalPointConventionPinned) {
  core::Scenario s = DefaultScenario();
  s.objects.push_back(Plate(11, 0.06));
  sim::Simulation sim(s);
  render::CameraReceptor receptor(sim.model(), s);
  const core::Pose X_WC = receptor.CameraPose(sim.data());
  const core::ObjectSpec& plate = *sim.scenario().FindObject("plate");
  SetObjectPose(sim, "box",
                core::MakePose(Eigen::Vector3d(0, -1.5, 0.2), Eigen::Quaterniond::Identity()));
  const int cam = mj_name2id(sim.model(), mjOBJ_CAMERA, s.camera.name.c_str());
  const double configured = render::CameraReceptorConfig().principal_point_shift;
  const double shifts[] = {configured, configured == 0.0 ? -0.5 : 0.0};
  Eigen::Vector2d bias[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  int n = 0;
  for (double x : {-0.12, 0.0, 0.12})
    for (double y : {-0.08, 0.08}) {
      core::Pose X_WM = core::Pose::Identity();
      X_WM.linear() = X_WC.linear() *
                      Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized()) *
                      Eigen::AngleAxisd(0.3 + x, Eigen::Vector3d::UnitZ());
      X_WM.translation() = X_WC * Eigen::Vector3d(x, y, -0.7);
      SetObjectPose(sim, "plate", X_WM * plate.markers[0].X_OM.inverse());
      const render::CameraFrame frame = receptor.Sense(sim.data());
      const perception::MarkerObservation* obs = FindMarker(frame, 11);
      ASSERT_NE(obs, nullptr);
      const core::Pose X_WA =
          TrueMarkerPose(sim, plate, 11) * perception::AprilTagFromMarker().inverse();
      const double h = 0.03;
      const Eigen::Vector3d corners_A[4] = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
      for (int i = 0; i < 2; ++i) {
        const core::CameraIntrinsics k = render::MujocoCameraIntrinsics(
            sim.model(), cam, s.camera.width, s.camera.height, shifts[i]);
        for (int c = 0; c < 4; ++c) {
          Eigen::Vector2d px;
          ASSERT_TRUE(perception::ProjectWorldPoint(k, X_WC, X_WA * corners_A[c], &px));
          bias[i] += obs->detection.corners[c] - px;
        }
      }
      n += 4;
    }
  bias[0] /= n;
  bias[1] /= n;
  std::printf(
      "principal point: mean corner residual with shift %.1f: (%.3f, %.3f) px, with %.1f: "
      "(%.3f, %.3f) px\n",
      shifts[0], bias[0].x(), bias[0].y(), shifts[1], bias[1].x(), bias[1].y());
  EXPECT_LT(bias[0].norm(), 0.3);  // measured 0.25: a small bias of the aliased (no MSAA) render
  EXPECT_LT(bias[0].norm(), bias[1].norm());
}

// Errors of one localisation against the truth.
struct Outcome {
  bool localised = false;
  core::PoseError error;
  double best_true_angle = 0;  // smallest true viewing angle of a marker that the camera sees
};

Outcome Localise(sim::Simulation& sim, render::CameraReceptor& receptor, const std::string& object,
                 perception::EnvironmentModel* env_out = nullptr,
                 render::CameraFrame* frame_out = nullptr) {
  const render::CameraFrame frame = receptor.Sense(sim.data());
  const perception::EnvironmentModel env =
      perception::EstimateEnvironment(sim.scenario().objects, frame.scan.markers);
  const perception::ObjectEstimate* est = env.Find(object);
  Outcome out;
  out.localised = est && est->localised();
  if (out.localised) out.error = core::ComparePoses(est->X_WO, sim.ObjectPose(object));
  if (env_out) *env_out = env;
  if (frame_out) *frame_out = frame;
  return out;
}

TEST(PerceptionRender, DefaultScenarioLocalised) {
  const core::Scenario s = DefaultScenario();
  sim::Simulation sim(s);
  render::CameraReceptor receptor(sim.model(), s);
  perception::EnvironmentModel env;
  render::CameraFrame frame;
  for (const auto& o : s.objects) {
    const Outcome out = Localise(sim, receptor, o.name, &env, &frame);
    ASSERT_TRUE(out.localised) << o.name << ": " << env.Find(o.name)->status.reason;
    std::printf("default scenario: %s: %.3f mm, %.3f deg, markers used:", o.name.c_str(),
                out.error.position * 1e3, out.error.rotation / kDeg);
    for (int id : env.Find(o.name)->UsedIds()) std::printf(" %d", id);
    std::printf(" (render %.1f ms, detection %.1f ms)\n", frame.render_ms, frame.detect_ms);
    EXPECT_LT(out.error.position, kPosTol);
    EXPECT_LT(out.error.rotation, kRotTol);
    RecordProperty(o.name + "_position_mm", std::to_string(out.error.position * 1e3));
    RecordProperty(o.name + "_rotation_deg", std::to_string(out.error.rotation / kDeg));
  }
  for (const auto& m : frame.scan.markers) {
    const core::PoseError e = core::ComparePoses(m.X_WM, TrueMarkerPose(sim, s.objects[0], m.id));
    std::printf("  marker %d: %.3f mm %.3f deg, view %.1f deg, margin %.0f\n", m.id,
                e.position * 1e3, e.rotation / kDeg, m.viewing_angle / kDeg, m.decision_margin);
  }
}

// The default cuboid with a sixth marker on its bottom face (against the table, never visible),
// plus a second box whose only marker is on its bottom face.
core::Scenario HiddenMarkerScenario() {
  core::Scenario s = DefaultScenario();
  core::ObjectSpec& box = s.objects[0];
  core::MarkerSpec bottom;
  bottom.id = 5;
  bottom.size = 0.045;
  bottom.face = "-z";
  bottom.X_OM = core::MarkerPoseOnFace("-z", box.size, "test", "box");
  box.markers.push_back(bottom);
  core::ObjectSpec hidden = box;
  hidden.name = "hidden_box";
  hidden.X_WO.translation() = Eigen::Vector3d(0.55, 0.3, 0.85);
  hidden.markers = {bottom};
  hidden.markers[0].id = 9;
  s.objects.push_back(hidden);
  return s;
}

// Seeded poses of the cuboid standing on the table: yaw over 360 deg, a few positions.
std::vector<core::Scenario> SeededPoses(const core::Scenario& base, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-15, 15), x(0.48, 0.72), y(-0.2, 0.2);
  std::vector<core::Scenario> out;
  for (int i = 0; i < n; ++i) {
    core::Scenario s = base;
    const double yaw = (360.0 * i) / n + jitter(rng);
    core::Pose X_WO = core::Pose::Identity();
    X_WO.linear() = core::RotationFromRpy(0, 0, yaw * kDeg);
    X_WO.translation() = Eigen::Vector3d(x(rng), y(rng), 0.75 + 0.5 * base.objects[0].size.z());
    s.objects[0].X_WO = X_WO;
    out.push_back(s);
  }
  return out;
}

TEST(PerceptionRender, SeededPosesOnTheTable) {
  const core::Scenario base = HiddenMarkerScenario();
  sim::Simulation sim(base);
  render::CameraReceptor receptor(sim.model(), base);
  const core::ObjectSpec& box = base.objects[0];
  const core::Pose X_WC = receptor.CameraPose(sim.data());
  int checked = 0;
  double worst_p = 0, worst_r = 0, sum_p = 0, sum_r = 0;
  for (const core::Scenario& s : SeededPoses(base, 16, 7)) {
    SetObjectPose(sim, "box", s.objects[0].X_WO);
    perception::EnvironmentModel env;
    render::CameraFrame frame;
    const Outcome out = Localise(sim, receptor, "box", &env, &frame);
    double best = M_PI;
    for (const auto& m : box.markers)
      if (m.face != "-z")
        best = std::min(best,
                        perception::ViewingAngle(s.objects[0].X_WO * m.X_OM, X_WC.translation()));
    const double yaw = core::RpyFromRotation(s.objects[0].X_WO.linear()).z() / kDeg;
    std::printf("pose yaw %7.1f at (%.2f, %.2f): best view %.1f deg: ", yaw,
                s.objects[0].X_WO.translation().x(), s.objects[0].X_WO.translation().y(),
                best / kDeg);
    if (out.localised) {
      std::printf("%.3f mm %.3f deg, used", out.error.position * 1e3, out.error.rotation / kDeg);
      for (int id : env.Find("box")->UsedIds()) std::printf(" %d", id);
    } else {
      std::printf("%s", env.Find("box")->status.reason.c_str());
    }
    std::printf("\n");
    // the bottom marker is never seen, so never used
    EXPECT_EQ(FindMarker(frame, 5), nullptr);
    if (best > 60 * kDeg) continue;
    ++checked;
    ASSERT_TRUE(out.localised) << env.Find("box")->status.reason;
    EXPECT_LT(out.error.position, kPosTol) << "yaw " << yaw;
    EXPECT_LT(out.error.rotation, kRotTol) << "yaw " << yaw;
    worst_p = std::max(worst_p, out.error.position);
    worst_r = std::max(worst_r, out.error.rotation);
    sum_p += out.error.position;
    sum_r += out.error.rotation;
  }
  EXPECT_GE(checked, 12);
  std::printf("seeded poses: %d checked, mean %.3f mm %.3f deg, worst %.3f mm %.3f deg\n", checked,
              sum_p / checked * 1e3, sum_r / checked / kDeg, worst_p * 1e3, worst_r / kDeg);
  RecordProperty("worst_position_mm", std::to_string(worst_p * 1e3));
  RecordProperty("worst_rotation_deg", std::to_string(worst_r / kDeg));
}

// A marker against the table is not seen; an object whose only marker is there is not localised
// and says why, while the default box next to it is localised.
TEST(PerceptionRender, HiddenMarkerAndUnseenObject) {
  const core::Scenario s = HiddenMarkerScenario();
  sim::Simulation sim(s);
  render::CameraReceptor receptor(sim.model(), s);
  perception::EnvironmentModel env;
  render::CameraFrame frame;
  const Outcome out = Localise(sim, receptor, "box", &env, &frame);
  EXPECT_TRUE(out.localised);
  EXPECT_EQ(FindMarker(frame, 5), nullptr);
  EXPECT_EQ(FindMarker(frame, 9), nullptr);
  EXPECT_EQ(FindUse(*env.Find("box"), 5), nullptr);
  const perception::ObjectEstimate* hidden = env.Find("hidden_box");
  ASSERT_NE(hidden, nullptr);
  EXPECT_FALSE(hidden->localised());
  EXPECT_NE(hidden->status.reason.find("not localised"), std::string::npos)
      << hidden->status.reason;
  EXPECT_TRUE(hidden->UsedIds().empty());
}

// A marker the camera sees at a grazing angle is detected but not used: yaw the box until a side
// marker's true viewing angle is between the grazing limit and 85 deg and check its verdict.
TEST(PerceptionRender, GrazingMarkerNotUsed) {
  const core::Scenario s = DefaultScenario();
  sim::Simulation sim(s);
  render::CameraReceptor receptor(sim.model(), s);
  const core::Pose X_WC = receptor.CameraPose(sim.data());
  const perception::FusionConfig config;
  const core::ObjectSpec& box = s.objects[0];
  int grazing_seen = 0;
  for (double yaw = 0; yaw < 360; yaw += 10) {
    core::Pose X_WO = box.X_WO;
    X_WO.linear() = core::RotationFromRpy(0, 0, yaw * kDeg);
    SetObjectPose(sim, "box", X_WO);
    perception::EnvironmentModel env;
    render::CameraFrame frame;
    Localise(sim, receptor, "box", &env, &frame);
    for (const auto& obs : frame.scan.markers) {
      const double truth =
          perception::ViewingAngle(TrueMarkerPose(sim, box, obs.id), X_WC.translation());
      if (truth < (config.max_viewing_angle_deg + 3) * kDeg || truth > 85 * kDeg) continue;
      const perception::MarkerUse* use = FindUse(*env.Find("box"), obs.id);
      ASSERT_NE(use, nullptr);
      EXPECT_NE(use->verdict, perception::MarkerVerdict::kUsed)
          << "marker " << obs.id << " at yaw " << yaw << " seen at " << truth / kDeg << " deg";
      ++grazing_seen;
    }
  }
  std::printf("grazing markers detected and rejected: %d\n", grazing_seen);
  EXPECT_GE(grazing_seen, 1) << "no grazing detection: the test checked nothing";
}

}  // namespace
}  // namespace wg
