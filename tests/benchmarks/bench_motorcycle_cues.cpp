// What the rider-head cueing signals cost a 1 kHz step of the motorcycle's plain-C stepper
// (motorcycle_stepper.h): two steppers from the same state, interleaved step by step so that
// both see the same machine load; one only steps, the other steps and then asks for the
// cueing signals at the step's end (motorcycle_stepper_head_cues: one right-hand side, a 9 x 9
// Cholesky solve and the head_cues kernel). The motorcycle with its defaults (the benchmark
// bicycle's parameters) at 5 m/s, in its self-stable range, a steer torque switching every
// 0.1 s. Prints the median, 99.9th percentile and maximum wall time of each and their ratio.
//
//   bench_motorcycle_cues [steps]              wall times (default 100000 steps)
//   tests/benchmarks/callgrind_steps.sh build/tests/benchmarks/bench_motorcycle_cues
//                                              instructions: the counters are zeroed before
//                                              and dumped after every call; the dumps are
//                                              "step" (the step alone), "cues" (the cue call
//                                              alone) and "both" (a step and its cues)
#include "bikedyn/integrate/realtime_stepper.hpp"
#include "bikedyn/vehicles/bicycle/bicycle.hpp"

#include "motorcycle.hpp"
#include "motorcycle_stepper.h"

#include "step_timing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

using namespace bikedyn;
using Moto = models::Motorcycle;

namespace {

using bench::Percentiles;
using bench::percentiles;

}  // namespace

int main(int argc, char** argv) {
  const bench::StepArgs args = bench::step_args(argc, argv);
  if (!args.ok) return 1;
  const bool callgrind = args.callgrind;
  const int steps = args.steps;

  const auto p = bicycle_model_parameters<Moto>(BicycleParameters::benchmark(), default_tyres());
  OdeSystem<Moto> setup(p);
  const SteadyState s = upright_steady_state(setup, 5.0);
  auto plain = std::make_unique<motorcycle_stepper>();
  auto cued = std::make_unique<motorcycle_stepper>();
  for (motorcycle_stepper* st : {plain.get(), cued.get()})
    if (motorcycle_stepper_init(st, p.data()) || motorcycle_stepper_reset(st, 0.0, s.x.data())) {
      std::printf("C stepper set-up failed\n");
      return 1;
    }
  std::vector<double> us_step(static_cast<std::size_t>(steps)), us_both(static_cast<std::size_t>(steps));
  double in[Moto::kNinputs] = {0, 0, 0, 0};
  double cues[MOTORCYCLE_HEAD_CUE_COUNT_];
  double peak_f = 0, peak_w = 0;
  using Clock = std::chrono::steady_clock;
  for (int n = 0; n < steps; ++n) {
    in[Moto::In::T_steer] = (n / 100) % 2 ? 0.2 : -0.2;
    int st_a, st_b, st_c;
    if (callgrind) {
      CALLGRIND_ZERO_STATS;
      st_a = motorcycle_stepper_step(plain.get(), 1e-3, in);
      CALLGRIND_DUMP_STATS_AT("step");
      CALLGRIND_ZERO_STATS;
      st_b = motorcycle_stepper_step(cued.get(), 1e-3, in);
      st_c = motorcycle_stepper_head_cues(cued.get(), in, cues);
      CALLGRIND_DUMP_STATS_AT("both");
      // The cue call alone, once more at the same state (it changes nothing).
      CALLGRIND_ZERO_STATS;
      st_c |= motorcycle_stepper_head_cues(cued.get(), in, cues);
      CALLGRIND_DUMP_STATS_AT("cues");
    } else {
      const auto t0 = Clock::now();
      st_a = motorcycle_stepper_step(plain.get(), 1e-3, in);
      const auto t1 = Clock::now();
      st_b = motorcycle_stepper_step(cued.get(), 1e-3, in);
      st_c = motorcycle_stepper_head_cues(cued.get(), in, cues);
      const auto t2 = Clock::now();
      us_step[static_cast<std::size_t>(n)] = std::chrono::duration<double, std::micro>(t1 - t0).count();
      us_both[static_cast<std::size_t>(n)] = std::chrono::duration<double, std::micro>(t2 - t1).count();
    }
    if (st_a || st_b || st_c) {
      std::printf("step %d failed: %d, %d, cues %d\n", n, st_a, st_b, st_c);
      return 1;
    }
    peak_f = std::max(peak_f, std::fabs(cues[Moto::Cue::fy]));
    peak_w = std::max(peak_w, std::fabs(cues[Moto::Cue::wx]));
  }
  // Asking for the cues leaves the state alone: the two steppers end in the same state.
  double diff = 0;
  for (int i = 0; i < MOTORCYCLE_NX; ++i) diff = std::max(diff, std::fabs(plain->x[i] - cued->x[i]));
  if (callgrind) {
    std::printf("%d steps dumped to callgrind; state difference %.1e\n", steps, diff);
    return diff == 0.0 ? 0 : 1;
  }
  const Percentiles a = percentiles(us_step), b = percentiles(us_both);
  std::printf("motorcycle (defaults) at 5 m/s, C stepper at 1 kHz, %d steps, interleaved; state difference %.1e; "
              "peak |f_y| %.3f m/s^2, |w_x| %.3f rad/s\n",
              steps, diff, peak_f, peak_w);
  std::printf("%-28s %10s %10s %10s\n", "per step", "median", "99.9%", "max");
  std::printf("%-28s %7.2f us %7.2f us %7.1f us\n", "step", a.median, a.p999, a.max);
  std::printf("%-28s %7.2f us %7.2f us %7.1f us\n", "step + head_cues", b.median, b.p999, b.max);
  std::printf("with / without the cues at the median: %.3f\n", b.median / a.median);
  return diff == 0.0 ? 0 : 1;
}
