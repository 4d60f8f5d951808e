// Physics of the single-wheel models, beyond numbers: the mass matrix, the kinetic
// energy it implies, the unit quaternion kept by the simulator, the energy balance of the
// Euler disc, and the relaxation variant at rest.
#include "support/parameter_terms.hpp"
#include "support/model_kernels.hpp"
#include "support/rounding.hpp"
#include "vehicles/wheel/wheel_models.hpp"
#include "vehicles/wheel/wheel_states.hpp"

#include "bikedyn/integrate/simulator.hpp"
#include "bikedyn/vehicles/wheel/wheel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace bikedyn::test {
namespace {

template <class Model>
class PhysicsTest : public ::testing::Test {};
TYPED_TEST_SUITE(PhysicsTest, AllWheelModels, ModelNames);

template <class Model>
class VariantTest : public ::testing::Test {};
TYPED_TEST_SUITE(VariantTest, WheelVariants, ModelNames);

template <class Model>
Eigen::Matrix<double, Model::kNu, Model::kNu> mass_matrix_at(const KernelPoint& x) {
  Eigen::Matrix<double, Model::kNu, Model::kNu> M;
  EXPECT_EQ(kernel_named<Model>("mass_matrix").call(x, M.data()), 0);
  return M;
}

// M symmetric positive definite at random valid states and at states with the wheel
// lifted off the road; and the kinetic energy output equals u^T M u / 2, since M is the
// Hessian of the kinetic energy in the speeds.
TYPED_TEST(PhysicsTest, MassMatrixIsSymmetricPositiveDefiniteAndGivesTheKineticEnergy) {
  using Model = TypeParam;
  std::mt19937_64 rng(4);
  const int i_ke = ModelInfo<Model>::output("kinetic_energy");
  double worst_asymmetry = 0, worst_condition = 0;
  for (int k = 0; k < 500; ++k) {
    const auto p = is_baked<Model>() ? default_parameters<Model>() : random_wheel_parameters<Model>(rng);
    double x[Model::kNq + Model::kNu + Model::kNz];
    random_wheel_state<Model>(rng, p.data(), x);
    if (k % 2) x[ModelInfo<Model>::state("z")] += 0.05;
    const KernelPoint pt = point_from_state<Model>(x, p);
    const auto M = mass_matrix_at<Model>(pt);
    // Rounding only: entries (i, j) and (j, i) are separate expressions of one quantity.
    const double asym = (M - M.transpose()).cwiseAbs().maxCoeff() / M.cwiseAbs().maxCoeff();
    worst_asymmetry = std::max(worst_asymmetry, asym);
    EXPECT_LE(asym, 1e-14) << "state " << k;
    const Eigen::SelfAdjointEigenSolver<decltype(M)> eig(0.5 * (M + M.transpose()));
    ASSERT_EQ(eig.info(), Eigen::Success);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << "state " << k << ": M is not positive definite";
    worst_condition = std::max(worst_condition, eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff());

    double y[Model::kNoutputs];
    ASSERT_EQ(kernel_named<Model>("outputs").call(pt, y), 0);
    const Eigen::Map<const Eigen::Matrix<double, Model::kNu, 1>> u(pt.u.data());
    const double ke = 0.5 * u.dot(M * u);
    EXPECT_NEAR(y[i_ke], ke, 1e-13 * ke) << "state " << k;
  }
  std::printf("  worst relative asymmetry %.3g, worst condition number %.3g\n", worst_asymmetry, worst_condition);
}

// The dynamics kernel gives the same M and f as mass_matrix and forcing, up to the
// rounding of the two (differently shared) computations, measured by directed rounding.
TYPED_TEST(PhysicsTest, DynamicsKernelAgreesWithMassMatrixAndForcing) {
  using Model = TypeParam;
  constexpr int nu = Model::kNu;
  std::mt19937_64 rng(5);
  for (int k = 0; k < 200; ++k) {
    const auto p = is_baked<Model>() ? default_parameters<Model>() : random_wheel_parameters<Model>(rng);
    double x[Model::kNq + Model::kNu + Model::kNz];
    random_wheel_state<Model>(rng, p.data(), x);
    const KernelPoint pt = point_from_state<Model>(x, p);
    std::vector<double> together(nu * nu + nu), apart(nu * nu + nu);
    const auto s1 = rounding_spread(together.size(), [&](double* o) { kernel_named<Model>("dynamics").call(pt, o); },
                                    together.data());
    const auto s2 = rounding_spread(
        together.size(),
        [&](double* o) {
          kernel_named<Model>("mass_matrix").call(pt, o);
          kernel_named<Model>("forcing").call(pt, o + nu * nu);
        },
        apart.data());
    for (std::size_t i = 0; i < together.size(); ++i)
      EXPECT_NEAR(together[i], apart[i], 8 * (s1[i] + s2[i]) + 1e-15 * std::fabs(apart[i]))
          << (i < nu * nu ? "mass matrix entry " : "forcing entry ") << i << ", state " << k;
  }
}

template <class Model>
struct EulerDiscRun {
  double e0 = 0, e_end = 0, worst_rise = 0, worst_step_norm_error = 0;
  long steps = 0;
  double t_end = 0;
};

// Steps CVODE through the Euler disc (the wheel paper's Figure 4 start: 0.62 m/s, 15
// degrees of lean, rolling without slip) and watches energy and quaternion norm at every
// internal step.
template <class Model>
EulerDiscRun<Model> step_euler_disc(double rtol, double t_end) {
  using Sim = Simulator<Model>;
  const typename Sim::Params p = Eigen::Map<const typename Sim::Params>(Model::p_defaults());
  SolverOptions so;
  so.rtol = rtol;
  so.atol = 1e-2 * rtol;
  Sim sim(p, so);
  sim.add_stop({"sin_theta", 0.1, -1, "the wheel lies nearly flat"});
  sim.prepare(rolling_wheel_state<Model>(p, RollingWheelStart{}), 0.0, t_end);
  const int ie = ModelInfo<Model>::output("energy");
  const int k = Model::kQuaternions[0];
  double y[Model::kNoutputs];
  EXPECT_EQ(sim.system().outputs(0.0, sim.state(), y), 0);
  EulerDiscRun<Model> r;
  r.e0 = y[ie];
  double lowest = r.e0;
  for (;;) {
    const int flag = sim.step(t_end);
    if (flag < 0) {
      ADD_FAILURE() << Model::kName << ": CVODE failed with flag " << flag << " at t = " << sim.time() << ": "
                    << sim.system().last_error();
      break;
    }
    ++r.steps;
    EXPECT_EQ(sim.system().outputs(sim.time(), sim.state(), y), 0);
    r.worst_rise = std::max(r.worst_rise, y[ie] - lowest);
    lowest = std::min(lowest, y[ie]);
    const double* x = sim.state();
    const double norm = std::sqrt(x[k] * x[k] + x[k + 1] * x[k + 1] + x[k + 2] * x[k + 2] + x[k + 3] * x[k + 3]);
    r.worst_step_norm_error = std::max(r.worst_step_norm_error, std::fabs(norm - 1));
    if (flag == CV_ROOT_RETURN || flag == CV_TSTOP_RETURN || sim.time() >= t_end) break;
  }
  r.e_end = y[ie];
  r.t_end = sim.time();
  return r;
}

// Total energy (kinetic + gravity + tyre springs) never increases: the tyre's slip forces
// and vertical damping only dissipate at the default parameters (camber stiffness 0; the
// relaxation springs' energy is exact for load-independent stiffness, which the defaults
// have). What the integrator may add is its error. CVODE keeps each step's local error
// below rtol |x_i| + atol per component, and the energy is a smooth function of the state
// whose terms (m g z, kinetic energy, kz pen^2 / 2) change by about rtol times their size
// under such errors, so the numerical energy can rise above its running minimum by a few
// rtol E (measured: 7 rtol E at rtol = 1e-6, nothing at 1e-8). The test allows
// 100 rtol E0, checked at every internal step, at two tolerances, so the allowance
// shrinks with the tolerance; and it checks that the run dissipated much more than that.
TYPED_TEST(VariantTest, EnergyNeverIncreasesOverEulerDiscRuns) {
  using Model = TypeParam;
  for (double rtol : {1e-6, 1e-8}) {
    const auto r = step_euler_disc<Model>(rtol, 20.0);
    const double allowed = 100 * rtol * r.e0;
    std::printf("  %s rtol %g: %ld steps to t = %.3f s, energy %.6f -> %.6f J, worst rise %.3g J (%.3g rtol E0), "
                "allowed %.3g J\n",
                Model::kName, rtol, r.steps, r.t_end, r.e0, r.e_end, r.worst_rise, r.worst_rise / (rtol * r.e0),
                allowed);
    EXPECT_LE(r.worst_rise, allowed) << "rtol " << rtol;
    EXPECT_LT(r.e_end, r.e0 - 1e3 * allowed) << "the run dissipated too little to tell";
  }
}

// The quaternion stays on the unit sphere: to rounding at every internal step (CVODE's
// projection, SolverOptions::project), and to 1e-9 at the sampled outputs of
// run(), which CVODE interpolates between projected steps (the interpolant leaves the
// sphere by ~(h omega)^3 per step, ~1e-10 here).
TYPED_TEST(VariantTest, QuaternionNormHeldOverEulerDiscRun) {
  using Model = TypeParam;
  const auto r = step_euler_disc<Model>(1e-8, 20.0);
  EXPECT_LE(r.worst_step_norm_error, 1e-13);

  using Sim = Simulator<Model>;
  const typename Sim::Params p = Eigen::Map<const typename Sim::Params>(Model::p_defaults());
  Sim sim(p);
  sim.add_stop({"sin_theta", 0.1, -1, "the wheel lies nearly flat"});
  const SimulationResult res = sim.run(rolling_wheel_state<Model>(p, RollingWheelStart{}), 0.0, 20.0, 1e-3);
  ASSERT_TRUE(res.ok()) << res.message;
  const int k = Model::kQuaternions[0];
  double worst = 0;
  for (std::size_t s = 0; s < res.samples(); ++s) {
    double n2 = 0;
    for (int i = 0; i < 4; ++i) n2 += res.state(s, k + i) * res.state(s, k + i);
    worst = std::max(worst, std::fabs(std::sqrt(n2) - 1));
  }
  std::printf("  %s: |q| - 1 at most %.3g at internal steps, %.3g at %zu samples\n", Model::kName,
              r.worst_step_norm_error, worst, res.samples());
  EXPECT_LE(worst, 1e-9);
}

// ---- The relaxation variant at zero speed ------------------------------------------------

using Relax = models::WheelRelax;
using RelaxSim = Simulator<Relax>;

RelaxSim::Params relax_defaults() { return Eigen::Map<const RelaxSim::Params>(Relax::p_defaults()); }

// Every kernel returns 0 and only finite numbers at x (with a = M^-1 f as the runtime
// passes it, and a = 0).
void expect_all_kernels_finite(const RelaxSim::State& x, const std::string& what) {
  const auto p = relax_defaults();
  for (const auto& a : {std::vector<double>(Relax::kNu, 0.0), std::vector<double>(Relax::kNu, 1.0)}) {
    const KernelPoint pt = point_from_state<Relax>(x.data(), std::vector<double>(p.data(), p.data() + p.size()), a);
    for (const auto& k : all_kernels<Relax>()) {
      std::vector<double> out(k.size + 1, 0.0);
      EXPECT_EQ(k.call(pt, out.data()), 0) << what << ": " << k.name;
      for (std::size_t i = 0; i < k.size; ++i) EXPECT_TRUE(std::isfinite(out[i])) << what << ": " << k.name << "[" << i << "]";
    }
  }
}

RelaxSim::State at_rest(double lean_deg, double slip_kappa = 0.0, double slip_alpha = 0.0) {
  RollingWheelStart s;
  s.speed = 0.0;
  s.lean_deg = lean_deg;
  RelaxSim::State x = rolling_wheel_state<Relax>(relax_defaults(), s);
  x[ModelInfo<Relax>::state("kappa")] = slip_kappa;
  x[ModelInfo<Relax>::state("alpha")] = slip_alpha;
  return x;
}

TEST(RelaxationAtZeroSpeed, KernelsAreFiniteAtRestUprightAndFallen) {
  expect_all_kernels_finite(at_rest(0.0), "at rest upright");
  expect_all_kernels_finite(at_rest(0.0, 0.2, -0.1), "at rest upright with relaxed slip left");
  for (double lean : {30.0, 60.0, 85.0, 89.0})
    expect_all_kernels_finite(at_rest(lean), "at rest, fallen to " + std::to_string(lean) + " degrees");
  RelaxSim::State lifted = at_rest(0.0);
  lifted[ModelInfo<Relax>::state("z")] += 0.1;
  expect_all_kernels_finite(lifted, "at rest, lifted off the road");
  // The slip relaxation at zero speed: kappa' = -v_sx / sigma, nothing divides by |v_cx|.
  const auto x = at_rest(0.0, 0.2, -0.1);
  double zdot[Relax::kNz];
  const auto p = relax_defaults();
  ASSERT_EQ(Relax::relaxation(0, x.data(), x.data() + Relax::kNq, x.data() + Relax::kNq + Relax::kNu, nullptr,
                              p.data(), test::parameter_terms_of<Relax>(p.data()).data(), zdot),
            0);
  EXPECT_EQ(zdot[0], 0.0);  // no slip velocity, no speed: the relaxed slip stays
  EXPECT_EQ(zdot[1], 0.0);
}

// Lying exactly flat, e_l is undefined (eq. 2 divides by |n x e_s| = 0; the paper notes
// say so): the kernels must say so by their status, not return garbage as success.
TEST(RelaxationAtZeroSpeed, LyingExactlyFlatIsReportedNotHidden) {
  const auto x = at_rest(90.0);
  const auto p = relax_defaults();
  const KernelPoint pt = point_from_state<Relax>(x.data(), std::vector<double>(p.data(), p.data() + p.size()));
  std::vector<double> y(Relax::kNoutputs + 1);
  const int status = kernel_named<Relax>("outputs").call(pt, y.data());
  bool finite = true;
  for (int i = 0; i < Relax::kNoutputs; ++i) finite &= std::isfinite(y[i]);
  EXPECT_EQ(status, finite ? 0 : 1);
}

void expect_finite_run(const RelaxSim::State& x0, double t_end, const std::string& what) {
  RelaxSim sim(relax_defaults());
  sim.add_stop({"sin_theta", 0.2, -1, "the wheel lies nearly flat"});
  const SimulationResult r = sim.run(x0, 0.0, t_end, 1e-3);
  EXPECT_TRUE(r.ok()) << what << ": " << r.message;
  EXPECT_GT(r.samples(), 10u) << what;
  for (double v : r.x) ASSERT_TRUE(std::isfinite(v)) << what;
  for (double v : r.y) ASSERT_TRUE(std::isfinite(v)) << what;
  std::printf("  %s: %s, %ld steps, %ld right-hand sides\n", what.c_str(), r.message.c_str(), r.stats.steps,
              r.stats.rhs_evals);
}

TEST(RelaxationAtZeroSpeed, SimulationFromRestRuns) {
  expect_finite_run(at_rest(0.0), 2.0, "from rest upright");
  // Upright at rest is an equilibrium: nothing moves.
  RelaxSim sim(relax_defaults());
  const auto x0 = at_rest(0.0);
  const SimulationResult r = sim.run(x0, 0.0, 2.0, 0.1);
  ASSERT_TRUE(r.ok()) << r.message;
  for (int i = 0; i < RelaxSim::kN; ++i) EXPECT_NEAR(r.state(r.samples() - 1, i), x0[i], 1e-9) << r.state_names[i];
  expect_finite_run(at_rest(10.0), 5.0, "from rest leaning 10 degrees (it falls)");
  expect_finite_run(at_rest(0.0, 0.2, -0.1), 2.0, "from rest with relaxed slip left");
}

}  // namespace
}  // namespace bikedyn::test
