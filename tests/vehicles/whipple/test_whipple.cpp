// The no-slip Whipple bicycle (generated/whipple): the benchmark's published numbers
// (Meijaard, Papadopoulos, Ruina and Schwab 2007; tests/data/meijaard2007_benchmark.json), its published
// closed-form matrices (Appendix A) for other bicycles, the generated kernels against
// finite differences and against each other, no NaN at the singular points, and the
// symbolic linearisation against a numerical one of the emitted nonlinear equations.
#include "bikedyn/vehicles/whipple/benchmark_linear.hpp"
#include "bikedyn/io/bicycle_parameters.hpp"
#include "bikedyn/vehicles/whipple/whipple_bicycle.hpp"
#include "support/parameter_terms.hpp"
#include "support/benchmark_closed_form.hpp"
#include "vehicles/whipple/whipple_states.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <random>

namespace bikedyn {
namespace {

using Model = WhippleModel;
using Sim = WhippleSystem;
using Info = ModelInfo<Model>;

// ---- The reference ---------------------------------------------------------------------

const nlohmann::json& reference() {
  static const nlohmann::json j = [] {
    std::ifstream in(BIKEDYN_BENCHMARK_JSON);
    if (!in) throw std::runtime_error("cannot read the benchmark reference " BIKEDYN_BENCHMARK_JSON);
    return nlohmann::json::parse(in);
  }();
  return j;
}

// The reference's own parameter set (not BicycleParameters::benchmark()): the published
// numbers are the truth, so the parameters come from the same source.
BicycleParameters reference_parameters() {
  BicycleParameters b;
  for (const char* n : BicycleParameters::names()) b[n] = reference()["parameters"].at(n).get<double>();
  return b;
}

Eigen::Matrix2d reference_matrix(const char* name) {
  const auto& m = reference()["matrices"].at(name);
  Eigen::Matrix2d r;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) r(i, j) = m.at(i).at(j).get<double>();
  return r;
}

// closed_form(): Meijaard et al. (2007) Appendix A, in support/benchmark_closed_form.hpp.

double max_abs_diff(const Eigen::Matrix2d& a, const Eigen::Matrix2d& b) { return (a - b).cwiseAbs().maxCoeff(); }

// ---- Published numbers -----------------------------------------------------------------

TEST(WhippleBenchmark, MatricesMatchThePublishedValuesTo1em12) {
  const BenchmarkMatrices b = whipple_benchmark_matrices(reference_parameters());
  const std::pair<const char*, const Eigen::Matrix2d*> ms[] = {{"M", &b.M}, {"C1", &b.C1}, {"K0", &b.K0}, {"K2", &b.K2}};
  for (const auto& [name, m] : ms) {
    const Eigen::Matrix2d ref = reference_matrix(name);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        EXPECT_NEAR((*m)(i, j), ref(i, j), 1e-12) << name << "(" << i << "," << j << ")";
    RecordProperty(std::string("max_abs_error_") + name, std::to_string(max_abs_diff(*m, ref)));
  }
}

TEST(WhippleBenchmark, EigenvalueTableMatchesTo1em11) {
  const BenchmarkMatrices b = whipple_benchmark_matrices(reference_parameters());
  const auto& table = reference()["eigenvalues_vs_speed"]["rows"];
  std::vector<double> speeds;
  for (const auto& row : table) speeds.push_back(row.at(0).get<double>());
  const BenchmarkEigenvalueCurves c = benchmark_eigenvalue_curves(b, speeds);
  double worst = 0;
  for (std::size_t k = 0; k < table.size(); ++k) {
    const auto& row = table[k];
    const BenchmarkModes& m = c.modes[k];
    ASSERT_TRUE(m.recognised && m.weave_oscillatory()) << "v = " << speeds[k];
    const double got[4] = {m.weave[0].real(), m.weave[0].imag(), m.capsize.real(), m.castering.real()};
    const char* names[4] = {"weave real", "weave |imag|", "capsize", "castering"};
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(got[i], row.at(i + 1).get<double>(), 1e-11) << names[i] << " at v = " << speeds[k];
      worst = std::max(worst, std::fabs(got[i] - row.at(i + 1).get<double>()));
    }
    EXPECT_EQ(m.capsize.imag(), 0.0);
    EXPECT_EQ(m.castering.imag(), 0.0);
  }
  RecordProperty("max_abs_error_eigenvalues", std::to_string(worst));
}

