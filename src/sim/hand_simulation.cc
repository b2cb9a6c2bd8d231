#include "sim/hand_simulation.h"

#include <cstring>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "sim/arm_controller.h"

namespace wg::sim {

HandSimulation::HandSimulation(const core::ObjectSpec& object, bool free_object,
                               const HandControllerParams& hand)
    : hand_params_(hand) {
  core::ObjectSpec o = object;
  o.X_WO = core::Pose::Identity();
  composed_ = ComposeHandOnlyScene(o, free_object);
  model_ = CompileModel(composed_.xml, composed_.files, "hand-only model of " + object.name);
  Init();
}

HandSimulation::HandSimulation(ComposedScene scene, const std::string& what,
                               const HandControllerParams& hand)
    : composed_(std::move(scene)), hand_params_(hand) {
  model_ = CompileModel(composed_.xml, composed_.files, what);
  Init();
}

HandSimulation::HandSimulation(const HandSimulation& other)
    : composed_(other.composed_), hand_params_(other.hand_params_) {
  model_ = ModelPtr(mj_copyModel(nullptr, other.model_.get()));
  Init();
}

void HandSimulation::Init() {
  data_ = DataPtr(mj_makeData(model_.get()));
  hand_ = std::make_unique<BarrettHandController>(model_.get(), hand_params_);
  tactile_ = std::make_unique<TactileSensor>(model_.get());
  mocap_ = model_->body_mocapid[RequireId(model_.get(), mjOBJ_BODY, "hand_mocap")];
  const int free = RequireId(model_.get(), mjOBJ_JOINT, "hand_free");
  free_qpos_ = model_->jnt_qposadr[free];
  free_dof_ = model_->jnt_dofadr[free];
  palm_site_ = RequireId(model_.get(), mjOBJ_SITE, "hand_palm_site");
  object_body_ = model_->nbody - 1;  // the object is composed last
  table_geom_ = mj_name2id(model_.get(), mjOBJ_GEOM, "trial_table");
  fixture_ = mj_name2id(model_.get(), mjOBJ_EQUALITY, "object_fixture");
  mj_forward(model_.get(), data_.get());
  // E in the mount frame (the adapter), read from the compiled model
  const int mount = RequireId(model_.get(), mjOBJ_BODY, "hand_mount_link");
  core::Pose X_WM = core::Pose::Identity();
  X_WM.linear() =
      Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * mount);
  X_WM.translation() = Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * mount);
  X_mount_E_ = X_WM.inverse() * SitePose(data_.get(), palm_site_);
}

void HandSimulation::SetHandTarget(const core::Pose& X_OE) {
  const core::Pose X_WM = X_OE * X_mount_E_.inverse();
  const Eigen::Quaterniond q(X_WM.linear());
  for (int i = 0; i < 3; ++i) data_->mocap_pos[3 * mocap_ + i] = X_WM.translation()(i);
  data_->mocap_quat[4 * mocap_ + 0] = q.w();
  data_->mocap_quat[4 * mocap_ + 1] = q.x();
  data_->mocap_quat[4 * mocap_ + 2] = q.y();
  data_->mocap_quat[4 * mocap_ + 3] = q.z();
}

void HandSimulation::PlaceHand(const core::Pose& X_OE, const Eigen::Vector4d& q) {
  mj_resetData(model_.get(), data_.get());
  SetHandTarget(X_OE);
  const core::Pose X_WM = X_OE * X_mount_E_.inverse();
  const Eigen::Quaterniond quat(X_WM.linear());
  for (int i = 0; i < 3; ++i) data_->qpos[free_qpos_ + i] = X_WM.translation()(i);
  data_->qpos[free_qpos_ + 3] = quat.w();
  data_->qpos[free_qpos_ + 4] = quat.x();
  data_->qpos[free_qpos_ + 5] = quat.y();
  data_->qpos[free_qpos_ + 6] = quat.z();
  hand_->Reset(data_.get(), q);
  mj_forward(model_.get(), data_.get());
}

