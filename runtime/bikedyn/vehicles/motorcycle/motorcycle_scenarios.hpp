// Time responses of the motorcycle (issue 12, point 5), on the motorcycle model or any model
// with the tyred bicycle's layout (bicycle_relax too):
//   - an input pulse from upright straight running (a steer-torque pulse), beside the
//     linearised model's response to the same pulse;
//   - a lane change: a rider who steers by torque alone follows a lateral offset of the
//     path (LaneChange, a cycloidal profile), with state feedback from a
//     linear-quadratic design on the exact linearisation at the speed (lateral block only:
//     lateral position, heading, roll, steer, their rates and the relaxed slip angles);
//   - braking in a turn: from the steady turn at a speed and lean (analysis/steady_turn.hpp),
//     the steer torque that held the turn is held while brake torques on both wheels ramp up,
//     open loop: the machine's own response (it stands up or falls in).
// Every run stops cleanly where the machine falls (|roll| beyond a limit), where a wheel lifts
// (its normal load below 1 N) or where braking has slowed it to a given speed; what was
// simulated up to there is kept and the reason reported.
//
// Signs: the model's axes (x forward, y left, z up) for positions and the path; the outputs
// roll, steer, yaw keep the benchmark's (positive to the right).
#pragma once

#include "bikedyn/analysis/linearize.hpp"
#include "bikedyn/analysis/lqr.hpp"
#include "bikedyn/analysis/steady_turn.hpp"
#include "bikedyn/integrate/simulator.hpp"
#include "bikedyn/vehicles/bicycle/bicycle.hpp"
#include "bikedyn/vehicles/bicycle/bicycle_scenarios.hpp"
#include "bikedyn/vehicles/bicycle/bicycle_turn.hpp"

#include <Eigen/Dense>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace bikedyn {

// The lateral offset of a lane change, to the left (+y) for a positive width: the cycloidal
// profile W (s - sin(2 pi s) / (2 pi)), s = (t - start) / duration in [0, 1], whose lateral
// acceleration 2 pi W / T^2 sin(2 pi s) starts and ends at zero (the lean it needs is continuous).
struct LaneChange {
  double width = 3.5;     // [m], positive to the left
  double start = 1.0;     // [s]
  double duration = 2.5;  // [s]
  double phase(double t) const { return std::clamp((t - start) / duration, 0.0, 1.0); }
  double offset(double t) const {
    const double s = phase(t);
    return width * (s - std::sin(2.0 * M_PI * s) / (2.0 * M_PI));
  }
  double slope_rate(double t) const {  // d(offset)/dt [m/s]
    return width / duration * (1.0 - std::cos(2.0 * M_PI * phase(t)));
  }
  double lateral_acceleration(double t) const {  // d2(offset)/dt2 [m/s^2]
    return 2.0 * M_PI * width / (duration * duration) * std::sin(2.0 * M_PI * phase(t));
  }
  double peak_lateral_acceleration() const { return 2.0 * M_PI * std::fabs(width) / (duration * duration); }
};

// The rider's weights, as the largest tolerated excursion of each (Bryson's rule: the weight
// is 1 / excursion^2).
struct RiderWeights {
  double lateral = 0.1;       // [m] off the path
  double heading = 0.05;      // [rad] off the path's direction
  double roll = 0.5;          // [rad]
  double steer_torque = 20.0; // [N m]
  double torque_limit = 150.0;// [N m]: the rider's strength; the command saturates there
  double design_step = 0.005; // [s]
  double preview = 2.0;       // [s]: the optimal preview's horizon (0: feedback on the path error only)
};

// Brakes applied in a steady turn.
struct BrakeInTurn {
  double lean = 0.35;          // [rad] of the turn, positive right
  double start = 1.0;          // [s]
  double ramp = 0.5;           // [s] to full braking
  double deceleration = 3.0;   // [m/s^2] the brakes aim at (total force m a, shared below)
  double front_share = 0.7;    // of the braking force, on the front wheel
  double stop_speed = 3.0;     // [m/s]: the run ends when the forward speed falls below this
};

enum class ScenarioKind { kPulse, kLaneChange, kBrakeInTurn };

struct MotorcycleScenario {
  std::string name, description;
  ScenarioKind kind = ScenarioKind::kPulse;
  double speed = 20.0;  // [m/s]
  std::vector<InputPulse> pulses;  // kPulse
  LaneChange lane;                  // kLaneChange
  RiderWeights rider;               // kLaneChange
  BrakeInTurn brake;                // kBrakeInTurn
  double t_end = 6.0;    // [s]
  double dt = 0.005;     // output interval [s]
  double fall_roll_deg = 60.0;
};

