// The one CVODE integrator, for every system (core/ode_system.hpp, core/constrained_system.hpp):
// BDF or Adams, Newton with the dense direct solver or fixed-point iteration, the system's
// exact Jacobian (or, for a system without one, a difference quotient into preallocated
// storage), projection (unit quaternions), stop conditions on outputs or recorded states,
// breakpoints where inputs jump, the guard against non-finite states, statistics.
//
// A System provides: State, Params, kN, kNout, kNrecorded, kExactJacobian, kProjects;
// rhs(t, x, xdot), jacobian(t, x, J) (if kExactJacobian), outputs(t, x, y),
// recorded_state(t, x, out), normalise(x), project(y, corr, err), last_error(),
// state_names(), recorded_names(), output_names(), name().
//
// Everything is allocated in the constructor and in prepare(); advance() and step()
// allocate nothing (tests/kernels/test_allocations.cpp counts).
#pragma once

#include "bikedyn/integrate/simulation_result.hpp"
#include "bikedyn/integrate/sundials.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace bikedyn {

struct SolverOptions {
  enum class Method { kBdf, kAdams };
  enum class Iteration { kNewton, kFixedPoint };
  double rtol = 1e-8;
  double atol = 1e-10;
  double max_step = 0.0;          // 0: unlimited
  double initial_step = 0.0;      // 0: CVODE's estimate
  long max_steps = 1000000;       // per call of advance()
  Method method = Method::kBdf;
  // Fixed-point iteration is CVODE's choice for non-stiff problems, whose step is bounded
  // by the stiffest eigenvalue (for comparisons; Newton is the default).
  Iteration iteration = Iteration::kNewton;
  // false: CVODE's own difference-quotient Jacobian (it allocates at every evaluation).
  bool analytic_jacobian = true;
  bool project = true;            // project onto the system's manifold (BDF only: CVODE's rule)

  // Adams with fixed-point iteration: CVODE's method for non-stiff problems.
  static SolverOptions non_stiff() {
    SolverOptions o;
    o.method = Method::kAdams;
    o.iteration = Iteration::kFixedPoint;
    return o;
  }
};

template <class SystemT>
class CvodeIntegrator {
 public:
  using System = SystemT;
  static constexpr int kN = System::kN, kNout = System::kNout, kNrec = System::kNrecorded;
  using State = typename System::State;
  using Params = typename System::Params;

  // Integrates `system` (a copy; system() reaches it). A system converts from its
  // parameters, so CvodeIntegrator<OdeSystem<M>> sim(p) works.
  explicit CvodeIntegrator(System system, SolverOptions opt = {})
      : system_(std::move(system)),
        opt_(opt),
        y_(kN, ctx_),
        ls_y_(kN, ctx_),
        ewt_(kN, ctx_),
        J_(kN, ctx_),
        ls_(ls_y_, J_, ctx_),
        fixed_point_(y_, ctx_),
        cv_(ctx_, opt.method == SolverOptions::Method::kBdf ? CV_BDF : CV_ADAMS) {
    for (int i = 0; i < kN; ++i) y_.data()[i] = 0.0;
    void* m = cv_.get();
    check_flag(CVodeInit(m, &CvodeIntegrator::rhs_callback, 0.0, y_), "CVodeInit");
    check_flag(CVodeSetUserData(m, this), "CVodeSetUserData");
    if (newton()) {
      check_flag(CVodeSetLinearSolver(m, ls_, J_), "CVodeSetLinearSolver");
      if (opt_.analytic_jacobian) check_flag(CVodeSetJacFn(m, &CvodeIntegrator::jac_callback), "CVodeSetJacFn");
    } else {
      check_flag(CVodeSetNonlinearSolver(m, fixed_point_), "CVodeSetNonlinearSolver");
    }
    if (projecting()) {
      check_flag(CVodeSetProjFn(m, &CvodeIntegrator::projection_callback), "CVodeSetProjFn");
      check_flag(CVodeSetProjErrEst(m, SUNTRUE), "CVodeSetProjErrEst");
    }
    check_flag(CVodeSetErrHandlerFn(m, &CvodeIntegrator::error_callback, this), "CVodeSetErrHandlerFn");
  }
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  System& system() { return system_; }
  const System& system() const { return system_; }
  const SolverOptions& options() const { return opt_; }

