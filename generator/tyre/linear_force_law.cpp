#include "tyre/linear_force_law.hpp"

#include "core/nonsmooth.hpp"

namespace bikegen::tyre {

LinearForceLaw::LinearForceLaw(SymbolRegistry& reg, const std::string& suf, const std::string& which,
                               const LinearForceLawDefaults& d) {
  // One statement each: the registry's order is the parameter table's order.
  k_vertical_ = reg.parameter("kz" + suf, "N/m", which + " tyre vertical stiffness", d.k_vertical);
  c_vertical_ = reg.parameter("cz" + suf, "N*s/m", which + " tyre vertical damping", d.c_vertical);
  C_kappa_ = reg.parameter("Ck" + suf, "N", which + " longitudinal slip stiffness, constant part", d.C_kappa);
  C_kappa_load_ = reg.parameter("Ckn" + suf, "-", which + " longitudinal slip stiffness per unit vertical load",
                                d.C_kappa_load);
  C_alpha_ = reg.parameter("Ca" + suf, "N/rad", which + " cornering stiffness, constant part", d.C_alpha);
  C_alpha_load_ = reg.parameter("Can" + suf, "1/rad", which + " cornering stiffness per unit vertical load",
                                d.C_alpha_load);
  C_gamma_ = reg.parameter("Cg" + suf, "N/rad", which + " camber stiffness", d.C_gamma);
}

NormalContact LinearForceLaw::normal(const ContactKinematics& k) const {
  NormalContact n;
  const ex penetration = -k.height;
  // 1 while the tyre touches the road, 0 in the air: no horizontal force without contact.
  n.in_contact = nstep(penetration);
  n.Fz = n.in_contact * nramp(k_vertical_ * penetration - c_vertical_ * k.height_rate);
  n.spring_energy = GiNaC::numeric(1, 2) * k_vertical_ * pow(nramp(penetration), 2);
  return n;
}

HorizontalForces LinearForceLaw::horizontal(const NormalContact& n, const SlipQuantities& s) const {
  const ex Ck = C_kappa_ + C_kappa_load_ * n.Fz;
  const ex Ca = C_alpha_ + C_alpha_load_ * n.Fz;
  return {n.in_contact * Ck * s.kappa, n.in_contact * (Ca * s.alpha + C_gamma_ * s.camber)};
}

}  // namespace bikegen::tyre
