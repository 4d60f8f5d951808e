// Integration of a kinematically constrained generated model (the no-slip bicycle) with
// CVODE. Besides the standard kernels the model provides velocity_constraint (A of A u = 0),
// constrained_dynamics (M, f and the bias c of A u' + c = 0), holonomic (h) and
// holonomic_jac_q, and the sizes kNuIndependent, kNuDependent, kNholonomic and
// kDependentCoordinates (generated/<model>/<model>.hpp).
//
// Coordinate partitioning: CVODE integrates x = [free coordinates, independent speeds]. Each
// evaluation
//   1. solves h(q) = 0 for the dependent coordinates by Newton's method, so the holonomic
//      constraint holds to rounding at every step, not merely to the integration tolerance;
//   2. solves A_dep u_dep = -A_ind u_ind by LU with partial pivoting (numerically: the
//      symbolic inverse of A_dep divides by pivots that vanish on the upright bicycle);
//   3. eliminates the constraint forces of M u' = f + A^T lambda with the null-space basis
//      T = [I; -A_dep^-1 A_ind]:  (T^T M T) u_ind' = T^T (f - M [0; A_dep^-1 c]).
// The Jacobian of this reduced ODE (for the Newton iteration only) is a forward difference
// quotient into preallocated storage (CVODE's own allocates at every evaluation); the
// bicycle is not stiff, so the default method is Adams-Moulton.
#pragma once

#include "model_info.hpp"
#include "simulator.hpp"
#include "sundials.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace bikedyn {

struct ConstrainedSolverOptions {
  double rtol = 1e-10;
  double atol = 1e-12;
  double max_step = 0.0;       // 0: unlimited
  long max_steps = 1000000;    // per call of advance()
  bool adams = true;           // false: BDF
  double holonomic_tol = 1e-13;  // |h| after the Newton iteration [m]
  int holonomic_iterations = 30;
};

template <class Model>
class ConstrainedSimulator {
 public:
  static constexpr int kNq = Model::kNq, kNu = Model::kNu;
  static constexpr int kNi = Model::kNuIndependent, kNd = Model::kNuDependent, kNh = Model::kNholonomic;
  static constexpr int kNf = kNq - kNh;  // free coordinates
  static constexpr int kN = kNf + kNi;   // CVODE's state
  static constexpr int kNin = Model::kNinputs, kNp = Model::kNp, kNout = Model::kNoutputs;
  static_assert(kNi + kNd == kNu, "independent and dependent speeds must make up all speeds");
  using State = Eigen::Matrix<double, kN, 1>;
  using Params = Eigen::Matrix<double, kNp, 1>;
  using Coordinates = Eigen::Matrix<double, kNq, 1>;
  using Speeds = Eigen::Matrix<double, kNu, 1>;
  // Inputs as a function of time and the full coordinates and speeds.
  using InputFunction = std::function<void(double t, const double* q, const double* u, double* inputs)>;
  // Diagnostics appended to the model's outputs in every recorded sample.
  static constexpr int kNdiag = 2;

  explicit ConstrainedSimulator(const Params& p, ConstrainedSolverOptions opt = {})
      : p_(p), opt_(opt), y_(kN, ctx_), ewt_(kN, ctx_), J_(kN, ctx_), ls_(y_, J_, ctx_),
        cv_(ctx_, opt.adams ? CV_ADAMS : CV_BDF) {
    inputs_.setZero();
    for (int i = 0, k = 0; i < kNq; ++i) {
      bool dependent = false;
      for (int d : Model::kDependentCoordinates) dependent |= d == i;
      if (!dependent) free_[k++] = i;
    }
    for (int i = 0; i < kN; ++i) y_.data()[i] = 0.0;
    check_flag(CVodeInit(cv_.get(), &ConstrainedSimulator::rhs_callback, 0.0, y_), "CVodeInit");
    check_flag(CVodeSetUserData(cv_.get(), this), "CVodeSetUserData");
    check_flag(CVodeSetLinearSolver(cv_.get(), ls_, J_), "CVodeSetLinearSolver");
    check_flag(CVodeSetJacFn(cv_.get(), &ConstrainedSimulator::jac_callback), "CVodeSetJacFn");
    check_flag(CVodeSetErrHandlerFn(cv_.get(), &ConstrainedSimulator::error_callback, this), "CVodeSetErrHandlerFn");
  }

