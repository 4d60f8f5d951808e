// bikesim simulate bicycle and bikesim eig: time responses and eigenvalues against speed
// of the Whipple bicycle with tyres, and (eig --model motorcycle) of the motorcycle built on it.
#include "bikedyn/vehicles/bicycle/bicycle_identify.hpp"
#include "bikedyn/vehicles/bicycle/bicycle_modes.hpp"
#include "bikedyn/vehicles/bicycle/bicycle_scenarios.hpp"
#include "bikedyn/vehicles/bicycle/bicycle_turn.hpp"
#include "bicycle_source.hpp"
#include "bikedyn/vehicles/motorcycle/motorcycle_modes.hpp"
#include "turn_output.hpp"
#include "command_registry.hpp"
#include "common.hpp"
#include "validation.hpp"
#include "bikedyn/vehicles/whipple/whipple_commands.hpp"
#include "bikedyn/analysis/speed_sweep.hpp"
#include "bikedyn/io/eigen_plot.hpp"
#include "bikedyn/io/eigen_table.hpp"
#include "bikedyn/io/plot.hpp"

#include "bicycle_relax.hpp"
#include "motorcycle.hpp"
#include "motorcycle_rider.hpp"

#include <chrono>
#include <memory>
#include <type_traits>

namespace bikedyn::cli {

namespace {

using Bike = models::BicycleRelax;
using Moto = models::Motorcycle;
using MotoRider = models::MotorcycleRider;
using BikeSystem = OdeSystem<Bike>;
using BikeSim = Simulator<Bike>;


// ---- simulate bicycle ------------------------------------------------------------------

struct SimulateOptions {
  BicycleSource src;
  std::string preset = "saddle-4.0";
  double speed = -1;
  std::vector<std::string> pulses;
  double t_end = -1;
  std::string out = "out";
  bool plot = true;
};


int run_simulate(const SimulateOptions& o) {
  BicycleScenario sc;
  bool found = false;
  for (const auto& p : bicycle_presets())
    if (p.name == o.preset) {
      sc = p;
      found = true;
    }
  if (!found) throw std::invalid_argument("unknown preset '" + o.preset + "'");
  // Explicit values replace the preset's, and say so (the validators have refused 0,
  // negative and non-finite values already).
  if (o.speed > 0) {
    std::cout << fmt::format("  speed {} m/s (given; the preset's is {} m/s)\n", o.speed, sc.speed);
    sc.speed = o.speed;
  }
  if (o.t_end > 0) {
    std::cout << fmt::format("  end time {} s (given; the preset's is {} s)\n", o.t_end, sc.t_end);
    sc.t_end = o.t_end;
  }
  if (!o.pulses.empty()) {
    std::cout << "  pulses given replace the preset's\n";
    sc.pulses.clear();
    for (const auto& s : o.pulses) sc.pulses.push_back(parse_pulse(s));
  }
  for (const auto& pulse : sc.pulses)
    if (pulse.start >= sc.t_end)
      throw std::invalid_argument(fmt::format("--pulse {}: starts at {} s, at or after the end time {} s", pulse.input,
                                              pulse.start, sc.t_end));
  check_samples(0.0, sc.t_end, sc.dt, BikeSim::kMaxSamples);
  SolverOptions so;
  so.rtol = 1e-8;
  so.atol = 1e-10;
  BikeSim sim(o.src.parameters(), so);
  std::cout << fmt::format("Bicycle with tyres ({}), {} at {} m/s\n", o.src.bicycle_name(), sc.description, sc.speed);
  const auto t0 = std::chrono::steady_clock::now();
  const auto run = run_scenario(sim, sc);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const SimulationResult& r = run.result;
  std::cout << fmt::format("  start: upright steady state, residual {:.2e}, pitch {:.3e} rad\n", run.start.residual,
                           run.start.pitch);
  std::cout << fmt::format("  {}: {}\n", r.ok() ? "stopped" : "FAILED", r.message);
  print_stats(r.stats);
  std::cout << fmt::format("  wall time {:.3f} s for {:.3g} s simulated\n", wall, r.t_stop);

  // Linearised response to the same pulses, and the head-point cueing signals.
  const LinearModel lm = linearize_upright(sim.system(), run.start);
  const Eigen::MatrixXd X = linear_pulse_response(lm, sc.pulses, r.t);
  std::vector<double> lin_roll(r.samples()), lin_steer_rate(r.samples());
  for (std::size_t k = 0; k < r.samples(); ++k) {
    lin_roll[k] = X(k, lm.index("rot_x"));
    lin_steer_rate[k] = X(k, lm.index("delta_rate"));
  }
  std::vector<std::vector<double>> head(12, std::vector<double>(r.samples()));
  {
    std::vector<std::pair<int, InputPulse>> pulses;
    for (const auto& p : sc.pulses) pulses.push_back({ModelInfo<Bike>::input(p.input), p});
    Eigen::Matrix<double, BikeSystem::kN, 1> xd;
    BikeSystem& sys = sim.system();
    Eigen::Matrix<double, 12, 1> h;
    double in[Bike::kNinputs];
    sys.set_inputs([&in](double, const double*, double* w) {
      for (int j = 0; j < Bike::kNinputs; ++j) w[j] = in[j];
    });
    for (std::size_t k = 0; k < r.samples(); ++k) {
      const double* x = &r.x[k * r.n_state];
      for (double& v : in) v = 0;
      for (const auto& [i, p] : pulses) in[i] += p.at(r.t[k]);
      sys.rhs(r.t[k], x, xd.data());
      Bike::head_motion(r.t[k], x, x + Bike::kNq, x + Bike::kNq + Bike::kNu, in, sys.parameters().data(),
                        sys.terms(), xd.data() + Bike::kNq, h.data());
      for (int j = 0; j < 12; ++j) head[j][k] = h[j];
    }
    sys.set_inputs(nullptr);
  }

  const std::string dir = ensure_dir(o.out);
  const std::string base = output_path(dir, "bicycle_" + sc.name, "");
  {
    const char* head_names[12] = {"head_ax", "head_ay", "head_az", "head_fx", "head_fy", "head_fz",
                                  "head_wx", "head_wy", "head_wz", "head_alphax", "head_alphay", "head_alphaz"};
    std::vector<std::pair<std::string, std::vector<double>>> extra;
    for (int j = 0; j < 12; ++j) extra.push_back({head_names[j], head[j]});
    extra.push_back({"linear_roll", lin_roll});
    extra.push_back({"linear_steer_rate", lin_steer_rate});
    write_result_csv(r, base + ".csv", extra);
    std::cout << "  wrote " << base << ".csv (states, outputs, head-point cueing in rear-frame axes, linear model)\n";
  }

  if (o.plot) {
    auto deg = [](std::vector<double> v) {
      for (double& x : v) x *= 180.0 / M_PI;
      return v;
    };
    PlotSpec spec;
    spec.title = fmt::format("Bicycle with tyres: {} (v = {} m/s)", sc.name, sc.speed);
    spec.xlabel = "time [s]";
    spec.ylabel = "roll (lean) angle [deg]";
    spec.y2label = "steer rate [rad/s]";
    spec.zero_line = true;
    // Both axes symmetric about zero, scaled by the nonlinear response (the linearised one
    // may grow without bound where the bicycle is unstable).
    auto peak = [](const std::vector<double>& v) {
      double m = 0;
      for (double x : v) m = std::max(m, std::fabs(x));
      return m > 0 ? 1.3 * m : 1.0;
    };
    const double r1 = peak(deg(output_column(r, "roll"))), r2 = peak(output_column(r, "steer_rate"));
    spec.extra = fmt::format("set yrange [{}:{}]\nset y2range [{}:{}]", -r1, r1, -r2, r2);
    spec.series.push_back({"roll, nonlinear", r.t, deg(output_column(r, "roll")), "lines", 1, "#1f77b4", 2.0});
    spec.series.push_back({"roll, linearised", r.t, deg(lin_roll), "dashed", 1, "#1f77b4", 1.2});
    spec.series.push_back({"steer rate, nonlinear", r.t, output_column(r, "steer_rate"), "lines", 2, "#d62728", 2.0});
    spec.series.push_back({"steer rate, linearised", r.t, lin_steer_rate, "dashed", 2, "#d62728", 1.2});
    write_plot(spec, base + ".png");
  }
  return r.ok() ? 0 : 1;
}

// ---- eig -------------------------------------------------------------------------------

struct EigOptions {
  BicycleSource src;
  double v_min = 0.0, v_max = 10.0, dv = 0.05;
  std::string out = "out";
  bool plot = true, all_modes = false;
  std::string name = "eig_bicycle";
  // tyre, no-slip (whipple_commands.cpp), both in one plot, or motorcycle (the model built on
  // the tyred bicycle, with --machine for its own parameters)
  std::string model = "tyre";
  // Whether the range and name were given: the motorcycle's defaults differ (5 to 70 m/s,
  // eig_motorcycle).
  bool v_min_given = false, v_max_given = false, name_given = false;
};

// What a sweep took and found, printed.
void print_sweep(const std::vector<BicycleEigen>& sweep, double t_sweep, const CharacteristicSpeeds& cs, double t_roots) {
  double max_res = 0, max_coupling = 0;
  for (const auto& e : sweep) {
    max_res = std::max(max_res, e.steady_residual);
    max_coupling = std::max(max_coupling, e.block_coupling);
  }
  std::cout << fmt::format("  {} speeds in {:.3f} s ({:.3f} ms per speed: steady state, exact linearisation, eigenvalues)\n",
                           sweep.size(), t_sweep, 1e3 * t_sweep / std::max<std::size_t>(1, sweep.size()));
  std::cout << fmt::format("  largest steady-state residual {:.2e}; lateral/in-plane coupling {:.1e}\n", max_res, max_coupling);
  std::cout << fmt::format("  weave speed   v_w = {}\n", cs.weave.describe());
  std::cout << fmt::format("  capsize speed v_c = {}   ({} linearisations, {:.3f} s)\n", cs.capsize.describe(),
                           cs.evaluations, t_roots);
  if (cs.self_stable())
    std::cout << fmt::format("  self-stable from {:.3f} to {:.3f} m/s\n", cs.weave.value(), cs.capsize.value());
}

// The benchmark paper's Figure 3 for the bicycle with tyres: its four modes, the no-slip
// bicycle's beside them (--model both), every tyre mode as dots (--all-modes), the benchmark's
// published values for the benchmark bicycle.
EigenvaluePlot eigen_plot(const EigOptions& o, const std::vector<double>& v, const std::vector<BicycleEigen>& sweep,
                          const CharacteristicSpeeds& cs) {
  EigenvaluePlot pl;
  const bool moto = o.model == "motorcycle";
  pl.title = fmt::format("{} ({}{}): v_w = {}, v_c = {}", moto ? "Motorcycle" : "Bicycle with tyres",
                         o.src.bicycle_name(), o.src.machine_file.empty() ? "" : ", " + o.src.machine_file,
                         cs.weave.describe(3), cs.capsize.describe(3));
  pl.curves = bicycle_plot_curves(v, upper_half_plane(bicycle_mode_curves(sweep)), "");
  pl.v_min = o.v_min;
  pl.v_max = o.v_max;
  if (o.model == "both")
    for (const auto& c : no_slip_eigenvalue_curves(o.src.bicycle_file, o.v_min, o.v_max, o.dv, o.src.strict_inertia))
      pl.curves.push_back(c);
  if (o.all_modes) {
    std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> tyre_re, tyre_im;
    for (const auto& e : sweep)
      for (const auto& m : e.modes) {
        if (m.label == "weave" || m.label == "capsize" || m.label == "castering") continue;
        tyre_re[m.label].first.push_back(e.v);
        tyre_re[m.label].second.push_back(m.value.real());
        if (m.value.imag() > 0) {
          tyre_im[m.label].first.push_back(e.v);
          tyre_im[m.label].second.push_back(m.value.imag());
        }
      }
    for (auto& [label, xy] : tyre_re) pl.curves.push_back({label, xy.first, xy.second, false, "", 1.0, true});
    for (auto& [label, xy] : tyre_im)
      pl.curves.push_back({label + ", imaginary", xy.first, xy.second, true, "", 1.0, true});
    pl.autoscale_y = true;
  }
  if (o.src.bicycle_file.empty() && !moto)
    pl.reference = benchmark_reference_curves(BIKEDYN_DATA_DIR "/reference/meijaard2007_eigenvalues.csv");
  if (cs.weave.exists()) pl.marks.push_back({fmt::format("v_w = {:.4f}", cs.weave.value()), cs.weave.value()});
  if (cs.capsize.exists()) pl.marks.push_back({fmt::format("v_c = {:.4f}", cs.capsize.value()), cs.capsize.value()});
  return pl;
}

// Eigenvalues against speed: the sweep (labelled by continuation), the characteristic speeds
// (root finding on the tracked modes), the CSV files, the plot.
template <class Model>
int run_tyred_eig(const EigOptions& o);
template <class Model>
int run_motorcycle_eig(const EigOptions& o);

int run_eig(const EigOptions& given) {
  EigOptions o = given;
  const bool moto = o.model == "motorcycle" || o.model == "motorcycle_rider";
  if (moto) {
    if (o.all_modes)
      throw std::invalid_argument("--all-modes applies to --model tyre and both (the bicycle's plot): the motorcycle's "
                                  "eig_" + o.model + "_all_modes.csv holds every root at every speed");
    if (!o.v_min_given) o.v_min = 5.0;
    if (!o.v_max_given) o.v_max = 70.0;
    if (!o.name_given) o.name = "eig_" + o.model;
  }
  check_speed_sweep(o.v_min, o.v_max, o.dv, 100001);
  // Options of the tyred model only: refused, never ignored, where the no-slip model runs.
  if (!moto && !o.src.machine_file.empty())
    throw std::invalid_argument("--machine applies to --model motorcycle only: the bicycle's parameters come from "
                                "--bicycle, --tyres and --param");
  if (o.model != "tyre" && !moto) {
    if (!o.src.params.empty())
      throw std::invalid_argument("--param applies to the tyred model only (--model tyre): the no-slip model of --model " +
                                  o.model + " reads its bicycle from --bicycle; put the change in a BicycleParameters file");
    if (o.model == "no-slip" && (!o.src.tyre_file.empty() || o.src.stiffness != 1.0))
      throw std::invalid_argument(std::string(o.src.tyre_file.empty() ? "--stiffness" : "--tyres") +
                                  " has no effect on --model no-slip (the bicycle rolls without slip): expected --model "
                                  "tyre or both");
  }
  if (o.model == "no-slip")
    return run_no_slip_eig(
        {o.src.bicycle_file, o.src.strict_inertia, o.v_min, o.v_max, std::min(o.dv, 0.01), o.out, o.name, o.plot});
  if (o.model == "motorcycle_rider") return run_motorcycle_eig<MotoRider>(o);
  return o.model == "motorcycle" ? run_motorcycle_eig<Moto>(o) : run_tyred_eig<Bike>(o);
}

template <class Model>
int run_tyred_eig(const EigOptions& o) {
  OdeSystem<Model> sim(o.src.template parameters<Model>());
  std::cout << fmt::format("Eigenvalues of the {} ({}{}, tyres: {}{}), {} to {} m/s\n",
                           o.model == "motorcycle" ? "motorcycle" : "bicycle with tyres", o.src.bicycle_name(),
                           o.src.machine_file.empty() ? "" : ", " + o.src.machine_file, o.src.tyres().source,
                           o.src.stiffness != 1.0 ? fmt::format(", stiffness x{}", o.src.stiffness) : "", o.v_min,
                           o.v_max);
  const auto t0 = std::chrono::steady_clock::now();
  // Upright steady states need v > 0 (the slip of a wheel at rest is not defined by
  // relaxation alone); the sweep starts at the first positive grid speed.
  const std::vector<double> speeds = speed_grid(o.v_min, o.v_max, o.dv, true);
  const std::vector<BicycleEigen> sweep = bicycle_eigen_sweep(sim, speeds);
  const double t_sweep = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto t1 = std::chrono::steady_clock::now();
  const CharacteristicSpeeds cs = characteristic_speeds(sim, std::max(o.v_min, o.dv), o.v_max, 0.25);
  const double t_roots = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  print_sweep(sweep, t_sweep, cs, t_roots);

  const std::string base = output_path(ensure_dir(o.out), o.name, "");
  write_eigenvalue_csv(base + ".csv", speeds, upper_half_plane(bicycle_mode_curves(sweep)));
  write_all_modes_csv(base + "_all_modes.csv", sweep);
  std::cout << "  wrote " << base << ".csv and " << base << "_all_modes.csv\n";
  if (o.plot) write_plot(eigen_plot(o, speeds, sweep, cs), base + ".png");
  return 0;
}

// The motorcycle's straight running (issue 12, point 3): weave, wobble and capsize followed
// from the seed by continuation in speed, every crossing of their real parts through zero by
// root finding, the CSV files and the motorcycle literature's plots (real part and frequency
// against speed, root locus).
template <class Model>
int run_motorcycle_eig(const EigOptions& o) {
  OdeSystem<Model> sys(o.src.template parameters<Model>());
  constexpr bool rider = std::is_same_v<Model, MotoRider>;
  const std::string machine = o.src.bicycle_name() + (o.src.machine_file.empty() ? "" : ", " + o.src.machine_file);
  std::cout << fmt::format("Eigenvalues of the motorcycle{} ({}, tyres: {}{}), {} to {} m/s\n",
                           rider ? " with a leaning rider" : "", machine,
                           o.src.tyres().source, o.src.stiffness != 1.0 ? fmt::format(", stiffness x{}", o.src.stiffness) : "",
                           o.v_min, o.v_max);
  const std::vector<double> speeds = speed_grid(o.v_min, o.v_max, o.dv, true);
  const auto t0 = std::chrono::steady_clock::now();
  const MotorcycleSweep sw = motorcycle_eigen_sweep(sys, speeds);
  const double t_all = seconds_since(t0);
  double max_res = 0, max_coupling = 0;
  for (const auto& e : sw.points) {
    max_res = std::max(max_res, e.steady_residual);
    max_coupling = std::max(max_coupling, e.block_coupling);
  }
  const auto& seed = sw.seed;
  std::cout << fmt::format("  labels seeded at {} m/s (tyres stiffened x{:g} to name weave, capsize, castering); "
                           "wobble {:.3f}{:+.3f}i 1/s, share of steer and front-tyre slip {:.2f} (next tyre "
                           "oscillation {:.2f})\n",
                           seed.modes.speed, seed.modes.stiffness, seed.modes.spectrum.values[kWobbleMode].real(),
                           seed.modes.spectrum.values[kWobbleMode].imag(), seed.wobble_share, seed.next_share);
  std::cout << fmt::format("  {} speeds, {} linearisations in {:.3f} s ({:.3f} ms per speed, seed and crossings "
                           "included); {} continuation steps halved, {} left unclear\n",
                           speeds.size(), sw.stats.evaluations + sw.crossing_evaluations, t_all,
                           1e3 * t_all / static_cast<double>(speeds.size()), sw.stats.refinements, sw.stats.unresolved);
  std::cout << fmt::format("  largest steady-state residual {:.2e}; lateral/in-plane coupling {:.1e}\n", max_res,
                           max_coupling);
  if constexpr (rider) {
    // The rider's lean mode, labelled at the seed (stiffened with the tyres) and continued.
    int lean = -1;
    for (std::size_t k = 0; k < sw.seed.modes.labels.size(); ++k)
      if (sw.seed.modes.labels[k] == "rider lean" && (lean < 0 || sw.spectra.front().values[static_cast<int>(k)].imag() > 0))
        lean = static_cast<int>(k);
    if (lean < 0) throw std::logic_error("motorcycle_rider: no mode is labelled the rider lean");
    std::cout << "  rider lean mode (by continuation from the seed):";
    for (std::size_t i : {std::size_t{0}, sw.spectra.size() / 2, sw.spectra.size() - 1}) {
      const auto z = sw.spectra[i].values[lean];
      std::cout << fmt::format("  {:g} m/s {:.3f}{:+.3f}i", sw.speeds[i], z.real(), std::fabs(z.imag()));
    }
    std::cout << " 1/s\n";
  }
  std::cout << "  crossings of the real part through zero (Brent's method on the tracked mode):\n";
  for (const auto& m : stability_modes()) {
    bool any = false;
    for (const auto& c : sw.crossings) {
      if (c.mode != m.name) continue;
      any = true;
      std::cout << fmt::format("    {:<8} v = {:.6f} m/s  becomes {:<8} (root {:.4f}{:+.4f}i 1/s, {:.3f} Hz)\n", c.mode,
                               c.v, c.direction > 0 ? "unstable" : "stable", c.root.real(), c.root.imag(),
                               c.root.imag() / (2 * M_PI));
    }
    if (!any) {
      const double r = mode_real_part(sw.spectra.front(), m);
      std::cout << fmt::format("    {:<8} no crossing in [{}, {}] m/s: {} throughout\n", m.name, speeds.front(),
                               speeds.back(), r > 0 ? "unstable" : "stable");
    }
  }

  const std::string base = output_path(ensure_dir(o.out), o.name, "");
  write_eigenvalue_csv(base + ".csv", speeds, motorcycle_mode_curves(sw));
  write_all_modes_csv(base + "_all_modes.csv", sw.points);
  write_crossings_csv(base + "_crossings.csv", sw);
  std::cout << "  wrote " << base << ".csv (weave, wobble, capsize, castering), " << base << "_all_modes.csv, " << base
            << "_crossings.csv\n";
  if (o.plot) {
    ModeTracePlot pl;
    pl.v_min = speeds.front();
    pl.v_max = speeds.back();
    const struct {
      const char* name;
      int first, count;
      const char* color;
    } traces[] = {{"weave", kWeaveMode, 2, "#1f77b4"}, {"wobble", kWobbleMode, 2, "#ff7f0e"},
                  {"capsize", kCapsizeMode, 1, "#d62728"}};
    for (const auto& t : traces) {
      ModeTrace m{t.name, t.color, speeds, {}, {}};
      for (const auto& s : sw.spectra) {
        std::complex<double> a = s.values[t.first], b = t.count > 1 ? s.values[t.first + 1] : a;
        if (a.imag() < 0) std::swap(a, b);
        m.first.push_back(a);
        if (t.count > 1) m.second.push_back(b);
      }
      pl.modes.push_back(m);
    }
    for (const auto& c : sw.crossings)
      pl.marks.push_back({fmt::format("{} {} {:.2f}", c.mode, c.direction > 0 ? "unstable" : "stable", c.v), c.v});
    const std::string what = fmt::format("Motorcycle{} ({})", rider ? " with a leaning rider" : "", machine);
    std::string why;
    pl.title = what + ": real parts of weave, wobble, capsize";
    report_plot(plot_real_parts(pl, base + ".png", &why), base + ".png", why);
    pl.title = what + ": frequencies of weave and wobble";
    report_plot(plot_frequencies(pl, base + "_frequency.png", &why), base + "_frequency.png", why);
    pl.title = what + ": root locus, speed " + fmt::format("{:g} to {:g} m/s", speeds.front(), speeds.back());
    report_plot(plot_root_locus(pl, base + "_locus.png", &why), base + "_locus.png", why);
  }
  return 0;
}

// ---- steady ----------------------------------------------------------------------------

struct SteadyOptions {
  BicycleSource src;
  double speed = 5.0;
};

int run_steady(const SteadyOptions& o) {
  BikeSystem sys(o.src.parameters());
  const SteadyState s = upright_steady_state(sys, o.speed);
  std::cout << fmt::format("Upright straight running of the bicycle with tyres ({}) at {} m/s\n", o.src.bicycle_name(),
                           o.speed);
  std::cout << fmt::format("  Gauss-Newton on the generated kernels: {} iterations, residual max|x'| = {:.3e} "
                           "(round-off floor {:.3e})\n",
                           s.iterations, s.residual, s.floor);
  Eigen::Matrix<double, Bike::kNoutputs, 1> y;
  sys.outputs(0, s.x.data(), y.data());
  std::cout << fmt::format("  pitch {:.6e} rad (nose up), loads rear {:.3f} N, front {:.3f} N\n", s.pitch,
                           y[Bike::Out::FzR], y[Bike::Out::FzF]);
  std::cout << "  state (x = [q, u, z], the initial state for the generated kernels):\n";
  const auto names = ModelInfo<Bike>::state_names();
  for (int i = 0; i < BikeSystem::kN; ++i) {
    const char* unit = i < Bike::kNq ? Bike::q_units()[i]
                       : i < Bike::kNq + Bike::kNu ? Bike::u_units()[i - Bike::kNq]
                                                   : Bike::z_units()[i - Bike::kNq - Bike::kNu];
    std::cout << fmt::format("    {:<12} {:>24.17g} {}\n", names[i], s.x[i], unit);
  }
  return 0;
}

// ---- turn bicycle ----------------------------------------------------------------------

struct TurnCommand {
  BicycleSource src;
  TurnOptions turn;
};

const std::vector<std::pair<std::string, std::string>>& tyre_turn_outputs() {
  static const std::vector<std::pair<std::string, std::string>> o{
      {"alphaR", "deg"}, {"alphaF", "deg"}, {"kappaR", "-"}, {"kappaF", "-"},   {"FzR", "N"},
      {"FzF", "N"},      {"FyR", "N"},      {"FyF", "N"},    {"camberR", "deg"}, {"camberF", "deg"}};
  return o;
}

// Bike: the tyred bicycle (turn bicycle); Moto: the motorcycle (turn motorcycle, --machine).
template <class Model>
int run_turn_bicycle(const TurnCommand& o) {
  constexpr bool moto = std::is_same_v<Model, Moto>;
  const char* what = moto ? "motorcycle" : "bicycle with tyres";
  if (!moto && !o.src.machine_file.empty())
    throw std::invalid_argument("--machine applies to turn motorcycle only: the bicycle's parameters come from "
                                "--bicycle, --tyres and --param");
  const TurnSpec spec = o.turn.spec();
  const std::vector<double> grid = o.turn.grid();
  OdeSystem<Model> sys(o.src.template parameters<Model>());
  std::cout << fmt::format("Steady turn of the {} ({}{}, tyres: {}{})\n", what, o.src.bicycle_name(),
                           o.src.machine_file.empty() ? "" : ", " + o.src.machine_file, o.src.tyres().source,
                           o.src.stiffness != 1.0 ? fmt::format(", stiffness x{}", o.src.stiffness) : "");
  auto t0 = std::chrono::steady_clock::now();
  SteadyTurnSolver<Model> solver = bicycle_turn_solver(sys, spec.speed);
  const double t_setup = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const SteadyTurn t = solver.solve(spec);
  const double t_turn = seconds_since(t0);
  print_turn(t, tyre_turn_outputs());
  const LinearModel lm = solver.linearization(t, bicycle_ignorable());
  Eigen::EigenSolver<Eigen::MatrixXd> es(lm.A);
  std::vector<std::complex<double>> ev(es.eigenvalues().begin(), es.eigenvalues().end());
  std::sort(ev.begin(), ev.end(), [](auto a, auto b) { return a.real() > b.real(); });
  std::cout << "  eigenvalues in the turn (co-rotating linearisation, unlabelled; the sweep labels them), 1/s:\n   ";
  for (const auto& z : ev) std::cout << fmt::format(" {:.4f}{:+.4f}i", z.real(), z.imag());
  std::cout << fmt::format("\n  time: {:.3f} ms for the turn (continuation in lean from upright), {:.3f} ms for the "
                           "upright start\n", 1e3 * t_turn, 1e3 * t_setup);
  if (o.turn.sweep == "none") return 0;
  const bool lean = o.turn.sweep == "lean";
  t0 = std::chrono::steady_clock::now();
  const TurnSweep sw = bicycle_turn_sweep(sys, lean ? TurnSweepParameter::kLean : TurnSweepParameter::kSpeed,
                                          lean ? t.speed : t.lean, grid, sweep_progress(o.turn.sweep, grid.size()));
  const double t_sweep = seconds_since(t0);
  TurnSweepResult r{o.turn.sweep, grid, {}, {}, sw.labels};
  double worst = 0;
  for (const auto& p : sw.points) {
    r.turns.push_back(p.turn);
    r.spectra.push_back(p.spectrum);
    worst = std::max(worst, p.turn.relative_residual);
  }
  std::cout << fmt::format("  sweep over {} {} points: {} turns solved, {} spectra, {:.3f} s ({:.3f} ms a point, the mode "
                           "labels' seed included); largest relative residual {:.2e}\n",
                           grid.size(), o.turn.sweep, sw.turns_solved, sw.stats.evaluations, t_sweep,
                           1e3 * t_sweep / grid.size(), worst);
  write_turn_sweep(r, tyre_turn_outputs(), o.turn.out, o.turn.base_name(moto ? "motorcycle" : "bicycle"), o.turn.plot,
                   lean ? fmt::format("{} at {:.3g} m/s", moto ? "Motorcycle" : "Bicycle with tyres", t.speed)
                        : fmt::format("{} at lean {:.3g} deg", moto ? "Motorcycle" : "Bicycle with tyres",
                                      t.lean * 180 / M_PI));
  return 0;
}

// ---- identify --------------------------------------------------------------------------

struct IdentifyCommand {
  BicycleSource src;
  IdentifyOptions id;
  double v_min = 1.0, v_max = 10.0, dv = 1.0;
  std::string out = "out";
  bool plot = true;
};

int run_identify(const IdentifyCommand& o) {
  check_speed_sweep(o.v_min, o.v_max, o.dv, 1000);
  if (!(o.id.t_end > 0.6 + o.id.settle + 1.0))
    throw std::invalid_argument(fmt::format("identify: --t-end {} s leaves no window to fit after the pulse (0.5-0.6 s) "
                                            "and --settle {} s; expected --t-end > {} s",
                                            o.id.t_end, o.id.settle, 1.6 + o.id.settle));
  BikeSim sim(o.src.parameters());
  std::cout << fmt::format(
      "Eigenvalues identified from time responses by fitting eq. (19), bicycle with tyres ({})\n"
      "  saddle pulse {} N for 0.1 s; roll fitted from {} s after the pulse to {} s or |roll| = {} rad\n",
      o.src.bicycle_name(), o.id.pulse, o.id.settle, o.id.t_end, o.id.max_roll);
  std::cout << fmt::format("  {:>5} {:>24} {:>24} {:>12} {:>12} {:>9}\n", "v", "weave identified", "weave linearised",
                           "capsize id.", "capsize lin.", "rms/sig");
  std::vector<double> v, wr, wi, cv, cr, lv, lwr, lwi, lc;
  for (double s = o.v_min; s <= o.v_max + 1e-9; s += o.dv) {
    const IdentifiedModes id = identify_from_pulse(sim, s, o.id);
    const BicycleEigen e = bicycle_eigen(sim.system(), s);
    if (!id.fit.ok) {
      std::cout << fmt::format("  {:5.2f} not identified: {}\n", s, id.fit.message);
      continue;
    }
    std::cout << fmt::format("  {:5.2f} {:>11.6f} {:+11.6f}i {:>11.6f} {:+11.6f}i {:>12} {:>12.6f} {:9.1e}\n", s,
                             id.weave.real(), id.weave.imag(), e.weave[0].real(), std::fabs(e.weave[0].imag()),
                             id.capsize_identified ? fmt::format("{:.6f}", id.capsize) : std::string("(decayed)"),
                             e.capsize.real(), id.fit.rms_residual / id.fit.rms_signal);
    v.push_back(s);
    wr.push_back(id.weave.real());
    wi.push_back(id.weave.imag());
    if (id.capsize_identified) {
      cv.push_back(s);
      cr.push_back(id.capsize);
    }
  }
  for (double s = std::max(o.v_min, 0.1); s <= o.v_max + 1e-9; s += 0.05) {
    const BicycleEigen e = bicycle_eigen(sim.system(), s);
    lv.push_back(s);
    lwr.push_back(e.weave_real());
    lwi.push_back(std::fabs(e.weave[0].imag()));
    lc.push_back(e.capsize.real());
  }
  const std::string dir = ensure_dir(o.out);
  const std::string base = output_path(dir, "identify_bicycle", "");
  std::vector<double> crr(v.size(), std::nan(""));
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = 0; j < cv.size(); ++j)
      if (cv[j] == v[i]) crr[i] = cr[j];
  write_csv(base + ".csv", {"v", "weave_real", "weave_imag", "capsize"}, {v, wr, wi, crr});
  std::cout << "  wrote " << base << ".csv\n";
  if (o.plot) {
    PlotSpec spec;
    spec.title = "Identified (circles) and linearised (lines) eigenvalues, bicycle with tyres";
    spec.xlabel = "forward speed v [m/s]";
    spec.ylabel = "eigenvalue [1/s]";
    spec.zero_line = true;
    spec.extra = "set yrange [-10:12]";
    spec.series.push_back({"weave, linearised", lv, lwr, "lines", 1, "#1f77b4", 2.0});
    spec.series.push_back({"weave imaginary, linearised", lv, lwi, "dashed", 1, "#1f77b4", 2.0});
    spec.series.push_back({"capsize, linearised", lv, lc, "lines", 1, "#d62728", 2.0});
    spec.series.push_back({"weave, identified", v, wr, "circles", 1, "black", 1.0});
    spec.series.push_back({"weave imaginary, identified", v, wi, "circles", 1, "#555555", 1.0});
    spec.series.push_back({"capsize, identified", cv, cr, "circles", 1, "#8b0000", 1.0});
    write_plot(spec, base + ".png");
  }
  return 0;
}

void add_bicycle_commands(CommandContext& ctx) {
  {
    auto o = std::make_shared<TurnCommand>();
    CLI::App* c = ctx.turn.add_subcommand(
        "bicycle",
        "Steady turns of the bicycle with tyres: the relative equilibrium at a speed and lean (or radius, or hands-free), "
        "with steer and drive torque, slip angles and loads, and its eigenvalues; a sweep over lean (or speed) with "
        "the modes followed from upright, as CSV and PNGs.");
    o->src.add_options(c);
    o->turn.add_options(c);
    ctx.add(c, [o]() { return run_turn_bicycle<Bike>(*o); });
  }
  {
    auto o = std::make_shared<TurnCommand>();
    CLI::App* c = ctx.turn.add_subcommand(
        "motorcycle",
        "Steady turns of the motorcycle model (the tyred bicycle on toroidal tyres with trail, damper and air; its own "
        "parameters from --machine): as turn bicycle, the lean including the crown radius's share.");
    o->src.add_options(c);
    o->turn.add_options(c);
    ctx.add(c, [o]() { return run_turn_bicycle<Moto>(*o); });
  }
  CLI::App& app = ctx.app;
  CLI::App& simulate = ctx.simulate;
  {
    auto o = std::make_shared<SimulateOptions>();
    std::string presets;
    for (const auto& p : bicycle_presets()) presets += "\n    " + p.name + ": " + p.description;
    CLI::App* c = simulate.add_subcommand(
        "bicycle", "The Whipple bicycle with tyres from upright straight running, disturbed by input pulses. "
                   "Writes CSV and a PNG of roll and steer rate (nonlinear and linearised). Presets:" + presets);
    o->src.add_options(c);
    std::vector<std::string> names;
    for (const auto& p : bicycle_presets()) names.push_back(p.name);
    c->add_option("--preset", o->preset, "scenario")->check(CLI::IsMember(names))->capture_default_str();
    add_number(c, "--speed", o->speed, kBicycleSpeed, "forward speed (replaces the preset's)");
    add_repeatable(c, "--pulse", o->pulses,
                  "input pulse input:amplitude:start:duration, inputs T_steer [N m], F_saddle [N], T_drive [N m] "
                  "(replaces the preset's; repeatable)");
    add_number(c, "--t-end", o->t_end, kEndTime, "end time (replaces the preset's)");
    add_output_folder(c, "-o,--out", o->out, "output folder")->capture_default_str();
    c->add_flag("!--no-plot", o->plot, "skip the PNG");
    ctx.add(c, [o]() { return run_simulate(*o); });
  }
  {
    auto o = std::make_shared<IdentifyCommand>();
    CLI::App* c = app.add_subcommand(
        "identify", "Eigenvalues of the bicycle with tyres identified from simulated saddle-pulse responses by "
                    "fitting exponentials (eq. 19 of the wheel paper), beside the exact linearisation's.");
    o->src.add_options(c);
    // Identification needs a moving bicycle (no steady state at rest) and a pulse that moves it.
    add_number(c, "--v-min", o->v_min, kBicycleSpeed, "lowest speed")->capture_default_str();
    add_number(c, "--v-max", o->v_max, kBicycleSpeed, "highest speed")->capture_default_str();
    add_number(c, "--dv", o->dv, kSpeedStep, "speed step")->capture_default_str();
    add_number(c, "--pulse", o->id.pulse, {1e-3, 1e3, "N"}, "saddle force of the 0.1 s pulse")->capture_default_str();
    add_number(c, "--settle", o->id.settle, {0.0, 100.0, "s"}, "start of the fitted window after the pulse")
        ->capture_default_str();
    add_number(c, "--t-end", o->id.t_end, {1.0, 600.0, "s"}, "end of the simulation")->capture_default_str();
    add_number(c, "--max-roll", o->id.max_roll, {0.0, 1.0, "rad", true}, "end the window where |roll| exceeds this")
        ->capture_default_str();
    add_output_folder(c, "-o,--out", o->out, "output folder")->capture_default_str();
    c->add_flag("!--no-plot", o->plot, "skip the PNG");
    ctx.add(c, [o]() { return run_identify(*o); });
  }
  {
    auto o = std::make_shared<SteadyOptions>();
    CLI::App* c = app.add_subcommand(
        "steady", "Upright straight running of the bicycle with tyres at a speed: the steady state solved on the "
                  "generated kernels, with its residual, loads and full state vector.");
    o->src.add_options(c);
    add_number(c, "--speed", o->speed, kBicycleSpeed, "forward speed")->capture_default_str();
    ctx.add(c, [o]() { return run_steady(*o); });
  }
  {
    auto o = std::make_shared<EigOptions>();
    CLI::App* c = app.add_subcommand(
        "eig", "Eigenvalues against forward speed of the bicycle with tyres, labelled by mode, with the weave and "
               "capsize speeds located by root finding. Writes CSV and a PNG in the style of the benchmark paper.");
    o->src.add_options(c);
    add_number(c, "--v-min", o->v_min, {0.0, 100.0, "m/s", false, true}, "lowest speed (--model motorcycle: 5)")
        ->capture_default_str();
    add_number(c, "--v-max", o->v_max, kBicycleSpeed, "highest speed (--model motorcycle: 70)")->capture_default_str();
    add_number(c, "--dv", o->dv, kSpeedStep, "speed step")->capture_default_str();
    add_output_name(c, "--name", o->name,
                    "base name of the output files (a plain file name inside the output folder; --model motorcycle: "
                    "eig_motorcycle)")
        ->capture_default_str();
    add_output_folder(c, "-o,--out", o->out, "output folder")->capture_default_str();
    c->add_flag("--all-modes", o->all_modes, "plot the tyres' modes too (wide vertical range)");
    c->add_option("--model", o->model,
                  "tyre: the bicycle with tyres; no-slip: the Whipple bicycle rolling without slip (benchmark "
                  "form); both: the two in one plot; motorcycle: the motorcycle model (toroidal tyres with trail, "
                  "steering damper, air), its own parameters from --machine: weave, wobble and capsize followed "
                  "in speed, every stability crossing, PNGs of real part and frequency against speed and the root "
                  "locus; motorcycle_rider: the same with the rider's upper body leaning on a spring and damper "
                  "(its rider lean mode too)")
        ->check(CLI::IsMember({"tyre", "no-slip", "both", "motorcycle", "motorcycle_rider"}))
        ->capture_default_str();
    c->add_flag("!--no-plot", o->plot, "skip the PNG");
    ctx.add(c, [o, c]() {
      o->v_min_given = c->count("--v-min") > 0;
      o->v_max_given = c->count("--v-max") > 0;
      o->name_given = c->count("--name") > 0;
      return run_eig(*o);
    });
  }
}

}  // namespace

BIKESIM_COMMANDS(bicycle, add_bicycle_commands);

}  // namespace bikedyn::cli
