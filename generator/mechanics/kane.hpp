// Chain-rule time derivative over coordinates and speeds, rigid bodies, and Kane's method.
#pragma once

#include "core/symbols.hpp"
#include "mechanics/vector.hpp"

#include <string>
#include <vector>

namespace bikegen::mech {

// d/dt of expressions in (t, q, u, z): q' is given by the kinematic equations q' = N(q) u,
// u' by the speed-rate symbols, z' by the extra states' own equations.
class TimeDerivative {
 public:
  TimeDerivative(const SymbolRegistry& reg, std::vector<ex> coordinate_rates,
                 std::vector<ex> state_rates = {});

  // With speed_rates false the u' terms are dropped: the part of an acceleration that
  // remains when u' = 0, which is the forcing side of Kane's equations.
  ex operator()(const ex& e, bool speed_rates = true) const;
  // Derivative of a vector relative to the inertial frame, in v's frame.
  Vector operator()(const Vector& v, bool speed_rates = true) const;

  const std::vector<ex>& coordinate_rates() const { return qdot_; }

 private:
  const SymbolRegistry& reg_;
  std::vector<ex> q_, u_, ud_, z_;
  std::vector<ex> qdot_, zdot_;
};

struct RigidBody {
  std::string name;
  const Frame* frame = nullptr;  // frame in which the inertia is constant; its components
  ex mass;
  Mat3 inertia;                  // about the centre of mass
  Vector com_position;           // from the inertial origin
  Vector com_velocity;           // inertial velocity of the centre of mass
  // Angular velocity of the body in `frame` components, when the body spins relative to
  // `frame` about an axis of symmetry (a wheel carried by its frame): then the inertia is
  // constant in `frame` although `frame` is not fixed in the body, and the wheel angle
  // never enters the equations. Empty: the body is fixed in `frame`.
  Vec3 spin_omega;
  bool spins = false;
  Vec3 omega() const { return spins ? spin_omega : frame->omega(); }
};

struct KaneEquations {
  std::vector<std::vector<ex>> mass_matrix;  // M(q), nu x nu, row-major
  std::vector<ex> forcing;                   // f(t, q, u, z, inputs, p)
};

class KaneMethod {
 public:
  KaneMethod(const SymbolRegistry& reg, const TimeDerivative& dt);

  void add_body(const RigidBody& body);
  // A force applied at a point moving with the given inertial velocity.
  void add_force(const Vector& point_velocity, const Vector& force);
  // A torque applied to a body with the given angular velocity. Action-reaction pairs
  // between two bodies are two calls.
  void add_torque(const Vector& angular_velocity, const Vector& torque);

  KaneEquations equations() const;
  ex kinetic_energy() const;
  const std::vector<RigidBody>& bodies() const { return bodies_; }

 private:
  struct PointForce { Vector velocity, force; };
  struct Torque { Vector omega, torque; };

  const SymbolRegistry& reg_;
  const TimeDerivative& dt_;
  std::vector<RigidBody> bodies_;
  std::vector<PointForce> forces_;
  std::vector<Torque> torques_;
};

Vector partial(const Vector& v, const ex& speed);

}  // namespace bikegen::mech
