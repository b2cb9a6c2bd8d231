// The key of a grasp set (ObjectKey's hashes and the cache file name) changes with every input that
// shapes its grasps: the hand model file, the composed hand-only scene, each constant of the hand
// controller, each generator parameter and the generator version. A set made with other inputs
// must never be picked up as if it were current. No simulation: keys are computed from text.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "common/paper_cuboid.h"
#include "grasp/grasp_database.h"
#include "sim/barrett_hand.h"
#include "sim/grasp_generator.h"

namespace wg::sim {
namespace {

core::ObjectSpec Box() { return testing::PaperCuboid(); }

// The keyed items of a key, as one string; two keys select the same stored set iff these agree.
std::string Keyed(const grasp::ObjectKey& k) {
  return k.hand_hash + " " + k.params_hash + " " + grasp::GraspSetFileName(k);
}

void ExpectNewKey(const GraspSetInputs& changed, const grasp::ObjectKey& base,
                  const std::string& what) {
  const grasp::ObjectKey k = MakeObjectKey(Box(), changed);
  EXPECT_NE(grasp::GraspSetFileName(k), grasp::GraspSetFileName(base)) << what;
  EXPECT_TRUE(k.hand_hash != base.hand_hash || k.params_hash != base.params_hash) << what;
}

TEST(GraspSetKey, IsStableForTheSameInputs) {
  const GraspSetInputs in = CurrentGraspSetInputs(GeneratorParams());
  EXPECT_FALSE(in.hand_model.empty());
  EXPECT_NE(in.hand_scene.find("hand_mocap_weld"), std::string::npos);
  EXPECT_EQ(in.generator_version, kGeneratorVersion);
  EXPECT_EQ(Keyed(MakeObjectKey(Box(), in)), Keyed(MakeObjectKey(Box(), GeneratorParams())));
  EXPECT_EQ(Keyed(MakeObjectKey(Box(), in)), Keyed(MakeObjectKey(Box(), in)));
  // the stored params_json names the generator version, so `grasps list` shows it
  EXPECT_NE(MakeObjectKey(Box(), in).params_json.find("\"generator_version\":" +
                                                      std::to_string(kGeneratorVersion)),
            std::string::npos);
}

TEST(GraspSetKey, ChangesWithTheHandModelAndTheComposedScene) {
  const GraspSetInputs in = CurrentGraspSetInputs(GeneratorParams());
  const grasp::ObjectKey base = MakeObjectKey(Box(), in);
  GraspSetInputs c = in;
  c.hand_model += " ";
  ExpectNewKey(c, base, "hand model file");
  c = in;
  c.hand_scene.replace(c.hand_scene.find("solref=\"0.002 1\""), 16, "solref=\"0.003 1\"");
  ExpectNewKey(c, base, "hand-only scene");
}

TEST(GraspSetKey, ChangesWithEachHandControllerConstant) {
  const GraspSetInputs in = CurrentGraspSetInputs(GeneratorParams());
  const grasp::ObjectKey base = MakeObjectKey(Box(), in);
  // HandControllerParams holds doubles only (Serialise's static_assert): change each in turn
  constexpr size_t kFields = sizeof(HandControllerParams) / sizeof(double);
  static_assert(kFields >= 13, "every gain, limit, breakaway and brake constant");
  for (size_t i = 0; i < kFields; ++i) {
    GraspSetInputs c = in;
    double fields[kFields];
    std::memcpy(fields, &c.params.hand, sizeof(fields));
    fields[i] = fields[i] * 1.01 + 1e-6;
    std::memcpy(&c.params.hand, fields, sizeof(fields));
    EXPECT_NE(c.params.hand.Serialise(), in.params.hand.Serialise()) << "field " << i;
    ExpectNewKey(c, base, "controller field " + std::to_string(i));
  }
}

TEST(GraspSetKey, ChangesWithEachGeneratorParameterAndTheVersion) {
  const GraspSetInputs in = CurrentGraspSetInputs(GeneratorParams());
  const grasp::ObjectKey base = MakeObjectKey(Box(), in);
  const std::vector<std::pair<const char*, std::function<void(GeneratorParams&)>>> changes = {
      {"spacing", [](GeneratorParams& p) { p.spacing = 0.031; }},
      {"rolls_deg", [](GeneratorParams& p) { p.rolls_deg.back() = 136; }},
      {"preshapes", [](GeneratorParams& p) { p.preshapes[1](1) = 0.51; }},
      {"standoffs", [](GeneratorParams& p) { p.standoffs[0] = 0.041; }},
      {"start_clearance", [](GeneratorParams& p) { p.start_clearance *= 1.1; }},
      {"sweep_step", [](GeneratorParams& p) { p.sweep_step *= 1.1; }},
      {"approach_speed", [](GeneratorParams& p) { p.approach_speed *= 1.1; }},
      {"backoff_speed", [](GeneratorParams& p) { p.backoff_speed *= 1.1; }},
      {"settle_time", [](GeneratorParams& p) { p.settle_time *= 1.1; }},
      {"close_velocity", [](GeneratorParams& p) { p.close_velocity *= 1.1; }},
      {"close_current", [](GeneratorParams& p) { p.close_current *= 1.1; }},
      {"stall_speed", [](GeneratorParams& p) { p.stall_speed *= 1.1; }},
      {"stall_time", [](GeneratorParams& p) { p.stall_time *= 1.1; }},
      {"close_timeout", [](GeneratorParams& p) { p.close_timeout *= 1.1; }},
      {"min_contact_force", [](GeneratorParams& p) { p.min_contact_force *= 1.1; }},
      {"merge_distance", [](GeneratorParams& p) { p.merge_distance *= 1.1; }},
      {"cone_edges", [](GeneratorParams& p) { p.cone_edges += 1; }},
  };
  for (const auto& [name, change] : changes) {
    GraspSetInputs c = in;
    change(c.params);
    ExpectNewKey(c, base, name);
  }
  GraspSetInputs c = in;
  c.generator_version += 1;
  ExpectNewKey(c, base, "generator version");
}

TEST(GraspSetKey, ChangesWithTheObjectsSizeAndFrictionButNotItsMass) {
  const GraspSetInputs in = CurrentGraspSetInputs(GeneratorParams());
  const grasp::ObjectKey base = MakeObjectKey(Box(), in);
  core::ObjectSpec o = Box();
  o.size.z() = 0.21;
  EXPECT_NE(grasp::GraspSetFileName(MakeObjectKey(o, in)), grasp::GraspSetFileName(base));
  o = Box();
  o.friction = 0.7;
  EXPECT_NE(grasp::GraspSetFileName(MakeObjectKey(o, in)), grasp::GraspSetFileName(base));
  o = Box();
  o.mass = 2;  // generation has no gravity
  EXPECT_EQ(grasp::GraspSetFileName(MakeObjectKey(o, in)), grasp::GraspSetFileName(base));
}

}  // namespace
}  // namespace wg::sim
