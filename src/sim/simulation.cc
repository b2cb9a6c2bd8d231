#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <variant>

#include "core/error.h"

namespace wg::sim {

Simulation::Simulation(const core::Scenario& scenario)
    : scenario_(scenario), composed_(ComposeWorkcellScene(scenario)) {
  model_ = CompileModel(composed_.xml, composed_.files, scenario.file);
  data_ = DataPtr(mj_makeData(model_.get()));
  arm_ = std::make_unique<ArmController>(model_.get());
  hand_ = std::make_unique<BarrettHandController>(model_.get());
  tactile_ = std::make_unique<TactileSensor>(model_.get());
  RejectQ0OutsideLimits();
  for (int i = 0; i < 7; ++i) data_->qpos[arm_->qpos()[i]] = scenario.robot.q0(i);
  hand_->Reset(data_.get(), scenario.robot.hand_q0);
  ArmCommand hold;
  hold.q_d = scenario.robot.q0;
  arm_->SetCommand(hold);
  // a consistent state at t = 0: controls computed once, so the torque sensors read the holding
  // torque
  mj_forward(model_.get(), data_.get());
  arm_->Update(model_.get(), data_.get());
  hand_->Update(data_.get(), 0.0);
  mj_forward(model_.get(), data_.get());
  qvel_of_last_dynamics_.assign(data_->qvel, data_->qvel + model_->nv);
  RejectInitialPenetration();

  ft_site_ = RequireId(model_.get(), mjOBJ_SITE, "hand_ft_site");
  palm_site_ = RequireId(model_.get(), mjOBJ_SITE, "hand_palm_site");
  // the hand's mass and centre of mass (the subtree below the F/T sensor), for removing its weight
  hand_mount_ = RequireId(model_.get(), mjOBJ_BODY, "hand_mount_link");
  hand_mass_ = model_->body_subtreemass[hand_mount_];
  // an initial state that already overflows a buffer fails now, before a caller spends minutes on
  // grasps and plans for it
  ThrowOnWarning(data_->time);
}

// The arm's joint ranges are the model's (from the LWR's URDF limits): a q0 outside them would be
// pushed back by the limit constraints at the first step.
std::string Simulation::JointRangeViolation(int i, double q) const {
  const mjModel* m = model_.get();
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_qposadr[j] != arm_->qpos()[i] || !m->jnt_limited[j]) continue;
    const double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
    if (q >= lo && q <= hi) return "";
    std::ostringstream msg;
    msg << "element " << i << " (" << mj_id2name(m, mjOBJ_JOINT, j) << ") = " << q
        << " rad is outside its range [" << lo << ", " << hi << "]";
    return msg.str();
  }
  return "";
}

void Simulation::RejectQ0OutsideLimits() const {
  for (int i = 0; i < 7; ++i) {
    const std::string why = JointRangeViolation(i, scenario_.robot.q0(i));
    if (!why.empty()) throw core::InputError(scenario_.file, "robot.q0", why);
  }
}

void Simulation::CheckPlanJointTargets(const core::Plan& plan, const std::string& source) const {
  for (size_t a = 0; a < plan.actions.size(); ++a) {
    const auto* move = std::get_if<core::MoveJointAction>(&plan.actions[a]);
    if (!move) continue;
    for (size_t w = 0; w < move->s_q.size(); ++w)
      for (int i = 0; i < 7; ++i) {
        const std::string why = JointRangeViolation(i, move->s_q[w].q(i));
        if (!why.empty())
          throw core::InputError(
              source,
              "actions[" + std::to_string(a) + "].MoveJoint.s_q[" + std::to_string(w) + "].q", why);
      }
  }
}

// A scene whose objects start inside the table, the floor, the robot or each other is a typo in
// the scenario, not an experiment: MuJoCo would push them apart violently in the first steps.
// Resting contact (touching within the solver's penetration of a fraction of a millimetre) is fine.
namespace {

// How deep the sphere geom s is inside the box geom b [m] (<= 0: not inside), from the geoms'
// poses: MuJoCo reports no contact for a sphere sunk beyond a box's face it is nearest to, and an
// object's corner spheres are what the table touches (scene_composer.cc, ObjectContacts).
double SphereDepthInBox(const mjModel* m, const mjData* d, int s, int b) {
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * b);
  const Eigen::Vector3d p =
      R.transpose() * (Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * s) -
                       Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * b));
  const double r = m->geom_size[3 * s];
  double depth = INFINITY;
  for (int i = 0; i < 3; ++i) depth = std::min(depth, m->geom_size[3 * b + i] + r - std::abs(p(i)));
  return depth;
}

}  // namespace

