// Analytic and degenerate cases of the GWS construction and WQ.
#include "grasp/wrench_space.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "grasp/hull_blob.h"
#include "grasp/quality.h"
#include "tests/grasp/grasp_fixtures.h"

namespace wg::grasp {
namespace {
using testing::RingGrasp;
using testing::W6;

using Vector6 = Eigen::Matrix<double, 6, 1>;
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ContactModel, ConeEdgesHaveUnitNormalComponentAndStartAtTheTangent) {
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ(), t = Eigen::Vector3d::UnitX();
  const auto edges = ConeEdges(n, t, 0.5, 8);
  ASSERT_EQ(edges.size(), 8u);
  for (const auto& e : edges) {
    EXPECT_NEAR(e.dot(n), 1.0, 1e-15);
    EXPECT_NEAR((e - n).norm(), 0.5, 1e-15);  // on the cone surface: inscribed
  }
  EXPECT_NEAR((edges[0] - Eigen::Vector3d(0.5, 0, 1)).norm(), 0, 1e-15);
  // edge 2 at 90 deg lies along t2 = n x t = +y
  EXPECT_NEAR((edges[2] - Eigen::Vector3d(0, 0.5, 1)).norm(), 0, 1e-15);
}

TEST(ContactModel, DefaultTangentUsesTheLeastAlignedAxis) {
  EXPECT_NEAR((DefaultTangent(Eigen::Vector3d::UnitZ()) - Eigen::Vector3d::UnitX()).norm(), 0,
              1e-15);
  EXPECT_NEAR((DefaultTangent(Eigen::Vector3d::UnitX()) - Eigen::Vector3d::UnitY()).norm(), 0,
              1e-15);
  const Eigen::Vector3d n = Eigen::Vector3d(0.1, 1, 0.3).normalized();
  EXPECT_NEAR(DefaultTangent(n).dot(n), 0, 1e-15);
  EXPECT_NEAR(DefaultTangent(n).norm(), 1, 1e-15);
}

TEST(ContactModel, PrimitiveTorquesAreAboutTheCom) {
  // a frictionless push along +z at (0.1, 0, 0) with com at (0, 0, 0): tau = r x f = -0.1 y
  Contact c;
  c.p = {0.1, 0, 0};
  c.n = {0, 0, 1};
  ContactParams params;
  params.model = ContactModel::kFrictionless;
  const WrenchMatrix w = PrimitiveWrenches(c, params, Eigen::Vector3d::Zero());
  ASSERT_EQ(w.cols(), 1);
  EXPECT_NEAR((w.col(0) - W6(0, 0, 1, 0, -0.1, 0)).norm(), 0, 1e-15);
  // soft finger: the cone edges plus +-torsion about n
  params.model = ContactModel::kSoftFinger;
  params.torsion = 0.01;
  const WrenchMatrix s = PrimitiveWrenches(c, params, Eigen::Vector3d::Zero());
  ASSERT_EQ(s.cols(), 10);
  EXPECT_NEAR((s.col(8) - W6(0, 0, 1, 0, -0.1, 0.01)).norm(), 0, 1e-15);
  EXPECT_NEAR((s.col(9) - W6(0, 0, 1, 0, -0.1, -0.01)).norm(), 0, 1e-15);
}

TEST(ContactModel, TorqueScalePrecedence) {
  ContactSet set = RingGrasp(3, 0.04, 0.5);
  EXPECT_NEAR(TorqueScale(set), 25.0, 1e-12);  // 1 / max |p - com|
  set.r_max = 0.1;
  EXPECT_NEAR(TorqueScale(set), 10.0, 1e-12);
  set.torque_scale = 3.0;
  EXPECT_NEAR(TorqueScale(set), 3.0, 1e-12);
}

TEST(WrenchSpace, CrossPolytopeHasKnownPlanesEpsilonAndVolume) {
  // primitives +-e_i (lambda = 1): the unit L1 ball of R^6. Its 2^6 facets are s . x <= 1 for
  // sign vectors s, so n = s / sqrt(6), d = 1 / sqrt(6) = epsilon; volume = 2^6 / 6! = 64 / 720.
  WrenchMatrix prims(6, 12);
  for (int i = 0; i < 6; ++i) {
    prims.col(2 * i) = core::Wrench::Unit(i);
    prims.col(2 * i + 1) = -core::Wrench::Unit(i);
  }
  const WrenchSpace gws = BuildWrenchSpaceFromPrimitives({prims}, 1.0);
  ASSERT_TRUE(gws.status.ok) << gws.status.reason;
  EXPECT_EQ(gws.n_planes(), 64);
  EXPECT_EQ(gws.rank, 6);
  EXPECT_TRUE(gws.force_closure);
  EXPECT_NEAR(gws.epsilon, 1 / std::sqrt(6.0), 1e-12);
  EXPECT_NEAR(gws.volume, 64.0 / 720.0, 1e-12);
  for (int i = 0; i < gws.n_planes(); ++i) {
    EXPECT_NEAR(gws.normals.row(i).norm(), 1, 1e-12);
    EXPECT_NEAR(gws.offsets(i), 1 / std::sqrt(6.0), 1e-12);
  }
  // -a w in the L1 ball: a |w|_1 <= 1
  EXPECT_NEAR(WrenchQuality(gws, W6(1, 0, 0, 0, 0, 0)), 1.0, 1e-12);
  EXPECT_NEAR(WrenchQuality(gws, W6(1, -1, 0, 0, 2, 0)), 0.25, 1e-12);
  EXPECT_EQ(WrenchQuality(gws, core::Wrench::Zero()), kInf);
}

TEST(WrenchSpace, TwoOpposingFrictionlessContactsAreNotForceClosure) {
  // fingers at x = +-0.05 pushing inwards: primitives [-+x; 0], a segment (rank 1)
  ContactSet set;
  set.params.model = ContactModel::kFrictionless;
  set.contacts = {Contact{{0.05, 0, 0}, {-1, 0, 0}, {}, {}},
                  Contact{{-0.05, 0, 0}, {1, 0, 0}, {}, {}}};
  const WrenchSpace gws = BuildWrenchSpace(set);
  ASSERT_TRUE(gws.status.ok) << gws.status.reason;
  EXPECT_FALSE(gws.force_closure);
  EXPECT_EQ(gws.rank, 1);
  EXPECT_EQ(gws.epsilon, 0);
  EXPECT_NE(gws.reason.find("flat"), std::string::npos) << gws.reason;
  // along x the grasp applies any force in [-1, 1] N (sum of normal forces <= 1)
  EXPECT_NEAR(WrenchQuality(gws, W6(2, 0, 0, 0, 0, 0)), 0.5, 1e-12);
  EXPECT_NEAR(WrenchQuality(gws, W6(-1, 0, 0, 0, 0, 0)), 1.0, 1e-12);
  EXPECT_EQ(WrenchQuality(gws, W6(0, 1, 0, 0, 0, 0)), 0);
  EXPECT_EQ(WrenchQuality(gws, W6(0, 0, 0, 1, 0, 0)), 0);
}

// Three fingertips under the object pushing up (+z), com 2 cm above their plane.
ContactSet Tripod(double mu) {
  ContactSet set;
  set.params.mu = mu;
  set.com = {0, 0, 0.02};
  for (int k = 0; k < 3; ++k) {
    const double th = 2 * M_PI * k / 3;
    set.contacts.push_back(
        Contact{{0.05 * std::cos(th), 0.05 * std::sin(th), 0}, {0, 0, 1}, {}, {}});
  }
  return set;
}

TEST(WrenchSpace, OneSidedContactsResistAPushIntoThemButNotAPullAway) {
  // The sign convention (the GWS holds the wrenches the grasp applies). Equal weights 1/24 on the
  // 24 cone edges apply [0 0 1; 0 0 0] (the tangential parts cancel per contact, the torques cancel
  // by symmetry about the com's vertical), and f_z <= sum of normal forces <= 1, so WQ(-z) = 1
  // exactly.
  const WrenchSpace gws = BuildWrenchSpace(Tripod(0.5));
  ASSERT_TRUE(gws.status.ok) << gws.status.reason;
  EXPECT_EQ(gws.rank, 6);
  EXPECT_FALSE(gws.force_closure);
  EXPECT_NEAR(WrenchQuality(gws, W6(0, 0, -1, 0, 0, 0)), 1.0, 1e-9);
  // gravity on 0.5 kg
  EXPECT_NEAR(WrenchQuality(gws, W6(0, 0, -0.5 * 9.81, 0, 0, 0)), 1.0 / (0.5 * 9.81), 1e-9);
  EXPECT_EQ(WrenchQuality(gws, W6(0, 0, 1, 0, 0, 0)), 0);
  // a sideways push without preload: every primitive has f_z = 1 > 0, so f_z = 0 needs a = 0
  EXPECT_EQ(WrenchQuality(gws, W6(1, 0, 0, 0, 0, 0)), 0);
}

TEST(WrenchSpace, SingleContactIsFlatButStillResistsAPush) {
  ContactSet set;
  set.contacts = {Contact{{0, 0, -0.05}, {0, 0, 1}, {}, {}}};
  const WrenchSpace gws = BuildWrenchSpace(set);
  ASSERT_TRUE(gws.status.ok) << gws.status.reason;
  EXPECT_FALSE(gws.force_closure);
  EXPECT_EQ(gws.rank, 3);  // [f; r x f] for f in R^3
  EXPECT_EQ(gws.volume, 0);
  EXPECT_NEAR(WrenchQuality(gws, W6(0, 0, -1, 0, 0, 0)), 1.0, 1e-9);
  EXPECT_EQ(WrenchQuality(gws, W6(0, 0, 1, 0, 0, 0)), 0);
  // a pure torque cannot be applied by one point contact
  EXPECT_EQ(WrenchQuality(gws, W6(0, 0, 0, 0, 0, 1)), 0);
}

TEST(WrenchSpace, SymmetricFourContactsLiftMuTimesTheNormalForce) {
  // contacts on +-x, +-y at distance 0.05, first cone edge n + mu z. Weights 1/4 on those edges:
  // normals cancel in pairs, r x (mu z) cancels in pairs, leaving [0 0 mu; 0]. Every edge has
  // f_z <= mu f_n, so WQ(-z) = mu under L1; under L-inf each contact lifts mu: WQ = 4 mu.
  const double mu = 0.5;
  const ContactSet set = RingGrasp(4, 0.05, mu, 0, /*tangent_up=*/true);
  const WrenchSpace l1 = BuildWrenchSpace(set);
  ASSERT_TRUE(l1.status.ok) << l1.status.reason;
  EXPECT_TRUE(l1.force_closure);
  EXPECT_GT(l1.epsilon, 0);
  EXPECT_NEAR(WrenchQuality(l1, W6(0, 0, -1, 0, 0, 0)), mu, 1e-9);
  EXPECT_NEAR(WrenchQuality(l1, W6(0, 0, 1, 0, 0, 0)), mu, 1e-9);
  GwsOptions linf;
  linf.norm = GwsNorm::kLInf;
  ContactSet coarse = RingGrasp(4, 0.05, mu, 0, true, ContactModel::kPointWithFriction, 4);
  const WrenchSpace inf = BuildWrenchSpace(coarse, linf);
  ASSERT_TRUE(inf.status.ok) << inf.status.reason;
  EXPECT_TRUE(inf.force_closure);
  EXPECT_NEAR(WrenchQuality(inf, W6(0, 0, -1, 0, 0, 0)), 4 * mu, 1e-9);
}

TEST(WrenchSpace, SymmetricThreeContactsResistATwistOfMuRho) {
  // contacts at 120 deg on a circle of radius rho, normals at the centre, t = -e_theta, so
  // edge 4 = n + mu e_theta: tau_z = rho f_theta <= rho mu f_n, attained by weights 1/3 on
  // those edges (forces cancel by symmetry), so WQ([0; 0 0 -1]) = mu rho.
  const double mu = 0.6, rho = 0.05;
  const WrenchSpace gws = BuildWrenchSpace(RingGrasp(3, rho, mu));
  ASSERT_TRUE(gws.status.ok) << gws.status.reason;
  EXPECT_TRUE(gws.force_closure);
  EXPECT_NEAR(WrenchQuality(gws, W6(0, 0, 0, 0, 0, -1)), mu * rho, 1e-9);
  EXPECT_NEAR(WrenchQuality(gws, W6(0, 0, 0, 0, 0, 1)), mu * rho, 1e-9);
  // and lifting: the first edges do not point along z here, but edges 2 and 6 do (+-mu n x t)
  EXPECT_NEAR(WrenchQuality(gws, W6(0, 0, -1, 0, 0, 0)), mu, 1e-9);
}

TEST(WrenchSpace, ForceClosureIsLostWhenMuDropsBelowTanBeta) {
  // normals tilted by beta in the plane give every contact a negative twist tau_z = -rho sin(beta)
  // f_n; the edge n - mu t has f_theta = -sin(beta) + mu cos(beta), so a positive twist (and
  // force closure) exists iff mu > tan(beta) = 0.364 for beta = 20 deg.
  const double beta = 20 * M_PI / 180;
  for (double mu : {0.8, 0.5, 0.4}) {
    const WrenchSpace gws = BuildWrenchSpace(RingGrasp(3, 0.05, mu, beta));
    ASSERT_TRUE(gws.status.ok) << gws.status.reason;
    EXPECT_TRUE(gws.force_closure) << "mu " << mu;
  }
  double last_epsilon = 1;
  for (double mu : {0.5, 0.45, 0.4}) {
    const double eps = BuildWrenchSpace(RingGrasp(3, 0.05, mu, beta)).epsilon;
    EXPECT_LT(eps, last_epsilon);
    last_epsilon = eps;
  }
  for (double mu : {0.3, 0.1, 0.0}) {
    const WrenchSpace gws = BuildWrenchSpace(RingGrasp(3, 0.05, mu, beta));
    ASSERT_TRUE(gws.status.ok) << gws.status.reason;
    EXPECT_FALSE(gws.force_closure) << "mu " << mu;
    EXPECT_EQ(gws.epsilon, 0);
    // the twist the normals cannot make
    EXPECT_EQ(WrenchQuality(gws, W6(0, 0, 0, 0, 0, -1)), 0) << "mu " << mu;
  }
}

TEST(WrenchSpace, CoplanarFrictionlessContactsAreFlat) {
  ContactSet set = RingGrasp(4, 0.05, 0, 0.3, false, ContactModel::kFrictionless);
  const WrenchSpace gws = BuildWrenchSpace(set);
  ASSERT_TRUE(gws.status.ok) << gws.status.reason;
  EXPECT_EQ(gws.rank, 3);  // f_x, f_y, tau_z
  EXPECT_FALSE(gws.force_closure);
}

TEST(WrenchSpace, DuplicateContactsArePrunedWithoutChangingTheHull) {
  const ContactSet set = RingGrasp(3, 0.05, 0.5, 0.1);
  ContactSet doubled = set;
  for (const Contact& c : set.contacts) doubled.contacts.push_back(c);
  const WrenchSpace a = BuildWrenchSpace(set), b = BuildWrenchSpace(doubled);
  ASSERT_TRUE(b.status.ok) << b.status.reason;
  EXPECT_EQ(a.n_primitives, 24);
  EXPECT_EQ(b.n_primitives, 24);
  EXPECT_EQ(a.n_planes(), b.n_planes());
  EXPECT_NEAR(a.epsilon, b.epsilon, 1e-12);
  EXPECT_NEAR(a.volume, b.volume, 1e-12);
}

// qhull fails twice on this set's regular primitive wrenches (a concave facet without merging,
// QH6347 with exact merging); the retry that allows wide merges must give the hull of the set,
// which is continuous in the contacts (turning every cone a micro-radian about its normal moves
// epsilon by about as much), with facets the database stores in a few kB (joggled, its 2630
// planes were stored as doubles).
TEST(WrenchSpace, RegularPairedContactsStillGetTheirHull) {
  const ContactSet set = testing::PairedContactsOnThreeFaces();
  const WrenchSpace gws = BuildWrenchSpace(set);
  ASSERT_TRUE(gws.status.ok) << gws.status.reason;
  EXPECT_EQ(gws.rank, 6);
  EXPECT_TRUE(gws.force_closure) << gws.reason;
  EXPECT_EQ(static_cast<int>(gws.facets.size()), gws.n_planes());
  EXPECT_LT(EncodeHullBlob(set, gws).size(), 16000u);
  ContactSet turned = set;
  for (Contact& c : turned.contacts) c.t = Eigen::AngleAxisd(1e-6, c.n) * *c.t;
  const WrenchSpace reference = BuildWrenchSpace(turned);
  ASSERT_TRUE(reference.status.ok) << reference.status.reason;
  EXPECT_GT(reference.epsilon, 0.05);
  EXPECT_NEAR(gws.epsilon, reference.epsilon, 1e-5);
  EXPECT_NEAR(gws.volume, reference.volume, 1e-5 * reference.volume);
  // and it resists what the reference resists, to the same margin
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 50; ++k) {
    core::Wrench w;
    for (int i = 0; i < 6; ++i) w(i) = normal(rng);
    EXPECT_NEAR(WrenchQuality(gws, w), WrenchQuality(reference, w),
                1e-4 * WrenchQuality(reference, w))
        << k;
  }
}

