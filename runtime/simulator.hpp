// Integration of a generated model with CVODE (BDF, Newton, dense direct solver) and the
// model's exact Jacobian. The model is known only through its generated C++ view
// (bikedyn::models::<Name> in generated/<name>/<name>.hpp).
//
// State x = [q, u, z]:  q' = N(q) u,  M(q) u' = f(t, q, u, z, inputs),  z' = g(...).
// Everything is allocated in the constructor and in prepare(); advance() allocates
// nothing (tests/test_allocations.cpp counts).
#pragma once

#include "model_info.hpp"
#include "sundials.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace bikedyn {

struct SolverOptions {
  double rtol = 1e-8;
  double atol = 1e-10;
  double max_step = 0.0;          // 0: unlimited
  double initial_step = 0.0;      // 0: CVODE's estimate
  long max_steps = 1000000;       // per call of advance()
  bool analytic_jacobian = true;  // false: CVODE's difference-quotient Jacobian
  bool project_quaternions = true;
  // false: Adams with fixed-point iteration, CVODE's method for non-stiff problems, whose
  // step is bounded by the stiffest eigenvalue (for comparisons; BDF is the default).
  bool stiff = true;
};

struct StopCondition {
  std::string output;  // name in the model's outputs table
  double threshold = 0.0;
  int direction = 0;   // -1 stops when the output falls through the threshold, +1 rising, 0 both
  std::string reason;  // reported when it fires
};

struct SolverStats {
  long steps = 0, rhs_evals = 0, jac_evals = 0, fd_rhs_evals = 0, error_test_fails = 0,
       newton_iters = 0, newton_conv_fails = 0, projections = 0, root_evals = 0;
  double last_step = 0.0;
  // Adds the counts of an earlier segment (the last step stays this one's).
  SolverStats& operator+=(const SolverStats& o) {
    steps += o.steps; rhs_evals += o.rhs_evals; jac_evals += o.jac_evals; fd_rhs_evals += o.fd_rhs_evals;
    error_test_fails += o.error_test_fails; newton_iters += o.newton_iters;
    newton_conv_fails += o.newton_conv_fails; projections += o.projections; root_evals += o.root_evals;
    return *this;
  }
};

enum class StopKind { kEndTime, kCondition, kSolverFailure };

struct SimulationResult {
  int n_state = 0, n_outputs = 0;
  std::vector<std::string> state_names, output_names;
  std::vector<double> t;
  std::vector<double> x;  // one row of n_state per sample
  std::vector<double> y;  // one row of n_outputs per sample
  StopKind stop = StopKind::kEndTime;
  std::string message;    // why the run ended
  double t_stop = 0.0;
  SolverStats stats;
  bool ok() const { return stop != StopKind::kSolverFailure; }
  std::size_t samples() const { return t.size(); }
  double state(std::size_t k, int i) const { return x[k * n_state + i]; }
  double output(std::size_t k, int i) const { return y[k * n_outputs + i]; }
};

template <class Model>
class Simulator {
 public:
  static constexpr int kNq = Model::kNq, kNu = Model::kNu, kNz = Model::kNz;
  static constexpr int kN = kNq + kNu + kNz;
  static constexpr int kNin = Model::kNinputs, kNp = Model::kNp, kNout = Model::kNoutputs;
  using State = Eigen::Matrix<double, kN, 1>;
  using Params = Eigen::Matrix<double, kNp, 1>;
  using Jacobian = Eigen::Matrix<double, kN, kN>;
  // Inputs as a function of time and state; must not allocate if advance() is to be
  // allocation-free. The default is zero inputs.
  using InputFunction = std::function<void(double t, const double* x, double* inputs)>;

