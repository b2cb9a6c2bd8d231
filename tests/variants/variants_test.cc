// The variant generator: deterministic per seed, every variant loads with the strict reader, the
// documented ranges hold, objects rest on the table and markers fit their faces.
#include "variants/variants.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/scenario.h"
#include "robot/barrett_hand.h"

namespace wg::variants {
namespace {

namespace fs = std::filesystem;

const std::string kBase = std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml";

struct TempDir {
  fs::path path =
      fs::temp_directory_path() / ("wg_variants_" + std::to_string(getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

std::map<std::string, std::string> ReadAll(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    files[e.path().filename().string()] = ss.str();
  }
  return files;
}

std::map<std::string, std::string> Write(const VaryOptions& o, const fs::path& dir) {
  const core::Scenario base = core::LoadScenario(kBase);
  WriteVariants(base, kBase, o, GenerateVariants(base, o), dir.string());
  return ReadAll(dir);
}

VaryOptions AllFamilies(int n, uint64_t seed, ObjectMode mode) {
  VaryOptions o;
  o.n = n;
  o.seed = seed;
  o.families = KnownFamilies();
  o.object_mode = mode;
  return o;
}

TEST(Variants, SameSeedSameBytesOtherSeedOtherBytes) {
  TempDir a, b, c;
  const VaryOptions o = AllFamilies(14, 7, ObjectMode::kPerturb);
  const auto first = Write(o, a.path), again = Write(o, b.path);
  EXPECT_EQ(first.size(), 14u + 2u);  // the variants, variants.json and the workcell
  EXPECT_EQ(first, again);
  VaryOptions other = o;
  other.seed = 8;
  const auto third = Write(other, c.path);
  ASSERT_EQ(third.size(), first.size());
  for (const auto& [name, text] : first)
    if (name != "workcell.xml" && name != "variants.json") {
      EXPECT_NE(third.at(name), text) << name;
    }
}

TEST(Variants, APrefixOfALongerSetIsTheSame) {
  const core::Scenario base = core::LoadScenario(kBase);
  VaryOptions o = AllFamilies(5, 3, ObjectMode::kNew);
  o.objects = 5;
  const auto few = GenerateVariants(base, o);
  o.n = 9;
  const auto more = GenerateVariants(base, o);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(few[i].index.dump(), more[i].index.dump());
}

void ExpectIn(double v, Range r, const std::string& what) {
  EXPECT_GE(v, r.lo) << what;
  EXPECT_LE(v, r.hi) << what;
}

// The invariants every variant of `base` must satisfy, on the scenario as loaded from its file.
void CheckVariant(const core::Scenario& base, const core::Scenario& v, const nlohmann::json& entry,
                  ObjectMode mode) {
  const core::ObjectSpec& b = *base.FindObject("box");
  const core::ObjectSpec& o = *v.FindObject("box");
  const std::string family = entry["family"];
  SCOPED_TRACE(v.name);
  EXPECT_EQ(v.name + ".yaml", entry["file"].get<std::string>());
  for (int i = 0; i < 3; ++i) {
    if (mode == ObjectMode::kPerturb)
      ExpectIn(o.size(i), {b.size(i) * (1 - kSideScale), b.size(i) * (1 + kSideScale)}, "side");
    else
      ExpectIn(o.size(i), i < 2 ? kNewSide : kNewHeight, "side");
  }
  if (family == "heavy")
    ExpectIn(o.mass, kHeavyMass, "heavy mass");
  else
    ExpectIn(o.mass, mode == ObjectMode::kPerturb ? kPerturbMass : kNewMass, "mass");
  ExpectIn(o.friction, family == "slippery" ? kSlipperyFriction : kFriction, "friction");
  if (family == "slippery") {
    // a loss by construction: the hand's hardest squeeze carries less than the box's weight
    const double carried =
        o.friction * robot::barrett::kFingers * robot::barrett::kMaxFingertipForce;
    EXPECT_LE(carried, o.mass * 9.81) << "friction " << o.friction << ", mass " << o.mass;
  }
  // pose: within the shift and yaw of the base, upright as the base, resting on its table
  const Eigen::Vector3d d = o.X_WO.translation() - b.X_WO.translation();
  EXPECT_LE(d.head<2>().norm(), kMaxShift + 1e-12);
  const Eigen::Matrix3d R = o.X_WO.linear() * b.X_WO.linear().transpose();
  EXPECT_NEAR(R(2, 2), 1, 1e-12) << "only a turn about world z";
  EXPECT_LE(std::abs(std::atan2(R(1, 0), R(0, 0))) * 180 / M_PI, kMaxYawDeg + 1e-9);
  EXPECT_NEAR(LowestPointZ(o.size, o.X_WO), 0.75, 1e-6) << "the shipped table top is at 0.75 m";
  // markers: the base's ids and faces, the printed tag inside the face with the margin
  ASSERT_EQ(o.markers.size(), b.markers.size());
  for (size_t k = 0; k < o.markers.size(); ++k) {
    EXPECT_EQ(o.markers[k].id, b.markers[k].id);
    EXPECT_EQ(o.markers[k].face, b.markers[k].face);
    const int axis = o.markers[k].face[1] - 'x';
    const double side = std::min(o.size((axis + 1) % 3), o.size((axis + 2) % 3));
    EXPECT_LE(o.markers[k].size * 10 / 8, side - 2 * kMarkerMargin + 1e-12);
    EXPECT_GT(o.markers[k].size, 0.02) << "still a detectable tag";
  }
  // the task of the family
  const core::TaskSpec& t = *v.task;
  ASSERT_TRUE(v.expect);
  EXPECT_EQ(v.expect->outcome, ExpectedToFail(family) ? "failure" : "success");
  EXPECT_EQ(v.expect->held, !ExpectedToFail(family));
  EXPECT_EQ(entry["expected"], v.expect->outcome);
  if (family.rfind("rotate_", 0) == 0) {
    ASSERT_EQ(t.poses.size(), 2u);
    EXPECT_EQ(t.poses[0].translate, Eigen::Vector3d(0, 0, kRotateLift));
    EXPECT_EQ(t.poses[1].translate, Eigen::Vector3d(0, 0, kRotateLift));
    const Eigen::Vector3d axis = family == "rotate_x"   ? Eigen::Vector3d::UnitX()
                                 : family == "rotate_y" ? Eigen::Vector3d::UnitY()
                                                        : Eigen::Vector3d::UnitZ();
    EXPECT_EQ(t.poses[1].axis, axis);
    ExpectIn(std::abs(t.poses[1].angle_deg), kRotateAngleDeg, "angle");
    ASSERT_EQ(t.wrenches.size(), 1u);
    return;
  }
  if (family == "carry") {
    // lifted straight up, then moved across at the same height
    ASSERT_EQ(t.poses.size(), 2u);
    EXPECT_EQ(t.poses[0].translate.head<2>(), Eigen::Vector2d::Zero());
    ExpectIn(t.poses[0].translate.z(), kLift, "lift");
    EXPECT_EQ(t.poses[1].translate.z(), t.poses[0].translate.z());
    // each component rounded to 0.1 mm
    ExpectIn(t.poses[1].translate.head<2>().norm(),
             {kCarryDistance.lo - 1e-4, kCarryDistance.hi + 1e-4}, "carry");
    EXPECT_EQ(t.poses[0].angle_deg, 0);
    EXPECT_EQ(t.poses[1].angle_deg, 0);
    ASSERT_EQ(t.wrenches.size(), 1u);
    EXPECT_TRUE(t.wrenches[0].gravity);
    return;
  }
  ASSERT_EQ(t.poses.size(), 1u);
  EXPECT_EQ(t.poses[0].angle_deg, 0);
  EXPECT_EQ(t.poses[0].translate.head<2>(), Eigen::Vector2d::Zero());
  ExpectIn(t.poses[0].translate.z(), kLift, "lift");
  EXPECT_TRUE(t.wrenches[0].gravity);
  if (family != "push" && family != "pull") {
    EXPECT_EQ(t.wrenches.size(), 1u);
    return;
  }
  ASSERT_EQ(t.wrenches.size(), 2u);
  const Eigen::Vector3d f = t.wrenches[1].wrench.head<3>();
  EXPECT_EQ(t.wrenches[1].frame, "world");
  EXPECT_EQ(t.wrenches[1].wrench.tail<3>(), Eigen::Vector3d::Zero());
  ExpectIn(f.norm(), family == "push" ? kPushForce : kPullForce, "force");
  const bool horizontal = std::abs(f.z()) < 1e-12, down = f.head<2>().norm() < 1e-12 && f.z() < 0;
  EXPECT_TRUE(family == "push" ? horizontal : horizontal || down) << f.transpose();
}

void CheckSet(ObjectMode mode, uint64_t seed) {
  TempDir dir;
  VaryOptions o = AllFamilies(200, seed, mode);
  o.objects = 20;
  Write(o, dir.path);
  const core::Scenario base = core::LoadScenario(kBase);
  std::ifstream in(dir.path / "variants.json");
  const nlohmann::json index = nlohmann::json::parse(in);
  ASSERT_EQ(index["variants"].size(), 200u);
  std::map<std::string, int> per_family;
  std::map<int, std::set<std::string>> sizes_per_object;
  for (const auto& entry : index["variants"]) {
    const core::Scenario v =
        core::LoadScenario((dir.path / entry["file"].get<std::string>()).string());
    CheckVariant(base, v, entry, mode);
    ++per_family[entry["family"]];
    sizes_per_object[entry["object"]["index"]].insert(entry["object"]["size"].dump());
    EXPECT_TRUE(fs::equivalent(v.workcell, dir.path / "workcell.xml"));
  }
  // variant i has family i mod |families|
  for (const std::string& f : KnownFamilies())
    EXPECT_GE(per_family[f], 200 / int(KnownFamilies().size())) << f;
  EXPECT_EQ(sizes_per_object.size(), 20u);
  for (const auto& [k, sizes] : sizes_per_object) EXPECT_EQ(sizes.size(), 1u) << "object " << k;
}

TEST(Variants, TwoHundredPerturbedVariantsLoadAndKeepTheirRanges) {
  CheckSet(ObjectMode::kPerturb, 11);
}
TEST(Variants, TwoHundredNewObjectVariantsLoadAndKeepTheirRanges) {
  CheckSet(ObjectMode::kNew, 12);
}

TEST(Variants, RestsWhereATiltedBaseRests) {
  // a base lying on its side: the table top is its lowest point, not its centre minus z/2
  core::Scenario base = core::LoadScenario(kBase);
  core::ObjectSpec& b = base.objects[0];
  b.X_WO.linear() = core::RotationFromRpy(M_PI / 2, 0, 0.3);
  b.X_WO.translation().z() = 0.75 + 0.03;
  b.markers.clear();
  EXPECT_NEAR(TableTopZ(b), 0.75, 1e-12);
  VaryOptions o = AllFamilies(30, 5, ObjectMode::kPerturb);
  for (const Variant& v : GenerateVariants(base, o)) {
    const core::ObjectSpec& obj = v.scenario.objects[0];
    EXPECT_NEAR(LowestPointZ(obj.size, obj.X_WO), 0.75, 1e-6);
  }
}

// The bound takes the friction of a light box below the range's top (0.30 kg: 2.94 N of weight
// over 45 N of squeeze, 0.065, rounded down) and leaves a heavier one's draws alone (0.8 kg:
// 0.174).
TEST(Variants, ASlipperyBoxSlipsFromTheHardestSqueeze) {
  EXPECT_DOUBLE_EQ(SlipperyFrictionBound(0.3), 0.06);
  EXPECT_DOUBLE_EQ(SlipperyFrictionBound(0.8), 0.17);
  EXPECT_GT(SlipperyFrictionBound(kPerturbMass.hi), kSlipperyFriction.hi);
  EXPECT_GT(SlipperyFrictionBound(kPerturbMass.lo), kSlipperyFriction.lo);
}

TEST(Variants, KeepTheBaseTaskTolerance) {
  core::Scenario base = core::LoadScenario(kBase);
  base.task->tolerance = {0.001, 0.2};
  for (const Variant& v : GenerateVariants(base, AllFamilies(9, 3, ObjectMode::kNew))) {
    EXPECT_EQ(v.scenario.task->tolerance.m, 0.001) << v.name;
    EXPECT_EQ(v.scenario.task->tolerance.deg, 0.2) << v.name;
  }
}

TEST(Variants, BadOptionsAndForeignFilesAreRefused) {
  const core::Scenario base = core::LoadScenario(kBase);
  VaryOptions o;
  o.families = {"lift", "fly"};
  EXPECT_THROW(GenerateVariants(base, o), core::InputError);
  o = VaryOptions{};
  o.n = 3;
  o.objects = 4;
  EXPECT_THROW(GenerateVariants(base, o), core::InputError);
  TempDir dir;
  std::ofstream(dir.path / "other.yaml") << "name: x\n";
  o.objects = 0;
  try {
    WriteVariants(base, kBase, o, GenerateVariants(base, o), dir.path.string());
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("other.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wg::variants
