// The no-slip Whipple bicycle (generated/whipple, from generator/models/whipple.cpp) in the
// runtime: its parameter vector from a BicycleParameters set, the benchmark matrices of
// Meijaard et al. (2007) eq. (2.1) from the generated kernel, and the initial states of
// straight running with a perturbation.
//
// Axes are the benchmark's (x forward, y right, z down): roll and steer are positive to
// the right, and the forward speed is v = -rR (pitch rate + rear wheel rate).
#pragma once

#include "bikedyn/vehicles/whipple/benchmark_linear.hpp"
#include "bikedyn/io/bicycle_parameters.hpp"
#include "bikedyn/core/constrained_system.hpp"
#include "bikedyn/integrate/cvode_integrator.hpp"
#include "bikedyn/core/model_info.hpp"

#include "whipple.hpp"

#include <array>
#include <cmath>
#include <utility>
#include <stdexcept>
#include <string>

namespace bikedyn {

using WhippleModel = models::Whipple;
using WhippleSystem = ConstrainedSystem<WhippleModel>;
using WhippleSimulator = CvodeIntegrator<WhippleSystem>;

// The no-slip bicycle is not stiff: Adams-Moulton with Newton on the difference Jacobian,
// tight tolerances (the benchmark's Figure 4 to 1e-10).
inline SolverOptions whipple_solver_options() {
  SolverOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.method = SolverOptions::Method::kAdams;
  return o;
}

// The model's parameter vector: every parameter of the model is a BicycleParameters field
// under the same name.
inline WhippleSystem::Params whipple_parameters(const BicycleParameters& b) {
  WhippleSystem::Params p;
  for (int i = 0; i < WhippleModel::kNp; ++i) p[i] = b[WhippleModel::p_names()[i]];
  return p;
}

// A wheel of zero radius (a skate; validate() allows it only without a polar moment) is
// evaluated at this radius: the kernel divides by the radius (Iyy/r, and r/r in the front
// geometry), 0/0 at r = 0, while the matrices are continuous there; at 1e-100 every term in r
// is below rounding and r^2 is still a normal double. tests/runtime/test_bicycle_files.cpp checks the
// two-mass skate against the closed form.
constexpr double kSkateRadius = 1e-100;

inline BenchmarkMatrices whipple_benchmark_matrices(const WhippleSystem::Params& p_in) {
  WhippleSystem::Params p = p_in;
  using P = WhippleModel::P;
  for (auto [r, Iyy] : {std::pair<int, int>{P::rR, P::IRyy}, {P::rF, P::IFyy}})
    if (p[r] == 0.0) {
      if (p[Iyy] != 0.0)
        throw std::invalid_argument("whipple benchmark_matrices: a wheel of zero radius must have no polar moment");
      p[r] = kSkateRadius;
    }
  BenchmarkMatrices b;
  std::array<double, WhippleModel::kNtermsStorage> terms{};
  WhippleModel::parameter_terms(p.data(), terms.data());
  if (WhippleModel::benchmark_matrices(0.0, nullptr, nullptr, nullptr, nullptr, p.data(), terms.data(), b.M.data(),
                                       b.C1.data(), b.K0.data(), b.K2.data()) != 0)
    throw std::invalid_argument("whipple benchmark_matrices: a matrix entry is not finite for these parameters");
  b.g = p[ModelInfo<WhippleModel>::p("g")];
  return b;
}
// The benchmark matrices of a bicycle, refused unless the mass matrix M of the linearised
// equations is positive definite (a measured inertia may break the triangle inequality; the
// equations stay well posed while M does).
inline BenchmarkMatrices whipple_benchmark_matrices(const BicycleParameters& b) {
  const BenchmarkMatrices m = whipple_benchmark_matrices(whipple_parameters(b));
  require_positive_definite(m.M, "the mass matrix M of the linearised no-slip equations (Meijaard et al. 2007, eq. 2.1)", b);
  return m;
}

// The reduced mass matrix T^T M T of the nonlinear no-slip model on its independent speeds
// (roll, rear wheel and steer rates) at the upright configuration, as ConstrainedSystem forms
// it; it depends on the configuration only.
inline Eigen::Matrix<double, WhippleModel::kNuIndependent, WhippleModel::kNuIndependent>
whipple_upright_reduced_mass_matrix(const WhippleSystem::Params& p) {
  using Model = WhippleModel;
  constexpr int kNi = Model::kNuIndependent, kNd = Model::kNuDependent;
  WhippleSystem sys(p);
  WhippleSystem::Coordinates q = WhippleSystem::Coordinates::Zero();
  WhippleSystem::Speeds u = WhippleSystem::Speeds::Zero();
  if (!sys.solve_holonomic(q.data()))
    throw std::invalid_argument("no upright configuration satisfies the holonomic constraint");
  Eigen::Matrix<double, kNd, Model::kNu> A;
  Eigen::Matrix<double, Model::kNu, Model::kNu> M;
  if (Model::velocity_constraint(0.0, q.data(), u.data(), nullptr, nullptr, p.data(), sys.terms(), A.data()) != 0 ||
      Model::mass_matrix(0.0, q.data(), u.data(), nullptr, nullptr, p.data(), sys.terms(), M.data()) != 0)
    throw std::invalid_argument("the no-slip model's constraint or mass matrix is not finite at upright");
  const Eigen::FullPivLU<Eigen::Matrix<double, kNd, kNd>> lu(A.template rightCols<kNd>());
  if (!lu.isInvertible())
    throw std::invalid_argument("the no-slip model's velocity constraints do not fix the dependent speeds at upright");
  Eigen::Matrix<double, Model::kNu, kNi> T;
  T.template topRows<kNi>().setIdentity();
  T.template bottomRows<kNd>() = -lu.solve(A.template leftCols<kNi>());
  return T.transpose() * M * T;
}

// What `simulate whipple` needs of a bicycle: wheels that roll (its speeds are the wheels'
// rates, v = -rR (pitch rate + rear wheel rate)) and positive definite mass matrices, the
// reduced one at upright and the linearised equations' M it compares with.
inline void require_no_slip_simulation(const BicycleParameters& b) {
  for (const char* r : {"rR", "rF"})
    if (!(b[r] > 0))
      throw std::invalid_argument(b.origin() + ": field '" + r +
                                  "' = 0: the nonlinear no-slip model needs wheels of positive radius (its speeds "
                                  "are the wheels' rates, v = -rR (pitch rate + rear wheel rate)); a bicycle on "
                                  "skates has the linearised equations only (bikesim eig --model no-slip)");
  require_positive_definite(whipple_upright_reduced_mass_matrix(whipple_parameters(b)),
                            "the reduced mass matrix of the nonlinear no-slip model at upright", b);
  whipple_benchmark_matrices(b);
}

// Upright straight running at `speed`, perturbed: the benchmark's Figure 4 case by default
// (v = 4.6 m/s, roll rate 0.5 rad/s, everything else zero).
struct WhippleStart {
  double speed = 4.6;      // forward speed of the rear contact [m/s]
  double roll = 0.0;       // [rad]
  double steer = 0.0;      // [rad]
  double roll_rate = 0.5;  // [rad/s]
  double steer_rate = 0.0; // [rad/s]
};

// A consistent state: pitch from the holonomic constraint, the dependent speeds from the
// velocity constraints, and the rear wheel rate such that the forward speed is exactly
// `speed` (it depends on the pitch rate, which depends on the rear wheel rate).
inline WhippleSystem::State whipple_start_state(WhippleSystem& sim, const WhippleStart& s,
                                               WhippleSystem::Coordinates* q_out = nullptr,
                                               WhippleSystem::Speeds* u_out = nullptr) {
  using Info = ModelInfo<WhippleModel>;
  const double rR = sim.parameters()[Info::p("rR")];
  WhippleSystem::Coordinates q = WhippleSystem::Coordinates::Zero();
  WhippleSystem::Speeds u = WhippleSystem::Speeds::Zero();
  q[Info::q("roll")] = s.roll;
  q[Info::q("steer")] = s.steer;
  u[Info::u("roll_rate")] = s.roll_rate;
  u[Info::u("steer_rate")] = s.steer_rate;
  const int rear = Info::u("rear_wheel_rate"), pitch = Info::u("pitch_rate");
  WhippleSystem::State x;
  for (int it = 0; it < 50; ++it) {
    const double previous = u[rear];
    u[rear] = -s.speed / rR - u[pitch];
    x = sim.consistent_state(q, u);
    if (std::fabs(u[rear] - previous) <= 1e-15 * (1.0 + std::fabs(u[rear]))) break;
  }
  if (q_out) *q_out = q;
  if (u_out) *u_out = u;
  return x;
}

}  // namespace bikedyn