  // Stops on an output or a recorded state, by name; throws listing the names if unknown.
  void add_stop(const StopCondition& s) { stops_.push_back({lookup(s.output), s}); }
  void clear_stops() { stops_.clear(); }

  // ---- Integration ---------------------------------------------------------------------
  // Sets the initial state and the solver options; allocates (root finding). Throws on an
  // initial state that is not finite or cannot be normalised (a zero quaternion).
  void prepare(const State& x0, double t0, double t_stop) {
    State x = x0;
    const auto names = System::state_names();
    for (int i = 0; i < kN; ++i)
      if (!std::isfinite(x[i])) throw std::invalid_argument("initial state " + names[i] + " is not finite");
    if (!System::normalise(x.data())) throw std::invalid_argument("initial orientation quaternion has zero norm");
    for (int i = 0; i < kN; ++i) y_.data()[i] = x[i];
    cvode_message_.clear();
    own_fd_rhs_evals_ = 0;
    void* m = cv_.get();
    check_flag(CVodeReInit(m, t0, y_), "CVodeReInit");
    check_flag(CVodeSStolerances(m, opt_.rtol, opt_.atol), "CVodeSStolerances");
    check_flag(CVodeSetMaxNumSteps(m, opt_.max_steps), "CVodeSetMaxNumSteps");
    check_flag(CVodeSetMaxStep(m, opt_.max_step), "CVodeSetMaxStep");
    check_flag(CVodeSetInitStep(m, opt_.initial_step), "CVodeSetInitStep");
    check_flag(CVodeSetStopTime(m, t_stop), "CVodeSetStopTime");
    check_flag(CVodeRootInit(m, static_cast<int>(stops_.size()),
                             stops_.empty() ? nullptr : &CvodeIntegrator::root_callback),
               "CVodeRootInit");
    if (!stops_.empty()) {
      root_dirs_.resize(stops_.size());
      root_info_.resize(stops_.size());
      for (std::size_t i = 0; i < stops_.size(); ++i) root_dirs_[i] = stops_[i].second.direction;
      check_flag(CVodeSetRootDirection(m, root_dirs_.data()), "CVodeSetRootDirection");
      CVodeSetNoInactiveRootWarn(m);
    }
    // CVODE allocates its saved copy of the Jacobian (SUNMatClone in cvLsInitialize)
    // lazily, in the first CVode() call after CVodeInit. One step on the first prepare()
    // moves that allocation into set-up; starting again from x0 discards the step.
    if (!cvode_set_up_) {
      double t = t0;
      CVode(m, t_stop, y_, &t, CV_ONE_STEP);
      cvode_set_up_ = true;
      for (int i = 0; i < kN; ++i) y_.data()[i] = x[i];
      check_flag(CVodeReInit(m, t0, y_), "CVodeReInit");
      check_flag(CVodeSetStopTime(m, t_stop), "CVodeSetStopTime");
      cvode_message_.clear();
      own_fd_rhs_evals_ = 0;
    }
    t_ = t0;
  }

  // Integrates to t_out (or to a stop condition). Returns CVODE's flag: CV_SUCCESS,
  // CV_TSTOP_RETURN, CV_ROOT_RETURN, or a negative failure. Allocation-free.
  int advance(double t_out) { return CVode(cv_.get(), t_out, y_, &t_, CV_NORMAL); }
  // One internal step towards t_out.
  int step(double t_out) { return CVode(cv_.get(), t_out, y_, &t_, CV_ONE_STEP); }
  double time() const { return t_; }
  const double* state() const { return y_.data(); }

  // Index of the stop condition that fired after CV_ROOT_RETURN, or -1.
  int fired_stop() {
    if (stops_.empty() || CVodeGetRootInfo(cv_.get(), root_info_.data()) < 0) return -1;
    for (std::size_t i = 0; i < stops_.size(); ++i)
      if (root_info_[i] != 0) return static_cast<int>(i);
    return -1;
  }

