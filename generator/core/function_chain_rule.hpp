// GiNaC differentiates a function (sin, cos, nabs, ...) by trying the function's explicit
// derivative first and, when it has none, catching the exception that attempt throws and
// applying the chain rule. The functions the models use (GiNaC's sin, cos, ... and the
// project's nabs, ...) have none, so every one of them met by diff threw and caught an
// exception: 22,414 in a full regeneration, 5 % of its instructions (callgrind), spent
// building the models (Kane's method, the no-slip bicycle's linearisation).
#pragma once

namespace bikegen {

// Gives the GiNaC functions the models use (sin, cos, tan, asin, acos, atan, atan2, exp,
// log and the project's nabs, nsign, nramp, nstep) an explicit derivative that applies
// the chain rule as GiNaC's fallback does (sum over the arguments whose derivative is not
// zero of the partial derivative times that derivative, in argument order), so that diff
// gives the same expressions without throwing. Idempotent; called by
// register_nonsmooth_functions.
void install_function_chain_rule();

}  // namespace bikegen
