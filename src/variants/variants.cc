#include "variants/variants.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/error.h"
#include "core/workcell_conventions.h"
#include "robot/barrett_hand.h"

namespace wg::variants {
namespace {

// Resolution of the drawn values, as steps per unit, so that the files read well: a value is
// rounded to k / steps (the double nearest that decimal, which prints as it), then clamped to its
// range, so the ranges hold exactly. The centre height is rounded to 1 um only.
constexpr double kLengthSteps = 1e4, kMassSteps = 1e3, kFrictionSteps = 1e2, kAngleSteps = 10,
                 kForceSteps = 10, kHeightSteps = 1e6;
constexpr int kMaxPlacementTries = 100;

// SplitMix64 (Steele, Lea, Flood 2014): decorrelates the seeds of the per-variant streams.
uint64_t Mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// mt19937_64's sequence is fixed by the standard; the doubles are made here (not by
// std::uniform_real_distribution, whose algorithm is the library's), so files are the same
// bytes with any standard library.
class Rng {
 public:
  Rng(uint64_t seed, uint64_t stream, uint64_t index) : g_(Mix(Mix(Mix(seed) ^ stream) ^ index)) {}
  double Unit() { return double(g_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double In(Range r) { return r.lo + (r.hi - r.lo) * Unit(); }
  bool Coin() { return (g_() >> 63) != 0; }
  uint32_t Seed() { return uint32_t(g_() >> 33); }  // 31 bits: a scenario seed

 private:
  std::mt19937_64 g_;
};
constexpr uint64_t kObjectStream = 0x0b1ec7, kVariantStream = 0x7a51;

double Rounded(double v, double steps) { return std::round(v * steps) / steps; }
double DrawIn(Rng& rng, Range r, double steps) {
  return std::clamp(Rounded(rng.In(r), steps), r.lo, r.hi);
}

double Rad(double deg) { return deg * M_PI / 180.0; }

// The cuboid shared by the variants of one object index, and the values its loss families use,
// drawn once per object so that those variants share grasp sets too.
struct ObjectDraw {
  Eigen::Vector3d size;
  double mass, friction, slippery_friction, heavy_mass;
};

ObjectDraw DrawObject(const core::ObjectSpec& base, const VaryOptions& o, int k) {
  Rng rng(o.seed, kObjectStream, uint64_t(k));
  ObjectDraw d;
  if (o.object_mode == ObjectMode::kPerturb) {
    for (int i = 0; i < 3; ++i) {
      const Range side{base.size(i) * (1 - kSideScale), base.size(i) * (1 + kSideScale)};
      d.size(i) = DrawIn(rng, side, kLengthSteps);
    }
    d.mass = DrawIn(rng, kPerturbMass, kMassSteps);
  } else {
    d.size =
        Eigen::Vector3d(DrawIn(rng, kNewSide, kLengthSteps), DrawIn(rng, kNewSide, kLengthSteps),
                        DrawIn(rng, kNewHeight, kLengthSteps));
    d.mass = DrawIn(rng, kNewMass, kMassSteps);
  }
  d.friction = DrawIn(rng, kFriction, kFrictionSteps);
  d.slippery_friction = DrawIn(rng, kSlipperyFriction, kFrictionSteps);
  d.heavy_mass = DrawIn(rng, kHeavyMass, kMassSteps);
  return d;
}

// The side of the square a marker on `face` may use: the shorter of the face's two edges.
double FaceSide(const std::string& face, const Eigen::Vector3d& size) {
  const int axis = face[1] - 'x';
  return std::min(size((axis + 1) % 3), size((axis + 2) % 3));
}

// Markers keep their ids and faces; a marker's size scales with its face (printed size over face
// side as in the base), at most so that the printed tag (10/8 of the black square) clears each
// edge by kMarkerMargin. Markers given by a pose move with the faces (their offset scales per
// axis) and keep their size.
std::vector<core::MarkerSpec> RescaleMarkers(const core::ObjectSpec& base,
                                             const Eigen::Vector3d& size) {
  std::vector<core::MarkerSpec> out = base.markers;
  for (core::MarkerSpec& m : out) {
    if (m.face.empty()) {
      m.X_OM.translation() = m.X_OM.translation().cwiseProduct(size.cwiseQuotient(base.size));
      continue;
    }
    const double side = FaceSide(m.face, size);
    const double scaled = m.size * side / FaceSide(m.face, base.size);
    const double fits = (side - 2 * kMarkerMargin) * 8.0 / 10.0;
    m.size = std::floor(std::min(scaled, fits) * kLengthSteps) / kLengthSteps;
    m.X_OM = core::MarkerPoseOnFace(m.face, size, "", "");
  }
  return out;
}

// Radius of the vertical cylinder around a cuboid's centre that holds it.
double FootprintRadius(const Eigen::Vector3d& size, const core::Pose& X_WO) {
  double r = 0;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5, c & 4 ? 0.5 : -0.5);
    r = std::max(r, (X_WO.linear() * corner.cwiseProduct(size)).head<2>().norm());
  }
  return r;
}

bool ClearOfOthers(const core::Scenario& base, const core::ObjectSpec& o) {
  for (const core::ObjectSpec& other : base.objects) {
    if (other.name == o.name) continue;
    const double gap = (other.X_WO.translation() - o.X_WO.translation()).head<2>().norm();
    if (gap < FootprintRadius(other.size, other.X_WO) + FootprintRadius(o.size, o.X_WO) + 0.005)
      return false;
  }
  return true;
}

// Moved up to kMaxShift horizontally (uniform over the disc, drawn one length step short so that
// rounding the position never takes it further) and turned by up to kMaxYawDeg about world z
// through its centre, resting where the base object rests (centre height to 1 um).
nlohmann::json PlaceObject(const core::ObjectSpec& base, double table_z, Rng& rng,
                           core::ObjectSpec& o) {
  const double r = (kMaxShift - 1 / kLengthSteps) * std::sqrt(rng.Unit());
  const double phi = 2 * M_PI * rng.Unit();
  const double yaw = DrawIn(rng, {-kMaxYawDeg, kMaxYawDeg}, kAngleSteps);
  const Eigen::Vector3d p0 = base.X_WO.translation();
  o.X_WO.linear() = Eigen::AngleAxisd(Rad(yaw), Eigen::Vector3d::UnitZ()) * base.X_WO.linear();
  Eigen::Vector3d p(Rounded(p0.x() + r * std::cos(phi), kLengthSteps),
                    Rounded(p0.y() + r * std::sin(phi), kLengthSteps), 0);
  p.z() = Rounded(table_z + 0.5 * o.X_WO.linear().row(2).cwiseAbs().dot(o.size), kHeightSteps);
  o.X_WO.translation() = p;
  return {{"dx", Rounded(p.x() - p0.x(), kLengthSteps)},
          {"dy", Rounded(p.y() - p0.y(), kLengthSteps)},
          {"dyaw_deg", yaw},
          {"xyz", {p.x(), p.y(), p.z()}}};
}

core::TaskPoseSpec Lift(double h) {
  core::TaskPoseSpec p;
  p.translate = Eigen::Vector3d(0, 0, h);
  return p;
}
core::TaskWrenchSpec WorldForce(const Eigen::Vector3d& f) {
  core::TaskWrenchSpec w;
  w.wrench.head<3>() = f;
  w.frame = "world";
  return w;
}
core::TaskWrenchSpec Gravity() {
  core::TaskWrenchSpec w;
  w.gravity = true;
  return w;
}
// A horizontal world vector (a force, a displacement) of length f in a direction drawn to the
// degree.
Eigen::Vector3d Horizontal(Rng& rng, double f, double& direction_deg) {
  direction_deg = std::floor(rng.In({0, 360}));
  return Eigen::Vector3d(f * std::cos(Rad(direction_deg)), f * std::sin(Rad(direction_deg)), 0);
}
nlohmann::json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// The task of a family; `o` is the variant's object (the loss families change it).
core::TaskSpec MakeTask(const std::string& family, const ObjectDraw& d, Rng& rng,
                        core::ObjectSpec& o, nlohmann::json& j) {
  core::TaskSpec t;
  t.object = o.name;
  t.wrenches = {Gravity()};
  if (family.rfind("rotate_", 0) == 0) {
    const double magnitude = DrawIn(rng, kRotateAngleDeg, kAngleSteps);
    const double angle = rng.Coin() ? magnitude : -magnitude;
    core::TaskPoseSpec turn = Lift(kRotateLift);
    turn.axis = Eigen::Vector3d::Unit(family.back() - 'x');
    turn.angle_deg = angle;
    t.poses = {Lift(kRotateLift), turn};
    j = {{"lift_m", kRotateLift}, {"axis", Vec(turn.axis)}, {"angle_deg", angle}};
    return t;
  }
  const double h = DrawIn(rng, kLift, 1e3);
  t.poses = {Lift(h)};
  j = {{"lift_m", h}};
  if (family == "carry") {
    // lifted first, so that the object leaves the table before it moves across it
    const double distance = DrawIn(rng, kCarryDistance, kLengthSteps);
    double direction_deg = 0;
    core::TaskPoseSpec moved = Lift(h);
    const Eigen::Vector3d d = Horizontal(rng, distance, direction_deg);
    moved.translate.head<2>() << Rounded(d.x(), kLengthSteps), Rounded(d.y(), kLengthSteps);
    t.poses.push_back(moved);
    j["carry_m"] = distance;
    j["direction_deg"] = direction_deg;
    j["translate"] = Vec(moved.translate);
  }
  if (family == "push" || family == "pull") {
    const double f = DrawIn(rng, family == "push" ? kPushForce : kPullForce, kForceSteps);
    double direction_deg = -90;  // pull: downward (elevation -90), else horizontal
    const bool down = family == "pull" && rng.Coin();
    const Eigen::Vector3d force =
        down ? Eigen::Vector3d(0, 0, -f) : Horizontal(rng, f, direction_deg);
    t.wrenches.push_back(WorldForce(force));
    j["force_n"] = f;
    j["force"] = Vec(force);
    j["direction"] = down ? "down" : "horizontal";
    if (!down) j["direction_deg"] = direction_deg;
  } else if (family == "slippery") {
    o.friction = std::min(d.slippery_friction, SlipperyFrictionBound(o.mass));
    j["friction"] = o.friction;
  } else if (family == "heavy") {
    o.mass = d.heavy_mass;
    j["mass"] = o.mass;
  }
  return t;
}

void CheckOptions(const core::Scenario& base, const VaryOptions& o) {
  if (o.n < 1) throw core::InputError("--n", "", "must be at least 1, got " + std::to_string(o.n));
  if (o.objects < 0 || o.objects > o.n)
    throw core::InputError("--objects", "", "must be within 1 .. --n");
  if (o.families.empty()) throw core::InputError("--families", "", "names no family");
  for (const std::string& f : o.families)
    if (std::find(KnownFamilies().begin(), KnownFamilies().end(), f) == KnownFamilies().end()) {
      std::string known;
      for (const std::string& k : KnownFamilies()) known += (known.empty() ? "" : ", ") + k;
      throw core::InputError("--families", "", "unknown family '" + f + "' (use " + known + ")");
    }
  if (!base.task) throw core::InputError(base.file, "task", "the base scenario has no task");
}

std::string Name(const std::string& family, int i) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "_%04d", i);
  return family + buf;
}

