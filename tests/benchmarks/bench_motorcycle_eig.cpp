// Speed of the motorcycle's straight-running analysis (issue 12, point 3): a 1,001-speed
// eigenvalue sweep from 5 to 70 m/s with weave, wobble and capsize followed by continuation
// (the labels' seed included), with and without the stability crossings, against one
// right-hand side evaluation in the same run (the baseline) and one upright steady state.
// The machine is runtime/data/machines/benchmark_round_tyres.txt (the benchmark bicycle on
// round tyres with pneumatic trail), whose front wheel stays loaded to 70 m/s.
// Run: build/tests/benchmarks/bench_motorcycle_eig [--benchmark_min_time=0.5]
#include "bikedyn/vehicles/motorcycle/motorcycle_modes.hpp"
#include "bikedyn/io/tyre_data.hpp"

#include "motorcycle.hpp"

#include <benchmark/benchmark.h>

using namespace bikedyn;
using Moto = models::Motorcycle;
using MotoSys = OdeSystem<Moto>;

namespace {

constexpr int kSpeeds = 1001;

MotoSys::Params round_tyres() {
  MotoSys::Params p = bicycle_model_parameters<Moto>(BicycleParameters::benchmark(), default_tyres());
  p[Moto::P::rhoR] = p[Moto::P::rhoF] = 0.0125;
  p[Moto::P::tpR] = p[Moto::P::tpF] = 0.010;
  return p;
}

std::vector<double> speeds() {
  std::vector<double> v;
  for (int k = 0; k < kSpeeds; ++k) v.push_back(5.0 + 65.0 * k / (kSpeeds - 1));
  return v;
}

// Not inlined, so that callgrind can count the instructions of one call:
//   valgrind --tool=callgrind --toggle-collect='*rhs_once*' bench_motorcycle_eig
//     --benchmark_filter=Rhs --benchmark_min_time=0     (two calls: the check and one iteration)
//   valgrind --tool=callgrind --toggle-collect='*jacobian_once*' bench_motorcycle_eig
//     --benchmark_filter=Jacobian --benchmark_min_time=0
//   valgrind --tool=callgrind --toggle-collect='*motorcycle_eigen_sweep*' bench_motorcycle_eig
//     --benchmark_filter='Sweep1001$' --benchmark_min_time=0     (one sweep)
// Upright straight running at 30 m/s with a lateral disturbance, so that no term of the lateral
// motion is trivially zero.
Eigen::VectorXd disturbed_upright(MotoSys& sys) {
  Eigen::VectorXd x = upright_steady_state(sys, 30.0).x;
  x[Moto::X::qx] = 0.01;
  x.segment<4>(Moto::X::qw).normalize();
  x[Moto::X::delta] = 0.01;
  x[Moto::X::delta_rate] = 0.1;
  return x;
}

__attribute__((noinline)) int rhs_once(MotoSys& sys, const double* x, double* xd) { return sys.rhs(0.0, x, xd); }

void BM_MotorcycleRhs(benchmark::State& st) {
  MotoSys sys(round_tyres());
  const Eigen::VectorXd x = disturbed_upright(sys);
  MotoSys::State xd;
  if (rhs_once(sys, x.data(), xd.data()) != 0) st.SkipWithError(sys.last_error());
  for (auto _ : st) {
    benchmark::DoNotOptimize(rhs_once(sys, x.data(), xd.data()));
    benchmark::ClobberMemory();
  }
}

__attribute__((noinline)) int jacobian_once(MotoSys& sys, const double* x, double* J) {
  return sys.jacobian(0.0, x, J);
}

// The exact 23 x 23 Jacobian dx'/dx (the fused step_jacobians kernel, the LLT and its solves),
// at the state of BM_MotorcycleRhs.
void BM_MotorcycleJacobian(benchmark::State& st) {
  MotoSys sys(round_tyres());
  const Eigen::VectorXd x = disturbed_upright(sys);
  MotoSys::Jacobian J;
  if (jacobian_once(sys, x.data(), J.data()) != 0) st.SkipWithError(sys.last_error());
  for (auto _ : st) {
    benchmark::DoNotOptimize(jacobian_once(sys, x.data(), J.data()));
    benchmark::ClobberMemory();
  }
}

void BM_MotorcycleUprightSteadyState(benchmark::State& st) {
  MotoSys sys(round_tyres());
  for (auto _ : st) benchmark::DoNotOptimize(upright_steady_state(sys, 30.0).residual);
}

void sweep(benchmark::State& st, bool crossings) {
  const std::vector<double> v = speeds();
  MotoSys sys(round_tyres());
  std::size_t n = 0;
  for (auto _ : st) {
    const MotorcycleSweep sw = motorcycle_eigen_sweep(sys, v, crossings);
    n = sw.crossings.size();
    benchmark::DoNotOptimize(sw.spectra.back().values[kWobbleMode]);
  }
  st.counters["speeds"] = kSpeeds;
  st.counters["crossings"] = static_cast<double>(n);
  // Time per speed point: the iteration time over kSpeeds.
  st.counters["per_speed"] = benchmark::Counter(static_cast<double>(kSpeeds) * static_cast<double>(st.iterations()),
                                                benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_MotorcycleEigenSweep1001(benchmark::State& st) { sweep(st, false); }
void BM_MotorcycleEigenSweep1001WithCrossings(benchmark::State& st) { sweep(st, true); }

}  // namespace

BENCHMARK(BM_MotorcycleRhs);
BENCHMARK(BM_MotorcycleJacobian);
BENCHMARK(BM_MotorcycleUprightSteadyState)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MotorcycleEigenSweep1001)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MotorcycleEigenSweep1001WithCrossings)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