TEST(WhippleBenchmark, EigenvaluesAtRestAreThePublishedRealPairs) {
  // The reference's note: at v = 0 the roots are +-3.13164324790656 and +-5.53094371765393.
  const BenchmarkMatrices b = whipple_benchmark_matrices(reference_parameters());
  const auto e = benchmark_eigenvalues(b, 0.0);
  const double expected[4] = {5.53094371765393, 3.13164324790656, -3.13164324790656, -5.53094371765393};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(e[i].real(), expected[i], 1e-11);
    EXPECT_EQ(e[i].imag(), 0.0);
  }
}

TEST(WhippleBenchmark, CharacteristicSpeedsMatchTo1em10) {
  const BenchmarkMatrices b = whipple_benchmark_matrices(reference_parameters());
  const BenchmarkCharacteristicSpeeds cs = benchmark_characteristic_speeds(b);
  const auto& r = reference()["characteristic_speeds"];
  EXPECT_NEAR(cs.v_d, r["v_d_real_pair_merges_into_weave"].get<double>(), 1e-10);
  EXPECT_NEAR(cs.double_root, r["double_root_at_v_d"].get<double>(), 1e-10);
  EXPECT_NEAR(cs.v_w, r["v_w_weave_speed"].get<double>(), 1e-10);
  EXPECT_NEAR(cs.weave_frequency, r["weave_frequency_at_v_w_rad_per_s"].get<double>(), 1e-10);
  EXPECT_NEAR(cs.v_c, r["v_c_capsize_speed"].get<double>(), 1e-10);
  EXPECT_TRUE(cs.self_stable());
  // The roots found are where the eigenvalues say they are.
  const BenchmarkModes at_w = benchmark_modes(b, cs.v_w);
  EXPECT_NEAR(at_w.weave[0].real(), 0.0, 1e-12);
  const BenchmarkModes at_c = benchmark_modes(b, cs.v_c);
  EXPECT_NEAR(at_c.capsize.real(), 0.0, 1e-12);
}

TEST(WhippleBenchmark, TheParameterFileGivesTheSameMatrices) {
  const BenchmarkMatrices f = whipple_benchmark_matrices(read_bicycle_parameters(BIKEDYN_DATA_DIR "/bicycles/BenchmarkBenchmark.txt"));
  for (const char* n : {"M", "C1", "K0", "K2"}) {
    const Eigen::Matrix2d& m = n[0] == 'M' ? f.M : n[1] == '1' ? f.C1 : n[1] == '0' ? f.K0 : f.K2;
    EXPECT_LT(max_abs_diff(m, reference_matrix(n)), 1e-12) << n;
  }
}

// ---- The published closed form, for other bicycles --------------------------------------

TEST(WhippleClosedForm, TheTestsFormulasReproduceTheBenchmark) {
  // Guards the closed form used below against typing errors.
  const BenchmarkMatrices c = closed_form(reference_parameters());
  EXPECT_LT(max_abs_diff(c.M, reference_matrix("M")), 1e-12);
  EXPECT_LT(max_abs_diff(c.C1, reference_matrix("C1")), 1e-12);
  EXPECT_LT(max_abs_diff(c.K0, reference_matrix("K0")), 1e-12);
  EXPECT_LT(max_abs_diff(c.K2, reference_matrix("K2")), 1e-12);
}

void expect_closed_form(const BicycleParameters& p, const std::string& what) {
  const BenchmarkMatrices g = whipple_benchmark_matrices(p);
  const BenchmarkMatrices c = closed_form(p);
  const std::pair<const Eigen::Matrix2d*, const Eigen::Matrix2d*> pairs[] = {{&g.M, &c.M}, {&g.C1, &c.C1}, {&g.K0, &c.K0}, {&g.K2, &c.K2}};
  const char* names[] = {"M", "C1", "K0", "K2"};
  for (int k = 0; k < 4; ++k) {
    const double scale = std::max(1.0, pairs[k].second->cwiseAbs().maxCoeff());
    EXPECT_LT(max_abs_diff(*pairs[k].first, *pairs[k].second), 1e-12 * scale) << what << ": " << names[k] << "\n"
                                                                              << *pairs[k].first << "\nvs\n"
                                                                              << *pairs[k].second;
  }
}

