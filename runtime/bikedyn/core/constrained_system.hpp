// The system of a kinematically constrained generated model (the no-slip bicycle): an
// ODE in the free coordinates and independent speeds, evaluated from the kernels. Besides
// the standard kernels the model provides velocity_constraint (A of A u = 0),
// constrained_dynamics (M, f and the bias c of A u' + c = 0), holonomic (h) and
// holonomic_jac_q, and the sizes kNuIndependent, kNuDependent, kNholonomic and
// kDependentCoordinates (generated/<model>/<model>.hpp). It knows nothing of any integrator.
//
// Coordinate partitioning: the integrated state is x = [free coordinates, independent
// speeds]. Each evaluation
//   1. solves h(q) = 0 for the dependent coordinates by Newton's method, so the holonomic
//      constraint holds to rounding at every step, not merely to the integration tolerance;
//   2. solves A_dep u_dep = -A_ind u_ind by LU with partial pivoting (numerically: the
//      symbolic inverse of A_dep divides by pivots that vanish on the upright bicycle);
//   3. eliminates the constraint forces of M u' = f + A^T lambda with the null-space basis
//      T = [I; -A_dep^-1 A_ind]:  (T^T M T) u_ind' = T^T (f - M [0; A_dep^-1 c]).
// There is no exact Jacobian of this reduced ODE (it would need derivatives of A_dep^-1):
// an integrator forms a difference quotient (kExactJacobian = false).
#pragma once

#include "bikedyn/core/model_info.hpp"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace bikedyn {

struct ConstraintOptions {
  double holonomic_tol = 1e-13;  // |h| after the Newton iteration [m]
  int holonomic_iterations = 30;
};

template <class ModelT>
class ConstrainedSystem {
 public:
  using Model = ModelT;
  static constexpr int kNq = Model::kNq, kNu = Model::kNu;
  static constexpr int kNi = Model::kNuIndependent, kNd = Model::kNuDependent, kNh = Model::kNholonomic;
  static constexpr int kNf = kNq - kNh;  // free coordinates
  static constexpr int kN = kNf + kNi;   // the integrated state
  static constexpr int kNin = Model::kNinputs, kNp = Model::kNp;
  // Diagnostics appended to the model's outputs: |h(q)| (max) and |A u| (max).
  static constexpr int kNdiag = 2;
  static constexpr int kNout = Model::kNoutputs + kNdiag;
  static constexpr int kNrecorded = kNq + kNu;  // a sample records all coordinates and speeds
  static constexpr bool kExactJacobian = false;
  static constexpr bool kProjects = false;
  static_assert(kNi + kNd == kNu, "independent and dependent speeds must make up all speeds");
  using State = Eigen::Matrix<double, kN, 1>;
  using Params = Eigen::Matrix<double, kNp, 1>;
  using Jacobian = Eigen::Matrix<double, kN, kN>;
  using Coordinates = Eigen::Matrix<double, kNq, 1>;
  using Speeds = Eigen::Matrix<double, kNu, 1>;
  // Inputs as a function of time and the full coordinates and speeds.
  using InputFunction = std::function<void(double t, const double* q, const double* u, double* inputs)>;

  // Implicit from the parameters, so that an integrator of the system can be built from them.
  ConstrainedSystem(const Params& p, ConstraintOptions opt = {}) : p_(p), opt_(opt) {  // NOLINT(google-explicit-constructor)
    // Scratch starts at zero, so that a copy of a fresh system copies defined values.
    inputs_.setZero();
    qdot_.setZero();
    f_.setZero();
    sbias_.setZero();
    rhs_full_.setZero();
    h_.setZero();
    Hq_.setZero();
    Hd_.setZero();
    A_.setZero();
    c_.setZero();
    lu_.compute(Eigen::Matrix<double, kNd, kNd>::Identity());
    M_.setZero();
    T_.setZero();
    Mr_.setZero();
    fr_.setZero();
    ud_.setZero();
    llt_.compute(Eigen::Matrix<double, kNi, kNi>::Identity());
    update_terms();
    for (int i = 0, k = 0; i < kNq; ++i) {
      bool dependent = false;
      for (int d : Model::kDependentCoordinates) dependent |= d == i;
      if (!dependent) free_[k++] = i;
    }
  }

  static const char* name() { return Model::kName; }
  const Params& parameters() const { return p_; }
  // The parameters and their terms (Model::parameter_terms, "Parameter terms" in the
  // model's header) change together: p_ is private and this is the only way to change it
  // after construction, so no kernel ever sees terms of other parameters.
  void set_parameters(const Params& p) {
    p_ = p;
    update_terms();
  }
  // The parameter terms of parameters(), which every kernel call of the system passes.
  const double* terms() const { return terms_.data(); }
  void set_inputs(InputFunction f) { input_fn_ = std::move(f); }

