#include "sim/grasp_generator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/data_dir.h"
#include "core/error.h"
#include "grasp/candidate_symmetry.h"
#include "grasp/hull_blob.h"
#include "grasp/wrench_space.h"
#include "robot/barrett_hand.h"
#include "sim/scene_composer.h"

namespace wg::sim {
namespace {

using robot::barrett::kPalmSurface;
// The sweep starts this far from the face: beyond the reach of fully extended fingers
// (knuckle 0.0754 + 0.07 + 0.0555 + tip 0.0095 above E, i.e. 0.133 m above the palm).
constexpr double kSweepStart = 0.16;

Eigen::Vector3d Axis(int i) { return Eigen::Vector3d::Unit(i); }

struct Face {
  int axis;     // 0, 1, 2
  double sign;  // +1 / -1
  int a1, a2;   // axes of the face's first and second directions
};
Face FaceOf(int face) {
  return {face / 2, face % 2 == 0 ? 1.0 : -1.0, (face / 2 + 1) % 3, (face / 2 + 2) % 3};
}

// Centred grid of max(1, floor(edge / spacing)) points spaced `spacing` apart.
std::vector<double> GridPoints(double edge, double spacing) {
  const int n = std::max(1, static_cast<int>(std::floor(edge / spacing + 1e-9)));
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back((i - 0.5 * (n - 1)) * spacing);
  return out;
}

// Which hand part a MuJoCo body belongs to: "f1", "f2", "f3" or "palm" (palm, knuckles, mount).
std::string PartOf(const std::string& body) {
  for (const char* f : {"f1", "f2", "f3"})
    if (body.find(std::string("_") + f + "_") != std::string::npos) return f;
  return "palm";
}
unsigned PartBit(const std::string& part) {
  if (part == "f1") return kF1Bit;
  if (part == "f2") return kF2Bit;
  if (part == "f3") return kF3Bit;
  return kPalmBit;
}

// The hand-object contacts at stall above the force threshold, merged per hand part: contacts of
// one part within merge_distance of the part's first one become one, at their force-weighted
// mean point and normal.
std::vector<PartContact> MergeByPart(const std::vector<HandObjectContact>& contacts,
                                     const GeneratorParams& params) {
  std::vector<PartContact> merged;
  for (const HandObjectContact& hc : contacts) {
    if (!(hc.normal_force > params.min_contact_force)) continue;
    const std::string part = PartOf(hc.hand_body);
    PartContact* into = nullptr;
    for (PartContact& mg : merged)
      if (mg.part == part && (mg.first - hc.p_O).norm() < params.merge_distance) into = &mg;
    if (!into) {
      merged.push_back(
          {part, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), hc.p_O, 0, hc.friction});
      into = &merged.back();
    }
    into->p_sum += hc.normal_force * hc.p_O;
    into->n_sum += hc.normal_force * hc.n_O;
    into->force += hc.normal_force;
  }
  return merged;
}

// The hand-only model is composed by this program from models/: a joint missing from it is a
// broken invariant, not bad input, so it aborts.
int HandJoint(const mjModel* m, const std::string& name) {
  const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
  if (id < 0) {
    std::fprintf(stderr, "grasp generator: the hand-only model has no joint %s\n", name.c_str());
    std::abort();
  }
  return id;
}

// Distinct hand parts (palm, f1, f2, f3) among the merged contacts.
size_t CountParts(const std::vector<PartContact>& merged) {
  std::vector<std::string> parts;
  for (const PartContact& mg : merged)
    if (std::find(parts.begin(), parts.end(), mg.part) == parts.end()) parts.push_back(mg.part);
  return parts.size();
}

nlohmann::json Vec(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

std::string Fmt(double x) {
  std::ostringstream s;
  s.precision(9);
  s << x;
  return s.str();
}
// A joint limit as the parameter errors print it: two decimals.
std::string RangeEnd(double limit) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f", limit);
  return text;
}
std::string Fmt(const Eigen::VectorXd& v) {
  std::string s;
  for (int i = 0; i < v.size(); ++i) s += (i ? " " : "") + Fmt(v(i));
  return s;
}

}  // namespace

int CountPartBits(unsigned mask) {
  int n = 0;
  for (unsigned bit : {kPalmBit, kF1Bit, kF2Bit, kF3Bit}) n += (mask & bit) != 0;
  return n;
}

