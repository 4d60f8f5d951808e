// The wheel paper's validation route for the tyred bicycle: disturb upright running with
// a small saddle-force pulse, select a window of the roll response after the fast tyre
// modes have died out, and fit eq. (19) with a weave pair and a capsize rate.
#pragma once

#include "bikedyn/vehicles/bicycle/bicycle_modes.hpp"
#include "bikedyn/vehicles/bicycle/bicycle_scenarios.hpp"
#include "bikedyn/analysis/identify.hpp"

#include <string>
#include <vector>

namespace bikedyn {

struct IdentifyOptions {
  double pulse = 1.0;          // saddle force [N] for 0.1 s at t = 0.5 s
  double settle = 1.0;         // window starts this long after the pulse [s]
  double t_end = 8.0;          // and ends here [s]
  double max_roll = 0.02;      // or where |roll| first exceeds this [rad] (linear range)
  double dt = 0.01;            // sampling [s]
};

struct IdentifiedModes {
  double v = 0;
  ExponentialFit fit;
  std::complex<double> weave;  // identified sigma + i omega
  double capsize = 0;          // identified rate
  // A capsize root that decays within a fraction of the window has gone before the data
  // and is not determined by it: identified only if |rate| * window length < 8.
  bool capsize_identified = false;
  double window_start = 0, window_end = 0;
  std::size_t samples = 0;
};

template <class Model>
IdentifiedModes identify_from_pulse(Simulator<Model>& sim, double v, const IdentifyOptions& o = {}) {
  BicycleScenario sc;
  sc.name = "identify";
  sc.speed = v;
  sc.pulses = {{"F_saddle", o.pulse, 0.5, 0.1}};
  sc.t_end = o.t_end;
  sc.dt = o.dt;
  const auto run = run_scenario(sim, sc);
  const SimulationResult& r = run.result;
  constexpr int iroll = Model::Out::roll, irate = Model::Out::steer_rate;
  IdentifiedModes out;
  out.v = v;
  std::vector<double> t, roll, rate;
  const double start = 0.6 + o.settle;
  for (std::size_t k = 0; k < r.samples(); ++k) {
    if (r.t[k] < start) continue;
    if (std::fabs(r.output(k, iroll)) > o.max_roll) break;
    t.push_back(r.t[k]);
    roll.push_back(r.output(k, iroll));
    rate.push_back(r.output(k, irate));
  }
  out.samples = t.size();
  if (t.size() < 20) {
    out.fit.message = "fewer than 20 samples in the linear range after the pulse";
    return out;
  }
  out.window_start = t.front();
  out.window_end = t.back();
  // The steer rate carries the weave with little of the slow capsize drift.
  const auto [s0, w0] = oscillation_guess(t, rate);
  out.fit = fit_exponentials(t, roll, {1, 1, true}, {-0.1, s0, w0});
  if (out.fit.ok) {
    out.weave = out.fit.pairs[0];
    out.capsize = out.fit.real_rates[0];
    out.capsize_identified = std::fabs(out.capsize) * (out.window_end - out.window_start) < 8.0;
  }
  return out;
}

}  // namespace bikedyn