  const Params& parameters() const { return p_; }
  void set_inputs(InputFunction f) { input_fn_ = std::move(f); }
  // Stops on a model output or on a coordinate or speed, by name.
  void add_stop(const StopCondition& s) { stops_.push_back({lookup(s.output), s}); }

  // ---- Constraints --------------------------------------------------------------------
  // Solves h(q) = 0 for the dependent coordinates by Newton's method from their values in
  // q. Returns false (q unchanged in the free coordinates) if it does not converge.
  bool solve_holonomic(double* q) {
    for (int it = 0; it < opt_.holonomic_iterations; ++it) {
      if (Model::holonomic(0.0, q, nullptr, nullptr, nullptr, p_.data(), h_.data()) != 0) return false;
      if (h_.cwiseAbs().maxCoeff() <= opt_.holonomic_tol) {
        // One more step drives |h| to rounding at no risk: Newton is quadratic here.
        if (Model::holonomic_jac_q(0.0, q, nullptr, nullptr, nullptr, p_.data(), Hq_.data()) != 0) return false;
        newton_step(q);
        return Model::holonomic(0.0, q, nullptr, nullptr, nullptr, p_.data(), h_.data()) == 0;
      }
      if (Model::holonomic_jac_q(0.0, q, nullptr, nullptr, nullptr, p_.data(), Hq_.data()) != 0) return false;
      newton_step(q);
    }
    return false;
  }

  // Fills the dependent speeds u[kNi..] from the independent ones: A_dep u_dep = -A_ind u_ind.
  // Returns 0, or 1 if A_dep is singular (the configuration does not fix them).
  int dependent_speeds(const double* q, double* u) {
    if (Model::velocity_constraint(0.0, q, u, nullptr, nullptr, p_.data(), A_.data()) != 0) return 1;
    lu_.compute(A_.template rightCols<kNd>());
    if (!(lu_.rcond() > 1e-12)) return 1;
    Eigen::Map<Speeds> um(u);
    um.template tail<kNd>() = -lu_.solve(A_.template leftCols<kNi>() * um.template head<kNi>());
    return 0;
  }

  // Full, consistent coordinates and speeds from CVODE's state (dependent coordinates start
  // from their last values).
  int complete(const double* x, double* q, double* u) {
    for (int k = 0; k < kNf; ++k) q[free_[k]] = x[k];
    for (int k = 0; k < kNh; ++k) q[Model::kDependentCoordinates[k]] = dependent_guess_[k];
    if (!solve_holonomic(q)) {
      std::snprintf(error_, sizeof error_, "the holonomic constraint has no solution near the last one");
      return 1;
    }
    for (int k = 0; k < kNh; ++k) dependent_guess_[k] = q[Model::kDependentCoordinates[k]];
    for (int i = 0; i < kNi; ++i) u[i] = x[kNf + i];
    if (dependent_speeds(q, u) != 0) {
      std::snprintf(error_, sizeof error_, "the velocity constraints do not fix the dependent speeds");
      return 1;
    }
    return 0;
  }

  // CVODE's state from full coordinates and independent speeds; solves the constraints
  // first (q's dependent coordinates are the Newton start). Throws if they have no solution.
  State consistent_state(Coordinates& q, Speeds& u) {
    for (int i = 0; i < kNq; ++i)
      if (!std::isfinite(q[i])) throw std::invalid_argument("initial coordinate " + std::string(Model::q_names()[i]) + " is not finite");
    for (int i = 0; i < kNi; ++i)
      if (!std::isfinite(u[i])) throw std::invalid_argument("initial speed " + std::string(Model::u_names()[i]) + " is not finite");
    if (!solve_holonomic(q.data()))
      throw std::invalid_argument("no configuration satisfies the holonomic constraint near the initial coordinates");
    if (dependent_speeds(q.data(), u.data()) != 0)
      throw std::invalid_argument("the velocity constraints do not fix the dependent speeds at the initial state");
    State x;
    for (int k = 0; k < kNf; ++k) x[k] = q[free_[k]];
    for (int i = 0; i < kNi; ++i) x[kNf + i] = u[i];
    for (int k = 0; k < kNh; ++k) dependent_guess_[k] = q[Model::kDependentCoordinates[k]];
    return x;
  }

