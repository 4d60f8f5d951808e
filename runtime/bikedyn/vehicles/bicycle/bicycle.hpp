// The tyred bicycle's parameters, its upright steady state and its linearisation.
// Works with any generated model that has the tyred bicycle's coordinates, speeds and
// parameter names (bicycle_relax).
#pragma once

#include "bikedyn/io/bicycle_parameters.hpp"
#include "bikedyn/analysis/linearize.hpp"
#include "bikedyn/core/model_info.hpp"
#include "bikedyn/core/ode_system.hpp"
#include "bikedyn/io/tyre_data.hpp"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace bikedyn {

namespace detail {

// The model's parameter vector from a bicycle and its tyres with the stiffnesses at the
// given static loads; starts from the model's defaults (saddle and head points).
template <class Model>
typename OdeSystem<Model>::Params bicycle_parameters_at_loads(const BicycleParameters& b, const BicycleTyres& t,
                                                              const StaticLoads& loads) {
  using P = typename Model::P;
  using Params = typename OdeSystem<Model>::Params;
  Params p = Eigen::Map<const Params>(Model::p_defaults());
  for (const char* n : BicycleParameters::names()) p[ModelInfo<Model>::p(n)] = b[n];
  struct Wheel {
    const TyreData& d;
    double load;
    int kz, cz, Ca, Can, Ck, Ckn, Cg, sa, sk;
  };
  for (const Wheel& w : {Wheel{t.rear, loads.rear, P::kzR, P::czR, P::CaR, P::CanR, P::CkR, P::CknR, P::CgR, P::saR, P::skR},
                         Wheel{t.front, loads.front, P::kzF, P::czF, P::CaF, P::CanF, P::CkF, P::CknF, P::CgF, P::saF,
                               P::skF}}) {
    p[w.kz] = w.d.kz;
    p[w.cz] = w.d.cz;
    p[w.Ca] = w.d.load_dependent ? 0.0 : w.d.Ca_per_load * w.load;
    p[w.Can] = w.d.load_dependent ? w.d.Ca_per_load : 0.0;
    p[w.Ck] = w.d.load_dependent ? 0.0 : w.d.Ck_per_load * w.load;
    p[w.Ckn] = w.d.load_dependent ? w.d.Ck_per_load : 0.0;
    p[w.Cg] = w.d.Cg_per_load * w.load;
    p[w.sa] = w.d.sigma_alpha;
    p[w.sk] = w.d.sigma_kappa;
  }
  // The saddle force acts at the rear frame's centre of mass, the head point 0.7 m above it.
  p[P::xS] = b.xB;
  p[P::zS] = b.zB;
  p[P::xP] = b.xB;
  p[P::zP] = b.zB - 0.7;
  return p;
}

}  // namespace detail

// Scales the tyres towards rolling without slip: cornering, longitudinal and vertical
// stiffnesses times s, relaxation lengths divided by s, vertical damping times sqrt(s)
// (keeping the vertical damping ratio).
inline BicycleTyres stiffened(BicycleTyres t, double s) {
  for (TyreData* d : {&t.rear, &t.front}) {
    d->kz *= s;
    d->cz *= std::sqrt(s);
    d->Ca_per_load *= s;
    d->Ck_per_load *= s;
    d->sigma_alpha /= s;
    d->sigma_kappa /= s;
  }
  return t;
}

// The same scaling on a model's parameter vector (constant and load-normalised stiffnesses
// alike), for a continuation in tyre stiffness from the no-slip limit.
template <class Model>
void stiffen_model_parameters(typename OdeSystem<Model>::Params& p, double s) {
  using P = typename Model::P;
  for (int i : {P::kzR, P::kzF, P::CaR, P::CaF, P::CanR, P::CanF, P::CkR, P::CkF, P::CknR, P::CknF}) p[i] *= s;
  for (int i : {P::czR, P::czF}) p[i] *= std::sqrt(s);
  for (int i : {P::saR, P::saF, P::skR, P::skF}) p[i] /= s;
  // A leaning rider (motorcycle_rider) is stiffened with the tyres, keeping its damping ratio:
  // the no-slip limit of the seed of the mode labels is the rigid rider's bicycle.
  if (ModelInfo<Model>::has_p("k_lean")) {
    p[ModelInfo<Model>::p("k_lean")] *= s;
    p[ModelInfo<Model>::p("c_lean")] *= std::sqrt(s);
  }
}

