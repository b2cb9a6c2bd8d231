#pragma once

namespace wg::core {

// The MJCF geom group of contact stand-ins: geoms that give MuJoCo a cheaper shape for the contacts
// of a solid the model also holds, such as the workcell's table top, whose upper face the robot
// touches as a plane (scenes/workcell.xml). MuJoCo draws only groups 0-2 unless told otherwise, the
// planner skips them (it has the solid), and the simulation stops on a contact beyond a stand-in
// plane's size, where the solid ends (sim::StandInContactOutside).
constexpr int kContactStandInGroup = 3;

// Gravity [m/s^2], along -z of the world, as the workcell's MJCF option states it.
constexpr double kGravity = 9.81;

}  // namespace wg::core
