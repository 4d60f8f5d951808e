// The double pendulum generated at build time from double_pendulum_model.cpp: its mass
// matrix and forcing against the closed form of Lagrange's equations, and a simulation on
// the installed runtime that keeps the energy (nothing dissipates).
//   M = [(m1+m2) l1^2, m2 l1 l2 c; m2 l1 l2 c, m2 l2^2], c = cos(q1 - q2), s = sin(q1 - q2)
//   f = [-m2 l1 l2 s u2^2 - (m1+m2) g l1 sin q1;  m2 l1 l2 s u1^2 - m2 g l2 sin q2]
#include "bikedyn/integrate/simulator.hpp"
#include "double_pendulum.hpp"

#include <cmath>
#include <cstdio>

int main() {
  using Model = bikedyn::models::DoublePendulum;
  using P = Model::P;
  const double* p = Model::p_defaults();
  const double m1 = p[P::m1], m2 = p[P::m2], l1 = p[P::l1], l2 = p[P::l2], g = p[P::g];
  std::printf("parameters: m1 = %g, m2 = %g, l1 = %g, l2 = %g, g = %g\n", m1, m2, l1, l2, g);

  int failures = 0;
  auto check = [&failures](double got, double want, double tol, const char* what) {
    const bool ok = std::fabs(got - want) <= tol;
    std::printf("%-18s %.15g (expected %.15g)%s\n", what, got, want, ok ? "" : "  FAILED");
    failures += !ok;
  };

  const double q[2] = {0.3, -0.5}, u[2] = {0.7, -1.1};
  double M[4], f[2];
  // The kernels read the parameter terms (products such as m2*l1*l2) from a caller-owned
  // buffer, computed once per parameter set.
  double terms[Model::kNtermsStorage];
  if (double_pendulum_parameter_terms(p, terms) != 0 ||
      double_pendulum_mass_matrix(0.0, q, u, nullptr, nullptr, p, terms, M) != 0 ||
      double_pendulum_forcing(0.0, q, u, nullptr, nullptr, p, terms, f) != 0) {
    std::printf("FAILED: a kernel returned non-zero\n");
    return 1;
  }
  const double c = std::cos(q[0] - q[1]), s = std::sin(q[0] - q[1]);
  // A few units in the last place of the O(1) terms.
  const double tol = 1e-14;
  check(M[0], (m1 + m2) * l1 * l1, tol, "M(0,0)");
  check(M[1], m2 * l1 * l2 * c, tol, "M(1,0)");
  check(M[2], m2 * l1 * l2 * c, tol, "M(0,1)");
  check(M[3], m2 * l2 * l2, tol, "M(1,1)");
  check(f[0], -m2 * l1 * l2 * s * u[1] * u[1] - (m1 + m2) * g * l1 * std::sin(q[0]), 1e-13, "f(0)");
  check(f[1], m2 * l1 * l2 * s * u[0] * u[0] - m2 * g * l2 * std::sin(q[1]), 1e-13, "f(1)");

  // Two seconds of swinging from the default angles, on the runtime's CVODE integrator.
  using Sim = bikedyn::Simulator<Model>;
  bikedyn::SolverOptions options;
  options.rtol = 1e-10;
  options.atol = 1e-12;
  const Sim::Params params = Eigen::Map<const Sim::Params>(p);
  Sim sim(params, options);
  Sim::State x0 = Sim::State::Zero();
  x0[Model::X::q1] = Model::q_defaults()[Model::Q::q1];
  x0[Model::X::q2] = Model::q_defaults()[Model::Q::q2];
  const bikedyn::SimulationResult r = sim.run(x0, 0.0, 2.0, 0.1);
  const double e0 = r.output(0, Model::Out::energy), e1 = r.output(r.samples() - 1, Model::Out::energy);
  std::printf("simulated: %s, %zu samples to t = %g s, %ld steps\n", r.message.c_str(), r.samples(), r.t_stop,
              r.stats.steps);
  if (!r.ok() || r.stop != bikedyn::StopKind::kEndTime || r.samples() != 21) {
    std::printf("FAILED: the run should reach t = 2 s with 21 samples\n");
    return 1;
  }
  // Nothing dissipates: the energy drifts only by the integration error (rtol 1e-10).
  check(e1, e0, 1e-7 * std::fabs(e0), "energy at t = 2 s");
  return failures ? 1 : 0;
}
