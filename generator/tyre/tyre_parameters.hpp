// The bicycle tyre's parameters, declared once: the fields of the runtime's tyre data file
// (runtime/data/tyres/*.txt), with units, descriptions, default values and their sources
// (README.md, "Tyre parameters"). The tyre models take their default values, and the
// parameters they share with the file their units and descriptions, from here; bikegen
// emits the table as generated/parameter_tables/bicycle_tyre_parameters.h and the
// documented defaults file generated/parameter_tables/bicycle_tyre_default.txt.
#pragma once

#include "core/parameter_table.hpp"
#include "tyre/tyre.hpp"

namespace bikegen::tyre::data {

// Field order of the data file.
enum Field : int {
  kKz,             // vertical stiffness
  kCz,             // vertical damping
  kCaPerLoad,      // cornering stiffness per unit load
  kCkPerLoad,      // longitudinal slip stiffness per unit load
  kCgPerLoad,      // camber stiffness per unit load
  kSigmaAlpha,     // lateral relaxation length
  kSigmaKappa,     // longitudinal relaxation length
  kLoadDependent,  // 0: constant stiffness at the static load, 1: proportional to the load
  kCount
};

const ParameterFact& fact(Field f);
inline double value(Field f) { return fact(f).value; }

// The default tyre at a wheel of static load `load` [N], in the wheel paper's form
// (load_dependent = 0): constant stiffnesses, the per-load values times the load.
KnifeEdgeLinearDefaults at_static_load(double radius, double load);

ParameterTable table();

}  // namespace bikegen::tyre::data