nlohmann::json GeneratorParams::ToJson() const {
  nlohmann::json j;
  j["spacing"] = spacing;
  j["rolls_deg"] = rolls_deg;
  nlohmann::json pre = nlohmann::json::array();
  for (const auto& p : preshapes) pre.push_back(Vec(p));
  j["preshapes"] = pre;
  j["standoffs"] = standoffs;
  j["start_clearance"] = start_clearance;
  j["sweep_step"] = sweep_step;
  j["approach_speed"] = approach_speed;
  j["backoff_speed"] = backoff_speed;
  j["settle_time"] = settle_time;
  j["close_velocity"] = close_velocity;
  j["close_current"] = close_current;
  j["stall_speed"] = stall_speed;
  j["stall_time"] = stall_time;
  j["close_timeout"] = close_timeout;
  j["min_contact_force"] = min_contact_force;
  j["merge_distance"] = merge_distance;
  j["cone_edges"] = cone_edges;
  j["contact_model"] = "pcwf";
  j["cuboid_rotations"] = cuboid_rotations;
  return j;
}

void GeneratorParams::Validate(const std::string& source) const {
  auto positive = [&](double x, const char* name) {
    if (!(x > 0) || !std::isfinite(x)) throw core::InputError(source, name, "must be > 0");
  };
  positive(spacing, "spacing");
  positive(start_clearance, "start_clearance");
  positive(sweep_step, "sweep_step");
  positive(approach_speed, "approach_speed");
  positive(backoff_speed, "backoff_speed");
  positive(close_velocity, "close_velocity");
  positive(close_current, "close_current");
  positive(stall_speed, "stall_speed");
  positive(stall_time, "stall_time");
  positive(close_timeout, "close_timeout");
  if (rolls_deg.empty()) throw core::InputError(source, "rolls", "at least one roll angle");
  if (preshapes.empty()) throw core::InputError(source, "preshapes", "at least one preshape");
  if (standoffs.empty()) throw core::InputError(source, "standoffs", "at least one standoff");
  for (double s : standoffs)
    if (!(s >= 0) || s > 0.2) throw core::InputError(source, "standoffs", "each in [0, 0.2] m");
  for (const auto& p : preshapes)
    if (p(0) < 0 || p(0) > kSpreadMax || (p.tail<3>().array() < 0).any() ||
        (p.tail<3>().array() > kProximalMax).any())
      throw core::InputError(
          source, "preshapes",
          "spread in [0, pi], fingers in [0, " + RangeEnd(kProximalMax) + "] rad");
  if (cone_edges < 3) throw core::InputError(source, "cone_edges", "must be >= 3");
}

std::vector<grasp::GraspCandidate> EnumerateCandidates(const core::ObjectSpec& object,
                                                       const GeneratorParams& params) {
  std::vector<grasp::GraspCandidate> out;
  for (int face = 0; face < 6; ++face) {
    const Face f = FaceOf(face);
    for (double u : GridPoints(object.size(f.a1), params.spacing))
      for (double v : GridPoints(object.size(f.a2), params.spacing))
        for (double roll : params.rolls_deg)
          for (int pre = 0; pre < static_cast<int>(params.preshapes.size()); ++pre)
            for (double standoff : params.standoffs) {
              grasp::GraspCandidate c;
              c.index = static_cast<int>(out.size());
              c.face = face;
              c.u = u;
              c.v = v;
              c.roll = roll * M_PI / 180.0;
              c.preshape = pre;
              c.standoff = standoff;
              out.push_back(c);
            }
  }
  return out;
}

core::Pose CandidatePose(const core::ObjectSpec& object, const grasp::GraspCandidate& c,
                         double palm_gap) {
  const Face f = FaceOf(c.face);
  const Eigen::Vector3d n = f.sign * Axis(f.axis);
  const Eigen::Vector3d e1 = Axis(f.a1), e2 = Axis(f.a2);
  const Eigen::Vector3d p_face = 0.5 * object.size(f.axis) * n + c.u * e1 + c.v * e2;
  core::Pose X = core::Pose::Identity();
  const Eigen::Vector3d z = -n;
  const Eigen::Vector3d x = std::cos(c.roll) * e1 + std::sin(c.roll) * e2;
  X.linear().col(0) = x;
  X.linear().col(1) = z.cross(x);
  X.linear().col(2) = z;
  X.translation() = p_face + n * (kPalmSurface + palm_gap);
  return X;
}

GraspSetInputs CurrentGraspSetInputs(const GeneratorParams& params) {
  GraspSetInputs in;
  const std::string path = core::DataPath("models/barrett_hand.xml");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw core::InputError(path, "", "cannot read the hand model");
  std::stringstream bytes;
  bytes << file.rdbuf();
  in.hand_model = bytes.str();
  // a fixed reference object: the real object's size and friction are keyed on their own
  core::ObjectSpec reference;
  reference.name = "reference";
  reference.size = Eigen::Vector3d::Constant(0.1);
  reference.mass = 1;
  reference.friction = 1;
  in.hand_scene = ComposeHandOnlyScene(reference, false).xml;
  in.params = params;
  return in;
}

