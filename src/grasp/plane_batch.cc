#include "grasp/plane_batch.h"

#include <algorithm>

namespace wg::grasp::internal {
namespace {

// Four systems side by side, one per lane (GCC/Clang vector extensions).
typedef double V4 __attribute__((vector_size(32)));
typedef long long M4 __attribute__((vector_size(32)));

// "avx2" and not x86-64-v3: that level brings FMA, whose fused rounding would make a plane differ
// from the same plane solved on a machine without it.
__attribute__((target_clones("avx2", "default"))) void SolveFour(const double* pts,
                                                                 const FacetVertices* ids,
                                                                 double x[4][6], M4& good) {
  V4 a[6][7];
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      a[r][c] = V4{pts[6 * ids[0][r] + c], pts[6 * ids[1][r] + c], pts[6 * ids[2][r] + c],
                   pts[6 * ids[3][r] + c]};
    }
    a[r][6] = V4{1, 1, 1, 1};
  }
  good = M4{-1, -1, -1, -1};
  const V4 tiny = {1e-9, 1e-9, 1e-9, 1e-9};
  for (int k = 0; k < 6; ++k) {
    // the pivot row: the largest |a[r][k]|, the first of equals
    V4 best = a[k][k] < 0 ? -a[k][k] : a[k][k];
    M4 pivot = M4{k, k, k, k};
    for (int r = k + 1; r < 6; ++r) {
      const V4 v = a[r][k] < 0 ? -a[r][k] : a[r][k];
      const M4 larger = v > best;
      best = larger ? v : best;
      pivot = larger ? M4{r, r, r, r} : pivot;
    }
    good &= best > tiny;
    for (int r = k + 1; r < 6; ++r) {
      const M4 swap = pivot == M4{r, r, r, r};
      for (int c = k; c < 7; ++c) {
        const V4 top = a[k][c];
        a[k][c] = swap ? a[r][c] : top;
        a[r][c] = swap ? top : a[r][c];
      }
    }
    const V4 inv = 1 / a[k][k];
    for (int r = k + 1; r < 6; ++r) {
      const V4 f = a[r][k] * inv;
      for (int c = k + 1; c < 7; ++c) a[r][c] -= f * a[k][c];
    }
  }
  V4 s[6];
  for (int k = 5; k >= 0; --k) {
    V4 sum = a[k][6];
    for (int c = k + 1; c < 6; ++c) sum -= a[k][c] * s[c];
    s[k] = sum / a[k][k];
  }
  for (int l = 0; l < 4; ++l)
    for (int k = 0; k < 6; ++k) x[l][k] = s[k][l];
}

}  // namespace

void SolveOffOriginPlanes(const WrenchMatrix& points, const FacetVertices* ids, int count,
                          Eigen::Matrix<double, 6, 1>* x, bool* ok) {
  for (int begin = 0; begin < count; begin += 4) {
    const int n = std::min(4, count - begin);
    FacetVertices four[4];
    for (int l = 0; l < 4; ++l) four[l] = ids[begin + std::min(l, n - 1)];  // pad with the last
    double solved[4][6];
    M4 good;
    SolveFour(points.data(), four, solved, good);
    for (int l = 0; l < n; ++l) {
      for (int k = 0; k < 6; ++k) x[begin + l](k) = solved[l][k];
      ok[begin + l] = good[l] != 0;
    }
  }
}

}  // namespace wg::grasp::internal
