#include "mechanics/kane.hpp"

namespace bikegen::mech {

using GiNaC::ex_to;
using GiNaC::symbol;

TimeDerivative::TimeDerivative(const SymbolRegistry& reg, std::vector<ex> coordinate_rates,
                               std::vector<ex> state_rates)
    : reg_(reg),
      q_(reg.symbols(SymbolKind::kCoordinate)),
      u_(reg.symbols(SymbolKind::kSpeed)),
      ud_(reg.symbols(SymbolKind::kSpeedRate)),
      z_(reg.symbols(SymbolKind::kState)),
      qdot_(std::move(coordinate_rates)),
      zdot_(std::move(state_rates)) {
  if (qdot_.size() != q_.size())
    throw std::invalid_argument("TimeDerivative: one rate per coordinate is needed");
  if (!zdot_.empty() && zdot_.size() != z_.size())
    throw std::invalid_argument("TimeDerivative: one rate per state is needed");
}

ex TimeDerivative::operator()(const ex& e, bool speed_rates) const {
  ex r = derivative(e, ex_to<symbol>(reg_.time()));
  for (std::size_t i = 0; i < q_.size(); ++i)
    if (e.has(q_[i])) r += derivative(e, ex_to<symbol>(q_[i])) * qdot_[i];
  if (speed_rates)
    for (std::size_t i = 0; i < u_.size(); ++i)
      if (e.has(u_[i])) r += derivative(e, ex_to<symbol>(u_[i])) * ud_[i];
  for (std::size_t i = 0; i < z_.size(); ++i)
    if (e.has(z_[i])) {
      if (zdot_.empty()) throw std::logic_error("time derivative of a state without its rate");
      r += derivative(e, ex_to<symbol>(z_[i])) * zdot_[i];
    }
  return r;
}

Vector TimeDerivative::operator()(const Vector& v, bool speed_rates) const {
  Vec3 d{(*this)(v.c[0], speed_rates), (*this)(v.c[1], speed_rates),
         (*this)(v.c[2], speed_rates)};
  // Transport theorem: N d/dt v = F d/dt v + omega_F x v.
  return Vector(*v.frame, d + cross(v.frame->omega(), v.c));
}

Vector partial(const Vector& v, const ex& speed) {
  return Vector(*v.frame, diff(v.c, ex_to<symbol>(speed)));
}

KaneMethod::KaneMethod(const SymbolRegistry& reg, const TimeDerivative& dt) : reg_(reg), dt_(dt) {}

void KaneMethod::add_body(const RigidBody& body) { bodies_.push_back(body); }
void KaneMethod::add_force(const Vector& v, const Vector& f) { forces_.push_back({v, f}); }
void KaneMethod::add_torque(const Vector& w, const Vector& t) { torques_.push_back({w, t}); }

KaneEquations KaneMethod::equations() const {
  const auto u = reg_.symbols(SymbolKind::kSpeed);
  const std::size_t n = u.size();

  // Partial velocities and partial angular velocities of every body.
  struct BodyTerms {
    std::vector<Vector> v_r, w_r;
    Vector a_rem;     // inertial acceleration of the centre of mass with u' = 0
    Vec3 inertia_torque_rem;  // I alpha_rem + omega x I omega, body components
  };
  std::vector<BodyTerms> terms;
  for (const auto& b : bodies_) {
    BodyTerms t;
    const Vector omega(*b.frame, b.omega());
    for (const auto& ur : u) {
      t.v_r.push_back(partial(b.com_velocity, ur));
      t.w_r.push_back(partial(omega, ur));
    }
    t.a_rem = dt_(b.com_velocity, false);
    // Euler's equations in `frame`, which rotates at Omega and in which I is constant:
    // T* = -(I (d omega/dt)_frame + Omega x I omega). For a body fixed in its frame
    // Omega = omega and (d omega/dt)_frame is the angular acceleration.
    Vec3 alpha_rem{dt_(omega.c[0], false), dt_(omega.c[1], false), dt_(omega.c[2], false)};
    t.inertia_torque_rem = b.inertia * alpha_rem + cross(b.frame->omega(), b.inertia * omega.c);
    terms.push_back(std::move(t));
  }

  KaneEquations eq;
  eq.mass_matrix.assign(n, std::vector<ex>(n, 0));
  eq.forcing.assign(n, 0);
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const auto& b = bodies_[k];
    const auto& t = terms[k];
    for (std::size_t r = 0; r < n; ++r) {
      for (std::size_t s = r; s < n; ++s) {
        ex m = b.mass * dot(t.v_r[r], t.v_r[s]) + dot(t.w_r[r].c, b.inertia * t.w_r[s].c);
        eq.mass_matrix[r][s] += m;
      }
      eq.forcing[r] -= b.mass * dot(t.v_r[r], t.a_rem) + dot(t.w_r[r].c, t.inertia_torque_rem);
    }
  }
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t s = 0; s < r; ++s) eq.mass_matrix[r][s] = eq.mass_matrix[s][r];

  for (const auto& f : forces_)
    for (std::size_t r = 0; r < n; ++r) eq.forcing[r] += dot(partial(f.velocity, u[r]), f.force);
  for (const auto& tq : torques_)
    for (std::size_t r = 0; r < n; ++r) eq.forcing[r] += dot(partial(tq.omega, u[r]), tq.torque);
  return eq;
}

ex KaneMethod::kinetic_energy() const {
  ex T = 0;
  for (const auto& b : bodies_) {
    const Vec3 w = b.omega();
    T += GiNaC::numeric(1, 2) * (b.mass * dot(b.com_velocity, b.com_velocity) + dot(w, b.inertia * w));
  }
  return T;
}

}  // namespace bikegen::mech
