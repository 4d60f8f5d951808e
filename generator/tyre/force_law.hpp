// What the road pushes on a tyre with, given where it touches (ContactKinematics) and how
// it slips (SlipQuantities). The normal part comes first because the slip of the
// relaxation variant needs the contact indicator and the horizontal forces need the load.
// The linear law of the wheel paper is linear_force_law.hpp; a Magic Formula is one more
// ForceLaw in a new file.
//
// Forces on the wheel at its contact point: F = Fx e_l + Fy e_t + Fz n.
#pragma once

#include "tyre/contact_geometry.hpp"
#include "tyre/slip.hpp"

namespace bikegen::tyre {

struct NormalContact {
  ex in_contact;         // 1 while the tyre is compressed, 0 in the air
  ex Fz;                 // normal load [N]
  ex spring_energy;      // energy in the vertical spring [J]
};

struct HorizontalForces {
  ex Fx, Fy;             // along e_l and e_t [N]
};

class ForceLaw {
 public:
  virtual ~ForceLaw() = default;
  virtual NormalContact normal(const ContactKinematics& k) const = 0;
  virtual HorizontalForces horizontal(const NormalContact& n, const SlipQuantities& s) const = 0;
  // Slip stiffnesses at zero slip and zero load (for the relaxation springs' energy).
  virtual SlipStiffness small_slip_stiffness() const = 0;
};

}  // namespace bikegen::tyre
