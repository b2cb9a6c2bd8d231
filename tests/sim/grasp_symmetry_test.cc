// Grasps rotated from another candidate's closing (GeneratorParams::cuboid_rotations) against the
// same candidates simulated: the generator's physics has no preferred direction, so a rotation that
// carries the cuboid onto itself carries one closing onto another. Each rotated grasp is compared
// with its candidate simulated on its own; the differences are rounding, amplified by the contact
// dynamics, and the test bounds them with the figures measured over the default grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "common/paper_cuboid.h"
#include "grasp/candidate_symmetry.h"
#include "sim/grasp_generator.h"

namespace wg::sim {
namespace {

struct Deviation {
  double position = 0, angle = 0, joints = 0, contact = 0, normal = 0, force = 0, epsilon = 0;
  int outcome_mismatches = 0, contact_count_mismatches = 0, compared = 0;
  void Max(const Deviation& o) {
    position = std::max(position, o.position);
    angle = std::max(angle, o.angle);
    joints = std::max(joints, o.joints);
    contact = std::max(contact, o.contact);
    normal = std::max(normal, o.normal);
    force = std::max(force, o.force);
    epsilon = std::max(epsilon, o.epsilon);
  }
};

Deviation Compare(const grasp::GraspRecord& rotated, const grasp::GraspRecord& simulated) {
  Deviation d;
  d.position = (rotated.X_OE.translation() - simulated.X_OE.translation()).norm();
  d.angle = Eigen::AngleAxisd(rotated.X_OE.linear().transpose() * simulated.X_OE.linear()).angle();
  d.joints = std::max((rotated.q_gr - simulated.q_gr).cwiseAbs().maxCoeff(),
                      (rotated.q_gr_distal - simulated.q_gr_distal).cwiseAbs().maxCoeff());
  d.epsilon = std::abs(rotated.gws.epsilon - simulated.gws.epsilon);
  const auto &a = rotated.contacts.contacts, &b = simulated.contacts.contacts;
  if (a.size() != b.size() || rotated.parts != simulated.parts) {
    d.contact_count_mismatches = 1;
    return d;
  }
  for (size_t k = 0; k < a.size(); ++k) {
    d.contact = std::max(d.contact, (a[k].p - b[k].p).norm());
    d.normal = std::max(d.normal, (a[k].n - b[k].n).norm());
    d.force = std::max(d.force, std::abs(rotated.normal_forces[k] - simulated.normal_forces[k]));
  }
  return d;
}

// Every `stride`-th image of the default grid: rotated from its representative's closing and
// simulated itself.
Deviation RotatedAgainstSimulated(const core::ObjectSpec& object, int stride) {
  const GeneratorParams params;
  const std::vector<grasp::GraspCandidate> candidates = EnumerateCandidates(object, params);
  const std::vector<grasp::CandidateSource> sources = grasp::FindCandidateSources(
      candidates, object.size,
      [&](const grasp::GraspCandidate& c) { return CandidatePose(object, c, 0); });
  GraspGenerator generator(object, params);
  Deviation worst;
  int seen = 0;
  for (size_t i = 0; i < candidates.size(); ++i) {
    if (!sources[i].image || seen++ % stride != 0) continue;
    const grasp::CandidateResult rep = generator.Simulate(candidates[sources[i].representative]);
    const grasp::CandidateResult own = generator.Simulate(candidates[i]);
    ++worst.compared;
    if (rep.outcome != own.outcome) {
      ++worst.outcome_mismatches;
      continue;
    }
    if (!rep.grasp) continue;
    const Deviation d =
        Compare(grasp::RotateGrasp(*rep.grasp, sources[i].R_image_rep, candidates[i]), *own.grasp);
    worst.contact_count_mismatches += d.contact_count_mismatches;
    worst.Max(d);
  }
  std::printf(
      "%s: %d images compared: %d outcome and %d contact-set mismatches; worst hand pose %.3g m "
      "%.3g rad, joints %.3g rad, contact point %.3g m, normal %.3g, force %.3g N, epsilon %.3g\n",
      object.name.c_str(), worst.compared, worst.outcome_mismatches, worst.contact_count_mismatches,
      worst.position, worst.angle, worst.joints, worst.contact, worst.normal, worst.force,
      worst.epsilon);
  return worst;
}

// Measured over every image of the default grid (1008 of the paper's box's 1344 candidates, 744 of
// the generic box's), the largest differences were: hand pose 1.6e-8 m and 1.5e-7 rad, joints
// 2.0e-5 rad, contact points 6.4e-7 m, normals 2.0e-6, normal forces 8.1 mN, epsilon 8.6e-7; no
// outcome or contact set differed. The bounds are those with a margin of ten to fifty; the test
// takes every eighth image to stay short.
TEST(GraspSymmetry, RotatedGraspsAreTheSimulatedOnesToRounding) {
  for (const core::ObjectSpec& object : {testing::PaperCuboid(), testing::ThreeEdgeCuboid()}) {
    SCOPED_TRACE(object.name);
    const Deviation d = RotatedAgainstSimulated(object, 8);
    EXPECT_GT(d.compared, 80);
    EXPECT_EQ(d.outcome_mismatches, 0);
    EXPECT_EQ(d.contact_count_mismatches, 0);
    EXPECT_LT(d.position, 1e-6);
    EXPECT_LT(d.angle, 1e-5);
    EXPECT_LT(d.joints, 1e-3);
    EXPECT_LT(d.contact, 1e-5);
    EXPECT_LT(d.normal, 1e-4);
    EXPECT_LT(d.force, 0.1);
    EXPECT_LT(d.epsilon, 1e-5);
  }
}

}  // namespace
}  // namespace wg::sim