  // ---- Right-hand side -----------------------------------------------------------------
  int rhs(double t, const double* x, double* xdot) {
    int s = complete(x, q_.data(), u_.data());
    if (s) return s;
    inputs_at(t, q_.data(), u_.data(), inputs_.data());
    s = Model::kinematics(t, q_.data(), u_.data(), nullptr, inputs_.data(), p_.data(), qdot_.data());
    if (s) return fail(s, t, "kinematics");
    s = Model::constrained_dynamics(t, q_.data(), u_.data(), nullptr, inputs_.data(), p_.data(), M_.data(),
                                    f_.data(), c_.data());
    if (s) return fail(s, t, "constrained dynamics");
    // lu_ holds A_dep, A_ holds A from dependent_speeds().
    T_.setZero();
    T_.template topRows<kNi>().setIdentity();
    T_.template bottomRows<kNd>() = -lu_.solve(A_.template leftCols<kNi>());
    sbias_.setZero();
    sbias_.template tail<kNd>() = -lu_.solve(c_);
    Mr_.noalias() = T_.transpose() * M_ * T_;
    rhs_full_ = f_;
    rhs_full_.noalias() -= M_ * sbias_;
    fr_.noalias() = T_.transpose() * rhs_full_;
    llt_.compute(Mr_);
    if (llt_.info() != Eigen::Success) {
      std::snprintf(error_, sizeof error_, "reduced mass matrix not positive definite at t = %.9g", t);
      return -1;
    }
    ud_ = llt_.solve(fr_);
    for (int k = 0; k < kNf; ++k) xdot[k] = qdot_[free_[k]];
    for (int i = 0; i < kNi; ++i) xdot[kNf + i] = ud_[i];
    return 0;
  }

  // Model outputs followed by the diagnostics |h(q)| (max) and |A u| (max).
  int outputs(double t, const double* x, double* y) {
    int s = complete(x, q_.data(), u_.data());
    if (s) return s;
    inputs_at(t, q_.data(), u_.data(), inputs_.data());
    s = Model::outputs(t, q_.data(), u_.data(), nullptr, inputs_.data(), p_.data(), y);
    if (s) return fail(s, t, "outputs");
    Model::holonomic(t, q_.data(), nullptr, nullptr, nullptr, p_.data(), h_.data());
    Model::velocity_constraint(t, q_.data(), nullptr, nullptr, nullptr, p_.data(), A_.data());
    y[kNout] = h_.cwiseAbs().maxCoeff();
    y[kNout + 1] = (A_ * u_).cwiseAbs().maxCoeff();
    return 0;
  }
  static std::vector<std::string> output_names() {
    auto v = table_names(Model::outputs_names());
    v.push_back("holonomic_residual");
    v.push_back("velocity_constraint_residual");
    return v;
  }
  static std::vector<std::string> state_names() {
    std::vector<std::string> v = table_names(Model::q_names());
    for (const auto& n : table_names(Model::u_names())) v.push_back(n);
    return v;
  }
  const char* last_error() const { return error_; }

  // ---- Integration ---------------------------------------------------------------------
  void prepare(const State& x0, double t0, double t_stop) {
    for (int i = 0; i < kN; ++i) {
      if (!std::isfinite(x0[i])) throw std::invalid_argument("initial state is not finite");
      y_.data()[i] = x0[i];
    }
    error_[0] = '\0';
    cvode_message_.clear();
    void* m = cv_.get();
    check_flag(CVodeReInit(m, t0, y_), "CVodeReInit");
    check_flag(CVodeSStolerances(m, opt_.rtol, opt_.atol), "CVodeSStolerances");
    check_flag(CVodeSetMaxNumSteps(m, opt_.max_steps), "CVodeSetMaxNumSteps");
    check_flag(CVodeSetMaxStep(m, opt_.max_step), "CVodeSetMaxStep");
    check_flag(CVodeSetStopTime(m, t_stop), "CVodeSetStopTime");
    check_flag(CVodeRootInit(m, static_cast<int>(stops_.size()),
                             stops_.empty() ? nullptr : &ConstrainedSimulator::root_callback),
               "CVodeRootInit");
    if (!stops_.empty()) {
      root_dirs_.resize(stops_.size());
      root_info_.resize(stops_.size());
      for (std::size_t i = 0; i < stops_.size(); ++i) root_dirs_[i] = stops_[i].second.direction;
      check_flag(CVodeSetRootDirection(m, root_dirs_.data()), "CVodeSetRootDirection");
      CVodeSetNoInactiveRootWarn(m);
    }
    t_ = t0;
    fd_rhs_evals_ = 0;
  }
  int advance(double t_out) { return CVode(cv_.get(), t_out, y_, &t_, CV_NORMAL); }
  double time() const { return t_; }
  const double* state() const { return y_.data(); }

