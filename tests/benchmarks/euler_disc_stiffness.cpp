// Why normalising slip by the wheel-centre speed v_ax "stiffens" the Euler disc (the wheel
// paper, section 2), measured: along each run, the spectral radius of the exact Jacobian
// (the largest |eigenvalue| [1/s], which bounds the step of an explicit or Adams method:
// its maximum, 95th percentile and median over the samples), and
// the steps CVODE needs with BDF + Newton (stiff) and with Adams + fixed-point iteration
// (non-stiff), for v_cx, v_ax and relaxation; once with the default tyre and once with
// the vertical damping lowered so that it no longer sets the stiffness by itself.
#include "bikedyn/core/model_info.hpp"
#include "bikedyn/integrate/simulator.hpp"
#include "bikedyn/vehicles/wheel/wheel.hpp"

#include "wheel_relax.hpp"
#include "wheel_vax.hpp"
#include "wheel_vcx.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace bikedyn;

namespace {

struct Row {
  double max_radius = 0, median_radius = 0, p95_radius = 0;
  long bdf_steps = 0, bdf_rhs = 0, adams_steps = 0, adams_rhs = 0;
  double t_end = 0;
};

template <class Model>
Row measure(double cz, double t_end) {
  using Sim = Simulator<Model>;
  typename Sim::Params p = Eigen::Map<const typename Sim::Params>(Model::p_defaults());
  p[ModelInfo<Model>::p("cz")] = cz;
  const auto x0 = rolling_wheel_state<Model>(p, RollingWheelStart{});
  Row row;
  SolverOptions so;
  so.rtol = 1e-8;
  so.atol = 1e-10;
  {
    Sim sim(p, so);
    sim.add_stop({"sin_theta", 0.1, -1, "flat"});
    const SimulationResult r = sim.run(x0, 0.0, t_end, 0.002);
    row.bdf_steps = r.stats.steps;
    row.bdf_rhs = r.stats.rhs_evals;
    row.t_end = r.t_stop;
    // Spectral radius of the exact Jacobian at every fifth sample.
    std::vector<double> radius;
    typename Sim::System::Jacobian J;
    for (std::size_t k = 0; k < r.samples(); k += 5) {
      sim.system().jacobian(r.t[k], &r.x[k * r.n_state], J.data());
      Eigen::EigenSolver<typename Sim::System::Jacobian> es(J, false);
      radius.push_back(es.eigenvalues().cwiseAbs().maxCoeff());
    }
    std::sort(radius.begin(), radius.end());
    row.max_radius = radius.back();
    row.median_radius = radius[radius.size() / 2];
    row.p95_radius = radius[radius.size() * 95 / 100];
  }
  {
    so.method = SolverOptions::Method::kAdams;
    so.iteration = SolverOptions::Iteration::kFixedPoint;
    Sim sim(p, so);
    sim.add_stop({"sin_theta", 0.1, -1, "flat"});
    const SimulationResult r = sim.run(x0, 0.0, row.t_end, 0.002);
    row.adams_steps = r.stats.steps;
    row.adams_rhs = r.stats.rhs_evals;
  }
  return row;
}

void print(const char* name, const Row& r) {
  std::printf("  %-6s %10.0f %10.0f %10.0f %10ld %10ld %11ld %11ld %7.2f\n", name, r.max_radius, r.p95_radius,
              r.median_radius, r.bdf_steps, r.bdf_rhs, r.adams_steps, r.adams_rhs,
              static_cast<double>(r.adams_steps) / static_cast<double>(r.bdf_steps));
}

}  // namespace

int main() {
  const double t_end = 20.0;
  for (double cz : {4000.0, 100.0}) {
    std::printf("Euler disc, 0.62 m/s, lean 15 deg, %g s; tyre vertical damping cz = %g N s/m\n", t_end, cz);
    std::printf("  %-6s %10s %10s %10s %10s %10s %11s %11s %7s\n", "slip", "max|lam|", "95%", "median",
                "BDF steps", "BDF RHS", "Adams steps", "Adams RHS", "ratio");
    print("v_cx", measure<models::WheelVcx>(cz, t_end));
    print("v_ax", measure<models::WheelVax>(cz, t_end));
    print("relax", measure<models::WheelRelax>(cz, t_end));
  }
  return 0;
}
