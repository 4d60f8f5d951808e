// The motorcycle with a leaning rider (generator/models/bicycle.cpp, make_motorcycle_rider): the
// rider's upper body U hinged to the rear frame B about B's x axis at the saddle, with a lean
// spring, a damper and the rider's lean torque T_lean.
//   - The split is exact: the benchmark's rear-frame parameters are the whole rear frame with the
//     whole rider, and the model takes the upper body out of them. So at phiL = 0 and phiL' = 0,
//     B and U together are the motorcycle's rear frame: the mass matrix restricted to the
//     motorcycle's speeds, the forcing in the motorcycle's rows and the energies are the
//     motorcycle's at random states, to round-off. The mass matrix of a free rigid body's six
//     speeds holds its mass, the first moment of mass about the reference point and the inertia
//     about it, so this checks total mass, centre of mass and inertia of B + U.
//   - Stiff-rider limit: with k_lean large the eigenvalues approach the motorcycle's with the same
//     parameters, the error falling as 1/k_lean.
//   - Labels: the motorcycle's straight-running labels (weave, wobble, capsize, castering and the
//     rest) name on a stiff rider the modes they name on the motorcycle, and the rider's own mode
//     is labelled "rider lean" at every speed and is mostly lean.
//   - Energy: coasting with T_lean = 0 the total energy (lean spring included) never increases;
//     at random states, T_lean changes d(energy)/dt by exactly T_lean phiL' (zero at phiL' = 0:
//     an action-reaction pair between U and B does no net work without relative motion).
#include "bikedyn/integrate/simulator.hpp"
#include "bikedyn/vehicles/motorcycle/motorcycle_modes.hpp"
#include "bikedyn/vehicles/bicycle/bicycle.hpp"
#include "vehicles/bicycle/bicycle_states.hpp"
#include "vehicles/motorcycle/motorcycle_machine.hpp"

#include "motorcycle.hpp"
#include "motorcycle_rider.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <vector>

using namespace bikedyn;
using test::Moto;
using test::MotoRider;
using test::MotoRiderSys;
using test::MotoSys;
using RInfo = ModelInfo<MotoRider>;
using MInfo = ModelInfo<Moto>;

namespace {

// The motorcycle's parameters under the rider model's names (the rider model has them all).
MotoSys::Params motorcycle_params_of(const MotoRiderSys::Params& pr) {
  MotoSys::Params pm;
  for (int i = 0; i < Moto::kNp; ++i) pm[i] = pr[RInfo::p(Moto::p_names()[i])];
  return pm;
}

// The rider model's state with the motorcycle's state and the rider upright relative to B.
MotoRiderSys::State rider_state_of(const MotoSys::State& xm) {
  MotoRiderSys::State x = MotoRiderSys::State::Zero();
  for (int i = 0; i < MotoSys::kN; ++i) x[RInfo::state(MInfo::state_name(i))] = xm[i];
  return x;
}

// Every eigenvalue of the linearisation about upright straight running at v.
template <class System>
Eigen::VectorXcd upright_eigenvalues(System& sys, double v) {
  const SteadyState st = upright_steady_state(sys, v);
  const LinearModel lm = linearize_upright(sys, st);
  return Eigen::EigenSolver<Eigen::MatrixXd>(lm.A, false).eigenvalues();
}

// The largest distance of a motorcycle eigenvalue from its nearest rider-model eigenvalue,
// relative to max(|lambda|, 1).
double spectrum_distance(const Eigen::VectorXcd& moto, const Eigen::VectorXcd& rider) {
  double worst = 0;
  for (int i = 0; i < moto.size(); ++i) {
    double best = INFINITY;
    for (int j = 0; j < rider.size(); ++j) best = std::min(best, std::abs(rider[j] - moto[i]));
    worst = std::max(worst, best / std::max(std::abs(moto[i]), 1.0));
  }
  return worst;
}

}  // namespace

