// When the task's user wrenches act on the carried object in the physics, and how the carry
// motion makes room for them: the one place that holds the timing constants and the layout of the
// application windows. The planner sizes the dwells of the carry with it, the episode applies the
// wrenches with it. Pure: no MuJoCo.
//
// At each task pose, once the carry has brought the object there, every user wrench of W (the
// wrenches other than gravity, which the physics has anyway) acts in turn: ramped on linearly over
// kWrenchRampOn, held at full value for kWrenchHold, ramped off over kWrenchRampOff, the next one
// starting where the previous one ended. The carry MoveTask holds the hand still meanwhile: after
// each task-pose waypoint it has a dwell waypoint (the same pose) as long as the windows at that
// pose. A task with gravity only has no windows and no dwells, so its plan is unchanged.
#pragma once

#include <vector>

#include "core/plan.h"
#include "core/scenario.h"
#include "core/status.h"

namespace wg::core {

constexpr double kWrenchRampOn = 0.5;   // [s] from zero to the full wrench
constexpr double kWrenchHold = 1.0;     // [s] at the full wrench
constexpr double kWrenchRampOff = 0.5;  // [s] from the full wrench to zero
constexpr double kWrenchWindow = kWrenchRampOn + kWrenchHold + kWrenchRampOff;

// The fraction of the full wrench at `s` seconds after its window started: 0 before and after the
// window, linear ramps, 1 while held.
double WrenchProfile(double s);

// Indices into task.wrenches of its user wrenches (every entry but gravity), in their order.
std::vector<int> UserWrenchIndices(const TaskSpec& task);

// How long the hand dwells at each task pose: one window per user wrench (0 for gravity only).
double TaskPoseDwell(const TaskSpec& task);

// One application of a user wrench: task pose `pose`, task.wrenches[`wrench`], over [t_start,
// t_end) in the clock of `t_reached`.
struct WrenchWindow {
  int pose = 0;
  int wrench = 0;
  double t_start = 0, t_end = 0;
};

// The windows for task poses reached at t_reached[k] (one time per pose of T): pose by pose, at
// each the user wrenches one after the other from its arrival on.
// Precondition: t_reached.size() == task.poses.size(), else std::invalid_argument.
std::vector<WrenchWindow> WrenchWindows(const TaskSpec& task, const std::vector<double>& t_reached);

// The carry waypoints with a dwell (the same pose, `dwell` seconds) after each task-pose waypoint;
// unchanged when dwell <= 0.
std::vector<TaskWaypoint> WithTaskPoseDwells(const std::vector<TaskWaypoint>& s_r, double dwell);

// The index of the carry in a plan: the first MoveTask after the first Grasp; -1 when there is
// none.
int CarryActionIndex(const Plan& plan);

// When the carry's setpoint reaches each task pose, in seconds from the carry's start (into
// *t_reached): the end of each task-pose waypoint of the layout WithTaskPoseDwells makes for
// `task`. Fails naming what differs when the carry does not have that layout (the number of
// waypoints, a dwell that is not at its task pose or not TaskPoseDwell long).
Status CarryArrivalTimes(const MoveTaskAction& carry, const TaskSpec& task,
                         std::vector<double>* t_reached);

}  // namespace wg::core
