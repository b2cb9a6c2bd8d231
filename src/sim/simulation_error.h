// The error that ends a simulation, in a header of its own (without MuJoCo), so that the command
// line can tell it from other internal errors.
#pragma once

#include <stdexcept>

namespace wg::sim {

// The physics diverged or overflowed its buffers (MuJoCo's warning after a step): the simulation
// cannot continue meaningfully, and nothing computed from it is a result. Thrown by
// Simulation::Step and HandSimulation::Step, naming the simulated time.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace wg::sim
