// Non-smooth functions with a stated derivative at the kink and a stated C spelling.
//
// GiNaC's own abs(x) differentiates to x/abs(x), which is 0/0 at x = 0: exactly the slip of
// a wheel at rest. These functions fix the value of the derivative at the kink instead:
//
//   nabs(x)  = |x|          d/dx = nsign(x)        C: fabs(x)
//   nsign(x) = sign(x)      d/dx = 0               C: (x > 0 ? 1 : (x < 0 ? -1 : 0)), sign(0) = 0
//   nramp(x) = max(x, 0)    d/dx = nstep(x)        C: fmax(x, 0.0)
//   nstep(x) = x > 0 ? 1:0  d/dx = 0               C: (x > 0 ? 1 : 0), step(0) = 0
//
// So d|x|/dx at 0 is 0 and d max(x,0)/dx at 0 is 0: the one-sided choices a subgradient
// allows, and the ones that keep Jacobians finite everywhere.
#pragma once

#include <ginac/ginac.h>

namespace bikegen {

DECLARE_FUNCTION_1P(nabs)
DECLARE_FUNCTION_1P(nsign)
DECLARE_FUNCTION_1P(nramp)
DECLARE_FUNCTION_1P(nstep)

// Called once at start-up so that the registration objects are linked in; also installs
// the chain rule that lets diff differentiate functions without exceptions.
void register_nonsmooth_functions();

}  // namespace bikegen
