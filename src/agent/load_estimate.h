// Load-data determination (what KUKA's controller does before it carries an unknown load): the
// mass and centre of mass of what the hand holds, from the wrist wrench the arm estimates from its
// joint torques while it holds still. Pure: no MuJoCo, no knowledge of the object.
//
// Model: the load of mass m with its centre of mass at c_E (in E) pulls on the hand with its weight
// only, so the wrench on E about E's origin is f_E = R_EW m g_W and tau_E = c_E x f_E, with
// g_W = (0, 0, -9.81). The mass follows from the force along gravity, c_E from the moments by
// least squares. From one orientation the component of c_E along gravity cannot be seen (it makes
// no moment). Without a prior the estimate takes the point of the line of action nearest to E's
// origin, which gives the right gravity torque in that orientation and in every orientation turned
// about the vertical, but not once the hand tilts: a tall box held from the top has its centre of
// mass 0.2 m down the line, and turned 90 deg that is a 1.6 Nm moment per kg the impedance never
// sees. With a prior (where the object model puts the centre of mass, e.g. the carried object's
// centre), the unseen component is taken from the prior and the seen ones from the wrench.
// Samples in several orientations determine c_E fully, and the prior is then not used.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/workcell_conventions.h"
#include "core/wrench.h"

namespace wg::agent {

constexpr double kMinLoadMass = 0.02;  // [kg] below this the hand is taken to carry nothing

struct LoadSample {
  Eigen::Matrix3d R_WE = Eigen::Matrix3d::Identity();  // hand orientation
  core::Wrench wrench_E = core::Wrench::Zero();        // on the hand, in E about E's origin
};

struct LoadEstimate {
  bool ok = false;
  double mass = 0;                                  // [kg]
  Eigen::Vector3d com_E = Eigen::Vector3d::Zero();  // [m] centre of mass in E
  // what the model does not explain: RMS of the force across gravity [N] and of the moment [Nm]
  double force_residual = 0, moment_residual = 0;
  int samples = 0;
  int observed_axes = 0;    // 2 from one orientation, 3 from orientations turned apart
  bool prior_used = false;  // the unseen component of com_E came from the prior
  std::string reason;       // why not ok
};

// Estimates the load from samples taken while the hand holds still. Not ok (with a reason) when
// there are no samples or the mass is below min_mass [kg] (nothing carried).
// `com_prior_E`: the expected centre of mass in E, for the components the samples cannot see.
LoadEstimate EstimateLoad(const std::vector<LoadSample>& samples, double min_mass = kMinLoadMass,
                          const std::optional<Eigen::Vector3d>& com_prior_E = std::nullopt);

// How far the load's centre of mass moved in E between two still phases: c0 is the estimate at
// hand orientation R_WE0, with its prior along gravity, c1 the estimate without a prior at R_WE1
// (nothing along the gravity it cannot see). Compared over the directions c1 sees (the plane across
// gravity) when the orientations are within kSamePlane, else over the one axis perpendicular to
// both gravities. c0's prior matters: a tall box held from the top has its centre of mass 0.15 m
// down the line of action, which shows as 0.15 sin(theta) across gravity once the hand has tilted
// by theta, 8 mm at 3 deg. The centre of mass is fixed in the object, so a move of d means the
// object moved in the hand by at least d: pads that measure only pressure miss an object turning
// about the axis through its contacts, the wrist does not.
constexpr double kSamePlane = 10 * 3.14159265358979323846 / 180;  // [rad]
double SeenComShift(const Eigen::Vector3d& c0, const Eigen::Matrix3d& R_WE0,
                    const Eigen::Vector3d& c1, const Eigen::Matrix3d& R_WE1);

// A load hanging free pulls with its weight only: the fit's force residual across gravity [N] and
// moment residual [Nm] are both within max_residual_per_newton of the weight. Not so when
// something else touches the object or the arm (the table under a box not yet lifted clear, an
// arm link resting on the table): the wrench at E then does not come from the load alone.
bool HangsFree(const LoadEstimate& e, double max_residual_per_newton);

// The wrench the load's weight exerts on the hand, in E about E's origin, at orientation R_WE.
core::Wrench LoadWrench(double mass, const Eigen::Vector3d& com_E, const Eigen::Matrix3d& R_WE);

}  // namespace wg::agent
