#include "agent/tactile_verification.h"

#include <algorithm>
#include <cstdio>

namespace wg::agent {

namespace tac = robot::tactile;

const char* PadName(int pad) {
  static const char* const kNames[tac::kPads] = {"palm", "F1", "F2", "F3"};
  return kNames[pad];
}

const char* VerificationMethodName(VerificationMethod m) {
  return m == VerificationMethod::kPads ? "pads" : "distance";
}

std::array<PadSummary, tac::kPads> SummarisePads(const TactileVector& psi, double contact_force) {
  std::array<PadSummary, tac::kPads> pads{};
  for (int p = 0; p < tac::kPads; ++p) {
    const auto& cells = tac::PadCells(p);
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (int k = 0; k < tac::kCellsPerPad; ++k) {
      const double f = psi(p * tac::kCellsPerPad + k) * cells[k].area_cm2;
      pads[p].force += f;
      moment += f * cells[k].center;
    }
    if (pads[p].force > 0) pads[p].centroid = moment / pads[p].force;
    pads[p].contact = pads[p].force >= contact_force;
  }
  return pads;
}

bool AnyPadTouches(const TactileVector& psi, double contact_force) {
  const auto pads = SummarisePads(psi, contact_force);
  return std::any_of(pads.begin(), pads.end(), [](const PadSummary& p) { return p.contact; });
}

namespace {

std::string Describe(const char* format, int pad, double a, double b) {
  char text[200];
  std::snprintf(text, sizeof(text), format, PadName(pad), a, b);
  return text;
}

// The first pad-level sign of a slip or a loss, or "" when none.
std::string PadTest(const VerificationResult& r, const VerificationParams& params) {
  bool any_contact = false;
  for (int p = 0; p < tac::kPads; ++p) {
    const PadChange& c = r.pads[p];
    if (!c.alpha.contact) continue;
    any_contact = true;
    if (!c.beta.contact || c.beta.force < params.min_force_ratio * c.alpha.force)
      return Describe("pad %s lost its contact: %.2f N at the grasp, %.2f N now", p, c.alpha.force,
                      c.beta.force);
    if (c.shift > params.max_centroid_shift)
      return Describe("pad %s: the pressure centre moved %.1f mm (at most %.1f mm)", p,
                      c.shift * 1e3, params.max_centroid_shift * 1e3);
  }
  if (!any_contact)
    return "no tactile pad touched the object at the grasp: a slip cannot be told from a hold";
  return "";
}

}  // namespace

VerificationResult VerifyGrasp(const TactileVector& alpha, const TactileVector& beta,
                               const VerificationParams& params) {
  VerificationResult r;
  const auto pads_alpha = SummarisePads(alpha, params.contact_force);
  const auto pads_beta = SummarisePads(beta, params.contact_force);
  for (int p = 0; p < tac::kPads; ++p) {
    PadChange& c = r.pads[p];
    c.alpha = pads_alpha[p];
    c.beta = pads_beta[p];
    if (c.alpha.contact && c.beta.contact) c.shift = (c.beta.centroid - c.alpha.centroid).norm();
  }
  r.distance = (alpha - beta).norm();
  if (params.method == VerificationMethod::kPaperDistance) {
    r.held = r.distance < params.d_max;
    if (!r.held) {
      char text[200];
      std::snprintf(text, sizeof(text),
                    "tactile readings changed: ||alpha - beta|| = %.3f N/cm^2 >= D_max = %.3f",
                    r.distance, params.d_max);
      r.reason = text;
    }
    return r;
  }
  r.reason = PadTest(r, params);
  r.held = r.reason.empty();
  r.blind = !AnyPadTouches(alpha, params.contact_force);
  return r;
}

}  // namespace wg::agent
