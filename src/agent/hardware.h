// The interfaces between the agent's virtual effectors/receptor and the real effectors/receptor
// (the paper's E_man, E_gr, R_cam). sim/ implements them on MuJoCo; tests implement them with
// fakes.
#pragma once

#include <Eigen/Core>

#include "core/camera.h"
#include "core/image.h"
#include "core/pose.h"
#include "robot/tactile_pads.h"

namespace wg::agent {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Vector7 = Eigen::Matrix<double, 7, 1>;
// palm, F1, F2, F3 x 24 cells [N/cm^2]
using TactileVector = Eigen::Matrix<double, robot::tactile::kTactileCells, 1>;

struct ArmReading {
  double time = 0;
  Vector7 q = Vector7::Zero(), qdot = Vector7::Zero();
  Vector7 tau_measured = Vector7::Zero();  // joint torque sensors
  // the controller's model torque (gravity, Coriolis, the hand, the load data of the setpoint)
  Vector7 tau_model = Vector7::Zero();
  core::Pose X_WE = core::Pose::Identity();
  Eigen::Matrix<double, 6, 7> J_WE = Eigen::Matrix<double, 6, 7>::Zero();  // [v; omega] of E, world
};

enum class ArmControlMode { kJointImpedance, kCartesianImpedance };

struct ArmSetpoint {
  ArmControlMode mode = ArmControlMode::kJointImpedance;
  Vector7 q_d = Vector7::Zero(), qdot_d = Vector7::Zero();
  Vector7 joint_stiffness = Vector7::Constant(1000);
  double joint_damping = 0.7;
  core::Pose X_WE_d = core::Pose::Identity();
  Vector6 twist_d = Vector6::Zero();
  Vector6 cartesian_stiffness = Vector6::Constant(1000);
  double cartesian_damping = 0.7;
  Vector7 q_null = Vector7::Zero();
  // The controller's load data (KUKA's tool load): a mass held by the hand with its centre of
  // mass in E, whose gravity torques the controller's model adds to its own, in every mode.
  double load_mass = 0;  // [kg]
  Eigen::Vector3d load_com_E = Eigen::Vector3d::Zero();
};

class ArmInterface {
 public:
  virtual ~ArmInterface() = default;
  virtual ArmReading Read() const = 0;
  virtual void Command(const ArmSetpoint& setpoint) = 0;
};

struct HandReading {
  Eigen::Vector4d q = Eigen::Vector4d::Zero();  // spread, F1, F2, F3 proximal [rad]
  Eigen::Vector3d q_distal = Eigen::Vector3d::Zero();
  TactileVector tactile = TactileVector::Zero();
};

struct HandSetpoint {
  Eigen::Vector4d target = Eigen::Vector4d::Zero();
  Eigen::Vector4d max_velocity = Eigen::Vector4d::Constant(2.0);
  Eigen::Vector4d max_current = Eigen::Vector4d::Constant(1.5);
};

class HandInterface {
 public:
  virtual ~HandInterface() = default;
  virtual HandReading Read() const = 0;
  virtual void Command(const HandSetpoint& setpoint) = 0;
};

// The stand-alone camera: an image on request, with its intrinsics and pose.
class CameraInterface {
 public:
  virtual ~CameraInterface() = default;
  virtual core::Image Capture() = 0;
  virtual core::CameraIntrinsics Intrinsics() const = 0;
  virtual core::Pose CameraPose() const = 0;  // X_WC, optical frame (x right, y down, z forward)
};

}  // namespace wg::agent
