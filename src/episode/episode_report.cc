#include "episode/episode_report.h"

#include <algorithm>
#include <cmath>

#include "grasp/task_selection.h"

namespace wg::episode {
namespace {

using nlohmann::json;

json PoseJson(const core::Pose& X) {
  const core::Vector7 v = core::Vector7FromPose(X);
  return {{"xyz", {v(0), v(1), v(2)}}, {"quat_wxyz", {v(3), v(4), v(5), v(6)}}};
}
json ErrorJson(const core::PoseError& e) {
  return {{"m", e.position}, {"deg", e.rotation * 180 / M_PI}};
}
json ErrorJson(const core::Pose& a, const core::Pose& b) {
  return ErrorJson(core::ComparePoses(a, b));
}

void AddOutcome(const EpisodeOutcome& o, json& r) {
  r["outcome"] = o.success ? "success" : "failure";
  if (o.failed_behaviour.empty()) return;
  r["failed_behaviour"] = o.failed_behaviour;
  r["reason"] = o.reason;
  if (o.failure_time) r["failure_time"] = *o.failure_time;
}

void AddBehaviours(const EpisodeResult& e, json& r) {
  json seq = json::array(), timings = json::object();
  for (size_t i = 0; i < e.history.size(); ++i) {
    const agent::BehaviourRecord& b = e.history[i];
    const double with_physics =
        i < e.timings.behaviour_wall_seconds.size() ? e.timings.behaviour_wall_seconds[i] : 0.0;
    // wall_seconds: the behaviour's own computation; wall_seconds_with_physics: the real time it
    // took, physics and rendering of its steps included
    seq.push_back({{"behaviour", agent::BehaviourName(b.behaviour)},
                   {"t_start", b.t_start},
                   {"t_end", b.t_end},
                   {"status", b.StatusName()},
                   {"reason", b.reason()},
                   {"wall_seconds", b.wall_seconds},
                   {"wall_seconds_with_physics", with_physics}});
    timings[agent::BehaviourName(b.behaviour)] = b.wall_seconds;
  }
  r["behaviours"] = seq;
  r["timings"] = {{"behaviours_wall_seconds", timings},
                  {"total_wall_seconds", e.timings.total_wall_seconds},
                  {"simulated_seconds", e.timings.simulated_seconds},
                  {"physics_real_time_factor", e.timings.physics_real_time_factor}};
}

// perception: estimated vs true, at the last B_env
json PerceptionJson(const EpisodeResult& e) {
  json perception = json::array();
  for (const auto& ob : e.memory.environment.objects) {
    json j = {{"object", ob.name}, {"localised", ob.localised()}, {"markers_used", ob.UsedIds()}};
    if (ob.localised()) {
      j["estimated"] = PoseJson(ob.X_WO);
      j["true"] = PoseJson(e.X_WO_perceived.at(ob.name));
      j["error"] = ErrorJson(ob.X_WO, e.X_WO_perceived.at(ob.name));
    } else {
      j["reason"] = ob.status.reason;
    }
    perception.push_back(j);
  }
  return perception;
}

double StoredNormalForce(const grasp::GraspRecord& g) {
  double sum = 0;
  for (double f : g.normal_forces) sum += f;
  return sum;
}

json TrialJson(const agent::TrialVerdict& v);

json ChosenTrialJson(const agent::Memory& m) {
  for (const auto& [i, v] : m.trials)
    if (i == m.chosen) return TrialJson(v);
  return nullptr;  // not trialled (trials off)
}

json ChosenGraspJson(const agent::Memory& m) {
  const grasp::GraspRecord& g = m.G[m.chosen];
  const planning::GraspOutcome& out = m.planning.outcomes[m.planning.best];
  // the grasp's centre: the mean of its contact points, and its distance from the centre of mass
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& ct : g.contacts.contacts) centre += ct.p;
  if (!g.contacts.contacts.empty()) centre /= double(g.contacts.contacts.size());
  return {{"id", g.id},
          {"M", m.M[m.chosen]},
          {"ik_cost", out.ik_cost},
          {"face", grasp::FaceName(g.candidate.face)},
          {"approach_z_O", {g.X_OE.linear()(0, 2), g.X_OE.linear()(1, 2), g.X_OE.linear()(2, 2)}},
          {"X_OE", PoseJson(g.X_OE)},
          {"contact_centre_O", {centre.x(), centre.y(), centre.z()}},
          {"com_distance", centre.norm()},
          {"force_closure", g.gws.force_closure},
          // the GWS's predicted margin: WQ of the weakest task wrench per newton of squeeze (the
          // L1 GWS bounds the sum of normal forces to 1 N) times the stored squeeze
          {"stored_normal_force_N", StoredNormalForce(g)},
          {"k_predicted", m.M[m.chosen] * StoredNormalForce(g)},
          {"trial", ChosenTrialJson(m)}};
}

json TrialJson(const agent::TrialVerdict& v) {
  return {{"passed", v.passed},
          {"held_task", v.held_task},
          {"k_star", v.k_star},
          {"safety_factor", v.safety_factor},
          {"drift", {{"m", v.drift_m}, {"deg", v.drift_deg}}},
          {"within_tolerance", v.within_tolerance},
          {"normal_force_N", v.normal_force},
          {"contacts", v.contacts},
          {"closed_vs_stored", {{"m", v.closed_offset_m}, {"deg", v.closed_offset_deg}}},
          {"simulated_seconds", v.simulated_seconds},
          {"wall_seconds", v.wall_seconds},
          {"reason", v.reason}};
}

json TrialsJson(const agent::Memory& m) {
  json trials = json::array();
  for (const auto& [i, v] : m.trials) {
    json t = TrialJson(v);
    t["grasp_id"] = m.G[i].id;
    t["M"] = m.M[i];
    trials.push_back(t);
  }
  return trials;
}

json PlanningJson(const agent::Memory& m) {
  json outcomes = json::array();
  for (const auto& out : m.planning_outcomes)
    outcomes.push_back({{"grasp_id", out.grasp_id},
                        {"M", out.M},
                        {"planned", out.planned},
                        {"ok", out.status.ok},
                        {"ik_cost", out.ik_cost},
                        {"failed_step", planning::StepName(out.failed_step)},
                        {"reason", out.status.reason}});
  std::vector<int> fallback_ids;
  for (int i : m.fallback_tried) fallback_ids.push_back(m.G[i].id);
  return {{"outcomes", outcomes},
          {"G_best_planned",
           m.fallback_tried.empty() || m.chosen < 0 ||
               std::find(m.G_best.begin(), m.G_best.end(), m.chosen) != m.G_best.end()},
          {"fallback_grasp_ids", fallback_ids}};
}

json PlanJson(const core::Plan& P) {
  json actions = json::array();
  for (const auto& a : P.actions) actions.push_back(core::ActionName(a));
  return {{"actions", actions}, {"document", json::parse(core::PlanToJson(P))}};
}

json PadJson(const agent::PadSummary& p) {
  json v = {{"force_N", p.force}, {"contact", p.contact}};
  if (p.force > 0)
    v["centroid_mm"] =
        std::vector<double>{p.centroid.x() * 1e3, p.centroid.y() * 1e3, p.centroid.z() * 1e3};
  return v;
}

json VerificationJson(const agent::Memory& m, const core::Scenario& s) {
  json v = {{"alpha", std::vector<double>(m.alpha->data(), m.alpha->data() + m.alpha->size())},
            {"alpha_time", m.alpha_time},
            {"method", s.verify_method},
            {"d_max", s.verify_d_max}};
  if (m.beta) v["beta"] = std::vector<double>(m.beta->data(), m.beta->data() + m.beta->size());
  if (const auto& r = m.verification) {
    v["distance"] = r->distance;
    v["passed"] = r->held;
    v["reason"] = r->reason;
    v["decided_by"] = m.verified_by_wrist ? "wrist" : "pads";
    json pads = json::array();
    for (int p = 0; p < int(r->pads.size()); ++p) {
      pads.push_back({{"pad", agent::PadName(p)},
                      {"alpha", PadJson(r->pads[p].alpha)},
                      {"beta", PadJson(r->pads[p].beta)},
                      {"centroid_shift_mm", r->pads[p].shift * 1e3}});
    }
    v["pads"] = pads;
  }
  return v;
}

// each window of the task's user wrenches: where and when it acted, and what it did to the grasp
json AppliedWrenchesJson(const std::vector<AppliedWrench>& wrenches) {
  json out = json::array();
  for (const AppliedWrench& a : wrenches) {
    out.push_back({{"pose", a.window.pose},
                   {"wrench", a.window.wrench},
                   {"force", {a.w(0), a.w(1), a.w(2)}},
                   {"torque", {a.w(3), a.w(4), a.w(5)}},
                   {"frame", a.frame},
                   {"t_start", a.window.t_start},
                   {"t_end", a.window.t_end},
                   {"started", a.started},
                   {"completed", a.completed},
                   {"drift", {{"m", a.drift_m}, {"deg", a.drift_deg}}},
                   {"peak_force", a.peak_force},
                   {"peak_torque", a.peak_torque}});
    if (a.t_released) out.back()["released_t"] = *a.t_released;  // the object had left the hand
  }
  return out;
}

json Vec3Json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// the load-data determination: estimated against true mass and centre of mass (in E)
json LoadJson(const LoadCheck& l) {
  const agent::LoadIdentification& id = l.identification;
  json j = {{"attempted", id.attempted}, {"estimated", id.estimate.ok}};
  if (!id.reason.empty()) j["reason"] = id.reason;
  j["true"] = {{"mass_kg", l.true_mass}, {"com_E_m", Vec3Json(l.true_com_E)}};
  if (!id.attempted) return j;
  const agent::LoadEstimate& e = id.estimate;
  j["t_start"] = id.t_start;
  j["t_end"] = id.t_end;
  j["samples"] = e.samples;
  j["passes"] = id.passes;
  j["mass_kg"] = e.mass;
  if (!e.ok) return j;
  j["com_E_m"] = Vec3Json(e.com_E);
  j["observed_axes"] = e.observed_axes;
  j["com_prior_used"] = e.prior_used;
  j["force_residual_N"] = e.force_residual;
  j["moment_residual_Nm"] = e.moment_residual;
  j["hanging_free"] = id.hanging_free;
  j["mass_error_kg"] = e.mass - l.true_mass;
  // the centre of mass error across gravity, the part one still orientation can see
  const Eigen::Vector3d g_E = id.X_WE.linear().transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d d = e.com_E - l.true_com_E;
  j["com_error_m"] = d.norm();
  j["com_error_across_gravity_m"] = (d - d.dot(g_E) * g_E).norm();
  if (l.recheck) {
    const agent::LoadRecheck& c = *l.recheck;
    j["recheck"] = {{"t_start", c.t_start},
                    {"t_end", c.t_end},
                    {"estimated", c.estimate.ok},
                    {"hanging_free", c.hanging_free},
                    {"force_residual_N", c.estimate.force_residual},
                    {"moment_residual_Nm", c.estimate.moment_residual},
                    {"mass_kg", c.estimate.mass},
                    {"com_shift_m", c.com_shift_m}};
  }
  return j;
}

// the camera's in-hand localisation and the carry's correction, against the true X_OE
json InHandJson(const LoadCheck& l) {
  const agent::InHandLocalisation& h = *l.in_hand;
  json j = {{"located", h.located}, {"corrected", h.corrected}, {"wrist_used", h.wrist_used}};
  if (!h.reason.empty()) j["reason"] = h.reason;
  if (h.corrected || h.located) {
    j["correction"] = ErrorJson(h.correction);
    j["seen_vs_true_X_OE"] = ErrorJson(core::ComparePoses(h.X_OE_seen, l.true_X_OE));
  }
  if (h.located)
    j["camera_vs_true_X_OE"] = ErrorJson(core::ComparePoses(h.X_OE_camera, l.true_X_OE));
  return j;
}

json PhysicsJson(const PhysicsVerdict& p) {
  return {{"held", p.held},
          {"grasped", p.grasped},
          {"object_to_hand_drift", {{"m", p.drift_m}, {"deg", p.drift_deg}}},
          {"final_pose_error", ErrorJson(p.final_pose_error)},
          {"object_final", PoseJson(p.X_WO_final)},
          {"lifted_m", p.lifted_m},
          {"wrenches_scheduled", p.wrenches_scheduled},
          {"applied_wrenches", AppliedWrenchesJson(p.wrenches)}};
}

// the regrasp's placement: why, which turn, where the object was to go and where it was seen
json RegraspJson(const agent::RegraspRecord& g, const agent::Memory& m) {
  json j = {{"why", g.why},
            {"turn_deg", g.turn_deg()},
            {"turns_tried_deg", g.turns_tried},
            {"placement_grasp_id", g.grasp >= 0 ? json(m.G[g.grasp].id) : json()},
            {"placed", g.placed},
            {"X_WO_start", PoseJson(g.X_WO_start)},
            {"X_WO_target", PoseJson(g.X_WO_target())},
            {"placement_plan", PlanJson(g.plan)}};
  if (g.X_WO_placed) {
    j["X_WO_placed"] = PoseJson(*g.X_WO_placed);
    j["placed_vs_target"] = ErrorJson(core::ComparePoses(*g.X_WO_placed, g.X_WO_target()));
  }
  return j;
}

}  // namespace