  explicit Simulator(const Params& p, SolverOptions opt = {})
      : p_(p), opt_(opt), y_(kN, ctx_), ls_y_(kN, ctx_), J_(kN, ctx_), ls_(ls_y_, J_, ctx_),
        fixed_point_(y_, ctx_), cv_(ctx_, opt.stiff ? CV_BDF : CV_ADAMS) {
    inputs_.setZero();
    for (int i = 0; i < kN; ++i) y_.data()[i] = 0.0;
    check_flag(CVodeInit(cv_.get(), &Simulator::rhs_callback, 0.0, y_), "CVodeInit");
    check_flag(CVodeSetUserData(cv_.get(), this), "CVodeSetUserData");
    if (opt_.stiff) {
      check_flag(CVodeSetLinearSolver(cv_.get(), ls_, J_), "CVodeSetLinearSolver");
      if (opt_.analytic_jacobian) check_flag(CVodeSetJacFn(cv_.get(), &Simulator::jac_callback), "CVodeSetJacFn");
    } else {
      check_flag(CVodeSetNonlinearSolver(cv_.get(), fixed_point_), "CVodeSetNonlinearSolver");
    }
    // CVODE projects only with BDF; the Adams comparison runs keep the norm to the tolerance.
    if (kNq > 0 && Model::kNquaternions > 0 && opt_.project_quaternions && opt_.stiff) {
      check_flag(CVodeSetProjFn(cv_.get(), &Simulator::projection_callback), "CVodeSetProjFn");
      check_flag(CVodeSetProjErrEst(cv_.get(), SUNTRUE), "CVodeSetProjErrEst");
    }
    check_flag(CVodeSetErrHandlerFn(cv_.get(), &Simulator::error_callback, this), "CVodeSetErrHandlerFn");
  }

  const Params& parameters() const { return p_; }
  void set_parameters(const Params& p) { p_ = p; }
  void set_inputs(InputFunction f) { input_fn_ = std::move(f); }
  void add_stop(const StopCondition& s) {
    stops_.push_back({ModelInfo<Model>::output(s.output), s});
  }
  void clear_stops() { stops_.clear(); }

  // ---- Model evaluation (no CVODE involved) -------------------------------------------
  void inputs_at(double t, const double* x, double* in) const {
    for (int i = 0; i < kNin; ++i) in[i] = 0.0;
    if (input_fn_) input_fn_(t, x, in);
  }

  // x' at (t, x). Returns 0, >0 for a recoverable failure, <0 for a fatal one; the
  // reason is in last_error().
  int rhs(double t, const double* x, double* xdot) {
    const double* q = x;
    const double* u = x + kNq;
    const double* z = x + kNq + kNu;
    inputs_at(t, x, inputs_.data());
    // A non-finite input cannot be cured by a smaller step: fatal, naming the input.
    for (int i = 0; i < kNin; ++i)
      if (!std::isfinite(inputs_[i])) {
        std::snprintf(error_, sizeof error_, "input %s is not finite at t = %.9g", Model::inputs_names()[i], t);
        return -1;
      }
    // One fused kernel: M, f, q' and z' (kinematics and relaxation written in place).
    int s = Model::step_terms(t, q, u, z, inputs_.data(), p_.data(), M_.data(), f_.data(), xdot,
                              kNz > 0 ? xdot + kNq + kNu : nullptr);
    if (s) return fail(s, t, "step terms (M, f, q', z')");
    llt_.compute(M_);
    if (llt_.info() != Eigen::Success) {
      std::snprintf(error_, sizeof error_, "mass matrix not positive definite at t = %.9g", t);
      return -1;
    }
    a_ = llt_.solve(f_);
    for (int i = 0; i < kNu; ++i) xdot[kNq + i] = a_[i];
    return 0;
  }

  // dx'/dx at (t, x), column-major kN x kN, from the generated Jacobian kernels:
  //   [ d(Nu)/dq            N                0         ]
  //   [ M^-1 (df/dq - d(Ma)/dq)  M^-1 df/du   M^-1 df/dz ]   with a = M^-1 f
  //   [ dg/dq               dg/du            dg/dz     ]
  // Inputs are held fixed (a feedback law's own derivative is not included).
  int jacobian(double t, const double* x, double* J) {
    Eigen::Map<Jacobian> Jm(J);
    int s = rhs(t, x, xdot_.data());  // leaves M, its factorisation and a = u' current
    if (s) return s;
    const double* q = x;
    const double* u = x + kNq;
    const double* z = x + kNq + kNu;
    s = Model::step_jacobians(t, q, u, z, inputs_.data(), p_.data(), a_.data(), Kq_.data(), Ku_.data(),
                              Fx_.data(), kNz > 0 ? Gx_.data() : nullptr, Maq_.data());
    if (s) return fail(s, t, "step Jacobians");
    Jm.setZero();
    Jm.template block<kNq, kNq>(0, 0) = Kq_;
    Jm.template block<kNq, kNu>(0, kNq) = Ku_;
    Fx_.template leftCols<kNq>() -= Maq_;
    Jm.template middleRows<kNu>(kNq) = llt_.solve(Fx_);
    if constexpr (kNz > 0) Jm.template bottomRows<kNz>() = Gx_;
    return 0;
  }

