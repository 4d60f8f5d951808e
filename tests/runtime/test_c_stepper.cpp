// The generated plain-C stepper (generated/<model>/<model>_stepper.h, issue 10): the same ROS2
// steps as the C++ RealTimeStepper to round-off on the tyred bicycle, the motorcycle and every
// single-wheel model (the toroidal Magic Formula wheel included), second order against a tight CVODE run, and every status code of its contract with
// the state left as it was after a failed call.
#include "bikedyn/integrate/realtime_stepper.hpp"
#include "bikedyn/vehicles/bicycle/bicycle_scenarios.hpp"
#include "bikedyn/vehicles/wheel/wheel.hpp"
#include "vehicles/bicycle/bicycle_states.hpp"
#include "vehicles/motorcycle/motorcycle_machine.hpp"

#include "bicycle_relax.hpp"
#include "bicycle_relax_stepper.h"
#include "motorcycle.hpp"
#include "motorcycle_stepper.h"
#include "motorcycle_rider.hpp"
#include "motorcycle_rider_stepper.h"
#include "wheel_relax.hpp"
#include "wheel_relax_stepper.h"
#include "wheel_torus_mf.hpp"
#include "wheel_torus_mf_stepper.h"
#include "wheel_vax.hpp"
#include "wheel_vax_stepper.h"
#include "wheel_vcx.hpp"
#include "wheel_vcx_baked.hpp"
#include "wheel_vcx_baked_stepper.h"
#include "wheel_vcx_stepper.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>

using namespace bikedyn;