  SolverStats stats() const {
    SolverStats s;
    void* m = cv_.get();
    CVodeGetNumSteps(m, &s.steps);
    CVodeGetNumRhsEvals(m, &s.rhs_evals);
    CVodeGetNumJacEvals(m, &s.jac_evals);
    s.fd_rhs_evals = fd_rhs_evals_;  // the difference Jacobian is this class's own
    CVodeGetNumErrTestFails(m, &s.error_test_fails);
    CVodeGetNumNonlinSolvIters(m, &s.newton_iters);
    CVodeGetNumNonlinSolvConvFails(m, &s.newton_conv_fails);
    CVodeGetNumGEvals(m, &s.root_evals);
    CVodeGetLastStep(m, &s.last_step);
    return s;
  }

  // Runs from x0 at t0 to t_end, sampling every dt_out: states are the full coordinates and
  // speeds, outputs the model's and the two constraint residuals. Keeps what was computed
  // when the solver fails or a stop condition fires.
  SimulationResult run(const State& x0, double t0, double t_end, double dt_out) {
    if (!(dt_out > 0.0) || !(t_end > t0)) throw std::invalid_argument("run: need t_end > t0 and dt_out > 0");
    SimulationResult r;
    r.n_state = kNq + kNu;
    r.n_outputs = kNout + kNdiag;
    r.state_names = state_names();
    r.output_names = output_names();
    const std::size_t n_samples = static_cast<std::size_t>(std::ceil((t_end - t0) / dt_out)) + 2;
    r.t.reserve(n_samples);
    r.x.reserve(n_samples * r.n_state);
    r.y.reserve(n_samples * r.n_outputs);
    prepare(x0, t0, t_end);
    record(r, t0, y_.data());
    for (long k = 1;; ++k) {
      const double t_out = std::min(t0 + static_cast<double>(k) * dt_out, t_end);
      const int flag = advance(t_out);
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
        int fired = -1;
        if (CVodeGetRootInfo(cv_.get(), root_info_.data()) >= 0)
          for (std::size_t i = 0; i < stops_.size(); ++i)
            if (root_info_[i] != 0) fired = static_cast<int>(i);
        r.stop = StopKind::kCondition;
        r.message = fired >= 0 ? stops_[fired].second.reason + " (" + stops_[fired].second.output + " = " +
                                     std::to_string(stops_[fired].second.threshold) + " at t = " +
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
    return r;
  }

 private:
  void newton_step(double* q) {
    for (int a = 0; a < kNh; ++a)
      for (int b = 0; b < kNh; ++b) Hd_(a, b) = Hq_(a, Model::kDependentCoordinates[b]);
    const Eigen::Matrix<double, kNh, 1> dq = Hd_.partialPivLu().solve(h_);
    for (int b = 0; b < kNh; ++b) q[Model::kDependentCoordinates[b]] -= dq[b];
  }

  void inputs_at(double t, const double* q, const double* u, double* in) const {
    for (int i = 0; i < kNin; ++i) in[i] = 0.0;
    if (input_fn_) input_fn_(t, q, u, in);
  }

  int fail(int status, double t, const char* what) {
    std::snprintf(error_, sizeof error_, "%s kernel returned %d (not finite) at t = %.9g", what, status, t);
    return status;
  }

  // Index into [outputs, q, u] of a stop condition's variable.
  static int lookup(const std::string& name) {
    const auto outs = table_names(Model::outputs_names());
    for (int i = 0; i < kNout; ++i)
      if (outs[i] == name) return i;
    const auto states = state_names();
    for (int i = 0; i < kNq + kNu; ++i)
      if (states[i] == name) return kNout + kNdiag + i;
    std::string all;
    for (const auto& o : outs) all += o + ", ";
    for (const auto& s : states) all += s + ", ";
    throw std::invalid_argument("model " + std::string(Model::kName) + " has no output, coordinate or speed named '" +
                                name + "'; expected one of: " + all.substr(0, all.size() - 2));
  }

  void record(SimulationResult& r, double t, const double* x) {
    r.t.push_back(t);
    y_out_.setConstant(std::nan(""));
    const int s = outputs(t, x, y_out_.data());
    for (int i = 0; i < kNq; ++i) r.x.push_back(s ? std::nan("") : q_[i]);
    for (int i = 0; i < kNu; ++i) r.x.push_back(s ? std::nan("") : u_[i]);
    for (int i = 0; i < kNout + kNdiag; ++i) r.y.push_back(y_out_[i]);
  }

  static int rhs_callback(double t, N_Vector y, N_Vector ydot, void* ud) {
    return static_cast<ConstrainedSimulator*>(ud)->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  }
  // Forward differences, column by column, with CVODE's step: sqrt(eps) max(|x_j|, 1/w_j)
  // for the error weights w of the current tolerances.
  int difference_jacobian(double t, const double* x, const double* fx, double* J) {
    if (CVodeGetErrWeights(cv_.get(), ewt_) < 0) return -1;
    const double* w = N_VGetArrayPointer(ewt_);
    for (int j = 0; j < kN; ++j) xp_[j] = x[j];
    for (int j = 0; j < kN; ++j) {
      const double h = 1.4901161193847656e-08 * std::max(std::fabs(x[j]), 1.0 / w[j]);
      xp_[j] = x[j] + h;
      const int s = rhs(t, xp_.data(), fp_.data());
      ++fd_rhs_evals_;
      xp_[j] = x[j];
      if (s) return s;
      for (int i = 0; i < kN; ++i) J[j * kN + i] = (fp_[i] - fx[i]) / h;
    }
    return 0;
  }

  static int jac_callback(double t, N_Vector y, N_Vector fy, SUNMatrix J, void* ud, N_Vector, N_Vector, N_Vector) {
    return static_cast<ConstrainedSimulator*>(ud)->difference_jacobian(t, N_VGetArrayPointer(y), N_VGetArrayPointer(fy),
                                                                       SUNDenseMatrix_Data(J));
  }
  static int root_callback(double t, N_Vector y, double* g, void* ud) {
    auto* s = static_cast<ConstrainedSimulator*>(ud);
    int st = s->outputs(t, N_VGetArrayPointer(y), s->y_root_.data());
    if (st) return st;
    for (int i = 0; i < kNq; ++i) s->y_root_[kNout + kNdiag + i] = s->q_[i];
    for (int i = 0; i < kNu; ++i) s->y_root_[kNout + kNdiag + kNq + i] = s->u_[i];
    for (std::size_t i = 0; i < s->stops_.size(); ++i)
      g[i] = s->y_root_[s->stops_[i].first] - s->stops_[i].second.threshold;
    return 0;
  }
  static void error_callback(int, const char* module, const char* function, char* msg, void* ud) {
    static_cast<ConstrainedSimulator*>(ud)->cvode_message_ = std::string(module) + "::" + function + ": " + msg;
  }

  Params p_;
  ConstrainedSolverOptions opt_;
  InputFunction input_fn_;
  std::vector<std::pair<int, StopCondition>> stops_;
  std::vector<int> root_dirs_, root_info_;
  std::array<int, kNf> free_{};
  std::array<double, kNh> dependent_guess_{};

  SunContext ctx_;
  SerialVector y_, ewt_;
  DenseMatrix J_;
  DenseLinearSolver ls_;
  CvodeMemory cv_;
  double t_ = 0.0;
  long fd_rhs_evals_ = 0;

  Eigen::Matrix<double, kNin == 0 ? 1 : kNin, 1> inputs_;
  Coordinates q_ = Coordinates::Zero(), qdot_;
  Speeds u_ = Speeds::Zero(), f_, sbias_, rhs_full_;
  Eigen::Matrix<double, kNh, 1> h_;
  Eigen::Matrix<double, kNh, kNq> Hq_;
  Eigen::Matrix<double, kNh, kNh> Hd_;
  Eigen::Matrix<double, kNd, kNu> A_;
  Eigen::Matrix<double, kNd, 1> c_;
  Eigen::PartialPivLU<Eigen::Matrix<double, kNd, kNd>> lu_;
  Eigen::Matrix<double, kNu, kNu> M_;
  Eigen::Matrix<double, kNu, kNi> T_;
  Eigen::Matrix<double, kNi, kNi> Mr_;
  Eigen::Matrix<double, kNi, 1> fr_, ud_;
  Eigen::LLT<Eigen::Matrix<double, kNi, kNi>> llt_;
  Eigen::Matrix<double, kN, 1> xp_, fp_;
  Eigen::Matrix<double, kNout + kNdiag, 1> y_out_;
  Eigen::Matrix<double, kNout + kNdiag + kNq + kNu, 1> y_root_;
  char error_[256] = {0};
  std::string cvode_message_;
};

}  // namespace bikedyn
