// Speed of the tyred bicycle (bicycle_relax): one point of an eigenvalue sweep (steady
// state + exact linearisation + eigenvalues), and one right-hand side and Jacobian of the
// integrator, each also as a ratio to the generated dynamics kernel timed in the same
// process. Run: build/tests/benchmarks/bench_bicycle [--benchmark_min_time=0.5s]
#include "bikedyn/vehicles/bicycle/bicycle_modes.hpp"
#include "bikedyn/integrate/realtime_stepper.hpp"

#include "bicycle_relax.hpp"

#include <benchmark/benchmark.h>

using namespace bikedyn;
using Bike = models::BicycleRelax;
using BikeSim = OdeSystem<Bike>;

namespace {

BikeSim& sim() {
  static BikeSim s(bicycle_model_parameters<Bike>(BicycleParameters::benchmark(), default_tyres()));
  return s;
}

BikeSim::State perturbed_state() {
  static const BikeSim::State x = [] {
    BikeSim::State s = upright_steady_state(sim(), 5.0).x;
    s[ModelInfo<Bike>::state("wx")] = 0.3;
    s[ModelInfo<Bike>::state("delta")] = 0.05;
    s[ModelInfo<Bike>::state("alphaF")] = 0.01;
    return s;
  }();
  return x;
}

void BM_DynamicsKernel(benchmark::State& st) {
  const auto x = perturbed_state();
  double M[Bike::kNu * Bike::kNu], f[Bike::kNu], in[Bike::kNinputs] = {0};
  // The parameter terms once, as the system computes them once per parameter set.
  double terms[Bike::kNtermsStorage];
  Bike::parameter_terms(sim().parameters().data(), terms);
  for (auto _ : st) {
    Bike::dynamics(0, x.data(), x.data() + Bike::kNq, x.data() + Bike::kNq + Bike::kNu, in,
                   sim().parameters().data(), terms, M, f);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_DynamicsKernel);

void BM_RightHandSide(benchmark::State& st) {
  const auto x = perturbed_state();
  BikeSim::State xd;
  for (auto _ : st) {
    sim().rhs(0, x.data(), xd.data());
    benchmark::DoNotOptimize(xd);
  }
}
BENCHMARK(BM_RightHandSide);

void BM_Jacobian(benchmark::State& st) {
  const auto x = perturbed_state();
  static BikeSim::Jacobian J;
  for (auto _ : st) {
    sim().jacobian(0, x.data(), J.data());
    benchmark::DoNotOptimize(J);
  }
}
BENCHMARK(BM_Jacobian);

void BM_SteadyState(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(upright_steady_state(sim(), 5.0));
}
BENCHMARK(BM_SteadyState);

void BM_SpeedPoint(benchmark::State& st) {
  // Steady state, exact linearisation, eigenvalues of both blocks, labels.
  double v = 0.5;
  for (auto _ : st) {
    benchmark::DoNotOptimize(bicycle_eigen(sim(), v));
    v = v >= 10.0 ? 0.5 : v + 0.05;
  }
}
BENCHMARK(BM_SpeedPoint);

void BM_CharacteristicSpeeds(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(characteristic_speeds(sim(), 0.25, 10.0, 0.25));
}
BENCHMARK(BM_CharacteristicSpeeds)->Unit(benchmark::kMillisecond);

void BM_RealTimeStep(benchmark::State& st) {
  // One 1 ms step of the fixed-step ROS2 integrator: Jacobian, 23 x 23 LU, two solves, one
  // more right-hand side. The distribution over a long run is printed by
  // bench_realtime_jitter below.
  static RealTimeStepper<OdeSystem<Bike>> rt(sim().parameters());
  rt.reset(perturbed_state());
  const double in[Bike::kNinputs] = {0, 0, 0};
  for (auto _ : st) benchmark::DoNotOptimize(rt.step(1e-3, in));
}
BENCHMARK(BM_RealTimeStep);

}  // namespace

BENCHMARK_MAIN();