  SolverStats stats() const {
    SolverStats s;
    void* m = cv_.get();
    CVodeGetNumSteps(m, &s.steps);
    CVodeGetNumRhsEvals(m, &s.rhs_evals);
    if (newton()) {
      CVodeGetNumJacEvals(m, &s.jac_evals);
      if (opt_.analytic_jacobian && !System::kExactJacobian)
        s.fd_rhs_evals = own_fd_rhs_evals_;  // the integrator's own difference quotient
      else
        CVodeGetNumLinRhsEvals(m, &s.fd_rhs_evals);
    }
    CVodeGetNumErrTestFails(m, &s.error_test_fails);
    CVodeGetNumNonlinSolvIters(m, &s.newton_iters);
    CVodeGetNumNonlinSolvConvFails(m, &s.newton_conv_fails);
    if (projecting()) CVodeGetNumProjEvals(m, &s.projections);
    CVodeGetNumGEvals(m, &s.root_evals);
    CVodeGetLastStep(m, &s.last_step);
    return s;
  }

  // Runs from x0 at t0 to t_end, sampling every dt_out, stopping early at a stop
  // condition or a failure; whatever was computed is kept in the result, and nothing that
  // is not finite is ever recorded. `breakpoints` are times where the inputs jump (pulse
  // edges): the solver stops exactly there and restarts its history, so that no step
  // straddles a discontinuity or steps over a pulse.
  SimulationResult run(const State& x0, double t0, double t_end, double dt_out,
                       std::vector<double> breakpoints = {}) {
    if (!(dt_out > 0.0) || !(t_end > t0) || !std::isfinite(t_end))
      throw std::invalid_argument("run: need a finite t_end > t0 and dt_out > 0");
    SimulationResult r;
    r.n_state = kNrec;
    r.n_outputs = kNout;
    r.state_names = System::recorded_names();
    r.output_names = System::output_names();
    const double samples = std::ceil((t_end - t0) / dt_out) + 2.0;
    if (!(samples <= kMaxSamples))
      throw std::invalid_argument("run: " + std::to_string(samples) + " samples (t_end - t0) / dt_out exceed " +
                                  std::to_string(static_cast<long>(kMaxSamples)) + "; choose a larger output step");
    const auto n_samples = static_cast<std::size_t>(samples);
    r.t.reserve(n_samples);
    r.x.reserve(n_samples * kNrec);
    r.y.reserve(n_samples * kNout);
    std::sort(breakpoints.begin(), breakpoints.end());
    breakpoints.erase(std::remove_if(breakpoints.begin(), breakpoints.end(),
                                     [&](double b) { return !(b > t0 && b < t_end); }),
                      breakpoints.end());
    // A breakpoint given twice (or twice within rounding) is one: CVODE refuses a stop time it stands at.
    breakpoints.erase(std::unique(breakpoints.begin(), breakpoints.end(),
                                  [](double a, double b) { return b - a <= 1e-12 * std::max(1.0, std::fabs(b)); }),
                      breakpoints.end());
    std::size_t next_break = 0;
    SolverStats before;  // statistics of the segments before the last restart
    auto finish = [&](StopKind kind, std::string message) {
      r.stop = kind;
      r.message = std::move(message);
      r.t_stop = r.t.empty() ? t0 : r.t.back();
      r.stats = stats();
      r.stats += before;
      return r;
    };
    prepare(x0, t0, breakpoints.empty() ? t_end : breakpoints[0]);
    std::string why;
    if (!record(r, t0, y_.data(), &why)) return finish(StopKind::kSolverFailure, "the initial state: " + why);
    // A stop condition already true at the start would never be crossed, and the run would
    // go on past the limit it was asked to respect: refuse it.
    for (const auto& [index, stop] : stops_) {
      const double v = index < kNout ? y_out_[index] : rec_[index - kNout];
      const bool beyond = stop.direction < 0 ? v < stop.threshold : stop.direction > 0 ? v > stop.threshold : false;
      if (beyond)
        throw std::invalid_argument(stop.reason + " holds already at the start: " + stop.output + " = " +
                                    std::to_string(v) + " is " + (stop.direction < 0 ? "below " : "above ") +
                                    std::to_string(stop.threshold));
    }
    for (long k = 1;; ++k) {
      const double t_out = std::min(t0 + static_cast<double>(k) * dt_out, t_end);
      int flag = CV_SUCCESS;
      while (next_break < breakpoints.size() && breakpoints[next_break] <= t_out) {
        flag = advance(breakpoints[next_break]);
        if (flag < 0 || flag == CV_ROOT_RETURN) break;
        // Restart at the discontinuity, keeping the statistics so far.
        before += stats();
        ++next_break;
        const double stop = next_break < breakpoints.size() ? breakpoints[next_break] : t_end;
        check_flag(CVodeReInit(cv_.get(), t_, y_), "CVodeReInit");
        check_flag(CVodeSetStopTime(cv_.get(), stop), "CVodeSetStopTime");
        own_fd_rhs_evals_ = 0;
      }
      // A breakpoint a rounding error before the output time (0.5 + 0.2 against 140 x 0.005)
      // leaves nothing to integrate: CVODE would refuse the step (CV_TOO_CLOSE). The sample is
      // recorded at the breakpoint.
      const double close = 1e-12 * std::max(1.0, std::fabs(t_out));
      if (flag >= 0 && flag != CV_ROOT_RETURN && t_out - t_ > close) flag = advance(t_out);
      if (flag < 0) {
        const char* err = system_.last_error();
        std::string message = "CVODE stopped (" + cvode_flag_name(flag) + ") at t = " +
                              std::to_string(t_) + (err[0] ? std::string(": ") + err : std::string()) +
                              (cvode_message_.empty() ? std::string() : " [" + cvode_message_ + "]");
        // The state where it stopped is kept if it can be recorded.
        if (t_ > r.t.back()) record(r, t_, y_.data(), &why);
        return finish(StopKind::kSolverFailure, message);
      }
      if (!record(r, t_, y_.data(), &why)) return finish(StopKind::kSolverFailure, why);
      if (flag == CV_ROOT_RETURN) {
        const int i = fired_stop();
        return finish(StopKind::kCondition, i >= 0 ? stops_[i].second.reason + " (" + stops_[i].second.output +
                                                         " = " + std::to_string(stops_[i].second.threshold) +
                                                         " at t = " + std::to_string(t_) + " s)"
                                                   : "stop condition");
      }
      if (t_ >= t_end - close) return finish(StopKind::kEndTime, "reached the end time t = " + std::to_string(t_end) + " s");
    }
  }

