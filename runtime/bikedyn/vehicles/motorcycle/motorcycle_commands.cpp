// bikesim simulate motorcycle: time responses of the motorcycle model (issue 12, point 5): a
// steer-torque pulse, a lane change with a rider steering by torque, and braking in a turn,
// as CSV and PNGs, a fall, a lifted wheel or the end of braking stopping the run cleanly.
#include "bikedyn/vehicles/motorcycle/motorcycle_scenarios.hpp"
#include "bikedyn/core/head_cues.hpp"
#include "bicycle_source.hpp"
#include "command_registry.hpp"
#include "common.hpp"
#include "validation.hpp"

#include "motorcycle.hpp"

#include <fmt/format.h>

#include <chrono>
#include <memory>

namespace bikedyn::cli {

namespace {

using Moto = models::Motorcycle;
using MotoSim = Simulator<Moto>;

struct MotorcycleSimulateOptions {
  BicycleSource src;
  std::string preset = "lane-change-20";
  double speed = -1, t_end = -1, lane_width = 0, lane_duration = -1, preview = -1, lean_deg = 0, deceleration = -1;
  std::vector<std::string> pulses;
  std::string out = "out";
  bool plot = true;
};

std::vector<double> degrees(std::vector<double> v) {
  for (double& x : v) x *= 180.0 / M_PI;
  return v;
}

// The largest |value| of a series (non-finite values left out).
double largest(const std::vector<double>& v) {
  double m = 0;
  for (double x : v)
    if (std::isfinite(x)) m = std::max(m, std::fabs(x));
  return m;
}

// A symmetric plot range a quarter beyond the series' largest value.
double plot_range(const std::vector<double>& v) {
  const double m = largest(v);
  return m > 0 ? 1.25 * m : 1.0;
}

int run_simulate_motorcycle(const MotorcycleSimulateOptions& o) {
  MotorcycleScenario sc;
  bool found = false;
  for (const auto& p : motorcycle_presets())
    if (p.name == o.preset) sc = p, found = true;
  if (!found) throw std::invalid_argument("unknown preset '" + o.preset + "'");
  // Explicit values replace the preset's and say so (the validators have refused bad numbers).
  auto replace = [](const char* what, double given, double& field, const char* unit) {
    std::cout << fmt::format("  {} {} {} (given; the preset's is {} {})\n", what, given, unit, field, unit);
    field = given;
  };
  if (o.speed > 0) replace("speed", o.speed, sc.speed, "m/s");
  if (o.t_end > 0) replace("end time", o.t_end, sc.t_end, "s");
  if (o.lane_width != 0 || o.lane_duration > 0 || o.preview >= 0) {
    if (sc.kind != ScenarioKind::kLaneChange)
      throw std::invalid_argument("--lane-width, --lane-time and --preview apply to the lane-change presets only");
    if (o.preview >= 0) replace("preview", o.preview, sc.rider.preview, "s");
    if (o.lane_width != 0) replace("lane width", o.lane_width, sc.lane.width, "m");
    if (o.lane_duration > 0) replace("lane-change time", o.lane_duration, sc.lane.duration, "s");
  }
  if (o.lean_deg != 0 || o.deceleration > 0) {
    if (sc.kind != ScenarioKind::kBrakeInTurn)
      throw std::invalid_argument("--lean and --deceleration apply to the brake-in-turn preset only");
    if (o.lean_deg != 0) {
      double deg = sc.brake.lean * 180 / M_PI;
      replace("lean", o.lean_deg, deg, "deg");
      sc.brake.lean = deg * M_PI / 180;
    }
    if (o.deceleration > 0) replace("deceleration", o.deceleration, sc.brake.deceleration, "m/s^2");
  }
  if (!o.pulses.empty()) {
    if (sc.kind != ScenarioKind::kPulse) throw std::invalid_argument("--pulse applies to the steer-* presets only");
    std::cout << "  pulses given replace the preset's\n";
    sc.pulses.clear();
    for (const auto& s : o.pulses) sc.pulses.push_back(parse_pulse<Moto>(s));
  }
  for (const auto& pulse : sc.pulses)
    if (pulse.start >= sc.t_end)
      throw std::invalid_argument(fmt::format("--pulse {}: starts at {} s, at or after the end time {} s", pulse.input,
                                              pulse.start, sc.t_end));
  if (sc.kind == ScenarioKind::kLaneChange && sc.lane.start + sc.lane.duration >= sc.t_end)
    throw std::invalid_argument(fmt::format("the lane change ends at {} s, at or after the end time {} s; expected a "
                                            "longer --t-end",
                                            sc.lane.start + sc.lane.duration, sc.t_end));
  check_samples(0.0, sc.t_end, sc.dt, MotoSim::kMaxSamples);
  SolverOptions so;
  so.rtol = 1e-8;
  so.atol = 1e-10;
  MotoSim sim(o.src.parameters<Moto>(), so);
  std::cout << fmt::format("Motorcycle ({}{}, tyres: {}): {}\n", o.src.bicycle_name(),
                           o.src.machine_file.empty() ? "" : ", " + o.src.machine_file, o.src.tyres().source,
                           sc.description);
  if (sc.kind == ScenarioKind::kLaneChange)
    std::cout << fmt::format("  path: {} m over {} s from t = {} s, peak lateral acceleration {:.2f} m/s^2 ({:.1f} deg "
                             "of lean on a knife edge)\n",
                             sc.lane.width, sc.lane.duration, sc.lane.start, sc.lane.peak_lateral_acceleration(),
                             std::atan(sc.lane.peak_lateral_acceleration() / 9.81) * 180 / M_PI);
  const auto t0 = std::chrono::steady_clock::now();
  const auto run = run_motorcycle_scenario(sim, sc);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const SimulationResult& r = run.result;
  std::cout << "  start: " << run.start_description << "\n";
  if (run.rider) {
    const auto& rd = *run.rider;
    double slowest = -1e300;
    for (const auto& e : rd.closed_loop) slowest = std::max(slowest, e.real());
    std::cout << fmt::format("  rider: LQ state feedback on {} lateral coordinates (design step {} s, {} doubling "
                             "steps, Riccati residual {:.1e}); closed loop slowest real part {:.3f} 1/s; gains on y "
                             "{:.2f} N m/m, heading {:.2f} N m/rad, roll {:.2f} N m/rad\n",
                             rd.n, rd.design.h, rd.design.iterations, rd.design.riccati_residual, slowest,
                             rd.gain[rd.i_y], rd.gain[rd.i_heading],
                             rd.gain[std::find(rd.names.begin(), rd.names.end(), "rot_x") - rd.names.begin()]);
  }
  std::cout << fmt::format("  {}: {}\n", r.ok() ? "stopped" : "FAILED", r.message);
  {
    const std::vector<double> roll = output_column(r, "roll");
    const std::vector<double>& Tst = run.inputs[ModelInfo<Moto>::input("T_steer")];
    std::cout << fmt::format("  peak roll {:.2f} deg, peak steer torque {:.2f} N m", largest(roll) * 180 / M_PI,
                             largest(Tst));
    if (!run.path.empty()) {
      const int iy = ModelInfo<Moto>::state("y");
      double worst = 0;
      for (std::size_t k = 0; k < r.samples(); ++k) worst = std::max(worst, std::fabs(r.state(k, iy) - run.path[k]));
      std::cout << fmt::format(", largest path error {:.3f} m, at the end {:.3f} m", worst,
                               r.state(r.samples() - 1, iy) - run.path.back());
    }
    std::cout << "\n";
  }
  print_stats(r.stats);
  std::cout << fmt::format("  wall time {:.3f} s for {:.3g} s simulated\n", wall, r.t_stop);

  // Columns beside the states and outputs: inputs, the head's cueing signals, path and rider.
  std::vector<std::pair<std::string, std::vector<double>>> extra;
  for (int j = 0; j < Moto::kNinputs; ++j) extra.push_back({std::string("input_") + Moto::inputs_names()[j], run.inputs[j]});
  {
    // The rider-head cueing signals (core/head_cues.hpp) with the inputs the machine got.
    constexpr int kNc = MOTORCYCLE_HEAD_CUE_COUNT_;
    std::vector<std::vector<double>> cues(kNc, std::vector<double>(r.samples()));
    OdeSystem<Moto>& sys = sim.system();
    double in[Moto::kNinputs];
    sys.set_inputs([&in](double, const double*, double* w) {
      for (int j = 0; j < Moto::kNinputs; ++j) w[j] = in[j];
    });
    double c[kNc];
    for (std::size_t k = 0; k < r.samples(); ++k) {
      for (int j = 0; j < Moto::kNinputs; ++j) in[j] = run.inputs[j][k];
      if (head_cues(sys, r.t[k], &r.x[k * r.n_state], c) != 0)
        throw std::runtime_error(fmt::format("head cues at t = {} s failed: {}", r.t[k], sys.last_error()));
      for (int j = 0; j < kNc; ++j) cues[j][k] = c[j];
    }
    sys.set_inputs(nullptr);
    for (int j = 0; j < kNc; ++j) extra.push_back({std::string("head_") + Moto::head_cues_names()[j], cues[j]});
  }
  if (!run.path.empty()) extra.push_back({"path_y", run.path});
  if (!run.commanded.empty()) extra.push_back({"rider_command", run.commanded});

  // The linearised model's response to a pulse, for comparison.
  std::vector<double> lin_roll;
  if (sc.kind == ScenarioKind::kPulse) {
    const LinearModel lm = linearize_run_start(sim.system(), run);
    const Eigen::MatrixXd X = linear_pulse_response(lm, sc.pulses, r.t);
    lin_roll.resize(r.samples());
    for (std::size_t k = 0; k < r.samples(); ++k) lin_roll[k] = X(k, lm.index("rot_x"));
    extra.push_back({"linear_roll", lin_roll});
  }

  const std::string dir = ensure_dir(o.out);
  const std::string base = output_path(dir, "motorcycle_" + sc.name, "");
  write_result_csv(r, base + ".csv", extra);
  std::cout << "  wrote " << base << ".csv (states, outputs, inputs, head-point cueing in rear-frame axes"
            << (run.path.empty() ? "" : ", path, rider command") << (lin_roll.empty() ? "" : ", linear model") << ")\n";

  if (o.plot) {
    const std::vector<double> roll = degrees(output_column(r, "roll")), steer = degrees(output_column(r, "steer"));
    const std::vector<double>& Tst = run.inputs[ModelInfo<Moto>::input("T_steer")];
    PlotSpec spec;
    spec.title = fmt::format("Motorcycle: {} (v = {} m/s){}", sc.name, sc.speed, r.stop == StopKind::kCondition
                                                                                      ? ": " + r.message
                                                                                      : std::string());
    spec.xlabel = "time [s]";
    spec.ylabel = "roll and steer angle [deg] (positive right)";
    spec.y2label = "steer torque [N m]";
    spec.zero_line = true;
    const double a1 = std::max(plot_range(roll), plot_range(steer)), a2 = plot_range(Tst);
    spec.extra = fmt::format("set yrange [{}:{}]\nset y2range [{}:{}]", -a1, a1, -a2, a2);
    spec.series.push_back({"roll", r.t, roll, "lines", 1, "#1f77b4", 2.0});
    if (!lin_roll.empty()) {
      // The linearised model's roll is the small rotation rot_x about the forward axis: positive right too.
      spec.series.push_back({"roll, linearised", r.t, degrees(lin_roll), "dashed", 1, "#1f77b4", 1.2});
    }
    spec.series.push_back({"steer", r.t, steer, "lines", 1, "#2ca02c", 2.0});
    spec.series.push_back({"steer torque", r.t, Tst, "lines", 2, "#d62728", 1.5});
    write_plot(spec, base + ".png");

    // The path in the plane (rear contact point), with the lane change's reference.
    PlotSpec path;
    path.title = fmt::format("Motorcycle: {}, path of the rear contact point (y to the left)", sc.name);
    path.xlabel = "x [m]";
    path.ylabel = "y [m]";
    const std::vector<double> xc = output_column(r, "x_contactR"), yc = output_column(r, "y_contactR");
    path.series.push_back({"rear contact point", xc, yc, "lines", 1, "#1f77b4", 2.0});
    if (!run.path.empty()) path.series.push_back({"lane change (rear wheel centre's reference)", xc, run.path, "dashed", 1, "black", 1.2});
    if (sc.kind == ScenarioKind::kBrakeInTurn) path.extra = "set size ratio -1";
    write_plot(path, base + "_path.png");
  }
  return r.ok() ? 0 : 1;
}

void add_motorcycle_commands(CommandContext& ctx) {
  auto o = std::make_shared<MotorcycleSimulateOptions>();
  std::string presets;
  std::vector<std::string> names;
  for (const auto& p : motorcycle_presets()) {
    presets += "\n    " + p.name + ": " + p.description;
    names.push_back(p.name);
  }
  CLI::App* c = ctx.simulate.add_subcommand(
      "motorcycle",
      "The motorcycle model (its own parameters from --machine) in a manoeuvre: from upright straight running or a "
      "steady turn, a steer-torque pulse, a lane change steered by a rider model, braking in a turn. Writes CSV "
      "(states, outputs, inputs, head cueing) and PNGs of roll, steer and steer torque and of the path. A fall, a "
      "lifted wheel or the end of braking stops the run. Presets:" + presets);
  o->src.add_options(c);
  c->add_option("--preset", o->preset, "scenario")->check(CLI::IsMember(names))->capture_default_str();
  add_number(c, "--speed", o->speed, kBicycleSpeed, "forward speed (replaces the preset's)");
  add_number(c, "--t-end", o->t_end, kEndTime, "end time (replaces the preset's)");
  add_repeatable(c, "--pulse", o->pulses,
                 "steer-* presets: input pulse input:amplitude:start:duration, inputs T_steer [N m], F_saddle [N], "
                 "T_drive [N m], T_front [N m] (replaces the preset's; repeatable)");
  add_number(c, "--lane-width", o->lane_width, {-20.0, 20.0, "m"},
             "lane-change presets: lateral offset, positive to the left (replaces the preset's 3.5 m)");
  add_number(c, "--lane-time", o->lane_duration, {0.2, 60.0, "s"},
             "lane-change presets: duration of the lane change (replaces the preset's 2.5 s)");
  add_number(c, "--preview", o->preview, {0.0, 3.0, "s"},
             "lane-change presets: the rider's optimal-preview horizon, how far ahead it looks at the path (0: "
             "feedback on the path error only; replaces the preset's 2 s)");
  add_number(c, "--lean", o->lean_deg, {-60.0, 60.0, "deg"},
             "brake-in-turn: lean of the steady turn, positive right (replaces the preset's 20 deg)");
  add_number(c, "--deceleration", o->deceleration, {0.01, 12.0, "m/s^2"},
             "brake-in-turn: deceleration the brakes aim at (replaces the preset's 3 m/s^2)");
  add_output_folder(c, "-o,--out", o->out, "output folder")->capture_default_str();
  c->add_flag("!--no-plot", o->plot, "skip the PNGs");
  ctx.add(c, [o]() { return run_simulate_motorcycle(*o); });
}

}  // namespace

BIKESIM_COMMANDS(motorcycle, add_motorcycle_commands);

}  // namespace bikedyn::cli
