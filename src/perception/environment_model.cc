#include "perception/environment_model.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace wg::perception {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string Fmt(double v, int precision = 1) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(precision);
  s << v;
  return s.str();
}

bool WithinBounds(const core::Pose& a, const core::Pose& b, const FusionConfig& config) {
  const core::PoseError e = core::ComparePoses(a, b);
  return e.position <= config.outlier_position && e.rotation <= config.outlier_rotation_deg * kDeg;
}

// Weighted mean of the poses of `uses` with the given indices.
core::Pose MeanOf(const std::vector<MarkerUse>& uses, const std::vector<int>& indices) {
  std::vector<core::Pose> poses;
  std::vector<double> weights;
  for (int i : indices) {
    poses.push_back(uses[i].X_WO);
    weights.push_back(uses[i].weight);
  }
  return WeightedMeanPose(poses, weights);
}

}  // namespace

double MarkerWeight(double viewing_angle) {
  const double c = std::cos(viewing_angle);
  return c > 0 ? c * c : 0.0;
}

core::Pose WeightedMeanPose(const std::vector<core::Pose>& poses,
                            const std::vector<double>& weights) {
  if (poses.empty() || poses.size() != weights.size())
    throw std::invalid_argument("WeightedMeanPose: need one weight per pose, at least one pose");
  double total = 0;
  for (double w : weights) {
    if (!(w >= 0)) throw std::invalid_argument("WeightedMeanPose: negative weight");
    total += w;
  }
  if (!(total > 0)) throw std::invalid_argument("WeightedMeanPose: weights sum to zero");
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const double w = weights[i] / total;
    p += w * poses[i].translation();
    const Eigen::Quaterniond q(poses[i].linear());
    const Eigen::Vector4d v = q.normalized().coeffs();
    M += w * v * v.transpose();  // q q^T is the same for q and -q: no sign alignment needed
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(M);
  const Eigen::Vector4d v = eig.eigenvectors().col(3);  // eigenvalues ascend: the largest is last
  Eigen::Quaterniond q;
  q.coeffs() = v;
  core::Pose X = core::Pose::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = p;
  return X;
}

const char* ToString(MarkerVerdict verdict) {
  switch (verdict) {
    case MarkerVerdict::kUsed:
      return "used";
    case MarkerVerdict::kGrazing:
      return "grazing";
    case MarkerVerdict::kLowMargin:
      return "low_margin";
    case MarkerVerdict::kHamming:
      return "hamming";
    case MarkerVerdict::kBadFit:
      return "bad_fit";
    case MarkerVerdict::kOutlier:
      return "outlier";
  }
  return "unknown";
}

std::vector<int> ObjectEstimate::UsedIds() const {
  std::vector<int> ids;
  for (const auto& m : markers)
    if (m.verdict == MarkerVerdict::kUsed) ids.push_back(m.id);
  return ids;
}