  // Most samples one run records (each sample holds the state and the outputs).
  static constexpr double kMaxSamples = 5e7 / (1.0 + kNrec + kNout);

 private:
  bool newton() const { return opt_.iteration == SolverOptions::Iteration::kNewton; }
  // CVODE projects only with BDF; the Adams comparison runs keep the norm to the tolerance.
  bool projecting() const {
    return System::kProjects && opt_.project && opt_.method == SolverOptions::Method::kBdf;
  }

  // Index into [outputs, recorded states] of a stop condition's variable.
  static int lookup(const std::string& name) {
    const auto outs = System::output_names();
    for (int i = 0; i < kNout; ++i)
      if (outs[i] == name) return i;
    const auto rec = System::recorded_names();
    for (int i = 0; i < kNrec; ++i)
      if (rec[i] == name) return kNout + i;
    std::string all;
    for (const auto& o : outs) all += o + ", ";
    for (const auto& s : rec) all += s + ", ";
    throw std::invalid_argument("model " + std::string(System::name()) + " has no output or state named '" + name +
                                "'; expected one of: " + all.substr(0, all.size() - 2));
  }

  // Appends a sample; refuses (returning false, with the reason) one whose state or
  // outputs are not finite or cannot be evaluated, so that no NaN is ever recorded.
  bool record(SimulationResult& r, double t, const double* x, std::string* why) {
    if (!evaluate_sample(t, x, why)) return false;
    r.t.push_back(t);
    for (int i = 0; i < kNrec; ++i) r.x.push_back(rec_[i]);
    for (int i = 0; i < kNout; ++i) r.y.push_back(y_out_[i]);
    return true;
  }
  bool evaluate_sample(double t, const double* x, std::string* why) {
    for (int i = 0; i < kN; ++i)
      if (!std::isfinite(x[i])) {
        *why = "the state " + System::state_names()[i] + " became non-finite at t = " + std::to_string(t) +
               (system_.last_error()[0] ? std::string(" (") + system_.last_error() + ")" : std::string());
        return false;
      }
    if (system_.recorded_state(t, x, rec_.data()) != 0 || system_.outputs(t, x, y_out_.data()) != 0) {
      *why = "the outputs could not be evaluated at t = " + std::to_string(t) + ": " + system_.last_error();
      return false;
    }
    for (int i = 0; i < kNout; ++i)
      if (!std::isfinite(y_out_[i])) {
        *why = "the output " + System::output_names()[i] + " became non-finite at t = " + std::to_string(t);
        return false;
      }
    return true;
  }

