#include "sim/tactile.h"

#include <cmath>
#include <string>

#include "sim/mujoco_handle.h"

namespace wg::sim {
TactileSensor::TactileSensor(const mjModel* m) {
  const char* pads[4] = {"palm", "f1", "f2", "f3"};
  for (int p = 0; p < 4; ++p) {
    const std::string body =
        p == 0 ? "hand_palm_link" : std::string("hand_") + pads[p] + "_distal_link";
    body_[p] = RequireId(m, mjOBJ_BODY, body);
    touch_adr_[p] =
        m->sensor_adr[RequireId(m, mjOBJ_SENSOR, std::string("hand_") + pads[p] + "_touch")];
    // the pad's extent is its touch site's box (an axis-aligned box in the body frame)
    const int site = RequireId(m, mjOBJ_SITE, std::string("hand_") + pads[p] + "_pad");
    pad_center_[p] = Eigen::Vector3d(m->site_pos[3 * site], m->site_pos[3 * site + 1],
                                     m->site_pos[3 * site + 2]);
    pad_half_[p] = Eigen::Vector3d(m->site_size[3 * site], m->site_size[3 * site + 1],
                                   m->site_size[3 * site + 2]);
  }
}

TactileReading TactileSensor::Read(const mjModel* m, const mjData* d) const {
  Eigen::Matrix<double, kTactileCells, 1> force = Eigen::Matrix<double, kTactileCells, 1>::Zero();
  TactileReading out;
  out.contact_force.setZero();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    for (int side = 0; side < 2; ++side) {
      const int body = m->geom_bodyid[side == 0 ? c.geom1 : c.geom2];
      int pad = -1;
      for (int p = 0; p < 4; ++p)
        if (body_[p] == body) pad = p;
      if (pad < 0) continue;
      mjtNum f6[6];
      mj_contactForce(m, d, i, f6);
      const double fn = f6[0];
      if (fn <= 0) continue;
      // contact position in the pad body's frame
      const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * body);
      const Eigen::Vector3d p_WB(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
      const Eigen::Vector3d p(c.pos[0], c.pos[1], c.pos[2]);
      const Eigen::Vector3d p_B = R.transpose() * (p - p_WB);
      const auto& cells = pad == 0 ? PalmCells() : FingertipCells();
      // only contacts on the pad count (the same region as the pad's touch sensor)
      if (((p_B - pad_center_[pad]).cwiseAbs() - pad_half_[pad]).maxCoeff() > 0) continue;
      Eigen::Matrix<double, kCellsPerPad, 1> w;
      for (int k = 0; k < kCellsPerPad; ++k) {
        const double dist = (p_B - cells[k].center).norm();
        w(k) = std::exp(-0.5 * dist * dist / (kSpreadSigma * kSpreadSigma));
      }
      if (!(w.sum() > 1e-12)) {
        // far from every cell centre but on the pad: the nearest cell takes it
        w.setZero();
        double best = 1e9;
        for (int k = 0; k < kCellsPerPad; ++k) {
          const double dist = (p_B - cells[k].center).norm();
          if (dist < best) best = dist, w.setZero(), w(k) = 1;
        }
      }
      out.contact_force(pad) += fn;
      force.segment<kCellsPerPad>(pad * kCellsPerPad) += fn * w / w.sum();
    }
  }
  out.saturated_cells = 0;
  for (int i = 0; i < kTactileCells; ++i) {
    const int pad = i / kCellsPerPad;
    const auto& cell = (pad == 0 ? PalmCells() : FingertipCells())[i % kCellsPerPad];
    const double p = force(i) / cell.area_cm2;
    long count = std::lround(p / kPressureLsb);
    if (count > kPressureMaxCount) {
      count = kPressureMaxCount;
      ++out.saturated_cells;
    }
    out.pressure(i) = count * kPressureLsb;
  }
  for (int p = 0; p < 4; ++p) {
    out.pad_force(p) = force.segment<kCellsPerPad>(p * kCellsPerPad).sum();
    out.touch_sensor(p) = d->sensordata[touch_adr_[p]];
  }
  return out;
}

}  // namespace wg::sim
