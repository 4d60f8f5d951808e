// Parameter-only terms hoisted after CSE (codegen/parameter_terms.hpp): what becomes a term,
// what does not, that hoisting never adds an operation to a kernel, and that the kernel
// with its terms substituted back computes what it computed before (evaluated here on the
// graphs, in double, at random parameter and state values).
#include "codegen/c_printer.hpp"
#include "codegen/expr_graph.hpp"
#include "codegen/kernel.hpp"
#include "codegen/parameter_terms.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

using bikegen::codegen::ExprGraph;
using bikegen::codegen::kParameterTermBase;
using bikegen::codegen::Node;
using bikegen::codegen::Op;
using bikegen::codegen::OutputArray;
using bikegen::codegen::ParameterTerms;
using bikegen::codegen::ResolvedSymbol;
using GiNaC::ex;

namespace {

// Symbols: q and u are state (ids 0, 1), parameters 100 and up.
struct Symbols {
  GiNaC::symbol q{"q"}, u{"u"}, mB{"mB"}, mF{"mF"}, g{"g"}, lambda{"lambda"}, c{"c"};
  std::map<std::string, int> ids{{"q", 0}, {"u", 1}, {"mB", 100}, {"mF", 101}, {"g", 102}, {"lambda", 103}, {"c", 104}};
  bikegen::codegen::SymbolResolver resolver() const {
    return [this](const ex& s) -> ResolvedSymbol { return {ids.at(GiNaC::ex_to<GiNaC::symbol>(s).get_name())}; };
  }
};

bool is_parameter(int id) { return id >= 100 && id < 200; }

// The value of node `id` of `g` with symbols at `values` and term k at terms[k].
double value(const ExprGraph& g, int id, const std::map<int, double>& values, const std::vector<double>& terms) {
  const Node& n = g.node(id);
  std::vector<double> a;
  for (int x : n.args) a.push_back(value(g, x, values, terms));
  switch (n.op) {
    case Op::kSymbol:
      return n.payload >= kParameterTermBase ? terms.at(n.payload - kParameterTermBase) : values.at(n.payload);
    case Op::kNumber: return n.value;
    case Op::kAdd: {
      double s = 0;
      for (double x : a) s += x;
      return s;
    }
    case Op::kMul: {
      double s = 1;
      for (double x : a) s *= x;
      return s;
    }
    case Op::kPowInt: return std::pow(a[0], n.payload);
    case Op::kSqrt: return std::sqrt(a[0]);
    case Op::kFunc:
      switch (static_cast<bikegen::codegen::Function>(n.payload)) {
        case bikegen::codegen::Function::kSin: return std::sin(a[0]);
        case bikegen::codegen::Function::kCos: return std::cos(a[0]);
        default: break;
      }
      break;
    default: break;
  }
  ADD_FAILURE() << "node kind not evaluated by this test";
  return 0;
}

struct Hoisted {
  long ops_before = 0, ops_after = 0;
  int terms = 0;
  std::string code;
};

// One kernel of `outputs`: optimised, printed, hoisted, printed again; the values of its
// outputs before and after (with the terms from the terms graph) compared at 5 points.
Hoisted hoist(const Symbols& s, const std::vector<ex>& outputs) {
  ExprGraph g(s.resolver());
  for (const auto& e : outputs) g.add_output(e);
  g.optimise();
  const std::vector<OutputArray> layout{{"y", 0, static_cast<int>(outputs.size())}};
  std::map<int, std::string> names;
  for (const auto& [n, id] : s.ids) names[id] = n;
  auto name = [&](int id) {
    return id >= kParameterTermBase ? "pt" + std::to_string(id - kParameterTermBase) : names.at(id);
  };
  Hoisted h;
  h.ops_before = bikegen::codegen::print_c(g, layout, name).ops.total();
  const ExprGraph before = g.extract(g.outputs());
  ParameterTerms pt(s.resolver(), is_parameter, kParameterTermBase);
  pt.hoist(g);
  const std::vector<int> terms = pt.number_terms({&g});
  h.terms = static_cast<int>(terms.size());
  const auto printed = bikegen::codegen::print_c(g, layout, name);
  h.ops_after = printed.ops.total();
  h.code = printed.temporaries_code + printed.assignments.at(0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(0.3, 1.7);
  for (int k = 0; k < 5; ++k) {
    std::map<int, double> values;
    for (const auto& [n, id] : s.ids) values[id] = d(rng);
    std::vector<double> t;
    for (int r : terms) t.push_back(value(pt.graph(), r, values, {}));
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      const double a = value(before, before.outputs()[i], values, {}), b = value(g, g.outputs()[i], values, t);
      EXPECT_NEAR(a, b, 1e-14 * (1 + std::fabs(a))) << "output " << i << " at point " << k;
    }
  }
  return h;
}

TEST(ParameterTerms, FunctionsAndProductsOfParametersBecomeTerms) {
  Symbols s;
  // sin and cos of a parameter, a product of parameters in a product with a state.
  const Hoisted h = hoist(s, {sin(s.lambda) * s.u + cos(s.lambda) * s.q, s.mB * s.g * sin(s.q)});
  EXPECT_EQ(h.terms, 3) << h.code;  // sin(lambda), cos(lambda), mB*g
  EXPECT_EQ(h.ops_before - h.ops_after, 3) << h.code;  // two calls and one multiply gone
  EXPECT_EQ(h.code.find("sin(lambda)"), std::string::npos) << h.code;
}

TEST(ParameterTerms, BareAndNegatedParametersStay) {
  Symbols s;
  // -c prints as a subtraction, c and 2 are loads: nothing to hoist.
  const Hoisted h = hoist(s, {s.u - s.c, s.c * s.q, 2 * s.u});
  EXPECT_EQ(h.terms, 0) << h.code;
  EXPECT_EQ(h.ops_before, h.ops_after);
}

TEST(ParameterTerms, AParameterOnlyOutputIsATerm) {
  Symbols s;
  const Hoisted h = hoist(s, {s.mB * s.g + s.mF * s.g, s.u * s.q});
  EXPECT_EQ(h.terms, 1) << h.code;
  EXPECT_EQ(h.ops_after, 1) << h.code;  // u*q
}

TEST(ParameterTerms, CseSharingIsKeptAndNoOperationIsAdded) {
  Symbols s;
  // g*sin(q) is shared by two products with different masses: CSE makes it one
  // temporary, and hoisting must not split it (grouping mB*g and mF*g before CSE did).
  const ex gs = s.g * sin(s.q);
  const Hoisted h = hoist(s, {s.mB * gs * s.u, s.mF * gs * s.u, s.mB * gs + s.c * s.lambda * s.u,
                              pow(s.lambda, 2) * s.q + 3 * s.mB * s.mF * s.u});
  EXPECT_LE(h.ops_after, h.ops_before) << h.code;
  EXPECT_GT(h.terms, 0) << h.code;
}

}  // namespace
