// Brent's method for a bracketed scalar root (bisection guarded by secant and inverse
// quadratic steps): converges superlinearly and never leaves the bracket.
#pragma once

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

namespace bikedyn {

struct RootResult {
  double x = 0.0;
  double fx = 0.0;
  int evaluations = 0;
};

inline RootResult brent_root(const std::function<double(double)>& f, double a, double b, double xtol = 1e-13,
                             int max_evaluations = 200) {
  double fa = f(a), fb = f(b);
  int n = 2;
  if (fa == 0.0) return {a, fa, n};
  if (fb == 0.0) return {b, fb, n};
  if ((fa > 0) == (fb > 0))
    throw std::invalid_argument("brent_root: f(" + std::to_string(a) + ") and f(" + std::to_string(b) +
                                ") have the same sign");
  double c = a, fc = fa, d = b - a, e = d;
  while (n < max_evaluations) {
    if ((fb > 0) == (fc > 0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::fabs(fc) < std::fabs(fb)) {
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    const double tol = 2.0 * 1e-16 * std::fabs(b) + 0.5 * xtol;
    const double m = 0.5 * (c - b);
    if (std::fabs(m) <= tol || fb == 0.0) return {b, fb, n};
    if (std::fabs(e) >= tol && std::fabs(fa) > std::fabs(fb)) {
      double p, q, r;
      const double s = fb / fa;
      if (a == c) {  // secant
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {       // inverse quadratic interpolation
        q = fa / fc;
        r = fb / fc;
        p = s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0));
        q = (q - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0) q = -q;
      else p = -p;
      if (2.0 * p < std::fmin(3.0 * m * q - std::fabs(tol * q), std::fabs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::fabs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b);
    ++n;
  }
  throw std::runtime_error("brent_root: no convergence within " + std::to_string(max_evaluations) + " evaluations");
}

}  // namespace bikedyn
