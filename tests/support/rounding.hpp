// Measuring the rounding error of a compiled kernel: evaluate it again with the FPU
// rounding towards +inf and towards -inf. Directed rounding makes every operation err to
// one side, so the spread of the three results is of the size of (usually above) the
// error of the round-to-nearest evaluation, cancellations included. The kernels are
// separate translation units called through function pointers, so the mode set here is
// the one they run in.
#pragma once

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <cstddef>
#include <vector>

namespace bikedyn::test {

// `eval(out)` writes n values; returns the per-value spread max |directed - nearest|,
// and the round-to-nearest values in `nearest_out` if given.
template <class Eval>
std::vector<double> rounding_spread(std::size_t n, const Eval& eval, double* nearest_out = nullptr) {
  std::vector<double> nearest(n + 1), other(n + 1), spread(n);
  eval(nearest.data());
  if (nearest_out) std::copy(nearest.begin(), nearest.begin() + n, nearest_out);
  for (int mode : {FE_UPWARD, FE_DOWNWARD}) {
    std::fesetround(mode);
    eval(other.data());
    std::fesetround(FE_TONEAREST);
    for (std::size_t i = 0; i < n; ++i) spread[i] = std::max(spread[i], std::fabs(other[i] - nearest[i]));
  }
  return spread;
}

}  // namespace bikedyn::test
