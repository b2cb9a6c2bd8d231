#include "sim/agent_hardware.h"

namespace wg::sim {

agent::ArmReading SimArm::Read() const {
  const ArmState s = sim_.arm_state();
  agent::ArmReading r;
  r.time = sim_.time();
  r.q = s.q;
  r.qdot = s.qdot;
  r.tau_measured = s.tau_measured;
  r.tau_model = s.tau_model;
  r.X_WE = s.X_WE;
  r.J_WE = sim_.arm().JacobianE(sim_.model(), sim_.data());
  return r;
}

void SimArm::Command(const agent::ArmSetpoint& sp) {
  ArmCommand c;
  c.mode = sp.mode == agent::ArmControlMode::kJointImpedance ? ArmMode::kJointImpedance
                                                             : ArmMode::kCartesianImpedance;
  c.q_d = sp.q_d;
  c.qdot_d = sp.qdot_d;
  c.joint_stiffness = sp.joint_stiffness;
  c.joint_damping_ratio = sp.joint_damping;
  c.X_WE_d = sp.X_WE_d;
  c.twist_d = sp.twist_d;
  c.cartesian_stiffness = sp.cartesian_stiffness;
  c.cartesian_damping_ratio = sp.cartesian_damping;
  c.q_null = sp.q_null;
  c.load_mass = sp.load_mass;
  c.load_com_E = sp.load_com_E;
  sim_.arm().SetCommand(c);
}

agent::HandReading SimHand::Read() const {
  const HandState s = sim_.hand_state();
  agent::HandReading r;
  r.q = s.q;
  r.q_distal = s.q_distal;
  r.tactile = sim_.tactile().pressure;
  return r;
}

void SimHand::Command(const agent::HandSetpoint& sp) {
  HandCommand c;
  c.target = sp.target;
  c.max_velocity = sp.max_velocity;
  c.max_current = sp.max_current;
  sim_.hand().SetCommand(c);
}

}  // namespace wg::sim