grasp::ObjectKey MakeObjectKey(const core::ObjectSpec& object, const GraspSetInputs& inputs) {
  grasp::ObjectKey k;
  k.name = object.name;
  k.size = object.size;
  k.mass = object.mass;
  k.friction = object.friction;
  std::ostringstream limits;
  limits.precision(17);
  limits << kSpreadMax << " " << kProximalMax << " " << kDistalMax << " "
         << robot::barrett::kProximalPerDistal;
  k.hand_hash = grasp::StableHash(inputs.hand_model + "\n" + inputs.hand_scene + "\n" +
                                  inputs.params.hand.Serialise() + "\n" + limits.str());
  nlohmann::json params = inputs.params.ToJson();
  params["generator_version"] = inputs.generator_version;
  k.params_json = params.dump();
  k.params_hash = grasp::StableHash(k.params_json);
  k.n_candidates = static_cast<int>(EnumerateCandidates(object, inputs.params).size());
  return k;
}

grasp::ObjectKey MakeObjectKey(const core::ObjectSpec& object, const GeneratorParams& params) {
  return MakeObjectKey(object, CurrentGraspSetInputs(params));
}

GraspGenerator::GraspGenerator(const core::ObjectSpec& object, const GeneratorParams& params,
                               Mode mode)
    : object_(object),
      params_(params),
      mode_(mode),
      sim_(std::make_unique<HandSimulation>(object, false, params.hand)) {
  FindJoints();
  MakeProbe();
}

GraspGenerator::GraspGenerator(const GraspGenerator& other)
    : object_(other.object_),
      params_(other.params_),
      mode_(other.mode_),
      sim_(std::make_unique<HandSimulation>(*other.sim_)) {
  FindJoints();
  MakeProbe();
}

void GraspGenerator::FindJoints() {
  const mjModel* m = sim_->model();
  free_qpos_ = m->jnt_qposadr[HandJoint(m, "hand_free")];
  finger_dofs_.clear();
  for (int k = 1; k <= 3; ++k)
    for (const char* j : {"_proximal_joint", "_distal_joint"})
      finger_dofs_.push_back(m->jnt_dofadr[HandJoint(m, "hand_f" + std::to_string(k) + j)]);
  for (int k = 0; k < 3; ++k) {
    const std::string f = "hand_f" + std::to_string(k + 1);
    prox_qpos_[k] = m->jnt_qposadr[HandJoint(m, f + "_proximal_joint")];
    dist_qpos_[k] = m->jnt_qposadr[HandJoint(m, f + "_distal_joint")];
  }
}

bool GraspGenerator::AnyHandGeomNear(const mjModel* m, const mjData* d, double margin) const {
  // bounding spheres against the object's box (object frame = world): when every hand geom's
  // sphere stays `margin` clear of the box, mj_collision can report no hand-object contact
  const Eigen::Vector3d half = 0.5 * object_.size;
  for (int g : hand_geoms_) {
    const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g);
    const double outside = (p.cwiseAbs() - half).cwiseMax(0.0).norm();
    if (outside < m->geom_rbound[g] + margin) return true;
  }
  return false;
}

void GraspGenerator::MakeProbe() {
  // a copy of the model whose object geoms have the probe's margin: MuJoCo then reports every
  // hand-object pair closer than the margin as a contact (with its distance), which is the test
  const mjModel* m = sim_->model();
  probe_model_ = ModelPtr(mj_copyModel(nullptr, m));
  const int object_body = m->nbody - 1;  // the object is composed last (hand_simulation.cc)
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_bodyid[g] == object_body) probe_model_->geom_margin[g] = kProbeMargin;
  probe_data_ = DataPtr(mj_makeData(probe_model_.get()));
  stats_.timestep = m->opt.timestep;
  part_of_body_.assign(m->nbody, 0);
  for (int b = 0; b < m->nbody; ++b) {
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (b != object_body && name && std::string(name).rfind("hand_", 0) == 0)
      part_of_body_[b] = PartBit(PartOf(name));
  }
  hand_geoms_.clear();
  for (int g = 0; g < m->ngeom; ++g)
    if (part_of_body_[m->geom_bodyid[g]] != 0 && (m->geom_contype[g] || m->geom_conaffinity[g]))
      hand_geoms_.push_back(g);
}

