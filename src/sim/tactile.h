// The BarrettHand's tactile pads (palm + three fingertips, 24 cells each = 96; 12-bit cells at
// 1/256 N/cm^2 as in libbarrett's TactilePuck, cell geometry of RCPRG's tactile_geometry.h), and
// how the simulation produces their pressures.
//
// Why not one MuJoCo touch site per cell: contact points are few and sit at geometric features
// (box corners, capsule ends), not at the pressure centre, so 5 x 5 mm sites on a smooth finger
// miss most contacts (a 5.5 x 4.7 mm site at mid-link read 0 N while the link pressed with
// 15 N; one over a capsule end read 50 %). Instead each contact on a pad body is projected
// onto the pad and its normal force is spread over the cells by a Gaussian kernel of width
// kSpreadSigma (the elastomer's spreading), normalised so that the cells of a pad sum exactly to
// the normal force of the contacts that land on it. One MuJoCo touch sensor per pad (a site
// covering the pad) measures the pad total independently, as ground truth for tests.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "robot/tactile_pads.h"

namespace wg::sim {

// The pad layout and the sensor's quantisation are the hand's facts (robot/tactile_pads.h).
using robot::tactile::FingertipCells;
using robot::tactile::kCellsPerPad;
using robot::tactile::kPressureLsb;
using robot::tactile::kPressureMaxCount;
using robot::tactile::kTactileCells;
using robot::tactile::PalmCells;
using TactileCell = robot::tactile::Cell;
constexpr double kSpreadSigma = 0.0025;  // [m]

struct TactileReading {
  Eigen::Matrix<double, kTactileCells, 1> pressure;  // [N/cm^2], 12-bit quantised
  Eigen::Vector4d pad_force;      // [N] sum over each pad of pressure x area (before quantisation)
  Eigen::Vector4d contact_force;  // [N] normal force of the contacts that landed on each pad
  Eigen::Vector4d touch_sensor;   // [N] MuJoCo's touch sensor of each pad (independent)
  int saturated_cells = 0;
};

class TactileSensor {
 public:
  // Looks up the pad bodies and touch sensors by name; throws std::runtime_error when absent.
  explicit TactileSensor(const mjModel* m);
  // Reads the pads from the contacts of `d` (after mj_step / mj_forward).
  TactileReading Read(const mjModel* m, const mjData* d) const;

 private:
  std::array<int, 4> body_{};
  std::array<int, 4> touch_adr_{};
  std::array<Eigen::Vector3d, 4> pad_center_{}, pad_half_{};  // pad box in the pad body's frame
};

}  // namespace wg::sim