  static int rhs_callback(double t, N_Vector y, N_Vector ydot, void* ud) {
    return static_cast<CvodeIntegrator*>(ud)->system_.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  }
  static int jac_callback(double t, N_Vector y, N_Vector fy, SUNMatrix J, void* ud, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<CvodeIntegrator*>(ud);
    if constexpr (System::kExactJacobian) {
      (void)fy;
      return self->system_.jacobian(t, N_VGetArrayPointer(y), SUNDenseMatrix_Data(J));
    } else {
      return self->difference_jacobian(t, N_VGetArrayPointer(y), N_VGetArrayPointer(fy), SUNDenseMatrix_Data(J));
    }
  }
  // Forward differences, column by column, with CVODE's step: sqrt(eps) max(|x_j|, 1/w_j)
  // for the error weights w of the current tolerances (CVODE's own allocates).
  int difference_jacobian(double t, const double* x, const double* fx, double* J) {
    if (CVodeGetErrWeights(cv_.get(), ewt_) < 0) return -1;
    const double* w = N_VGetArrayPointer(ewt_);
    for (int j = 0; j < kN; ++j) xp_[j] = x[j];
    for (int j = 0; j < kN; ++j) {
      const double h = 1.4901161193847656e-08 * std::max(std::fabs(x[j]), 1.0 / w[j]);
      xp_[j] = x[j] + h;
      const int s = system_.rhs(t, xp_.data(), fp_.data());
      ++own_fd_rhs_evals_;
      xp_[j] = x[j];
      if (s) return s;
      for (int i = 0; i < kN; ++i) J[j * kN + i] = (fp_[i] - fx[i]) / h;
    }
    return 0;
  }
  static int root_callback(double t, N_Vector y, double* g, void* ud) {
    auto* s = static_cast<CvodeIntegrator*>(ud);
    const double* x = N_VGetArrayPointer(y);
    int st = s->system_.outputs(t, x, s->y_root_.data());
    st = st ? st : s->system_.recorded_state(t, x, s->y_root_.data() + kNout);
    if (st) return st;
    for (std::size_t i = 0; i < s->stops_.size(); ++i)
      g[i] = s->y_root_[s->stops_[i].first] - s->stops_[i].second.threshold;
    return 0;
  }
  static int projection_callback(double, N_Vector ycur, N_Vector corr, double, N_Vector err, void*) {
    return System::project(N_VGetArrayPointer(ycur), N_VGetArrayPointer(corr), err ? N_VGetArrayPointer(err) : nullptr);
  }
  static void error_callback(int, const char* module, const char* function, char* msg, void* ud) {
    static_cast<CvodeIntegrator*>(ud)->cvode_message_ = std::string(module) + "::" + function + ": " + msg;
  }

  System system_;
  SolverOptions opt_;
  std::vector<std::pair<int, StopCondition>> stops_;
  std::vector<int> root_dirs_, root_info_;

  SunContext ctx_;
  SerialVector y_, ls_y_, ewt_;
  DenseMatrix J_;
  DenseLinearSolver ls_;
  FixedPointSolver fixed_point_;
  CvodeMemory cv_;
  bool cvode_set_up_ = false;  // CVODE has taken its first step (and made its allocations)
  double t_ = 0.0;
  long own_fd_rhs_evals_ = 0;

  Eigen::Matrix<double, kN, 1> xp_, fp_;
  Eigen::Matrix<double, kNout, 1> y_out_;
  Eigen::Matrix<double, kNrec, 1> rec_;
  Eigen::Matrix<double, kNout + kNrec, 1> y_root_;
  std::string cvode_message_;
};

}  // namespace bikedyn
