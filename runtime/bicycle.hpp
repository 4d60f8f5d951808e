// The tyred bicycle's parameters, its upright steady state and its linearisation.
// Works with any generated model that has the tyred bicycle's coordinates, speeds and
// parameter names (bicycle_relax).
#pragma once

#include "bicycle_parameters.hpp"
#include "linearize.hpp"
#include "model_info.hpp"
#include "simulator.hpp"
#include "tyre_data.hpp"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace bikedyn {

// Fills the model's parameter vector from a bicycle and its tyres; starts from the
// model's defaults (saddle and head points).
template <class Model>
typename Simulator<Model>::Params bicycle_model_parameters(const BicycleParameters& b, const BicycleTyres& t) {
  using Info = ModelInfo<Model>;
  typename Simulator<Model>::Params p = Eigen::Map<const typename Simulator<Model>::Params>(Model::p_defaults());
  for (const char* n : BicycleParameters::names()) p[Info::p(n)] = b[n];
  const StaticLoads loads = static_loads(b);
  auto set_tyre = [&](const TyreData& d, const char* s, double load) {
    auto P = [&](const std::string& base) -> double& { return p[Info::p(base + s)]; };
    P("kz") = d.kz;
    P("cz") = d.cz;
    P("Ca") = d.load_dependent ? 0.0 : d.Ca_per_load * load;
    P("Can") = d.load_dependent ? d.Ca_per_load : 0.0;
    P("Ck") = d.load_dependent ? 0.0 : d.Ck_per_load * load;
    P("Ckn") = d.load_dependent ? d.Ck_per_load : 0.0;
    P("Cg") = d.Cg_per_load * load;
    P("sa") = d.sigma_alpha;
    P("sk") = d.sigma_kappa;
  };
  set_tyre(t.rear, "R", loads.rear);
  set_tyre(t.front, "F", loads.front);
  // The saddle force acts at the rear frame's centre of mass, the head point 0.7 m above it.
  p[Info::p("xS")] = b.xB;
  p[Info::p("zS")] = b.zB;
  p[Info::p("xP")] = b.xB;
  p[Info::p("zP")] = b.zB - 0.7;
  return p;
}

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

struct SteadyState {
  Eigen::VectorXd x;   // full state
  double residual = 0; // max |x'| over every rate that must vanish
  double floor = 0;    // the residual round-off allows (eps times the Jacobian-weighted unknowns)
  int iterations = 0;
  double pitch = 0;    // rear-frame pitch [rad], benchmark sign (nose up)
};

