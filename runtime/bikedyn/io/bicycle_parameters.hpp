// The parameters of the Whipple bicycle (25, and g) (Meijaard, Papadopoulos, Ruina and Schwab 2007),
// read from the BicycleParameters text format (`name = value+/-uncertainty`, `lam` is the
// steer-axis tilt lambda) and checked for physical sense.
//
// Axes as in the benchmark: x forward, y to the right, z down; the rear contact point is
// the origin of the upright reference configuration (so zB, zH are negative).
#pragma once

#include <array>
#include <string>

namespace bikedyn {

struct BicycleParameters {
  double w = 0, c = 0, lambda = 0, g = 0;
  double rR = 0, mR = 0, IRxx = 0, IRyy = 0;
  double xB = 0, zB = 0, mB = 0, IBxx = 0, IByy = 0, IBzz = 0, IBxz = 0;
  double xH = 0, zH = 0, mH = 0, IHxx = 0, IHyy = 0, IHzz = 0, IHxz = 0;
  double rF = 0, mF = 0, IFxx = 0, IFyy = 0;

  // The 26 field names in the benchmark order (lambda, not lam).
  static const std::array<const char*, 26>& names();
  double& operator[](const std::string& name);
  double operator[](const std::string& name) const;

  // The benchmark bicycle of Meijaard et al. (2007), Table 1.
  static BicycleParameters benchmark();
};

// Reads a BicycleParameters file. Every one of the 25 fields must be present exactly once;
// unknown fields, missing fields and unphysical values are errors naming the file, the
// field and what was expected.
BicycleParameters read_bicycle_parameters(const std::string& path);

// Throws std::invalid_argument if a value is unphysical: non-positive mass, radius,
// wheelbase or g; |lambda| >= pi/2; an inertia tensor that is not positive definite or
// whose principal moments violate the triangle inequality. `source` names the origin
// (a file path) in the message.
void validate(const BicycleParameters& p, const std::string& source);

}  // namespace bikedyn
