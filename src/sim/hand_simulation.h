// The hand and one object alone (no arm, no table, no gravity), the object fixed in the world and
// the hand's mount welded to a mocap body that the caller moves: the grasp generator's simulation
// (paper IV-B) and the hand's test bench.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/pose.h"
#include "core/scenario.h"
#include "sim/barrett_hand.h"
#include "sim/mujoco_handle.h"
#include "sim/scene_composer.h"
#include "sim/tactile.h"

namespace wg::sim {

// A contact between the hand and the object, in the object frame O.
struct HandObjectContact {
  Eigen::Vector3d p_O;  // contact point
  Eigen::Vector3d n_O;  // unit normal pointing into the object (the direction the finger pushes)
  double normal_force = 0;  // [N]
  double friction = 0;      // Coulomb coefficient of the pair
  std::string hand_body;    // which link touches
};

class HandSimulation {
 public:
  // Compiles the hand-only model for `object`; the object sits at X_WO = identity, fixed in the
  // world, or free (free_object: Contacts() are then in world axes, which leave O as it moves).
  // `hand` sets the simulated controller's constants (the grasp generator's are part of its key).
  explicit HandSimulation(const core::ObjectSpec& object, bool free_object = false,
                          const HandControllerParams& hand = {});
  // A task trial's model (ComposeHandTaskScene): the object free, gravity on, world axes
  // everywhere (PlaceHand and SetHandTarget take world poses of E).
  HandSimulation(ComposedScene scene, const std::string& what, const HandControllerParams& hand);
  // Shares an already compiled model layout: a fresh model copy (the hand controller switches
  // couplings in its model, so every simulation owns one) and data.
  HandSimulation(const HandSimulation& other);

  // Places the hand frame E at X_OE (object frame = world) and the hand at configuration q,
  // at rest. Only for set-up: never use it to move a hand that touches something.
  void PlaceHand(const core::Pose& X_OE, const Eigen::Vector4d& q);
  // Commands the mocap target of the hand frame (the weld pulls the hand there smoothly).
  void SetHandTarget(const core::Pose& X_OE);
  core::Pose HandPose() const;  // actual pose of E in the world (= X_OE while the object is fixed)
  core::Pose ObjectPose() const;  // the object's pose in the world
  // Applies a force [N] at the object's centre of mass, world axes (free object only).
  void PushObject(const Eigen::Vector3d& f_W);
  // Applies a force [N] and a torque [Nm] at the object's centre of mass, world axes.
  void ApplyObjectWrench(const Eigen::Vector3d& f_W, const Eigen::Vector3d& tau_W);
  // The force applied by the last of those [N], world axes.
  Eigen::Vector3d AppliedObjectForce() const;
  // A task trial's model only: switches on (off) the weld that holds the object at the pose it
  // was composed at (the model's reference pose), a fixture. Throws SimulationError without one.
  void HoldObject(bool hold);
  // The object's weight m g [N], world axes (from the model's mass and gravity).
  Eigen::Vector3d ObjectWeight() const;

  // One physics step. Throws SimulationError on divergence (MuJoCo's warning), naming the time.
  void Step();
  // Called after every step (a video of the trial, say); empty: none.
  void SetObserver(std::function<void(HandSimulation&)> observer) {
    observer_ = std::move(observer);
  }
  // The model for drawing settings (render's force arrows); never for the physics.
  mjModel* model_for_drawing() { return model_.get(); }
  double time() const { return data_->time; }
  BarrettHandController& hand() { return *hand_; }
  HandState hand_state() const { return hand_->State(data_.get()); }
  TactileReading tactile() const { return tactile_->Read(model_.get(), data_.get()); }
  std::vector<HandObjectContact> Contacts() const;
  // Normal force summed over every hand-object contact [N].
  double TotalContactForce() const;
  // A task trial's model only: whether any hand geom touches or penetrates the table (after
  // PlaceHand, whose mj_forward finds the contacts). False for a model without a table.
  bool HandTouchesTable() const;

  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  const ComposedScene& composed() const { return composed_; }

 private:
  void Init();
  ComposedScene composed_;
  HandControllerParams hand_params_;
  ModelPtr model_;
  DataPtr data_;
  std::unique_ptr<BarrettHandController> hand_;
  std::unique_ptr<TactileSensor> tactile_;
  // free_qpos_ and free_dof_: the object's free joint, -1 when it is fixed
  int mocap_ = -1, free_qpos_ = -1, free_dof_ = -1, object_body_ = -1, palm_site_ = -1;
  std::function<void(HandSimulation&)> observer_;
  int fixture_ = -1;     // "object_fixture", -1 when the model has none
  int table_geom_ = -1;  // "trial_table", the table's face the hand touches; -1 when none
  core::Pose X_mount_E_ = core::Pose::Identity();
};

}  // namespace wg::sim
