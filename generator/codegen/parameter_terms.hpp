// Parameter-only terms hoisted out of a model's kernels (issue 9, point 3), after CSE.
//
// Each kernel is optimised (CSE) on its own first; then, in its optimised graph, every
// maximal subexpression that depends on parameters only, and every group of two or more
// parameter-only operands of one sum or product, becomes a term: a symbol read from the
// kernel argument `terms`, its value computed once per parameter set by the model's
// parameter-terms kernel. Hoisting after CSE only ever removes operations from a kernel
// (each term was at least one operation there; its operands' loads become one load), so no
// kernel gets worse, and it keeps the sharing CSE found. Hoisting before CSE (grouping
// mB*g*sin(q) as term(mB*g)*sin(q) in the model's graph) split products CSE would have
// shared, and the tyred bicycle's step_jacobians grew from 7,939 to 7,992 operations.
//
// Rules, from measurement (README, "Parameter terms"):
// - a bare parameter or number is never a term (a load either way);
// - nor is the negation of one (-p prints as a subtraction at no cost);
// - a coefficient of -1 of a product does not join a group (it prints as a subtraction);
// - everything else that depends on parameters only is hoisted: it saves at least one
//   operation in the kernel that uses it.
#pragma once

#include "codegen/expr_graph.hpp"

#include <functional>
#include <unordered_map>
#include <vector>

namespace bikegen::codegen {

class ParameterTerms {
 public:
  // `is_parameter(symbol id)`: whether a symbol is a parameter; term symbols get the ids
  // `term_symbol_base + k`, k the term's index in the model's table.
  ParameterTerms(SymbolResolver resolver, std::function<bool(int)> is_parameter, int term_symbol_base);

  // Replaces, in place, the parameter-only terms of the optimised kernel graph `g` by term
  // symbols (provisional ids until number_terms). Returns the number of nodes replaced.
  int hoist(ExprGraph& g);
  // Numbers the terms in first-use order over `kernels` (in order; each walked depth-first
  // from its outputs through the arguments in order), rewrites their term symbols to the
  // final ids and returns the terms, as roots of graph(), in that order. Terms no kernel
  // uses any more are dropped.
  std::vector<int> number_terms(const std::vector<ExprGraph*>& kernels);
  // The graph holding the terms' expressions (rebuilt through the simplifying constructors,
  // so a term met in several kernels is one node).
  ExprGraph& graph() { return terms_; }

 private:
  // The node `id` of `g` as a node of terms_ (memoised in imported_ during one hoist).
  int import(const ExprGraph& g, int id);
  ExprGraph terms_;
  std::function<bool(int)> is_parameter_;
  int base_;
  std::unordered_map<int, int> imported_;
};

}  // namespace bikegen::codegen
