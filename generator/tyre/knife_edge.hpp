// The knife-edge wheel of the wheel paper (de Vries & den Brok, section 2): a disc of
// radius r whose contact point is the lowest point of its rim, eqs. (1)-(4) and (17).
#pragma once

#include "core/symbols.hpp"
#include "tyre/contact_geometry.hpp"

#include <string>

namespace bikegen::tyre {

class KnifeEdgeGeometry : public ContactGeometry {
 public:
  explicit KnifeEdgeGeometry(ex radius) : radius_(std::move(radius)) {}
  // Declares the parameter `r<suffix>` (e.g. rR), or uses an existing radius parameter of
  // the model (the bicycle's rR) when `radius` is given.
  static KnifeEdgeGeometry declare(SymbolRegistry& reg, const std::string& suffix, const std::string& which,
                                   double default_radius, const ex& radius = ex());

  // l = n x e_s (eq. 1), sin(theta) = |l|, e_l = -l/|l| (eq. 2, opposite sign: forward),
  // e_t = n x e_l, e_r = e_s x e_l (the paper's e_l x e_s for its e_l), r = r e_r (eq. 3),
  // d = (x_a + r) . n (eq. 4), and r' . e_l in the closed form of eq. (17).
  ContactKinematics kinematics(const WheelMotion& w, const mech::TimeDerivative& dt) const override;

  const ex& radius() const { return radius_; }

 private:
  ex radius_;
};

}  // namespace bikegen::tyre
