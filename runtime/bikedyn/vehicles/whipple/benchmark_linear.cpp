#include "bikedyn/vehicles/whipple/benchmark_linear.hpp"

#include "bikedyn/analysis/roots.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace bikedyn {

Eigen::Matrix4d benchmark_state_matrix(const BenchmarkMatrices& b, double v) {
  // M q'' = -(v C1) q' - (g K0 + v^2 K2) q; M is symmetric positive definite.
  const Eigen::LLT<Eigen::Matrix2d> llt(b.M);
  if (llt.info() != Eigen::Success)
    throw std::invalid_argument("benchmark mass matrix M is not positive definite");
  const Eigen::Matrix2d K = b.g * b.K0 + v * v * b.K2;
  const Eigen::Matrix2d C = v * b.C1;
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A.topRightCorner<2, 2>().setIdentity();
  A.bottomLeftCorner<2, 2>() = -llt.solve(K);
  A.bottomRightCorner<2, 2>() = -llt.solve(C);
  return A;
}

std::array<std::complex<double>, 4> benchmark_eigenvalues(const BenchmarkMatrices& b, double v) {
  Eigen::EigenSolver<Eigen::Matrix4d> es(benchmark_state_matrix(b, v), false);
  if (es.info() != Eigen::Success) throw std::runtime_error("eigenvalue iteration did not converge");
  std::array<std::complex<double>, 4> e;
  for (int i = 0; i < 4; ++i) e[i] = es.eigenvalues()[i];
  std::sort(e.begin(), e.end(), [](const std::complex<double>& a, const std::complex<double>& c) {
    if (a.real() != c.real()) return a.real() > c.real();
    return a.imag() > c.imag();
  });
  return e;
}

std::array<double, 5> characteristic_polynomial(const BenchmarkMatrices& b, double v) {
  // P(s) = A2 s^2 + A1 s + A0; det P = P11 P22 - P12 P21, each entry a quadratic in s.
  const Eigen::Matrix2d& A2 = b.M;
  const Eigen::Matrix2d A1 = v * b.C1;
  const Eigen::Matrix2d A0 = b.g * b.K0 + v * v * b.K2;
  auto quad = [&](int i, int j) { return std::array<double, 3>{A0(i, j), A1(i, j), A2(i, j)}; };
  auto mul = [](const std::array<double, 3>& x, const std::array<double, 3>& y) {
    std::array<double, 5> r{0, 0, 0, 0, 0};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[i + j] += x[i] * y[j];
    return r;
  };
  const auto d1 = mul(quad(0, 0), quad(1, 1));
  const auto d2 = mul(quad(0, 1), quad(1, 0));
  std::array<double, 5> a;
  for (int k = 0; k < 5; ++k) a[k] = d1[k] - d2[k];
  return a;
}

