// The grasp generator's closing probe (GraspGenerator::PartsInReachWhileClosing): analytic cases
// of its reach, and the same grasps with and without it on a full (coarse) candidate grid, every
// field compared exactly; the comparison itself is shown to see a change in each field.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "common/paper_cuboid.h"
#include "grasp_set_compare.h"
#include "sim/grasp_generator.h"

namespace wg::sim {
namespace {

core::ObjectSpec Box() { return testing::PaperCuboid(); }

// The coarse grid of grasp_generator_test (84 candidates), at the longer standoff, where more
// candidates miss.
GeneratorParams Coarse() {
  GeneratorParams p;
  p.spacing = 0.06;
  p.rolls_deg = {0, 90};
  p.standoffs = {0.06};
  return p;
}

grasp::GraspCandidate OnFace(int face, double roll_deg, int preshape) {
  grasp::GraspCandidate c;
  c.face = face;
  c.roll = roll_deg * M_PI / 180;
  c.preshape = preshape;
  return c;
}

std::vector<double> Qpos(GraspGenerator& g) {
  const mjData* d = g.simulation().data();
  return std::vector<double>(d->qpos, d->qpos + g.simulation().model()->nq);
}

TEST(ClosingProbe, NothingIsInReachFarFromTheObjectAndThePalmOnlyWithinTheMargin) {
  GraspGenerator g(Box(), Coarse());
  const Eigen::Vector4d open = Coarse().preshapes[1];  // F1/F2 beside each other, F3 opposite
  // the fully extended fingers reach 0.133 m beyond the palm: at 0.2 m nothing comes near
  g.simulation().PlaceHand(CandidatePose(Box(), OnFace(0, 0, 1), 0.20), open);
  const std::vector<double> before = Qpos(g);
  EXPECT_EQ(g.PartsInReachWhileClosing(), 0u);
  EXPECT_EQ(Qpos(g), before) << "the probe must not move the simulated hand";
  // the palm half the margin before the long face is in reach, twice the margin before it not
  g.simulation().PlaceHand(CandidatePose(Box(), OnFace(0, 0, 1), 0.5 * kProbeMargin), open);
  EXPECT_NE(g.PartsInReachWhileClosing() & kPalmBit, 0u);
  g.simulation().PlaceHand(CandidatePose(Box(), OnFace(0, 0, 1), 2 * kProbeMargin), open);
  EXPECT_EQ(g.PartsInReachWhileClosing() & kPalmBit, 0u);
  EXPECT_EQ(CountPartBits(kPalmBit | kF3Bit), 2);
  EXPECT_GT(g.stats().probe_checks, 3 * 30) << "each probe samples the whole closing path";
}

TEST(ClosingProbe, FlagsEveryPartThatTouchesAtStallOverTheGrid) {
  // the reference closes every candidate without probing; the checked mode closes each too and
  // checks the parts touching at stall against the full probe's reach (probe_violations)
  GraspGenerator reference(Box(), Coarse(), GraspGenerator::Mode::kReference);
  GraspGenerator checked(Box(), Coarse(), GraspGenerator::Mode::kChecked);
  GraspGenerator fast(Box(), Coarse());
  int grasps = 0, rejected = 0;
  std::vector<std::string> differences;
  for (const grasp::GraspCandidate& c : EnumerateCandidates(Box(), Coarse())) {
    const grasp::CandidateResult a = reference.Simulate(c), b = fast.Simulate(c);
    checked.Simulate(c);
    ASSERT_EQ(a.outcome, b.outcome) << "candidate " << c.index;
    ASSERT_EQ(a.grasp.has_value(), b.grasp.has_value()) << "candidate " << c.index;
    if (a.grasp) {
      ++grasps;
      const std::string d = testing::FirstDifference(*a.grasp, *b.grasp);
      if (!d.empty()) differences.push_back("candidate " + std::to_string(c.index) + " " + d);
    }
    rejected += a.outcome == grasp::CandidateOutcome::kTooFewContacts;
  }
  EXPECT_TRUE(differences.empty()) << differences.front();
  const GeneratorStats &r = reference.stats(), &f = fast.stats(), &k = checked.stats();
  std::printf(
      "84 candidates: %d grasps, %d rejected, %lld rejected by the probe; physics steps "
      "%lld (reference) -> %lld (probe)\n",
      grasps, rejected, static_cast<long long>(f.probe_rejects), static_cast<long long>(r.steps()),
      static_cast<long long>(f.steps()));
  EXPECT_EQ(k.probe_violations, 0);
  EXPECT_EQ(r.probe_checks, 0) << "the reference must not probe";
  // the probe decided something on this grid (else the comparison above proves nothing) and
  // only about candidates that closing rejects
  EXPECT_GT(f.probe_rejects, 10);
  EXPECT_LE(f.probe_rejects, rejected);
  EXPECT_EQ(k.probe_rejects, f.probe_rejects) << "the checked mode counts the would-be rejects";
  EXPECT_EQ(k.close_steps, r.close_steps);
  EXPECT_LT(f.close_steps, r.close_steps);
  EXPECT_EQ(f.approach_steps, r.approach_steps);
  EXPECT_EQ(f.backoff_steps, r.backoff_steps);
}

TEST(GraspSetCompare, SeesAChangeInEveryField) {
  GraspGenerator g(Box(), Coarse());
  std::optional<grasp::GraspRecord> base;
  for (const grasp::GraspCandidate& c : EnumerateCandidates(Box(), Coarse())) {
    base = g.Simulate(c).grasp;
    if (base && base->gws.force_closure) break;
  }
  ASSERT_TRUE(base && base->gws.force_closure && !base->contacts.contacts.empty());
  EXPECT_EQ(testing::FirstDifference(*base, *base), "");
  const double tiny = 1e-12;  // far below any physical change, above none
  const std::vector<std::pair<std::string, std::function<void(grasp::GraspRecord&)>>> edits = {
      {"id", [](grasp::GraspRecord& r) { r.id += 1; }},
      {"candidate", [&](grasp::GraspRecord& r) { r.candidate.standoff += tiny; }},
      {"X_OE", [&](grasp::GraspRecord& r) { r.X_OE.translation().x() += tiny; }},
      {"q_pre", [&](grasp::GraspRecord& r) { r.q_pre(2) += tiny; }},
      {"q_gr", [&](grasp::GraspRecord& r) { r.q_gr(3) += tiny; }},
      {"q_gr_distal", [&](grasp::GraspRecord& r) { r.q_gr_distal(0) += tiny; }},
      {"contacts.params", [&](grasp::GraspRecord& r) { r.contacts.params.mu += tiny; }},
      {"contact p", [&](grasp::GraspRecord& r) { r.contacts.contacts.back().p.z() += tiny; }},
      {"contact n", [&](grasp::GraspRecord& r) { r.contacts.contacts[0].n.y() += tiny; }},
      {"contacts.size", [](grasp::GraspRecord& r) { r.contacts.contacts.pop_back(); }},
      {"parts", [](grasp::GraspRecord& r) { r.parts.back() = "palm"; }},
      {"normal_forces", [&](grasp::GraspRecord& r) { r.normal_forces[0] += tiny; }},
      {"gws.normals", [&](grasp::GraspRecord& r) { r.gws.normals(0, 5) += tiny; }},
      {"gws.offsets", [&](grasp::GraspRecord& r) { r.gws.offsets(0) += tiny; }},
      {"gws.force_closure", [](grasp::GraspRecord& r) { r.gws.force_closure = false; }},
      {"gws.epsilon", [&](grasp::GraspRecord& r) { r.gws.epsilon += tiny; }},
      {"gws.volume", [&](grasp::GraspRecord& r) { r.gws.volume *= 1 + tiny; }},
  };
  for (const auto& [field, edit] : edits) {
    grasp::GraspRecord changed = *base;
    edit(changed);
    EXPECT_EQ(testing::FirstDifference(*base, changed), field);
    EXPECT_EQ(testing::FirstSetDifference({*base}, {changed}), "grasp 0 " + field);
  }
  // and a changed physics (a 7 % lower closing current) changes the grasp of the same candidate
  GeneratorParams weaker = Coarse();
  weaker.close_current = 1.4;
  GraspGenerator w(Box(), weaker);
  const grasp::CandidateResult r = w.Simulate(base->candidate);
  ASSERT_TRUE(r.grasp.has_value());
  EXPECT_NE(testing::FirstDifference(*base, *r.grasp), "");
}

}  // namespace
}  // namespace wg::sim