void Simulation::RejectInitialPenetration() const {
  constexpr double kMaxInitialPenetration = 0.001;  // [m]
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  // static: welded to the world, in the worldbody or in a body without joints (the workcell's
  // solids stand in such bodies, scenes/workcell.xml)
  auto is_static = [&](int geom) { return m->body_weldid[m->geom_bodyid[geom]] == 0; };
  for (int s = 0; s < m->ngeom; ++s) {
    if (m->geom_type[s] != mjGEOM_SPHERE || is_static(s)) continue;
    for (int b = 0; b < m->ngeom; ++b) {
      if (m->geom_type[b] != mjGEOM_BOX || !is_static(b)) continue;
      if (!(m->geom_contype[b] & m->geom_conaffinity[s])) continue;
      const double depth = SphereDepthInBox(m, d, s, b);
      if (depth <= kMaxInitialPenetration) continue;
      const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[s]);
      for (size_t i = 0; i < scenario_.objects.size(); ++i) {
        if (!body || scenario_.objects[i].name != body) continue;
        std::ostringstream msg;
        msg << "object '" << body << "' starts " << depth * 1e3 << " mm inside "
            << mj_id2name(m, mjOBJ_GEOM, b)
            << " (place it on or above the table, clear of the robot and the other objects)";
        throw core::InputError(scenario_.file, "objects[" + std::to_string(i) + "].pose",
                               msg.str());
      }
    }
  }
  auto object_index = [&](int geom) -> int {
    const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[geom]);
    for (size_t i = 0; i < scenario_.objects.size(); ++i)
      if (body && scenario_.objects[i].name == body) return int(i);
    return -1;
  };
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.dist >= -kMaxInitialPenetration) continue;
    const int a = object_index(con.geom1), b = object_index(con.geom2);
    if (a < 0 && b < 0) continue;  // the robot and the workcell are checked by their own tests
    const int object = a >= 0 ? a : b;
    const int other_geom = a >= 0 ? con.geom2 : con.geom1;
    const int other_body = m->geom_bodyid[other_geom];
    const char* name = mj_id2name(m, mjOBJ_GEOM, other_geom);
    const char* body = mj_id2name(m, mjOBJ_BODY, other_body);
    std::ostringstream msg;
    msg << "object '" << scenario_.objects[object].name << "' starts " << -con.dist * 1e3
        << " mm inside " << (name ? name : (body ? body : "another body"))
        << " (place it on or above the table, clear of the robot and the other objects)";
    throw core::InputError(scenario_.file, "objects[" + std::to_string(object) + "].pose",
                           msg.str());
  }
}

void Simulation::Step() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  // MuJoCo resets the state (and the time) when it finds a bad one, so the time is taken first
  const double t = d->time;
  mj_step1(m, d);
  arm_->Update(m, d);
  hand_->Update(d, m->opt.timestep);
  std::copy(d->qvel, d->qvel + m->nv, qvel_of_last_dynamics_.begin());
  mj_step2(m, d);
  peak_contacts_ = std::max(peak_contacts_, d->ncon);
  peak_constraint_rows_ = std::max(peak_constraint_rows_, d->nefc);
  ThrowOnWarning(t);
}

void Simulation::ThrowOnWarning(double t) {
  std::string warning = TakeWarning(data_.get());
  if (warning.empty()) warning = StandInContactOutside(model_.get(), data_.get());
  if (!warning.empty()) {
    std::ostringstream msg;
    msg << "simulation stopped at t = " << t << " s: " << warning;
    throw SimulationError(msg.str());
  }
}

void Simulation::StepFor(double seconds) {
  const long n = std::lround(seconds / model_->opt.timestep);
  for (long i = 0; i < n; ++i) Step();
}

core::Pose Simulation::BodyPose(const std::string& body) const {
  const int b = RequireId(model_.get(), mjOBJ_BODY, body);
  core::Pose X = core::Pose::Identity();
  X.linear() = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * b);
  X.translation() = Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * b);
  return X;
}

core::Pose Simulation::ObjectPose(const std::string& name) const {
  if (!scenario_.FindObject(name))
    throw core::InputError(scenario_.file, "objects", "no object named " + name);
  return BodyPose(name);
}

std::vector<std::string> Simulation::HandPartsTouching(const std::string& object) const {
  const int body = RequireId(model_.get(), mjOBJ_BODY, object);
  std::vector<std::string> out;
  for (const char* part : {"palm", "f1", "f2", "f3"}) {
    const std::string prefix = std::string("hand_") + part + "_";
    for (int i = 0; i < data_->ncon; ++i) {
      const mjContact& c = data_->contact[i];
      const int b1 = model_->geom_bodyid[c.geom1], b2 = model_->geom_bodyid[c.geom2];
      if (b1 != body && b2 != body) continue;
      const char* other = mj_id2name(model_.get(), mjOBJ_BODY, b1 == body ? b2 : b1);
      if (other && std::string(other).rfind(prefix, 0) == 0) {
        out.push_back(part);
        break;
      }
    }
  }
  return out;
}