unsigned GraspGenerator::PartsInReachWhileClosing(int enough) {
  const mjModel* m = probe_model_.get();
  mjData* d = probe_data_.get();
  const mjData* live = sim_->data();
  mju_copy(d->qpos, live->qpos, m->nq);
  mju_copy(d->mocap_pos, live->mocap_pos, 3 * m->nmocap);
  mju_copy(d->mocap_quat, live->mocap_quat, 4 * m->nmocap);
  // every finger goes from where it is to the closing target, its distal coupled, in steps of at
  // most kProbeStep: a free finger follows this path, a finger that meets the object is flagged
  std::array<double, 3> q0{};
  double travel = 0;
  for (int k = 0; k < 3; ++k) {
    q0[k] = live->qpos[prox_qpos_[k]];
    travel = std::max(travel, kProximalMax - q0[k]);
  }
  const int samples = 1 + static_cast<int>(std::ceil(std::max(0.0, travel) / kProbeStep));
  const int object_body = m->nbody - 1;
  unsigned parts = 0;
  for (int i = 0; i < samples && CountPartBits(parts) < enough; ++i) {
    const double s = samples > 1 ? double(i) / (samples - 1) : 1.0;
    for (int k = 0; k < 3; ++k) {
      const double q = q0[k] + s * std::max(0.0, kProximalMax - q0[k]);
      d->qpos[prox_qpos_[k]] = q;
      d->qpos[dist_qpos_[k]] = robot::barrett::CoupledDistal(q);
    }
    mj_kinematics(m, d);
    ++stats_.probe_checks;
    if (!AnyHandGeomNear(m, d, kProbeMargin)) continue;
    mj_collision(m, d);
    for (int c = 0; c < d->ncon; ++c) {
      const int b1 = m->geom_bodyid[d->contact[c].geom1], b2 = m->geom_bodyid[d->contact[c].geom2];
      if (b1 == object_body) parts |= part_of_body_[b2];
      if (b2 == object_body) parts |= part_of_body_[b1];
    }
  }
  return parts;
}

bool GraspGenerator::TouchesObject() {
  const mjData* d = sim_->data();
  const mjModel* m = sim_->model();
  const int object_body = m->nbody - 1;  // the object is composed last (hand_simulation.cc)
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if ((m->geom_bodyid[c.geom1] == object_body) != (m->geom_bodyid[c.geom2] == object_body) &&
        c.dist < 0)
      return true;
  }
  return false;
}

void GraspGenerator::PlaceForSweep(const grasp::GraspCandidate& c) {
  // the hand is placed once (PlaceHand resets the whole mjData, which costs more than the rest of
  // a candidate), then only its free joint is shifted along z_E and collisions are recomputed:
  // a rigid translation of the whole hand, so X_OE(gap) = CandidatePose(gap) exactly
  sim_->PlaceHand(CandidatePose(object_, c, kSweepStart), params_.preshapes[c.preshape]);
  const mjData* d = sim_->data();
  sweep_p0_ =
      Eigen::Vector3d(d->qpos[free_qpos_], d->qpos[free_qpos_ + 1], d->qpos[free_qpos_ + 2]);
  sweep_z_ = CandidatePose(object_, c, 0).linear().col(2);
}

bool GraspGenerator::TouchesAt(double gap) {
  ++stats_.sweep_checks;
  ShiftHand(kSweepStart - gap);
  mj_kinematics(sim_->model(), sim_->data());
  // far from the object there is nothing to collide (the sweep's contacts are only read here:
  // MoveToStart's mj_forward recomputes them)
  if (mode_ != Mode::kReference && !AnyHandGeomNear(sim_->model(), sim_->data(), 0.0)) return false;
  mj_collision(sim_->model(), sim_->data());
  return TouchesObject();
}

std::optional<double> GraspGenerator::FirstTouchGap() {
  // linear sweep towards the face, then bisection of the step that first touches
  double clear = kSweepStart, hit = -1;
  for (double gap = kSweepStart - params_.sweep_step; gap > -0.01; gap -= params_.sweep_step) {
    if (TouchesAt(gap)) {
      hit = gap;
      break;
    }
    clear = gap;
  }
  if (hit < -0.5) return std::nullopt;  // the palm passed the face without touching
  for (int i = 0; i < 6; ++i) {
    const double mid = 0.5 * (clear + hit);
    (TouchesAt(mid) ? hit : clear) = mid;
  }
  return clear;
}

void GraspGenerator::ShiftHand(double along) {
  const Eigen::Vector3d p = sweep_p0_ + along * sweep_z_;
  for (int i = 0; i < 3; ++i) sim_->data()->qpos[free_qpos_ + i] = p(i);
}

bool GraspGenerator::MoveToStart(const grasp::GraspCandidate& c, double gap) {
  // the hand is still at rest where PlaceHand put it (only collisions were computed since):
  // shift it to the start, aim the mocap target there and recompute the state
  ShiftHand(kSweepStart - gap);
  sim_->SetHandTarget(CandidatePose(object_, c, gap));
  mj_forward(sim_->model(), sim_->data());
  return !TouchesObject();
}