  // dx'/d(inputs) at (t, x), column-major kN x kNin: [0; M^-1 df/d(inputs); dg/d(inputs)].
  int input_jacobian(double t, const double* x, double* Bout) {
    int s = rhs(t, x, xdot_.data());
    if (s) return s;
    const double* q = x;
    const double* u = x + kNq;
    const double* z = x + kNq + kNu;
    Eigen::Map<Eigen::Matrix<double, kN, kNin == 0 ? 1 : kNin>> Bm(Bout);
    if constexpr (kNin > 0) {
      Eigen::Matrix<double, kNu, kNin> Fin;
      Eigen::Matrix<double, kNz == 0 ? 1 : kNz, kNin> Gin;
      s = Model::forcing_jac_inputs(t, q, u, z, inputs_.data(), p_.data(), Fin.data());
      s = s ? s : Model::relaxation_jac_inputs(t, q, u, z, inputs_.data(), p_.data(), Gin.data());
      if (s) return fail(s, t, "input Jacobian");
      Bm.setZero();
      Bm.template middleRows<kNu>(kNq) = llt_.solve(Fin);
      if constexpr (kNz > 0) Bm.template bottomRows<kNz>() = Gin;
    }
    return 0;
  }

  int outputs(double t, const double* x, double* y) {
    inputs_at(t, x, inputs_.data());
    int s = Model::outputs(t, x, x + kNq, x + kNq + kNu, inputs_.data(), p_.data(), y);
    return s ? fail(s, t, "outputs") : 0;
  }

  const char* last_error() const { return error_; }
  // x' at the state of the last jacobian() call, computed on the way.
  const double* last_rates() const { return xdot_.data(); }

  // Scales every quaternion of x to unit norm; returns false if one has zero norm.
  static bool normalise_quaternions(double* x) {
    for (int k : Model::kQuaternions) {
      double n = std::sqrt(x[k] * x[k] + x[k + 1] * x[k + 1] + x[k + 2] * x[k + 2] + x[k + 3] * x[k + 3]);
      if (!(n > 0.0) || !std::isfinite(n)) return false;
      for (int i = 0; i < 4; ++i) x[k + i] /= n;
    }
    return true;
  }