TEST(MotorcycleRiderSplit, UpperBodyAndRemainingRearFrameAreTheBenchmarksRearFrame) {
  const MotoRiderSys::Params pr = test::motorcycle_rider_test_params();
  MotoSys moto(motorcycle_params_of(pr));
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::array<double, MotoRider::kNtermsStorage> terms_r{};
  std::array<double, Moto::kNtermsStorage> terms_m{};
  MotoRider::parameter_terms(pr.data(), terms_r.data());
  Moto::parameter_terms(moto.parameters().data(), terms_m.data());
  double worst_m = 0, worst_f = 0, worst_e = 0;
  for (int k = 0; k < 50; ++k) {
    const MotoSys::State xm = test::random_loaded_state(rng, moto);
    const MotoRiderSys::State xr = rider_state_of(xm);
    double in_m[Moto::kNinputs], in_r[MotoRider::kNinputs] = {};
    for (int i = 0; i < Moto::kNinputs; ++i) in_r[RInfo::input(Moto::inputs_names()[i])] = in_m[i] = 10 * U(rng);
    Eigen::Matrix<double, Moto::kNu, Moto::kNu> Mm;
    Eigen::Matrix<double, MotoRider::kNu, MotoRider::kNu> Mr;
    Eigen::Matrix<double, Moto::kNu, 1> fm;
    Eigen::Matrix<double, MotoRider::kNu, 1> fr;
    const double *qm = xm.data(), *um = qm + Moto::kNq, *zm = um + Moto::kNu;
    const double *qr = xr.data(), *ur = qr + MotoRider::kNq, *zr = ur + MotoRider::kNu;
    ASSERT_EQ(Moto::mass_matrix(0.0, qm, um, zm, in_m, moto.parameters().data(), terms_m.data(), Mm.data()), 0);
    ASSERT_EQ(MotoRider::mass_matrix(0.0, qr, ur, zr, in_r, pr.data(), terms_r.data(), Mr.data()), 0);
    ASSERT_EQ(Moto::forcing(0.0, qm, um, zm, in_m, moto.parameters().data(), terms_m.data(), fm.data()), 0);
    ASSERT_EQ(MotoRider::forcing(0.0, qr, ur, zr, in_r, pr.data(), terms_r.data(), fr.data()), 0);
    for (int i = 0; i < Moto::kNu; ++i) {
      const int ri = RInfo::u(Moto::u_names()[i]);
      for (int j = 0; j < Moto::kNu; ++j) {
        const int rj = RInfo::u(Moto::u_names()[j]);
        worst_m = std::max(worst_m, std::fabs(Mr(ri, rj) - Mm(i, j)) / (1.0 + std::fabs(Mm(i, j))));
      }
      worst_f = std::max(worst_f, std::fabs(fr[ri] - fm[i]) / (1.0 + fm.cwiseAbs().maxCoeff()));
    }
    Eigen::Matrix<double, Moto::kNoutputs, 1> ym;
    Eigen::Matrix<double, MotoRider::kNoutputs, 1> yr;
    ASSERT_EQ(moto.outputs(0.0, xm.data(), ym.data()), 0);
    MotoRiderSys rider(pr);
    ASSERT_EQ(rider.outputs(0.0, xr.data(), yr.data()), 0);
    for (const char* n : {"kinetic_energy", "potential_energy", "energy", "FzR", "FzF"})
      worst_e = std::max(worst_e, std::fabs(yr[RInfo::output(n)] - ym[MInfo::output(n)]) /
                                      (1.0 + std::fabs(ym[MInfo::output(n)])));
    EXPECT_EQ(yr[RInfo::output("lean_spring_energy")], 0.0);
  }
  std::printf("phiL = 0, phiL' = 0 against the motorcycle, 50 random states: mass matrix %.2e, forcing %.2e, "
              "energies and loads %.2e (relative)\n",
              worst_m, worst_f, worst_e);
  // The same physics through a different expression (the split, the hinge): round-off of
  // entries up to ~100 kg m^2 and forcings up to ~1e4.
  EXPECT_LT(worst_m, 1e-12);
  EXPECT_LT(worst_f, 1e-12);
  EXPECT_LT(worst_e, 1e-12);
}

