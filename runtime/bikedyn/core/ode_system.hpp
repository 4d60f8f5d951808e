// The system of an unconstrained generated model: its right-hand side, exact Jacobian,
// input Jacobian and outputs, evaluated from the generated kernels. It knows nothing of
// any integrator: CVODE (integrate/cvode_integrator.hpp), the real-time stepper, the
// linearisation and the steady-state solvers all evaluate the model through it.
//
// State x = [q, u, z]:  q' = N(q) u,  M(q) u' = f(t, q, u, z, inputs),  z' = g(...).
// Everything is allocated in the constructor; no member function allocates
// (tests/kernels/test_allocations.cpp counts).
#pragma once

#include "bikedyn/core/model_info.hpp"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace bikedyn {

template <class ModelT>
class OdeSystem {
 public:
  using Model = ModelT;
  static constexpr int kNq = Model::kNq, kNu = Model::kNu, kNz = Model::kNz;
  static constexpr int kN = kNq + kNu + kNz;  // the integrated state
  static constexpr int kNin = Model::kNinputs, kNp = Model::kNp, kNout = Model::kNoutputs;
  static constexpr int kNrecorded = kN;       // what a sample records: the whole state
  static constexpr bool kExactJacobian = true;
  static constexpr bool kProjects = Model::kNquaternions > 0;
  using State = Eigen::Matrix<double, kN, 1>;
  using Params = Eigen::Matrix<double, kNp, 1>;
  using Jacobian = Eigen::Matrix<double, kN, kN>;
  // Inputs as a function of time and state; must not allocate if the evaluation is to be
  // allocation-free. The default is zero inputs.
  using InputFunction = std::function<void(double t, const double* x, double* inputs)>;

  // Implicit from the parameters, so that an integrator of the system can be built from them.
  OdeSystem(const Params& p) : p_(p) {  // NOLINT(google-explicit-constructor)
    update_terms();
    // Scratch starts at zero, so that a copy of a fresh system copies defined values.
    inputs_.setZero();
    M_.setZero();
    f_.setZero();
    a_.setZero();
    llt_.compute(Eigen::Matrix<double, kNu, kNu>::Identity());
    xdot_.setZero();
    Kq_.setZero();
    Ku_.setZero();
    Fx_.setZero();
    Fa_.setZero();
    Maq_.setZero();
    Gx_.setZero();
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
    int s = Model::step_terms(t, q, u, z, inputs_.data(), p_.data(), terms_.data(), M_.data(), f_.data(), xdot,
                              kNz > 0 ? xdot + kNq + kNu : nullptr);
    if (s) return fail(s, t, "step terms (M, f, q', z')", x);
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
  // Inputs are held fixed (a feedback law's own derivative is not included). x' at (t, x)
  // is computed on the way: last_rates().
  int jacobian(double t, const double* x, double* J) {
    Eigen::Map<Jacobian> Jm(J);
    int s = rhs(t, x, xdot_.data());  // leaves M, its factorisation and a = u' current
    if (s) return s;
    const double* q = x;
    const double* u = x + kNq;
    const double* z = x + kNq + kNu;
    // The kernel writes the structural non-zeros only (the header's "Jacobian sparsity"):
    // its arrays were zeroed in the constructor and nothing else writes into them.
    s = Model::step_jacobians_nonzeros(t, q, u, z, inputs_.data(), p_.data(), terms_.data(), a_.data(), Kq_.data(), Ku_.data(),
                                       Fx_.data(), kNz > 0 ? Gx_.data() : nullptr, Maq_.data());
    if (s) return fail(s, t, "step Jacobians", x);
    Jm.setZero();
    Jm.template block<kNq, kNq>(0, 0) = Kq_;
    Jm.template block<kNq, kNu>(0, kNq) = Ku_;
    // df/dx - [d(Ma)/dq 0 0] in a buffer of its own: Fx_ keeps the kernel's zeros.
    Fa_ = Fx_;
    Fa_.template leftCols<kNq>() -= Maq_;
    Jm.template middleRows<kNu>(kNq) = llt_.solve(Fa_);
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
      s = Model::forcing_jac_inputs(t, q, u, z, inputs_.data(), p_.data(), terms_.data(), Fin.data());
      s = s ? s : Model::relaxation_jac_inputs(t, q, u, z, inputs_.data(), p_.data(), terms_.data(), Gin.data());
      if (s) return fail(s, t, "input Jacobian", x);
      Bm.setZero();
      Bm.template middleRows<kNu>(kNq) = llt_.solve(Fin);
      if constexpr (kNz > 0) Bm.template bottomRows<kNz>() = Gin;
    }
    return 0;
  }