json EpisodeReportJson(const EpisodeResult& e) {
  const agent::Memory& m = e.memory;
  json r;
  r["scenario"] = e.scenario.name;
  r["file"] = e.scenario.file;
  r["seed"] = e.scenario.seed;
  AddOutcome(e.outcome, r);
  AddBehaviours(e, r);
  r["perception"] = PerceptionJson(e);
  // grasps whose M was evaluated: the selection bounds the others below gamma M_best
  const int evaluated = grasp::EvaluatedCount(m.M);
  r["grasps"] = {
      {"G", m.G.size()},    {"M_evaluated", evaluated},        {"G_best", m.G_best.size()},
      {"M_best", m.M_best}, {"generated", m.grasps_generated}, {"database", e.grasp_database}};
  if (m.chosen >= 0) r["chosen_grasp"] = ChosenGraspJson(m);
  r["grasp_trials"] = TrialsJson(m);
  if (const auto& x = e.grasp_execution) {
    r["grasp_execution"] = {
        {"X_OE_error", ErrorJson(x->X_OE_error)},
        {"offset_in_stored_E_m", {x->offset_E.x(), x->offset_E.y(), x->offset_E.z()}},
        {"parts_touching", x->parts_touching},
        {"stored_parts", x->stored_parts},
        {"parts_agree", x->parts_touching == x->stored_parts}};
  }
  if (e.load) r["load"] = LoadJson(*e.load);
  if (e.load && e.load->in_hand) r["in_hand"] = InHandJson(*e.load);
  r["planning"] = PlanningJson(m);
  r["plan"] = PlanJson(m.P);
  if (m.regrasp) r["regrasp"] = RegraspJson(*m.regrasp, m);
  if (m.alpha) r["verification"] = VerificationJson(m, e.scenario);
  r["physics"] = PhysicsJson(e.physics);
  if (e.video) r["video"] = {{"path", e.video->path}, {"frames", e.video->frames}};
  return r;
}

}  // namespace wg::episode