TEST(MotorcycleRiderSplit, ExplicitMassAndCentreOfMassOfTheWholeMachine) {
  // At upright rest, the mass matrix's (vx, vx) entry is the whole machine's mass, and the
  // potential energy its mass times g times the height of its centre of mass: the benchmark's
  // masses and mass centres (no model in between), with the rider leaning 0.
  using P = MotoRider::P;
  const MotoRiderSys::Params p = test::motorcycle_rider_as_bicycle_params();
  MotoRiderSys::State x = MotoRiderSys::State::Zero();
  x[MotoRider::X::qw] = 1.0;
  x[MotoRider::X::z] = p[P::rR];
  std::array<double, MotoRider::kNtermsStorage> terms{};
  MotoRider::parameter_terms(p.data(), terms.data());
  Eigen::Matrix<double, MotoRider::kNu, MotoRider::kNu> M;
  const double in[MotoRider::kNinputs] = {};
  ASSERT_EQ(MotoRider::mass_matrix(0.0, x.data(), x.data() + MotoRider::kNq, x.data() + MotoRider::kNq + MotoRider::kNu,
                                   in, p.data(), terms.data(), M.data()),
            0);
  const double m = p[P::mR] + p[P::mB] + p[P::mH] + p[P::mF];
  const int ivx = RInfo::u("vx");
  EXPECT_NEAR(M(ivx, ivx), m, 1e-13 * m);
  // Height of the centre of mass (benchmark z is down), the wheel centres at their radii.
  const double height = (p[P::mR] * p[P::rR] - p[P::mB] * p[P::zB] - p[P::mH] * p[P::zH] + p[P::mF] * p[P::rF]) / m;
  MotoRiderSys sys(p);
  Eigen::Matrix<double, MotoRider::kNoutputs, 1> y;
  ASSERT_EQ(sys.outputs(0.0, x.data(), y.data()), 0);
  EXPECT_NEAR(y[RInfo::output("potential_energy")], m * p[P::g] * height, 1e-12 * m * p[P::g] * height);
}

TEST(MotorcycleRiderStiffLimit, EigenvaluesApproachTheMotorcyclesAsOneOverKLean) {
  using P = MotoRider::P;
  MotoRiderSys::Params pr = test::motorcycle_rider_test_params();
  MotoSys moto(motorcycle_params_of(pr));
  // From 1e6 N m/rad up: below it the rider's mode (|lambda| ~ sqrt(k_lean / 3 kg m^2)) is near
  // the tyres' modes (50 to 100 1/s) and the error has not reached its asymptote (measured: 0.184
  // at 1e4, 0.0336 at 1e5, 0.00386 at 1e6 N m/rad: slopes -0.74, -0.94).
  const std::vector<double> ks{1e6, 1e7, 1e8, 1e9};
  std::vector<double> err(ks.size(), 0.0);
  for (double v : {5.0, 15.0, 30.0}) {
    const Eigen::VectorXcd em = upright_eigenvalues(moto, v);
    for (std::size_t i = 0; i < ks.size(); ++i) {
      pr[P::k_lean] = ks[i];
      MotoRiderSys rider(pr);
      const Eigen::VectorXcd er = upright_eigenvalues(rider, v);
      ASSERT_EQ(er.size(), em.size() + 2);
      err[i] = std::max(err[i], spectrum_distance(em, er));
    }
  }
  std::printf("stiff rider: largest relative eigenvalue distance from the motorcycle at 5, 15, 30 m/s:\n");
  for (std::size_t i = 0; i < ks.size(); ++i) {
    std::printf("  k_lean %.0e N m/rad: %.3e", ks[i], err[i]);
    if (i > 0) std::printf(", slope %.3f per decade", std::log10(err[i] / err[i - 1]));
    std::printf("\n");
  }
  // O(1/k): a decade of stiffness, a decade of error.
  for (std::size_t i = 1; i < ks.size(); ++i) EXPECT_NEAR(std::log10(err[i] / err[i - 1]), -1.0, 0.05) << ks[i];
  EXPECT_LT(err.back(), 1e-5);
}

