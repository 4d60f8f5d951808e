// The Euler-disc run of `bikesim simulate euler-disc` (0.62 m/s, 15 degrees of lean,
// rolling without slip; to 20 s or until sin(theta) < 0.1; rtol 1e-8, atol 1e-10) for
// each slip variant, timed, with CVODE's work as counters: steps, right-hand sides,
// Jacobians, error-test and Newton failures. "integrate" advances straight to the end;
// "sampled" also records states and outputs every millisecond, as the CLI does;
// "fd_jacobian" replaces the generated Jacobian by CVODE's difference quotients.
//   build/tests/benchmarks/bench_euler_disc [--benchmark_filter=...]
#include "bikedyn/integrate/simulator.hpp"
#include "bikedyn/vehicles/wheel/wheel.hpp"

#include "wheel_relax.hpp"
#include "wheel_vax.hpp"
#include "wheel_vcx.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace {

using namespace bikedyn;

constexpr double kEnd = 20.0;

enum class Mode { kIntegrate, kSampled, kFdJacobian };

template <class Model>
void euler_disc(benchmark::State& st, Mode mode) {
  using Sim = Simulator<Model>;
  const typename Sim::Params p = Eigen::Map<const typename Sim::Params>(Model::p_defaults());
  SolverOptions so;
  so.analytic_jacobian = mode != Mode::kFdJacobian;
  const auto x0 = rolling_wheel_state<Model>(p, RollingWheelStart{});
  SolverStats stats;
  double t_end = 0;
  for (auto _ : st) {
    Sim sim(p, so);
    sim.add_stop({"sin_theta", 0.1, -1, "the wheel lies nearly flat"});
    if (mode == Mode::kSampled) {
      const SimulationResult r = sim.run(x0, 0.0, kEnd, 1e-3);
      if (!r.ok()) st.SkipWithError(r.message.c_str());
      stats = r.stats;
      t_end = r.t_stop;
    } else {
      sim.prepare(x0, 0.0, kEnd);
      int flag = 0;
      do flag = sim.advance(kEnd);
      while (flag == CV_SUCCESS && sim.time() < kEnd);
      if (flag < 0) st.SkipWithError(sim.system().last_error());
      stats = sim.stats();
      t_end = sim.time();
    }
  }
  st.counters["t_end"] = t_end;
  st.counters["steps"] = static_cast<double>(stats.steps);
  st.counters["rhs"] = static_cast<double>(stats.rhs_evals + stats.fd_rhs_evals);
  st.counters["jac"] = static_cast<double>(stats.jac_evals);
  st.counters["err_fails"] = static_cast<double>(stats.error_test_fails);
  st.counters["newton_fails"] = static_cast<double>(stats.newton_conv_fails);
}

template <class Model>
void register_variant(const std::string& slip) {
  for (auto [mode, name] : {std::pair{Mode::kIntegrate, "integrate"}, std::pair{Mode::kSampled, "sampled"},
                            std::pair{Mode::kFdJacobian, "fd_jacobian"}})
    benchmark::RegisterBenchmark(("euler_disc/" + slip + "/" + name).c_str(),
                                 [mode = mode](benchmark::State& st) { euler_disc<Model>(st, mode); })
        ->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  register_variant<models::WheelVcx>("vcx");
  register_variant<models::WheelVax>("vax");
  register_variant<models::WheelRelax>("relax");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
