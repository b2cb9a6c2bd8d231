// Task wrench sets and task-oriented selection.
#include "grasp/task_selection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <stdexcept>

#include "core/error.h"
#include "grasp/grasp_database.h"
#include "grasp/hull_blob.h"
#include "grasp/quality.h"
#include "grasp/selection.h"
#include "grasp/task_wrenches.h"
#include "tests/grasp/grasp_fixtures.h"

namespace wg::grasp {
namespace {
using testing::W6;

core::Pose RotX(double deg) {
  core::Pose X = core::Pose::Identity();
  X.linear() = Eigen::AngleAxisd(deg * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X.translation() << 0.6, 0, 0.9;  // translation must not matter: torques are about the com
  return X;
}

TEST(TaskWrenches, GravityIsRotatedIntoTheObjectFrame) {
  // R_WO = Rx(90): R_WO^T (0, 0, -m g) = (0, -m g, 0), no torque about the com
  const WrenchMatrix W = GravityWrenches(0.5, {0, 0, -9.81}, {RotX(0), RotX(90)});
  ASSERT_EQ(W.cols(), 2);
  EXPECT_NEAR((W.col(0) - W6(0, 0, -4.905, 0, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((W.col(1) - W6(0, -4.905, 0, 0, 0, 0)).norm(), 0, 1e-12);
}

TEST(TaskWrenches, WorldWrenchesAtEveryPoseObjectWrenchesOnce) {
  TaskWrenchSpec spec;
  spec.mass = 1.0;
  spec.poses_WO = {RotX(0), RotX(90), RotX(180)};
  spec.user.push_back({W6(0, 0, 0, 0, 0, 2), WrenchFrame::kWorld});
  spec.user.push_back({W6(1, 0, 0, 0, 0, 0), WrenchFrame::kObject});
  const WrenchMatrix W = TaskWrenchSet(spec);
  ASSERT_EQ(W.cols(), 3 + 3 + 1);
  EXPECT_NEAR((W.col(2) - W6(0, 0, 9.81, 0, 0, 0)).norm(), 0, 1e-12);  // upside down
  // world torque about z seen in O rotated by 90 deg about x: R^T z = (0, 1, 0)... times 2
  EXPECT_NEAR((W.col(4) - W6(0, 0, 0, 0, 2, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((W.col(6) - W6(1, 0, 0, 0, 0, 0)).norm(), 0, 1e-12);
  // without poses: no gravity, world wrenches taken as given
  TaskWrenchSpec bare;
  bare.mass = 1.0;
  bare.user.push_back({W6(0, 1, 0, 0, 0, 0), WrenchFrame::kWorld});
  EXPECT_EQ(TaskWrenchSet(bare).cols(), 1);
}

TEST(TaskWrenches, TiltingTheObjectChangesWhichGraspHolds) {
  // the tripod under the object holds it upright (WQ > 0) but not upside down (WQ = 0)
  ContactSet tripod;
  tripod.params.mu = 0.5;
  for (int k = 0; k < 3; ++k) {
    const double th = 2 * M_PI * k / 3;
    tripod.contacts.push_back(
        Contact{{0.05 * std::cos(th), 0.05 * std::sin(th), -0.03}, {0, 0, 1}, {}, {}});
  }
  const WrenchSpace gws = BuildWrenchSpace(tripod);
  const WrenchMatrix upright = GravityWrenches(0.5, {0, 0, -9.81}, {RotX(0)});
  const WrenchMatrix flipped = GravityWrenches(0.5, {0, 0, -9.81}, {RotX(0), RotX(180)});
  EXPECT_NEAR(MinQuality(gws, upright), 1 / 4.905, 1e-9);
  EXPECT_EQ(MinQuality(gws, flipped), 0);
}

TEST(Selection, KeepsGraspsWithinGammaOfTheBest) {
  const Selection s = SelectGrasps({1.0, 0.95, 0.5, 0.9, 0.89}, 0.9);
  EXPECT_TRUE(s.status.ok);
  EXPECT_EQ(s.m_best, 1.0);
  EXPECT_EQ(s.indices, (std::vector<int>{0, 1, 3}));
  const Selection ties = SelectGrasps({0.5, 2.0, 2.0}, 1.0);
  EXPECT_EQ(ties.indices, (std::vector<int>{1, 2}));
}

TEST(Selection, FailsWhenNoGraspResistsAndRejectsBadGamma) {
  const Selection none = SelectGrasps({0.0, 0.0, std::nan("")}, 0.9);
  EXPECT_FALSE(none.status.ok);
  EXPECT_TRUE(none.indices.empty());
  EXPECT_FALSE(SelectGrasps({}, 0.9).status.ok);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(SelectGrasps({1.0, inf, inf}, 0.9).indices, (std::vector<int>{1, 2}));
  EXPECT_THROW(SelectGrasps({1.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(SelectGrasps({1.0}, 1.5), std::invalid_argument);
}

GraspRecord RecordOf(int64_t id, const ContactSet& contacts) {
  GraspRecord g;
  g.id = id;
  g.contacts = contacts;
  g.gws = BuildWrenchSpace(contacts);
  return g;
}

// Three grasps against gravity: a ring of three contacts with much friction (the best M), the same
// ring with less friction, and one contact pushing down on the top (M = 0).
std::vector<GraspRecord> ThreeGrasps() {
  ContactSet top;
  top.params.mu = 0.5;
  top.contacts.push_back(Contact{{0, 0, 0.1}, {0, 0, -1}, {}, {}});
  return {RecordOf(1, testing::RingGrasp(3, 0.03, 0.9)),
          RecordOf(2, testing::RingGrasp(3, 0.03, 0.4)), RecordOf(3, top)};
}

const WrenchMatrix kGravity = GravityWrenches(0.5, {0, 0, -9.81}, {RotX(0)});

TEST(TaskSelection, EveryGraspFeasibleSelectsByMAlone) {
  const std::vector<GraspRecord> G = ThreeGrasps();
  const TaskSelection s = SelectForTask(G, kGravity, 0.01, EveryGraspFeasible);
  ASSERT_TRUE(s.status.ok) << s.status.reason;
  ASSERT_EQ(s.M.size(), 3u);
  for (size_t i = 0; i < G.size(); ++i)
    EXPECT_NEAR(s.M[i], MinQuality(G[i].gws, kGravity), 1e-12 * s.M[i]);
  EXPECT_GT(s.M[0], s.M[1]);
  EXPECT_GT(s.M[1], 0.0);
  EXPECT_EQ(s.M[2], 0.0);
  EXPECT_EQ(s.M_best, s.M[0]);
  EXPECT_EQ(s.G_best, (std::vector<int>{0, 1}));  // M = 0 is never within gamma of M_best
  EXPECT_EQ(s.feasible.size(), 3u);
  // an empty check is the same as every grasp feasible
  EXPECT_EQ(SelectForTask(G, kGravity, 0.01, {}).G_best, s.G_best);
}

TEST(TaskSelection, GammaKeepsTheGraspsWithinItsShareOfMBest) {
  const std::vector<GraspRecord> G = ThreeGrasps();
  const std::vector<double> M = SelectForTask(G, kGravity, 1.0, {}).M;
  const double ratio = M[1] / M[0];
  EXPECT_EQ(SelectForTask(G, kGravity, 1.0, {}).G_best, std::vector<int>{0});
  EXPECT_EQ(SelectForTask(G, kGravity, ratio * 1.001, {}).G_best, std::vector<int>{0});
  EXPECT_EQ(SelectForTask(G, kGravity, ratio * 0.999, {}).G_best, (std::vector<int>{0, 1}));
  EXPECT_THROW(SelectForTask(G, kGravity, 0.0, {}), std::invalid_argument);
  EXPECT_THROW(SelectForTask(G, kGravity, 1.5, {}), std::invalid_argument);
}

TEST(TaskSelection, AnInfeasibleGraspCannotSetMBestAndKeepsItsReason) {
  const std::vector<GraspRecord> G = ThreeGrasps();
  const FeasibilityCheck best_in_the_table = [](const std::vector<GraspRecord>& grasps) {
    std::vector<core::Status> out(grasps.size());
    out[0] = core::Status::Fail("hand in the workcell at the grasp: palm in table");
    return out;
  };
  const TaskSelection s = SelectForTask(G, kGravity, 1.0, best_in_the_table);
  ASSERT_TRUE(s.status.ok) << s.status.reason;
  EXPECT_NEAR(s.M[0], MinQuality(G[0].gws, kGravity), 1e-12 * s.M[0]);  // G_ev keeps its M
  EXPECT_EQ(s.M_best, s.M[1]);
  EXPECT_EQ(s.G_best, std::vector<int>{1});
  EXPECT_FALSE(s.feasible[0].ok);
  EXPECT_EQ(s.feasible[0].reason, "hand in the workcell at the grasp: palm in table");
  EXPECT_TRUE(s.feasible[1].ok && s.feasible[2].ok);
}

TEST(TaskSelection, FailsWithTheReasonWhenNothingCanBeExecutedOrResists) {
  const std::vector<GraspRecord> G = ThreeGrasps();
  const FeasibilityCheck none = [](const std::vector<GraspRecord>& grasps) {
    std::vector<core::Status> out;
    for (const GraspRecord& g : grasps)
      out.push_back(core::Status::Fail("out of reach: grasp " + std::to_string(g.id)));
    return out;
  };
  const TaskSelection unreachable = SelectForTask(G, kGravity, 0.9, none);
  EXPECT_FALSE(unreachable.status.ok);
  EXPECT_EQ(unreachable.status.reason,
            "none of the 3 grasps can be executed here (e.g. out of reach: grasp 1)");
  EXPECT_TRUE(unreachable.G_best.empty());
  EXPECT_EQ(unreachable.M_best, 0.0);
  ASSERT_EQ(unreachable.feasible.size(), 3u);
  EXPECT_EQ(unreachable.feasible[2].reason, "out of reach: grasp 3");

  // only the grasp that resists nothing can be executed
  const FeasibilityCheck only_top = [](const std::vector<GraspRecord>& grasps) {
    std::vector<core::Status> out(grasps.size(), core::Status::Fail("hand in the workcell"));
    out[2] = core::Status::Ok();
    return out;
  };
  const TaskSelection useless = SelectForTask(G, kGravity, 0.9, only_top);
  EXPECT_FALSE(useless.status.ok);
  EXPECT_NE(useless.status.reason.find("task-oriented selection: no grasp resists"),
            std::string::npos)
      << useless.status.reason;
  EXPECT_TRUE(useless.G_best.empty());

  const TaskSelection empty = SelectForTask({}, kGravity, 0.9, {});
  EXPECT_FALSE(empty.status.ok);
  EXPECT_TRUE(empty.M.empty() && empty.G_best.empty());
}

// ------------------------------------------------------------------------- deferred planes

// `g` as a load with PlaneLoading::kDeferred leaves it: the stored hull kept, no planes.
GraspRecord Deferred(const GraspRecord& g) {
  GraspRecord d = g;
  d.gws.deferred =
      DeferredPlanes{EncodeHullBlob(g.contacts, g.gws), g.gws.n_planes(), "mem.sqlite"};
  d.gws.normals.resize(0, 6);
  d.gws.offsets.resize(0);
  d.gws.facets.clear();
  return d;
}

// Many random grasps, some of them not executable, against gravity at three poses and a push.
struct DeferredCase {
  std::vector<GraspRecord> G;
  WrenchMatrix W;
  FeasibilityCheck feasibility;
};

DeferredCase ManyGrasps() {
  DeferredCase c;
  std::mt19937 rng(1217);
  for (int i = 0; i < 240; ++i)
    c.G.push_back(
        RecordOf(i + 1, testing::RandomGrasp(rng, 3 + i % 2, ContactModel::kPointWithFriction)));
  TaskWrenchSpec spec;
  spec.mass = 0.5;
  spec.poses_WO = {RotX(0), RotX(40), RotX(80)};
  spec.user.push_back({W6(2, 0, 0, 0, 0, 0), WrenchFrame::kWorld});
  c.W = TaskWrenchSet(spec);
  c.feasibility = [](const std::vector<GraspRecord>& grasps) {
    std::vector<core::Status> out(grasps.size());
    for (size_t i = 0; i < grasps.size(); i += 5) out[i] = core::Status::Fail("out of reach");
    return out;
  };
  return c;
}

TEST(TaskSelection, DeferredPlanesSelectExactlyWhatEveryPlaneSelects) {
  const DeferredCase c = ManyGrasps();
  // the planes as PlaneLoading::kNow loads them: decoded from the same stored hull
  std::vector<GraspRecord> now;
  std::vector<int> every;
  for (const GraspRecord& g : c.G) every.push_back(int(now.size())), now.push_back(Deferred(g));
  LoadDeferredPlanes(now, every);
  for (const double gamma : {1.0, 0.9, 0.5}) {
    SCOPED_TRACE(gamma);
    const TaskSelection all = SelectForTask(now, c.W, gamma, c.feasibility);
    ASSERT_TRUE(all.status.ok) << all.status.reason;
    EXPECT_EQ(EvaluatedCount(all.M), int(c.G.size()));
    std::vector<GraspRecord> G;
    for (const GraspRecord& g : c.G) G.push_back(Deferred(g));
    const TaskSelection some = SelectForTask(G, c.W, gamma, c.feasibility);
    ASSERT_TRUE(some.status.ok) << some.status.reason;
    EXPECT_EQ(some.G_best, all.G_best);
    EXPECT_EQ(some.M_best, all.M_best);
    for (size_t i = 0; i < G.size(); ++i) {
      if (std::isnan(some.M[i])) {
        // not evaluated: its planes stay deferred, and it could not have been selected
        EXPECT_TRUE(G[i].gws.planes_deferred());
        EXPECT_TRUE(!all.feasible[i].ok || all.M[i] < gamma * all.M_best) << i;
      } else {
        EXPECT_EQ(some.M[i], all.M[i]) << i;
      }
    }
    // the bound spares most of the planes, more so the stricter gamma
    EXPECT_LT(EvaluatedCount(some.M), int(G.size()) / 2) << EvaluatedCount(some.M);
    std::vector<double> M = some.M;
    EvaluateRemaining(G, c.W, M);
    EXPECT_EQ(M, all.M);
    for (const GraspRecord& g : G) EXPECT_FALSE(g.gws.planes_deferred());
  }
}

TEST(TaskSelection, LoadingDeferredPlanesGivesTheStoredPlanes) {
  const DeferredCase c = ManyGrasps();
  std::vector<GraspRecord> G;
  for (const GraspRecord& g : c.G) G.push_back(Deferred(g));
  LoadDeferredPlanes(G, {3, 7, 3});
  for (size_t i = 0; i < G.size(); ++i) {
    const bool loaded = i == 3 || i == 7;
    EXPECT_EQ(G[i].gws.planes_deferred(), !loaded) << i;
    if (!loaded) continue;
    ASSERT_EQ(G[i].gws.n_planes(), c.G[i].gws.n_planes());
    EXPECT_LT((G[i].gws.normals - c.G[i].gws.normals).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((G[i].gws.offsets - c.G[i].gws.offsets).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(TaskSelection, ACorruptDeferredHullIsBadInputNamingTheFileRowAndColumn) {
  const DeferredCase c = ManyGrasps();
  std::vector<GraspRecord> G;
  for (const GraspRecord& g : c.G) G.push_back(Deferred(g));
  for (GraspRecord& g : G) g.gws.deferred->n_planes += 1;  // every stored hull disagrees
  try {
    SelectForTask(G, c.W, 0.9, c.feasibility);
    ADD_FAILURE() << "no core::InputError";
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("mem.sqlite"), std::string::npos) << m;
    EXPECT_NE(m.find("table grasps, row id "), std::string::npos) << m;
    EXPECT_NE(m.find("column hull"), std::string::npos) << m;
  }
}

TEST(TaskSelectionDeathTest, AQualityOfDeferredPlanesIsABrokenInvariant) {
  const GraspRecord g = Deferred(ThreeGrasps()[0]);
  EXPECT_DEATH(WrenchQuality(g.gws, kGravity.col(0)), "deferred");
  const std::vector<GraspRecord> G = {g};
  EXPECT_DEATH(SelectForTask(G, kGravity, 0.9, {}), "deferred planes");
}

// `run` (the agent's B_plan), `plan --db` and `grasps evaluate` must choose G_best from the same
// database the same way: each goes through SelectForTask, and nothing else selects by M itself.
TEST(TaskSelection, EveryPathFromGToGBestGoesThroughSelectForTask) {
  namespace fs = std::filesystem;
  const fs::path root(WG_SOURCE_DIR);
  auto read = [](const fs::path& path) {
    std::ifstream in(path);
    EXPECT_TRUE(in) << path;
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  for (const char* user :
       {"src/agent/control_subsystem.cc", "app/cmd_plan.cc", "app/cmd_grasps.cc"})
    EXPECT_NE(read(root / user).find("grasp::SelectForTask("), std::string::npos) << user;
  const std::regex direct_selection(R"(SelectGrasps\s*\()");
  for (const char* dir : {"src", "app", "bench"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / dir)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".cc" && ext != ".h")) continue;
      const std::string name = fs::relative(entry.path(), root).string();
      if (name == "src/grasp/task_selection.cc" || name == "src/grasp/selection.cc" ||
          name == "src/grasp/selection.h")
        continue;
      EXPECT_FALSE(std::regex_search(read(entry.path()), direct_selection))
          << name << " selects grasps without SelectForTask";
    }
  }
}

}  // namespace
}  // namespace wg::grasp
