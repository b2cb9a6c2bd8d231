// The paper's Fig. 5 as a picture: the object with one sphere per grasp at the hand position,
// its size and colour by M / M_best (small blue for weak grasps to large red for the best).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/scenario.h"

namespace wg::render {

// p_OE[i]: the hand position of grasp i in the object frame, M[i] its quality; m_best scales
// them (no positive finite m_best: every sphere is drawn as the weakest). Writes a PNG of
// width x height to `path`; throws std::runtime_error when it cannot render or write.
// Precondition: p_OE.size() == M.size().
void WriteGraspQualityPlot(const core::ObjectSpec& object, const std::vector<Eigen::Vector3d>& p_OE,
                           const std::vector<double>& M, double m_best, int width, int height,
                           const std::string& path);

}  // namespace wg::render
