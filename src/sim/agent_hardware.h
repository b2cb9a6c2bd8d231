// The simulated real effectors behind the agent's hardware interfaces (agent/hardware.h).
#pragma once

#include "agent/hardware.h"
#include "sim/simulation.h"

namespace wg::sim {

class SimArm : public agent::ArmInterface {
 public:
  explicit SimArm(Simulation& sim) : sim_(sim) {}
  agent::ArmReading Read() const override;
  void Command(const agent::ArmSetpoint& setpoint) override;

 private:
  Simulation& sim_;
};

class SimHand : public agent::HandInterface {
 public:
  explicit SimHand(Simulation& sim) : sim_(sim) {}
  agent::HandReading Read() const override;
  void Command(const agent::HandSetpoint& setpoint) override;

 private:
  Simulation& sim_;
};

}  // namespace wg::sim