void Simulation::SetObjectPose(const std::string& name, const core::Pose& X_WO) {
  if (!scenario_.FindObject(name))
    throw core::InputError(scenario_.file, "objects", "no object named " + name);
  const int j = RequireId(model_.get(), mjOBJ_JOINT, name + "_joint");
  double* q = data_->qpos + model_->jnt_qposadr[j];
  double* v = data_->qvel + model_->jnt_dofadr[j];
  // MuJoCo's free joint: position, then the quaternion as (w, x, y, z)
  const Eigen::Quaterniond r(X_WO.linear());
  for (int i = 0; i < 3; ++i) q[i] = X_WO.translation()(i);
  q[3] = r.w(), q[4] = r.x(), q[5] = r.y(), q[6] = r.z();
  for (int i = 0; i < 6; ++i) v[i] = 0;
  mj_forward(model_.get(), data_.get());
  qvel_of_last_dynamics_.assign(data_->qvel, data_->qvel + model_->nv);
}

void Simulation::SetObjectExternalWrench(const std::string& name, const core::Wrench& w_W) {
  if (!scenario_.FindObject(name))
    throw core::InputError(scenario_.file, "objects", "no object named " + name);
  const int b = RequireId(model_.get(), mjOBJ_BODY, name);
  for (int i = 0; i < 6; ++i) data_->xfrc_applied[6 * b + i] = w_W(i);
}

core::Wrench Simulation::ObjectExternalWrench(const std::string& name) const {
  if (!scenario_.FindObject(name))
    throw core::InputError(scenario_.file, "objects", "no object named " + name);
  const int b = RequireId(model_.get(), mjOBJ_BODY, name);
  return Eigen::Map<const core::Wrench>(data_->xfrc_applied + 6 * b);
}

bool Simulation::HasCamera(const std::string& name) const {
  return mj_name2id(model_.get(), mjOBJ_CAMERA, name.c_str()) >= 0;
}

core::Wrench Simulation::WristWrenchE() const {
  // MuJoCo's force/torque sensors give the force and torque the parent (arm) exerts on the child
  // subtree (the hand), in the sensor site's frame. The environment's wrench on the hand is that
  // force minus what holds the hand's own weight.
  const core::Pose X_WS = SitePose(data_.get(), ft_site_);
  const core::Wrench ft_S = WristForceTorqueS();
  const Eigen::Vector3d f_S = ft_S.head<3>(), t_S = ft_S.tail<3>();
  const Eigen::Vector3d g_S =
      X_WS.linear().transpose() * Eigen::Vector3d(0, 0, model_->opt.gravity[2]);
  // the arm holds the hand's weight: f_hold = -m g, applied through the hand's centre of mass
  const Eigen::Vector3d f_weight_S = -hand_mass_ * g_S;
  // the hand's centre of mass moves with its fingers: take the current one
  const Eigen::Vector3d com_W =
      Eigen::Map<const Eigen::Vector3d>(data_->subtree_com + 3 * hand_mount_);
  const Eigen::Vector3d t_weight_S = (X_WS.inverse() * com_W).cross(f_weight_S);
  // wrench the environment exerts on the hand = -(sensor - weight part), i.e. what the arm must add
  core::Wrench w_S;
  w_S << -(f_S - f_weight_S), -(t_S - t_weight_S);
  // re-express in E (about E's origin)
  const core::Pose X_SE = X_WS.inverse() * SitePose(data_.get(), palm_site_);
  return core::ReexpressWrench(X_SE, w_S);
}

core::Wrench Simulation::WristForceTorqueS() const {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  // MuJoCo's post-constraint pass on the state of the last step's dynamics: every field it reads
  // is that state's but the velocity, which the step's integration has advanced since
  std::vector<mjtNum> qvel_now(d->qvel, d->qvel + m->nv);
  std::copy(qvel_of_last_dynamics_.begin(), qvel_of_last_dynamics_.end(), d->qvel);
  mj_rnePostConstraint(m, d);
  std::copy(qvel_now.begin(), qvel_now.end(), d->qvel);
  // then the force and torque sensors' own transformation (engine_sensor.c, mjSENS_FORCE/TORQUE)
  const int body = m->site_bodyid[ft_site_];
  mjtNum spatial[6];
  mju_transformSpatial(spatial, d->cfrc_int + 6 * body, 1, d->site_xpos + 3 * ft_site_,
                       d->subtree_com + 3 * m->body_rootid[body], d->site_xmat + 9 * ft_site_);
  core::Wrench w;
  w << spatial[3], spatial[4], spatial[5], spatial[0], spatial[1], spatial[2];
  return w;
}

}  // namespace wg::sim
