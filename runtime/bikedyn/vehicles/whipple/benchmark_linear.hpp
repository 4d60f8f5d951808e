// The benchmark form of the linearised bicycle (Meijaard, Papadopoulos, Ruina and Schwab
// 2007, eq. 2.1):
//     M q'' + v C1 q' + (g K0 + v^2 K2) q = f,   q = (roll phi, steer delta),
// its eigenvalues against the forward speed v, their modes (weave, capsize, castering), and
// the characteristic speeds, located by root finding (a grid only brackets them).
//
// Knows nothing of any model: the matrices come from a generated kernel (the no-slip
// bicycle's benchmark_matrices) or from anywhere else.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <complex>
#include <functional>
#include <limits>
#include <vector>

namespace bikedyn {

struct BenchmarkMatrices {
  Eigen::Matrix2d M, C1, K0, K2;
  double g = 9.81;
};

// State matrix A(v) of x = (phi, delta, phi', delta'): x' = A x with f = 0.
Eigen::Matrix4d benchmark_state_matrix(const BenchmarkMatrices& b, double v);

// The four eigenvalues of A(v), by decreasing real part (ties: positive imaginary part
// first).
std::array<std::complex<double>, 4> benchmark_eigenvalues(const BenchmarkMatrices& b, double v);

// a0..a4 of det(M s^2 + v C1 s + g K0 + v^2 K2) = a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0.
std::array<double, 5> characteristic_polynomial(const BenchmarkMatrices& b, double v);

// The eigenvalues of one speed sorted into the benchmark's modes (its Figure 3). At v = 0
// the two positive roots are the weave's and the negative ones capsize (the larger) and
// castering; at higher speeds each root keeps the label of the root it continues (see
// benchmark_eigenvalue_curves). Within a mode, a complex pair lists the root with positive
// imaginary part first and two real roots the larger first. Capsize and castering are real
// except where they merge into a pair (the Crescendo does so at low speed).
struct BenchmarkModes {
  bool recognised = false;  // false: no such labelling (e.g. a weave root merged with capsize)
  std::array<std::complex<double>, 2> weave{{{std::numeric_limits<double>::quiet_NaN(), 0.0},
                                             {std::numeric_limits<double>::quiet_NaN(), 0.0}}};
  std::complex<double> capsize{std::numeric_limits<double>::quiet_NaN(), 0.0};
  std::complex<double> castering{std::numeric_limits<double>::quiet_NaN(), 0.0};
  bool weave_oscillatory() const { return weave[0].imag() != 0.0; }
};

// Characteristic speeds (Meijaard et al. 2007, section 4): NaN where the event does not
// happen in [0, v_max].
struct BenchmarkCharacteristicSpeeds {
  double v_d = std::numeric_limits<double>::quiet_NaN();          // real weave pair merges
  double double_root = std::numeric_limits<double>::quiet_NaN();  // the double root there
  double v_w = std::numeric_limits<double>::quiet_NaN();          // weave real part crosses 0
  double weave_frequency = std::numeric_limits<double>::quiet_NaN();  // weave |imag| at v_w
  double v_c = std::numeric_limits<double>::quiet_NaN();          // capsize root crosses 0
  bool self_stable() const { return v_w < v_c; }
};
// Scans [0, v_max] in steps of dv to bracket each event, then converges on it with Brent's
// method, on analytic functions of v: the squared separation of the weave roots (v_d), the
// Hurwitz determinant a1 a2 a3 - a0 a3^2 - a4 a1^2 (v_w, where s = +-i omega with
// omega^2 = a1/a3), and a0 = det(g K0 + v^2 K2) (v_c).
BenchmarkCharacteristicSpeeds benchmark_characteristic_speeds(const BenchmarkMatrices& b, double v_max = 20.0,
                                           double dv = 0.01);

// Eigenvalues and modes at a list of speeds (rows, ascending, >= 0). The labels come from a
// continuation in speed from v = 0 in steps of at most 0.01 m/s: the roots at each step are
// matched to those extrapolated from the two steps before.
struct BenchmarkEigenvalueCurves {
  std::vector<double> v;
  std::vector<std::array<std::complex<double>, 4>> eigenvalues;  // as benchmark_eigenvalues
  std::vector<BenchmarkModes> modes;
};
BenchmarkEigenvalueCurves benchmark_eigenvalue_curves(const BenchmarkMatrices& b, const std::vector<double>& speeds);
BenchmarkModes benchmark_modes(const BenchmarkMatrices& b, double v);

// Response of the linear equations with f = 0 from x0 = (phi, delta, phi', delta'), by the
// matrix exponential: x(t) = exp(A t) x0.
Eigen::Vector4d benchmark_response(const BenchmarkMatrices& b, double v, const Eigen::Vector4d& x0, double t);

}  // namespace bikedyn
