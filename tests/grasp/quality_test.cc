// Invariances of WQ and M, and the batch evaluation against the single-wrench definition.
#include "grasp/quality.h"

#include <gtest/gtest.h>

#include <random>

#include "grasp/task_wrenches.h"
#include "tests/grasp/grasp_fixtures.h"

namespace wg::grasp {
namespace {
using testing::RandomGrasp;
using testing::RingGrasp;

WrenchMatrix RandomWrenches(std::mt19937& rng, int count) {
  std::normal_distribution<double> g(0, 1);
  WrenchMatrix W(6, count);
  for (int j = 0; j < count; ++j) {
    W.col(j) << g(rng), g(rng), g(rng), 0.05 * g(rng), 0.05 * g(rng), 0.05 * g(rng);
  }
  return W;
}

// |a - b| within tol relative to max(1, |b|), and both infinite or both finite
void ExpectSameQuality(double a, double b, double tol, const std::string& what) {
  if (std::isinf(b)) {
    EXPECT_TRUE(std::isinf(a)) << what;
    return;
  }
  EXPECT_NEAR(a, b, tol * std::max(1.0, std::abs(b))) << what;
}

std::vector<ContactSet> SampleGrasps(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<ContactSet> sets;
  const ContactModel models[] = {ContactModel::kPointWithFriction, ContactModel::kSoftFinger,
                                 ContactModel::kFrictionless};
  for (int i = 0; i < count; ++i) sets.push_back(RandomGrasp(rng, 2 + i % 4, models[i % 3]));
  return sets;
}

TEST(Quality, IndependentOfTheTorqueScale) {
  std::mt19937 rng(11);
  const WrenchMatrix W = RandomWrenches(rng, 20);
  for (ContactSet set : SampleGrasps(12, 1)) {
    set.torque_scale = 1.0;
    const WrenchSpace base = BuildWrenchSpace(set);
    for (double lambda : {0.1, 20.0, 300.0}) {
      set.torque_scale = lambda;
      const WrenchSpace scaled = BuildWrenchSpace(set);
      ASSERT_TRUE(scaled.status.ok) << scaled.status.reason;
      EXPECT_EQ(scaled.force_closure, base.force_closure);
      for (int j = 0; j < W.cols(); ++j) {
        ExpectSameQuality(WrenchQuality(scaled, W.col(j)), WrenchQuality(base, W.col(j)), 1e-7,
                          "lambda " + std::to_string(lambda) + " wrench " + std::to_string(j));
      }
      ExpectSameQuality(MinQuality(scaled, W), MinQuality(base, W), 1e-7, "M");
    }
  }
}

TEST(Quality, IndependentOfARigidMotionOfGraspAndWrenches) {
  std::mt19937 rng(12);
  const WrenchMatrix W = RandomWrenches(rng, 20);
  core::Pose X = core::Pose::Identity();
  X.linear() =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  X.translation() << 0.4, -0.2, 1.3;
  for (ContactSet set : SampleGrasps(12, 2)) {
    // the default tangent follows the frame's axes: pin the cone orientation to the contacts
    for (Contact& c : set.contacts) c.t = DefaultTangent(c.n);
    const WrenchSpace a = BuildWrenchSpace(set), b = BuildWrenchSpace(testing::Moved(set, X));
    ASSERT_TRUE(b.status.ok) << b.status.reason;
    EXPECT_EQ(a.force_closure, b.force_closure);
    EXPECT_NEAR(a.epsilon, b.epsilon, 1e-9);
    for (int j = 0; j < W.cols(); ++j) {
      // wrenches about the com move with it: w' = blockdiag(R, R) w
      core::Wrench moved;
      moved << X.linear() * W.col(j).head<3>(), X.linear() * W.col(j).tail<3>();
      ExpectSameQuality(WrenchQuality(b, moved), WrenchQuality(a, W.col(j)), 1e-7, "wrench");
    }
  }
}

TEST(Quality, ScalesInverselyWithTheWrenchAndMIsTheMinimum) {
  std::mt19937 rng(13);
  const WrenchMatrix W = RandomWrenches(rng, 20);
  for (const ContactSet& set : SampleGrasps(9, 3)) {
    const WrenchSpace gws = BuildWrenchSpace(set);
    double min_wq = std::numeric_limits<double>::infinity();
    for (int j = 0; j < W.cols(); ++j) {
      const double wq = WrenchQuality(gws, W.col(j));
      min_wq = std::min(min_wq, wq);
      for (double k : {0.25, 3.0, 100.0}) {
        ExpectSameQuality(WrenchQuality(gws, k * W.col(j)), wq / k, 1e-9, "k");
      }
    }
    const double M = MinQuality(gws, W);
    EXPECT_EQ(M, min_wq);
    for (int j = 0; j < W.cols(); ++j) EXPECT_LE(M, WrenchQuality(gws, W.col(j)));
  }
  EXPECT_TRUE(
      std::isinf(MinQuality(BuildWrenchSpace(RingGrasp(3, 0.05, 0.5)), WrenchMatrix(6, 0))));
}

TEST(Quality, NonDecreasingInMuAndInTheConeEdgeCount) {
  // with the same first edge, the mu cone contains the mu' < mu cone and the 16-edge cone
  // contains the 8 edges (the even ones), so the GWS can only grow
  std::mt19937 rng(14);
  const WrenchMatrix W = RandomWrenches(rng, 30);
  for (ContactSet set : SampleGrasps(12, 4)) {
    if (set.params.model == ContactModel::kFrictionless) continue;
    set.torque_scale = 20;
    std::vector<double> last(W.cols(), 0.0);
    for (double mu : {0.0, 0.1, 0.3, 0.6, 1.2}) {
      set.params.mu = mu;
      const WrenchSpace gws = BuildWrenchSpace(set);
      ASSERT_TRUE(gws.status.ok) << gws.status.reason;
      for (int j = 0; j < W.cols(); ++j) {
        const double wq = WrenchQuality(gws, W.col(j));
        EXPECT_GE(wq, last[j] - 1e-9 * std::max(1.0, last[j])) << "mu " << mu;
        last[j] = wq;
      }
    }
    set.params.mu = 0.5;
    set.params.cone_edges = 8;
    const WrenchSpace coarse = BuildWrenchSpace(set);
    set.params.cone_edges = 16;
    const WrenchSpace fine = BuildWrenchSpace(set);
    for (int j = 0; j < W.cols(); ++j) {
      const double c = WrenchQuality(coarse, W.col(j));
      EXPECT_GE(WrenchQuality(fine, W.col(j)), c - 1e-9 * std::max(1.0, c));
    }
  }
}

TEST(Quality, BatchEqualsTheSingleWrenchDefinition) {
  std::mt19937 rng(15);
  const WrenchMatrix W = RandomWrenches(rng, 25);
  std::vector<WrenchSpace> grasps;
  for (const ContactSet& set : SampleGrasps(40, 5)) grasps.push_back(BuildWrenchSpace(set));
  // a failed grasp and a flat one take part too
  ContactSet bad = RingGrasp(3, 0.05, 0.5);
  bad.contacts[0].n *= 3;
  grasps.push_back(BuildWrenchSpace(bad));
  grasps.push_back(
      BuildWrenchSpace(RingGrasp(2, 0.05, 0.0, 0, false, ContactModel::kFrictionless)));
  int force_closure = 0;
  for (const auto& g : grasps) force_closure += g.force_closure;
  EXPECT_GT(force_closure, 5);
  EXPECT_LT(force_closure, static_cast<int>(grasps.size()) - 5);

  WrenchMatrix with_zero(6, W.cols() + 1);
  with_zero << W, core::Wrench::Zero();
  const GwsBatch batch(grasps);
  const Eigen::MatrixXd wq = batch.Evaluate(with_zero);
  const Eigen::VectorXd M = batch.MinQuality(W);
  ASSERT_EQ(wq.rows(), static_cast<int>(grasps.size()));
  for (size_t g = 0; g < grasps.size(); ++g) {
    for (int j = 0; j < with_zero.cols(); ++j) {
      ExpectSameQuality(wq(g, j), WrenchQuality(grasps[g], with_zero.col(j)), 1e-12,
                        "grasp " + std::to_string(g));
    }
    ExpectSameQuality(M(g), MinQuality(grasps[g], W), 1e-12, "M");
  }
}

TEST(Quality, BatchSpansManyBlocks) {
  // enough planes to need several blocks of the stacked product
  std::vector<WrenchSpace> grasps;
  for (const ContactSet& set : SampleGrasps(120, 6)) grasps.push_back(BuildWrenchSpace(set));
  int planes = 0;
  for (const auto& g : grasps) planes += g.n_planes();
  EXPECT_GT(planes, 3 * 4096);
  std::mt19937 rng(16);
  const WrenchMatrix W = RandomWrenches(rng, 5);
  const Eigen::MatrixXd wq = GwsBatch(grasps).Evaluate(W);
  for (size_t g = 0; g < grasps.size(); ++g) {
    for (int j = 0; j < W.cols(); ++j) {
      ExpectSameQuality(wq(g, j), WrenchQuality(grasps[g], W.col(j)), 1e-12, "grasp");
    }
  }
}

}  // namespace
}  // namespace wg::grasp
