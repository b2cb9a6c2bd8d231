// The rotations of a cuboid onto itself, the orbits they make of a list of candidates, and grasps
// rotated with them, against brute force and against the wrench space built from rotated contacts.
#include "grasp/candidate_symmetry.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <vector>

#include "grasp/quality.h"
#include "grasp/wrench_space.h"
#include "tests/grasp/grasp_fixtures.h"

namespace wg::grasp {
namespace {

// The eight corners of the box, as a set of rounded coordinates.
std::set<std::array<long, 3>> Corners(const Eigen::Matrix3d& R, const Eigen::Vector3d& size) {
  std::set<std::array<long, 3>> out;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d c(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5);
    const Eigen::Vector3d p = R * c.cwiseProduct(size);
    out.insert({std::lround(p.x() * 1e9), std::lround(p.y() * 1e9), std::lround(p.z() * 1e9)});
  }
  return out;
}

TEST(CuboidRotations, AreTheBoxsProperSymmetriesEachOnce) {
  for (const auto& [count, size] : std::multimap<int, Eigen::Vector3d>{{4, {0.07, 0.09, 0.16}},
                                                                       {8, {0.06, 0.06, 0.2}},
                                                                       {8, {0.2, 0.06, 0.06}},
                                                                       {8, {0.06, 0.2, 0.06}},
                                                                       {24, {0.1, 0.1, 0.1}}}) {
    const std::vector<Eigen::Matrix3d> rotations = CuboidRotations(size);
    ASSERT_EQ(static_cast<int>(rotations.size()), count) << size.transpose();
    EXPECT_TRUE(rotations.front().isIdentity(0));
    std::set<std::vector<double>> distinct;
    for (const Eigen::Matrix3d& R : rotations) {
      EXPECT_NEAR(R.determinant(), 1, 0);
      EXPECT_TRUE((R.transpose() * R).isIdentity(0));
      EXPECT_EQ(Corners(R, size), Corners(Eigen::Matrix3d::Identity(), size));
      distinct.insert(std::vector<double>(R.data(), R.data() + 9));
    }
    EXPECT_EQ(static_cast<int>(distinct.size()), count);
  }
}

// Candidates whose poses are a few random ones, each under a random subset of the box's
// rotations, plus some under rotations that are not the box's: the orbits found must be exactly
// the classes of "one rotation of the box carries one onto the other" (brute force union-find).
TEST(FindCandidateSources, PartitionsCandidatesIntoTheOrbitsOfTheBoxsRotations) {
  const Eigen::Vector3d size(0.06, 0.06, 0.2);
  const std::vector<Eigen::Matrix3d> rotations = CuboidRotations(size);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::bernoulli_distribution coin(0.5);
  std::vector<core::Pose> poses;
  std::vector<GraspCandidate> candidates;
  auto add = [&](const core::Pose& X, int preshape) {
    GraspCandidate c;
    c.index = static_cast<int>(candidates.size());
    c.preshape = preshape;
    c.standoff = 0.002;
    candidates.push_back(c);
    poses.push_back(X);
  };
  for (int base = 0; base < 6; ++base) {
    core::Pose X = core::Pose::Identity();
    X.linear() =
        Eigen::Quaterniond(
            Eigen::Vector4d(uniform(rng), uniform(rng), uniform(rng), uniform(rng)).normalized())
            .toRotationMatrix();
    X.translation() = 0.1 * Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng));
    const int preshape = base % 2;
    for (const Eigen::Matrix3d& R : rotations) {
      if (!coin(rng)) continue;
      const core::Pose Y = core::Pose(R) * X;
      add(Y, preshape);
      // the same pose under the other preshape is no image of it
      if (coin(rng)) add(Y, 1 - preshape);
    }
    // a quarter turn about x is not a rotation of this box
    add(core::Pose(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX())) * X, preshape);
  }
  // mix the orbits' members through the list, so that representatives are not the first added
  std::shuffle(poses.begin(), poses.end(), rng);

  const std::vector<CandidateSource> sources = FindCandidateSources(
      candidates, size, [&](const GraspCandidate& c) { return poses[c.index]; });

  // brute force: i ~ j when some rotation maps pose i onto pose j (same preshape and standoff)
  const int n = static_cast<int>(candidates.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int i) {
    return parent[i] == i ? i : parent[i] = find(parent[i]);
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (const Eigen::Matrix3d& R : rotations)
        if (candidates[i].preshape == candidates[j].preshape &&
            (R * poses[i].linear() - poses[j].linear()).cwiseAbs().maxCoeff() < 1e-12 &&
            (R * poses[i].translation() - poses[j].translation()).cwiseAbs().maxCoeff() < 1e-12)
          parent[find(j)] = find(i);
  int images = 0;
  for (int i = 0; i < n; ++i) {
    const CandidateSource& s = sources[i];
    // the representative is the orbit's lowest member and its own source
    int lowest = i;
    for (int j = 0; j < n; ++j)
      if (find(j) == find(i)) lowest = std::min(lowest, j);
    EXPECT_EQ(s.representative, lowest) << i;
    EXPECT_FALSE(sources[s.representative].image);
    EXPECT_EQ(s.image, s.representative != i);
    images += s.image;
    const core::Pose& P = poses[s.representative];
    EXPECT_LT((s.R_image_rep * P.linear() - poses[i].linear()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((s.R_image_rep * P.translation() - poses[i].translation()).cwiseAbs().maxCoeff(),
              1e-12);
  }
  EXPECT_GT(images, 10);
}

// A rotated grasp's wrench space is the one built from its rotated contacts: same epsilon, volume
// and quality of every wrench (rotated along).
void ExpectRotatedGraspsHaveTheirContactsWrenchSpace(const ContactSet& contacts) {
  const Eigen::Vector3d size(0.06, 0.06, 0.2);
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  GraspRecord g;
  g.contacts = contacts;
  g.gws = BuildWrenchSpace(contacts);
  ASSERT_TRUE(g.gws.force_closure) << g.gws.reason;
  g.X_OE.translation() << 0.01, 0.02, 0.15;
  g.X_OE.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  for (const Eigen::Matrix3d& R : CuboidRotations(size)) {
    GraspCandidate image;
    image.index = 17;
    const GraspRecord r = RotateGrasp(g, R, image);
    EXPECT_EQ(r.candidate.index, 17);
    EXPECT_LT((r.X_OE.linear() - R * g.X_OE.linear()).norm(), 1e-15);
    EXPECT_LT((r.X_OE.translation() - R * g.X_OE.translation()).norm(), 1e-15);
    const WrenchSpace built = BuildWrenchSpace(r.contacts);
    ASSERT_TRUE(built.status.ok) << built.status.reason;
    EXPECT_NEAR(r.gws.epsilon, built.epsilon, 1e-9);
    EXPECT_NEAR(r.gws.volume, built.volume, 1e-6 * built.volume);
    for (int k = 0; k < 40; ++k) {
      core::Wrench w;
      for (int i = 0; i < 6; ++i) w(i) = normal(rng);
      core::Wrench w_rotated;
      w_rotated << R * w.head<3>(), R * w.tail<3>();
      const double q = WrenchQuality(g.gws, w);
      EXPECT_NEAR(WrenchQuality(r.gws, w_rotated), q, 1e-12 * q);
      EXPECT_NEAR(WrenchQuality(built, w_rotated), q, 1e-6 * q);
    }
  }
}

TEST(RotateGrasp, GivesTheWrenchSpaceOfTheRotatedContacts) {
  ContactSet ring = testing::RingGrasp(3, 0.03, 0.6, 0.2);
  for (Contact& c : ring.contacts) c.p += Eigen::Vector3d(0.01, -0.02, 0.05);
  ring.r_max = 0.1;
  ExpectRotatedGraspsHaveTheirContactsWrenchSpace(ring);
  // whichever of qhull's paths each rotated set takes (the unrotated one needs wide merges)
  ExpectRotatedGraspsHaveTheirContactsWrenchSpace(testing::PairedContactsOnThreeFaces());
}

}  // namespace
}  // namespace wg::grasp