TEST(WhippleClosedForm, CrescendoMatchesTheClosedForm) {
  expect_closed_form(read_bicycle_parameters(BIKEDYN_DATA_DIR "/bicycles/CrescendoBenchmark.txt"), "Crescendo");
}

TEST(WhippleClosedForm, RandomBicyclesMatchTheClosedForm) {
  std::mt19937_64 rng(2007);
  std::uniform_real_distribution<double> f(0.6, 1.4), fi(0.95, 1.05), tilt(-0.3, 0.6), sgn(-1, 1), polar(1.2, 1.95);
  int checked = 0;
  for (int trial = 0; trial < 200 && checked < 40; ++trial) {
    BicycleParameters p = BicycleParameters::benchmark();
    // Geometry and masses widely, inertias narrowly (the benchmark's are near the triangle
    // inequality), the wheels' polar moments within their bound 2 Ixx.
    for (const char* n : {"w", "rR", "mR", "xB", "zB", "mB", "xH", "zH", "mH", "rF", "mF", "g"}) p[n] *= f(rng);
    for (const char* n : {"IRxx", "IBxx", "IByy", "IBzz", "IHxx", "IHyy", "IHzz", "IFxx"}) p[n] *= fi(rng);
    p.IRyy = polar(rng) * p.IRxx;
    p.IFyy = polar(rng) * p.IFxx;
    p.lambda = tilt(rng);
    p.c *= 2 * sgn(rng);  // negative trail too
    p.IBxz *= sgn(rng);
    p.IHxz *= sgn(rng);
    try {
      validate(p, "random");
    } catch (const std::invalid_argument&) {
      continue;
    }
    expect_closed_form(p, "random bicycle " + std::to_string(trial));
    ++checked;
  }
  EXPECT_GE(checked, 40);
}

TEST(WhippleCrescendo, EigenvaluesAndCharacteristicSpeedsAreFound) {
  const BenchmarkMatrices b = whipple_benchmark_matrices(read_bicycle_parameters(BIKEDYN_DATA_DIR "/bicycles/CrescendoBenchmark.txt"));
  const BenchmarkCharacteristicSpeeds cs = benchmark_characteristic_speeds(b);
  ASSERT_TRUE(std::isfinite(cs.v_d) && std::isfinite(cs.v_w) && std::isfinite(cs.v_c));
  EXPECT_TRUE(cs.self_stable());
  // Consistent with the eigenvalues on either side of each speed.
  EXPECT_GT(benchmark_modes(b, cs.v_w - 1e-3).weave[0].real(), 0.0);
  EXPECT_LT(benchmark_modes(b, cs.v_w + 1e-3).weave[0].real(), 0.0);
  EXPECT_LT(benchmark_modes(b, cs.v_c - 1e-3).capsize.real(), 0.0);
  EXPECT_GT(benchmark_modes(b, cs.v_c + 1e-3).capsize.real(), 0.0);
  EXPECT_FALSE(benchmark_modes(b, cs.v_d - 1e-3).weave_oscillatory());
  EXPECT_TRUE(benchmark_modes(b, cs.v_d + 1e-3).weave_oscillatory());
  // Its capsize and castering roots merge into a pair at low speed: labelled, not weave.
  const BenchmarkModes low = benchmark_modes(b, 1.0);
  EXPECT_TRUE(low.recognised);
  EXPECT_NE(low.capsize.imag(), 0.0);
  EXPECT_FALSE(low.weave_oscillatory());
}

// ---- Kernels -----------------------------------------------------------------------------

using test::random_state;
using test::whipple_defaults;
Sim::Params defaults() { return whipple_defaults(); }

