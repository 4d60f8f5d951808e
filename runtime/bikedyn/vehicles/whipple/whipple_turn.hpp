// Steady turns of the no-slip Whipple bicycle (the constrained model, generated/whipple) and
// their eigenvalues.
//
// In a steady turn roll phi and steer delta are constant, pitch follows from the holonomic
// constraint, the independent speeds are (roll rate, rear wheel rate, steer rate) =
// (0, omega, 0) and the dependent ones (yaw, pitch and front wheel rates) follow from the
// velocity constraints, linearly in omega. omega is set so that the rear wheel centre has the
// given horizontal speed V: with the rear contact rolling along the heading at v and the yaw
// rate psi' (benchmark axes, z down), the centre, rR up the leaned wheel plane, is
// rR sin(phi) nearer the turn's axis, so V = v - psi' rR sin(phi) (the tyred bicycle's solver,
// analysis/steady_turn.hpp, gives the same speed). The unknowns (steer, steer torque, or the
// speed of a hands-free turn, or the lean of a turn of given radius) solve roll and steer
// accelerations = 0 by Newton's method; the rear wheel's acceleration then vanishes too (no
// power enters: T_delta delta' = 0), which the result reports as a check, with every speed's
// acceleration from the model's own constrained equations M u' = f + A^T lambda,
// A u' + c = 0, solved directly (not through the reduction ConstrainedSystem integrates).
//
// The constrained system has no exact Jacobian (ConstrainedSystem: it would need derivatives
// of A_dep^-1), so Newton's matrix and the linearisation about the turn are central
// differences with one Richardson extrapolation (error O(h^4) + O(eps / h), about 1e-10
// relative with h = 1e-3): they set the convergence rate and the eigenvalues' accuracy, never
// the residual, which is the model's own at the solution.
#pragma once

#include "bikedyn/analysis/mode_tracking.hpp"
#include "bikedyn/analysis/steady_turn.hpp"
#include "bikedyn/vehicles/whipple/whipple_bicycle.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace bikedyn {

class WhippleTurnSolver {
 public:
  using Model = WhippleModel;
  using Sys = WhippleSystem;
  using Q = Model::Q;
  using U = Model::U;
  using In = Model::In;
  static constexpr int kNf = Sys::kNf, kNi = Sys::kNi;

  explicit WhippleTurnSolver(const Sys::Params& p) : sys_(p), p_(p) {
    sys_.set_inputs([this](double, const double*, const double*, double* in) {
      in[In::roll_torque] = 0.0;
      in[In::steer_torque] = steer_torque_;
    });
  }
  WhippleTurnSolver(const WhippleTurnSolver&) = delete;  // the system's input function refers to it
  WhippleTurnSolver& operator=(const WhippleTurnSolver&) = delete;

  // Unknowns W = (lean, steer, steer torque, speed V); two given by the spec.
  SteadyTurn solve(const TurnSpec& spec, const Eigen::Vector4d* guess = nullptr) {
    if (!std::isfinite(spec.speed) || !(spec.speed > 0))
      throw std::invalid_argument("whipple steady turn: speed " + std::to_string(spec.speed) +
                                  " m/s: expected a forward speed > 0");
    if (!std::isfinite(spec.lean) || !(std::fabs(spec.lean) < 80.0 * M_PI / 180.0))
      throw std::invalid_argument("whipple steady turn: lean " + std::to_string(spec.lean * 180 / M_PI) +
                                  " deg: expected |lean| < 80 deg");
    if (spec.given == TurnGiven::kRadius && !(std::isfinite(spec.radius) && std::fabs(spec.radius) > 0))
      throw std::invalid_argument("whipple steady turn: radius: expected a finite radius |R| > 0");
    Eigen::Vector4d W;
    if (guess) {
      W = *guess;
    } else {
      // From the benchmark's linear equations at a small lean, continued in lean.
      const BenchmarkMatrices b = whipple_benchmark_matrices(p_);
      const double v = spec.speed;
      const Eigen::Matrix2d K = b.g * b.K0 + v * v * b.K2;
      double lean = spec.lean;
      if (spec.given == TurnGiven::kRadius && lean == 0.0) lean = std::atan(v * v / (b.g * spec.radius));
      W << 0.0, 0.0, 0.0, v;
      TurnSpec step{TurnGiven::kLean, v, 0.0, 0.0};
      const int n = std::max(1, static_cast<int>(std::ceil(std::fabs(lean) / (3.0 * M_PI / 180.0))));
      for (int k = 1; k <= n; ++k) {
        step.lean = lean * k / n;
        if (k == 1) {
          const double ratio = -K(0, 0) / K(0, 1);  // delta / phi with T_phi = 0
          W << step.lean, ratio * step.lean, (K(1, 0) + K(1, 1) * ratio) * step.lean, v;
        }
        W = newton(step, W).W;
      }
    }
    return finish(newton(spec, W), spec);
  }

