// What the leaning rider costs a 1 kHz step of the plain-C stepper: the motorcycle
// (motorcycle_stepper.h) and the motorcycle with a leaning rider (motorcycle_rider_stepper.h),
// both with their defaults (the benchmark bicycle; the rider's assumed upper body) at 5 m/s from
// the upright steady state, a steer torque switching every 0.1 s, interleaved step by step so
// that both see the same machine load. Prints the median, 99.9th percentile and maximum wall
// time of each and their ratio.
//
//   bench_motorcycle_rider_steps [steps]       wall times (default 100000 steps)
//   tests/benchmarks/callgrind_steps.sh build/tests/benchmarks/bench_motorcycle_rider_steps
//                                              instructions: dumps "moto" and "ride", one a step
#include "bikedyn/vehicles/bicycle/bicycle.hpp"

#include "motorcycle.hpp"
#include "motorcycle_rider.hpp"
#include "motorcycle_rider_stepper.h"
#include "motorcycle_stepper.h"

#include "step_timing.hpp"

#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

using namespace bikedyn;
using Moto = models::Motorcycle;
using Rider = models::MotorcycleRider;

int main(int argc, char** argv) {
  const bench::StepArgs args = bench::step_args(argc, argv);
  if (!args.ok) return 1;
  const bool callgrind = args.callgrind;
  const int steps = args.steps;

  const auto pm = bicycle_model_parameters<Moto>(BicycleParameters::benchmark(), default_tyres());
  const auto pr = bicycle_model_parameters<Rider>(BicycleParameters::benchmark(), default_tyres());
  OdeSystem<Moto> setup_m(pm);
  OdeSystem<Rider> setup_r(pr);
  const SteadyState sm = upright_steady_state(setup_m, 5.0), sr = upright_steady_state(setup_r, 5.0);
  auto moto = std::make_unique<motorcycle_stepper>();
  auto ride = std::make_unique<motorcycle_rider_stepper>();
  if (motorcycle_stepper_init(moto.get(), pm.data()) || motorcycle_stepper_reset(moto.get(), 0.0, sm.x.data()) ||
      motorcycle_rider_stepper_init(ride.get(), pr.data()) ||
      motorcycle_rider_stepper_reset(ride.get(), 0.0, sr.x.data())) {
    std::printf("C stepper set-up failed\n");
    return 1;
  }
  std::vector<double> us_m(static_cast<std::size_t>(steps)), us_r(static_cast<std::size_t>(steps));
  double in_m[Moto::kNinputs] = {}, in_r[Rider::kNinputs] = {};
  using Clock = std::chrono::steady_clock;
  for (int n = 0; n < steps; ++n) {
    in_m[Moto::In::T_steer] = in_r[Rider::In::T_steer] = (n / 100) % 2 ? 0.2 : -0.2;
    int a, b;
    if (callgrind) {
      CALLGRIND_ZERO_STATS;
      a = motorcycle_stepper_step(moto.get(), 1e-3, in_m);
      CALLGRIND_DUMP_STATS_AT("moto");
      CALLGRIND_ZERO_STATS;
      b = motorcycle_rider_stepper_step(ride.get(), 1e-3, in_r);
      CALLGRIND_DUMP_STATS_AT("ride");
    } else {
      const auto t0 = Clock::now();
      a = motorcycle_stepper_step(moto.get(), 1e-3, in_m);
      const auto t1 = Clock::now();
      b = motorcycle_rider_stepper_step(ride.get(), 1e-3, in_r);
      const auto t2 = Clock::now();
      us_m[static_cast<std::size_t>(n)] = std::chrono::duration<double, std::micro>(t1 - t0).count();
      us_r[static_cast<std::size_t>(n)] = std::chrono::duration<double, std::micro>(t2 - t1).count();
    }
    if (a || b) {
      std::printf("step %d failed: motorcycle %d, motorcycle_rider %d\n", n, a, b);
      return 1;
    }
  }
  if (callgrind) {
    std::printf("%d steps of each dumped to callgrind\n", steps);
    return 0;
  }
  const bench::Percentiles m = bench::percentiles(us_m), r = bench::percentiles(us_r);
  std::printf("defaults at 5 m/s, C steppers at 1 kHz, %d steps each, interleaved\n", steps);
  std::printf("%-28s %10s %10s %10s\n", "per step", "median", "99.9%", "max");
  std::printf("%-28s %7.2f us %7.2f us %7.1f us\n", "motorcycle", m.median, m.p999, m.max);
  std::printf("%-28s %7.2f us %7.2f us %7.1f us\n", "motorcycle_rider", r.median, r.p999, r.max);
  std::printf("rider / motorcycle at the median: %.3f\n", r.median / m.median);
  return 0;
}
