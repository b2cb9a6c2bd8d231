// B_grver's test: did the hand keep the object through the task? It compares the tactile snapshot
// alpha (taken by Grasp) with beta (at the end of the plan).
//
// The paper's test, ||alpha - beta|| < D_max over the 96 cells, depends on where a contact sits
// relative to the 5 mm cells: a fingertip contact that rolls by half a cell as the load comes on
// moves its pressure from one cell to the next and changes the distance by tens of N/cm^2 while the
// object is held, so D_max had to be tuned per scenario (1 for a lift, 30 for a push). The pad test
// here looks at what a slip or a loss does physically instead:
//   - contact presence: every pad that pressed on the object at the grasp still presses on it
//     (a lost object leaves its pads empty; a slipping one unloads the pads it slides away from),
//   - the force each pad carries, relative to alpha (a finger that the object slid out of loses
//     most of its force; a held grasp under the task's load redistributes, within a factor),
//   - the shift of each pad's pressure centroid, in millimetres on the pad (an object that slides
//     or turns in the hand drags the contact along the pad; a held one rolls it by a fraction of a
//     cell).
// The thresholds are calibrated on simulated truth (docs/architecture.md, "Tactile verification").
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "agent/hardware.h"
#include "core/hold_criterion.h"

namespace wg::agent {

struct PadSummary {
  double force = 0;                                    // [N]: sum over cells of pressure x area
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // pressure centroid, pad link frame [m]
  bool contact = false;                                // force >= the contact threshold
};

// The four pads (palm, F1, F2, F3) of a tactile vector.
std::array<PadSummary, robot::tactile::kPads> SummarisePads(const TactileVector& psi,
                                                            double contact_force);

// Whether any pad of psi carries at least contact_force: without one, the pad test cannot tell a
// slip from a hold (VerificationResult::blind).
bool AnyPadTouches(const TactileVector& psi, double contact_force);

enum class VerificationMethod {
  kPads,          // contact presence, pad force ratio and centroid shift (the default)
  kPaperDistance  // the paper's ||alpha - beta|| < D_max
};
// "pads", "distance"
const char* VerificationMethodName(VerificationMethod m);

struct VerificationParams {
  VerificationMethod method = VerificationMethod::kPads;
  double d_max = 1.0;            // [N/cm^2], the paper's test only
  double contact_force = 0.25;   // [N] a pad carrying less touches nothing
  double min_force_ratio = 0.2;  // beta / alpha force of a pad that touched at the grasp
  // [m] of a pad's pressure centroid. Calibrated on simulated truth (bench agent on 430 variants
  // and 28 deliberate losses run without the hand-only trial): held grasps moved a pad's centroid
  // up to 9.2 mm with under 1 mm of object drift in the hand (the fingertips roll and the force
  // redistributes as the load comes on), while every loss that reached B_grver with pads in
  // contact lost a pad's contact or showed nothing at all (a flat face sliding along the pads
  // leaves their pressure pattern unchanged). At 5 mm, 16 of 371 held grasps were false alarms
  // and no loss was caught by the centroid; at 10 mm, none.
  double max_centroid_shift = 0.010;
  // [m] how far the load's centre of mass may have moved in the hand between the grasp and the
  // end of the task, as the wrist sees it (LoadRecheck); a move of d means the object moved by at
  // least d in the hand, so the hold criterion's own bound. Measured on 374 held runs of `bench
  // agent` (430 variants): 369 saw shifts under 2 mm (90 % under 0.3 mm); the other 5 are runs
  // whose load did not hang free at the recheck (an arm link resting on the table), which the
  // recheck recognises and leaves to the pads. Before the estimate modelled the joints' friction
  // and the arm's inertia, held loads moved 10-40 mm in the estimate and this bound was off.
  double max_load_shift = core::kHeldMaxDrift;
};

struct PadChange {
  PadSummary alpha, beta;
  double shift = 0;  // [m] |centroid(beta) - centroid(alpha)| when the pad touches in both
};

struct VerificationResult {
  bool held = false;
  std::string reason;  // why not, naming the pad and the figure
  bool blind = false;  // the pad test: no pad touched the object at the grasp
  std::array<PadChange, robot::tactile::kPads> pads;
  double distance = 0;  // ||alpha - beta|| [N/cm^2], for every method
};

VerificationResult VerifyGrasp(const TactileVector& alpha, const TactileVector& beta,
                               const VerificationParams& params);

// "palm", "F1", "F2", "F3"
const char* PadName(int pad);

}  // namespace wg::agent
