#include "planning/task_path_search.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

namespace wg::planning {
namespace {

constexpr double kUnreached = std::numeric_limits<double>::infinity();

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

enum class Validity { kUnchecked, kFree, kColliding };

struct Node {
  core::Vector7 q;
  double ik_cost = 0;
  int bucket = 0;            // index of the free joint's grid value nearest q(free joint)
  double cost = kUnreached;  // of the cheapest path from the start found so far
  int parent = -1;           // its node in the previous layer
  Validity validity = Validity::kUnchecked;
};

// The configurations of one sample, indexed by free-joint bucket.
struct Layer {
  std::vector<Node> nodes;
  std::vector<std::vector<int>> by_bucket;
};

class Search {
 public:
  Search(const LwrIk& ik, const core::Vector7& v_max, const TaskPathSamples& samples,
         const ConfigurationCheck& check, const TaskPathOptions& options)
      : ik_(ik), v_max_(v_max), samples_(samples), check_(check), options_(options) {
    const int f = ik.options().free_joint;
    lower_ = ik.lower()(f);
    buckets_ =
        static_cast<int>(std::floor((ik.upper()(f) - lower_) / options.search_free_step)) + 1;
    // q(f) is a joint too, so one jump moves it by at most this many buckets (+1: the start's
    // value lies between grid values)
    window_ = static_cast<int>(std::ceil(options.max_joint_jump / options.search_free_step)) + 1;
  }

  void AddStart(const core::Vector7& q_start) {
    Layer layer = EmptyLayer();
    Node start;
    start.q = q_start;
    start.bucket = Bucket(q_start);
    start.cost = 0;
    start.validity = Validity::kFree;
    Add(std::move(start), &layer);
    layers_.push_back(std::move(layer));
  }

  // Every IK solution of sample j on the free joint's grid.
  void AddSample(const core::Pose& X_BF) {
    Layer layer = EmptyLayer();
    std::vector<IkSolution> solutions;
    for (int b = 0; b < buckets_; ++b) {
      solutions.clear();
      ik_.SolveInto(X_BF, lower_ + b * options_.search_free_step, &solutions);
      for (const IkSolution& s : solutions) {
        if (!ClearOfLimits(ik_, s.q, options_.limit_margin)) continue;
        Node n;
        n.q = s.q;
        n.ik_cost = s.cost;
        n.bucket = b;
        Add(std::move(n), &layer);
      }
    }
    layers_.push_back(std::move(layer));
  }

  // The cheapest costs of layers from..end; returns the first layer that nothing reaches, or -1.
  int Relax(int from) {
    for (int l = from; l < static_cast<int>(layers_.size()); ++l)
      if (!RelaxLayer(l)) return l;
    return -1;
  }

  // The cheapest path to the last layer (node index per layer, the start's included).
  std::vector<int> CheapestPath() const {
    const Layer& last = layers_.back();
    int best = -1;
    for (int i = 0; i < static_cast<int>(last.nodes.size()); ++i)
      if (last.nodes[i].cost < kUnreached &&
          (best < 0 || last.nodes[i].cost < last.nodes[best].cost))
        best = i;
    std::vector<int> path(layers_.size(), -1);
    for (int l = static_cast<int>(layers_.size()) - 1; l >= 0; --l) {
      path[l] = best;
      best = layers_[l].nodes[best].parent;
    }
    return path;
  }

  // The first layer where the path collides, or -1; *why is the collision.
  int FirstCollision(const std::vector<int>& path, std::string* why) {
    for (int l = 1; l < static_cast<int>(layers_.size()); ++l)
      if (!IsFree(layers_[l].nodes[path[l]], why)) return l;
    return -1;
  }

  // Checks every reached configuration of layer l (the colliding ones stop counting).
  void CheckReached(int l, std::string* why) {
    for (Node& n : layers_[l].nodes)
      if (n.cost < kUnreached) IsFree(n, why);
  }

  const core::Vector7& Q(int l, int i) const { return layers_[l].nodes[i].q; }
  bool Empty(int l) const { return layers_[l].nodes.empty(); }
  double check_seconds() const { return check_seconds_; }

 private:
  Layer EmptyLayer() const {
    Layer layer;
    layer.by_bucket.resize(buckets_);
    return layer;
  }
  int Bucket(const core::Vector7& q) const {
    const int b = static_cast<int>(
        std::lround((q(ik_.options().free_joint) - lower_) / options_.search_free_step));
    return std::clamp(b, 0, buckets_ - 1);
  }
  static void Add(Node n, Layer* layer) {
    layer->by_bucket[n.bucket].push_back(static_cast<int>(layer->nodes.size()));
    layer->nodes.push_back(std::move(n));
  }