struct SteadyState {
  Eigen::VectorXd x;   // full state
  double residual = 0; // max |x'| over every rate that must vanish
  double floor = 0;    // the residual round-off allows (eps times the Jacobian-weighted unknowns)
  int iterations = 0;
  double pitch = 0;    // rear-frame pitch [rad], benchmark sign (nose up)
  // The drive torque T_drive [N m] that holds the speed against aerodynamic drag (a model with
  // a parameter CdA > 0, the motorcycle); 0 without drag. The state is a steady state with
  // this input held.
  double drive_torque = 0;
};

// Upright straight running at forward speed v (no inputs): solves for the height of the
// rear wheel centre, the rear-frame pitch, the wheel spin rates and the longitudinal
// relaxed slips (zero without drive) by Gauss-Newton on the generated kernels and their
// exact Jacobian; with aerodynamic drag (a parameter CdA > 0) also for the drive torque that
// holds the speed, and `sys` is then left holding that torque as its input (replacing any input
// function it had), so that its linearisation is about this steady state: the Jacobian's term
// d(M a)/dq vanishes only where the accelerations a do. Throws if it does not converge, saying
// how far it got.
template <class Model>
SteadyState upright_steady_state(OdeSystem<Model>& given, double v, int max_iterations = 50) {
  using Sys = OdeSystem<Model>;
  using P = typename Model::P;
  using X = typename Model::X;
  const auto& p = given.parameters();
  const bool drag = ModelInfo<Model>::has_p("CdA") && p[ModelInfo<Model>::p("CdA")] != 0.0;
  // Only with drag: the iterates' drive torque is held on a system of its own, so that a throw
  // mid-solve leaves `given` as it was (no input function pointing at this frame).
  std::optional<Sys> local;
  if (drag) local.emplace(p);
  Sys& sys = drag ? *local : given;
  double T_drive = 0.0;
  const int i_drive = drag ? ModelInfo<Model>::input("T_drive") : -1;
  if (drag) sys.set_inputs([&T_drive, i_drive](double, const double*, double* in) { in[i_drive] = T_drive; });
  const double rR = p[P::rR], rF = p[P::rF];
  const BicycleParameters b = [&] {
    BicycleParameters bp;
    for (const char* n : BicycleParameters::names()) bp[n] = p[ModelInfo<Model>::p(n)];
    return bp;
  }();
  const StaticLoads loads = static_loads(b);

  // Unknowns: z, pitch angle th (rotation about +y, nose down), omegaR, omegaF, and the
  // relaxed longitudinal slips. vx = v cos th, vz = v sin th keep the rear wheel centre
  // moving horizontally at v.
  constexpr int iz = X::z, iqw = X::qw, iqy = X::qy;
  constexpr int ivx = X::vx, ivz = X::vz, iwy = X::wy;
  constexpr int ioR = X::omegaR, ioF = X::omegaF;
  const std::vector<int> kappa{X::kappaR, X::kappaF};
  const int nk = static_cast<int>(kappa.size());
  const int nx = 4 + nk + (drag ? 1 : 0);
  // Residual rows: u' of vx, vz, wy, omegaR, omegaF and the kappa rates.
  std::vector<int> rows{ivx, ivz, iwy, ioR, ioF};
  for (int k : kappa) rows.push_back(k);
  const int nr = static_cast<int>(rows.size());

  const double kzR = p[P::kzR], kzF = p[P::kzF];
  Eigen::VectorXd U(nx);  // the unknowns
  U.setZero();
  U[0] = rR - loads.rear / kzR;
  // Pitch (nose down positive here) from the difference of the static deflections.
  U[1] = (loads.front / kzF - loads.rear / kzR) / b.w;
  U[2] = v / rR;
  U[3] = v / rF;

  auto state_of = [&](const Eigen::VectorXd& unknowns) {
    typename Sys::State x;
    x.setZero();
    const double th = unknowns[1];
    x[iz] = unknowns[0];
    x[iqw] = std::cos(th / 2);
    x[iqy] = std::sin(th / 2);
    x[ivx] = v * std::cos(th);
    x[ivz] = v * std::sin(th);
    x[ioR] = unknowns[2];
    x[ioF] = unknowns[3];
    for (int k = 0; k < nk; ++k) x[kappa[k]] = unknowns[4 + k];
    if (drag) T_drive = unknowns[4 + nk];
    return x;
  };
  // Every rate must vanish except the ignorable x', thetaR', thetaF'.
  std::array<bool, Sys::kN> must_vanish;
  must_vanish.fill(true);
  for (int i : {X::x, X::thetaR, X::thetaF}) must_vanish[i] = false;
  auto full_residual = [&](const typename Sys::State& x, typename Sys::State& xd) {
    if (sys.rhs(0.0, x.data(), xd.data()) != 0)
      throw std::runtime_error(std::string("steady state: right-hand side failed: ") + sys.last_error());
    double r = 0;
    for (int i = 0; i < Sys::kN; ++i)
      if (must_vanish[i]) r = std::max(r, std::fabs(xd[i]));
    return r;
  };

  SteadyState out;
  typename Sys::State x, xd;
  typename Sys::Jacobian J;
  double res = 0, floor = 0;
  // Newton steps until they stop reducing the residual: the attainable residual is set
  // by round-off (stiff tyres: k times the spacing of doubles near z), estimated as
  // floor = eps * sum_j |dr/dU_j| |U_j|.
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_U = U;
  int stalls = 0;
  for (int it = 0; it < max_iterations; ++it) {
    x = state_of(U);
    res = full_residual(x, xd);
    out.iterations = it;
    if (res < best) {
      if (res > 0.5 * best) ++stalls;
      best = res;
      best_U = U;
    } else {
      ++stalls;
    }
    if (stalls >= 3 || res == 0.0 || (it > 0 && res <= floor)) break;
    if (sys.jacobian(0.0, x.data(), J.data()) != 0)
      throw std::runtime_error(std::string("steady state: Jacobian failed: ") + sys.last_error());
    // dx/dU (only the entries that depend on U).
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(Sys::kN, nx);
    const double th = U[1];
    D(iz, 0) = 1;
    D(iqw, 1) = -0.5 * std::sin(th / 2);
    D(iqy, 1) = 0.5 * std::cos(th / 2);
    D(ivx, 1) = -v * std::sin(th);
    D(ivz, 1) = v * std::cos(th);
    D(ioR, 2) = 1;
    D(ioF, 3) = 1;
    for (int k = 0; k < nk; ++k) D(kappa[k], 4 + k) = 1;
    Eigen::MatrixXd Jr(nr, nx);
    Eigen::VectorXd r(nr);
    Eigen::MatrixXd JD = J * D;
    if (drag) {  // the drive torque's column: dx'/dT_drive
      Eigen::Matrix<double, Sys::kN, Model::kNinputs> B;
      if (sys.input_jacobian(0.0, x.data(), B.data()) != 0)
        throw std::runtime_error(std::string("steady state: input Jacobian failed: ") + sys.last_error());
      JD.col(4 + nk) = B.col(i_drive);
    }
    for (int i = 0; i < nr; ++i) {
      Jr.row(i) = JD.row(rows[i]);
      r[i] = xd[rows[i]];
    }
    floor = 0;
    for (int i = 0; i < nr; ++i)
      floor = std::max(floor, std::numeric_limits<double>::epsilon() * (Jr.row(i).cwiseAbs() * U.cwiseAbs()).sum());
    if (res <= floor) break;
    // Least squares: one equation is redundant (the forward force balance follows from
    // the wheels' spin equations without drive torque).
    const Eigen::VectorXd step = Jr.completeOrthogonalDecomposition().solve(-r);
    U += step;
  }
  U = best_U;
  x = state_of(U);
  res = full_residual(x, xd);
  out.floor = floor;
  if (!(res <= 1e3 * floor + 1e-14))
    throw std::runtime_error("steady state at v = " + std::to_string(v) + " m/s did not converge: residual " +
                             std::to_string(res) + " (round-off floor " + std::to_string(floor) + ") after " +
                             std::to_string(out.iterations) + " iterations");
  out.x = x;
  out.residual = res;
  out.pitch = -U[1];
  out.drive_torque = T_drive;
  if (drag) given.set_inputs([T_drive, i_drive](double, const double*, double* in) { in[i_drive] = T_drive; });
  return out;
}