namespace {

using Roots = std::array<std::complex<double>, 4>;
// Labels of the four roots: 0, 1 weave; 2 capsize; 3 castering.
using Labels = std::array<int, 4>;

// The permutation of `roots` closest to `predicted`, entry by entry.
Roots match(const Roots& roots, const Roots& predicted) {
  std::array<int, 4> perm{0, 1, 2, 3}, best = perm;
  double best_cost = std::numeric_limits<double>::infinity();
  do {
    double cost = 0.0;
    for (int i = 0; i < 4; ++i) cost += std::abs(roots[perm[i]] - predicted[i]);
    if (cost < best_cost) {
      best_cost = cost;
      best = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  Roots out;
  for (int i = 0; i < 4; ++i) out[i] = roots[best[i]];
  return out;
}

// Orders each mode's pair: a conjugate pair with positive imaginary part first, two real
// roots the larger first (capsize is the larger of its pair). Unrecognised if a mode holds
// one real and one complex root.
BenchmarkModes modes_of(const Roots& tracked) {
  BenchmarkModes m;
  auto pair = [](std::complex<double> a, std::complex<double> b, bool* ok) {
    const bool ra = a.imag() == 0.0, rb = b.imag() == 0.0;
    if (ra != rb) *ok = false;
    if (!ra) return a.imag() > 0 ? std::array<std::complex<double>, 2>{a, b} : std::array<std::complex<double>, 2>{b, a};
    return a.real() >= b.real() ? std::array<std::complex<double>, 2>{a, b} : std::array<std::complex<double>, 2>{b, a};
  };
  bool ok = true;
  m.weave = pair(tracked[0], tracked[1], &ok);
  const auto cc = pair(tracked[2], tracked[3], &ok);
  m.capsize = cc[0];
  m.castering = cc[1];
  m.recognised = ok;
  return m;
}

// Roots at v = 0 in label order: the two positive ones (weave), then the negative ones,
// larger first (capsize, castering). Empty optional if they are not two and two real.
bool initial_labels(const Roots& e, Roots* out) {
  std::vector<double> pos, neg;
  for (const auto& z : e) {
    if (z.imag() != 0.0) return false;
    (z.real() > 0 ? pos : neg).push_back(z.real());
  }
  if (pos.size() != 2 || neg.size() != 2) return false;
  std::sort(pos.begin(), pos.end(), std::greater<double>());
  std::sort(neg.begin(), neg.end(), std::greater<double>());
  *out = {std::complex<double>(pos[0], 0), {pos[1], 0}, {neg[0], 0}, {neg[1], 0}};
  return true;
}

constexpr double kMaxStep = 0.01;  // continuation step [m/s]

}  // namespace

BenchmarkEigenvalueCurves benchmark_eigenvalue_curves(const BenchmarkMatrices& b, const std::vector<double>& speeds) {
  BenchmarkEigenvalueCurves c;
  c.v = speeds;
  for (std::size_t i = 0; i < speeds.size(); ++i)
    if (!(speeds[i] >= 0) || (i > 0 && speeds[i] < speeds[i - 1]))
      throw std::invalid_argument("benchmark_eigenvalue_curves: speeds must be ascending and non-negative");
  Roots prev, prev2;
  bool have_prev2 = false;
  const bool labelled = initial_labels(benchmark_eigenvalues(b, 0.0), &prev);
  double v_prev = 0.0, v_prev2 = 0.0;
  for (double v : speeds) {
    const Roots e = benchmark_eigenvalues(b, v);
    c.eigenvalues.push_back(e);
    if (!labelled) {
      c.modes.emplace_back();
      continue;
    }
    // Continue from the last labelled speed to v in steps of at most kMaxStep.
    const int steps = std::max(1, static_cast<int>(std::ceil((v - v_prev) / kMaxStep)));
    for (int k = 1; k <= steps && v > v_prev; ++k) {
      const double vk = k == steps ? v : v_prev + (v - v_prev) * k / steps;
      Roots predicted = prev;
      if (have_prev2 && v_prev > v_prev2)
        for (int i = 0; i < 4; ++i) predicted[i] = prev[i] + (prev[i] - prev2[i]) * ((vk - v_prev) / (v_prev - v_prev2));
      const Roots now = match(benchmark_eigenvalues(b, vk), predicted);
      prev2 = prev;
      v_prev2 = v_prev;
      prev = now;
      v_prev = vk;
      have_prev2 = true;
      if (k == steps) break;
    }
    c.modes.push_back(modes_of(prev));
  }
  return c;
}

BenchmarkModes benchmark_modes(const BenchmarkMatrices& b, double v) {
  return benchmark_eigenvalue_curves(b, {v}).modes[0];
}

BenchmarkCharacteristicSpeeds benchmark_characteristic_speeds(const BenchmarkMatrices& b, double v_max, double dv) {
  if (!(v_max > 0) || !(dv > 0) || dv > kMaxStep)
    throw std::invalid_argument("benchmark_characteristic_speeds: need v_max > 0 and 0 < dv <= 0.01");
  BenchmarkCharacteristicSpeeds cs;
  const int n = static_cast<int>(std::ceil(v_max / dv));
  std::vector<double> grid(n + 1);
  for (int i = 0; i <= n; ++i) grid[i] = std::min(v_max, i * dv);
  const BenchmarkEigenvalueCurves c = benchmark_eigenvalue_curves(b, grid);

  // Inside a bracket the roots are labelled by matching them to the bracket's left end.
  auto modes_near = [&](double v, int i) {
    Roots left{c.modes[i].weave[0], c.modes[i].weave[1], c.modes[i].capsize, c.modes[i].castering};
    return modes_of(match(benchmark_eigenvalues(b, v), left));
  };
  // Squared separation of the two weave roots: positive while they are real, -4 imag^2 once
  // they form a pair; analytic in v through the merger (the roots alone are only accurate
  // to the square root of the rounding error there, their difference squared is not).
  auto separation2 = [&](double v, int i) {
    const BenchmarkModes m = modes_near(v, i);
    const std::complex<double> d = m.weave[0] - m.weave[1];
    return (d * d).real();
  };
  auto hurwitz = [&](double v) {
    const auto a = characteristic_polynomial(b, v);
    return a[1] * a[2] * a[3] - a[0] * a[3] * a[3] - a[4] * a[1] * a[1];
  };
  auto constant_term = [&](double v) { return characteristic_polynomial(b, v)[0]; };

  for (int i = 0; i < n; ++i) {
    const BenchmarkModes& m0 = c.modes[i];
    const BenchmarkModes& m1 = c.modes[i + 1];
    if (!m0.recognised || !m1.recognised) continue;
    if (std::isnan(cs.v_d) && !m0.weave_oscillatory() && m1.weave_oscillatory()) {
      cs.v_d = brent_root([&](double v) { return separation2(v, i); }, grid[i], grid[i + 1], 0.0).x;
      // At the merger the mean of the pair is accurate where each root alone is not.
      const BenchmarkModes md = modes_near(cs.v_d, i);
      cs.double_root = 0.5 * (md.weave[0] + md.weave[1]).real();
    }
    if (std::isnan(cs.v_w) && m0.weave_oscillatory() && m1.weave_oscillatory() && m0.weave[0].real() > 0 &&
        m1.weave[0].real() <= 0) {
      // Orlando's formula: the Hurwitz determinant is a4^2 times the product of the sums of
      // all root pairs, so it vanishes where the weave pair's real part does.
      cs.v_w = brent_root(hurwitz, grid[i], grid[i + 1], 0.0).x;
      const auto a = characteristic_polynomial(b, cs.v_w);
      cs.weave_frequency = std::sqrt(a[1] / a[3]);
    }
    if (std::isnan(cs.v_c) && m0.capsize.imag() == 0.0 && m1.capsize.imag() == 0.0 && m0.capsize.real() < 0 &&
        m1.capsize.real() >= 0)
      cs.v_c = brent_root(constant_term, grid[i], grid[i + 1], 0.0).x;
  }
  return cs;
}

Eigen::Vector4d benchmark_response(const BenchmarkMatrices& b, double v, const Eigen::Vector4d& x0, double t) {
  const Eigen::Matrix4d At = benchmark_state_matrix(b, v) * t;
  return At.exp() * x0;
}

}  // namespace bikedyn
