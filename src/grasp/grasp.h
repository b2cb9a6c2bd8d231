// A grasp of a cuboid object as the grasp generator finds it and the grasp database stores it: the
// paper's quadruple <X_OE, q_gr,pre, q_gr, P> plus the candidate it came from, its contacts and
// its grasp wrench space.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/pose.h"
#include "grasp/contact_model.h"
#include "grasp/wrench_space.h"

namespace wg::grasp {

// The cuboid faces approached, in this order: +x, -x, +y, -y, +z, -z of the object frame.
// Returns "?" for a face outside 0..5.
const char* FaceName(int face);

// One candidate hand pose of the generator (sim/grasp_generator.h enumerates them).
struct GraspCandidate {
  int index = 0;        // position in the generator's deterministic enumeration
  int face = 0;         // 0..5, see FaceName
  double u = 0;         // approach ray origin on the face, along the face's first axis [m]
  double v = 0;         // ... and its second axis [m]
  double roll = 0;      // rotation of the hand about the approach axis [rad]
  int preshape = 0;     // index into the generator's preshapes
  double standoff = 0;  // back-off from the first touch before closing [m]
};

// A grasp found by simulated finger closing.
struct GraspRecord {
  int64_t id = 0;  // database id (1, 2, ... in candidate order); 0 before it is stored
  std::string object;
  GraspCandidate candidate;
  core::Pose X_OE = core::Pose::Identity();         // actual hand pose at the end of closing, in O
  Eigen::Vector4d q_pre = Eigen::Vector4d::Zero();  // preshape: spread, F1, F2, F3 proximal [rad]
  Eigen::Vector4d q_gr = Eigen::Vector4d::Zero();   // configuration at stall, same order
  Eigen::Vector3d q_gr_distal = Eigen::Vector3d::Zero();  // distal joints at stall (breakaway)
  ContactSet contacts;                // in O about the com, exactly what the GWS was built from
  std::vector<std::string> parts;     // per contact: "palm", "f1", "f2" or "f3"
  std::vector<double> normal_forces;  // per contact, at stall [N]
  WrenchSpace gws;                    // planes, force closure, epsilon, volume (L1)
};

}  // namespace wg::grasp