TEST(WrenchSpace, InvalidInputGivesAFailedStatusAndZeroQuality) {
  ContactSet set = RingGrasp(3, 0.05, 0.5);
  set.contacts[1].p.x() = std::numeric_limits<double>::quiet_NaN();
  WrenchSpace gws;
  EXPECT_NO_THROW(gws = BuildWrenchSpace(set));
  EXPECT_FALSE(gws.status.ok);
  EXPECT_FALSE(gws.force_closure);
  EXPECT_NE(gws.status.reason.find("contact 1"), std::string::npos) << gws.status.reason;
  EXPECT_EQ(WrenchQuality(gws, W6(0, 0, -1, 0, 0, 0)), 0);

  set = RingGrasp(3, 0.05, 0.5);
  set.contacts[0].n *= 2;  // not unit
  gws = BuildWrenchSpace(set);
  EXPECT_FALSE(gws.status.ok);
  EXPECT_NE(gws.status.reason.find("unit"), std::string::npos) << gws.status.reason;

  set = RingGrasp(3, 0.05, 0.5);
  set.contacts[2].t = set.contacts[2].n;  // tangent along the normal
  EXPECT_FALSE(BuildWrenchSpace(set).status.ok);

  set = RingGrasp(3, 0.05, 0.5);
  EXPECT_EQ(WrenchQuality(BuildWrenchSpace(set),
                          W6(std::numeric_limits<double>::quiet_NaN(), 0, 0, 0, 0, 0)),
            0);
}

