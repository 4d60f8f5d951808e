// Eigenvalues identified from a time response by fitting exponentials, eq. (19) of the
// wheel paper: y = C0 + sum_k C_k exp(lambda_k t), with real rates and complex pairs
// (a pair contributes exp(sigma t) (A cos(omega t) + B sin(omega t))). The fit is
// variable projection: for given rates the coefficients are a linear least-squares
// problem, so Levenberg-Marquardt (Eigen's) searches the rates alone. This is the paper's
// route to eigenvalues, kept as a check of the exact linearisation that is independent of
// every Jacobian kernel.
#pragma once

#include <Eigen/Dense>
#include <unsupported/Eigen/LevenbergMarquardt>
#include <unsupported/Eigen/NumericalDiff>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

namespace bikedyn {

struct ExponentialModel {
  int real_rates = 0;     // terms C exp(lambda t)
  int pairs = 1;          // oscillatory terms exp(sigma t)(A cos + B sin)
  bool constant = true;   // C0
  int rates() const { return real_rates + 2 * pairs; }
  int coefficients() const { return (constant ? 1 : 0) + real_rates + 2 * pairs; }
};

struct ExponentialFit {
  std::vector<double> real_rates;                 // lambda of the real terms [1/s]
  std::vector<std::complex<double>> pairs;        // sigma + i omega, omega > 0 [1/s]
  Eigen::VectorXd coefficients;                   // C0, real terms, (A, B) per pair
  double rms_residual = 0, rms_signal = 0;
  int evaluations = 0;
  bool ok = false;
  std::string message;
};

namespace detail {

// Basis functions at the given rates (reals, then sigma/omega pairs).
inline Eigen::MatrixXd exponential_basis(const Eigen::VectorXd& t, const ExponentialModel& m, const Eigen::VectorXd& r) {
  Eigen::MatrixXd P(t.size(), m.coefficients());
  int c = 0;
  if (m.constant) P.col(c++).setOnes();
  for (int k = 0; k < m.real_rates; ++k) P.col(c++) = (r[k] * t.array()).exp().matrix();
  for (int k = 0; k < m.pairs; ++k) {
    const double s = r[m.real_rates + 2 * k], w = r[m.real_rates + 2 * k + 1];
    const Eigen::ArrayXd e = (s * t.array()).exp();
    P.col(c++) = (e * (w * t.array()).cos()).matrix();
    P.col(c++) = (e * (w * t.array()).sin()).matrix();
  }
  return P;
}

struct ProjectedResidual : Eigen::DenseFunctor<double> {
  const Eigen::VectorXd& t;
  const Eigen::VectorXd& y;
  ExponentialModel m;
  int* evaluations;
  ProjectedResidual(const Eigen::VectorXd& tt, const Eigen::VectorXd& yy, const ExponentialModel& mm, int* ev)
      : Eigen::DenseFunctor<double>(mm.rates(), static_cast<int>(tt.size())), t(tt), y(yy), m(mm), evaluations(ev) {}
  int operator()(const Eigen::VectorXd& r, Eigen::VectorXd& fvec) const {
    ++*evaluations;
    const Eigen::MatrixXd P = exponential_basis(t, m, r);
    const Eigen::VectorXd c = P.colPivHouseholderQr().solve(y);
    fvec = P * c - y;
    return 0;
  }
};

}  // namespace detail

// Fits `m` to (t, y) from initial rates (reals, then sigma, omega per pair). Times are
// shifted to start at zero, so the coefficients refer to t[0].
inline ExponentialFit fit_exponentials(const std::vector<double>& t_in, const std::vector<double>& y_in,
                                       const ExponentialModel& m, const std::vector<double>& initial_rates) {
  ExponentialFit out;
  const int n = static_cast<int>(t_in.size());
  if (n < 3 * m.coefficients() || static_cast<int>(initial_rates.size()) != m.rates()) {
    out.message = "too few samples or initial rates for the model";
    return out;
  }
  Eigen::VectorXd t(n), y(n);
  for (int i = 0; i < n; ++i) {
    t[i] = t_in[i] - t_in[0];
    y[i] = y_in[i];
  }
  Eigen::VectorXd r = Eigen::Map<const Eigen::VectorXd>(initial_rates.data(), m.rates());
  detail::ProjectedResidual f(t, y, m, &out.evaluations);
  Eigen::NumericalDiff<detail::ProjectedResidual, Eigen::Central> df(f);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<detail::ProjectedResidual, Eigen::Central>> lm(df);
  lm.setXtol(1e-14);
  lm.setFtol(1e-14);
  lm.setMaxfev(4000);
  const auto status = lm.minimize(r);
  Eigen::VectorXd res;
  f(r, res);
  const Eigen::MatrixXd P = detail::exponential_basis(t, m, r);
  out.coefficients = P.colPivHouseholderQr().solve(y);
  out.rms_residual = std::sqrt(res.squaredNorm() / n);
  out.rms_signal = std::sqrt((y.array() - y.mean()).square().mean());
  for (int k = 0; k < m.real_rates; ++k) out.real_rates.push_back(r[k]);
  for (int k = 0; k < m.pairs; ++k)
    out.pairs.push_back({r[m.real_rates + 2 * k], std::fabs(r[m.real_rates + 2 * k + 1])});
  out.ok = status != Eigen::LevenbergMarquardtSpace::ImproperInputParameters && std::isfinite(out.rms_residual);
  out.message = "Levenberg-Marquardt status " + std::to_string(static_cast<int>(status));
  return out;
}

// Initial sigma and omega of a dominant oscillation: omega from the mean spacing of the
// zero crossings of y - mean(y), sigma from the decay of successive peak magnitudes.
inline std::pair<double, double> oscillation_guess(const std::vector<double>& t, const std::vector<double>& y) {
  double mean = 0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  std::vector<double> crossings, peak_t, peak_a;
  double best = 0, best_t = t.empty() ? 0 : t[0];
  for (std::size_t i = 1; i < y.size(); ++i) {
    const double a = y[i - 1] - mean, b = y[i] - mean;
    if (std::fabs(b) > std::fabs(best)) {
      best = b;
      best_t = t[i];
    }
    if ((a < 0) != (b < 0)) {
      crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
      if (crossings.size() > 1) {
        peak_t.push_back(best_t);
        peak_a.push_back(std::log(std::fabs(best) + 1e-300));
      }
      best = 0;
    }
  }
  double omega = 1.0, sigma = 0.0;
  if (crossings.size() >= 2) omega = M_PI * (crossings.size() - 1) / (crossings.back() - crossings.front());
  if (peak_t.size() >= 2) {
    // Least-squares slope of log|peak| against time.
    double mt = 0, ma = 0;
    for (std::size_t i = 0; i < peak_t.size(); ++i) {
      mt += peak_t[i];
      ma += peak_a[i];
    }
    mt /= peak_t.size();
    ma /= peak_t.size();
    double num = 0, den = 0;
    for (std::size_t i = 0; i < peak_t.size(); ++i) {
      num += (peak_t[i] - mt) * (peak_a[i] - ma);
      den += (peak_t[i] - mt) * (peak_t[i] - mt);
    }
    if (den > 0) sigma = num / den;
  }
  return {sigma, omega};
}

}  // namespace bikedyn
