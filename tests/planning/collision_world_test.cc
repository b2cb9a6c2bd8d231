// The planner's collision world: the workcell read from MJCF, known free and colliding arm
// configurations, the exact vs inflated objects, the attached object, thread safety.
#include "planning/collision_world.h"

#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "core/error.h"
#include "core/scenario.h"
#include "planning/manipulation_planner.h"

namespace wg::planning {
namespace {

const std::string kScenario = std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml";

robot::ArmModel Arm() {
  robot::ArmModelConfig c;
  c.hand_required = true;
  return robot::ArmModel(c);
}

core::Vector7 Q(double a, double b, double c, double d, double e, double f, double g) {
  return (core::Vector7() << a, b, c, d, e, f, g).finished();
}

const HandConfig kOpen = HandConfig::Zero();

TEST(Workcell, ReadsTheStaticGeomsAndTheArmMount) {
  const Workcell w = ReadWorkcell(std::string(WG_SOURCE_DIR) + "/scenes/workcell.xml");
  // floor, two walls, pedestal, table top, four legs (not the table's face, a contact stand-in)
  ASSERT_EQ(w.geoms.size(), 9u);
  EXPECT_EQ(w.geoms[0].name, "floor");
  EXPECT_EQ(w.geoms[0].shape.type, Primitive::Type::kHalfspace);
  EXPECT_TRUE(w.X_WB.translation().isApprox(Eigen::Vector3d(0, 0, 0.78)));
  bool table = false;
  for (const StaticGeom& g : w.geoms) {
    if (g.name != "table_top") continue;
    table = true;
    EXPECT_TRUE(g.shape.half_extents.isApprox(Eigen::Vector3d(0.35, 0.5, 0.025)));
    EXPECT_TRUE(g.X_WG.translation().isApprox(Eigen::Vector3d(0.62, 0, 0.725)));
  }
  EXPECT_TRUE(table);
}

TEST(Workcell, AppliesDefaultsSkipsVisualStandInAndMovingBodiesComposesPoses) {
  const std::string xml = R"(<mujoco>
    <default><default class="visual"><geom contype="0" conaffinity="0"/></default></default>
    <worldbody>
      <geom name="deco" class="visual" type="box" size="1 1 1"/>
      <geom name="face" type="plane" size="1 1 1" group="3"/>
      <body name="shelf" pos="1 0 0" quat="0.7071068 0 0 0.7071068">
        <geom name="board" type="box" pos="0.5 0 0" size="0.1 0.2 0.01"/>
        <body name="mount" pos="0 0 1"/>
      </body>
      <body name="cup" pos="0 0 2"><freejoint/><geom name="cup_geom" type="sphere" size="0.1"/></body>
    </worldbody></mujoco>)";
  const Workcell w = ParseWorkcell(xml, "inline", "mount");
  ASSERT_EQ(w.geoms.size(), 1u);
  EXPECT_EQ(w.geoms[0].name, "board");
  // the shelf turns 90 deg about z: its local +x is the world's +y
  EXPECT_TRUE(w.geoms[0].X_WG.translation().isApprox(Eigen::Vector3d(1, 0.5, 0), 1e-6));
  EXPECT_TRUE(w.X_WB.translation().isApprox(Eigen::Vector3d(1, 0, 1), 1e-6));
}

TEST(Workcell, BadInputThrowsNamingTheGeom) {
  const auto parse = [](const std::string& body) {
    return ParseWorkcell(
        "<mujoco><worldbody>" + body + "<body name=\"arm_mount\"/></worldbody></mujoco>", "inline");
  };
  EXPECT_THROW(parse(R"(<geom name="g" type="box" euler="0 0 1" size="1 1 1"/>)"),
               core::InputError);
  try {
    parse(R"(<geom name="m" type="mesh" mesh="x"/>)");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("geom m"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse(R"(<geom name="b" type="box" size="1 1"/>)"), core::InputError);
  EXPECT_THROW(ParseWorkcell("<mujoco><worldbody/></mujoco>", "inline"), core::InputError);
}

class World : public ::testing::Test {
 protected:
  World() : scenario_(core::LoadScenario(kScenario)), arm_(Arm()) {}
  CollisionWorld Make(std::vector<MovableObject> objects, double inflate = 0.01) const {
    CollisionWorldConfig c;
    c.inflate = inflate;
    return CollisionWorld(arm_, ReadWorkcell(scenario_.workcell), std::move(objects), c);
  }
  core::Scenario scenario_;
  robot::ArmModel arm_;
};

TEST_F(World, KnownFreeAndCollidingConfigurations) {
  const CollisionWorld w = CollisionWorld::FromScenario(arm_, scenario_);
  // arm straight up, and the scenario's start above the table
  EXPECT_FALSE(w.Check(core::Vector7::Zero(), kOpen).collision);
  EXPECT_FALSE(w.Check(scenario_.robot.q0, kOpen).collision);
  // shoulder pitched 115 deg forward: the forearm goes through the table top
  const CollisionVerdict table = w.Check(Q(0, 2.0, 0, 0, 0, 0, 0), kOpen);
  EXPECT_TRUE(table.collision);
  EXPECT_EQ(table.body_b, "table_top") << table.Describe();
  // turned away from the table, pitched down and the elbow folded in: the forearm hits the pedestal
  const CollisionVerdict pedestal = w.Check(Q(M_PI, 2.09, 0, -1.5, 0, 0, 0), kOpen);
  EXPECT_TRUE(pedestal.collision);
  EXPECT_EQ(pedestal.body_b, "pedestal") << pedestal.Describe();
  // the same without the fold reaches out over the floor, free
  EXPECT_FALSE(w.Check(Q(M_PI, 2.0, 0, 0, 0, 0, 0), kOpen).collision);
  // elbow folded fully with the wrist folded back: the hand comes back onto the upper arm
  const CollisionVerdict self = w.Check(Q(0, 0, 0, 2.09, 0, 2.09, 0), kOpen);
  EXPECT_TRUE(self.collision) << self.Describe();
}

TEST_F(World, InflationChangesTheVerdictAtFiveMillimetres) {
  // arm straight up: the arm_3/arm_4 capsules (radius 0.065) are on the base axis around world
  // z = 1.39; a 0.1 m cube beside them with a 5 mm gap
  MovableObject cube{"cube", Eigen::Vector3d::Constant(0.1), core::Pose::Identity()};
  cube.X_WO.translation() << 0.065 + 0.005 + 0.05, 0, 0.78 + 0.61;
  const CollisionWorld w = Make({cube}, 0.01);
  const core::Vector7 up = core::Vector7::Zero();
  EXPECT_FALSE(w.Check(up, kOpen, {ObjectModel::kExact, std::nullopt}).collision);
  const CollisionVerdict v = w.Check(up, kOpen, {ObjectModel::kInflated, std::nullopt});
  EXPECT_TRUE(v.collision);
  EXPECT_EQ(v.body_b, "cube");
  // with a 2 mm inflation the gap stays open
  EXPECT_FALSE(
      Make({cube}, 0.002).Check(up, kOpen, {ObjectModel::kInflated, std::nullopt}).collision);
}

TEST_F(World, AttachedObjectMovesWithTheHand) {
  const core::Vector7 q = scenario_.robot.q0;
  // the object starts where the arm's upper links are at q: an obstacle while free
  MovableObject box{"box", Eigen::Vector3d(0.06, 0.06, 0.2), core::Pose::Identity()};
  box.X_WO.translation() << 0, 0, 0.78 + 0.5;
  const CollisionWorld w = Make({box});
  ASSERT_TRUE(w.Check(q, kOpen, {ObjectModel::kExact, std::nullopt}).collision);
  const core::Pose X_WE = w.HandPose(q);
  // attached 0.3 m ahead of the hand in free air: it moved away with E, no collision
  core::Pose X_W_air = X_WE;
  X_W_air.translation() = Eigen::Vector3d(0.6, 0.3, 1.3);
  const Attachment in_air{0, X_WE.inverse() * X_W_air};
  EXPECT_FALSE(w.Check(q, kOpen, {ObjectModel::kExact, in_air}).collision);
  // attached so that it sits inside the table: the object itself is reported
  core::Pose X_W_table = X_W_air;
  X_W_table.translation() = Eigen::Vector3d(0.6, 0.3, 0.75);
  const CollisionVerdict v =
      w.Check(q, kOpen, {ObjectModel::kExact, Attachment{0, X_WE.inverse() * X_W_table}});
  EXPECT_TRUE(v.collision);
  EXPECT_EQ(v.body_a, "box");
  EXPECT_EQ(v.body_b, "table_top");
}

TEST_F(World, HandObjectContactIsAllowedOnlyWhileGrasping) {
  const CollisionWorld w = CollisionWorld::FromScenario(arm_, scenario_);
  const SelectedGrasp g = TopGrasp(w, 0);
  // the closing fingers touch the 0.06 m box between 1 and 1.5 rad
  for (int f = 1; f < 4; ++f) {
    EXPECT_GT(g.q_gr(f), 1.0);
    EXPECT_LT(g.q_gr(f), 1.5);
  }
  const core::Pose X_WE = w.objects()[0].X_WO * g.X_OE;
  EXPECT_FALSE(w.CheckHand(X_WE, g.q_pre, 0).collision);
  HandConfig squeezed = g.q_gr;
  squeezed.tail<3>().array() += 0.2;
  EXPECT_TRUE(w.CheckHand(X_WE, squeezed, 0).collision);
  // in the arm configuration of the grasp: colliding unless the object is attached
  const LwrIk ik(arm_);
  const IkResult sols = ik.SolveSweep(w.X_WB().inverse() * X_WE, IkFrame::kHand);
  const core::Vector7* q = nullptr;
  for (const IkSolution& s : sols.solutions) {
    if (w.IsFree(s.q, g.q_pre, {ObjectModel::kExact, std::nullopt})) {
      q = &s.q;
      break;
    }
  }
  ASSERT_NE(q, nullptr);
  const CollisionVerdict free_box = w.Check(*q, squeezed, {ObjectModel::kExact, std::nullopt});
  EXPECT_TRUE(free_box.collision);
  EXPECT_EQ(free_box.body_b, "box");
  const CollisionVerdict held =
      w.Check(*q, squeezed, {ObjectModel::kExact, Attachment{0, g.X_OE.inverse()}});
  EXPECT_FALSE(held.collision) << held.Describe();
}

TEST_F(World, ConcurrentQueriesAgreeWithSerialOnes) {
  const CollisionWorld w = CollisionWorld::FromScenario(arm_, scenario_);
  std::mt19937 rng(7);
  std::vector<core::Vector7> qs(400);
  for (core::Vector7& q : qs) {
    for (int j = 0; j < 7; ++j)
      q(j) = std::uniform_real_distribution<double>(arm_.lower()(j), arm_.upper()(j))(rng);
  }
  std::vector<int> serial(qs.size()), a(qs.size()), b(qs.size());
  for (std::size_t i = 0; i < qs.size(); ++i) serial[i] = w.Check(qs[i], kOpen).collision;
  std::thread t1([&] {
    for (std::size_t i = 0; i < qs.size(); ++i) a[i] = w.Check(qs[i], kOpen).collision;
  });
  std::thread t2([&] {
    for (std::size_t i = qs.size(); i-- > 0;) b[i] = w.Check(qs[i], kOpen).collision;
  });
  t1.join();
  t2.join();
  EXPECT_EQ(serial, a);
  EXPECT_EQ(serial, b);
  int colliding = 0;
  for (int c : serial) colliding += c;
  // random configurations in this cell collide often, but not always
  EXPECT_GT(colliding, 40);
  EXPECT_LT(colliding, 360);
}

}  // namespace
}  // namespace wg::planning