namespace {

// The C functions of one model's stepper, so that one typed suite covers every model.
#define BIKEDYN_C_STEPPER(Model, prefix)                                                                     \
  struct prefix##_c {                                                                                        \
    using M = Model;                                                                                         \
    using S = prefix##_stepper;                                                                              \
    static int init(S* s, const double* p) { return prefix##_stepper_init(s, p); }                          \
    static int reset(S* s, double t, const double* x) { return prefix##_stepper_reset(s, t, x); }           \
    static int step(S* s, double h, const double* in) { return prefix##_stepper_step(s, h, in); }           \
    static int rates(S* s, double t, const double* x, const double* in, double* xd) {                        \
      return prefix##_stepper_rates(s, t, x, in, xd);                                                        \
    }                                                                                                        \
    static int outputs(S* s, const double* in, double* y) { return prefix##_stepper_outputs(s, in, y); }    \
  };
BIKEDYN_C_STEPPER(models::BicycleRelax, bicycle_relax)
BIKEDYN_C_STEPPER(models::WheelRelax, wheel_relax)
BIKEDYN_C_STEPPER(models::WheelVax, wheel_vax)
BIKEDYN_C_STEPPER(models::WheelVcx, wheel_vcx)
BIKEDYN_C_STEPPER(models::WheelVcxBaked, wheel_vcx_baked)
BIKEDYN_C_STEPPER(models::WheelTorusMf, wheel_torus_mf)
BIKEDYN_C_STEPPER(models::Motorcycle, motorcycle)
BIKEDYN_C_STEPPER(models::MotorcycleRider, motorcycle_rider)
#undef BIKEDYN_C_STEPPER

using Bike = models::BicycleRelax;
using BikeSys = OdeSystem<Bike>;

// The case each model is stepped in: its parameters, start, step, inputs at time t.
template <class C>
struct Case;

// The 4.5 m/s saddle pulse of the paper's Figure 11, from the upright steady state.
template <>
struct Case<bicycle_relax_c> {
  static constexpr double kH = 1e-3;
  static constexpr int kSteps = 2000;
  BikeSys::Params p = test::default_params();
  BikeSys::State x0;
  BicycleScenario sc = bicycle_presets()[1];
  Case() {
    BikeSys sys(p);
    x0 = upright_steady_state(sys, sc.speed).x;
  }
  void inputs(double t, double* in) const {
    for (int i = 0; i < Bike::kNinputs; ++i) in[i] = 0.0;
    in[ModelInfo<Bike>::input("F_saddle")] = sc.pulses[0].at(t + 0.5 * kH);
  }
};

// The motorcycle with every term it adds (the test machine), the same pulse from upright at
// 4.5 m/s, with 20 N m of drive against the drag and a 10 N m brake on the front wheel.
template <>
struct Case<motorcycle_c> {
  using Moto = models::Motorcycle;
  static constexpr double kH = 1e-3;
  static constexpr int kSteps = 2000;
  OdeSystem<Moto>::Params p = test::motorcycle_test_params();
  OdeSystem<Moto>::State x0;
  BicycleScenario sc = bicycle_presets()[1];
  Case() {
    OdeSystem<Moto> plain(test::motorcycle_as_bicycle_params());
    x0 = upright_steady_state(plain, sc.speed).x;
  }
  void inputs(double t, double* in) const {
    for (int i = 0; i < Moto::kNinputs; ++i) in[i] = 0.0;
    in[Moto::In::F_saddle] = sc.pulses[0].at(t + 0.5 * kH);
    in[Moto::In::T_drive] = 20.0;
    in[Moto::In::T_front] = -10.0;
  }
};

// The motorcycle with a leaning rider on the same machine and pulse, the rider leaning with a
// 20 N m torque pulse from 0.2 to 0.4 s.
template <>
struct Case<motorcycle_rider_c> {
  using Moto = models::MotorcycleRider;
  static constexpr double kH = 1e-3;
  static constexpr int kSteps = 2000;
  OdeSystem<Moto>::Params p = test::motorcycle_rider_test_params();
  OdeSystem<Moto>::State x0;
  BicycleScenario sc = bicycle_presets()[1];
  Case() {
    OdeSystem<Moto> plain(test::motorcycle_rider_as_bicycle_params());
    x0 = upright_steady_state(plain, sc.speed).x;
  }
  void inputs(double t, double* in) const {
    for (int i = 0; i < Moto::kNinputs; ++i) in[i] = 0.0;
    in[Moto::In::F_saddle] = sc.pulses[0].at(t + 0.5 * kH);
    in[Moto::In::T_drive] = 20.0;
    in[Moto::In::T_front] = -10.0;
    const double tm = t + 0.5 * kH;
    in[Moto::In::T_lean] = tm >= 0.2 && tm < 0.4 ? 20.0 : 0.0;
  }
};

// A single wheel rolling at 0.62 m/s leaned 15 degrees (the wheel paper's Figure 4).
template <class C>
struct Case {
  using M = typename C::M;
  static constexpr double kH = 1e-4;
  static constexpr int kSteps = 2000;
  typename OdeSystem<M>::Params p = Eigen::Map<const typename OdeSystem<M>::Params>(M::p_defaults());
  typename OdeSystem<M>::State x0 = rolling_wheel_state<M>(p, RollingWheelStart{});
  void inputs(double, double*) const {}
};

template <class C>
class CStepper : public ::testing::Test {};
using Steppers =
    ::testing::Types<bicycle_relax_c, wheel_relax_c, wheel_vax_c, wheel_vcx_c, wheel_vcx_baked_c, wheel_torus_mf_c,
                     motorcycle_c, motorcycle_rider_c>;
TYPED_TEST_SUITE(CStepper, Steppers);

TYPED_TEST(CStepper, StepsAsTheCppRealTimeStepperToRoundOff) {
  using C = TypeParam;
  using M = typename C::M;
  constexpr int n = OdeSystem<M>::kN;
  const Case<C> c;
  RealTimeStepper<OdeSystem<M>> cpp(c.p);
  ASSERT_TRUE(cpp.reset(c.x0));
  auto s = std::make_unique<typename C::S>();
  ASSERT_EQ(C::init(s.get(), c.p.data()), 0);
  ASSERT_EQ(C::reset(s.get(), 0.0, c.x0.data()), 0);
  double in[M::kNinputs > 0 ? M::kNinputs : 1] = {0};
  // Each component's difference relative to its largest magnitude over the run, or to 1
  // (SI units: m, rad, m/s, rad/s, slip) for a component that stays small: a slip of 1e-6
  // is the difference of two speeds of 4.5 m/s, and carries their absolute round-off.
  Eigen::Matrix<double, n, 1> peak = c.x0.cwiseAbs(), diff = Eigen::Matrix<double, n, 1>::Zero();
  for (int k = 0; k < c.kSteps; ++k) {
    c.inputs(s->t, in);
    ASSERT_EQ(cpp.step(c.kH, in), 0) << cpp.last_error();
    ASSERT_EQ(C::step(s.get(), c.kH, in), 0) << "step " << k;
    for (int i = 0; i < n; ++i) {
      peak[i] = std::max(peak[i], std::fabs(cpp.state()[i]));
      diff[i] = std::max(diff[i], std::fabs(s->x[i] - cpp.state()[i]));
    }
  }
  EXPECT_EQ(s->t, cpp.time());
  double worst = 0;
  int at = 0;
  for (int i = 0; i < n; ++i) {
    const double rel = diff[i] / std::max(peak[i], 1.0);
    if (rel > worst) worst = rel, at = i;
  }
  if (std::getenv("BIKEDYN_VERBOSE"))
    for (int i = 0; i < n; ++i)
      std::printf("  %-8s peak %.3e  diff %.3e\n", ModelInfo<M>::state_name(i), peak[i], diff[i]);
  std::printf("%s: %d steps of %g s, largest difference from the C++ stepper %.2e of max(peak, 1) (%s)\n",
              M::kName, c.kSteps, c.kH, worst, ModelInfo<M>::state_name(at));
  // Round-off: two different orders of the same arithmetic (about 500 eps), over 2000 steps.
  EXPECT_LT(worst, 1e-13);
  // The quaternion stays unit.
  for (int k : M::kQuaternions) {
    const double* qv = s->x + k;
    EXPECT_NEAR(std::sqrt(qv[0] * qv[0] + qv[1] * qv[1] + qv[2] * qv[2] + qv[3] * qv[3]), 1.0, 4e-16);
  }
}

TYPED_TEST(CStepper, RatesAndOutputsAreTheSystemsToRoundOff) {
  using C = TypeParam;
  using M = typename C::M;
  constexpr int n = OdeSystem<M>::kN;
  const Case<C> c;
  OdeSystem<M> sys(c.p);
  double in[M::kNinputs > 0 ? M::kNinputs : 1] = {0};
  c.inputs(0.5, in);  // inside the bicycle's pulse
  sys.set_inputs([&in](double, const double*, double* w) {
    for (int i = 0; i < M::kNinputs; ++i) w[i] = in[i];
  });
  auto s = std::make_unique<typename C::S>();
  ASSERT_EQ(C::init(s.get(), c.p.data()), 0);
  ASSERT_EQ(C::reset(s.get(), 0.5, c.x0.data()), 0);
  typename OdeSystem<M>::State ref, got;
  ASSERT_EQ(sys.rhs(0.5, c.x0.data(), ref.data()), 0);
  ASSERT_EQ(C::rates(s.get(), 0.5, c.x0.data(), in, got.data()), 0);
  for (int i = 0; i < n; ++i)
    EXPECT_NEAR(got[i], ref[i], 1e-13 * (1.0 + std::fabs(ref[i]))) << ModelInfo<M>::state_name(i);
  Eigen::Matrix<double, M::kNoutputs, 1> yref, y;
  ASSERT_EQ(sys.outputs(0.5, c.x0.data(), yref.data()), 0);
  ASSERT_EQ(C::outputs(s.get(), in, y.data()), 0);
  for (int i = 0; i < M::kNoutputs; ++i) EXPECT_EQ(y[i], yref[i]) << M::outputs_names()[i];
}

// The state and time, bit for bit, to check that a failed call left them alone.
template <class S>
struct Snapshot {
  explicit Snapshot(const S& s) { std::memcpy(bytes, &s, sizeof bytes); }
  bool same(const S& s) const { return std::memcmp(bytes, &s, sizeof bytes) == 0; }
  unsigned char bytes[offsetof(S, p)];
};

TYPED_TEST(CStepper, EveryStatusCodeOfTheContractLeavesTheStateAlone) {
  using C = TypeParam;
  using M = typename C::M;
  using S = typename C::S;
  constexpr int n = OdeSystem<M>::kN;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Case<C> c;
  auto s = std::make_unique<S>();
  EXPECT_EQ(C::init(nullptr, nullptr), -2);
  // init: the generated defaults.
  ASSERT_EQ(C::init(s.get(), nullptr), 0);
  EXPECT_EQ(s->t, 0.0);
  for (int i = 0; i < M::kNp; ++i) EXPECT_EQ(s->p[i], M::p_defaults()[i]);
  for (int i = 0; i < M::kNq; ++i) EXPECT_EQ(s->x[i], M::q_defaults()[i]);
  ASSERT_EQ(C::init(s.get(), c.p.data()), 0);
  for (int i = 0; i < M::kNp; ++i) EXPECT_EQ(s->p[i], c.p[i]);

  // reset: NULL, non-finite time or state, a zero quaternion; a quaternion is scaled.
  ASSERT_EQ(C::reset(s.get(), 0.25, c.x0.data()), 0);
  const Snapshot<S> before(*s);
  typename OdeSystem<M>::State x = c.x0;
  EXPECT_EQ(C::reset(nullptr, 0.0, x.data()), -2);
  EXPECT_EQ(C::reset(s.get(), 0.0, nullptr), -2);
  EXPECT_EQ(C::reset(s.get(), nan, x.data()), -2);
  EXPECT_EQ(C::reset(s.get(), inf, x.data()), -2);
  for (int i : {0, n / 2, n - 1}) {
    x = c.x0;
    x[i] = nan;
    EXPECT_EQ(C::reset(s.get(), 0.0, x.data()), -2) << i;
    x[i] = -inf;
    EXPECT_EQ(C::reset(s.get(), 0.0, x.data()), -2) << i;
  }
  const int kq = M::kQuaternions[0];
  x = c.x0;
  for (int i = 0; i < 4; ++i) x[kq + i] = 0.0;
  EXPECT_EQ(C::reset(s.get(), 0.0, x.data()), -3);
  EXPECT_TRUE(before.same(*s));
  x = c.x0;
  for (int i = 0; i < 4; ++i) x[kq + i] *= 3.0;
  ASSERT_EQ(C::reset(s.get(), 0.25, x.data()), 0);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(s->x[kq + i], c.x0[kq + i], 1e-15);
  ASSERT_EQ(C::reset(s.get(), 0.25, c.x0.data()), 0);

  // step: NULL, h not finite or not positive, a non-finite input.
  EXPECT_EQ(C::step(nullptr, 1e-3, nullptr), -2);
  for (double h : {0.0, -1e-3, nan, inf, -inf}) EXPECT_EQ(C::step(s.get(), h, nullptr), -2) << h;
  if constexpr (M::kNinputs > 0) {
    double in[M::kNinputs] = {0};
    for (int i = 0; i < M::kNinputs; ++i) {
      in[i] = nan;
      EXPECT_EQ(C::step(s.get(), 1e-3, in), -2) << M::inputs_names()[i];
      EXPECT_EQ(C::rates(s.get(), 0.0, c.x0.data(), in, x.data()), -2);
      double y[M::kNoutputs];
      EXPECT_EQ(C::outputs(s.get(), in, y), -2);
      in[i] = inf;
      EXPECT_EQ(C::step(s.get(), 1e-3, in), -2) << M::inputs_names()[i];
      in[i] = 0.0;
    }
  }
  EXPECT_TRUE(before.same(*s));
  // A non-finite parameter: the kernel's status (> 0). The baked model's kernels carry
  // their parameter values as constants and read no p.
  constexpr bool reads_p = !std::is_same_v<C, wheel_vcx_baked_c>;
  const double p0 = s->p[0];
  s->p[0] = nan;
  if (reads_p) {
    EXPECT_GT(C::step(s.get(), 1e-3, nullptr), 0);
  }
  EXPECT_TRUE(before.same(*s));
  s->p[0] = p0;
  // No mass: the mass matrix is not positive definite, reported as -1.
  if (reads_p) {
    auto z = std::make_unique<S>();
    ASSERT_EQ(C::init(z.get(), c.p.data()), 0);
    ASSERT_EQ(C::reset(z.get(), 0.0, c.x0.data()), 0);
    for (int i = 0; i < M::kNp; ++i) {
      const std::string unit = M::p_units()[i];
      if (unit == "kg" || unit == "kg*m^2") z->p[i] = 0.0;
    }
    const Snapshot<S> zb(*z);
    if constexpr (std::is_same_v<C, motorcycle_rider_c>) {
      // Without mass the rear frame less the rider's upper body has its centre of mass at
      // (mB xB - mU xU) / (mB - mU) = 0/0: a non-finite term, the kernels' status (> 0).
      EXPECT_GT(C::step(z.get(), 1e-3, nullptr), 0);
      EXPECT_TRUE(zb.same(*z));
      EXPECT_GT(C::rates(z.get(), 0.0, c.x0.data(), nullptr, x.data()), 0);
    } else {
      EXPECT_EQ(C::step(z.get(), 1e-3, nullptr), -1);
      EXPECT_TRUE(zb.same(*z));
      EXPECT_EQ(C::rates(z.get(), 0.0, c.x0.data(), nullptr, x.data()), -1);
    }
  }
  // rates and outputs: NULL and non-finite arguments.
  double y[M::kNoutputs];
  EXPECT_EQ(C::rates(nullptr, 0.0, c.x0.data(), nullptr, x.data()), -2);
  EXPECT_EQ(C::rates(s.get(), 0.0, nullptr, nullptr, x.data()), -2);
  EXPECT_EQ(C::rates(s.get(), 0.0, c.x0.data(), nullptr, nullptr), -2);
  EXPECT_EQ(C::rates(s.get(), nan, c.x0.data(), nullptr, x.data()), -2);
  {
    typename OdeSystem<M>::State bad = c.x0;
    bad[n - 1] = nan;
    EXPECT_EQ(C::rates(s.get(), 0.0, bad.data(), nullptr, x.data()), -2);
  }
  EXPECT_EQ(C::outputs(nullptr, nullptr, y), -2);
  EXPECT_EQ(C::outputs(s.get(), nullptr, nullptr), -2);
  EXPECT_TRUE(before.same(*s));
  // A state the caller made non-finite: the kernel's status, the state left as it is.
  s->x[M::kNq] = nan;
  const Snapshot<S> broken(*s);
  EXPECT_GT(C::step(s.get(), 1e-3, nullptr), 0);
  EXPECT_TRUE(broken.same(*s));
  // And the stepper still steps once the state is good again.
  ASSERT_EQ(C::reset(s.get(), 0.25, c.x0.data()), 0);
  EXPECT_EQ(C::step(s.get(), 1e-3, nullptr), 0);
  EXPECT_EQ(s->t, 0.25 + 1e-3);
}

// Largest deviation of the roll from CVODE over the saddle pulse at 4.5 m/s, stepping at h.
double roll_error(const BikeSys::Params& p, const ScenarioRun<Bike>& ref, const BicycleScenario& sc, double h) {
  auto s = std::make_unique<bicycle_relax_stepper>();
  EXPECT_EQ(bicycle_relax_stepper_init(s.get(), p.data()), 0);
  EXPECT_EQ(bicycle_relax_stepper_reset(s.get(), 0.0, ref.start.x.data()), 0);
  const int iroll = ModelInfo<Bike>::output("roll");
  double y[Bike::kNoutputs];
  double err = 0;
  std::size_t k = 0;
  const int steps = static_cast<int>(std::lround(sc.t_end / h));
  for (int n = 0; n < steps; ++n) {
    double in[Bike::kNinputs] = {0, 0, 0};
    in[ModelInfo<Bike>::input("F_saddle")] = sc.pulses[0].at(s->t + 0.5 * h);
    EXPECT_EQ(bicycle_relax_stepper_step(s.get(), h, in), 0);
    while (k < ref.result.samples() && ref.result.t[k] < s->t - 1e-9) ++k;
    if (k < ref.result.samples() && std::fabs(ref.result.t[k] - s->t) < 1e-9) {
      EXPECT_EQ(bicycle_relax_stepper_outputs(s.get(), in, y), 0);
      err = std::max(err, std::fabs(y[iroll] - ref.result.output(k, iroll)));
    }
  }
  return err;
}

TEST(BicycleCStepper, SecondOrderAgainstCvodeOnTheSaddlePulse) {
  const auto p = test::default_params();
  SolverOptions tight;
  tight.rtol = 1e-11;
  tight.atol = 1e-12;
  Simulator<Bike> reference(p, tight);
  const BicycleScenario sc = bicycle_presets()[1];
  const auto ref = run_scenario(reference, sc);
  ASSERT_TRUE(ref.result.ok());
  double peak = 0;
  for (std::size_t k = 0; k < ref.result.samples(); ++k)
    peak = std::max(peak, std::fabs(ref.result.output(k, ModelInfo<Bike>::output("roll"))));
  const double e1 = roll_error(p, ref, sc, 1e-3), e2 = roll_error(p, ref, sc, 2e-3), e4 = roll_error(p, ref, sc, 4e-3);
  std::printf("C stepper, roll error against CVODE (peak %.3e rad): %.3e of the peak at 1 ms, ratios %.2f (2 ms / 1 ms), "
              "%.2f (4 ms / 2 ms)\n", peak, e1 / peak, e2 / e1, e4 / e2);
  EXPECT_GT(e2 / e1, 3.5);
  EXPECT_LT(e2 / e1, 4.5);
  EXPECT_GT(e4 / e2, 3.5);
  EXPECT_LT(e4 / e2, 4.5);
  // The README's 1.2e-4 of the peak at 1 kHz, the C++ stepper's accuracy.
  EXPECT_LT(e1, 1.25e-4 * peak);
}

}  // namespace
