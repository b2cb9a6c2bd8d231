// The BarrettHand's tactile pads as the agent and the simulation both see them: palm + three
// fingertips, 24 cells each (96), 12-bit cells at 1/256 N/cm^2 as in libbarrett's TactilePuck, cell
// geometry of RCPRG's barrett_hand_tactile (tactile_geometry.h). Pure data, no MuJoCo: the agent's
// tactile verification computes pad forces and pressure centroids from the same cells the
// simulated sensor fills. Header-only, like barrett_hand.h, so sim and agent use it without
// linking robot.
#pragma once

#include <Eigen/Core>
#include <array>

// The 24 cells of a fingertip pad are in the distal link frame (index = 3 * row + column), those of
// the palm pad in the palm frame (rows y = +15.9, +5.3, -5.3, -15.9 mm with 5, 7, 7, 5 cells, x
// ascending).

namespace wg::robot::tactile {

constexpr int kPads = 4;  // palm, F1, F2, F3
constexpr int kCellsPerPad = 24;
constexpr int kTactileCells = kPads * kCellsPerPad;  // the pad index * 24 + cell
constexpr double kPressureLsb = 1.0 / 256.0;         // [N/cm^2] per 12-bit count
constexpr int kPressureMaxCount = 4095;

struct Cell {
  Eigen::Vector3d center;  // in the pad's link frame [m]
  Eigen::Vector3d normal;  // outward surface normal in the link frame
  double area_cm2;
};

namespace detail {

inline std::array<Cell, kCellsPerPad> MakeFingertipCells() {
  // RCPRG barrett_hand_tactile/src/tactile_geometry.h, mm in the distal (KnuckleThree) frame
  const double row_x[8] = {22.25, 28.25, 34.25, 40.23, 46.19, 51.08, 53.81, 55.42};
  const double row_y[8] = {-9.5, -9.5, -9.41, -9.06, -8.36, -7.19, -5.14, -2.13};
  const double col_z[3] = {5.2, 0.0, -5.2};
  std::array<Cell, kCellsPerPad> cells{};
  for (int r = 0; r < 8; ++r) {
    // the pad wraps round the tip: normals of the curved rows point from the tip's centre of
    // curvature
    Eigen::Vector3d normal(0, -1, 0);
    if (r >= 5) normal = Eigen::Vector3d(row_x[r] - 46.0, row_y[r], 0).normalized();
    for (int c = 0; c < 3; ++c) {
      Cell& cell = cells[3 * r + c];
      cell.center = Eigen::Vector3d(row_x[r], row_y[r], col_z[c]) * 1e-3;
      cell.normal = normal;
      cell.area_cm2 = r < 5 ? 0.55 * 0.47 : 0.30 * 0.47;
    }
  }
  return cells;
}

inline std::array<Cell, kCellsPerPad> MakePalmCells() {
  const double row_y[4] = {15.9, 5.3, -5.3, -15.9};
  const int row_n[4] = {5, 7, 7, 5};
  std::array<Cell, kCellsPerPad> cells{};
  int i = 0;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < row_n[r]; ++k) {
      const double x = (k - (row_n[r] - 1) / 2.0) * 11.0;
      cells[i++] = {Eigen::Vector3d(x, row_y[r], 77.5) * 1e-3, Eigen::Vector3d::UnitZ(),
                    1.0 * 0.97};
    }
  return cells;
}

}  // namespace detail

inline const std::array<Cell, kCellsPerPad>& FingertipCells() {
  static const auto cells = detail::MakeFingertipCells();
  return cells;
}
inline const std::array<Cell, kCellsPerPad>& PalmCells() {
  static const auto cells = detail::MakePalmCells();
  return cells;
}
inline const std::array<Cell, kCellsPerPad>& PadCells(int pad) {
  return pad == 0 ? PalmCells() : FingertipCells();
}

}  // namespace wg::robot::tactile