  int outputs(double t, const double* x, double* y) {
    inputs_at(t, x, inputs_.data());
    int s = Model::outputs(t, x, x + kNq, x + kNq + kNu, inputs_.data(), p_.data(), terms_.data(), y);
    return s ? fail(s, t, "outputs", x) : 0;
  }

  // What a sample records of the state x: here the state itself.
  int recorded_state(double, const double* x, double* out) {
    for (int i = 0; i < kN; ++i) out[i] = x[i];
    return 0;
  }

  const char* last_error() const { return error_; }
  // x' at the state of the last jacobian() call, computed on the way.
  const double* last_rates() const { return xdot_.data(); }

  // Scales every quaternion of x to unit norm; returns false if one has zero norm.
  static bool normalise(double* x) {
    for (int k : Model::kQuaternions) {
      double n = std::sqrt(x[k] * x[k] + x[k + 1] * x[k + 1] + x[k + 2] * x[k + 2] + x[k + 3] * x[k + 3]);
      if (!(n > 0.0) || !std::isfinite(n)) return false;
      for (int i = 0; i < 4; ++i) x[k + i] /= n;
    }
    return true;
  }

  // The correction that projects each quaternion of y back onto the unit sphere, and the
  // error estimate err (may be NULL) projected onto the sphere's tangent space, for an
  // integrator's projection step. Returns -1 if a quaternion has zero norm.
  static int project(const double* y, double* corr, double* err) {
    for (int i = 0; i < kN; ++i) corr[i] = 0.0;
    for (int k : Model::kQuaternions) {
      double n = std::sqrt(y[k] * y[k] + y[k + 1] * y[k + 1] + y[k + 2] * y[k + 2] + y[k + 3] * y[k + 3]);
      if (!(n > 0.0)) return -1;
      double dot = 0.0;
      for (int i = 0; i < 4; ++i) {
        corr[k + i] = y[k + i] / n - y[k + i];
        if (err) dot += err[k + i] * y[k + i] / n;
      }
      if (err)
        for (int i = 0; i < 4; ++i) err[k + i] -= dot * y[k + i] / n;
    }
    return 0;
  }

  // Names of the integrated state, of what a sample records, and of the outputs.
  static std::vector<std::string> state_names() { return ModelInfo<Model>::state_names(); }
  static std::vector<std::string> recorded_names() { return state_names(); }
  static std::vector<std::string> output_names() { return table_names(Model::outputs_names()); }

 private:
  // Non-finite terms (e.g. of a zero mass that a term divides by) are not an error here:
  // they make every kernel that reads them report a non-finite result, as the parameters
  // themselves did when the kernels computed the terms.
  void update_terms() { Model::parameter_terms(p_.data(), terms_.data()); }

  // A kernel reports a non-finite result: name the first non-finite state, which is the
  // usual cause, so the message says which input made it so.
  int fail(int status, double t, const char* what, const double* x) {
    for (int i = 0; i < kN; ++i)
      if (!std::isfinite(x[i])) {
        std::snprintf(error_, sizeof error_, "%s: state %s is not finite at t = %.9g", what,
                      ModelInfo<Model>::state_name(i), t);
        return status;
      }
    for (int i = 0; i < kNin; ++i)
      if (!std::isfinite(inputs_[i])) {
        std::snprintf(error_, sizeof error_, "%s: input %s is not finite at t = %.9g", what,
                      Model::inputs_names()[i], t);
        return status;
      }
    std::snprintf(error_, sizeof error_, "%s kernel returned %d (a result is not finite) at t = %.9g", what,
                  status, t);
    return status;
  }

  Params p_;
  std::array<double, Model::kNtermsStorage> terms_{};
  InputFunction input_fn_;
  Eigen::Matrix<double, kNin == 0 ? 1 : kNin, 1> inputs_;
  Eigen::Matrix<double, kNu, kNu> M_;
  Eigen::Matrix<double, kNu, 1> f_, a_;
  Eigen::LLT<Eigen::Matrix<double, kNu, kNu>> llt_;
  Eigen::Matrix<double, kN, 1> xdot_;
  Eigen::Matrix<double, kNq, kNq> Kq_;
  Eigen::Matrix<double, kNq, kNu> Ku_;
  Eigen::Matrix<double, kNu, kN> Fx_, Fa_;
  Eigen::Matrix<double, kNu, kNq> Maq_;
  Eigen::Matrix<double, kNz == 0 ? 1 : kNz, kN> Gx_;
  char error_[256] = {0};
};

}  // namespace bikedyn