  // ---- Integration ---------------------------------------------------------------------
  // Sets the initial state and the solver options; allocates (root finding). Throws on an
  // initial state that is not finite or a quaternion of zero norm.
  void prepare(const State& x0, double t0, double t_stop) {
    State x = x0;
    for (int i = 0; i < kN; ++i)
      if (!std::isfinite(x[i]))
        throw std::invalid_argument("initial state " + ModelInfo<Model>::state_names()[i] +
                                    " is not finite");
    if (!normalise_quaternions(x.data()))
      throw std::invalid_argument("initial orientation quaternion has zero norm");
    for (int i = 0; i < kN; ++i) y_.data()[i] = x[i];
    error_[0] = '\0';
    cvode_message_.clear();
    void* m = cv_.get();
    check_flag(CVodeReInit(m, t0, y_), "CVodeReInit");
    check_flag(CVodeSStolerances(m, opt_.rtol, opt_.atol), "CVodeSStolerances");
    check_flag(CVodeSetMaxNumSteps(m, opt_.max_steps), "CVodeSetMaxNumSteps");
    check_flag(CVodeSetMaxStep(m, opt_.max_step), "CVodeSetMaxStep");
    check_flag(CVodeSetInitStep(m, opt_.initial_step), "CVodeSetInitStep");
    check_flag(CVodeSetStopTime(m, t_stop), "CVodeSetStopTime");
    check_flag(CVodeRootInit(m, static_cast<int>(stops_.size()),
                             stops_.empty() ? nullptr : &Simulator::root_callback),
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
      error_[0] = '\0';
      cvode_message_.clear();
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
    if (opt_.stiff) {
      CVodeGetNumJacEvals(m, &s.jac_evals);
      CVodeGetNumLinRhsEvals(m, &s.fd_rhs_evals);
    }
    CVodeGetNumErrTestFails(m, &s.error_test_fails);
    CVodeGetNumNonlinSolvIters(m, &s.newton_iters);
    CVodeGetNumNonlinSolvConvFails(m, &s.newton_conv_fails);
    if (Model::kNquaternions > 0 && opt_.project_quaternions && opt_.stiff) CVodeGetNumProjEvals(m, &s.projections);
    CVodeGetNumGEvals(m, &s.root_evals);
    CVodeGetLastStep(m, &s.last_step);
    return s;
  }

  // Runs from x0 at t0 to t_end, sampling every dt_out, stopping early at a stop
  // condition or a failure; whatever was computed is kept in the result. `breakpoints`
  // are times where the inputs jump (pulse edges): the solver stops exactly there and
  // restarts its history, so that no step straddles a discontinuity or steps over a pulse.
  SimulationResult run(const State& x0, double t0, double t_end, double dt_out,
                       std::vector<double> breakpoints = {}) {
    if (!(dt_out > 0.0) || !(t_end > t0)) throw std::invalid_argument("run: need t_end > t0 and dt_out > 0");
    SimulationResult r;
    r.n_state = kN;
    r.n_outputs = kNout;
    r.state_names = ModelInfo<Model>::state_names();
    r.output_names = table_names(Model::outputs_names());
    const std::size_t n_samples = static_cast<std::size_t>(std::ceil((t_end - t0) / dt_out)) + 2;
    r.t.reserve(n_samples);
    r.x.reserve(n_samples * kN);
    r.y.reserve(n_samples * kNout);
    std::sort(breakpoints.begin(), breakpoints.end());
    breakpoints.erase(std::remove_if(breakpoints.begin(), breakpoints.end(),
                                     [&](double b) { return !(b > t0 && b < t_end); }),
                      breakpoints.end());
    std::size_t next_break = 0;
    SolverStats before;  // statistics of the segments before the last restart
    prepare(x0, t0, breakpoints.empty() ? t_end : breakpoints[0]);
    record(r, t0, y_.data());
    for (long k = 1;; ++k) {
      const double t_out = std::min(t0 + static_cast<double>(k) * dt_out, t_end);
      int flag = CV_SUCCESS;
      while (next_break < breakpoints.size() && breakpoints[next_break] <= t_out) {
        flag = advance(breakpoints[next_break]);
        if (flag < 0 || flag == CV_ROOT_RETURN) break;
        // Restart at the discontinuity, keeping the statistics so far.
        const SolverStats seg = stats();
        before += seg;
        ++next_break;
        const double stop = next_break < breakpoints.size() ? breakpoints[next_break] : t_end;
        check_flag(CVodeReInit(cv_.get(), t_, y_), "CVodeReInit");
        check_flag(CVodeSetStopTime(cv_.get(), stop), "CVodeSetStopTime");
      }
      if (flag >= 0 && flag != CV_ROOT_RETURN && t_ < t_out) flag = advance(t_out);
      if (flag >= 0) {
        for (int i = 0; i < kN; ++i)
          if (!std::isfinite(y_.data()[i])) {
            // Never record such a state: the run ends with the last good sample.
            r.stop = StopKind::kSolverFailure;
            r.message = "the state " + ModelInfo<Model>::state_names()[i] + " became non-finite at t = " +
                        std::to_string(t_) + (error_[0] ? std::string(" (") + error_ + ")" : std::string());
            r.t_stop = r.t.back();
            r.stats = stats();
            r.stats += before;
            return r;
          }
      }
      if (flag < 0) {
        r.stop = StopKind::kSolverFailure;
        r.message = std::string("CVODE stopped (") + CVodeGetReturnFlagName(flag) + ") at t = " +
                    std::to_string(t_) + (error_[0] ? std::string(": ") + error_ : std::string()) +
                    (cvode_message_.empty() ? std::string() : " [" + cvode_message_ + "]");
        record(r, t_, y_.data());
        break;
      }
      record(r, t_, y_.data());
      if (flag == CV_ROOT_RETURN) {
        const int i = fired_stop();
        r.stop = StopKind::kCondition;
        r.message = i >= 0 ? stops_[i].second.reason + " (" + stops_[i].second.output + " = " +
                                 std::to_string(stops_[i].second.threshold) + " at t = " +
                                 std::to_string(t_) + " s)"
                           : "stop condition";
        break;
      }
      if (t_ >= t_end) {
        r.stop = StopKind::kEndTime;
        r.message = "reached the end time t = " + std::to_string(t_end) + " s";
        break;
      }
    }
    r.t_stop = t_;
    r.stats = stats();
    r.stats += before;
    return r;
  }

 private:
  int fail(int status, double t, const char* what) {
    std::snprintf(error_, sizeof error_, "%s kernel returned %d (not finite) at t = %.9g", what, status, t);
    return status;
  }

  void record(SimulationResult& r, double t, const double* x) {
    r.t.push_back(t);
    for (int i = 0; i < kN; ++i) r.x.push_back(x[i]);
    y_out_.setConstant(std::nan(""));
    outputs(t, x, y_out_.data());
    for (int i = 0; i < kNout; ++i) r.y.push_back(y_out_[i]);
  }

  static int rhs_callback(double t, N_Vector y, N_Vector ydot, void* ud) {
    return static_cast<Simulator*>(ud)->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  }
  static int jac_callback(double t, N_Vector y, N_Vector, SUNMatrix J, void* ud, N_Vector, N_Vector, N_Vector) {
    return static_cast<Simulator*>(ud)->jacobian(t, N_VGetArrayPointer(y), SUNDenseMatrix_Data(J));
  }
  static int root_callback(double t, N_Vector y, double* g, void* ud) {
    auto* s = static_cast<Simulator*>(ud);
    int st = s->outputs(t, N_VGetArrayPointer(y), s->y_root_.data());
    if (st) return st;
    for (std::size_t i = 0; i < s->stops_.size(); ++i)
      g[i] = s->y_root_[s->stops_[i].first] - s->stops_[i].second.threshold;
    return 0;
  }
  // Projects each quaternion back onto the unit sphere, and the error estimate onto the
  // sphere's tangent space.
  static int projection_callback(double, N_Vector ycur, N_Vector corr, double, N_Vector err, void*) {
    const double* y = N_VGetArrayPointer(ycur);
    double* c = N_VGetArrayPointer(corr);
    double* e = err ? N_VGetArrayPointer(err) : nullptr;
    for (int i = 0; i < kN; ++i) c[i] = 0.0;
    for (int k : Model::kQuaternions) {
      double n = std::sqrt(y[k] * y[k] + y[k + 1] * y[k + 1] + y[k + 2] * y[k + 2] + y[k + 3] * y[k + 3]);
      if (!(n > 0.0)) return -1;
      double dot = 0.0;
      for (int i = 0; i < 4; ++i) {
        c[k + i] = y[k + i] / n - y[k + i];
        if (e) dot += e[k + i] * y[k + i] / n;
      }
      if (e)
        for (int i = 0; i < 4; ++i) e[k + i] -= dot * y[k + i] / n;
    }
    return 0;
  }
  static void error_callback(int, const char* module, const char* function, char* msg, void* ud) {
    auto* s = static_cast<Simulator*>(ud);
    s->cvode_message_ = std::string(module) + "::" + function + ": " + msg;
  }

  Params p_;
  SolverOptions opt_;
  InputFunction input_fn_;
  std::vector<std::pair<int, StopCondition>> stops_;
  std::vector<int> root_dirs_, root_info_;

  SunContext ctx_;
  SerialVector y_, ls_y_;
  DenseMatrix J_;
  DenseLinearSolver ls_;
  FixedPointSolver fixed_point_;
  CvodeMemory cv_;
  bool cvode_set_up_ = false;  // CVODE has taken its first step (and made its allocations)
  double t_ = 0.0;

  Eigen::Matrix<double, kNin == 0 ? 1 : kNin, 1> inputs_;
  Eigen::Matrix<double, kNu, kNu> M_;
  Eigen::Matrix<double, kNu, 1> f_, a_;
  Eigen::LLT<Eigen::Matrix<double, kNu, kNu>> llt_;
  Eigen::Matrix<double, kN, 1> xdot_;
  Eigen::Matrix<double, kNq, kNq> Kq_;
  Eigen::Matrix<double, kNq, kNu> Ku_;
  Eigen::Matrix<double, kNu, kN> Fx_;
  Eigen::Matrix<double, kNu, kNq> Maq_;
  Eigen::Matrix<double, kNz == 0 ? 1 : kNz, kN> Gx_;
  Eigen::Matrix<double, kNout, 1> y_out_, y_root_;
  char error_[256] = {0};
  std::string cvode_message_;
};

}  // namespace bikedyn
