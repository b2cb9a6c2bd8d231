#include "planning/task_path.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/interpolation.h"
#include "core/plan.h"
#include "planning/task_path_search.h"

namespace wg::planning {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

std::optional<IkSolution> SolveAcrossFreeJoint(const LwrIk& ik, const core::Pose& X_WB,
                                               const core::Pose& X_from, const core::Pose& X_to,
                                               const core::Vector7& q_from,
                                               const TaskPathOptions& options,
                                               std::vector<core::Vector7>* q_between) {
  // Before a path is called discontinuous: every free-joint value the arm can reach within one
  // jump (not only the nearest few increments), and, should the closest solution still be too far,
  // the sample split into finer steps so the free joint can follow a fast-turning branch.
  const int wide =
      static_cast<int>(std::ceil(options.max_joint_jump / ik.options().free_increment));
  std::optional<IkSolution> s =
      SolveNear(ik, X_WB, X_to, q_from, options.max_joint_jump, wide, options.limit_margin);
  if (s) return s;
  std::vector<core::Vector7> path;
  core::Vector7 q = q_from;
  for (int i = 1; i <= options.split_steps; ++i) {
    const double u = static_cast<double>(i) / options.split_steps;
    s = SolveNear(ik, X_WB, core::InterpolatePose(X_from, X_to, u, options.pivot_E), q,
                  options.max_joint_jump, wide, options.limit_margin);
    if (!s) return std::nullopt;
    q = s->q;
    if (i < options.split_steps) path.push_back(q);
  }
  q_between->insert(q_between->end(), path.begin(), path.end());
  return s;
}

std::optional<IkSolution> SolveNear(const LwrIk& ik, const core::Pose& X_WB, const core::Pose& X_WE,
                                    const core::Vector7& q_prev, double max_jump,
                                    int free_neighbours, double limit_margin) {
  const core::Pose X_BF = ik.FlangeTarget(X_WB.inverse() * X_WE, IkFrame::kHand);
  const int f = ik.options().free_joint;
  const double inc = ik.options().free_increment;
  std::vector<IkSolution> solutions;
  solutions.reserve(LwrIk::kMaxSolutionsPerSample * (2 * free_neighbours + 1));
  // the previous value first: keeping q3 where it was is what the arm would do
  for (int k = 0; k <= free_neighbours; ++k) {
    for (int sign : {1, -1}) {
      if (k == 0 && sign < 0) continue;
      const double value = q_prev(f) + sign * k * inc;
      if (value < ik.lower()(f) || value > ik.upper()(f)) continue;
      ik.SolveInto(X_BF, value, &solutions);
    }
  }
  solutions.erase(
      std::remove_if(solutions.begin(), solutions.end(),
                     [&](const IkSolution& s) { return !ClearOfLimits(ik, s.q, limit_margin); }),
      solutions.end());
  return SelectClosest(solutions, q_prev, max_jump);
}

bool ClearOfLimits(const LwrIk& ik, const core::Vector7& q, double margin) {
  return ((q - ik.lower()).array() >= margin).all() && ((ik.upper() - q).array() >= margin).all();
}

TaskPathSamples SampleTaskPath(const core::Pose& X_WE_start,
                               const std::vector<core::Pose>& X_WE_targets,
                               const std::vector<double>& durations,
                               const TaskPathOptions& options) {
  TaskPathSamples out;
  core::Pose X_prev = X_WE_start;
  for (std::size_t k = 0; k < X_WE_targets.size(); ++k) {
    const core::Pose& X_next = X_WE_targets[k];
    const core::PoseError d = core::ComparePoses(X_prev, X_next);
    const int n =
        std::max(1, static_cast<int>(std::ceil(std::max(d.position / options.position_step,
                                                        d.rotation / options.rotation_step))));
    double t =
        std::max(d.position / options.max_linear_speed, d.rotation / options.max_angular_speed);
    if (k < durations.size() && durations[k] > 0) t = durations[k];
    t = std::max(t, core::kMinSegmentDuration);
    out.segments.push_back({static_cast<int>(out.X_WE.size()), n, t});
    for (int i = 1; i <= n; ++i) {
      out.X_WE.push_back(
          core::InterpolatePose(X_prev, X_next, static_cast<double>(i) / n, options.pivot_E));
      out.dt.push_back(t / n);
    }
    X_prev = X_next;
  }
  return out;
}

std::string SampleName(const TaskPathSamples& samples, int j) {
  std::size_t k = 0;
  while (k + 1 < samples.segments.size() && samples.segments[k + 1].first <= j) ++k;
  const TaskPathSamples::Segment& seg = samples.segments[k];
  char buf[64];
  std::snprintf(buf, sizeof(buf), "segment %zu, sample %d/%d", k, j - seg.first + 1, seg.n);
  return buf;
}

bool IsLastOfItsSegment(const TaskPathSamples& samples, int j) {
  for (const TaskPathSamples::Segment& seg : samples.segments)
    if (j == seg.first + seg.n - 1) return true;
  return false;
}

double JointSpeedRatio(const core::Vector7& dq, double dt, const core::Vector7& v_max) {
  return (dq.cwiseAbs() / dt).cwiseQuotient(v_max).maxCoeff();
}

namespace {

// The greedy walk (see task_path.h); fails naming the first sample it cannot pass.
TaskPathResult WalkTaskPath(const LwrIk& ik, const core::Pose& X_WB, const core::Vector7& v_max,
                            const core::Vector7& q_start, const core::Pose& X_WE_start,
                            const TaskPathSamples& samples, const ConfigurationCheck& check,
                            const TaskPathOptions& options) {
  TaskPathResult out;
  out.q.push_back(q_start);
  core::Vector7 q_prev = q_start;
  core::Pose X_prev = X_WE_start;
  char buf[128];
  auto finish = [&](core::Status status) {
    out.status = std::move(status);
    out.q_end = q_prev;
    return out;
  };
  {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string why = check(q_start);
    out.check_seconds += Seconds(t0);
    if (!why.empty()) return finish(core::Status::Fail("start configuration: " + why));
  }
  for (int j = 0; j < static_cast<int>(samples.X_WE.size()); ++j) {
    const core::Pose& X = samples.X_WE[j];
    const auto t0 = std::chrono::steady_clock::now();
    std::optional<IkSolution> s = SolveNear(ik, X_WB, X, q_prev, options.max_joint_jump,
                                            options.free_neighbours, options.limit_margin);
    if (!s) s = SolveAcrossFreeJoint(ik, X_WB, X_prev, X, q_prev, options, &out.q);
    out.ik_seconds += Seconds(t0);
    ++out.samples;
    if (!s) {
      std::snprintf(buf, sizeof(buf),
                    ": no IK solution within %.3f rad of the previous configuration",
                    options.max_joint_jump);
      return finish(core::Status::Fail(SampleName(samples, j) + buf));
    }
    const double ratio = JointSpeedRatio(s->q - q_prev, samples.dt[j], v_max);
    if (ratio > options.joint_velocity_fraction) {
      std::snprintf(buf, sizeof(buf), ": joint speed %.0f %% of the limit (max %.0f %%)",
                    100 * ratio, 100 * options.joint_velocity_fraction);
      return finish(core::Status::Fail(SampleName(samples, j) + buf));
    }
    const auto t1 = std::chrono::steady_clock::now();
    const std::string why = check(s->q);
    out.check_seconds += Seconds(t1);
    if (!why.empty()) return finish(core::Status::Fail(SampleName(samples, j) + ": " + why));
    q_prev = s->q;
    X_prev = X;
    out.q.push_back(q_prev);
    if (IsLastOfItsSegment(samples, j)) out.s_r.push_back({X, 0, q_prev});
  }
  return finish(core::Status::Ok());
}

}  // namespace

TaskPathResult CheckTaskPath(const LwrIk& ik, const core::Pose& X_WB, const core::Vector7& v_max,
                             const core::Vector7& q_start, const core::Pose& X_WE_start,
                             const std::vector<core::Pose>& X_WE_targets,
                             const std::vector<double>& durations, const ConfigurationCheck& check,
                             const TaskPathOptions& options) {
  const TaskPathSamples samples = SampleTaskPath(X_WE_start, X_WE_targets, durations, options);
  TaskPathResult out = WalkTaskPath(ik, X_WB, v_max, q_start, X_WE_start, samples, check, options);
  if (!out.status.ok && out.samples > 0 && options.search_on_failure) {
    TaskPathResult searched = SearchTaskPath(ik, X_WB, v_max, q_start, samples, check, options);
    searched.ik_seconds += out.ik_seconds;
    searched.check_seconds += out.check_seconds;
    out = std::move(searched);
  }
  if (!out.status.ok) out.s_r.clear();
  // the waypoints are the targets themselves (the last sample of a segment is its target)
  for (std::size_t k = 0; k < out.s_r.size(); ++k) {
    out.s_r[k].X_WE = X_WE_targets[k];
    out.s_r[k].t = samples.segments[k].t;
  }
  return out;
}

}  // namespace wg::planning
