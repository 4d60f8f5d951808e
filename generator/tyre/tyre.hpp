// Contact geometry, slip and linear forces of a knife-edge wheel on the flat road z = 0,
// after section 2 of de Vries & den Brok (the wheel paper). Every tyred model uses this
// one module: the single wheel, and each wheel of the bicycle.
//
// Conventions (inertial frame: x, y horizontal, z up; road normal n = (0, 0, 1)):
//   e_s  unit axle direction, as the wheel's body axis it is attached to;
//   l    = n x e_s (eq. 1), sin(theta) = |l| with theta the angle between n and e_s;
//   e_l  = -l / |l| = (e_s x n)/|e_s x n|, longitudinal. The paper's e_l = l/|l| points
//        backwards for an axle along +y; its opposite is used so that e_l points forward
//        for a wheel with axle +y rolling along +x (positive spin about +e_s);
//   e_t  = n x e_l (lateral, to the left), e_r = e_s x e_l (radial, down to the contact),
//        the same e_r as the paper's e_l x e_s (eq. 3);
//   r    = r e_r, centre to contact point (eq. 3); d = (x_a + r) . n (eq. 4), negative
//        while the tyre is compressed.
//   v_s  = v_a + omega x r, slip velocity of the material point in contact (eq. 5);
//   v_cx = (v_a + r') . e_l, propagation speed of the contact point (eqs. 7-17), with
//        r' . e_l from the generator's own time derivative of r;
//   kappa = -v_sx / (|v_x| + eps), tan(alpha) = -v_sy / (|v_x| + eps) (eqs. 6, 18, with
//        the sign of eq. 6: the printed eq. 18 has a doubled minus), v_x = v_cx or v_ax;
//   or first-order relaxation: sigma_k kappa' + |v_cx| kappa = -v_sx, likewise alpha.
//   Forces on the wheel at the contact point: F = Fx e_l + Fy e_t + Fz n with
//   Fx = s Ck kappa, Fy = s (Ca alpha + Cg gamma), Ck = Ck0 + Ckn Fz, Ca = Ca0 + Can Fz,
//   gamma = -asin(n . e_s) the camber angle (positive leaning towards +e_t),
//   Fz = s max(0, -k d - c d') (unilateral: no pull once the wheel lifts off), and
//   s = step(-d) the contact indicator: a wheel in the air feels no force, and its relaxed
//   slips decay (the slip velocity drives them only in contact).
#pragma once

#include "core/symbols.hpp"
#include "mechanics/kane.hpp"
#include "mechanics/vector.hpp"

#include <string>
#include <vector>

namespace bikegen::tyre {

using GiNaC::ex;
using mech::Vec3;
using mech::Vector;

enum class SlipVariant {
  kContactSpeed,  // (a) normalised by the contact-point propagation speed v_cx (correct)
  kCentreSpeed,   // (b) normalised by the wheel-centre speed v_ax ("practical but incorrect")
  kRelaxation,    // (c) first-order relaxation, no epsilon, finite at zero speed
};
const char* variant_name(SlipVariant v);

// Parameter symbols of one tyre (created in the registry by declare_parameters).
struct TyreParameters {
  ex radius;         // r, knife-edge radius [m]
  ex k_vertical;     // vertical stiffness [N/m]
  ex c_vertical;     // vertical damping [N s/m]
  ex C_kappa;        // longitudinal slip stiffness, constant part [N]
  ex C_kappa_load;   // longitudinal slip stiffness per unit load [-]
  ex C_alpha;        // cornering stiffness, constant part [N/rad]
  ex C_alpha_load;   // cornering stiffness per unit load [1/rad]
  ex C_gamma;        // camber stiffness [N/rad]
  ex epsilon;        // regularisation of eq. (18) [m/s]   (variants a, b)
  ex sigma_kappa;    // longitudinal relaxation length [m]  (variant c)
  ex sigma_alpha;    // lateral relaxation length [m]       (variant c)
};

// Default values of a real bicycle tyre; see README.md, "Tyre parameters", for sources.
struct TyreDefaults {
  double radius = 0.3;
  double k_vertical = 120e3;
  double c_vertical = 4000.0;
  double C_kappa = 0.0;
  double C_kappa_load = 0.0;
  double C_alpha = 0.0;
  double C_alpha_load = 0.0;
  double C_gamma = 0.0;
  double epsilon = 0.01;
  double sigma_kappa = 0.25;
  double sigma_alpha = 0.25;
};

// Declares the parameters `r<suffix>`, `kz<suffix>`, `Ca<suffix>`, ... of one tyre (suffix
// "R" gives kzR, CaR as the benchmark names mR, IRxx). The radius may be an existing
// parameter (the bicycle's rR), then pass it as `radius`.
TyreParameters declare_parameters(SymbolRegistry& reg, const std::string& suffix,
                                  const std::string& which, SlipVariant variant,
                                  const TyreDefaults& d, const ex& radius = ex());

// Extra states of the relaxation variant (kappa and alpha), declared in the registry.
struct TyreStates {
  ex kappa, alpha;
};
TyreStates declare_states(SymbolRegistry& reg, const std::string& suffix, const std::string& which);

// What the tyre needs from the wheel, all in inertial components.
struct WheelMotion {
  Vec3 centre;     // x_a
  Vec3 velocity;   // v_a
  Vec3 axle;       // e_s, unit
  Vec3 omega;      // angular velocity of the wheel
};

struct TyreContact {
  Vec3 n, e_s, e_l, e_t, e_r, r;
  ex sin_theta;        // |n x e_s|
  ex camber;           // gamma [rad]
  ex height;           // d of eq. (4) [m]
  ex height_rate;      // d' = n . v_s [m/s]
  Vec3 v_s;            // slip velocity, eq. (5)
  ex v_sx, v_sy;       // its components along e_l and e_t
  ex v_ax;             // v_a . e_l
  ex r_dot_el;         // r' . e_l from the symbolic time derivative
  ex r_dot_el_eq17;    // the closed form of eq. (17)
  ex v_cx;             // v_ax + r' . e_l
  ex kappa, alpha;     // slip (expressions, or the relaxation states)
  ex in_contact;       // 1 while the tyre is compressed, 0 in the air
  ex Fx, Fy, Fz;
  Vec3 force;          // Fx e_l + Fy e_t + Fz n, on the wheel at its contact point
  ex spring_energy;    // vertical spring, plus the relaxation springs (constant stiffness)
  std::vector<ex> state_rates;  // kappa', alpha' (relaxation only)
};

// `dt` must know the coordinate rates of the model; states are used only for kRelaxation.
TyreContact contact(const WheelMotion& w, const TyreParameters& p, SlipVariant variant,
                    const mech::TimeDerivative& dt, const TyreStates& states = {});

}  // namespace bikegen::tyre
