#include "core/function_chain_rule.hpp"

#include <ginac/ginac.h>

namespace bikegen {

namespace {

// GiNaC keeps the function table and the partial derivative protected; a derived class may
// name them (the member pointer is then one of GiNaC::function, called on a plain function).
struct FunctionTable : GiNaC::function {
  static std::vector<GiNaC::function_options>& options() { return registered_functions(); }
  static constexpr auto partial = &FunctionTable::pderivative;
};

GiNaC::ex chain_rule(const GiNaC::exvector& args, const GiNaC::symbol& s) {
  // GiNaC sets current_serial to the function being differentiated before calling here;
  // read it before differentiating the arguments, which may hold other functions.
  const GiNaC::function f(GiNaC::function::current_serial, args);
  GiNaC::ex result;
  for (unsigned i = 0; i < args.size(); ++i) {
    const GiNaC::ex d = args[i].diff(s);
    if (!d.is_zero()) result += (f.*FunctionTable::partial)(i) * d;
  }
  return result;
}

}  // namespace

void install_function_chain_rule() {
  // The functions the models use (the ones codegen/expr_graph.cpp spells in C). Not every
  // registered one: some of GiNaC's (abs, Order, ...) have an explicit derivative of their
  // own, which this must not replace, and function_options does not tell which.
  struct Named {
    const char* name;
    unsigned nparams;
  };
  static const Named kFunctions[] = {
      {"sin", 1}, {"cos", 1}, {"tan", 1}, {"asin", 1}, {"acos", 1}, {"atan", 1}, {"atan2", 2},
      {"exp", 1}, {"log", 1}, {"nabs", 1}, {"nsign", 1}, {"nramp", 1}, {"nstep", 1},
  };
  for (const Named& f : kFunctions)
    FunctionTable::options()[GiNaC::function::find_function(f.name, f.nparams)].expl_derivative_func(chain_rule);
}

}  // namespace bikegen
