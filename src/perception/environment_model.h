// The environment model behaviour B_env: object poses from the markers the camera sees (the
// paper's section IV-A). A pure function of the scenario's marker sets <mi, X_OM> and one list of
// marker observations <mi, X_WM>: no MuJoCo, no state, no stale poses.
#pragma once

#include <string>
#include <vector>

#include "core/pose.h"
#include "core/scenario.h"
#include "core/status.h"
#include "perception/marker_pose.h"
#include "perception/pose_information.h"

namespace wg::perception {

// Acceptance and fusion settings. Defaults: the outlier bounds of the paper's code (0.04 m /
// 15 deg); the grazing limit where libapriltag's pose error on our renders leaves the millimetre
// range (AprilTag pose error measured here: 0.1-2 mm within ~35 deg, 15-22 mm at 76-82 deg).
struct FusionConfig {
  double max_viewing_angle_deg = 65;  // markers seen more obliquely are rejected ("grazing")
  double min_decision_margin = 20;    // lower margins are rejected (libapriltag's units)
  int max_hamming = 0;                // corrected bits accepted
  double max_reprojection_px = 2.0;  // a worse corner fit means a bad quad or the wrong pose branch
  double outlier_position = 0.04;    // [m] from the consensus pose
  double outlier_rotation_deg = 15;  // [deg] from the consensus pose
  // Noise of a detected corner [px] on our renders, for the pose's information
  // (pose_information.h): calibrated on perception_bench's localisation sweep, where it makes the
  // mean normalised squared error of the single-image poses 6, as for a 6-D Gaussian.
  double corner_sigma_px = 0.25;
};

// Weight of a marker in the fusion, from its viewing angle theta [rad]: cos^2(theta). The tag's
// image area shrinks with cos(theta), and the depth/tilt error of a planar pose grows as the tag
// turns away, so squarely facing markers dominate; 0 at and beyond edge-on.
double MarkerWeight(double viewing_angle);

// Weighted mean of poses: positions by the weighted arithmetic mean, rotations by the weighted
// quaternion average of Markley et al. (2007): the unit eigenvector of sum_i w_i q_i q_i^T with the
// largest eigenvalue, which is invariant to the sign of each q_i and equals the rotation
// minimising the weighted sum of squared chordal distances of the quaternions.
// Preconditions: poses non-empty, weights of the same size, each >= 0 and their sum > 0
// (violations throw std::invalid_argument).
core::Pose WeightedMeanPose(const std::vector<core::Pose>& poses,
                            const std::vector<double>& weights);

// Why a marker of an object did or did not take part in its pose.
enum class MarkerVerdict { kUsed, kGrazing, kLowMargin, kHamming, kBadFit, kOutlier };
const char* ToString(MarkerVerdict verdict);

struct MarkerUse {
  int id = -1;
  MarkerVerdict verdict = MarkerVerdict::kUsed;
  std::string reason;        // human-readable, with the measured value and the limit
  double weight = 0;         // fusion weight (0 when not used)
  double viewing_angle = 0;  // [rad]
  core::Pose X_WO = core::Pose::Identity();  // this marker's object-pose estimate X_WM X_OM^-1
  PoseInformation information = PoseInformation::Zero();  // of X_WO from this marker's corners
};

// One object of the environment model. X_WO is meaningful only when status.ok; when not, the
// status reason says why (no marker of the object seen, all seen ones rejected, ...).
struct ObjectEstimate {
  std::string name;
  core::Status status;
  core::Pose X_WO = core::Pose::Identity();
  std::vector<MarkerUse> markers;  // every observation of one of the object's markers, by id
  // What the used markers' corners say about X_WO (the sum of their informations): large across
  // a tag's line of sight, small along it when one tag is seen. Zero when not localised.
  PoseInformation information = PoseInformation::Zero();

  bool localised() const { return status.ok; }
  std::vector<int> UsedIds() const;
};

struct EnvironmentModel {
  std::vector<ObjectEstimate> objects;  // in the scenario's order
  // nullptr when the name is not an object of the model
  const ObjectEstimate* Find(const std::string& name) const;
};

// Fuses the observations of one object's markers. Observations of ids that are not in the object's
// marker set are ignored. Consensus: every accepted marker's X_WO is a hypothesis; the hypothesis
// whose neighbours within the outlier bounds carry the largest total weight wins, the weighted
// mean of that neighbourhood is the consensus pose, and every accepted marker farther than the
// bounds from the consensus is an outlier; the pose is the weighted mean of the rest.
ObjectEstimate LocaliseObject(const core::ObjectSpec& object,
                              const std::vector<MarkerObservation>& observations,
                              const FusionConfig& config = {});

// B_env: LocaliseObject for every object of the scenario.
EnvironmentModel EstimateEnvironment(const std::vector<core::ObjectSpec>& objects,
                                     const std::vector<MarkerObservation>& observations,
                                     const FusionConfig& config = {});

}  // namespace wg::perception