Variant MakeVariant(const core::Scenario& base, const VaryOptions& o, int i, const ObjectDraw& d) {
  Variant v;
  v.family = o.families[size_t(i) % o.families.size()];
  v.name = Name(v.family, i);
  v.object_index = i % (o.objects > 0 ? o.objects : o.n);
  const core::ObjectSpec& base_object = *base.FindObject(base.task->object);
  Rng rng(o.seed, kVariantStream, uint64_t(i));
  core::Scenario& s = v.scenario;
  s = base;
  s.name = v.name;
  s.seed = int(rng.Seed());
  core::ObjectSpec& obj = *std::find_if(s.objects.begin(), s.objects.end(),
                                        [&](const auto& x) { return x.name == base_object.name; });
  obj.size = d.size;
  obj.mass = d.mass;
  obj.friction = d.friction;
  obj.markers = RescaleMarkers(base_object, d.size);
  nlohmann::json pose;
  for (int tries = 0;; ++tries) {
    pose = PlaceObject(base_object, TableTopZ(base_object), rng, obj);
    if (ClearOfOthers(base, obj)) break;
    if (tries == kMaxPlacementTries)
      throw core::InputError(base.file, "objects",
                             "no placement of " + v.name + " clear of the other objects");
  }
  nlohmann::json task;
  s.task = MakeTask(v.family, d, rng, obj, task);
  s.task->tolerance = base.task->tolerance;  // the accuracy the base asks of its task
  const bool fail = ExpectedToFail(v.family);
  core::ExpectSpec expect;
  expect.outcome = fail ? "failure" : "success";
  expect.held = !fail;
  s.expect = expect;
  v.index = {{"name", v.name},
             {"family", v.family},
             {"expected", s.expect->outcome},
             {"seed", s.seed},
             {"object",
              {{"index", v.object_index},
               {"size", Vec(obj.size)},
               {"mass", obj.mass},
               {"friction", obj.friction}}},
             {"pose", pose},
             {"task", task}};
  return v;
}

}  // namespace

