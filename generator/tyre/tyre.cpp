#include "tyre/tyre.hpp"

#include "core/nonsmooth.hpp"

namespace bikegen::tyre {

using mech::cross;
using mech::dot;

const char* variant_name(SlipVariant v) {
  switch (v) {
    case SlipVariant::kContactSpeed: return "slip normalised by the contact-point speed v_cx";
    case SlipVariant::kCentreSpeed: return "slip normalised by the wheel-centre speed v_ax";
    case SlipVariant::kRelaxation: return "first-order slip relaxation";
  }
  return "?";
}

TyreParameters declare_parameters(SymbolRegistry& reg, const std::string& suf,
                                  const std::string& which, SlipVariant variant,
                                  const TyreDefaults& d, const ex& radius) {
  TyreParameters p;
  p.radius = radius.is_zero() ? ex(reg.parameter("r" + suf, "m", which + " wheel radius", d.radius))
                              : radius;
  p.k_vertical = reg.parameter("kz" + suf, "N/m", which + " tyre vertical stiffness", d.k_vertical);
  p.c_vertical = reg.parameter("cz" + suf, "N*s/m", which + " tyre vertical damping", d.c_vertical);
  p.C_kappa = reg.parameter("Ck" + suf, "N", which + " longitudinal slip stiffness, constant part", d.C_kappa);
  p.C_kappa_load = reg.parameter("Ckn" + suf, "-",
                                 which + " longitudinal slip stiffness per unit vertical load", d.C_kappa_load);
  p.C_alpha = reg.parameter("Ca" + suf, "N/rad", which + " cornering stiffness, constant part", d.C_alpha);
  p.C_alpha_load = reg.parameter("Can" + suf, "1/rad",
                                 which + " cornering stiffness per unit vertical load", d.C_alpha_load);
  p.C_gamma = reg.parameter("Cg" + suf, "N/rad", which + " camber stiffness", d.C_gamma);
  if (variant == SlipVariant::kRelaxation) {
    p.sigma_kappa = reg.parameter("sk" + suf, "m", which + " longitudinal relaxation length", d.sigma_kappa);
    p.sigma_alpha = reg.parameter("sa" + suf, "m", which + " lateral relaxation length", d.sigma_alpha);
  } else {
    p.epsilon = reg.parameter("eps" + suf, "m/s", which + " slip regularisation speed, eq. (18)", d.epsilon);
  }
  return p;
}

TyreStates declare_states(SymbolRegistry& reg, const std::string& suf, const std::string& which) {
  TyreStates s;
  s.kappa = reg.state("kappa" + suf, "-", which + " longitudinal slip (relaxed)");
  s.alpha = reg.state("alpha" + suf, "rad", which + " slip angle (relaxed)");
  return s;
}

TyreContact contact(const WheelMotion& w, const TyreParameters& p, SlipVariant variant,
                    const mech::TimeDerivative& dt, const TyreStates& states) {
  TyreContact c;
  c.n = Vec3(0, 0, 1);
  c.e_s = w.axle;
  const Vec3 l = cross(c.n, c.e_s);                       // eq. (1)
  c.sin_theta = sqrt(dot(l, l));
  c.e_l = -l / c.sin_theta;                               // eq. (2), pointing forward
  c.e_t = cross(c.n, c.e_l);
  c.e_r = cross(c.e_s, c.e_l);
  c.r = p.radius * c.e_r;                                 // eq. (3)
  c.camber = -asin(dot(c.n, c.e_s));
  c.height = dot(w.centre + c.r, c.n);                    // eq. (4)

  c.v_s = w.velocity + cross(w.omega, c.r);               // eq. (5)
  c.v_sx = dot(c.v_s, c.e_l);
  c.v_sy = dot(c.v_s, c.e_t);
  c.height_rate = dot(c.n, c.v_s);

  // Propagation speed of the contact point, eqs. (7)-(17): r is a function of the
  // coordinates, so its rate follows from the chain rule through q' = N(q) u.
  const Vec3 r_dot(dt(c.r[0]), dt(c.r[1]), dt(c.r[2]));
  c.r_dot_el = dot(r_dot, c.e_l);
  c.r_dot_el_eq17 = p.radius * dot(c.n, c.e_s) * dot(w.omega, c.e_r) / c.sin_theta;
  c.v_ax = dot(w.velocity, c.e_l);
  c.v_cx = c.v_ax + c.r_dot_el;

  const ex penetration = -c.height;
  // 1 while the tyre touches the road, 0 in the air: no horizontal force without contact.
  const ex contact = nstep(penetration);
  c.in_contact = contact;
  c.Fz = contact * nramp(p.k_vertical * penetration - p.c_vertical * c.height_rate);
  const ex Ck = p.C_kappa + p.C_kappa_load * c.Fz;
  const ex Ca = p.C_alpha + p.C_alpha_load * c.Fz;
  c.spring_energy = GiNaC::numeric(1, 2) * p.k_vertical * pow(nramp(penetration), 2);

  switch (variant) {
    case SlipVariant::kContactSpeed:
    case SlipVariant::kCentreSpeed: {
      const ex v = variant == SlipVariant::kContactSpeed ? c.v_cx : c.v_ax;
      const ex denom = nabs(v) + p.epsilon;
      c.kappa = -c.v_sx / denom;                          // eq. (18), sign of eq. (6)
      c.alpha = atan(-c.v_sy / denom);
      break;
    }
    case SlipVariant::kRelaxation: {
      c.kappa = states.kappa;
      c.alpha = states.alpha;
      const ex speed = nabs(c.v_cx);
      // In the air the slip input is off and the deflections relax freely, so the tyre
      // still only dissipates: d/dt(C sigma kappa^2 / 2) + Fx v_sx = -C |v_cx| kappa^2.
      c.state_rates = {(-contact * c.v_sx - speed * c.kappa) / p.sigma_kappa,
                       (-contact * c.v_sy - speed * c.alpha) / p.sigma_alpha};
      // Energy in the tyre's relaxation springs (exact for load-independent stiffness).
      c.spring_energy += GiNaC::numeric(1, 2) * (p.C_kappa * p.sigma_kappa * pow(c.kappa, 2) +
                                                 p.C_alpha * p.sigma_alpha * pow(c.alpha, 2));
      break;
    }
  }
  c.Fx = contact * Ck * c.kappa;
  c.Fy = contact * (Ca * c.alpha + p.C_gamma * c.camber);
  c.force = c.Fx * c.e_l + c.Fy * c.e_t + c.Fz * c.n;
  return c;
}

}  // namespace bikegen::tyre
