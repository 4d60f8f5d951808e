// The tyred bicycle's fused Jacobian kernel, bicycle_relax_step_jacobians, per call: as the
// integrator calls it (structural non-zeros only, into arrays zeroed once) and as its _dense
// variant (every entry). Prints the stores against the entries first (issue 9, point 2).
// Run: build/tests/benchmarks/bench_step_jacobians [--benchmark_min_time=0.5s]
#include "bikedyn/vehicles/bicycle/bicycle_modes.hpp"

#include "bicycle_relax.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <vector>

using namespace bikedyn;
using Bike = models::BicycleRelax;

namespace {

constexpr int kNq = Bike::kNq, kNu = Bike::kNu, kNz = Bike::kNz, kN = kNq + kNu + kNz;

struct Point {
  std::vector<double> x, p, terms, a, in;
};

const Point& point() {
  static const Point pt = [] {
    OdeSystem<Bike> sys(bicycle_model_parameters<Bike>(BicycleParameters::benchmark(), default_tyres()));
    Point r;
    auto s = upright_steady_state(sys, 5.0).x;
    s[ModelInfo<Bike>::state("wx")] = 0.3;
    s[ModelInfo<Bike>::state("delta")] = 0.05;
    s[ModelInfo<Bike>::state("alphaF")] = 0.01;
    r.x.assign(s.data(), s.data() + kN);
    r.p.assign(sys.parameters().data(), sys.parameters().data() + Bike::kNp);
    r.terms.assign(sys.terms(), sys.terms() + Bike::kNtermsStorage);
    r.a.assign(kNu, 0.1);
    r.in.assign(Bike::kNinputs > 0 ? Bike::kNinputs : 1, 0.0);
    return r;
  }();
  return pt;
}

// Output arrays, zeroed once (the contract of the non-zeros-only kernel).
struct Outputs {
  std::vector<double> kq = std::vector<double>(kNq * kNq, 0.0), ku = std::vector<double>(kNq * kNu, 0.0),
                      fx = std::vector<double>(kNu * kN, 0.0), gx = std::vector<double>(kNz * kN, 0.0),
                      maq = std::vector<double>(kNu * kNq, 0.0);
};

template <bool kDense>
void BM_StepJacobians(benchmark::State& st) {
  const Point& pt = point();
  Outputs o;
  const double* x = pt.x.data();
  for (auto _ : st) {
    const int s = kDense ? Bike::step_jacobians(0, x, x + kNq, x + kNq + kNu, pt.in.data(), pt.p.data(), pt.terms.data(),
                                                pt.a.data(),
                                                o.kq.data(), o.ku.data(), o.fx.data(), o.gx.data(), o.maq.data())
                         : Bike::step_jacobians_nonzeros(0, x, x + kNq, x + kNq + kNu, pt.in.data(), pt.p.data(),
                                                         pt.terms.data(), pt.a.data(), o.kq.data(), o.ku.data(), o.fx.data(),
                                                         o.gx.data(), o.maq.data());
    benchmark::DoNotOptimize(s);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_StepJacobians<false>)->Name("step_jacobians/nonzeros");
BENCHMARK(BM_StepJacobians<true>)->Name("step_jacobians/dense");

}  // namespace

int main(int argc, char** argv) {
  const int entries = kNq * kNq + kNq * kNu + kNu * kN + kNz * kN + kNu * kNq;
  const int stores = BICYCLE_RELAX_STEP_JACOBIANS_KINEMATICS_JAC_Q_NNZ + BICYCLE_RELAX_STEP_JACOBIANS_KINEMATICS_JAC_U_NNZ +
                     BICYCLE_RELAX_STEP_JACOBIANS_FORCING_JAC_NNZ + BICYCLE_RELAX_STEP_JACOBIANS_RELAXATION_JAC_NNZ +
                     BICYCLE_RELAX_STEP_JACOBIANS_MASS_MATRIX_TIMES_JAC_Q_NNZ;
  std::printf("bicycle_relax_step_jacobians: %d entries, %d structural non-zeros stored\n", entries, stores);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