double SlipperyFrictionBound(double mass) {
  const double squeeze = robot::barrett::kFingers * robot::barrett::kMaxFingertipForce;
  return std::floor(mass * core::kGravity / squeeze * kFrictionSteps) / kFrictionSteps;
}

const std::vector<std::string>& KnownFamilies() {
  static const std::vector<std::string> f = {"lift",  "rotate_x", "rotate_y", "push", "rotate_z",
                                             "carry", "slippery", "heavy",    "pull"};
  return f;
}
const std::vector<std::string>& DefaultFamilies() {
  static const std::vector<std::string> f = {"lift", "rotate_x", "rotate_y", "push"};
  return f;
}
bool ExpectedToFail(const std::string& family) {
  return family == "slippery" || family == "heavy" || family == "pull";
}

std::string RangesText() {
  char buf[1600];
  std::snprintf(
      buf, sizeof buf,
      "object, perturb mode: each side of the base object x [%g, %g], mass %g-%g kg, friction "
      "%g-%g\n"
      "object, new mode: %g-%g x %g-%g x %g-%g m, mass %g-%g kg, friction %g-%g\n"
      "pose: moved up to %g m horizontally (uniform over the disc) and turned %g..%g deg about "
      "world z from the base pose, resting where the base object rests (the table top is the base "
      "object's lowest point)\n"
      "markers: the base's ids and faces, each scaled with its face, the printed tag at least %g "
      "mm inside each edge\n"
      "lift: up %g-%g m\n"
      "rotate_x, rotate_y, rotate_z: up %g m, then the same plus %g..%g or %g..%g deg about world "
      "x (y, z) through the object centre\n"
      "push: up %g-%g m with gravity and one %g-%g N horizontal world force (direction 0-359 deg)\n"
      "carry: up %g-%g m, then moved %g-%g m horizontally at that height (direction 0-359 deg)\n"
      "slippery (expected failure): as lift, friction %g-%g, and at most what lets %d fingertips "
      "at %g N carry less than the weight\n"
      "heavy (expected failure): as lift, mass %g-%g kg\n"
      "pull (expected failure): as lift plus a %g-%g N world force, downward or horizontal\n",
      1 - kSideScale, 1 + kSideScale, kPerturbMass.lo, kPerturbMass.hi, kFriction.lo, kFriction.hi,
      kNewSide.lo, kNewSide.hi, kNewSide.lo, kNewSide.hi, kNewHeight.lo, kNewHeight.hi, kNewMass.lo,
      kNewMass.hi, kFriction.lo, kFriction.hi, kMaxShift, -kMaxYawDeg, kMaxYawDeg,
      kMarkerMargin * 1e3, kLift.lo, kLift.hi, kRotateLift, -kRotateAngleDeg.hi,
      -kRotateAngleDeg.lo, kRotateAngleDeg.lo, kRotateAngleDeg.hi, kLift.lo, kLift.hi,
      kPushForce.lo, kPushForce.hi, kLift.lo, kLift.hi, kCarryDistance.lo, kCarryDistance.hi,
      kSlipperyFriction.lo, kSlipperyFriction.hi, robot::barrett::kFingers,
      robot::barrett::kMaxFingertipForce, kHeavyMass.lo, kHeavyMass.hi, kPullForce.lo,
      kPullForce.hi);
  return buf;
}

std::string ObjectModeName(ObjectMode mode) {
  return mode == ObjectMode::kPerturb ? "perturb" : "new";
}

double LowestPointZ(const Eigen::Vector3d& size, const core::Pose& X_WO) {
  // half the vertical extent: sum over the box's axes of |z component| x half edge
  const double half_extent = 0.5 * X_WO.linear().row(2).cwiseAbs().dot(size);
  return X_WO.translation().z() - half_extent;
}

double TableTopZ(const core::ObjectSpec& object) { return LowestPointZ(object.size, object.X_WO); }

std::vector<Variant> GenerateVariants(const core::Scenario& base, const VaryOptions& options) {
  CheckOptions(base, options);
  const int k = options.objects > 0 ? options.objects : options.n;
  const core::ObjectSpec& object = *base.FindObject(base.task->object);
  std::vector<ObjectDraw> draws;
  for (int i = 0; i < k; ++i) draws.push_back(DrawObject(object, options, i));
  std::vector<Variant> out;
  for (int i = 0; i < options.n; ++i) out.push_back(MakeVariant(base, options, i, draws[i % k]));
  return out;
}

}  // namespace wg::variants