inline std::vector<MotorcycleScenario> motorcycle_presets() {
  std::vector<MotorcycleScenario> v;
  for (double s : {20.0, 40.0}) {
    MotorcycleScenario p;
    p.name = fmt::format("steer-{:.0f}", s);
    p.description = fmt::format("steer torque pulse, 2 N m for 0.1 s, at {:.0f} m/s", s);
    p.kind = ScenarioKind::kPulse;
    p.speed = s;
    p.pulses = {{"T_steer", 2.0, 0.5, 0.1}};
    p.t_end = 6.0;
    v.push_back(p);
  }
  for (double s : {20.0, 40.0}) {
    MotorcycleScenario p;
    p.name = fmt::format("lane-change-{:.0f}", s);
    p.description = fmt::format("lane change, 3.5 m to the left over {:.0f} m ({:.1f} s), at {:.0f} m/s, rider steering "
                                "by torque (LQ optimal preview, 2 s ahead), from 3 s",
                                2.5 * s, 2.5, s);
    p.kind = ScenarioKind::kLaneChange;
    p.speed = s;
    p.lane = {3.5, 3.0, 2.5};  // starting after the 2 s the rider looks ahead, from straight running
    p.t_end = 9.0;
    v.push_back(p);
  }
  {
    MotorcycleScenario p;
    p.name = "brake-in-turn";
    p.description = "braking at 3 m/s^2 (70 % front) from a steady turn at 20 m/s and 20 deg lean, steer torque held";
    p.kind = ScenarioKind::kBrakeInTurn;
    p.speed = 20.0;
    p.brake = {20.0 * M_PI / 180.0, 1.0, 0.5, 3.0, 0.7, 3.0};
    p.t_end = 8.0;
    v.push_back(p);
  }
  return v;
}

// The rider of a lane change: T_steer = T0 - K xi(x) + (optimal preview of the path), saturated,
// or without preview T0 - K (xi(x) - xi_ref(t)), where xi are the lateral coordinates of the
// linearisation about upright straight running x0.
template <class Model>
struct PathRider {
  static constexpr int kMax = 16;  // lateral coordinates (the tyred bicycle has 10)
  int n = 0;
  std::array<int, kMax> index{};   // into the full state, or -1 - a for rotation component a
  std::array<double, kMax> gain{};
  int i_y = -1, i_heading = -1;    // positions of y and rot_z among the coordinates
  int i_roll = -1, i_yaw_rate = -1; // of rot_x and wz
  static constexpr double kGravity = 9.81;
  std::array<double, 4> q0conj{};  // the conjugate of x0's quaternion
  Eigen::Matrix<double, Model::kNq + Model::kNu + Model::kNz, 1> x0;
  double speed = 0, limit = 0;
  // Optimal preview (discrete LQ tracking): u_k = -K x_k + sum_j G_j r_{k+1+j}, with
  // G_j = (R h + Bd'P Bd)^-1 Bd' (Acl')^j Q h, Acl = Ad - Bd K, summed over the horizon and the
  // reference held at its last previewed value beyond it (a closed-form tail). Only the weighted
  // coordinates (y, heading, roll) carry a reference into the sum.
  int preview_steps = 0;
  double preview_step = 0;
  std::vector<std::array<double, 3>> preview_gain;  // G_j at (y, heading, roll), j = 0..N (N: the tail)
  std::vector<std::array<double, 3>> preview_suffix;  // sum_{i >= j} G_i, j = 0..N+1
  // The reference at (y, heading, roll) on the grid k h, k = 0..K, constant beyond K (the path
  // ends there): the preview sum interpolates it linearly (error O(h^2 r''), 1e-5 m here) instead
  // of evaluating the path's functions N times a call.
  std::vector<std::array<double, 3>> reference_grid;
  long grid_first = 0;  // the first grid point whose reference is not zero (before it: straight running)
  const std::array<double, 3>& grid_reference(long k) const {
    return reference_grid[static_cast<std::size_t>(std::clamp<long>(k, 0, static_cast<long>(reference_grid.size()) - 1))];
  }
  LaneChange lane;
  LqrGain design;
  std::vector<std::string> names;
  Eigen::VectorXcd closed_loop;    // eigenvalues of A - B K (continuous, lateral block)

