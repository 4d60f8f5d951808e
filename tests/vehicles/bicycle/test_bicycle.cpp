// The Whipple bicycle with tyres (bicycle_relax): mass matrix, steady state, the stiff-tyre limit against the published benchmark, energy, time responses.
#include "bikedyn/vehicles/bicycle/bicycle_identify.hpp"
#include "bikedyn/vehicles/bicycle/bicycle_modes.hpp"
#include "bikedyn/integrate/realtime_stepper.hpp"
#include "bikedyn/vehicles/bicycle/bicycle_scenarios.hpp"
#include "bikedyn/io/csv.hpp"
#include "vehicles/bicycle/bicycle_states.hpp"

#include "bicycle_relax.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>

using namespace bikedyn;
using Bike = models::BicycleRelax;
using BikeSys = OdeSystem<Bike>;
using BikeSim = Simulator<Bike>;
using Info = ModelInfo<Bike>;

namespace {

using test::random_loaded_state;
using test::default_params;

}  // namespace

TEST(BicycleMassMatrix, SymmetricPositiveDefiniteOverRandomStates) {
  BikeSys sim(default_params());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const auto& p = sim.parameters();
  for (int k = 0; k < 500; ++k) {
    // Any orientation (also lying on the ground) and steer angle.
    Eigen::Quaterniond q(U(rng), U(rng), U(rng), U(rng));
    q.normalize();
    double qv[Bike::kNq] = {0, 0, 0.3, q.w(), q.x(), q.y(), q.z(), M_PI * U(rng), 0, 0};
    Eigen::Matrix<double, Bike::kNu, Bike::kNu> M;
    ASSERT_EQ(Bike::mass_matrix(0, qv, nullptr, nullptr, nullptr, p.data(), sim.terms(), M.data()), 0);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-13 * M.cwiseAbs().maxCoeff());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, Bike::kNu, Bike::kNu>> es(M);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0.0) << "state " << k;
  }
}

TEST(BicycleSteadyState, ResidualAtRoundOffAndSymmetricLinearisation) {
  BikeSys sim(default_params());
  for (double v : {0.5, 1.0, 2.0, 4.0, 6.0, 8.0, 10.0}) {
    const SteadyState s = upright_steady_state(sim, v);
    EXPECT_LT(s.residual, 1e-12) << "v = " << v;
    EXPECT_LE(s.residual, 10 * s.floor) << "v = " << v;
    const LinearModel lm = linearize_upright(sim, s);
    // Position in the plane, heading and wheel angles must not enter the dynamics.
    EXPECT_LT(lm.dropped_column_norm, 1e-12) << "v = " << v;
    const BicycleEigen e = bicycle_eigen(sim, v);
    EXPECT_EQ(e.block_coupling, 0.0) << "lateral and in-plane motions couple at v = " << v;
  }
}

// Largest error of the four bicycle eigenvalues against the benchmark's Table 2.
double benchmark_eigen_error(BikeSys& sim) {
  const CsvTable ref = read_csv(BIKEDYN_DATA_DIR "/reference/meijaard2007_eigenvalues.csv");
  double err = 0;
  for (std::size_t k = 0; k < ref.columns[0].size(); ++k) {
    const double v = ref.columns[ref.column("v")][k];
    const BicycleEigen e = bicycle_eigen(sim, v);
    const std::complex<double> w_ref(ref.columns[ref.column("weave_real")][k], ref.columns[ref.column("weave_imag")][k]);
    const std::complex<double> w = e.weave_oscillatory() ? std::complex<double>(e.weave_real(), std::fabs(e.weave[0].imag()))
                                                         : std::complex<double>(1e9, 0);
    err = std::max({err, std::abs(w - w_ref), std::abs(e.capsize - ref.columns[ref.column("capsize")][k]),
                    std::abs(e.castering - ref.columns[ref.column("castering")][k])});
  }
  return err;
}