TEST(WrenchSpace, NoContactsIsTheOrigin) {
  const WrenchSpace gws = BuildWrenchSpace(ContactSet{});
  EXPECT_TRUE(gws.status.ok);
  EXPECT_FALSE(gws.force_closure);
  EXPECT_EQ(gws.reason, "no contacts");
  EXPECT_EQ(WrenchQuality(gws, W6(0, 0, -1, 0, 0, 0)), 0);
}

TEST(WrenchSpace, LInfinityContainsL1AndRefusesTooManyPoints) {
  const ContactSet set = RingGrasp(3, 0.05, 0.5, 0.1, false, ContactModel::kPointWithFriction, 6);
  GwsOptions linf;
  linf.norm = GwsNorm::kLInf;
  const WrenchSpace l1 = BuildWrenchSpace(set), inf = BuildWrenchSpace(set, linf);
  ASSERT_TRUE(inf.status.ok) << inf.status.reason;
  EXPECT_TRUE(inf.force_closure);
  EXPECT_GE(inf.epsilon, l1.epsilon);
  EXPECT_GT(inf.volume, l1.volume);
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0, 1);
  for (int k = 0; k < 50; ++k) {
    const core::Wrench w = W6(g(rng), g(rng), g(rng), 0.05 * g(rng), 0.05 * g(rng), 0.05 * g(rng));
    EXPECT_GE(WrenchQuality(inf, w), WrenchQuality(l1, w) - 1e-9);
  }
  linf.max_linf_points = 100;
  const WrenchSpace refused = BuildWrenchSpace(set, linf);
  EXPECT_FALSE(refused.status.ok);
  EXPECT_NE(refused.status.reason.find("limit"), std::string::npos);
}