TEST(MotorcycleRiderEnergy, LeanTorqueDoesTheWorkTLeanTimesLeanRate) {
  const MotoRiderSys::Params p = test::motorcycle_rider_test_params();
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst = 0;
  for (int k = 0; k < 50; ++k) {
    MotoRiderSys a(p), b(p);
    MotoRiderSys::State x = test::random_loaded_state(rng, a);
    if (k == 0) x[MotoRider::X::phiL_rate] = 0.0;  // no relative motion: no net work
    const double T = 50 * U(rng);
    b.set_inputs([&](double, const double*, double* u) { u[MotoRider::In::T_lean] = T; });
    MotoRiderSys::State xa, xb;
    ASSERT_EQ(a.rhs(0.0, x.data(), xa.data()), 0) << a.last_error();
    ASSERT_EQ(b.rhs(0.0, x.data(), xb.data()), 0) << b.last_error();
    const MotoRiderSys::State d = xb - xa;
    for (int i = 0; i < MotoRider::kNq; ++i) ASSERT_EQ(d[i], 0.0);
    for (int i = MotoRider::kNq + MotoRider::kNu; i < MotoRiderSys::kN; ++i) ASSERT_EQ(d[i], 0.0);
    // The energy is quadratic in the speeds and d changes only speed rates: the central
    // difference along d is d(energy)/dt's change, exactly.
    const int ie = RInfo::output("energy");
    Eigen::Matrix<double, MotoRider::kNoutputs, 1> y;
    const MotoRiderSys::State plus = x + d, minus = x - d;
    a.outputs(0.0, plus.data(), y.data());
    const double e_plus = y[ie];
    a.outputs(0.0, minus.data(), y.data());
    const double measured = (e_plus - y[ie]) / 2.0;
    const double expected = T * x[MotoRider::X::phiL_rate];
    if (k == 0) {
      EXPECT_NEAR(measured, 0.0, 1e-9) << "T_lean does net work at zero lean rate";
    }
    worst = std::max(worst, std::fabs(measured - expected) / (1.0 + std::fabs(expected)));
  }
  std::printf("T_lean power against T_lean phiL', 50 random states: largest error %.2e (relative)\n", worst);
  EXPECT_LT(worst, 1e-9);
}

TEST(MotorcycleRiderEnergy, NeverIncreasesWhileCoastingWithTheRiderSwaying) {
  // Dissipative tyres (constant stiffness, no camber thrust, as the bicycle's test), no air,
  // no drive, T_lean = 0; the lean spring's energy is part of the total.
  BicycleTyres t = default_tyres();
  t.rear.Cg_per_load = t.front.Cg_per_load = 0.0;
  SolverOptions so;
  so.rtol = 1e-11;
  so.atol = 1e-12;
  Simulator<MotoRider> sim(bicycle_model_parameters<MotoRider>(BicycleParameters::benchmark(), t), so);
  const SteadyState s = upright_steady_state(sim.system(), 8.0);
  MotoRiderSys::State x = s.x;
  x[MotoRider::X::wx] = 0.3;
  x[MotoRider::X::phiL] = 0.1;
  x[MotoRider::X::phiL_rate] = -1.0;
  const SimulationResult r = sim.run(x, 0.0, 3.0, 0.01);
  ASSERT_TRUE(r.ok()) << r.message;
  const int ie = RInfo::output("energy"), il = RInfo::output("lean_spring_energy");
  double worst_rise = 0, peak_spring = 0;
  for (std::size_t k = 1; k < r.samples(); ++k) {
    worst_rise = std::max(worst_rise, r.output(k, ie) - r.output(k - 1, ie));
    peak_spring = std::max(peak_spring, r.output(k, il));
  }
  std::printf("coasting at 8 m/s with the rider swaying: largest energy rise %.2e J per 10 ms, lean spring up to %.3f J, "
              "energy lost %.3f J\n",
              worst_rise, peak_spring, r.output(0, ie) - r.output(r.samples() - 1, ie));
  EXPECT_GT(peak_spring, 1.0);  // the spring's energy matters in the balance
  EXPECT_LT(worst_rise, 1e-6);
  EXPECT_LT(r.output(r.samples() - 1, ie), r.output(0, ie) - 1e-3);
}

