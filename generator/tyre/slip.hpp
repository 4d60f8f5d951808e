// Slip quantities of a tyre, the inputs of every force law: longitudinal slip kappa, slip
// angle alpha and camber angle gamma, from the contact kinematics (wheel paper, eqs. (6)
// and (18), or first-order relaxation in their place).
//
//   kappa = -v_sx / (|v_x| + eps), tan(alpha) = -v_sy / (|v_x| + eps) (eqs. 6, 18, with the
//        sign of eq. 6: the printed eq. 18 has a doubled minus), v_x = v_cx or v_ax;
//   or first-order relaxation: sigma_k kappa' + |v_cx| kappa = -s v_sx, likewise alpha, with
//        s the contact indicator: in the air the deflections relax freely;
//   gamma = -asin(n . e_s), positive leaning towards +e_t.
#pragma once

#include "core/symbols.hpp"
#include "tyre/contact_geometry.hpp"

#include <memory>
#include <string>
#include <vector>

namespace bikegen::tyre {

enum class SlipVariant {
  kContactSpeed,  // (a) normalised by the contact-point propagation speed v_cx (correct)
  kCentreSpeed,   // (b) normalised by the wheel-centre speed v_ax ("practical but incorrect")
  kRelaxation,    // (c) first-order relaxation, no epsilon, finite at zero speed
};
const char* variant_name(SlipVariant v);

// Extra states of the relaxation variant (kappa and alpha), declared in the registry.
struct SlipStates {
  ex kappa, alpha;
};
SlipStates declare_slip_states(SymbolRegistry& reg, const std::string& suffix, const std::string& which);

// The relaxation lengths have no default here: tyre/tyre_parameters.hpp declares the
// bicycle tyre's (data::at_static_load). eps is this module's own regularisation.
struct SlipDefaults {
  double epsilon = 0.01;      // regularisation of eq. (18) [m/s]   (variants a, b)
  double sigma_kappa = 0.0;   // longitudinal relaxation length [m]  (variant c)
  double sigma_alpha = 0.0;   // lateral relaxation length [m]       (variant c)
};

// The force law's slip stiffnesses at zero slip and zero load: the relaxation springs'
// stiffness, C / sigma per unit deflection sigma kappa, for their stored energy.
struct SlipStiffness {
  ex C_kappa, C_alpha;
};

struct SlipQuantities {
  ex kappa, alpha;              // slip (expressions, or the relaxation states)
  ex camber;                    // gamma [rad]
  std::vector<ex> state_rates;  // kappa', alpha' (relaxation only)
  ex spring_energy = 0;         // energy in the relaxation springs (relaxation only)
};

class SlipModel {
 public:
  virtual ~SlipModel() = default;
  // `in_contact` is the force law's contact indicator (1 in contact, 0 in the air).
  virtual SlipQuantities slip(const ContactKinematics& k, const ex& in_contact,
                              const SlipStiffness& stiffness) const = 0;
};

// Camber angle gamma = -asin(n . e_s), the same for every slip definition.
ex camber_angle(const ContactKinematics& k);

// Declares the parameters of `variant` (`eps<suffix>`, or `sk<suffix>` and `sa<suffix>`)
// and returns its slip model; `states` are used only for kRelaxation.
std::unique_ptr<SlipModel> make_slip(SymbolRegistry& reg, const std::string& suffix, const std::string& which,
                                     SlipVariant variant, const SlipDefaults& d, const SlipStates& states = {});

}  // namespace bikegen::tyre