// FacetPlanes::Planes solves the planes four at a time: each must come out as it does alone (a
// batch of one), bit for bit, wherever it sits in the batch and whatever sits beside it (a facet
// through the origin, a repeated vertex, an index out of range), and equal to qhull's plane.
TEST(FacetPlanes, ABatchGivesEachPlaneAsItIsSolvedAloneAndAsQhullFoundIt) {
  std::mt19937 rng(11);
  const ContactSet set = testing::RandomGrasp(rng, 4, ContactModel::kPointWithFriction);
  const WrenchSpace gws = BuildWrenchSpace(set);
  ASSERT_TRUE(gws.status.ok) << gws.status.reason;
  ASSERT_EQ(static_cast<int>(gws.facets.size()), gws.n_planes());
  const FacetPlanes planes(set);
  std::vector<FacetVertices> f = gws.facets;
  const int P = static_cast<int>(f.size());
  f.push_back({1, 1, 2, 3, 4, 5});                  // dependent: no hyperplane
  f.push_back({1, 2, 3, 4, 5, planes.n_points()});  // out of range
  f.insert(f.begin() + 2, f.back());                // a bad one among the first four
  std::vector<Vector6> n(f.size());
  std::vector<double> d(f.size());
  std::unique_ptr<bool[]> ok(new bool[f.size()]);
  planes.Planes(f.data(), static_cast<int>(f.size()), n.data(), d.data(), ok.get());
  int through_origin = 0;
  for (size_t i = 0; i < f.size(); ++i) {
    Vector6 n1;
    double d1 = -1;
    bool ok1 = false;
    planes.Planes(&f[i], 1, &n1, &d1, &ok1);
    ASSERT_EQ(ok[i], ok1) << "facet " << i;
    if (!ok1) continue;
    EXPECT_EQ(std::memcmp(n[i].data(), n1.data(), sizeof(double) * 6), 0) << "facet " << i;
    EXPECT_EQ(d[i], d1) << "facet " << i;
    through_origin += d1 == 0;
  }
  EXPECT_FALSE(ok[2]);
  EXPECT_FALSE(ok[P + 1]);
  EXPECT_FALSE(ok[P + 2]);
  EXPECT_GT(through_origin, 0);  // the general elimination was taken too
  // in reverse order every plane takes another lane
  std::vector<FacetVertices> r(f.rbegin(), f.rend());
  std::vector<Vector6> rn(r.size());
  std::vector<double> rd(r.size());
  std::unique_ptr<bool[]> rok(new bool[r.size()]);
  planes.Planes(r.data(), static_cast<int>(r.size()), rn.data(), rd.data(), rok.get());
  for (size_t i = 0; i < f.size(); ++i) {
    const size_t j = f.size() - 1 - i;
    ASSERT_EQ(ok[i], rok[j]);
    if (ok[i]) {
      EXPECT_EQ(std::memcmp(n[i].data(), rn[j].data(), sizeof(double) * 6), 0);
    }
  }
  // and against qhull's planes, facet by facet (the inserted bad facet shifted the rest)
  for (int p = 0; p < P; ++p) {
    const int i = p < 2 ? p : p + 1;
    EXPECT_LT((n[i] - gws.normals.row(p).transpose()).cwiseAbs().maxCoeff(), 1e-12) << p;
    EXPECT_NEAR(d[i], gws.offsets(p), 1e-12) << p;
  }
}

}  // namespace
}  // namespace wg::grasp
