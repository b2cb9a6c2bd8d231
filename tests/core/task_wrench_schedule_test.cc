// The schedule of the task's user wrenches in physics: the ramp profile at its corners, the
// windows of two poses with two wrenches each, the dwells of the carry and the arrival times read
// back from a carry of that layout.
#include "core/task_wrench_schedule.h"

#include <gtest/gtest.h>

namespace wg::core {
namespace {

TaskSpec TwoPosesTwoPushes() {
  TaskSpec t;
  t.object = "box";
  t.poses.resize(2);
  TaskWrenchSpec gravity;
  gravity.gravity = true;
  TaskWrenchSpec push, twist;
  push.wrench << 0, 10, 0, 0, 0, 0;
  twist.wrench << 0, 0, 0, 0, 0, 0.5;
  twist.frame = "object";
  t.wrenches = {gravity, push, twist};
  return t;
}

TEST(WrenchProfile, RampsOnHoldsAndRampsOff) {
  EXPECT_DOUBLE_EQ(WrenchProfile(-0.1), 0.0);
  EXPECT_DOUBLE_EQ(WrenchProfile(0.0), 0.0);
  EXPECT_DOUBLE_EQ(WrenchProfile(0.25), 0.5);
  EXPECT_DOUBLE_EQ(WrenchProfile(0.5), 1.0);
  EXPECT_DOUBLE_EQ(WrenchProfile(1.0), 1.0);
  EXPECT_DOUBLE_EQ(WrenchProfile(1.5), 1.0);
  EXPECT_DOUBLE_EQ(WrenchProfile(1.75), 0.5);
  EXPECT_DOUBLE_EQ(WrenchProfile(2.0), 0.0);
  EXPECT_DOUBLE_EQ(WrenchProfile(2.5), 0.0);
  EXPECT_DOUBLE_EQ(kWrenchWindow, 2.0);
}

TEST(WrenchWindows, TwoPosesTwoWrenchesFollowEachOther) {
  const TaskSpec t = TwoPosesTwoPushes();
  EXPECT_EQ(UserWrenchIndices(t), (std::vector<int>{1, 2}));
  EXPECT_DOUBLE_EQ(TaskPoseDwell(t), 4.0);
  const std::vector<WrenchWindow> w = WrenchWindows(t, {3.0, 10.0});
  ASSERT_EQ(w.size(), 4u);
  const int pose[] = {0, 0, 1, 1}, wrench[] = {1, 2, 1, 2};
  const double start[] = {3, 5, 10, 12};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(w[i].pose, pose[i]) << i;
    EXPECT_EQ(w[i].wrench, wrench[i]) << i;
    EXPECT_DOUBLE_EQ(w[i].t_start, start[i]) << i;
    EXPECT_DOUBLE_EQ(w[i].t_end, start[i] + 2.0) << i;
  }
  EXPECT_THROW(WrenchWindows(t, {3.0}), std::invalid_argument);
}

TEST(WrenchWindows, GravityOnlyHasNoWindowsAndNoDwell) {
  TaskSpec t = TwoPosesTwoPushes();
  t.wrenches.resize(1);
  EXPECT_TRUE(UserWrenchIndices(t).empty());
  EXPECT_DOUBLE_EQ(TaskPoseDwell(t), 0.0);
  EXPECT_TRUE(WrenchWindows(t, {1.0, 2.0}).empty());
  const std::vector<TaskWaypoint> s_r = {{Pose::Identity(), 1.5}, {Pose::Identity(), 2.5}};
  const std::vector<TaskWaypoint> same = WithTaskPoseDwells(s_r, TaskPoseDwell(t));
  ASSERT_EQ(same.size(), 2u);
  EXPECT_DOUBLE_EQ(same[1].t, 2.5);
}

TEST(CarryArrivalTimes, ReadsTheTaskPosesBackFromTheDwellLayout) {
  const TaskSpec t = TwoPosesTwoPushes();
  Pose A = Pose::Identity(), B = Pose::Identity();
  A.translation() << 0.6, 0, 0.95;
  B.translation() << 0.6, 0.1, 0.95;
  MoveTaskAction carry;
  carry.s_r = WithTaskPoseDwells({{A, 2.0}, {B, 3.0}}, TaskPoseDwell(t));
  ASSERT_EQ(carry.s_r.size(), 4u);
  EXPECT_TRUE(carry.s_r[1].X_WE.isApprox(A));
  EXPECT_TRUE(carry.s_r[3].X_WE.isApprox(B));
  std::vector<double> t_reached;
  ASSERT_TRUE(CarryArrivalTimes(carry, t, &t_reached).ok);
  // pose 0 after 2 s; pose 1 after the 4 s dwell and its own 3 s
  EXPECT_EQ(t_reached, (std::vector<double>{2.0, 9.0}));

  // a carry that does not dwell where the task needs it is refused, saying why
  MoveTaskAction short_dwell = carry;
  short_dwell.s_r[1].t = 1.0;
  const Status s = CarryArrivalTimes(short_dwell, t, &t_reached);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.reason.find("waypoint 1"), std::string::npos) << s.reason;
  MoveTaskAction moving = carry;
  moving.s_r[3].X_WE = A;
  EXPECT_FALSE(CarryArrivalTimes(moving, t, &t_reached).ok);
  MoveTaskAction no_dwells;
  no_dwells.s_r = {{A, 2.0}, {B, 3.0}};
  EXPECT_FALSE(CarryArrivalTimes(no_dwells, t, &t_reached).ok);
}

TEST(CarryActionIndex, IsTheFirstMoveTaskAfterTheGrasp) {
  Plan p;
  p.actions = {MoveGripperAction{}, MoveJointAction{}, MoveTaskAction{},
               MoveGripperAction{}, GraspAction{},     MoveTaskAction{}};
  EXPECT_EQ(CarryActionIndex(p), 5);
  p.actions.pop_back();
  EXPECT_EQ(CarryActionIndex(p), -1);
}

}  // namespace
}  // namespace wg::core