const ObjectEstimate* EnvironmentModel::Find(const std::string& name) const {
  for (const auto& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

ObjectEstimate LocaliseObject(const core::ObjectSpec& object,
                              const std::vector<MarkerObservation>& observations,
                              const FusionConfig& config) {
  ObjectEstimate est;
  est.name = object.name;

  // per-marker gates: quality of the detection and of the view
  for (const auto& obs : observations) {
    const auto spec = std::find_if(object.markers.begin(), object.markers.end(),
                                   [&](const core::MarkerSpec& m) { return m.id == obs.id; });
    if (spec == object.markers.end()) continue;
    MarkerUse use;
    use.id = obs.id;
    use.viewing_angle = obs.viewing_angle;
    use.X_WO = obs.X_WM * spec->X_OM.inverse();
    use.information = MarkerCornerInformation(obs.X_WM, obs.size, use.X_WO.translation(),
                                              obs.intrinsics, obs.X_WC, config.corner_sigma_px);
    const double angle_deg = obs.viewing_angle / kDeg;
    if (obs.hamming > config.max_hamming) {
      use.verdict = MarkerVerdict::kHamming;
      use.reason =
          std::to_string(obs.hamming) + " corrected bits > " + std::to_string(config.max_hamming);
    } else if (obs.decision_margin < config.min_decision_margin) {
      use.verdict = MarkerVerdict::kLowMargin;
      use.reason =
          "decision margin " + Fmt(obs.decision_margin) + " < " + Fmt(config.min_decision_margin);
    } else if (angle_deg > config.max_viewing_angle_deg) {
      use.verdict = MarkerVerdict::kGrazing;
      use.reason = "viewing angle " + Fmt(angle_deg) + " deg > " +
                   Fmt(config.max_viewing_angle_deg) + " deg";
    } else if (obs.reprojection_error > config.max_reprojection_px) {
      use.verdict = MarkerVerdict::kBadFit;
      use.reason = "corner reprojection error " + Fmt(obs.reprojection_error, 2) + " px > " +
                   Fmt(config.max_reprojection_px, 2) + " px";
    } else {
      use.weight = MarkerWeight(obs.viewing_angle);
      if (use.weight <= 0) {
        use.verdict = MarkerVerdict::kGrazing;
        use.reason = "marker seen edge-on or from behind";
      }
    }
    est.markers.push_back(use);
  }
  std::stable_sort(est.markers.begin(), est.markers.end(),
                   [](const MarkerUse& a, const MarkerUse& b) { return a.id < b.id; });
  std::vector<int> accepted;
  for (int i = 0; i < int(est.markers.size()); ++i)
    if (est.markers[i].verdict == MarkerVerdict::kUsed) accepted.push_back(i);

  if (accepted.empty()) {
    if (est.markers.empty()) {
      est.status = core::Status::Fail("not localised: none of its " +
                                      std::to_string(object.markers.size()) + " markers was seen");
    } else {
      std::string why = "not localised: every seen marker was rejected (";
      for (std::size_t i = 0; i < est.markers.size(); ++i)
        why += (i ? "; " : "") + std::to_string(est.markers[i].id) + ": " + est.markers[i].reason;
      est.status = core::Status::Fail(why + ")");
    }
    return est;
  }

  // consensus: the hypothesis whose agreeing neighbourhood carries the most weight
  std::vector<int> best;
  double best_score = -1, best_own = -1;
  for (int i : accepted) {
    std::vector<int> neighbours;
    double score = 0;
    for (int j : accepted) {
      if (!WithinBounds(est.markers[i].X_WO, est.markers[j].X_WO, config)) continue;
      neighbours.push_back(j);
      score += est.markers[j].weight;
    }
    // ties go to the squarer marker, then to the lower id (accepted is sorted by id)
    if (score > best_score + 1e-12 ||
        (std::abs(score - best_score) <= 1e-12 && est.markers[i].weight > best_own)) {
      best = neighbours;
      best_score = score;
      best_own = est.markers[i].weight;
    }
  }
  const core::Pose consensus = MeanOf(est.markers, best);
  std::vector<int> inliers;
  for (int i : accepted) {
    MarkerUse& use = est.markers[i];
    if (WithinBounds(use.X_WO, consensus, config)) {
      inliers.push_back(i);
      continue;
    }
    const core::PoseError e = core::ComparePoses(use.X_WO, consensus);
    use.verdict = MarkerVerdict::kOutlier;
    use.reason = "disagrees with the consensus by " + Fmt(e.position * 1000) + " mm / " +
                 Fmt(e.rotation / kDeg) + " deg (limits " + Fmt(config.outlier_position * 1000) +
                 " mm / " + Fmt(config.outlier_rotation_deg) + " deg)";
    use.weight = 0;
  }
  // the consensus mean lies among its own members, so at least one stays; guard anyway
  if (inliers.empty()) inliers = best;
  for (int i : inliers) {
    est.markers[i].verdict = MarkerVerdict::kUsed;
    est.markers[i].reason.clear();
    if (est.markers[i].weight <= 0)
      est.markers[i].weight = MarkerWeight(est.markers[i].viewing_angle);
  }
  est.X_WO = MeanOf(est.markers, inliers);
  for (int i : inliers) est.information += est.markers[i].information;
  est.status = core::Status::Ok();
  return est;
}

EnvironmentModel EstimateEnvironment(const std::vector<core::ObjectSpec>& objects,
                                     const std::vector<MarkerObservation>& observations,
                                     const FusionConfig& config) {
  EnvironmentModel model;
  for (const auto& o : objects) model.objects.push_back(LocaliseObject(o, observations, config));
  return model;
}

}  // namespace wg::perception
