// The line chart's pure layout: staggered marker labels, the points an axis can show, ranges.
#include "plot/layout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace wg::plot {
namespace {

TEST(StaggerLabels, LabelsThatFitShareRowZero) {
  EXPECT_EQ(StaggerLabels({0, 2, 4}, {1.5, 1.5, 1.5}, 0.2), (std::vector<int>{0, 0, 0}));
  EXPECT_TRUE(StaggerLabels({}, {}, 0.2).empty());
}

TEST(StaggerLabels, TheForcePlotsCollisionsStagger) {
  // sim --plot on lift_up: MoveGripper at 0 runs into MoveJoint at 0.6 s, and MoveTask and Grasp
  // start together at 8.3 s; the labels between fit in row 0
  const std::vector<double> at = {0.0, 0.6, 3.9, 6.2, 8.3, 8.3};
  const std::vector<double> width = {1.7, 1.4, 1.3, 1.7, 1.3, 0.8};
  const std::vector<int> row = StaggerLabels(at, width, 0.1);
  EXPECT_EQ(row, (std::vector<int>{1, 0, 0, 0, 0, 1}));
}

TEST(StaggerLabels, AWideLabelGoesAboveANarrowOneItWouldCoverTheLeaderOf) {
  // right to left: C at 1.0 row 0; B at 0.9 overlaps C -> row 1; A at 0 would fit row 0 before C,
  // but its span 0..0.95 covers B's leader at 0.9, which passes row 0 -> A goes to row 2
  const std::vector<int> row = StaggerLabels({0, 0.9, 1.0}, {0.95, 0.5, 0.2}, 0.03);
  EXPECT_EQ(row, (std::vector<int>{2, 1, 0}));
}

// Random markers: labels in a row keep the gap, and no label covers the leader of a label in a
// higher row (a leader runs from row 0 up to its own label's row).
TEST(StaggerLabels, NoLabelOverlapsALabelOrALeaderOnRandomMarkers) {
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + int(rng() % 12);
    std::vector<double> at(n), width(n);
    for (int i = 0; i < n; ++i) {
      at[i] = double(rng() % 1000) / 100;  // 0 .. 10, some equal
      width[i] = 0.2 + double(rng() % 300) / 100;
    }
    const double gap = 0.1;
    const std::vector<int> row = StaggerLabels(at, width, gap);
    ASSERT_EQ(int(row.size()), n);
    for (int i = 0; i < n; ++i) {
      ASSERT_GE(row[i], 0);
      for (int j = 0; j < n; ++j) {
        if (i == j) continue;
        if (row[i] == row[j] && at[i] <= at[j]) {
          EXPECT_LE(at[i] + width[i] + gap, at[j]) << "trial " << trial << ": " << i << ", " << j;
        }
        if (row[j] > row[i]) {  // j's leader passes row[i]
          EXPECT_FALSE(at[j] > at[i] && at[j] < at[i] + width[i] + gap)
              << "trial " << trial << ": label " << i << " covers the leader of " << j;
        }
      }
    }
  }
}

TEST(StaggerLabels, RowsAreNoMoreThanTheLabelsThatOverlapOnePoint) {
  // five labels that all cover x = 1: five rows; spread apart: one
  EXPECT_EQ(StaggerLabels({1, 1, 1, 1, 1}, {1, 1, 1, 1, 1}, 0), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(StaggerLabels({0, 10, 20, 30, 40}, {5, 5, 5, 5, 5}, 1),
            (std::vector<int>{0, 0, 0, 0, 0}));
}

TEST(ShowablePoints, LogAxesLeaveOutValuesAtOrBelowZeroAndBreakTheLine) {
  const ShownPoints s = ShowablePoints({1, 10, 100, 1000}, {10, 0, -3, 100}, false, true);
  EXPECT_EQ(s.not_positive, 2);
  EXPECT_EQ(s.not_finite, 0);
  ASSERT_EQ(s.x.size(), 2u);  // the line is broken where points are left out
  EXPECT_EQ(s.x[0], (std::vector<double>{1}));
  EXPECT_EQ(s.y[0], (std::vector<double>{1}));  // log10(10)
  EXPECT_EQ(s.x[1], (std::vector<double>{1000}));
  EXPECT_DOUBLE_EQ(s.y[1][0], 2);
  EXPECT_EQ(LegendLabel("k*", s), "k* (2 not shown: <= 0)");
}

TEST(ShowablePoints, LinearAxesKeepZeroAndNegativesButNotNaN) {
  const ShownPoints s = ShowablePoints({0, 1, 2, 3}, {-1, NAN, 0, INFINITY}, false, false);
  EXPECT_EQ(s.not_positive, 0);
  EXPECT_EQ(s.not_finite, 2);
  ASSERT_EQ(s.x.size(), 2u);
  EXPECT_EQ(s.y[0], (std::vector<double>{-1}));
  EXPECT_EQ(s.y[1], (std::vector<double>{0}));
  EXPECT_EQ(LegendLabel("M", s), "M (2 not shown: not finite)");
  EXPECT_EQ(LegendLabel("M", ShowablePoints({1}, {1}, true, true)), "M");
}

TEST(ShowablePoints, BothReasonsAreCounted) {
  const ShownPoints s = ShowablePoints({-1, 1, 2}, {1, NAN, 1}, true, true);
  EXPECT_EQ(LegendLabel("eps", s), "eps (1 not shown: <= 0, 1 not shown: not finite)");
}

TEST(PaddedRange, FivePercentMarginsAndASpanForOneValue) {
  const AxisRange r = PaddedRange({2, 4, 3});
  EXPECT_DOUBLE_EQ(r.lo, 1.9);
  EXPECT_DOUBLE_EQ(r.hi, 4.1);
  const AxisRange one = PaddedRange({7, 7});
  EXPECT_DOUBLE_EQ(one.lo, 6.5);
  EXPECT_DOUBLE_EQ(one.hi, 7.5);
  EXPECT_LT(PaddedRange({}).lo, PaddedRange({}).hi);
}

TEST(NiceStep, TheSmallestOneTwoFiveStepThatFits) {
  EXPECT_DOUBLE_EQ(NiceStep(10, 10), 1);
  EXPECT_DOUBLE_EQ(NiceStep(10, 9), 2);
  EXPECT_DOUBLE_EQ(NiceStep(1, 3), 0.5);
  EXPECT_DOUBLE_EQ(NiceStep(1, 2), 0.5);
  EXPECT_DOUBLE_EQ(NiceStep(7, 1), 10);
  EXPECT_DOUBLE_EQ(NiceStep(0.03, 0), 0.05);
  for (const double span : {0.013, 0.7, 3.0, 11.6, 480.0})
    for (int n = 1; n < 12; ++n) EXPECT_LE(span / NiceStep(span, n), n * (1 + 1e-9));
}

TEST(TextWidth, CountsCodePointsNotBytes) {
  EXPECT_DOUBLE_EQ(TextWidth("abc", 2), 3 * TextWidth("a", 2));
  EXPECT_DOUBLE_EQ(TextWidth("k\u2605", 2), TextWidth("ab", 2));  // a 3-byte star is one glyph
  EXPECT_DOUBLE_EQ(TextWidth("MoveGripper", 2), 2 * TextWidth("MoveGripper", 1));
  EXPECT_EQ(TextWidth("", 2), 0);
}

}  // namespace
}  // namespace wg::plot