// Vertical loads [N] of the model's own upright straight running, from its outputs FzR and
// FzF. They differ from the rigid bicycle's (static_loads) because the tyres deflect: the
// more loaded rear tyre deflects more, the bicycle pitches nose up (2.5e-3 rad for the
// benchmark on the default tyres) about the rear axle, and its mass centre, about 0.55 m
// above the axle, moves back 1.4 mm: rear 614.07 N and front 308.07 N against the rigid
// 612.84 and 309.30 N. Upright straight running has no slip, so the loads do not depend on
// the slip stiffnesses, nor on the speed (no roll, steer or yaw: no gyroscopic or
// centrifugal terms); they are computed at kStaticLoadSpeed.
constexpr double kStaticLoadSpeed = 5.0;  // [m/s]
template <class Model>
StaticLoads model_static_loads(const typename OdeSystem<Model>::Params& p) {
  OdeSystem<Model> sys(p);
  SteadyState st;
  try {
    st = upright_steady_state(sys, kStaticLoadSpeed);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("static loads of the tyred bicycle (for its constant stiffnesses): ") + e.what());
  }
  Eigen::Matrix<double, Model::kNoutputs, 1> y;
  if (sys.outputs(0.0, st.x.data(), y.data()) != 0)
    throw std::runtime_error(std::string("model_static_loads: outputs failed: ") + sys.last_error());
  return {y[Model::Out::FzR], y[Model::Out::FzF]};
}