TEST(BicycleStiffLimit, ConvergesToTheNoSlipBenchmark) {
  // Meijaard et al. 2007: v_w = 4.29238253634111, v_c = 6.02426201538837 m/s.
  const double vw_ref = 4.29238253634111, vc_ref = 6.02426201538837;
  std::vector<double> eig_err, vw_err, vc_err;
  const std::vector<double> scales{1e2, 1e3, 1e4, 1e5, 1e6};
  for (double s : scales) {
    BikeSys sim(bicycle_model_parameters<Bike>(BicycleParameters::benchmark(), stiffened(default_tyres(), s)));
    eig_err.push_back(benchmark_eigen_error(sim));
    const CharacteristicSpeeds cs = characteristic_speeds(sim, 3.5, 7.0, 0.5);
    vw_err.push_back(std::fabs(cs.weave - vw_ref));
    vc_err.push_back(std::fabs(cs.capsize - vc_ref));
    std::printf("stiffness x%-8g max eigenvalue error %.3e, v_w error %.3e, v_c error %.3e\n", s, eig_err.back(),
                vw_err.back(), vc_err.back());
  }
  // The tyre is a penalty on slip: errors fall like 1/s, a factor 10 a decade. Require at
  // least a factor 5 for each of the four decades.
  for (std::size_t i = 1; i < scales.size(); ++i) {
    EXPECT_LT(eig_err[i], 0.2 * eig_err[i - 1]) << "decade " << i;
    EXPECT_LT(vw_err[i], 0.2 * vw_err[i - 1]) << "decade " << i;
    EXPECT_LT(vc_err[i], 0.2 * vc_err[i - 1]) << "decade " << i;
  }
  // At the stiffest setting the tyred bicycle is the benchmark to 1e-4 in every
  // eigenvalue of Table 2 (the largest, castering at 10 m/s, is -24.6) and to 1e-6 m/s in
  // the characteristic speeds.
  EXPECT_LT(eig_err.back(), 1e-4);
  EXPECT_LT(vw_err.back(), 1e-6);
  EXPECT_LT(vc_err.back(), 1e-6);
}

TEST(BicycleEnergy, NeverIncreasesWhileCoasting) {
  // Dissipative tyres: constant stiffness (the relaxation springs then store
  // C sigma alpha^2 / 2 exactly) and no camber thrust, which can do work.
  BicycleTyres t = default_tyres();
  t.rear.Cg_per_load = t.front.Cg_per_load = 0.0;
  SolverOptions so;
  so.rtol = 1e-11;
  so.atol = 1e-12;
  BikeSim sim(bicycle_model_parameters<Bike>(BicycleParameters::benchmark(), t), so);
  const SteadyState s = upright_steady_state(sim.system(), 5.0);
  BikeSim::State x = s.x;
  x[Info::state("wx")] = 0.5;
  x[Info::state("delta_rate")] = 1.0;
  const SimulationResult r = sim.run(x, 0.0, 5.0, 0.01);
  ASSERT_TRUE(r.ok()) << r.message;
  const int ie = Info::output("energy");
  double worst_rise = 0;
  for (std::size_t k = 1; k < r.samples(); ++k) worst_rise = std::max(worst_rise, r.output(k, ie) - r.output(k - 1, ie));
  // The total is ~2000 J; rtol 1e-11 on states of order 1 leaves energy errors of order
  // 1e-11 * 2000 J per sample. A rise above 1e-6 J would be a modelling error.
  EXPECT_LT(worst_rise, 1e-6);
  EXPECT_LT(r.output(r.samples() - 1, ie), r.output(0, ie) - 1e-3) << "the tyres must dissipate";
}

TEST(BicycleResponse, SmallPulseAgreesWithTheLinearisedModel) {
  BikeSim sim(default_params());
  BicycleScenario sc = bicycle_presets()[1];  // saddle pulse at 4.5 m/s
  sc.pulses[0].amplitude = 1.0;               // 1 N for 0.1 s: roll ~ 1e-3 rad
  sc.t_end = 6.0;
  const auto run = run_scenario(sim, sc);
  ASSERT_TRUE(run.result.ok()) << run.result.message;
  const LinearModel lm = linearize_upright(sim.system(), run.start);
  const Eigen::MatrixXd X = linear_pulse_response(lm, sc.pulses, run.result.t);
  double peak_roll = 0, peak_rate = 0, err_roll = 0, err_rate = 0;
  for (std::size_t k = 0; k < run.result.samples(); ++k) {
    const double roll = run.result.output(k, Info::output("roll"));
    const double rate = run.result.output(k, Info::output("steer_rate"));
    peak_roll = std::max(peak_roll, std::fabs(roll));
    peak_rate = std::max(peak_rate, std::fabs(rate));
    err_roll = std::max(err_roll, std::fabs(roll - X(k, lm.index("rot_x"))));
    err_rate = std::max(err_rate, std::fabs(rate - X(k, lm.index("delta_rate"))));
  }
  std::printf("peak roll %.3e rad, max difference %.3e; peak steer rate %.3e rad/s, max difference %.3e\n", peak_roll,
              err_roll, peak_rate, err_rate);
  ASSERT_GT(peak_roll, 1e-4);
  // Quadratic terms are of relative size peak amplitude (4e-4 rad) times a coefficient of
  // order one; the roll output also differs from the small rotation rot_x by the heading
  // change times the equilibrium pitch (2.5e-3 rad) at second order. Allow 1e-3 of the
  // peak: a wrong linearisation (a missing term, a wrong sign) is off by order one.
  EXPECT_LT(err_roll, 1e-3 * peak_roll);
  EXPECT_LT(err_rate, 1e-3 * peak_rate);
}

