// Kane's method with kinematic constraints, and its exact linearisation about a steady
// motion.
//
// A constrained system is described by its unconstrained Kane equations over all n speeds,
//     M(q) u' = f(t, q, u, inputs)        (no constraint forces),
// m velocity constraints, linear and homogeneous in the speeds (rolling without slip),
//     A(q) u = 0,                          speeds ordered independent first, dependent last,
// and holonomic constraints h(q) = 0, each fixing one dependent coordinate.
//
// Nothing here inverts a matrix of expressions in q. The nonlinear equations are emitted
// unreduced (M, f, A and the bias c of A u' + c = 0) and the runtime eliminates the dependent
// speeds numerically, by a pivoted factorisation of A_dep at the current state: SymPy's
// symbolic LU of A_dep divides by pivots that vanish on the upright bicycle and yields 0/0.
// The linearisation does divide, but only by the determinant of A_dep and the holonomic
// Jacobian at the operating point: expressions in the parameters alone, checked non-zero at
// the given parameter values (for the bicycle they are -w^2 rF and -w).
#pragma once

#include "core/symbols.hpp"
#include "mechanics/kane.hpp"

#include <ginac/ginac.h>

#include <vector>

namespace bikegen::mech {

struct ConstrainedSystem {
  std::vector<ex> q;            // coordinates
  std::vector<ex> u;            // speeds: the n - m independent first, then the m dependent
  std::vector<ex> qdot;         // q' = N(q) u
  std::vector<ex> mass_matrix;  // n x n, row-major, over all speeds
  std::vector<ex> forcing;      // n
  std::vector<ex> velocity_constraints;   // m expressions A(q) u, linear in u
  std::vector<ex> holonomic;              // h(q), one expression per constraint
  std::vector<int> dependent_coordinates;  // q index fixed by each holonomic constraint
  std::size_t n_independent() const { return u.size() - velocity_constraints.size(); }
};

// A (m x n, column-major, for a kernel array) of rows that are linear in u: A_ij = d row_i/d u_j.
std::vector<ex> constraint_matrix(const std::vector<ex>& rows, const std::vector<ex>& u);

// c(q, u) with A(q) u' + c(q, u) = 0 along every motion that keeps A u = 0: the time
// derivative of the rows with the u' terms left out.
std::vector<ex> constraint_bias(const TimeDerivative& dt, const std::vector<ex>& rows);

// The linearised equations in second-order form M x'' + C x' + K x = F about a steady
// motion, for x = the chosen independent coordinates, whose rates must be (to first order)
// the chosen independent speeds. M, C, K are row-major k x k.
struct SecondOrderForm {
  std::size_t k = 0;
  std::vector<ex> M, C, K;
};

struct SteadyMotion {
  GiNaC::exmap point;         // value of every coordinate and speed (u' = 0 throughout)
  std::vector<int> coordinates;  // q indices of x
  std::vector<int> speeds;       // u indices of x' (independent speeds)
  // Numbers for every parameter (and any symbol the point uses, such as the speed), at
  // which the assumptions are checked: the point satisfies the constraints, is an
  // equilibrium, the pivots are non-zero, x' equals the chosen speeds, the remaining
  // independent speeds decouple from x. A failed check throws std::logic_error naming it.
  GiNaC::exmap check_values;
};

// Linearisation of the constrained Kane equations (Kane and Levinson 1985, ch. 6; the
// constraint forces enter through the multipliers of the unreduced equations):
//   M u' = f + A^T lambda,  A u = 0,  h = 0.
// At the steady motion u' = 0, so lambda0 = -A_dep^-T f_dep, and for perturbations
//   dq = Q dx,  du = T du_ind + S dx,  du' = T du_ind' + S dx'
// with T = [I; -A_dep^-1 A_ind] and S = [0; -A_dep^-1 (d(A u)/dq) Q]; the reduced equations
// T^T (M du' - (df/dq + d(A^T lambda0)/dq) dq - df/du du) = 0 give, in the rows and columns of
// the chosen speeds,
//   M = T^T M T,  C = T^T M S - T^T f_u T,  K = -T^T ((f_q + A_q^T lambda0) Q + f_u S).
SecondOrderForm linearise_steady_motion(const ConstrainedSystem& sys, const SteadyMotion& op);

}  // namespace bikegen::mech