TEST(WhippleKernels, ConstraintBiasIsTheTimeDerivativeOfTheConstraint) {
  // c(q, u) = d/dt (A(q) u) at fixed u: the derivative of A(q + s q') u along q' = N(q) u.
  std::mt19937_64 rng(2);
  const Sim::Params p = defaults();
  Sim sim(p);
  std::uniform_real_distribution<double> a(-2, 2);
  for (int trial = 0; trial < 20; ++trial) {
    Sim::Coordinates q, qd;
    Sim::Speeds u;
    random_state(rng, sim, q, u);
    for (int i = 0; i < Model::kNu; ++i) u[i] += a(rng);  // any u: the identity holds off the constraint too
    Model::kinematics(0, q.data(), u.data(), nullptr, nullptr, p.data(), test::parameter_terms_of<Model>(p.data()).data(), qd.data());
    Eigen::Matrix<double, 3, 1> c;
    ASSERT_EQ(Model::velocity_constraint_bias(0, q.data(), u.data(), nullptr, nullptr, p.data(), test::parameter_terms_of<Model>(p.data()).data(), c.data()), 0);
    auto Au = [&](double s) {
      Eigen::Matrix<double, 3, Model::kNu> A;
      const Sim::Coordinates qs = q + s * qd;
      Model::velocity_constraint(0, qs.data(), nullptr, nullptr, nullptr, p.data(), test::parameter_terms_of<Model>(p.data()).data(), A.data());
      return Eigen::Vector3d(A * u);
    };
    const double h = 1e-5;
    const Eigen::Vector3d fd = (Au(h) - Au(-h)) / (2 * h);
    EXPECT_LT((c - fd).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, c.cwiseAbs().maxCoeff())) << c.transpose() << " vs "
                                                                                             << fd.transpose();
  }
}

TEST(WhippleKernels, DependentSpeedsKeepTheFrontContactOnTheRoad) {
  // The velocity constraints include the derivative of the holonomic one: h_q N u = 0.
  std::mt19937_64 rng(3);
  const Sim::Params p = defaults();
  Sim sim(p);
  for (int trial = 0; trial < 20; ++trial) {
    Sim::Coordinates q, qd;
    Sim::Speeds u;
    random_state(rng, sim, q, u);
    double h, jac[Model::kNq];
    Model::holonomic(0, q.data(), nullptr, nullptr, nullptr, p.data(), test::parameter_terms_of<Model>(p.data()).data(), &h);
    EXPECT_LT(std::fabs(h), 1e-14);
    Model::holonomic_jac_q(0, q.data(), nullptr, nullptr, nullptr, p.data(), test::parameter_terms_of<Model>(p.data()).data(), jac);
    Model::kinematics(0, q.data(), u.data(), nullptr, nullptr, p.data(), test::parameter_terms_of<Model>(p.data()).data(), qd.data());
    double hdot = 0;
    for (int j = 0; j < Model::kNq; ++j) hdot += jac[j] * qd[j];
    EXPECT_LT(std::fabs(hdot), 1e-12 * std::max(1.0, u.cwiseAbs().maxCoeff()));
  }
}