  // The lateral coordinate k at state x.
  double coordinate(int k, const double* x) const {
    const int i = index[k];
    if (i >= 0) return x[i] - x0[i];
    // Space-frame rotation from x0: q (x) conj(q0) = (w, v), rotation 2 v sign(w).
    const int a = -1 - i;
    const double* q = x + Model::X::qw;
    const double w0 = q0conj[0], a0 = q0conj[1], b0 = q0conj[2], c0 = q0conj[3];
    const double w = q[0] * w0 - q[1] * a0 - q[2] * b0 - q[3] * c0;
    const double v[3] = {q[0] * a0 + q[1] * w0 + q[2] * c0 - q[3] * b0,
                         q[0] * b0 - q[1] * c0 + q[2] * w0 + q[3] * a0,
                         q[0] * c0 + q[1] * b0 - q[2] * a0 + q[3] * w0};
    return 2.0 * (w < 0 ? -v[a] : v[a]);
  }
  // The path at time t: its offset and direction, the yaw rate that follows its curvature and
  // the lean that balances its lateral acceleration (on a knife edge; the feedback corrects the
  // rest). rot_x is positive leaning right, the offset positive left.
  double reference(int k, double t) const {
    if (k == i_y) return lane.offset(t);
    if (k == i_heading) return std::atan2(lane.slope_rate(t), speed);
    if (k == i_roll) return -std::atan(lane.lateral_acceleration(t) / kGravity);
    if (k == i_yaw_rate) return lane.lateral_acceleration(t) / speed;
    return 0.0;
  }
  // The steer torque at (t, x), before saturation.
  double command(double t, const double* x) const {
    double T = 0;
    if (preview_steps == 0) {
      for (int k = 0; k < n; ++k) T -= gain[k] * (coordinate(k, x) - reference(k, t));
      return T;
    }
    for (int k = 0; k < n; ++k) T -= gain[k] * coordinate(k, x);
    const double s = t / preview_step, m = std::floor(s), tau = s - m;
    const long k0 = static_cast<long>(m), last = static_cast<long>(reference_grid.size()) - 1;
    // Terms whose two grid points lie before the path starts are zero; from the first whose
    // points both lie at its end on, the reference is constant: one suffix sum.
    const long n_terms = static_cast<long>(preview_steps) + 1;
    const long j_zero = std::clamp(grid_first - k0 - 2, 0L, n_terms);
    const long j_const = std::clamp(last - k0 - 1, j_zero, n_terms);
    for (long j = j_zero; j < j_const; ++j) {
      const auto& g = preview_gain[static_cast<std::size_t>(j)];
      const auto& a = grid_reference(k0 + j + 1);
      const auto& b = grid_reference(k0 + j + 2);
      for (int c = 0; c < 3; ++c) T += g[c] * ((1.0 - tau) * a[c] + tau * b[c]);
    }
    const auto& g = preview_suffix[static_cast<std::size_t>(j_const)];
    const auto& end = reference_grid.back();
    for (int c = 0; c < 3; ++c) T += g[c] * end[c];
    return T;
  }
  double saturate(double T) const { return std::clamp(T, -limit, limit); }
};

