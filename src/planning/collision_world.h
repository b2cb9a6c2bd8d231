// The planner's collision world (FCL 0.7): the LWR's links and the BarrettHand's links from their
// URDF collision primitives, the workcell's static geoms from its MJCF, and the scenario's movable
// cuboids, each in two versions: exact (grasp pose and IK checks) and enlarged by planner.inflate
// (trajectory planning), as the paper did.
//
// What is checked, in this order (the first colliding pair is reported):
//   1. every moving robot link against the static geoms (the arm base link is bolted to the
//      pedestal and skipped here, as MuJoCo skips bodies welded to the world);
//   2. every robot link against every movable object that is not attached, in the version asked
//      for;
//   3. an attached object (after Grasp: it moves with E, X_WO = X_WE X_EO) against the static
//      geoms, the other objects and the arm's links, always in its exact version; hand-object
//      pairs are not checked (the hand holds it);
//   4. self-collision between robot links, except parent-child pairs (through fixed joints too),
//      any two links of the hand (its geoms never collide with each other in the simulator), and
//      the simulator's excluded pairs (CollisionWorldConfig::allowed_pairs).
// "Exact" objects are shrunk by touch_tolerance on every side, so that touching (a preshaped finger
// resting on a face, the object standing on the table at the start of T) is not a collision.
//
// Thread safety: every query is const and keeps its transforms on the stack; the FCL geometries
// are immutable and shared. Queries may run concurrently with each other, not with
// SetObjectPose.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/pose.h"
#include "core/scenario.h"
#include "planning/workcell_geometry.h"
#include "robot/arm_model.h"

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace wg::planning {

struct CollisionWorldConfig {
  double inflate = 0.01;           // [m] added to every side of the inflated objects
  double touch_tolerance = 0.002;  // [m] the exact objects are shrunk by this on every side
  // Robot link pairs never checked (besides parent-child and hand-hand), as in the simulator.
  std::vector<std::pair<std::string, std::string>> allowed_pairs = {
      {"arm_base_link", "arm_1_link"},
      {"arm_5_link", "arm_7_link"},
      {"arm_6_link", "hand_mount_link"},
      {"arm_7_link", "hand_mount_link"}};
};

struct MovableObject {
  std::string name;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // full edge lengths [m]
  core::Pose X_WO = core::Pose::Identity();
};

enum class ObjectModel { kExact, kInflated };

struct Attachment {
  int object = -1;                           // index into objects()
  core::Pose X_EO = core::Pose::Identity();  // = X_OE^-1 of the grasp
};

struct CheckOptions {
  ObjectModel objects = ObjectModel::kInflated;  // version of the objects that are not attached
  std::optional<Attachment> attached;
};

struct CollisionVerdict {
  bool collision = false;
  std::string body_a, body_b;  // the first colliding pair found
  std::string Describe() const { return collision ? body_a + " vs " + body_b : "free"; }
};

// The hand's joint values: spread, F1, F2, F3 proximal angles [rad]; distal = proximal / 3 as
// the hand's coupling makes them (breakaway is not modelled by the planner).
using HandConfig = Eigen::Vector4d;

class CollisionWorld {
 public:
  // Precondition: arm.has_hand(). Throws core::InputError (naming the URDF and the link) for a
  // mesh collision shape, for a hand without hand_spread_1/2, hand_f{1,2,3}_{proximal,distal}
  // joints, and for an object with a non-positive size or one not larger than 2 touch_tolerance.
  CollisionWorld(const robot::ArmModel& arm, const Workcell& workcell,
                 std::vector<MovableObject> objects, CollisionWorldConfig config = {});
  // The world of a scenario: its workcell file, its objects at their true initial poses and
  // planner.inflate. Throws core::InputError like ReadWorkcell and the constructor.
  static CollisionWorld FromScenario(const robot::ArmModel& arm, const core::Scenario& scenario,
                                     CollisionWorldConfig config = {});

  CollisionVerdict Check(const core::Vector7& q, const HandConfig& hand_q,
                         const CheckOptions& options = {}) const;
  bool IsFree(const core::Vector7& q, const HandConfig& hand_q,
              const CheckOptions& options = {}) const {
    return !Check(q, hand_q, options).collision;
  }

  // The hand alone, placed with E at X_WE, against one object (grasp generation and tuning).
  // Precondition: 0 <= object < objects().size(), else std::out_of_range.
  CollisionVerdict CheckHand(const core::Pose& X_WE, const HandConfig& hand_q, int object,
                             ObjectModel model = ObjectModel::kExact) const;

  // The hand alone, placed with E at X_WE, against the static workcell: a grasp whose hand would be
  // inside the table at the object's pose cannot be executed, whatever the arm does.
  CollisionVerdict CheckHandInWorkcell(const core::Pose& X_WE, const HandConfig& hand_q) const;
  const std::vector<MovableObject>& objects() const { return objects_; }
  int FindObject(const std::string& name) const;  // -1 when absent
  // Moves an object (perception updates). Not to be called while queries run.
  // Precondition: 0 <= index < objects().size(), else std::out_of_range.
  void SetObjectPose(int index, const core::Pose& X_WO);

  const robot::ArmModel& arm() const { return arm_; }
  const CollisionWorldConfig& config() const { return config_; }
  const core::Pose& X_WB() const { return X_WB_; }  // arm base in the world
  core::Pose HandPose(const core::Vector7& q) const { return X_WB_ * arm_.HandPose(q); }  // X_WE
  // The hand tree's joint-value vector for a HandConfig.
  Eigen::VectorXd HandDofs(const HandConfig& hand_q) const;
  // World poses of the robot links that carry collision geometry at a configuration, arm first,
  // then hand.
  std::vector<core::Pose> RobotBodyPoses(const core::Vector7& q, const HandConfig& hand_q) const;
  int num_static_geoms() const { return static_cast<int>(statics_.size()); }

 private:
  struct Geom {
    std::string name;
    std::shared_ptr<const fcl::CollisionGeometry<double>> shape;
    core::Pose X_BG = core::Pose::Identity();  // in its body's frame
    double radius = 0;                         // bounding sphere about G's origin; inf: halfspace
  };
  struct Body {
    std::string name;
    std::vector<Geom> geoms;
    Eigen::Vector3d center = Eigen::Vector3d::Zero();  // bounding sphere in the body frame
    double radius = 0;
    void Bound();
  };
  struct RobotBody {
    Body body;
    bool hand = false;
    int link = -1;        // index into its tree's links()
    std::string parent;   // name of the parent link (geometry or not), "" at the root
    bool welded = false;  // fixed to the world (the arm base)
  };
  struct ObjectBodies {
    Body exact, inflated;
  };

  static Geom MakeGeom(const std::string& name, const Primitive& p, const core::Pose& X_BG);
  void AddLinks(const robot::KinematicTree& tree, bool hand);
  // Collides two bodies at their world poses; the pair's geom names on a hit.
  static bool Collide(const Body& a, const core::Pose& X_Wa, const Body& b, const core::Pose& X_Wb);

  robot::ArmModel arm_;
  CollisionWorldConfig config_;
  core::Pose X_WB_ = core::Pose::Identity();
  std::vector<RobotBody> robot_;
  std::vector<std::pair<int, int>> self_pairs_;
  std::vector<Body> statics_;  // one geom each, body frame = W
  std::vector<MovableObject> objects_;
  std::vector<ObjectBodies> object_bodies_;
  int flange_link_ = -1;  // in the arm tree
  // hand dof -> (source index into HandConfig, factor)
  std::vector<std::pair<int, double>> hand_map_;
};

}  // namespace wg::planning
