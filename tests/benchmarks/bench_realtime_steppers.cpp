// The C++ RealTimeStepper against the generated plain-C stepper (bicycle_relax_stepper.h) in
// one run: the tyred bicycle at 1 kHz from the upright steady state at 4.5 m/s, a steer
// torque switching every 0.1 s, the two steppers interleaved step by step so that both see
// the same machine load. Prints the median, 99.9th percentile and maximum wall time of a
// step for each, and their ratio.
//
//   bench_realtime_steppers [steps]            wall times (default 100000 steps)
//   valgrind --tool=callgrind --combine-dumps=yes bench_realtime_steppers --callgrind [steps]
//                                              instruction counts: the counters are zeroed
//                                              before and dumped after every step (the dump
//                                              is named "cpp" or "c"); callgrind_steps.sh
//                                              runs this and prints median and worst.
#include "bikedyn/integrate/realtime_stepper.hpp"
#include "bikedyn/vehicles/bicycle/bicycle.hpp"

#include "bicycle_relax.hpp"
#include "bicycle_relax_stepper.h"

#include "step_timing.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

using namespace bikedyn;
using Bike = models::BicycleRelax;

namespace {

using bench::Percentiles;
using bench::percentiles;

}  // namespace

int main(int argc, char** argv) {
  const bench::StepArgs args = bench::step_args(argc, argv);
  if (!args.ok) return 1;
  const bool callgrind = args.callgrind;
  const int steps = args.steps;

  const auto p = bicycle_model_parameters<Bike>(BicycleParameters::benchmark(), default_tyres());
  OdeSystem<Bike> setup(p);
  const SteadyState s = upright_steady_state(setup, 4.5);
  RealTimeStepper<OdeSystem<Bike>> cpp(p);
  cpp.reset(s.x);
  auto c = std::make_unique<bicycle_relax_stepper>();
  if (bicycle_relax_stepper_init(c.get(), p.data()) || bicycle_relax_stepper_reset(c.get(), 0.0, s.x.data())) {
    std::printf("C stepper set-up failed\n");
    return 1;
  }
  std::vector<double> us_cpp(static_cast<std::size_t>(steps)), us_c(static_cast<std::size_t>(steps)),
      us_kernels(static_cast<std::size_t>(steps));
  // The kernels a step calls, alone (the floor under either stepper): the step terms twice
  // and the step Jacobians once, at the C stepper's state.
  double M[Bike::kNu * Bike::kNu], f[Bike::kNu], qd[Bike::kNq], zd[Bike::kNz], jac[2000] = {0};
  constexpr int nq = Bike::kNq, nu = Bike::kNu, nz = Bike::kNz, nx = nq + nu + nz;
  double in[Bike::kNinputs] = {0, 0, 0};
  const int it = ModelInfo<Bike>::input("T_steer");
  using Clock = std::chrono::steady_clock;
  for (int n = 0; n < steps; ++n) {
    in[it] = (n / 100) % 2 ? 0.2 : -0.2;
    int st_cpp, st_c;
    if (callgrind) {
      CALLGRIND_ZERO_STATS;
      st_cpp = cpp.step(1e-3, in);
      CALLGRIND_DUMP_STATS_AT("cpp");
      CALLGRIND_ZERO_STATS;
      st_c = bicycle_relax_stepper_step(c.get(), 1e-3, in);
      CALLGRIND_DUMP_STATS_AT("c");
    } else {
      const auto t0 = Clock::now();
      st_cpp = cpp.step(1e-3, in);
      const auto t1 = Clock::now();
      st_c = bicycle_relax_stepper_step(c.get(), 1e-3, in);
      const auto t2 = Clock::now();
      const double* x = c->x;
      int sk = Bike::step_terms(c->t, x, x + nq, x + nq + nu, in, c->p, c->terms_, M, f, qd, zd);
      sk |= Bike::step_jacobians_nonzeros(c->t, x, x + nq, x + nq + nu, in, c->p, c->terms_, f, jac, jac + nq * nq,
                                          jac + nq * nq + nq * nu, jac + nq * nq + nq * nu + nu * nx,
                                          jac + nq * nq + nq * nu + nu * nx + nz * nx);
      sk |= Bike::step_terms(c->t, x, x + nq, x + nq + nu, in, c->p, c->terms_, M, f, qd, zd);
      const auto t3 = Clock::now();
      if (sk) {
        std::printf("kernels failed at step %d\n", n);
        return 1;
      }
      us_cpp[static_cast<std::size_t>(n)] = std::chrono::duration<double, std::micro>(t1 - t0).count();
      us_c[static_cast<std::size_t>(n)] = std::chrono::duration<double, std::micro>(t2 - t1).count();
      us_kernels[static_cast<std::size_t>(n)] = std::chrono::duration<double, std::micro>(t3 - t2).count();
    }
    if (st_cpp || st_c) {
      std::printf("step %d failed: C++ %d (%s), C %d\n", n, st_cpp, cpp.last_error(), st_c);
      return 1;
    }
  }
  // The two runs agree (a check that the benchmark measured the same steps).
  double diff = 0;
  for (int i = 0; i < OdeSystem<Bike>::kN; ++i) diff = std::max(diff, std::fabs(c->x[i] - cpp.state()[i]));
  if (callgrind) {
    std::printf("%d steps of each stepper dumped to callgrind; largest state difference %.1e\n", steps, diff);
    return 0;
  }
  const Percentiles a = percentiles(us_cpp), b = percentiles(us_c), k = percentiles(us_kernels);
  std::printf("tyred bicycle, ROS2 at 1 kHz, %d steps (%.0f s simulated), interleaved; largest state difference "
              "%.1e at the end\n", steps, steps * 1e-3, diff);
  std::printf("%-22s %10s %10s %10s\n", "per step", "median", "99.9%", "max");
  std::printf("%-22s %7.2f us %7.2f us %7.1f us\n", "C++ RealTimeStepper", a.median, a.p999, a.max);
  std::printf("%-22s %7.2f us %7.2f us %7.1f us\n", "C bicycle_relax_stepper", b.median, b.p999, b.max);
  std::printf("%-22s %7.2f us %7.2f us %7.1f us\n", "kernels of a step", k.median, k.p999, k.max);
  std::printf("C / C++ at the median: %.3f; the kernels alone (step terms twice, step Jacobians once): %.0f %% of the "
              "C step\n", b.median / a.median, 100.0 * k.median / b.median);
  std::printf("(the maximum includes the operating system descheduling the process; a step does the same work\n"
              " every time)\n");
  return 0;
}
