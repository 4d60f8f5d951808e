// The motorcycle's time responses (issue 12, point 5): the LQ design against a closed form,
// a steer pulse against the linearised model, the lane-change rider, braking in a turn, and a
// fall stopping the run cleanly (vehicles/motorcycle/motorcycle_scenarios.hpp).
#include "bikedyn/vehicles/motorcycle/motorcycle_scenarios.hpp"
#include "motorcycle_machine.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bikedyn::test {
namespace {

using MotoSim = Simulator<Moto>;

SolverOptions tight() {
  SolverOptions so;
  so.rtol = 1e-9;
  so.atol = 1e-11;
  return so;
}

MotorcycleScenario preset(const std::string& name) {
  for (const auto& p : motorcycle_presets())
    if (p.name == name) return p;
  ADD_FAILURE() << "no preset " << name;
  return {};
}

// x'' = w with cost x^2 + w^2: the continuous Riccati equation gives K = [1, sqrt(2)]; the
// sampled design approaches it as O(h).
TEST(Lqr, DoubleIntegratorApproachesTheContinuousGain) {
  Eigen::MatrixXd A(2, 2), B(2, 1), Q = Eigen::MatrixXd::Zero(2, 2), R(1, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  Q(0, 0) = 1;
  R(0, 0) = 1;
  double previous = 0;
  for (double h : {1e-2, 1e-3}) {
    const LqrGain g = lqr_gain(A, B, Q, R, h);
    const double err = std::max(std::fabs(g.K(0, 0) - 1.0), std::fabs(g.K(0, 1) - std::sqrt(2.0)));
    std::printf("h = %g: K = [%.9f, %.9f], error %.3e, Riccati residual %.1e, %d doubling steps\n", h, g.K(0, 0),
                g.K(0, 1), err, g.riccati_residual, g.iterations);
    EXPECT_LT(err, 2.0 * h);
    EXPECT_LT(g.riccati_residual, 1e-12);
    EXPECT_LT(g.spectral_radius, 1.0);
    if (previous > 0) {
      EXPECT_LT(err, 0.2 * previous);  // first order in h
    }
    previous = err;
  }
}

TEST(Lqr, RefusesAnUnstableModeTheInputCannotReach) {
  Eigen::MatrixXd A(2, 2), B(2, 1), Q = Eigen::MatrixXd::Identity(2, 2), R(1, 1);
  A << 0.5, 0, 0, -1;  // the first state grows and the input does not act on it
  B << 0, 1;
  R(0, 0) = 1;
  EXPECT_THROW(lqr_gain(A, B, Q, R, 1e-2), std::runtime_error);
  R(0, 0) = -1;
  EXPECT_THROW(lqr_gain(A, B, Q, R, 1e-2), std::invalid_argument);
}

// A small steer pulse: the nonlinear response is the linearised one to first order in the
// amplitude; by mirror symmetry the roll is odd in it, so the difference is third order (it
// falls 8x when the amplitude halves) and small.
TEST(MotorcycleManoeuvres, SmallSteerPulseFollowsTheLinearisedModel) {
  MotoSim sim(motorcycle_test_params(), tight());
  double previous = 0;
  for (double amp : {0.2, 0.1}) {
    MotorcycleScenario sc = preset("steer-20");
    sc.pulses = {{"T_steer", amp, 0.5, 0.2}};  // ends at 0.7 s, 1e-16 off the 140th sample
    sc.t_end = 2.5;
    const MotorcycleRun<Moto> run = run_motorcycle_scenario(sim, sc);
    ASSERT_EQ(run.result.stop, StopKind::kEndTime) << run.result.message;
    EXPECT_GT(run.start_inputs[ModelInfo<Moto>::input("T_drive")], 0.0);  // the test machine has drag
    const LinearModel lm = linearize_run_start(sim.system(), run);
    const Eigen::MatrixXd X = linear_pulse_response(lm, sc.pulses, run.result.t);
    const int iroll = ModelInfo<Moto>::output("roll");
    double peak = 0, diff = 0;
    for (std::size_t k = 0; k < run.result.samples(); ++k) {
      const double nl = run.result.output(k, iroll), li = X(k, lm.index("rot_x"));
      peak = std::max(peak, std::fabs(li));
      diff = std::max(diff, std::fabs(nl - li));
    }
    std::printf("steer pulse %.2f N m at 20 m/s: peak roll %.3e rad, nonlinear - linear %.3e (%.2e of peak)\n", amp, peak,
                diff, diff / peak);
    EXPECT_GT(peak, 1e-3);
    EXPECT_LT(diff, 0.02 * peak);
    if (previous > 0) {
      EXPECT_NEAR(diff / previous, 0.125, 0.03);  // third order: roll is odd in the pulse (mirror symmetry)
    }
    previous = diff;
  }
}

TEST(MotorcycleManoeuvres, LaneChangeRiderReachesTheNewLane) {
  // The test machine's drag, 1.1 m above the road, lifts its front wheel above 31 m/s: at
  // 40 m/s the air is made smaller (0.2 m^2) and lower (0.6 m).
  MotoSys::Params fast = motorcycle_test_params();
  fast[Moto::P::CdA] = 0.2;
  fast[Moto::P::zA] = -0.6;
  for (const char* name : {"lane-change-20", "lane-change-40"}) {
    MotorcycleScenario sc = preset(name);
    MotoSim sim(sc.speed > 30 ? fast : motorcycle_test_params(), tight());
    const MotorcycleRun<Moto> run = run_motorcycle_scenario(sim, sc);
    const SimulationResult& r = run.result;
    ASSERT_EQ(r.stop, StopKind::kEndTime) << name << ": " << r.message;
    ASSERT_TRUE(run.rider.has_value());
    for (const auto& e : run.rider->closed_loop) EXPECT_LT(e.real(), -0.5) << name;
    const int iy = ModelInfo<Moto>::state("y"), iroll = ModelInfo<Moto>::output("roll");
    const std::size_t last = r.samples() - 1;
    double worst = 0, peak_roll = 0, peak_torque = 0;
    for (std::size_t k = 0; k < r.samples(); ++k) {
      worst = std::max(worst, std::fabs(r.state(k, iy) - run.path[k]));
      peak_roll = std::max(peak_roll, std::fabs(r.output(k, iroll)));
      peak_torque = std::max(peak_torque, std::fabs(run.inputs[ModelInfo<Moto>::input("T_steer")][k]));
    }
    const double knife_edge_lean = std::atan(sc.lane.peak_lateral_acceleration() / 9.81);
    std::printf("%s: in the new lane to %.2e m at %.1f s, largest path error %.3f m, peak roll %.2f deg (knife edge at "
                "the path's peak acceleration %.2f deg), peak steer torque %.2f N m\n",
                name, r.state(last, iy) - sc.lane.width, r.t[last], worst, peak_roll * 180 / M_PI,
                knife_edge_lean * 180 / M_PI, peak_torque);
    EXPECT_NEAR(r.state(last, iy), sc.lane.width, 0.01);
    EXPECT_LT(std::fabs(r.output(last, iroll)), 0.01);
    EXPECT_LT(worst, 0.05);  // the optimal preview follows the path to centimetres
    EXPECT_LT(peak_roll, 1.5 * knife_edge_lean);
    EXPECT_GT(peak_roll, 0.5 * knife_edge_lean);
    EXPECT_LT(peak_torque, sc.rider.torque_limit);
  }
}

// Without preview (feedback on the path error only) the rider still reaches the lane, a given
// breakpoint twice (the previewed reference's start equals the lane change's) included, but
// overshoots it: the counter-steer cannot start before the path does.
TEST(MotorcycleManoeuvres, LaneChangeWithoutPreviewLagsAndOvershoots) {
  MotoSim sim(motorcycle_test_params(), tight());
  MotorcycleScenario sc = preset("lane-change-20");
  sc.rider.preview = 0.0;
  const MotorcycleRun<Moto> run = run_motorcycle_scenario(sim, sc);
  const SimulationResult& r = run.result;
  ASSERT_EQ(r.stop, StopKind::kEndTime) << r.message;
  const int iy = ModelInfo<Moto>::state("y");
  double overshoot = 0;
  for (std::size_t k = 0; k < r.samples(); ++k) overshoot = std::max(overshoot, r.state(k, iy) - sc.lane.width);
  std::printf("lane change at 20 m/s without preview: overshoot %.3f m, in the lane to %.2e m at the end\n", overshoot,
              r.state(r.samples() - 1, iy) - sc.lane.width);
  EXPECT_GT(overshoot, 0.2);
  EXPECT_NEAR(r.state(r.samples() - 1, iy), sc.lane.width, 0.01);
}

// The road and the machine are mirror symmetric: a lane change to the right is the mirror
// image of one to the left, to the integration tolerance.
TEST(MotorcycleManoeuvres, LaneChangeToTheRightMirrorsTheLeft) {
  MotoSim sim(motorcycle_test_params(), tight());
  MotorcycleScenario left = preset("lane-change-20"), right = left;
  right.lane.width = -left.lane.width;
  const MotorcycleRun<Moto> a = run_motorcycle_scenario(sim, left);
  const MotorcycleRun<Moto> b = run_motorcycle_scenario(sim, right);
  ASSERT_EQ(a.result.samples(), b.result.samples());
  const int iroll = ModelInfo<Moto>::output("roll"), isteer = ModelInfo<Moto>::output("steer");
  const int iy = ModelInfo<Moto>::state("y"), iFzF = ModelInfo<Moto>::output("FzF");
  double worst = 0;
  for (std::size_t k = 0; k < a.result.samples(); ++k) {
    worst = std::max(worst, std::fabs(a.result.output(k, iroll) + b.result.output(k, iroll)));
    worst = std::max(worst, std::fabs(a.result.output(k, isteer) + b.result.output(k, isteer)));
    worst = std::max(worst, std::fabs(a.result.state(k, iy) + b.result.state(k, iy)));
    worst = std::max(worst, 1e-3 * std::fabs(a.result.output(k, iFzF) - b.result.output(k, iFzF)));
  }
  std::printf("lane change left against right: largest asymmetry %.2e\n", worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(MotorcycleManoeuvres, BrakingInATurnDeceleratesAndStopsCleanly) {
  MotoSim sim(motorcycle_test_params(), tight());
  const MotorcycleScenario sc = preset("brake-in-turn");
  const MotorcycleRun<Moto> run = run_motorcycle_scenario(sim, sc);
  const SimulationResult& r = run.result;
  ASSERT_TRUE(run.turn.has_value());
  EXPECT_LT(run.turn->relative_residual, 1e-12);
  EXPECT_NEAR(run.turn->lean, sc.brake.lean, 1e-12);
  // Whatever ends it, it ends cleanly (a condition or the end time), with the samples kept.
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_GT(r.samples(), 100u);
  const int iroll = ModelInfo<Moto>::output("roll"), iv = ModelInfo<Moto>::output("forward_speed");
  // Before the brakes the turn holds (the steady state, round-off grown by the slow capsize).
  double drift = 0;
  std::size_t k_brake = 0, k_end = 0;
  for (std::size_t k = 0; k < r.samples(); ++k) {
    if (r.t[k] <= sc.brake.start) drift = std::max(drift, std::fabs(r.output(k, iroll) - sc.brake.lean)), k_brake = k;
    if (r.t[k] <= sc.brake.start + sc.brake.ramp + 1.0) k_end = k;
  }
  EXPECT_LT(drift, 1e-8);
  // Over the second after the ramp the speed falls at about the deceleration aimed at (the
  // tyres' slip and the drag change it a little).
  const std::size_t k_full = static_cast<std::size_t>((sc.brake.start + sc.brake.ramp) / sc.dt + 0.5);
  ASSERT_LT(k_full, k_end);
  const double decel = (r.output(k_full, iv) - r.output(k_end, iv)) / (r.t[k_end] - r.t[k_full]);
  std::printf("brake in turn: held %.1e rad over the first %.1f s, deceleration %.3f m/s^2 (aimed at %.1f), stopped: %s\n",
              drift, r.t[k_brake], decel, sc.brake.deceleration, r.message.c_str());
  EXPECT_NEAR(decel, sc.brake.deceleration, 0.15 * sc.brake.deceleration);
  // The front brake's torque reached the machine.
  const int iF = ModelInfo<Moto>::input("T_front");
  EXPECT_LT(run.inputs[iF][k_end], -10.0);
}

// A pulse that throws the machine over at low speed: the run stops where the roll crosses
// the limit, keeps everything before, and says why.
TEST(MotorcycleManoeuvres, AFallStopsTheRunAndKeepsItsOutput) {
  MotoSim sim(motorcycle_test_params(), tight());
  MotorcycleScenario sc = preset("steer-20");
  sc.speed = 2.0;  // below the weave speed: the machine falls
  sc.pulses = {{"T_steer", 5.0, 0.2, 0.2}};
  sc.t_end = 20.0;
  sc.fall_roll_deg = 45.0;
  const MotorcycleRun<Moto> run = run_motorcycle_scenario(sim, sc);
  const SimulationResult& r = run.result;
  ASSERT_EQ(r.stop, StopKind::kCondition) << r.message;
  EXPECT_NE(r.message.find("fell over"), std::string::npos) << r.message;
  EXPECT_LT(r.t_stop, sc.t_end);
  const int iroll = ModelInfo<Moto>::output("roll");
  EXPECT_NEAR(std::fabs(r.output(r.samples() - 1, iroll)), 45.0 * M_PI / 180, 1e-6);
  for (std::size_t k = 0; k < r.samples(); ++k)
    for (int i = 0; i < r.n_state; ++i) ASSERT_TRUE(std::isfinite(r.state(k, i)));
  std::printf("fall at 2 m/s: stopped at %.3f s after %zu samples: %s\n", r.t_stop, r.samples(), r.message.c_str());
}


// Coasting without drive, the motorcycle's own terms on that cannot do work (crown radii, a
// steering damper, drag) and the ones that can off (camber thrust, the pneumatic trail's
// aligning moment and lift, whose power has no sign): the energy output never rises.
TEST(MotorcycleEnergy, NeverIncreasesWhileCoasting) {
  using P = Moto::P;
  MotoSys::Params p = motorcycle_test_params();
  p[P::CgR] = p[P::CgF] = 0.0;
  p[P::tpR] = p[P::tpF] = 0.0;
  p[P::ClA] = 0.0;
  SolverOptions so;
  so.rtol = 1e-11;
  so.atol = 1e-12;
  MotoSim sim(p, so);
  const SteadyState s = upright_steady_state(sim.system(), 10.0);
  EXPECT_GT(s.drive_torque, 0.0);
  sim.system().set_inputs(nullptr);  // the drive torque released: coasting
  MotoSim::State x = s.x;
  x[ModelInfo<Moto>::state("wx")] = 0.5;
  x[ModelInfo<Moto>::state("delta_rate")] = 1.0;
  const SimulationResult r = sim.run(x, 0.0, 5.0, 0.01);
  ASSERT_TRUE(r.ok()) << r.message;
  const int ie = ModelInfo<Moto>::output("energy");
  double worst_rise = 0;
  for (std::size_t k = 1; k < r.samples(); ++k) worst_rise = std::max(worst_rise, r.output(k, ie) - r.output(k - 1, ie));
  std::printf("coasting from 10 m/s for %.1f s: energy %.3f J -> %.3f J, largest rise between samples %.2e J\n",
              r.t.back(), r.output(0, ie), r.output(r.samples() - 1, ie), worst_rise);
  // About 5700 J; rtol 1e-11 leaves errors of order 1e-7 J a sample. A rise above 1e-6 J
  // would be a modelling error.
  EXPECT_LT(worst_rise, 1e-6);
  EXPECT_LT(r.output(r.samples() - 1, ie), r.output(0, ie) - 1.0) << "drag, damper and tyres must dissipate";
}

}  // namespace
}  // namespace bikedyn::test
