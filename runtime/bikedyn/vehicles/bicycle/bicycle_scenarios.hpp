// Time responses of the tyred bicycle: upright straight running disturbed by input
// pulses, the cases of the wheel paper's Figures 9-11 as presets, and the response of
// the linearised model to the same pulses for comparison.
#pragma once

#include "bikedyn/analysis/linearize.hpp"
#include "bikedyn/vehicles/bicycle/bicycle.hpp"
#include "bikedyn/integrate/simulator.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <string>
#include <vector>

namespace bikedyn {

struct InputPulse {
  std::string input;  // T_steer [N m], F_saddle [N] or T_drive [N m]
  double amplitude = 0;
  double start = 0;     // [s]
  double duration = 0;  // [s]
  double at(double t) const { return (t >= start && t < start + duration) ? amplitude : 0.0; }
};

struct BicycleScenario {
  std::string name, description;
  double speed = 4.0;                // [m/s]
  std::vector<InputPulse> pulses;
  double t_end = 10.0;               // [s]
  double dt = 0.005;                 // output interval [s]
  double fall_roll_deg = 45.0;       // stop when |roll| exceeds this
};

// The presets: the paper's saddle-force pulse at 4.0 m/s (weave unstable, Figures 9-10)
// and at 4.5 m/s (weave stable, Figure 11), and a steer-torque pulse.
inline std::vector<BicycleScenario> bicycle_presets() {
  return {
      {"saddle-4.0", "lateral saddle force pulse, 50 N for 0.1 s, at 4.0 m/s: weave unstable (paper Figs. 9-10)",
       4.0, {{"F_saddle", 50.0, 0.5, 0.1}}, 10.0, 0.005, 45.0},
      {"saddle-4.5", "lateral saddle force pulse, 50 N for 0.1 s, at 4.5 m/s: weave stable (paper Fig. 11)",
       4.5, {{"F_saddle", 50.0, 0.5, 0.1}}, 10.0, 0.005, 45.0},
      {"steer-5.0", "steer torque pulse, 2 N m for 0.1 s, at 5.0 m/s: the damped weave",
       5.0, {{"T_steer", 2.0, 0.5, 0.1}}, 10.0, 0.005, 45.0},
  };
}

template <class Model>
struct ScenarioRun {
  SteadyState start;
  SimulationResult result;
};

// Simulates a scenario from the upright steady state at its speed.
template <class Model>
ScenarioRun<Model> run_scenario(Simulator<Model>& sim, const BicycleScenario& sc) {
  ScenarioRun<Model> out;
  out.start = upright_steady_state(sim.system(), sc.speed);
  std::vector<std::pair<int, InputPulse>> pulses;
  for (const auto& p : sc.pulses) pulses.push_back({ModelInfo<Model>::input(p.input), p});
  sim.system().set_inputs([pulses](double t, const double*, double* in) {
    for (const auto& [i, p] : pulses) in[i] += p.at(t);
  });
  sim.clear_stops();
  const double lim = sc.fall_roll_deg * M_PI / 180.0;
  sim.add_stop({"roll", lim, +1, "the bicycle fell over to the right"});
  sim.add_stop({"roll", -lim, -1, "the bicycle fell over to the left"});
  typename Simulator<Model>::State x0 = out.start.x;
  std::vector<double> edges;
  for (const auto& p : sc.pulses) edges.insert(edges.end(), {p.start, p.start + p.duration});
  out.result = sim.run(x0, 0.0, sc.t_end, sc.dt, edges);
  sim.system().set_inputs(nullptr);
  return out;
}

// Response of x' = A x + B w to piecewise-constant pulses, exact between samples (the
// zero-order-hold step of linearize.hpp between pulse edges).
inline Eigen::MatrixXd linear_pulse_response(const LinearModel& lm, const std::vector<InputPulse>& pulses,
                                             const std::vector<double>& t) {
  const int n = static_cast<int>(lm.A.rows()), m = static_cast<int>(lm.B.cols());
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(t.size(), n);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd Ad, Bd;
  auto inputs_at = [&](double tt) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(m);
    for (const auto& p : pulses)
      for (int j = 0; j < m; ++j)
        if (lm.inputs[j] == p.input) w[j] += p.at(tt);
    return w;
  };
  // Sub-steps so that pulse edges fall on step boundaries.
  for (std::size_t k = 1; k < t.size(); ++k) {
    std::vector<double> edges{t[k - 1], t[k]};
    for (const auto& p : pulses)
      for (double e : {p.start, p.start + p.duration})
        if (e > t[k - 1] && e < t[k]) edges.push_back(e);
    std::sort(edges.begin(), edges.end());
    for (std::size_t s = 1; s < edges.size(); ++s) {
      const double h = edges[s] - edges[s - 1];
      zoh_discretise(lm.A, lm.B, h, Ad, Bd);
      const Eigen::VectorXd w = inputs_at(0.5 * (edges[s] + edges[s - 1]));
      x = Ad * x + Bd * w;
    }
    X.row(k) = x.transpose();
  }
  return X;
}

}  // namespace bikedyn