// Designs the rider for upright straight running `start` of sys at `speed`.
template <class Model>
PathRider<Model> design_path_rider(OdeSystem<Model>& sys, const SteadyState& start, double speed,
                                   const LaneChange& lane, const RiderWeights& w) {
  typename OdeSystem<Model>::State x = start.x;
  const LinearModel lm = linearize(sys, 0.0, x, {"x", "thetaR", "thetaF"});
  // The lateral block: by mirror symmetry it is decoupled from the in-plane one at upright.
  const std::vector<std::string> lateral{"y", "rot_x", "rot_z", "delta", "vy", "wx", "wz", "delta_rate"};
  std::vector<int> rows;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < lm.states.size(); ++i) {
    const std::string& s = lm.states[i];
    const bool lat = std::find(lateral.begin(), lateral.end(), s) != lateral.end() || s.rfind("alpha", 0) == 0;
    if (lat) {
      rows.push_back(static_cast<int>(i));
      names.push_back(s);
    }
  }
  PathRider<Model> r;
  r.lane = lane;
  r.speed = speed;
  r.n = static_cast<int>(rows.size());
  if (r.n > PathRider<Model>::kMax) throw std::logic_error("design_path_rider: too many lateral coordinates");
  const int in = ModelInfo<Model>::input("T_steer");
  Eigen::MatrixXd A(r.n, r.n), B(r.n, 1);
  for (int a = 0; a < r.n; ++a) {
    for (int b = 0; b < r.n; ++b) A(a, b) = lm.A(rows[a], rows[b]);
    B(a, 0) = lm.B(rows[a], in);
  }
  // The lateral block must not see the in-plane states (it would if the start were not upright).
  double coupling = 0;
  for (int a = 0; a < r.n; ++a)
    for (Eigen::Index c = 0; c < lm.A.cols(); ++c)
      if (std::find(rows.begin(), rows.end(), static_cast<int>(c)) == rows.end())
        coupling = std::max(coupling, std::fabs(lm.A(rows[a], c)));
  if (coupling > 1e-9 * std::max(1.0, lm.A.cwiseAbs().maxCoeff()))
    throw std::runtime_error(fmt::format("design_path_rider: the lateral block is coupled to the in-plane one ({:.3e}); "
                                         "the start is not upright straight running", coupling));
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(r.n, r.n), R(1, 1);
  for (int a = 0; a < r.n; ++a) {
    const std::string& s = names[a];
    if (s == "y") Q(a, a) = 1.0 / (w.lateral * w.lateral), r.i_y = a;
    else if (s == "rot_z") Q(a, a) = 1.0 / (w.heading * w.heading), r.i_heading = a;
    else if (s == "rot_x") Q(a, a) = 1.0 / (w.roll * w.roll), r.i_roll = a;
    else if (s == "wz") r.i_yaw_rate = a;
  }
  if (r.i_y < 0 || r.i_heading < 0) throw std::logic_error("design_path_rider: the model has no y or heading");
  R(0, 0) = 1.0 / (w.steer_torque * w.steer_torque);
  r.design = lqr_gain(A, B, Q, R, w.design_step);
  r.closed_loop = (A - B * r.design.K).eigenvalues();
  if (w.preview > 0) {
    Eigen::MatrixXd Ad, Bd;
    zoh_discretise(A, B, w.design_step, Ad, Bd);
    const double h = w.design_step;
    const Eigen::MatrixXd Acl = Ad - Bd * r.design.K;
    const Eigen::MatrixXd S = R * h + Bd.transpose() * r.design.P * Bd;
    const Eigen::MatrixXd Kv = S.llt().solve(Bd.transpose());  // 1 x n
    r.preview_steps = static_cast<int>(std::lround(w.preview / h));
    r.preview_step = h;
    Eigen::RowVectorXd row = Kv;  // Kv (Acl')^j
    auto weighted = [&](const Eigen::RowVectorXd& g) {
      return std::array<double, 3>{g[r.i_y] * Q(r.i_y, r.i_y) * h, g[r.i_heading] * Q(r.i_heading, r.i_heading) * h,
                                   g[r.i_roll] * Q(r.i_roll, r.i_roll) * h};
    };
    for (int j = 0; j < r.preview_steps; ++j) {
      r.preview_gain.push_back(weighted(row));
      row = row * Acl.transpose();
    }
    // The tail: the reference held beyond the horizon, sum_{j >= N} (Acl')^j = (Acl')^N (I - Acl')^-1.
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(r.n, r.n);
    const Eigen::RowVectorXd tail = (I - Acl).partialPivLu().solve(row.transpose()).transpose();
    r.preview_gain.push_back(weighted(tail));
    r.preview_suffix.assign(r.preview_gain.size() + 1, {0.0, 0.0, 0.0});
    for (std::size_t j = r.preview_gain.size(); j-- > 0;)
      for (int c = 0; c < 3; ++c) r.preview_suffix[j][c] = r.preview_suffix[j + 1][c] + r.preview_gain[j][c];
    const long K = static_cast<long>(std::ceil((lane.start + lane.duration) / h)) + 1;
    r.grid_first = K + 1;
    for (long k = 0; k <= K; ++k) {
      r.reference_grid.push_back({r.reference(r.i_y, k * h), r.reference(r.i_heading, k * h), r.reference(r.i_roll, k * h)});
      const auto& e = r.reference_grid.back();
      if (r.grid_first > K && (e[0] != 0.0 || e[1] != 0.0 || e[2] != 0.0)) r.grid_first = k;
    }
  }
  for (int a = 0; a < r.n; ++a) {
    r.gain[a] = r.design.K(0, a);
    const std::string& s = names[a];
    if (s == "rot_x") r.index[a] = -1;
    else if (s == "rot_y") r.index[a] = -2;
    else if (s == "rot_z") r.index[a] = -3;
    else r.index[a] = ModelInfo<Model>::state(s);
  }
  r.names = names;
  r.x0 = start.x;
  const double* q0 = start.x.data() + Model::X::qw;
  r.q0conj = {q0[0], -q0[1], -q0[2], -q0[3]};
  r.limit = w.torque_limit;
  return r;
}