TEST(WhippleKernels, MassMatrixSymmetricPositiveDefiniteAndKernelsAgree) {
  std::mt19937_64 rng(4);
  const Sim::Params p = defaults();
  Sim sim(p);
  for (int trial = 0; trial < 20; ++trial) {
    Sim::Coordinates q;
    Sim::Speeds u;
    random_state(rng, sim, q, u);
    const double in[2] = {0.3, -0.7};
    Eigen::Matrix<double, 6, 6> M, M2, M3;
    Sim::Speeds f, f2, f3;
    Eigen::Vector3d c, c2;
    ASSERT_EQ(Model::mass_matrix(0, q.data(), u.data(), nullptr, in, p.data(), test::parameter_terms_of<Model>(p.data()).data(), M.data()), 0);
    ASSERT_EQ(Model::forcing(0, q.data(), u.data(), nullptr, in, p.data(), test::parameter_terms_of<Model>(p.data()).data(), f.data()), 0);
    ASSERT_EQ(Model::dynamics(0, q.data(), u.data(), nullptr, in, p.data(), test::parameter_terms_of<Model>(p.data()).data(), M2.data(), f2.data()), 0);
    ASSERT_EQ(Model::constrained_dynamics(0, q.data(), u.data(), nullptr, in, p.data(), test::parameter_terms_of<Model>(p.data()).data(), M3.data(), f3.data(), c.data()), 0);
    ASSERT_EQ(Model::velocity_constraint_bias(0, q.data(), u.data(), nullptr, in, p.data(), test::parameter_terms_of<Model>(p.data()).data(), c2.data()), 0);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-13 * M.cwiseAbs().maxCoeff());
    using Solver = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>;
    EXPECT_GT(Solver(M).eigenvalues().minCoeff(), 0.0);
    EXPECT_LT((M - M2).cwiseAbs().maxCoeff() + (M - M3).cwiseAbs().maxCoeff(), 1e-12 * M.cwiseAbs().maxCoeff());
    EXPECT_LT((f - f2).cwiseAbs().maxCoeff() + (f - f3).cwiseAbs().maxCoeff(), 1e-11 * std::max(1.0, f.cwiseAbs().maxCoeff()));
    EXPECT_LT((c - c2).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, c.cwiseAbs().maxCoeff()));
  }
}

TEST(WhippleKernels, ReferenceConfigurationOfRandomBicycles) {
  // Upright, unsteered, pitch 0: the front contact is on the road at (w, 0).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> f(0.6, 1.4);
  Sim::Coordinates q = Sim::Coordinates::Zero();
  Sim::Speeds u = Sim::Speeds::Zero();
  for (int trial = 0; trial < 20; ++trial) {
    BicycleParameters b = BicycleParameters::benchmark();
    for (const char* n : {"w", "c", "lambda", "rR", "rF"}) b[n] *= f(rng);
    const Sim::Params p = whipple_parameters(b);
    double h, y[Model::kNoutputs];
    Model::holonomic(0, q.data(), nullptr, nullptr, nullptr, p.data(), test::parameter_terms_of<Model>(p.data()).data(), &h);
    Model::outputs(0, q.data(), u.data(), nullptr, nullptr, p.data(), test::parameter_terms_of<Model>(p.data()).data(), y);
    EXPECT_NEAR(h, 0.0, 1e-15);
    EXPECT_NEAR(y[Info::output("front_contact_x")], b.w, 1e-14);
    EXPECT_NEAR(y[Info::output("front_contact_y")], 0.0, 1e-15);
  }
}