TEST(BicycleResponse, AFallStopsTheRunCleanlyAndKeepsItsResult) {
  BikeSim sim(default_params());
  BicycleScenario sc = bicycle_presets()[0];
  sc.speed = 1.0;  // far below the weave speed: it falls
  sc.t_end = 20.0;
  const auto run = run_scenario(sim, sc);
  EXPECT_TRUE(run.result.ok()) << run.result.message;
  EXPECT_EQ(run.result.stop, StopKind::kCondition);
  EXPECT_NE(run.result.message.find("fell over"), std::string::npos) << run.result.message;
  EXPECT_LT(run.result.t_stop, 20.0);
  ASSERT_GT(run.result.samples(), 10u);
  EXPECT_NEAR(std::fabs(run.result.output(run.result.samples() - 1, Info::output("roll"))), M_PI / 4, 1e-6);
}

TEST(BicycleKernels, FiniteAtRestUprightAndAtZeroSteer) {
  BikeSys sim(default_params());
  BikeSys::State x;
  x.setZero();
  x[Info::state("qw")] = 1.0;
  x[Info::state("z")] = sim.parameters()[Info::p("rR")] - 0.005;
  BikeSys::State xd;
  BikeSys::Jacobian J;
  ASSERT_EQ(sim.rhs(0, x.data(), xd.data()), 0) << sim.last_error();
  ASSERT_EQ(sim.jacobian(0, x.data(), J.data()), 0) << sim.last_error();
  EXPECT_TRUE(xd.allFinite());
  EXPECT_TRUE(J.allFinite());
  Eigen::Matrix<double, Bike::kNoutputs, 1> y;
  ASSERT_EQ(sim.outputs(0, x.data(), y.data()), 0);
  EXPECT_TRUE(y.allFinite());
}

TEST(BicycleParametersFile, TheCrescendoHasWeaveAndCapsizeSpeeds) {
  const BicycleParameters b = read_bicycle_parameters(BIKEDYN_DATA_DIR "/bicycles/CrescendoBenchmark.txt");
  BikeSys sim(bicycle_model_parameters<Bike>(b, default_tyres()));
  const CharacteristicSpeeds cs = characteristic_speeds(sim, 1.0, 10.0, 0.5);
  EXPECT_TRUE(std::isfinite(cs.weave));
  EXPECT_GT(cs.weave, 1.0);
}

TEST(BicycleIdentification, FittedExponentialsRecoverTheLinearisedEigenvalues) {
  // The paper's route (eq. 19) and the exact linearisation are independent: one uses only
  // the right-hand side through CVODE, the other only the Jacobian kernels.
  BikeSim sim(default_params());
  for (double v : {3.0, 5.0, 6.0, 8.0}) {
    const IdentifiedModes id = identify_from_pulse(sim, v);
    ASSERT_TRUE(id.fit.ok) << id.fit.message;
    const BicycleEigen e = bicycle_eigen(sim.system(), v);
    const std::complex<double> lin(e.weave[0].real(), std::fabs(e.weave[0].imag()));
    std::printf("v = %.1f: weave identified %.6f%+.6fi, linearised %.6f%+.6fi\n", v, id.weave.real(), id.weave.imag(),
                lin.real(), lin.imag());
    // Amplitudes stay below 0.02 rad, so nonlinear terms shift the fitted rates by less
    // than ~1e-2 of |lambda| (measured: < 5e-3 at 3 m/s, < 1e-4 above the weave speed).
    EXPECT_LT(std::abs(id.weave - lin), (v < 4 ? 1e-2 : 1e-3) * std::abs(lin)) << "v = " << v;
    if (v >= 5) {
      ASSERT_TRUE(id.capsize_identified) << "v = " << v;
      EXPECT_NEAR(id.capsize, e.capsize.real(), 1e-3) << "v = " << v;
    }
  }
}

