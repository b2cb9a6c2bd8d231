// Scenario variants: a pure, seeded generator of scenarios near a base scenario, for measuring the
// agent on scenarios it has never seen (`wrenchgrasp scenarios vary`, `bench agent`). A variant
// keeps the base's workcell, robot, camera, planner and verification; it changes the task object
// (size, mass, friction; markers rescaled to fit their faces), the object's pose on the table and
// the task (its family). Every variant is valid by construction: the object rests on the table
// where the base object rests, markers fit their faces, values lie within the stated ranges.
// Deterministic per seed: variant i depends only on (seed, i) and its object on (seed, i mod K).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/scenario.h"

namespace wg::variants {

// The ranges (closed intervals; lengths [m], masses [kg], angles [deg], forces [N]).
struct Range {
  double lo, hi;
};
inline constexpr double kSideScale = 0.15;             // perturb: each side x [1 - s, 1 + s]
inline constexpr Range kPerturbMass{0.3, 0.8};         // perturb
inline constexpr Range kNewSide{0.045, 0.08};          // new: x and y sides
inline constexpr Range kNewHeight{0.15, 0.24};         // new: z side
inline constexpr Range kNewMass{0.3, 1.0};             // new
inline constexpr Range kFriction{0.5, 1.0};            // both modes
inline constexpr double kMaxShift = 0.04;              // horizontal move from the base pose [m]
inline constexpr double kMaxYawDeg = 40;               // yaw change about world z
inline constexpr Range kLift{0.05, 0.12};              // lift, push and the loss families
inline constexpr double kRotateLift = 0.05;            // rotate_x, rotate_y, rotate_z: lift first
inline constexpr Range kRotateAngleDeg{45, 90};        // |angle|, either sign
inline constexpr Range kCarryDistance{0.05, 0.12};     // carry: horizontal, after the lift
inline constexpr Range kPushForce{5, 12};              // push: horizontal, world frame
inline constexpr Range kSlipperyFriction{0.05, 0.15};  // slippery
inline constexpr Range kHeavyMass{4, 8};               // heavy
inline constexpr Range kPullForce{60, 120};            // pull: downward or horizontal
inline constexpr double kMarkerMargin = 0.001;  // the printed tag clears each face edge by this

// slippery: the friction is also at most the coefficient at which the hand's hardest squeeze,
// every fingertip at robot::barrett::kMaxFingertipForce, carries less than the object's weight,
// rounded down to 0.01. Without it a light box at the top of kSlipperyFriction was held (0.30 kg at
// 0.15, lifted with 34 N of squeeze): a loss that was not one.
double SlipperyFrictionBound(double mass);

// lift, rotate_x, rotate_y, push, rotate_z, carry (expected to succeed), slippery, heavy, pull
// (expected to fail).
const std::vector<std::string>& KnownFamilies();
const std::vector<std::string>& DefaultFamilies();  // lift, rotate_x, rotate_y, push
bool ExpectedToFail(const std::string& family);
// The ranges above as text, one line each, for --help and the READMEs' tables.
std::string RangesText();

enum class ObjectMode { kPerturb, kNew };

struct VaryOptions {
  int n = 1;          // variants
  uint64_t seed = 1;  // the generator's seed
  int objects = 0;    // K distinct cuboids shared round-robin (variant i uses i mod K); 0: K = n
  ObjectMode object_mode = ObjectMode::kPerturb;
  std::vector<std::string> families = DefaultFamilies();  // variant i has family i mod |families|
};

struct Variant {
  std::string name;  // <family>_<NNNN>: the scenario's name and the file's stem
  std::string family;
  int object_index = 0;
  core::Scenario scenario;  // workcell as the base's; the writer decides how to refer to it
  nlohmann::json index;     // its entry of variants.json (without "file")
};

// The height of the table top: the base task object's lowest point, from its pose and size
// (the base object is taken to rest on the table).
double TableTopZ(const core::ObjectSpec& object);
// The lowest point of a cuboid of `size` at X_WO.
double LowestPointZ(const Eigen::Vector3d& size, const core::Pose& X_WO);

// Throws core::InputError (source "--families", "--n", ...) for bad options or a base without a
// task; the base is the scenario as loaded (core::LoadScenario).
std::vector<Variant> GenerateVariants(const core::Scenario& base, const VaryOptions& options);

// What `scenarios vary` writes into `dir`: a copy of the base's workcell file (so the folder is
// self-contained and can be moved, e.g. to a cluster's shared folder), one <name>.yaml per variant
// referring to it, and variants.json (the index), each through core::AtomicFile. Throws
// core::InputError when `dir` holds scenario files (*.yaml) that are not of this set, so that a
// benchmark of the folder never mixes two sets.
void WriteVariants(const core::Scenario& base, const std::string& base_path,
                   const VaryOptions& options, const std::vector<Variant>& variants,
                   const std::string& dir);

std::string ObjectModeName(ObjectMode mode);

}  // namespace wg::variants