std::optional<double> GraspGenerator::Approach(const grasp::GraspCandidate& c, double gap,
                                               double travel_end) {
  const double dt = sim_->model()->opt.timestep;
  while (gap > travel_end) {
    gap -= params_.approach_speed * dt;
    sim_->SetHandTarget(CandidatePose(object_, c, gap));
    sim_->Step();
    ++stats_.approach_steps;
    if (TouchesObject()) return gap;
  }
  return std::nullopt;
}

void GraspGenerator::BackOff(const grasp::GraspCandidate& c, double touch_gap) {
  // keeps the approach direction of the commanded pose, backs off from the actual touch position
  HandSimulation& hs = *sim_;
  const double dt = hs.model()->opt.timestep;
  const core::Pose X_cmd = CandidatePose(object_, c, touch_gap);
  const Eigen::Vector3d z_E = X_cmd.linear().col(2);
  const Eigen::Vector3d p_touch = hs.HandPose().translation();
  core::Pose target = X_cmd;
  const int backoff_steps = static_cast<int>(std::ceil(c.standoff / (params_.backoff_speed * dt)));
  const int settle_steps = static_cast<int>(std::ceil(params_.settle_time / dt));
  for (int i = 1; i <= backoff_steps + settle_steps; ++i) {
    const double s = c.standoff * std::min(1.0, double(i) / std::max(1, backoff_steps));
    target.translation() = p_touch - s * z_E;
    hs.SetHandTarget(target);
    hs.Step();
    ++stats_.backoff_steps;
  }
}

void GraspGenerator::CloseUntilStall(double spread) {
  HandSimulation& hs = *sim_;
  const double dt = hs.model()->opt.timestep;
  HandCommand close;
  close.target << spread, kProximalMax, kProximalMax, kProximalMax;
  close.max_velocity.setConstant(params_.close_velocity);
  close.max_current.setConstant(params_.close_current);
  hs.hand().SetCommand(close);
  double t = 0, still = 0;
  while (t < params_.close_timeout) {
    hs.Step();
    ++stats_.close_steps;
    t += dt;
    double fastest = 0;
    for (int dof : finger_dofs_) fastest = std::max(fastest, std::abs(hs.data()->qvel[dof]));
    still = fastest < params_.stall_speed ? still + dt : 0;
    // the motors need a few steps to start moving: no stall before 50 ms
    if (t > 0.05 && still >= params_.stall_time) break;
  }
}

grasp::GraspRecord GraspGenerator::RecordAtStall(const grasp::GraspCandidate& c,
                                                 const std::vector<PartContact>& merged) const {
  grasp::GraspRecord g;
  g.object = object_.name;
  g.candidate = c;
  g.X_OE = sim_->HandPose();
  g.q_pre = params_.preshapes[c.preshape];
  const HandState state = sim_->hand_state();
  g.q_gr = state.q;
  g.q_gr_distal = state.q_distal;
  g.contacts.params.model = grasp::ContactModel::kPointWithFriction;
  g.contacts.params.mu = merged.front().friction;
  g.contacts.params.cone_edges = params_.cone_edges;
  g.contacts.com = Eigen::Vector3d::Zero();
  g.contacts.r_max = 0.5 * object_.size.norm();
  for (const PartContact& mg : merged) {
    grasp::Contact ct;
    ct.p = mg.p_sum / mg.force;
    ct.n = mg.n_sum.normalized();
    ct.t = grasp::DefaultTangent(ct.n);
    if (mg.friction != g.contacts.params.mu) ct.mu = mg.friction;
    g.contacts.contacts.push_back(ct);
    g.parts.push_back(mg.part);
    g.normal_forces.push_back(mg.force);
  }
  g.gws = grasp::BuildWrenchSpace(g.contacts);
  return g;
}

grasp::CandidateOutcome GraspGenerator::SimulateCandidate(
    const grasp::GraspCandidate& c, std::optional<grasp::GraspRecord>* record) {
  // 1. start: the preshaped hand start_clearance before the first touch
  PlaceForSweep(c);
  if (TouchesAt(kSweepStart)) return grasp::CandidateOutcome::kStartCollision;
  const std::optional<double> touch_gap = FirstTouchGap();
  if (!touch_gap) return grasp::CandidateOutcome::kNoTouch;
  if (!MoveToStart(c, *touch_gap + params_.start_clearance))
    return grasp::CandidateOutcome::kStartCollision;
  // 2. approach until the first hand-object contact
  const std::optional<double> contact_gap =
      Approach(c, *touch_gap + params_.start_clearance, *touch_gap - params_.start_clearance);
  if (!contact_gap) return grasp::CandidateOutcome::kNoTouch;
  // 3. back off by the standoff from the actual touch position
  BackOff(c, *contact_gap);
  // 4. close the fingers with the gripper model until they stall, unless the probe shows that
  // fewer than two parts can touch (closing would end with kTooFewContacts, a second later)
  unsigned in_reach = 0;
  if (mode_ != Mode::kReference) {
    // kFast needs to know only whether two parts are in reach
    in_reach = PartsInReachWhileClosing(mode_ == Mode::kFast ? 2 : 4);
    if (CountPartBits(in_reach) < 2) {
      ++stats_.probe_rejects;
      if (mode_ == Mode::kFast) return grasp::CandidateOutcome::kTooFewContacts;
    }
  }
  CloseUntilStall(params_.preshapes[c.preshape](0));
  // 5. contacts at stall, merged per hand part; a grasp needs two parts
  const std::vector<PartContact> merged = MergeByPart(sim_->Contacts(), params_);
  unsigned touching = 0;
  for (const PartContact& mg : merged) touching |= PartBit(mg.part);
  if (mode_ == Mode::kChecked && (touching & ~in_reach) != 0) ++stats_.probe_violations;
  if (CountParts(merged) < 2) return grasp::CandidateOutcome::kTooFewContacts;
  *record = RecordAtStall(c, merged);
  return grasp::CandidateOutcome::kGrasp;
}