  static Eigen::Vector4d unknowns(const SteadyTurn& t) {
    return Eigen::Vector4d(t.lean, t.steer, t.steer_torque, t.speed);
  }

  // Linearisation about the turn on (roll, steer, roll rate, rear wheel rate, steer rate):
  // position, heading and wheel angles dropped (the dynamics do not depend on them; in the
  // model's Euler angles the heading is a coordinate of its own, so the co-rotating
  // description is the same equations with yaw dropped).
  LinearModel linearization(const SteadyTurn& t) {
    steer_torque_ = t.steer_torque;
    Sys::Coordinates q = t.state.head<Model::kNq>();
    Sys::Speeds u = t.state.tail<Model::kNu>();
    const Sys::State x0 = sys_.consistent_state(q, u);
    const auto names = Sys::state_names();
    const std::vector<std::string> keep_names{"roll", "steer", "roll_rate", "rear_wheel_rate", "steer_rate"};
    std::vector<int> keep;
    for (const auto& k : keep_names)
      for (int i = 0; i < Sys::kN; ++i)
        if (names[i] == k) keep.push_back(i);
    const int n = static_cast<int>(keep.size());
    LinearModel lm;
    lm.A.resize(n, n);
    lm.states = keep_names;
    auto rates = [&](const Sys::State& x) {
      Sys::State xd;
      if (sys_.rhs(0.0, x.data(), xd.data()) != 0)
        throw std::runtime_error(std::string("whipple steady turn: linearisation: ") + sys_.last_error());
      return xd;
    };
    Eigen::MatrixXd full(Sys::kN, Sys::kN);
    for (int c = 0; c < Sys::kN; ++c) {
      const double h = 1e-3 * (1.0 + std::fabs(x0[c]));
      auto central = [&](double hh) {
        Sys::State a = x0, b = x0;
        a[c] += hh;
        b[c] -= hh;
        return Sys::State((rates(a) - rates(b)) / (2 * hh));
      };
      full.col(c) = (4.0 * central(h / 2) - central(h)) / 3.0;
    }
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) lm.A(r, c) = full(keep[r], keep[c]);
    for (int c = 0; c < Sys::kN; ++c) {
      if (std::find(keep.begin(), keep.end(), c) != keep.end()) continue;
      for (int r : keep) lm.dropped_column_norm = std::max(lm.dropped_column_norm, std::fabs(full(r, c)));
    }
    return lm;
  }

 private:
  struct Solved {
    Eigen::Vector4d W;
    double res = 0, rel = 0;
    int iterations = 0;
  };

  // The complete coordinates and speeds of W, with omega such that the centre's speed is V.
  void complete(const Eigen::Vector4d& W, Sys::Coordinates& q, Sys::Speeds& u) {
    q.setZero();
    u.setZero();
    q[Q::roll] = W[0];
    q[Q::steer] = W[1];
    q[Q::pitch] = pitch_guess_;
    steer_torque_ = W[2];
    const double rR = p_[Model::P::rR];
    u[U::rear_wheel_rate] = -1.0;  // rolling forward
    sys_.consistent_state(q, u);
    pitch_guess_ = q[Q::pitch];
    const double v1 = -rR * (u[U::pitch_rate] + u[U::rear_wheel_rate]);
    const double V1 = v1 - u[U::yaw_rate] * rR * std::sin(W[0]);
    if (!(V1 > 0))
      throw std::runtime_error("whipple steady turn: at lean " + std::to_string(W[0] * 180 / M_PI) + " deg and steer " +
                               std::to_string(W[1] * 180 / M_PI) + " deg the rear wheel centre does not move forward");
    u *= W[3] / V1;
  }

  // Roll and steer accelerations (and for a radius, yaw rate R - V).
  Eigen::VectorXd residual(const Eigen::Vector4d& W, const TurnSpec& spec, double* rear = nullptr) {
    Sys::Coordinates q;
    Sys::Speeds u;
    complete(W, q, u);
    const Sys::State x = sys_.consistent_state(q, u);
    Sys::State xd;
    if (sys_.rhs(0.0, x.data(), xd.data()) != 0)
      throw std::runtime_error(std::string("whipple steady turn: the model failed: ") + sys_.last_error());
    Eigen::VectorXd r(spec.given == TurnGiven::kRadius ? 3 : 2);
    r[0] = xd[kNf + U::roll_rate];
    r[1] = xd[kNf + U::steer_rate];
    if (spec.given == TurnGiven::kRadius) r[2] = u[U::yaw_rate] * spec.radius - W[3];
    if (rear) *rear = xd[kNf + U::rear_wheel_rate];
    return r;
  }

  std::vector<int> free_of(const TurnSpec& spec) const {
    switch (spec.given) {
      case TurnGiven::kLean: return {1, 2};
      case TurnGiven::kRadius: return {0, 1, 2};
      case TurnGiven::kHandsFree: return {1, 3};
    }
    throw std::logic_error("whipple steady turn: unknown TurnGiven");
  }

  Solved newton(const TurnSpec& spec, Eigen::Vector4d W) {
    const std::vector<int> free = free_of(spec);
    switch (spec.given) {
      case TurnGiven::kLean: W[0] = spec.lean; W[3] = spec.speed; break;
      case TurnGiven::kRadius: W[3] = spec.speed; break;
      case TurnGiven::kHandsFree: W[0] = spec.lean; W[2] = 0.0; break;
    }
    const int m = static_cast<int>(free.size());
    Solved s;
    double res = 0, rel = 0;
    for (int it = 0; it < 40; ++it) {
      const Eigen::VectorXd r = residual(W, spec);
      Eigen::MatrixXd J(r.size(), m), Jall(r.size(), 4);
      for (int j = 0; j < 4; ++j) {
        const double h = 1e-6 * (1.0 + std::fabs(W[j]));
        Eigen::Vector4d a = W, b = W;
        a[j] += h;
        b[j] -= h;
        Jall.col(j) = (residual(a, spec) - residual(b, spec)) / (2 * h);
      }
      for (int j = 0; j < m; ++j) J.col(j) = Jall.col(free[j]);
      res = r.cwiseAbs().maxCoeff();
      double floor = 0;
      for (int i = 0; i < r.size(); ++i) floor = std::max(floor, (Jall.row(i).cwiseAbs() * W.cwiseAbs()).sum());
      rel = floor > 0 ? res / floor : 0.0;
      s.iterations = it;
      const Eigen::VectorXd step = J.fullPivLu().solve(-r);
      if (!step.allFinite())
        throw std::runtime_error("whipple steady turn: the turn equations are singular at lean " +
                                 std::to_string(W[0] * 180 / M_PI) + " deg, speed " + std::to_string(W[3]) + " m/s");
      if (rel <= 1e-13) {
        // Converged: one more step at no risk (quadratic convergence), kept if no worse.
        Eigen::Vector4d W2 = W;
        for (int j = 0; j < m; ++j) W2[free[j]] += step[j];
        if (step.allFinite() && residual(W2, spec).cwiseAbs().maxCoeff() <= res) W = W2;
        res = residual(W, spec).cwiseAbs().maxCoeff();
        rel = floor > 0 ? res / floor : 0.0;
        break;
      }
      for (int j = 0; j < m; ++j) W[free[j]] += step[j];
      if (it == 39)
        throw std::runtime_error("whipple steady turn did not converge in 40 Newton iterations at lean " +
                                 std::to_string(W[0] * 180 / M_PI) + " deg, speed " + std::to_string(W[3]) +
                                 " m/s: residual " + std::to_string(res) + " rad/s^2 (relative " + std::to_string(rel) + ")");
    }
    s.W = W;
    s.res = res;
    s.rel = rel;
    return s;
  }

  SteadyTurn finish(const Solved& s, const TurnSpec& spec) {
    SteadyTurn t;
    Sys::Coordinates q;
    Sys::Speeds u;
    complete(s.W, q, u);
    const Sys::State x = sys_.consistent_state(q, u);
    double rear = 0;
    residual(s.W, spec, &rear);
    t.speed = s.W[3];
    t.lean = q[Q::roll];
    t.steer = q[Q::steer];
    t.pitch = q[Q::pitch];
    t.yaw_rate = u[U::yaw_rate];
    t.radius = t.yaw_rate != 0 ? t.speed / t.yaw_rate : std::numeric_limits<double>::infinity();
    t.steer_torque = s.W[2];
    t.state.resize(Model::kNq + Model::kNu);
    t.state << q, u;
    t.inputs = Eigen::Vector2d(0.0, s.W[2]);
    t.outputs.resize(Sys::kNout);
    if (sys_.outputs(0.0, x.data(), t.outputs.data()) != 0)
      throw std::runtime_error(std::string("whipple steady turn: outputs failed: ") + sys_.last_error());
    t.output_names = Sys::output_names();
    t.residual = s.res;
    t.relative_residual = s.rel;
    t.iterations = s.iterations;
    t.kinematic_residual = std::max(t.outputs[Model::kNoutputs], t.outputs[Model::kNoutputs + 1]);
    t.rear_wheel_acceleration = rear;
    t.constrained_residual = constrained_accelerations(q, u, t.steer_torque).cwiseAbs().maxCoeff();
    return t;
  }

 public:
  // Every speed's acceleration from the model's constrained equations, M u' = f + A^T lambda
  // and A u' + c = 0, solved as one system (the KKT matrix) by full-pivoting LU.
  Sys::Speeds constrained_accelerations(const Sys::Coordinates& q, const Sys::Speeds& u, double steer_torque) const {
    constexpr int kNu = Model::kNu, kNd = Model::kNuDependent;
    Eigen::Matrix<double, kNu, kNu> M;
    Eigen::Matrix<double, kNu, 1> f;
    Eigen::Matrix<double, kNd, 1> c;
    Eigen::Matrix<double, kNd, kNu> A;
    const double in[Model::kNinputs] = {0.0, steer_torque};
    if (Model::constrained_dynamics(0.0, q.data(), u.data(), nullptr, in, p_.data(), sys_.terms(), M.data(), f.data(), c.data()) != 0 ||
        Model::velocity_constraint(0.0, q.data(), u.data(), nullptr, in, p_.data(), sys_.terms(), A.data()) != 0)
      throw std::runtime_error("whipple steady turn: the constrained dynamics are not finite at the turn");
    Eigen::Matrix<double, kNu + kNd, kNu + kNd> K = Eigen::Matrix<double, kNu + kNd, kNu + kNd>::Zero();
    K.topLeftCorner<kNu, kNu>() = M;
    K.topRightCorner<kNu, kNd>() = -A.transpose();
    K.bottomLeftCorner<kNd, kNu>() = A;
    Eigen::Matrix<double, kNu + kNd, 1> rhs;
    rhs << f, -c;
    return K.fullPivLu().solve(rhs).head<kNu>();
  }

 private:
  Sys sys_;
  Sys::Params p_;
  double steer_torque_ = 0.0;
  double pitch_guess_ = 0.0;
};