// Upright straight running at forward speed v (no inputs): solves for the height of the
// rear wheel centre, the rear-frame pitch, the wheel spin rates and the longitudinal
// relaxed slips (zero without drive) by Gauss-Newton on the generated kernels and their
// exact Jacobian. Throws if it does not converge, saying how far it got.
template <class Model>
SteadyState upright_steady_state(Simulator<Model>& sim, double v, int max_iterations = 50) {
  using Sim = Simulator<Model>;
  using Info = ModelInfo<Model>;
  const auto& p = sim.parameters();
  const double rR = p[Info::p("rR")], rF = p[Info::p("rF")];
  const BicycleParameters b = [&] {
    BicycleParameters bp;
    for (const char* n : BicycleParameters::names()) bp[n] = p[Info::p(n)];
    return bp;
  }();
  const StaticLoads loads = static_loads(b);

  // Unknowns: z, pitch angle th (rotation about +y, nose down), omegaR, omegaF, and the
  // relaxed longitudinal slips if the model has them. vx = v cos th, vz = v sin th keep
  // the rear wheel centre moving horizontally at v.
  const int iz = Info::state("z"), iqw = Info::state("qw"), iqy = Info::state("qy");
  const int ivx = Info::state("vx"), ivz = Info::state("vz"), iwy = Info::state("wy");
  const int ioR = Info::state("omegaR"), ioF = Info::state("omegaF");
  std::vector<int> kappa;
  for (const char* n : {"kappaR", "kappaF"})
    for (int i = 0; i < Model::kNz; ++i)
      if (std::string(Model::z_names()[i]) == n) kappa.push_back(Sim::kNq + Sim::kNu + i);
  const int nk = static_cast<int>(kappa.size());
  const int nx = 4 + nk;
  // Residual rows: u' of vx, vz, wy, omegaR, omegaF and the kappa rates.
  std::vector<int> rows{ivx, ivz, iwy, ioR, ioF};
  for (int k : kappa) rows.push_back(k);
  const int nr = static_cast<int>(rows.size());

  const double kzR = p[Info::p("kzR")], kzF = p[Info::p("kzF")];
  Eigen::VectorXd X(nx);
  X.setZero();
  X[0] = rR - loads.rear / kzR;
  // Pitch (nose down positive here) from the difference of the static deflections.
  X[1] = (loads.front / kzF - loads.rear / kzR) / b.w;
  X[2] = v / rR;
  X[3] = v / rF;

  auto state_of = [&](const Eigen::VectorXd& X) {
    typename Sim::State x;
    x.setZero();
    const double th = X[1];
    x[iz] = X[0];
    x[iqw] = std::cos(th / 2);
    x[iqy] = std::sin(th / 2);
    x[ivx] = v * std::cos(th);
    x[ivz] = v * std::sin(th);
    x[ioR] = X[2];
    x[ioF] = X[3];
    for (int k = 0; k < nk; ++k) x[kappa[k]] = X[4 + k];
    return x;
  };
  // Every rate must vanish except the ignorable x', thetaR', thetaF'.
  std::array<bool, Sim::kN> must_vanish;
  must_vanish.fill(true);
  for (const char* n : {"x", "thetaR", "thetaF"}) must_vanish[Info::state(n)] = false;
  auto full_residual = [&](const typename Sim::State& x, typename Sim::State& xd) {
    if (sim.rhs(0.0, x.data(), xd.data()) != 0)
      throw std::runtime_error(std::string("steady state: right-hand side failed: ") + sim.last_error());
    double r = 0;
    for (int i = 0; i < Sim::kN; ++i)
      if (must_vanish[i]) r = std::max(r, std::fabs(xd[i]));
    return r;
  };

  SteadyState out;
  typename Sim::State x, xd;
  typename Sim::Jacobian J;
  double res = 0, floor = 0;
  // Newton steps until they stop reducing the residual: the attainable residual is set
  // by round-off (stiff tyres: k times the spacing of doubles near z), estimated as
  // floor = eps * sum_j |dr/dX_j| |X_j|.
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_X = X;
  int stalls = 0;
  for (int it = 0; it < max_iterations; ++it) {
    x = state_of(X);
    res = full_residual(x, xd);
    out.iterations = it;
    if (res < best) {
      if (res > 0.5 * best) ++stalls;
      best = res;
      best_X = X;
    } else {
      ++stalls;
    }
    if (stalls >= 3 || res == 0.0 || (it > 0 && res <= floor)) break;
    if (sim.jacobian(0.0, x.data(), J.data()) != 0)
      throw std::runtime_error(std::string("steady state: Jacobian failed: ") + sim.last_error());
    // dx/dX (only the entries that depend on X).
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(Sim::kN, nx);
    const double th = X[1];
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
    const Eigen::MatrixXd JD = J * D;
    for (int i = 0; i < nr; ++i) {
      Jr.row(i) = JD.row(rows[i]);
      r[i] = xd[rows[i]];
    }
    floor = 0;
    for (int i = 0; i < nr; ++i)
      floor = std::max(floor, std::numeric_limits<double>::epsilon() * (Jr.row(i).cwiseAbs() * X.cwiseAbs()).sum());
    if (res <= floor) break;
    // Least squares: one equation is redundant (the forward force balance follows from
    // the wheels' spin equations without drive torque).
    const Eigen::VectorXd step = Jr.completeOrthogonalDecomposition().solve(-r);
    X += step;
  }
  X = best_X;
  x = state_of(X);
  res = full_residual(x, xd);
  out.floor = floor;
  if (!(res <= 1e3 * floor + 1e-14))
    throw std::runtime_error("steady state at v = " + std::to_string(v) + " m/s did not converge: residual " +
                             std::to_string(res) + " (round-off floor " + std::to_string(floor) + ") after " +
                             std::to_string(out.iterations) + " iterations");
  out.x = x;
  out.residual = res;
  out.pitch = -X[1];
  return out;
}

// The linearisation of the tyred bicycle about upright straight running, without the
// coordinates it does not depend on (position in the plane, heading, wheel angles).
template <class Model>
LinearModel linearize_upright(Simulator<Model>& sim, const SteadyState& s) {
  typename Simulator<Model>::State x = s.x;
  return linearize<Model>(sim, 0.0, x, {"x", "y", "rot_z", "thetaR", "thetaF"});
}

}  // namespace bikedyn