template <class Model>
struct MotorcycleRun {
  SimulationResult result;
  Eigen::VectorXd start;          // the initial state
  Eigen::VectorXd start_inputs;   // the inputs that hold it
  std::string start_description;
  double start_residual = 0;
  std::vector<std::vector<double>> inputs;  // per input, per sample: what the machine got
  std::vector<double> path;                 // the lane change's offset per sample (else empty)
  std::vector<double> commanded;            // the rider's unsaturated command (lane change)
  std::optional<PathRider<Model>> rider;
  std::optional<SteadyTurn> turn;
};

// The linearisation about a run's upright start with the inputs that held it (the drive torque
// against drag): the model a pulse response is compared with.
template <class Model>
LinearModel linearize_run_start(OdeSystem<Model>& sys, const MotorcycleRun<Model>& run) {
  const Eigen::VectorXd held = run.start_inputs;
  sys.set_inputs([held](double, const double*, double* in) {
    for (int j = 0; j < Model::kNinputs; ++j) in[j] = held[j];
  });
  SteadyState st;
  st.x = run.start;
  const LinearModel lm = linearize_upright(sys, st);
  sys.set_inputs(nullptr);
  return lm;
}

// The total mass of a tyred-bicycle-like model.
template <class Model>
double total_mass(const typename OdeSystem<Model>::Params& p) {
  double m = 0;
  for (const char* n : {"mR", "mB", "mH", "mF"}) m += p[ModelInfo<Model>::p(n)];
  return m;
}

