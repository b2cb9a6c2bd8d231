#include "planning/reach.h"

#include <string>

namespace wg::planning {

double WristDistanceFromShoulder(const LwrIk& ik, const core::Pose& X_BE) {
  const core::Pose X_BF = ik.FlangeTarget(X_BE, IkFrame::kHand);
  const Eigen::Vector3d p_BW = X_BF.translation() - ik.d_wf() * X_BF.linear().col(2);
  return (p_BW - Eigen::Vector3d(0, 0, ik.d_bs())).norm();
}

core::Status WithinReach(const LwrIk& ik, const core::Pose& X_BE) {
  const double reach = WristDistanceFromShoulder(ik, X_BE);
  if (reach > ik.d_se() + ik.d_ew())
    return core::Status::Fail("out of reach: wrist " + std::to_string(reach) +
                              " m from the shoulder");
  return core::Status::Ok();
}

}  // namespace wg::planning