TEST(MotorcycleRiderModes, LabelsAreTheMotorcyclesOnAStiffRiderAndTheRiderLeanIsFollowed) {
  using P = MotoRider::P;
  MotoRiderSys::Params pr = test::motorcycle_rider_as_bicycle_params();
  MotoSys moto(motorcycle_params_of(pr));
  const std::vector<double> speeds{5.0, 10.0, 20.0, 30.0, 40.0};
  const MotorcycleSweep sm = motorcycle_eigen_sweep(moto, speeds, false);
  // A stiff rider: every label on the motorcycle's root, to the stiff-limit error.
  pr[P::k_lean] = 1e7;
  MotoRiderSys stiff(pr);
  const MotorcycleSweep ss = motorcycle_eigen_sweep(stiff, speeds, false);
  double worst = 0;
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    for (const auto& m : sm.points[i].modes) {
      // The motorcycle's root with this label nearest to the rider model's same-label roots.
      double best = INFINITY;
      for (const auto& r : ss.points[i].modes)
        if (r.label == m.label) best = std::min(best, std::abs(r.value - m.value));
      worst = std::max(worst, best / std::max(std::abs(m.value), 1.0));
    }
  }
  std::printf("k_lean 1e7 N m/rad: every motorcycle root has a root of its label within %.2e (relative)\n", worst);
  EXPECT_LT(worst, 1e-3);
  // The default rider: its lean mode labelled at every speed, an oscillation mostly of lean.
  MotoRiderSys rider(test::motorcycle_rider_as_bicycle_params());
  const MotorcycleSweep sr = motorcycle_eigen_sweep(rider, speeds, false);
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    int n = 0;
    for (const auto& r : sr.points[i].modes)
      if (r.label == "rider lean") {
        ++n;
        EXPECT_LT(r.value.real(), 0.0) << speeds[i];
        EXPECT_GT(std::fabs(r.value.imag()), 15.0) << speeds[i];
        EXPECT_LT(std::fabs(r.value.imag()), 40.0) << speeds[i];
      }
    EXPECT_EQ(n, 2) << "the rider lean pair at " << speeds[i] << " m/s";
  }
}

TEST(MotorcycleRiderHeadCues, TheHeadRidesOnTheUpperBody) {
  // At rest, upright, the rider leaning phiL relative to the rear frame: the head point (xP, zP at
  // phiL = 0) swings about the hinge (xL, zL), and an accelerometer there, in the upper body's
  // axes, reads the reaction to gravity, g (0, sin phiL, cos phiL).
  using P = MotoRider::P;
  using Cue = MotoRider::Cue;
  const MotoRiderSys::Params p = test::motorcycle_rider_as_bicycle_params();
  std::array<double, MotoRider::kNtermsStorage> terms{};
  MotoRider::parameter_terms(p.data(), terms.data());
  for (double phi : {-0.3, 0.0, 0.2}) {
    MotoRiderSys::State x = MotoRiderSys::State::Zero();
    x[MotoRider::X::qw] = 1.0;
    x[MotoRider::X::z] = p[P::rR];
    x[MotoRider::X::phiL] = phi;
    const double in[MotoRider::kNinputs] = {}, a[MotoRider::kNu] = {};
    double cues[15];
    ASSERT_EQ(MotoRider::head_cues(0.0, x.data(), x.data() + MotoRider::kNq, x.data() + MotoRider::kNq + MotoRider::kNu,
                                   in, p.data(), terms.data(), a, cues),
              0);
    const double g = p[P::g], arm = p[P::zL] - p[P::zP];  // head above the hinge [m]
    EXPECT_NEAR(cues[Cue::fx], 0.0, 1e-12);
    EXPECT_NEAR(cues[Cue::fy], g * std::sin(phi), 1e-12);
    EXPECT_NEAR(cues[Cue::fz], g * std::cos(phi), 1e-12);
    for (int i : {Cue::wx, Cue::wy, Cue::wz, Cue::alphax, Cue::alphay, Cue::alphaz, Cue::vx, Cue::vy, Cue::vz})
      EXPECT_EQ(cues[i], 0.0) << i;
    EXPECT_NEAR(cues[Cue::x], p[P::xP], 1e-12);
    EXPECT_NEAR(cues[Cue::y], -arm * std::sin(phi), 1e-12);  // leaning right moves the head to -y
    EXPECT_NEAR(cues[Cue::z], -p[P::zL] + arm * std::cos(phi), 1e-12);
  }
}
