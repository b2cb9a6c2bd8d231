// The simulated hardware of a scenario: the composed workcell model stepped at 1 kHz with the
// arm and hand controllers, tactile pads, the wrist force/torque sensor and the objects' true
// poses. It knows nothing about plans: the agent's virtual effectors command it.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/plan.h"
#include "core/pose.h"
#include "core/scenario.h"
#include "core/wrench.h"
#include "sim/arm_controller.h"
#include "sim/barrett_hand.h"
#include "sim/mujoco_handle.h"
#include "sim/scene_composer.h"
#include "sim/tactile.h"

namespace wg::sim {

class Simulation {
 public:
  // Composes and compiles the scenario's model; the arm starts at robot.q0 held in joint impedance,
  // the hand at robot.hand_q0, the objects at their poses. Throws core::InputError for bad input,
  // including an object that starts more than 1 mm inside the table, the floor, a wall, the robot
  // or another object, and SimulationError when the initial state already overflows a buffer.
  explicit Simulation(const core::Scenario& scenario);

  // Throws core::InputError naming the action, waypoint and joint when a MoveJoint target of the
  // plan is outside the arm's joint ranges (`source` names the plan file).
  void CheckPlanJointTargets(const core::Plan& plan, const std::string& source) const;

  // One 1 ms step: controllers, then physics. Throws SimulationError on divergence (NaN,
  // instability) or contact/constraint overflow, naming the simulated time.
  void Step();
  void StepFor(double seconds);
  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }
  // The largest number of contacts and of constraint rows any step has needed so far, against the
  // model's nconmax and njmax (MuJoCo 2.2 allocates and clears buffers for the declared maximum, so
  // the maxima are sized from these peaks with a margin).
  int peak_contacts() const { return peak_contacts_; }
  int peak_constraint_rows() const { return peak_constraint_rows_; }

  ArmController& arm() { return *arm_; }
  BarrettHandController& hand() { return *hand_; }
  ArmState arm_state() const { return arm_->State(model_.get(), data_.get()); }
  HandState hand_state() const { return hand_->State(data_.get()); }
  TactileReading tactile() const { return tactile_->Read(model_.get(), data_.get()); }

  // True pose of a scenario object (its centre of mass frame O) in the world.
  core::Pose ObjectPose(const std::string& name) const;
  core::Pose BodyPose(const std::string& body) const;
  // Places a free scenario object at X_WO at rest and recomputes the derived state (positions,
  // contacts, sensors) without advancing time. Throws core::InputError for an unknown object.
  void SetObjectPose(const std::string& name, const core::Pose& X_WO);
  // The parts of the hand touching the object now, each once, in the order palm, f1, f2, f3.
  std::vector<std::string> HandPartsTouching(const std::string& object) const;
  // The external wrench on a scenario object for the steps that follow (until set again): force
  // and torque in world axes, the torque about the object's centre of mass. It is written to
  // MuJoCo's xfrc_applied of the object's body, which MuJoCo applies at the body's centre of mass
  // (xipos, in mj_xfrcAccumulate), and the composed object's inertial frame is its body frame O,
  // so no lever arm is added. Throws core::InputError for an unknown object.
  void SetObjectExternalWrench(const std::string& name, const core::Wrench& w_W);
  // The wrench as MuJoCo holds it (xfrc_applied), in the same convention.
  core::Wrench ObjectExternalWrench(const std::string& name) const;
  // Whether the model has a camera of this name.
  bool HasCamera(const std::string& name) const;
  // Wrench the hand exerts on the arm's flange, from the wrist F/T sensor, expressed in frame E
  // about E's origin, with the hand's own weight removed (ground truth for the tool wrench
  // estimate).
  core::Wrench WristWrenchE() const;
  // The wrist F/T sensor's reading at the last step: the force and the torque the arm exerts on
  // the hand at hand_ft_site, in the site's frame (force first), as MuJoCo's force and torque
  // sensors compute them. Computed when read: the model has no such sensors, because MuJoCo would
  // run its post-constraint pass (mj_rnePostConstraint) for them every step, ~3 % of a run that
  // reads them never.
  core::Wrench WristForceTorqueS() const;

  const mjModel* model() const { return model_.get(); }
  mjModel* mutable_model() { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  const ComposedScene& composed() const { return composed_; }
  const core::Scenario& scenario() const { return scenario_; }

 private:
  // Throws SimulationError naming time t and MuJoCo's warning when a warning was raised, or a
  // contact beyond a contact stand-in (StandInContactOutside).
  void ThrowOnWarning(double t);

  core::Scenario scenario_;
  ComposedScene composed_;
  ModelPtr model_;
  DataPtr data_;
  std::unique_ptr<ArmController> arm_;
  std::unique_ptr<BarrettHandController> hand_;
  std::unique_ptr<TactileSensor> tactile_;
  int ft_site_ = -1, palm_site_ = -1;
  // the joint velocities the last step's dynamics were computed with (before its integration),
  // for WristForceTorqueS
  std::vector<mjtNum> qvel_of_last_dynamics_;
  double hand_mass_ = 0;
  int hand_mount_ = -1;
  int peak_contacts_ = 0, peak_constraint_rows_ = 0;

  // Throws core::InputError naming the joint when robot.q0 is outside the arm's joint ranges.
  void RejectQ0OutsideLimits() const;
  // Why arm joint i cannot be at q (outside the model's range), or "" when it can.
  std::string JointRangeViolation(int i, double q) const;
  // Throws core::InputError naming the object when it starts inside another body.
  void RejectInitialPenetration() const;
};

}  // namespace wg::sim
