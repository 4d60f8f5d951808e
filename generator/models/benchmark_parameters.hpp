// The benchmark bicycle's 25 parameters and g, declared once: names, units, descriptions
// and the default values of Meijaard, Papadopoulos, Ruina and Schwab (2007), Table 1, in
// the benchmark's own axes (x forward, y right, z down). Both bicycle models declare their
// parameters from this table (the tyred one adds a remark where it uses other axes), and
// bikegen emits it as generated/parameter_tables/benchmark_bicycle_parameters.h for the
// runtime's BicycleParameters reader.
#pragma once

#include "core/parameter_table.hpp"
#include "core/symbols.hpp"

#include <array>
#include <functional>
#include <string>

namespace bikegen::models::benchmark {

// Table 1 order, which is also the order of the models' parameter vectors.
enum Parameter : int {
  kW, kC, kLambda, kG,
  kRR, kMR, kIRxx, kIRyy,
  kXB, kZB, kMB, kIBxx, kIByy, kIBzz, kIBxz,
  kXH, kZH, kMH, kIHxx, kIHyy, kIHzz, kIHxz,
  kRF, kMF, kIFxx, kIFyy,
  kCount
};

const ParameterFact& fact(Parameter p);
inline double value(Parameter p) { return fact(p).value; }

// Static wheel loads [N] of the upright bicycle with the default values, from its mass
// distribution.
double front_static_load();
double rear_static_load();

// A model's remark on one parameter (for example the axes it is given in), "" for none.
using Remark = std::function<std::string(Parameter)>;

// Declares the 26 parameters in table order under the benchmark's names; a remark is added
// to the description inside its closing parenthesis, or as one.
std::array<GiNaC::ex, kCount> declare(SymbolRegistry& reg, const Remark& remark = nullptr);

ParameterTable table();

}  // namespace bikegen::models::benchmark