  bool IsFree(Node& n, std::string* why) {
    if (n.validity == Validity::kUnchecked) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::string reason = check_(n.q);
      check_seconds_ += Seconds(t0);
      n.validity = reason.empty() ? Validity::kFree : Validity::kColliding;
      if (!reason.empty()) *why = reason;
    }
    return n.validity != Validity::kColliding;
  }

  bool RelaxLayer(int l) {
    const Layer& prev = layers_[l - 1];
    const double dt = samples_.dt[l - 1];
    bool reached = false;
    for (Node& n : layers_[l].nodes) {
      n.cost = kUnreached;
      n.parent = -1;
      if (n.validity == Validity::kColliding) continue;
      const int lo = std::max(0, n.bucket - window_),
                hi = std::min(buckets_ - 1, n.bucket + window_);
      for (int b = lo; b <= hi; ++b) {
        for (int i : prev.by_bucket[b]) {
          const Node& p = prev.nodes[i];
          if (!(p.cost < kUnreached) || p.validity == Validity::kColliding) continue;
          const core::Vector7 dq = n.q - p.q;
          if (dq.cwiseAbs().maxCoeff() > options_.max_joint_jump ||
              JointSpeedRatio(dq, dt, v_max_) > options_.joint_velocity_fraction)
            continue;
          const double c = p.cost + dq.squaredNorm() + options_.search_ik_cost_weight * n.ik_cost;
          if (c < n.cost) n.cost = c, n.parent = i;
        }
      }
      reached = reached || n.parent >= 0;
    }
    return reached;
  }

  const LwrIk& ik_;
  const core::Vector7 v_max_;
  const TaskPathSamples& samples_;
  const ConfigurationCheck& check_;
  const TaskPathOptions& options_;
  double lower_ = 0;
  int buckets_ = 1, window_ = 1;
  std::vector<Layer> layers_;  // the start, then one per sample
  double check_seconds_ = 0;
};

}  // namespace

TaskPathResult SearchTaskPath(const LwrIk& ik, const core::Pose& X_WB, const core::Vector7& v_max,
                              const core::Vector7& q_start, const TaskPathSamples& samples,
                              const ConfigurationCheck& check, const TaskPathOptions& options) {
  TaskPathResult out;
  out.searched = true;
  out.q_end = q_start;
  const auto t0 = std::chrono::steady_clock::now();
  Search search(ik, v_max, samples, check, options);
  search.AddStart(q_start);
  for (const core::Pose& X : samples.X_WE)
    search.AddSample(ik.FlangeTarget(X_WB.inverse() * X, IkFrame::kHand));
  out.samples = static_cast<int>(samples.X_WE.size());
  std::string collision;
  char buf[160];
  int from = 1;
  for (int repair = 0;; ++repair) {
    const int stuck = search.Relax(from);
    if (stuck >= 0 && search.Empty(stuck)) {
      out.no_solution_at_a_sample = true;
      out.status =
          core::Status::Fail(SampleName(samples, stuck - 1) +
                             ": no IK solution within the joint limits (less their margin) "
                             "at any free-joint value (the pose is out of the arm's reach)");
      break;
    }
    if (stuck >= 0) {
      std::snprintf(buf, sizeof(buf),
                    ": no IK solution on any free-joint value or branch continues the path within "
                    "%.3f rad",
                    options.max_joint_jump);
      std::string reason = SampleName(samples, stuck - 1) + buf;
      if (!collision.empty())
        reason += " once colliding configurations are left out (last: " + collision + ")";
      out.status = core::Status::Fail(reason);
      break;
    }
    const std::vector<int> path = search.CheapestPath();
    const int hit = search.FirstCollision(path, &collision);
    if (hit < 0) {
      for (int l = 1; l < static_cast<int>(path.size()); ++l) {
        out.q.push_back(search.Q(l, path[l]));
        if (IsLastOfItsSegment(samples, l - 1))
          out.s_r.push_back({samples.X_WE[l - 1], 0, search.Q(l, path[l])});
      }
      out.q.insert(out.q.begin(), q_start);
      out.q_end = out.q.back();
      out.status = core::Status::Ok();
      break;
    }
    if (repair == options.search_max_repairs) {
      out.status =
          core::Status::Fail(SampleName(samples, hit - 1) +
                             ": every path the search found collides (last: " + collision + ")");
      break;
    }
    search.CheckReached(hit, &collision);
    from = hit;
  }
  out.check_seconds = search.check_seconds();
  out.ik_seconds = Seconds(t0) - out.check_seconds;
  return out;
}

}  // namespace wg::planning