// Fills the model's parameter vector from a bicycle and its tyres. Constant stiffnesses
// (load_dependent = 0) are the per-load values times the loads of the model's own upright
// steady state, found by a fixed-point iteration: loads -> stiffnesses -> steady state ->
// loads, from the rigid bicycle's static loads, until the loads repeat to round-off. (The
// loads depend only on the vertical stiffnesses, so the second pass repeats the first.)
// With these loads the linearisation about upright running is the load-dependent model's
// (load_dependent = 1): there the slips vanish, so dC/dFz never enters.
template <class Model>
typename OdeSystem<Model>::Params bicycle_model_parameters(const BicycleParameters& b, const BicycleTyres& t) {
  // Refuses a bicycle without wheels to put tyres on, and one whose mass matrix at upright is
  // not positive definite: M depends on the configuration only, and upright on undeflected
  // tyres differs from the steady state by the tyres' static deflection (a pitch of about
  // 1e-4 rad); OdeSystem::rhs guards every later state.
  require_wheels_for_tyres(b);
  StaticLoads loads = static_loads(b);
  {
    const auto p = detail::bicycle_parameters_at_loads<Model>(b, t, loads);
    typename OdeSystem<Model>::State x = OdeSystem<Model>::State::Zero();
    x[Model::X::z] = b.rR;
    x[Model::X::qw] = 1.0;
    const double inputs[Model::kNinputs] = {};
    Eigen::Matrix<double, Model::kNu, Model::kNu> M;
    std::array<double, Model::kNtermsStorage> terms{};
    Model::parameter_terms(p.data(), terms.data());
    if (Model::mass_matrix(0.0, x.data(), x.data() + Model::kNq, x.data() + Model::kNq + Model::kNu, inputs, p.data(),
                           terms.data(), M.data()) != 0)
      throw std::invalid_argument(b.origin() + ": the tyred model's mass matrix is not finite at upright");
    require_positive_definite(M, "the tyred model's mass matrix at upright", b);
  }
  constexpr int kMaxIterations = 10;
  for (int it = 0; it < kMaxIterations; ++it) {
    const StaticLoads next = model_static_loads<Model>(detail::bicycle_parameters_at_loads<Model>(b, t, loads));
    const double change = std::max(std::fabs(next.rear - loads.rear), std::fabs(next.front - loads.front));
    loads = next;
    if (change <= 64 * std::numeric_limits<double>::epsilon() * (std::fabs(loads.rear) + std::fabs(loads.front)))
      return detail::bicycle_parameters_at_loads<Model>(b, t, loads);
  }
  throw std::runtime_error("bicycle_model_parameters: the static loads of the upright steady state did not repeat "
                           "within " + std::to_string(kMaxIterations) + " iterations (last: rear " +
                           std::to_string(loads.rear) + " N, front " + std::to_string(loads.front) + " N)");
}

// The linearisation of the tyred bicycle about upright straight running, without the
// coordinates it does not depend on (position in the plane, heading, wheel angles).
template <class Model>
LinearModel linearize_upright(OdeSystem<Model>& sys, const SteadyState& s) {
  typename OdeSystem<Model>::State x = s.x;
  return linearize(sys, 0.0, x, {"x", "y", "rot_z", "thetaR", "thetaF"});
}

}  // namespace bikedyn