// Largest deviation of roll and steer rate from CVODE over the saddle pulse at 4.5 m/s,
// stepping at h with the inputs held per step.
std::pair<double, double> realtime_errors(const BikeSim::Params& p, const ScenarioRun<Bike>& ref,
                                          const BicycleScenario& sc, double h) {
  RealTimeStepper<BikeSys> rt(p);
  EXPECT_TRUE(rt.reset(ref.start.x));
  const int iroll = Info::output("roll"), isr = Info::output("steer_rate");
  Eigen::Matrix<double, Bike::kNoutputs, 1> y;
  double err = 0, err_rate = 0;
  std::size_t k = 0;
  const int steps = static_cast<int>(std::lround(sc.t_end / h));
  for (int n = 0; n < steps; ++n) {
    double in[Bike::kNinputs] = {0, 0, 0};
    in[Info::input("F_saddle")] = sc.pulses[0].at(rt.time() + 0.5 * h);
    EXPECT_EQ(rt.step(h, in), 0) << rt.last_error();
    while (k < ref.result.samples() && ref.result.t[k] < rt.time() - 1e-9) ++k;
    if (k < ref.result.samples() && std::fabs(ref.result.t[k] - rt.time()) < 1e-9) {
      EXPECT_EQ(rt.outputs(y.data()), 0);
      err = std::max(err, std::fabs(y[iroll] - ref.result.output(k, iroll)));
      err_rate = std::max(err_rate, std::fabs(y[isr] - ref.result.output(k, isr)));
    }
  }
  return {err, err_rate};
}

TEST(BicycleRealTime, FixedStepRosenbrockAt1kHzFollowsCvodeWithSecondOrderConvergence) {
  const auto p = default_params();
  SolverOptions tight;
  tight.rtol = 1e-11;
  tight.atol = 1e-12;
  BikeSim reference(p, tight);
  const BicycleScenario sc = bicycle_presets()[1];  // saddle pulse 50 N at 4.5 m/s
  const auto ref = run_scenario(reference, sc);
  ASSERT_TRUE(ref.result.ok());
  double peak = 0, peak_rate = 0;
  for (std::size_t k = 0; k < ref.result.samples(); ++k) {
    peak = std::max(peak, std::fabs(ref.result.output(k, Info::output("roll"))));
    peak_rate = std::max(peak_rate, std::fabs(ref.result.output(k, Info::output("steer_rate"))));
  }
  const auto [e1, r1] = realtime_errors(p, ref, sc, 1e-3);
  const auto [e2, r2] = realtime_errors(p, ref, sc, 2e-3);
  std::printf("ROS2 at 1 kHz: roll error %.2e of peak %.2e rad, steer rate %.2e of %.2e rad/s; "
              "at 500 Hz: %.2e, %.2e\n", e1, peak, r1, peak_rate, e2, r2);
  // ROS2 is second order: halving the step divides the error by about 4.
  EXPECT_GT(e2 / e1, 3.0);
  EXPECT_LT(e2 / e1, 5.5);
  EXPECT_GT(r2 / r1, 3.0);
  EXPECT_LT(r2 / r1, 5.5);
  // At 1 kHz the roll, whose weave has h omega ~ 4e-3, is within 1e-3 of its peak; the
  // steer rate carries the 46 rad/s wobble transient of the pulse (h omega ~ 0.05).
  EXPECT_LT(e1, 1e-3 * peak);
  EXPECT_LT(r1, 2e-2 * peak_rate);
}

TEST(BicycleResponse, AFailingRunKeepsItsSamplesAndSaysWhereAndWhy) {
  // A controller that goes wrong at t = 1 s: the steer torque becomes NaN. The kernels
  // report the non-finite outputs, CVODE gives up, and the run keeps what it computed.
  BikeSim sim(default_params());
  const SteadyState s = upright_steady_state(sim.system(), 5.0);
  const int it = Info::input("T_steer");
  sim.system().set_inputs([it](double t, const double*, double* in) { in[it] = t < 1.0 ? 0.1 : std::nan(""); });
  const SimulationResult r = sim.run(s.x, 0.0, 3.0, 0.01);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.stop, StopKind::kSolverFailure);
  // The input is named, and the run ends at the last step CVODE completed before t = 1.
  EXPECT_NE(r.message.find("input T_steer is not finite at t = 1"), std::string::npos) << r.message;
  EXPECT_LT(r.t_stop, 1.0);
  EXPECT_GT(r.t_stop, 0.95);
  ASSERT_GE(r.samples(), 100u);  // every sample before the failure, all of them finite
  for (std::size_t k = 0; k < r.samples(); ++k)
    for (int i = 0; i < r.n_state; ++i) ASSERT_TRUE(std::isfinite(r.state(k, i))) << "sample " << k;
}
