// Field-by-field comparison of two loaded scenarios for round-trip tests: everything but the file
// they were read from; poses and axes to `tol` (a quaternion written and read back is rounded).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>

#include "core/scenario.h"

namespace wg::testing {

inline void ExpectSamePose(const core::Pose& a, const core::Pose& b, double tol) {
  EXPECT_TRUE(a.isApprox(b, tol)) << a.matrix() << "\nvs\n" << b.matrix();
}

inline void ExpectSameObject(const core::ObjectSpec& a, const core::ObjectSpec& b, double tol) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.size, b.size);
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.friction, b.friction);
  ExpectSamePose(a.X_WO, b.X_WO, tol);
  EXPECT_EQ(a.rgba, b.rgba);
  ASSERT_EQ(a.markers.size(), b.markers.size());
  for (size_t i = 0; i < a.markers.size(); ++i) {
    EXPECT_EQ(a.markers[i].id, b.markers[i].id);
    EXPECT_EQ(a.markers[i].size, b.markers[i].size);
    EXPECT_EQ(a.markers[i].face, b.markers[i].face);
    ExpectSamePose(a.markers[i].X_OM, b.markers[i].X_OM, tol);
  }
}

inline void ExpectSameTask(const core::TaskSpec& a, const core::TaskSpec& b, double tol) {
  EXPECT_EQ(a.object, b.object);
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (size_t i = 0; i < a.poses.size(); ++i) {
    EXPECT_EQ(a.poses[i].translate, b.poses[i].translate);
    EXPECT_TRUE(a.poses[i].axis.isApprox(b.poses[i].axis, tol));
    EXPECT_EQ(a.poses[i].angle_deg, b.poses[i].angle_deg);
    EXPECT_EQ(a.poses[i].duration, b.poses[i].duration);
  }
  ASSERT_EQ(a.wrenches.size(), b.wrenches.size());
  for (size_t i = 0; i < a.wrenches.size(); ++i) {
    EXPECT_EQ(a.wrenches[i].gravity, b.wrenches[i].gravity);
    EXPECT_EQ(a.wrenches[i].wrench, b.wrenches[i].wrench);
    EXPECT_EQ(a.wrenches[i].frame, b.wrenches[i].frame);
  }
  EXPECT_EQ(a.tolerance.m, b.tolerance.m);
  EXPECT_EQ(a.tolerance.deg, b.tolerance.deg);
}

inline void ExpectSameScenario(const core::Scenario& a, const core::Scenario& b,
                               double tol = 1e-12) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_TRUE(std::filesystem::equivalent(a.workcell, b.workcell))
      << a.workcell << " vs " << b.workcell;
  EXPECT_EQ(a.robot.q0, b.robot.q0);
  EXPECT_EQ(a.robot.hand_q0, b.robot.hand_q0);
  EXPECT_EQ(a.camera.name, b.camera.name);
  EXPECT_EQ(a.camera.width, b.camera.width);
  EXPECT_EQ(a.camera.height, b.camera.height);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) ExpectSameObject(a.objects[i], b.objects[i], tol);
  ASSERT_EQ(a.task.has_value(), b.task.has_value());
  if (a.task) ExpectSameTask(*a.task, *b.task, tol);
  EXPECT_EQ(a.planner.gamma, b.planner.gamma);
  EXPECT_EQ(a.planner.free_joint, b.planner.free_joint);
  EXPECT_EQ(a.planner.free_joint_increment, b.planner.free_joint_increment);
  EXPECT_EQ(a.planner.inflate, b.planner.inflate);
  EXPECT_EQ(a.verify_d_max, b.verify_d_max);
  EXPECT_EQ(a.verify_method, b.verify_method);
  ASSERT_EQ(a.expect.has_value(), b.expect.has_value());
  if (!a.expect) return;
  EXPECT_EQ(a.expect->outcome, b.expect->outcome);
  EXPECT_EQ(a.expect->failed_behaviour, b.expect->failed_behaviour);
  EXPECT_EQ(a.expect->held, b.expect->held);
  EXPECT_EQ(a.expect->grasp_face, b.expect->grasp_face);
  EXPECT_EQ(a.expect->grasp_face_not, b.expect->grasp_face_not);
  EXPECT_EQ(a.expect->max_grasp_com_distance, b.expect->max_grasp_com_distance);
  EXPECT_EQ(a.expect->regrasp, b.expect->regrasp);
  EXPECT_EQ(a.expect->max_final_pose_error_m, b.expect->max_final_pose_error_m);
  EXPECT_EQ(a.expect->max_final_pose_error_deg, b.expect->max_final_pose_error_deg);
}

}  // namespace wg::testing