// Runs a scenario on sim (its system's parameters); inputs and stops are set here and
// cleared on return.
template <class Model>
MotorcycleRun<Model> run_motorcycle_scenario(Simulator<Model>& sim, const MotorcycleScenario& sc) {
  using Sys = OdeSystem<Model>;
  Sys& sys = sim.system();
  MotorcycleRun<Model> out;
  constexpr int kNin = Model::kNinputs;
  const int iT = ModelInfo<Model>::input("T_steer"), iD = ModelInfo<Model>::input("T_drive");
  const int iF = ModelInfo<Model>::has_input("T_front") ? ModelInfo<Model>::input("T_front") : -1;
  std::array<double, kNin> held{};
  std::vector<double> edges;
  typename Simulator<Model>::State x0;
  if (sc.kind == ScenarioKind::kBrakeInTurn) {
    SteadyTurnSolver<Model> solver = bicycle_turn_solver(sys, sc.speed);
    TurnSpec spec;
    spec.given = TurnGiven::kLean;
    spec.speed = sc.speed;
    spec.lean = sc.brake.lean;
    out.turn = solver.solve(spec);
    x0 = out.turn->state;
    for (int j = 0; j < kNin; ++j) held[j] = out.turn->inputs[j];
    out.start_residual = out.turn->relative_residual;
    out.start_description = fmt::format(
        "steady turn at {:.3g} m/s, lean {:.3g} deg: radius {:.2f} m, steer {:.3f} deg, steer torque {:.3f} N m, drive "
        "torque {:.3f} N m (relative residual {:.1e})",
        out.turn->speed, out.turn->lean * 180 / M_PI, out.turn->radius, out.turn->steer * 180 / M_PI,
        out.turn->steer_torque, out.turn->drive_torque, out.turn->relative_residual);
  } else {
    const SteadyState st = upright_steady_state(sys, sc.speed);
    x0 = st.x;
    held[iD] = st.drive_torque;
    out.start_residual = st.residual;
    out.start_description = fmt::format("upright straight running at {:.3g} m/s, drive torque {:.3f} N m (residual "
                                        "{:.1e})",
                                        sc.speed, st.drive_torque, st.residual);
    if (sc.kind == ScenarioKind::kLaneChange) out.rider = design_path_rider(sys, st, sc.speed, sc.lane, sc.rider);
  }
  out.start = x0;
  out.start_inputs = Eigen::Map<const Eigen::VectorXd>(held.data(), kNin);

  // The input law of the run (no allocation inside).
  std::vector<std::pair<int, InputPulse>> pulses;
  for (const auto& p : sc.pulses) {
    pulses.push_back({ModelInfo<Model>::input(p.input), p});
    edges.insert(edges.end(), {p.start, p.start + p.duration});
  }
  double brake_front = 0, brake_rear = 0;
  if (sc.kind == ScenarioKind::kBrakeInTurn) {
    if (iF < 0) throw std::invalid_argument("brake-in-turn needs a model with a front-wheel torque input T_front");
    const auto& p = sys.parameters();
    const double force = total_mass<Model>(p) * sc.brake.deceleration;
    brake_front = sc.brake.front_share * force * p[ModelInfo<Model>::p("rF")];
    brake_rear = (1.0 - sc.brake.front_share) * force * p[ModelInfo<Model>::p("rR")];
    edges.insert(edges.end(), {sc.brake.start, sc.brake.start + sc.brake.ramp});
  }
  if (sc.kind == ScenarioKind::kLaneChange)  // where the previewed reference starts and ends
    edges.insert(edges.end(), {sc.lane.start - sc.rider.preview, sc.lane.start, sc.lane.start + sc.lane.duration});
  const PathRider<Model>* rider = out.rider ? &*out.rider : nullptr;
  // The input law below points into `out`: it and the stops are cleared on every way out,
  // a throw included, so that no later run of sim reads them.
  struct Reset {
    Simulator<Model>& sim;
    ~Reset() {
      sim.system().set_inputs(nullptr);
      sim.clear_stops();
    }
  } reset{sim};
  const BrakeInTurn brake = sc.brake;
  const ScenarioKind kind = sc.kind;
  sys.set_inputs([held, pulses, rider, brake, kind, iT, iD, iF, brake_front, brake_rear](double t, const double* x,
                                                                                         double* in) {
    for (int j = 0; j < kNin; ++j) in[j] = held[j];
    for (const auto& [i, p] : pulses) in[i] += p.at(t);
    if (rider) in[iT] = held[iT] + rider->saturate(rider->command(t, x));
    if (kind == ScenarioKind::kBrakeInTurn && t > brake.start) {
      const double s = std::min(1.0, (t - brake.start) / brake.ramp);
      in[iD] = held[iD] - s * brake_rear;
      in[iF] = held[iF] - s * brake_front;
    }
  });
  sim.clear_stops();
  const double lim = sc.fall_roll_deg * M_PI / 180.0;
  sim.add_stop({"roll", lim, +1, fmt::format("the machine fell over to the right (roll beyond {:g} deg)", sc.fall_roll_deg)});
  sim.add_stop({"roll", -lim, -1, fmt::format("the machine fell over to the left (roll beyond {:g} deg)", sc.fall_roll_deg)});
  sim.add_stop({"FzF", 1.0, -1, "the front wheel lifted off (front load below 1 N)"});
  sim.add_stop({"FzR", 1.0, -1, "the rear wheel lifted off (rear load below 1 N)"});
  if (sc.kind == ScenarioKind::kBrakeInTurn)
    sim.add_stop({"forward_speed", sc.brake.stop_speed, -1,
                  fmt::format("braked down to {:g} m/s", sc.brake.stop_speed)});
  std::sort(edges.begin(), edges.end());
  out.result = sim.run(x0, 0.0, sc.t_end, sc.dt, edges);

  // What the machine got at each sample (the same input law).
  const SimulationResult& r = out.result;
  out.inputs.assign(kNin, std::vector<double>(r.samples()));
  if (rider) out.commanded.resize(r.samples());
  if (sc.kind == ScenarioKind::kLaneChange) out.path.resize(r.samples());
  std::array<double, kNin> in{};
  for (std::size_t k = 0; k < r.samples(); ++k) {
    const double* x = &r.x[k * r.n_state];
    sys.inputs_at(r.t[k], x, in.data());
    for (int j = 0; j < kNin; ++j) out.inputs[j][k] = in[j];
    if (rider) out.commanded[k] = held[iT] + rider->command(r.t[k], x);
    if (sc.kind == ScenarioKind::kLaneChange) out.path[k] = sc.lane.offset(r.t[k]);
  }
  return out;
}

}  // namespace bikedyn