// The no-slip bicycle's eigenvalues in turns over `grid` (leans [rad] at speed `fixed`, or
// speeds at lean `fixed`), labelled at upright from the benchmark's modes (weave, capsize,
// castering) and the neutral forward speed, followed by continuation.
struct WhippleTurnSweep {
  std::vector<std::string> labels;
  std::vector<SteadyTurn> turns;
  std::vector<ModeSpectrum> spectra;
  ModeTrackingStats stats;
};

inline WhippleTurnSweep whipple_turn_sweep(const WhippleSystem::Params& p, TurnSweepParameter what, double fixed,
                                           const std::vector<double>& grid, std::function<void(double)> progress = {}) {
  if (grid.empty()) throw std::invalid_argument("turn sweep: no point to sweep");
  WhippleTurnSolver solver(p);
  std::map<std::pair<int, double>, SteadyTurn> solved;  // (0 lean / 1 speed, s)
  auto turn_at = [&](int kind, double s, double other) -> const SteadyTurn& {
    auto key = std::make_pair(kind, s);
    auto it = solved.find(key);
    if (it != solved.end()) return it->second;
    TurnSpec spec;
    spec.lean = kind == 0 ? s : other;
    spec.speed = kind == 0 ? other : s;
    const SteadyTurn* near = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [k, t] : solved)
      if (k.first == kind && std::fabs(k.second - s) < best) {
        best = std::fabs(k.second - s);
        near = &t;
      }
    SteadyTurn t;
    if (near) {
      const Eigen::Vector4d g = WhippleTurnSolver::unknowns(*near);
      t = solver.solve(spec, &g);
    } else {
      t = solver.solve(spec);
    }
    if (progress) progress(s);
    return solved.emplace(key, std::move(t)).first->second;
  };
  const double v0 = what == TurnSweepParameter::kLean ? fixed : *std::min_element(grid.begin(), grid.end());
  const double lean0 = what == TurnSweepParameter::kLean ? 0.0 : fixed;
  auto spectrum = [&](int kind, double s, double other) {
    const SteadyTurn& t = turn_at(kind, s, other);
    const LinearModel lm = solver.linearization(t);
    ModeSpectrum sp = block_spectrum(s, {lm.A});
    // The speed of a turn without drive is neutral: the turns at other speeds are relative
    // equilibria too, so one root is zero (to the difference Jacobian's 1e-10). It is a block
    // of its own, so that the capsize root, which crosses zero in a turn, never swaps labels
    // with it (real roots never pass each other in the tracking).
    int neutral = 0;
    for (int i = 1; i < sp.size(); ++i)
      if (std::abs(sp.values[i]) < std::abs(sp.values[neutral])) neutral = i;
    sp.block[neutral] = 1;
    sp.aux = {t.residual};
    return sp;
  };
  // Seed at upright: the benchmark's labels by nearest root.
  ModeSpectrum seed = spectrum(0, 0.0, v0);
  const BenchmarkModes bm = benchmark_modes(whipple_benchmark_matrices(p), v0);
  if (!bm.recognised)
    throw std::runtime_error("whipple turn sweep: the benchmark's modes are not recognised at " + std::to_string(v0) + " m/s");
  const std::complex<double> ref[5] = {bm.weave[0], bm.weave[1], bm.capsize, bm.castering, 0.0};
  std::vector<int> order(5, -1);
  std::vector<bool> used(5, false);
  for (int k = 0; k < 5; ++k) {
    int best = -1;
    for (int i = 0; i < 5; ++i)
      if (!used[i] && (best < 0 || std::abs(seed.values[i] - ref[k]) < std::abs(seed.values[best] - ref[k]))) best = i;
    order[k] = best;
    used[best] = true;
  }
  seed = permuted(seed, order);
  WhippleTurnSweep out;
  out.labels = {"weave", "weave", "capsize", "castering", "forward speed (neutral)"};
  const std::vector<int> group{0, 0, 1, 2, 3};
  ModeTrackingOptions lo;
  lo.max_step = 2.0 * M_PI / 180.0;
  lo.min_step = 1e-7;
  const SpectrumFunction fl = [&](double s) { return spectrum(0, s, v0); };
  if (what == TurnSweepParameter::kLean) {
    out.spectra = track_over(fl, seed, grid, group, lo, &out.stats);
    for (double s : grid) out.turns.push_back(turn_at(0, s, v0));
    return out;
  }
  ModeTrack t;
  t.current = seed;
  t = continue_track(fl, std::move(t), lean0, group, lo, &out.stats);
  ModeSpectrum start = t.current;
  start.s = v0;
  ModeTrackingOptions so = lo;
  so.max_step = 0.25;
  const SpectrumFunction fv = [&](double s) { return spectrum(1, s, lean0); };
  out.spectra = track_over(fv, start, grid, group, so, &out.stats);
  for (double s : grid) out.turns.push_back(turn_at(1, s, lean0));
  return out;
}

}  // namespace bikedyn