  // ---- Constraints --------------------------------------------------------------------
  // Solves h(q) = 0 for the dependent coordinates by Newton's method from their values in
  // q. Returns false (q unchanged in the free coordinates) if it does not converge.
  bool solve_holonomic(double* q) {
    for (int it = 0; it < opt_.holonomic_iterations; ++it) {
      if (Model::holonomic(0.0, q, nullptr, nullptr, nullptr, p_.data(), terms_.data(), h_.data()) != 0) return false;
      if (h_.cwiseAbs().maxCoeff() <= opt_.holonomic_tol) {
        // One more step drives |h| to rounding at no risk: Newton is quadratic here.
        if (Model::holonomic_jac_q(0.0, q, nullptr, nullptr, nullptr, p_.data(), terms_.data(), Hq_.data()) != 0) return false;
        newton_step(q);
        return Model::holonomic(0.0, q, nullptr, nullptr, nullptr, p_.data(), terms_.data(), h_.data()) == 0;
      }
      if (Model::holonomic_jac_q(0.0, q, nullptr, nullptr, nullptr, p_.data(), terms_.data(), Hq_.data()) != 0) return false;
      newton_step(q);
    }
    return false;
  }

  // Fills the dependent speeds u[kNi..] from the independent ones: A_dep u_dep = -A_ind u_ind.
  // Returns 0, or 1 if A_dep is singular (the configuration does not fix them).
  int dependent_speeds(const double* q, double* u) {
    if (Model::velocity_constraint(0.0, q, u, nullptr, nullptr, p_.data(), terms_.data(), A_.data()) != 0) return 1;
    lu_.compute(A_.template rightCols<kNd>());
    if (!(lu_.rcond() > 1e-12)) return 1;
    Eigen::Map<Speeds> um(u);
    um.template tail<kNd>() = -lu_.solve(A_.template leftCols<kNi>() * um.template head<kNi>());
    return 0;
  }

  // Full, consistent coordinates and speeds from the integrated state (dependent
  // coordinates start from their last values).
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

  // The integrated state from full coordinates and independent speeds; solves the
  // constraints first (q's dependent coordinates are the Newton start). Throws if they have
  // no solution.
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

  // ---- Evaluation ----------------------------------------------------------------------
  int rhs(double t, const double* x, double* xdot) {
    int s = complete(x, q_.data(), u_.data());
    if (s) return s;
    inputs_at(t, q_.data(), u_.data(), inputs_.data());
    for (int i = 0; i < kNin; ++i)
      if (!std::isfinite(inputs_[i])) {
        std::snprintf(error_, sizeof error_, "input %s is not finite at t = %.9g", Model::inputs_names()[i], t);
        return -1;
      }
    s = Model::kinematics(t, q_.data(), u_.data(), nullptr, inputs_.data(), p_.data(), terms_.data(), qdot_.data());
    if (s) return fail(s, t, "kinematics");
    s = Model::constrained_dynamics(t, q_.data(), u_.data(), nullptr, inputs_.data(), p_.data(), terms_.data(), M_.data(),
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
    s = Model::outputs(t, q_.data(), u_.data(), nullptr, inputs_.data(), p_.data(), terms_.data(), y);
    if (s) return fail(s, t, "outputs");
    Model::holonomic(t, q_.data(), nullptr, nullptr, nullptr, p_.data(), terms_.data(), h_.data());
    Model::velocity_constraint(t, q_.data(), nullptr, nullptr, nullptr, p_.data(), terms_.data(), A_.data());
    y[Model::kNoutputs] = h_.cwiseAbs().maxCoeff();
    y[Model::kNoutputs + 1] = (A_ * u_).cwiseAbs().maxCoeff();
    return 0;
  }

  // What a sample records of x: all coordinates, then all speeds.
  int recorded_state(double, const double* x, double* out) {
    const int s = complete(x, q_.data(), u_.data());
    if (s) return s;
    for (int i = 0; i < kNq; ++i) out[i] = q_[i];
    for (int i = 0; i < kNu; ++i) out[kNq + i] = u_[i];
    return 0;
  }

  // No quaternions: nothing to normalise or project.
  static bool normalise(double*) { return true; }
  static int project(const double*, double* corr, double*) {
    for (int i = 0; i < kN; ++i) corr[i] = 0.0;
    return 0;
  }

  // Names of the integrated state (free coordinates, independent speeds), of what a
  // sample records (all coordinates and speeds), and of the outputs with the diagnostics.
  static std::vector<std::string> state_names() {
    std::vector<std::string> v;
    for (int i = 0; i < kNq; ++i) {
      bool dependent = false;
      for (int d : Model::kDependentCoordinates) dependent |= d == i;
      if (!dependent) v.emplace_back(Model::q_names()[i]);
    }
    for (int i = 0; i < kNi; ++i) v.emplace_back(Model::u_names()[i]);
    return v;
  }
  static std::vector<std::string> recorded_names() {
    std::vector<std::string> v = table_names(Model::q_names());
    for (const auto& n : table_names(Model::u_names())) v.push_back(n);
    return v;
  }
  static std::vector<std::string> output_names() {
    auto v = table_names(Model::outputs_names());
    v.push_back("holonomic_residual");
    v.push_back("velocity_constraint_residual");
    return v;
  }
  const char* last_error() const { return error_; }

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
    std::snprintf(error_, sizeof error_, "%s kernel returned %d (a result is not finite) at t = %.9g", what,
                  status, t);
    return status;
  }

  // Non-finite terms are not an error here: every kernel that reads them reports a
  // non-finite result, as it did when it computed them from the parameters itself.
  void update_terms() { Model::parameter_terms(p_.data(), terms_.data()); }

  Params p_;
  std::array<double, Model::kNtermsStorage> terms_{};
  ConstraintOptions opt_;
  InputFunction input_fn_;
  std::array<int, kNf> free_{};
  std::array<double, kNh> dependent_guess_{};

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
  char error_[256] = {0};
};

}  // namespace bikedyn