TEST(WhippleKernels, NoNaNAtZeroSteerRollOrSpeed) {
  const Sim::Params p = defaults();
  Sim sim(p);
  std::vector<double> out(64);
  // Every kernel at the upright rest state, upright rolling, and with roll or steer alone.
  for (const auto& [roll, steer, speed] : std::vector<std::tuple<double, double, double>>{
           {0, 0, 0}, {0, 0, 5}, {0.3, 0, 0}, {0, 0.4, 0}, {0, 0, -3}, {0.2, -0.5, 0}}) {
    WhippleStart s;
    s.speed = speed;
    s.roll = roll;
    s.steer = steer;
    s.roll_rate = 0.0;
    Sim::Coordinates q;
    Sim::Speeds u;
    const auto x = whipple_start_state(sim, s, &q, &u);
    const double in[2] = {0, 0};
    double M[36], f[6], A[18], c[3], h, jac[8], qd[8], y[Model::kNoutputs], bm[16];
    EXPECT_EQ(Model::mass_matrix(0, q.data(), u.data(), nullptr, in, p.data(), test::parameter_terms_of<Model>(p.data()).data(), M), 0);
    EXPECT_EQ(Model::forcing(0, q.data(), u.data(), nullptr, in, p.data(), test::parameter_terms_of<Model>(p.data()).data(), f), 0);
    EXPECT_EQ(Model::dynamics(0, q.data(), u.data(), nullptr, in, p.data(), test::parameter_terms_of<Model>(p.data()).data(), M, f), 0);
    EXPECT_EQ(Model::constrained_dynamics(0, q.data(), u.data(), nullptr, in, p.data(), test::parameter_terms_of<Model>(p.data()).data(), M, f, c), 0);
    EXPECT_EQ(Model::velocity_constraint(0, q.data(), u.data(), nullptr, in, p.data(), test::parameter_terms_of<Model>(p.data()).data(), A), 0);
    EXPECT_EQ(Model::velocity_constraint_bias(0, q.data(), u.data(), nullptr, in, p.data(), test::parameter_terms_of<Model>(p.data()).data(), c), 0);
    EXPECT_EQ(Model::holonomic(0, q.data(), u.data(), nullptr, in, p.data(), test::parameter_terms_of<Model>(p.data()).data(), &h), 0);
    EXPECT_EQ(Model::holonomic_jac_q(0, q.data(), u.data(), nullptr, in, p.data(), test::parameter_terms_of<Model>(p.data()).data(), jac), 0);
    EXPECT_EQ(Model::kinematics(0, q.data(), u.data(), nullptr, in, p.data(), test::parameter_terms_of<Model>(p.data()).data(), qd), 0);
    EXPECT_EQ(Model::outputs(0, q.data(), u.data(), nullptr, in, p.data(), test::parameter_terms_of<Model>(p.data()).data(), y), 0);
    EXPECT_EQ(Model::benchmark_matrices(0, q.data(), u.data(), nullptr, in, p.data(), test::parameter_terms_of<Model>(p.data()).data(), bm, bm + 4, bm + 8, bm + 12), 0);
    Sim::State xd;
    ASSERT_EQ(sim.rhs(0.0, x.data(), xd.data()), 0) << sim.last_error();
    for (int i = 0; i < Sim::kN; ++i) EXPECT_TRUE(std::isfinite(xd[i]));
    for (int i = 0; i < Model::kNu; ++i) EXPECT_TRUE(std::isfinite(u[i]));
  }
  // The linear analysis at rest and in reverse.
  const BenchmarkMatrices b = whipple_benchmark_matrices(p);
  for (double v : {0.0, -2.0})
    for (const auto& e : benchmark_eigenvalues(b, v)) EXPECT_TRUE(std::isfinite(e.real()) && std::isfinite(e.imag()));
}

// ---- The symbolic linearisation against the emitted nonlinear equations -----------------

TEST(WhippleLinearisation, NumericalJacobianOfTheNonlinearModelIsTheBenchmarkForm) {
  // Central differences of the reduced ODE that the simulator integrates, at upright
  // straight running, in the rows and columns of (roll, steer, roll rate, steer rate): the
  // state matrix of M q'' + v C1 q' + (g K0 + v^2 K2) q = 0 from the symbolic kernel.
  const Sim::Params p = defaults();
  Sim sim(p);
  const BenchmarkMatrices b = whipple_benchmark_matrices(p);
  const int free_roll = 3, free_steer = 5;  // free coordinates: x, y, yaw, roll, rear wheel, steer, front wheel
  const int cols[4] = {free_roll, free_steer, Sim::kNf + Info::u("roll_rate"), Sim::kNf + Info::u("steer_rate")};
  ASSERT_EQ(Sim::kNf, 7);
  for (double v : {0.5, 3.0, 5.0, 8.0}) {
    WhippleStart s;
    s.speed = v;
    s.roll_rate = 0;
    const Sim::State x0 = whipple_start_state(sim, s);
    Eigen::Matrix4d J;
    for (int j = 0; j < 4; ++j) {
      const double h = 1e-6;
      Sim::State a = x0, c = x0, fa, fc;
      a[cols[j]] += h;
      c[cols[j]] -= h;
      ASSERT_EQ(sim.rhs(0, a.data(), fa.data()), 0);
      ASSERT_EQ(sim.rhs(0, c.data(), fc.data()), 0);
      for (int i = 0; i < 4; ++i) J(i, j) = (fa[cols[i]] - fc[cols[i]]) / (2 * h);
    }
    const Eigen::Matrix4d A = benchmark_state_matrix(b, v);
    EXPECT_LT((J - A).cwiseAbs().maxCoeff(), 2e-7 * A.cwiseAbs().maxCoeff()) << "v = " << v << "\n" << J << "\nvs\n" << A;
  }
}

}  // namespace
}  // namespace bikedyn