core::Pose HandSimulation::HandPose() const { return SitePose(data_.get(), palm_site_); }

core::Pose HandSimulation::ObjectPose() const {
  core::Pose X = core::Pose::Identity();
  X.linear() = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(data_->xmat +
                                                                              9 * object_body_);
  X.translation() = Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * object_body_);
  return X;
}

void HandSimulation::PushObject(const Eigen::Vector3d& f_W) {
  for (int i = 0; i < 3; ++i) data_->xfrc_applied[6 * object_body_ + i] = f_W(i);
}

void HandSimulation::ApplyObjectWrench(const Eigen::Vector3d& f_W, const Eigen::Vector3d& tau_W) {
  // xfrc_applied acts at the body's centre of mass (xipos), here the cuboid's centre
  for (int i = 0; i < 3; ++i) {
    data_->xfrc_applied[6 * object_body_ + i] = f_W(i);
    data_->xfrc_applied[6 * object_body_ + 3 + i] = tau_W(i);
  }
}

Eigen::Vector3d HandSimulation::AppliedObjectForce() const {
  return Eigen::Map<const Eigen::Vector3d>(data_->xfrc_applied + 6 * object_body_);
}

bool HandSimulation::HandTouchesTable() const {
  if (table_geom_ < 0) return false;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    if (c.geom1 != table_geom_ && c.geom2 != table_geom_) continue;
    const int other = c.geom1 == table_geom_ ? c.geom2 : c.geom1;
    if (model_->geom_bodyid[other] != object_body_) return true;
  }
  return false;
}

void HandSimulation::HoldObject(bool hold) {
  if (fixture_ < 0) throw SimulationError("HoldObject: the model has no object fixture");
  model_->eq_active[fixture_] = hold ? 1 : 0;
}

Eigen::Vector3d HandSimulation::ObjectWeight() const {
  return model_->body_mass[object_body_] * Eigen::Map<const Eigen::Vector3d>(model_->opt.gravity);
}

void HandSimulation::Step() {
  const double t = data_->time;  // MuJoCo resets the time with a bad state
  mj_step1(model_.get(), data_.get());
  hand_->Update(data_.get(), model_->opt.timestep);
  mj_step2(model_.get(), data_.get());
  std::string w = TakeWarning(data_.get());
  if (w.empty()) w = StandInContactOutside(model_.get(), data_.get());
  if (!w.empty()) {
    std::ostringstream msg;
    msg << "hand simulation stopped at t = " << t << " s: " << w;
    throw SimulationError(msg.str());
  }
  if (observer_) observer_(*this);
}

std::vector<HandObjectContact> HandSimulation::Contacts() const {
  std::vector<HandObjectContact> out;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    const int b1 = model_->geom_bodyid[c.geom1], b2 = model_->geom_bodyid[c.geom2];
    if (b1 != object_body_ && b2 != object_body_) continue;
    const int hand_body = b1 == object_body_ ? b2 : b1;
    mjtNum f[6];
    mj_contactForce(model_.get(), data_.get(), i, f);
    HandObjectContact hc;
    hc.p_O = Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]);  // object frame = world
    // MuJoCo's contact normal (first row of the frame) points from geom1 to geom2
    Eigen::Vector3d n(c.frame[0], c.frame[1], c.frame[2]);
    hc.n_O = b2 == object_body_ ? n : -n;
    hc.normal_force = f[0];
    hc.friction = c.friction[0];
    hc.hand_body = mj_id2name(model_.get(), mjOBJ_BODY, hand_body);
    out.push_back(hc);
  }
  return out;
}

double HandSimulation::TotalContactForce() const {
  double sum = 0;
  for (const auto& c : Contacts()) sum += c.normal_force;
  return sum;
}

}  // namespace wg::sim
