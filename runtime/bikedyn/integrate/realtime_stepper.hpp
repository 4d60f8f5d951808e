// A fixed-step integrator for real-time loops (a 1 kHz simulator, a hardware-in-the-loop
// rig): no heap, no exceptions, the same work every step. It is the two-stage Rosenbrock
// method ROS2 (Verwer, Spee, Blom and Hundsdorfer, SIAM J. Sci. Comput. 20, 1999), second
// order and L-stable, with the generated exact Jacobian:
//
//   W = I - gamma h J(t_n, x_n),  gamma = 1 + 1/sqrt(2)
//   W k1 = f(t_n, x_n)
//   W k2 = f(t_n + h, x_n + h k1) - 2 k1
//   x_{n+1} = x_n + h (3/2 k1 + 1/2 k2)
//
// L-stability keeps the stiff tyre modes (vertical damping, slip relaxation) stable at any
// step, so the step is chosen for accuracy of the motion, not for the tyres' stiffness.
// Each step costs one Jacobian (which yields the first right-hand side), one LU of the
// fixed-size W and one more right-hand side; the
// quaternions are scaled back to unit norm after every step. Inputs are held constant
// over a step (a zero-order hold, as a control loop delivers them).
#pragma once

#include "bikedyn/core/head_cues.hpp"
#include "bikedyn/core/ode_system.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <utility>

namespace bikedyn {

// System: an unconstrained system with an exact Jacobian (OdeSystem<Model>).
template <class SystemT>
class RealTimeStepper {
 public:
  using System = SystemT;
  static_assert(System::kExactJacobian, "the real-time stepper needs the system's exact Jacobian");
  static constexpr int kN = System::kN, kNin = System::kNin, kNp = System::kNp;
  using State = typename System::State;
  using Params = typename System::Params;

  // Status codes of step(): 0 ok, else the kernel's status (>0) or kSingular.
  static constexpr int kSingular = -100;

  explicit RealTimeStepper(System system) : sys_(std::move(system)) {
    x_.setZero();
    in_.setZero();
    // The held inputs reach the model through the system's input function; the lambda
    // captures one pointer, so std::function stores it without allocating.
    sys_.set_inputs([this](double, const double*, double* w) {
      for (int i = 0; i < kNin; ++i) w[i] = in_[i];
    });
  }
  RealTimeStepper(const RealTimeStepper&) = delete;
  RealTimeStepper& operator=(const RealTimeStepper&) = delete;

  // Sets the state; quaternions are scaled to unit norm. Returns false if one has zero norm.
  bool reset(const State& x, double t = 0.0) {
    x_ = x;
    t_ = t;
    return System::normalise(x_.data());
  }

  // Advances by h with the inputs held at `inputs` (kNinputs values; NULL means zero).
  // On failure the state is left at the start of the step.
  int step(double h, const double* inputs) {
    for (int i = 0; i < kNin; ++i) in_[i] = inputs ? inputs[i] : 0.0;
    int s = sys_.jacobian(t_, x_.data(), J_.data());  // evaluates f(t_n, x_n) on the way
    if (s) return s;
    f_ = Eigen::Map<const State>(sys_.last_rates());
    W_.noalias() = -(kGamma * h) * J_;
    W_.diagonal().array() += 1.0;
    lu_.compute(W_);
    if (!(std::fabs(lu_.determinant()) > 0.0)) return kSingular;
    k1_ = lu_.solve(f_);
    x2_ = x_ + h * k1_;
    s = sys_.rhs(t_ + h, x2_.data(), f_.data());
    if (s) return s;
    f_ -= 2.0 * k1_;
    k2_ = lu_.solve(f_);
    x_ += h * (1.5 * k1_ + 0.5 * k2_);
    System::normalise(x_.data());
    t_ += h;
    return 0;
  }

  const State& state() const { return x_; }
  double time() const { return t_; }
  // The model's outputs at the current state and last inputs.
  int outputs(double* y) { return sys_.outputs(t_, x_.data(), y); }
  // The rider-head cueing signals at the current state and last inputs (models with the
  // head_cues kernel; see core/head_cues.hpp): after a step, the signals at its end. One
  // right-hand side and the kernel; no heap, no throw.
  int head_cues(double* cues) { return bikedyn::head_cues(sys_, t_, x_.data(), cues); }
  const char* last_error() const { return sys_.last_error(); }
  System& system() { return sys_; }

 private:
  static constexpr double kGamma = 1.0 + 0.70710678118654752440;

  System sys_;
  State x_, x2_, f_, k1_, k2_;
  typename System::Jacobian J_, W_;
  Eigen::PartialPivLU<typename System::Jacobian> lu_;
  Eigen::Matrix<double, kNin == 0 ? 1 : kNin, 1> in_;
  double t_ = 0.0;
};

}  // namespace bikedyn
