// Tyre data for the tyred bicycle, read from a documented text file of its own
// (runtime/data/tyres/*.txt): `name = value` lines, a field applying to both wheels, or with the
// suffix R (rear) or F (front) for one wheel.
//
//   kz           vertical stiffness [N/m]
//   cz           vertical damping [N s/m]
//   Ca_per_load  cornering stiffness per unit vertical load [1/rad]
//   Ck_per_load  longitudinal slip stiffness per unit vertical load [-]
//   Cg_per_load  camber stiffness per unit vertical load [1/rad]
//   sigma_alpha  lateral relaxation length [m]
//   sigma_kappa  longitudinal relaxation length [m]
//   load_dependent  0: stiffnesses are constants, the per-load values times the wheel's
//                   static load (the wheel paper's form); 1: they scale with the
//                   instantaneous load
//
// The static loads follow from the bicycle's mass distribution.
#pragma once

#include "bikedyn/io/bicycle_parameters.hpp"

#include <string>

namespace bikedyn {

struct TyreData {
  double kz = 120e3;
  double cz = 4000.0;
  double Ca_per_load = 11.46;
  double Ck_per_load = 11.46;
  double Cg_per_load = 0.573;
  double sigma_alpha = 0.25;
  double sigma_kappa = 0.25;
  bool load_dependent = false;
};

struct BicycleTyres {
  TyreData rear, front;
  std::string source = "built-in defaults";
};

// The defaults (README.md, "Tyre parameters", cites their sources).
BicycleTyres default_tyres();
// Reads a tyre file; starts from the defaults, every field optional, unknown fields errors.
BicycleTyres read_tyre_file(const std::string& path);

// Static vertical loads [N] of the upright bicycle on flat ground.
struct StaticLoads {
  double rear = 0, front = 0;
};
StaticLoads static_loads(const BicycleParameters& p);

}  // namespace bikedyn