grasp::CandidateResult GraspGenerator::Simulate(const grasp::GraspCandidate& c) {
  ++stats_.candidates;
  grasp::CandidateResult result;
  result.index = c.index;
  try {
    result.outcome = SimulateCandidate(c, &result.grasp);
  } catch (const SimulationError&) {
    // an unstable step (MuJoCo's warning): counted, never stored
    result.outcome = grasp::CandidateOutcome::kSimulationError;
    result.grasp.reset();
  }
  return result;
}

namespace {

// Which candidates of a run are simulated and which are rotated from another's result
// (GeneratorParams::cuboid_rotations), by position in the run's list of candidates to do.
struct WorkPlan {
  std::vector<size_t> simulate;             // ascending
  std::vector<std::vector<size_t>> images;  // per position: the positions rotated from it
  std::vector<size_t> from_stored;          // rotated from a representative done in an earlier run
  std::vector<bool> rotated;                // per position
};

WorkPlan PlanWork(const std::vector<int>& todo, const std::vector<grasp::CandidateSource>& sources,
                  const std::vector<bool>& done) {
  WorkPlan plan;
  plan.images.resize(todo.size());
  plan.rotated.assign(todo.size(), false);
  std::vector<int> position(sources.size(), -1);
  for (size_t i = 0; i < todo.size(); ++i) position[todo[i]] = static_cast<int>(i);
  for (size_t i = 0; i < todo.size(); ++i) {
    const int rep = sources[todo[i]].representative;
    // a representative precedes its images, so it is to do in this run or was done before
    if (rep != todo[i] && position[rep] >= 0) {
      plan.images[position[rep]].push_back(i);
    } else if (rep != todo[i] && done[rep]) {
      plan.from_stored.push_back(i);
    } else {
      plan.simulate.push_back(i);
      continue;
    }
    plan.rotated[i] = true;
  }
  return plan;
}

grasp::CandidateResult RotateResult(const grasp::CandidateResult& representative,
                                    const grasp::CandidateSource& source,
                                    const grasp::GraspCandidate& image) {
  grasp::CandidateResult r;
  r.index = image.index;
  r.outcome = representative.outcome;
  if (representative.grasp)
    r.grasp = grasp::RotateGrasp(*representative.grasp, source.R_image_rep, image);
  return r;
}

std::vector<grasp::CandidateSource> CandidateSources(
    const core::ObjectSpec& object, const GeneratorParams& params,
    const std::vector<grasp::GraspCandidate>& candidates) {
  if (params.cuboid_rotations)
    return grasp::FindCandidateSources(
        candidates, object.size,
        [&](const grasp::GraspCandidate& c) { return CandidatePose(object, c, 0); });
  std::vector<grasp::CandidateSource> identity(candidates.size());
  for (size_t i = 0; i < candidates.size(); ++i) identity[i].representative = static_cast<int>(i);
  return identity;
}

}  // namespace

