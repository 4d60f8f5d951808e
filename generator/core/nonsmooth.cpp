#include "core/nonsmooth.hpp"

#include "core/function_chain_rule.hpp"

namespace bikegen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

bool is_real_number(const ex& x) {
  return GiNaC::is_exactly_a<numeric>(x) && GiNaC::ex_to<numeric>(x).is_real();
}

ex nabs_eval(const ex& x) {
  if (is_real_number(x)) return GiNaC::abs(GiNaC::ex_to<numeric>(x));
  return nabs(x).hold();
}
ex nabs_deriv(const ex& x, unsigned) { return nsign(x); }

ex nsign_eval(const ex& x) {
  if (is_real_number(x)) {
    const numeric& n = GiNaC::ex_to<numeric>(x);
    return n.is_zero() ? ex(0) : (n.is_positive() ? ex(1) : ex(-1));
  }
  return nsign(x).hold();
}
ex nsign_deriv(const ex&, unsigned) { return 0; }

ex nramp_eval(const ex& x) {
  if (is_real_number(x)) return GiNaC::ex_to<numeric>(x).is_positive() ? x : ex(0);
  return nramp(x).hold();
}
ex nramp_deriv(const ex& x, unsigned) { return nstep(x); }

ex nstep_eval(const ex& x) {
  if (is_real_number(x)) return GiNaC::ex_to<numeric>(x).is_positive() ? ex(1) : ex(0);
  return nstep(x).hold();
}
ex nstep_deriv(const ex&, unsigned) { return 0; }

// evalf: evaluate the argument numerically, then the function itself.
ex nabs_evalf(const ex& x) { return nabs_eval(x.evalf()); }
ex nsign_evalf(const ex& x) { return nsign_eval(x.evalf()); }
ex nramp_evalf(const ex& x) { return nramp_eval(x.evalf()); }
ex nstep_evalf(const ex& x) { return nstep_eval(x.evalf()); }

}  // namespace

REGISTER_FUNCTION(nabs, eval_func(nabs_eval).evalf_func(nabs_evalf).derivative_func(nabs_deriv))
REGISTER_FUNCTION(nsign, eval_func(nsign_eval).evalf_func(nsign_evalf).derivative_func(nsign_deriv))
REGISTER_FUNCTION(nramp, eval_func(nramp_eval).evalf_func(nramp_evalf).derivative_func(nramp_deriv))
REGISTER_FUNCTION(nstep, eval_func(nstep_eval).evalf_func(nstep_evalf).derivative_func(nstep_deriv))

void register_nonsmooth_functions() {
  // Touch the serials so the static registrations above cannot be dropped by the linker.
  (void)nabs_SERIAL::serial;
  (void)nsign_SERIAL::serial;
  (void)nramp_SERIAL::serial;
  (void)nstep_SERIAL::serial;
  // Every process that builds models calls this first: from here on diff differentiates
  // functions without throwing an exception (core/function_chain_rule.hpp).
  install_function_chain_rule();
}

}  // namespace bikegen
