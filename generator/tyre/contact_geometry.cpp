#include "tyre/contact_geometry.hpp"

namespace bikegen::tyre {

using mech::cross;
using mech::dot;

void contact_velocities(const WheelMotion& w, const mech::TimeDerivative& dt, ContactKinematics& k) {
  k.v_s = w.velocity + cross(w.omega, k.r);               // eq. (5)
  k.v_sx = dot(k.v_s, k.e_l);
  k.v_sy = dot(k.v_s, k.e_t);
  k.height_rate = dot(k.n, k.v_s);

  // Propagation speed of the contact point, eqs. (7)-(17): r is a function of the
  // coordinates, so its rate follows from the chain rule through q' = N(q) u.
  const Vec3 r_dot(dt(k.r[0]), dt(k.r[1]), dt(k.r[2]));
  k.r_dot_el = dot(r_dot, k.e_l);
  k.v_ax = dot(w.velocity, k.e_l);
  k.v_cx = k.v_ax + k.r_dot_el;
}

}  // namespace bikegen::tyre