GenerateReport GenerateGrasps(grasp::GraspDatabase& db, const core::ObjectSpec& object,
                              const GeneratorParams& params, const GenerateOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  params.Validate("generator parameters");
  const grasp::ObjectKey key = MakeObjectKey(object, params);
  const int64_t object_id = db.EnsureObject(key);
  const std::vector<grasp::GraspCandidate> candidates = EnumerateCandidates(object, params);
  std::vector<bool> done(candidates.size(), false);
  for (int i : db.DoneCandidates(object_id))
    if (i >= 0 && i < static_cast<int>(done.size())) done[i] = true;
  std::vector<int> todo;
  for (size_t i = 0; i < candidates.size(); ++i)
    if (!done[i]) todo.push_back(static_cast<int>(i));
  GenerateReport report;
  report.total = static_cast<int>(candidates.size());
  report.resumed = report.total - static_cast<int>(todo.size());
  if (options.limit >= 0 && static_cast<int>(todo.size()) > options.limit)
    todo.resize(options.limit);
  const std::vector<grasp::CandidateSource> sources = CandidateSources(object, params, candidates);
  const WorkPlan plan = PlanWork(todo, sources, done);

  // workers take candidates in order from a shared counter; the calling thread commits results
  // strictly in candidate order, so ids and the set of done candidates never depend on timing
  const int jobs =
      std::max(1, std::min<int>(options.jobs, std::max<size_t>(1, plan.simulate.size())));
  std::vector<std::unique_ptr<GraspGenerator>> generators;
  if (!plan.simulate.empty()) {
    generators.push_back(std::make_unique<GraspGenerator>(object, params, options.mode));
    for (int w = 1; w < jobs; ++w)
      generators.push_back(std::make_unique<GraspGenerator>(*generators[0]));
  }
  std::mutex mu;
  std::condition_variable cv;
  std::vector<std::optional<grasp::CandidateResult>> results(todo.size());
  for (size_t i : plan.from_stored) {
    const int rep = sources[todo[i]].representative;
    const std::optional<grasp::CandidateResult> stored = db.LoadCandidateResult(object_id, rep);
    if (!stored)
      throw std::logic_error("grasp generator: candidate " + std::to_string(rep) +
                             " is done but has no stored result");
    results[i] = RotateResult(*stored, sources[todo[i]], candidates[todo[i]]);
  }
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::vector<std::thread> threads;
  for (size_t w = 0; w < generators.size(); ++w) {
    threads.emplace_back([&, w] {
      for (;;) {
        if (stop.load() || (options.cancel && options.cancel->load())) break;
        const size_t k = next.fetch_add(1);
        if (k >= plan.simulate.size()) break;
        const size_t i = plan.simulate[k];
        try {
          grasp::CandidateResult r = generators[w]->Simulate(candidates[todo[i]]);
          std::vector<grasp::CandidateResult> images;
          if (!plan.images[i].empty()) {
            // rotated from the representative as stored, as a resumed run rotates it
            grasp::CandidateResult stored = r;
            if (stored.grasp)
              stored.grasp->gws = grasp::AsStored(stored.grasp->contacts, stored.grasp->gws);
            for (size_t j : plan.images[i])
              images.push_back(RotateResult(stored, sources[todo[j]], candidates[todo[j]]));
          }
          std::lock_guard<std::mutex> lock(mu);
          results[i] = std::move(r);
          for (size_t j = 0; j < images.size(); ++j)
            results[plan.images[i][j]] = std::move(images[j]);
        } catch (...) {
          std::lock_guard<std::mutex> lock(mu);
          if (!failure) failure = std::current_exception();
          stop = true;
        }
        cv.notify_all();
      }
      cv.notify_all();
    });
  }

  size_t committed = 0;
  auto last_commit = Clock::now();
  std::vector<grasp::CandidateResult> batch;
  GenerateProgress progress;
  progress.total = report.total;
  progress.resumed = report.resumed;
  progress.done = report.resumed;
  progress.closings_to_do = static_cast<int>(plan.simulate.size());
  auto commit = [&] {
    if (batch.empty()) return;
    const size_t first = committed - batch.size();  // the batch's first position in todo
    db.CommitBatch(object_id, batch);
    for (const grasp::CandidateResult& r : batch) {
      ++report.simulated;
      report.stats.rotated += plan.rotated[first + (&r - batch.data())];
      ++report.outcome_counts[static_cast<int>(r.outcome)];
      if (r.grasp) {
        ++report.grasps;
        if (r.grasp->gws.force_closure) ++report.force_closure;
      }
    }
    batch.clear();
    last_commit = Clock::now();
    progress.done = report.resumed + report.simulated;
    progress.closings = report.simulated - static_cast<int>(report.stats.rotated);
    progress.grasps = report.grasps;
    progress.elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    if (options.progress) options.progress(progress);
  };
  try {
    while (committed < todo.size()) {
      std::unique_lock<std::mutex> lock(mu);
      cv.wait_for(lock, std::chrono::milliseconds(100), [&] {
        return results[committed].has_value() || failure || stop.load() ||
               (options.cancel && options.cancel->load());
      });
      while (committed < todo.size() && results[committed]) {
        batch.push_back(std::move(*results[committed]));
        results[committed].reset();
        ++committed;
      }
      const bool cancelled = options.cancel && options.cancel->load();
      const bool halted = failure || stop.load() || cancelled;
      lock.unlock();
      const bool due = static_cast<int>(batch.size()) >= options.batch ||
                       Clock::now() - last_commit > std::chrono::milliseconds(500) ||
                       committed == todo.size();
      if (halted) {
        // keep what is complete in order; the rest is simulated again on resume
        commit();
        report.cancelled = cancelled;
        break;
      }
      if (due) commit();
    }
  } catch (...) {
    stop = true;
    for (auto& t : threads) t.join();
    throw;
  }
  stop = true;
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  for (const auto& g : generators) {
    const GeneratorStats& s = g->stats();
    GeneratorStats& sum = report.stats;
    sum.timestep = s.timestep;
    sum.candidates += s.candidates;
    sum.approach_steps += s.approach_steps;
    sum.backoff_steps += s.backoff_steps;
    sum.close_steps += s.close_steps;
    sum.sweep_checks += s.sweep_checks;
    sum.probe_checks += s.probe_checks;
    sum.probe_rejects += s.probe_rejects;
    sum.probe_violations += s.probe_violations;
  }
  report.steps = report.stats.steps();
  report.complete = report.resumed + report.simulated == report.total;
  if (report.complete) db.MarkComplete(object_id);
  report.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return report;
}

std::optional<std::vector<grasp::GraspRecord>> LoadCompleteGraspSet(const std::string& db_path,
                                                                    const core::ObjectSpec& object,
                                                                    const GeneratorParams& params,
                                                                    grasp::PlaneLoading planes) {
  std::error_code ec;
  if (!std::filesystem::exists(db_path, ec)) return std::nullopt;
  const grasp::GraspDatabase db(db_path, grasp::OpenMode::kReadOnly);
  const std::optional<grasp::ObjectSummary> stored =
      db.MatchObject(MakeObjectKey(object, params));  // refuses stale sets
  if (!stored || !stored->complete) return std::nullopt;
  return db.LoadGrasps(object.name, planes);
}

std::vector<grasp::GraspRecord> LoadOrGenerateGraspSet(const std::string& db_path,
                                                       const core::ObjectSpec& object,
                                                       const GeneratorParams& params,
                                                       const GenerateOptions& options,
                                                       grasp::PlaneLoading planes) {
  if (auto complete = LoadCompleteGraspSet(db_path, object, params, planes))
    return std::move(*complete);
  grasp::GraspDatabase db(db_path, grasp::OpenMode::kCreate);
  GenerateGrasps(db, object, params, options);
  return db.LoadGrasps(object.name, planes);
}

ModelPtr ComposeGraspPlotModel(const core::ObjectSpec& object,
                               const std::vector<PlotSphere>& spheres,
                               const Eigen::Vector3d& view_dir, int width, int height) {
  double reach = 0.5 * object.size.norm();
  for (const PlotSphere& s : spheres) reach = std::max(reach, s.p_O.norm() + s.radius);
  const double fovy = 40;
  const double distance = 1.1 * reach / std::sin(0.5 * fovy * M_PI / 180.0);
  const Eigen::Vector3d f = -view_dir.normalized();  // camera looks along f at the origin
  Eigen::Vector3d x = f.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();
  x.normalize();
  const Eigen::Vector3d y = x.cross(f);
  std::ostringstream xml;
  xml << "<mujoco model=\"grasp_plot\">\n"
      << "  <visual><global offwidth=\"" << width << "\" offheight=\"" << height << "\"/>"
      << "<quality shadowsize=\"0\" offsamples=\"4\"/>"
      << "<headlight ambient=\"0.35 0.35 0.35\" diffuse=\"0.6 0.6 0.6\"/></visual>\n"
      << "  <worldbody>\n"
      << "    <light directional=\"true\" pos=\"0 0 3\" dir=\"0 0 -1\"/>\n"
      << "    <geom name=\"object\" type=\"box\" size=\"" << Fmt(Eigen::VectorXd(0.5 * object.size))
      << "\" rgba=\"" << Fmt(Eigen::VectorXd(object.rgba)) << "\"/>\n";
  for (const PlotSphere& s : spheres)
    xml << "    <geom type=\"sphere\" contype=\"0\" conaffinity=\"0\" size=\"" << Fmt(s.radius)
        << "\" pos=\"" << Fmt(Eigen::VectorXd(s.p_O)) << "\" rgba=\""
        << Fmt(Eigen::VectorXd(s.rgba)) << "\"/>\n";
  xml << "    <camera name=\"plot_cam\" fovy=\"" << fovy << "\" pos=\""
      << Fmt(Eigen::VectorXd(-distance * f)) << "\" xyaxes=\"" << Fmt(Eigen::VectorXd(x)) << " "
      << Fmt(Eigen::VectorXd(y)) << "\"/>\n"
      << "  </worldbody>\n</mujoco>\n";
  return CompileModel(xml.str(), {}, "grasp plot model");
}

}  // namespace wg::sim
