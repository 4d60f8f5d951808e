// Derivatives formed on the generator's expression graph (ExprGraph::derivative, forward
// mode, and ExprGraph::gradient, reverse mode, each also after simplify_identities, as the
// generator emits them) against GiNaC's diff of the same expressions: both are evaluated at random points, GiNaC's with 30 digits from the exact
// values of the doubles the graph receives, and they must agree to the graph's rounding
// error.
//
// The graph's rounding error is bounded by a running error analysis done alongside its
// evaluation (first order, unit roundoff u = 2^-53): a constant carries u |c| (its decimal
// or rational value rounded to a double), a sum adds (n - 1) u sum |x_i| to the errors of
// its terms, a product sum_i e_i prod_{j != i} |x_j| + (n - 1) u |x|, a function
// |f'(x)| e_x + 2 u |f(x)| (libm is faithful to about an ulp). A wrong derivative rule is
// off by the size of the derivative itself, far above this bound; the bound is checked for
// being tight, too (it must not hide such an error by being huge).
//
// Points include the kinks of the project's non-smooth functions (core/nonsmooth.hpp),
// where the stated derivatives (d|x| = sign x = 0, d max(x, 0) = step x = 0 at x = 0)
// must come out exactly as GiNaC's diff of the same functions gives them.
#include "codegen/expr_graph.hpp"
#include "core/model.hpp"
#include "core/nonsmooth.hpp"
#include "models/models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace bikedyn::test {
namespace {

using bikegen::codegen::ExprGraph;
using bikegen::codegen::Function;
using bikegen::codegen::Node;
using bikegen::codegen::Op;
using bikegen::codegen::ResolvedSymbol;
using GiNaC::ex;

constexpr double kU = std::numeric_limits<double>::epsilon() / 2;
constexpr int kDigits = 30;

struct Value {
  double v = 0;
  double err = 0;  // bound on |v - exact value of the node at the point|
};

// Evaluates every node of `g` at the symbol values `at` (by symbol id), with an error bound.
std::vector<Value> evaluate(const ExprGraph& g, const std::map<int, double>& at) {
  std::vector<Value> val(g.nodes().size());
  for (std::size_t id = 0; id < g.nodes().size(); ++id) {
    const Node& n = g.node(static_cast<int>(id));
    auto arg = [&](std::size_t i) { return val[n.args[i]]; };
    Value r;
    switch (n.op) {
      case Op::kSymbol: r = {at.at(n.payload), 0.0}; break;
      case Op::kNumber: r = {n.value, kU * std::fabs(n.value)}; break;
      case Op::kAdd: {
        double abs_sum = 0;
        for (std::size_t i = 0; i < n.args.size(); ++i) {
          r.v += arg(i).v;
          r.err += arg(i).err;
          abs_sum += std::fabs(arg(i).v);
        }
        r.err += static_cast<double>(n.args.size() - 1) * kU * abs_sum;
        break;
      }
      case Op::kMul: {
        r.v = 1;
        for (std::size_t i = 0; i < n.args.size(); ++i) {
          r.v *= arg(i).v;
          double others = arg(i).err;
          for (std::size_t j = 0; j < n.args.size(); ++j)
            if (j != i) others *= std::fabs(arg(j).v);
          r.err += others;
        }
        r.err += static_cast<double>(n.args.size() - 1) * kU * std::fabs(r.v);
        break;
      }
      case Op::kPowInt: {
        const Value b = arg(0);
        const int k = n.payload;
        r.v = std::pow(b.v, k);
        r.err = std::fabs(k * std::pow(b.v, k - 1)) * b.err + (std::abs(k) + 1) * kU * std::fabs(r.v);
        break;
      }
      case Op::kSqrt: {
        const Value b = arg(0);
        r.v = std::sqrt(b.v);
        r.err = (r.v > 0 ? b.err / (2 * r.v) : std::sqrt(b.err)) + kU * r.v;
        break;
      }
      case Op::kPowReal: {
        const Value b = arg(0), e = arg(1);
        r.v = std::pow(b.v, e.v);
        r.err = std::fabs(e.v * std::pow(b.v, e.v - 1)) * b.err + std::fabs(r.v * std::log(b.v)) * e.err +
                2 * kU * std::fabs(r.v);
        break;
      }
      case Op::kFunc: {
        const Value x = arg(0);
        double slope = 0;  // |f'(x)|
        switch (static_cast<Function>(n.payload)) {
          case Function::kSin: r.v = std::sin(x.v); slope = std::fabs(std::cos(x.v)); break;
          case Function::kCos: r.v = std::cos(x.v); slope = std::fabs(std::sin(x.v)); break;
          case Function::kTan: r.v = std::tan(x.v); slope = 1 + r.v * r.v; break;
          case Function::kAsin: r.v = std::asin(x.v); slope = 1 / std::sqrt(1 - x.v * x.v); break;
          case Function::kAcos: r.v = std::acos(x.v); slope = 1 / std::sqrt(1 - x.v * x.v); break;
          case Function::kAtan: r.v = std::atan(x.v); slope = 1 / (1 + x.v * x.v); break;
          case Function::kExp: r.v = std::exp(x.v); slope = r.v; break;
          case Function::kLog: r.v = std::log(x.v); slope = 1 / std::fabs(x.v); break;
          case Function::kAbs: r.v = std::fabs(x.v); slope = 1; break;
          case Function::kRamp: r.v = x.v > 0 ? x.v : 0.0; slope = 1; break;
          case Function::kSign:
            r.v = x.v > 0 ? 1.0 : (x.v < 0 ? -1.0 : 0.0);
            if (x.err > 0 && std::fabs(x.v) <= x.err) r.err = 2;  // the argument's sign is not certain
            break;
          case Function::kStep:
            r.v = x.v > 0 ? 1.0 : 0.0;
            if (x.err > 0 && std::fabs(x.v) <= x.err) r.err = 1;
            break;
          case Function::kAtan2: {
            const Value y = arg(0), xx = arg(1);
            r.v = std::atan2(y.v, xx.v);
            const double r2 = y.v * y.v + xx.v * xx.v;
            r.err = (std::fabs(xx.v) * y.err + std::fabs(y.v) * xx.err) / r2 + 2 * kU * std::fabs(r.v);
            break;
          }
        }
        if (static_cast<Function>(n.payload) != Function::kAtan2)
          r.err += slope * x.err + 2 * kU * std::fabs(r.v);
        break;
      }
    }
    val[id] = r;
  }
  return val;
}

// The exact value of a double as a GiNaC float of `digits` digits (a double has 53 bits:
// exact). Arithmetic on GiNaC floats keeps the precision of its operands, so the values
// are made at the precision of the evaluation.
ex exact(double v, int digits = kDigits) {
  GiNaC::Digits = digits;
  int e = 0;
  const double m = std::frexp(v, &e);
  const ex r = (GiNaC::numeric(static_cast<long long>(std::ldexp(m, 53))) * GiNaC::pow(GiNaC::numeric(2), e - 53)).evalf();
  GiNaC::Digits = kDigits;
  return r;
}

double ginac_value(const ex& e, const GiNaC::exmap& at, int digits = kDigits) {
  GiNaC::Digits = digits;
  const ex v = e.subs(at, GiNaC::subs_options::no_pattern).evalf();
  GiNaC::Digits = kDigits;
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return std::nan("");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

// GiNaC's own error at kDigits: where the graph cancelled like terms symbolically and
// gives an exact 0, GiNaC's 30-digit sum of them leaves ~1e-39. Measured against twice as
// many digits, only for entries that fail without it (it is slow).
double ginac_error(const ex& e, const std::vector<ex>& symbols, const std::vector<double>& point,
                   double at_digits) {
  GiNaC::exmap at;
  for (std::size_t s = 0; s < symbols.size(); ++s) at[symbols[s]] = exact(point[s], 2 * kDigits);
  return std::fabs(ginac_value(e, at, 2 * kDigits) - at_digits);
}

// A set of expressions in some symbols, with their values at points.
struct Problem {
  std::vector<ex> f;
  std::vector<ex> vars;           // GiNaC symbols to differentiate by
  std::vector<ex> all_symbols;    // every symbol the expressions use
  std::function<ResolvedSymbol(const ex&)> resolve;
  std::vector<std::string> names; // of f, for messages
};

struct Checked {
  long entries = 0;
  long nonzero = 0;
  double worst = 0;            // max |graph - GiNaC| / bound
  double worst_bound_rel = 0;  // max bound / max(|GiNaC| of the Jacobian), over entries
  long factorings = 0;         // by distribute_sums, so that a test knows it was exercised
};

// Compares the Jacobian of problem.f by problem.vars formed on the graph (forward mode,
// reverse mode and vertex elimination) with GiNaC's diff at each point; returns failures
// as text.
std::string compare(const Problem& pb, const std::vector<std::vector<double>>& points, Checked& st) {
  bikegen::register_nonsmooth_functions();
  ExprGraph g(pb.resolve);
  std::vector<int> f;
  for (const auto& e : pb.f) f.push_back(g.add_expression(e));
  std::vector<int> vars;
  for (const auto& v : pb.vars) vars.push_back(pb.resolve(v).id);
  const auto forward = g.jacobian(f, vars, ExprGraph::JacobianMode::kForward);
  const auto reverse = g.jacobian(f, vars, ExprGraph::JacobianMode::kReverse);
  const auto eliminated = g.jacobian(f, vars, ExprGraph::JacobianMode::kElimination);
  // Differentiated on the code list of f (its CSE temporaries kept whole as vertices).
  const auto on_code = g.jacobian_on_code(
      f, vars,
      {ExprGraph::JacobianMode::kForward, ExprGraph::JacobianMode::kReverse, ExprGraph::JacobianMode::kElimination});
  const auto& forward_on_code = on_code[0];
  const auto& reverse_on_code = on_code[1];
  const auto& eliminated_on_code = on_code[2];
  // What the generator emits: identities at generic points made exact (every mode).
  const auto simplified_forward = g.simplify_identities(forward);
  const auto simplified_reverse = g.simplify_identities(reverse);
  const auto simplified_eliminated = g.simplify_identities(eliminated);
  // And with common factors distributed out of its sums (a graph of its own, numbered so
  // that every node follows its arguments, as evaluate() needs).
  ExprGraph distributed = g.extract(simplified_eliminated);
  distributed.canonicalise();
  const int factorings = distributed.distribute_sums();
  distributed.canonicalise();
  const std::vector<int> distributed_entries = distributed.outputs();
  std::vector<ex> reference;  // GiNaC's diff, column-major
  for (const auto& v : pb.vars)
    for (const auto& e : pb.f) reference.push_back(e.diff(GiNaC::ex_to<GiNaC::symbol>(v)));

  std::string failures;
  for (const auto& point : points) {
    std::map<int, double> at;
    GiNaC::exmap exact_at;
    std::string where;
    for (std::size_t s = 0; s < pb.all_symbols.size(); ++s) {
      at[pb.resolve(pb.all_symbols[s]).id] = point[s];
      exact_at[pb.all_symbols[s]] = exact(point[s]);
      char buf[80];
      std::snprintf(buf, sizeof buf, "%s%s=%.17g", s ? ", " : "",
                    GiNaC::ex_to<GiNaC::symbol>(pb.all_symbols[s]).get_name().c_str(), point[s]);
      if (s < 12) where += buf;
    }
    const std::vector<Value> val = evaluate(g, at);
    const std::vector<Value> val_distributed = evaluate(distributed, at);
    // The values themselves first: they check the evaluator the derivatives are judged by.
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double ref = ginac_value(pb.f[i], exact_at);
      const Value& x = val[f[i]];
      if (!(std::fabs(x.v - ref) <= 2 * x.err + std::numeric_limits<double>::denorm_min()))
        failures += "value of " + pb.names[i] + " at (" + where + "): graph " + std::to_string(x.v) + ", GiNaC " +
                    std::to_string(ref) + "\n";
    }
    std::vector<double> refs(reference.size());
    double largest = 0;
    for (std::size_t e = 0; e < reference.size(); ++e) {
      refs[e] = ginac_value(reference[e], exact_at);
      largest = std::max(largest, std::fabs(refs[e]));
    }
    for (std::size_t e = 0; e < reference.size(); ++e) {
      const std::size_t row = e % f.size(), col = e / f.size();
      const double ref = refs[e];
      if (!std::isfinite(ref)) {
        failures += "GiNaC gives no finite number for d " + pb.names[row] + " / d " +
                    GiNaC::ex_to<GiNaC::symbol>(pb.vars[col]).get_name() + " at (" + where + ")\n";
        continue;
      }
      ++st.entries;
      st.nonzero += ref != 0;
      for (const auto& [mode, jac] :
           {std::make_pair("forward", &forward), std::make_pair("reverse", &reverse),
            std::make_pair("elimination", &eliminated),
            std::make_pair("forward simplified", &simplified_forward),
            std::make_pair("reverse simplified", &simplified_reverse),
            std::make_pair("elimination simplified", &simplified_eliminated),
            std::make_pair("forward on the code list", &forward_on_code),
            std::make_pair("reverse on the code list", &reverse_on_code),
            std::make_pair("elimination on the code list", &eliminated_on_code),
            std::make_pair("elimination, sums distributed", &distributed_entries)}) {
        const Value& x = jac == &distributed_entries ? val_distributed[(*jac)[e]] : val[(*jac)[e]];
        const double err = std::fabs(x.v - ref);
        double bound = 2 * x.err;
        if (!(err <= bound)) bound += 2 * ginac_error(reference[e], pb.all_symbols, point, ref);
        st.worst = std::max(st.worst, bound > 0 ? err / bound : (err > 0 ? INFINITY : 0.0));
        if (largest > 0) st.worst_bound_rel = std::max(st.worst_bound_rel, x.err / largest);
        if (!(err <= bound)) {
          char line[600];
          std::snprintf(line, sizeof line, "%s d %s / d %s at (%s): graph %.17g, GiNaC %.17g, |diff| %.3g > %.3g\n",
                        mode, pb.names[row].c_str(), GiNaC::ex_to<GiNaC::symbol>(pb.vars[col]).get_name().c_str(),
                        where.c_str(), x.v, ref, err, bound);
          failures += line;
        }
      }
    }
  }
  st.factorings += factorings;
  return failures;
}

// ---- Every function the graph knows, in hand-written expressions -----------------------------

class Functions : public ::testing::Test {
 protected:
  void SetUp() override {
    bikegen::register_nonsmooth_functions();
    pb_.vars = {x_, y_, w_};
    pb_.all_symbols = {x_, y_, w_, c_};
    pb_.resolve = [this](const ex& s) -> ResolvedSymbol {
      for (std::size_t i = 0; i < pb_.all_symbols.size(); ++i)
        if (s.is_equal(pb_.all_symbols[i])) return {static_cast<int>(i) + 1};
      throw std::logic_error("unknown symbol");
    };
    using namespace bikegen;
    using GiNaC::pow;
    const ex half = GiNaC::numeric(1, 2), third = GiNaC::numeric(1, 3);
    add("sin, cos", sin(x_ * y_) + pow(cos(x_), 2) * y_ - sin(-w_) * cos(c_ * x_));
    add("tan", tan(x_ - y_ / 3) * w_);
    add("asin, acos", asin(x_ / 3) * acos(y_ / 4) + acos(w_ * x_ / 5));
    add("atan", atan(x_ * y_ - w_) + c_ * atan(x_));
    add("atan2", atan2(y_, x_ + 2) * w_ + atan2(x_ * w_, 1 + y_ * y_));
    add("exp, log", exp(x_ * w_) * log(2 + y_ * y_) + log(3 + x_) / y_);
    add("sqrt", sqrt(1 + x_ * x_) * pow(1 + y_ * y_, -3 * half) + pow(2 + w_ * w_, 5 * half) / sqrt(3 + x_ * y_));
    add("powers", pow(x_, 5) * y_ - pow(x_ - 2 * w_ + 4, -2) * c_ + pow(y_ + 2 * w_, 3) / (1 + x_ * x_));
    add("real power", pow(1 + x_ * x_, third) * w_ + pow(2 + y_ * y_, x_ / 4));
    add("product", x_ * y_ * w_ * c_ * sin(x_) * (x_ + y_) * (w_ - x_));
    add("quotient", (x_ + w_) / (1 + y_ * y_ + x_ * x_) - c_ * w_ / (2 + sin(x_ * y_)));
    // The project's non-smooth functions, their stated derivatives at the kink included.
    add("nabs", nabs(x_ - y_) * w_ + nabs(sin(x_)) * y_ + x_ / (nabs(w_) + GiNaC::numeric(1, 100)));
    add("nsign", nsign(x_ - y_) * w_ * w_ + nsign(w_) * x_);
    add("nramp", nramp(x_ * y_ - 1) * w_ + nramp(w_ - x_) * nramp(y_) + pow(nramp(x_), 2));
    add("nstep", nstep(x_) * x_ * y_ + nstep(y_ - w_) * nramp(x_ - w_));
    // A whole output that is also a term of another (the first): an intermediate vertex
    // of vertex elimination as well as an output.
    add("term of another", sin(x_ * y_));
    add("tyre-like", nstep(-w_) * nramp(-c_ * w_ - x_ * y_) * (x_ - y_) / (nabs(x_) + GiNaC::numeric(1, 10)));
  }
  void add(const std::string& name, const ex& e) {
    pb_.f.push_back(e);
    pb_.names.push_back(name);
  }
  GiNaC::realsymbol x_{"x"}, y_{"y"}, w_{"w"}, c_{"c"};
  Problem pb_;
};

TEST_F(Functions, JacobianOnTheGraphEqualsGinacDiffAtRandomPoints) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> d(-1.2, 1.2);
  std::vector<std::vector<double>> points;
  for (int k = 0; k < 40; ++k) points.push_back({d(rng), d(rng), d(rng), d(rng)});
  Checked st;
  const std::string failures = compare(pb_, points, st);
  EXPECT_TRUE(failures.empty()) << failures;
  EXPECT_EQ(st.entries, 40L * 17 * 3);  // each in ten forms
  EXPECT_GT(st.factorings, 0);  // the distributed form differs from the plain one
  EXPECT_GT(st.nonzero, st.entries / 2);
  // The bound is a rounding bound: a few hundred ulps of the Jacobian's size at most.
  EXPECT_LT(st.worst_bound_rel, 1e-13);
  std::printf("functions: %ld entries, %ld non-zero, worst |graph - GiNaC| / bound %.3g, worst bound %.3g "
              "of the largest entry\n", st.entries, st.nonzero, st.worst, st.worst_bound_rel);
}

// a x + a y + b w + b w c + 3: a and b distributed out of the parts of the sum they
// share, then w inside b's part; with b w c used elsewhere too, that product stays whole
// and only a is distributed. Values are kept.
TEST_F(Functions, DistributeSumsFactorsPartsOfSums) {
  const ex a = x_ + 1, b = y_ + 2;
  const ex sum = a * x_ + a * y_ + b * w_ + b * w_ * c_ + 3;
  const double x = 0.3, y = -0.7, w = 1.1, c = 0.45;
  const std::map<int, double> at{{1, x}, {2, y}, {3, w}, {4, c}};
  const double expected = (x + 1) * x + (x + 1) * y + (y + 2) * w + (y + 2) * w * c + 3;
  for (bool shared : {false, true}) {
    ExprGraph g(pb_.resolve);
    g.add_output(sum);
    if (shared) g.add_output(GiNaC::sin(b * w_ * c_));
    g.canonicalise();
    EXPECT_EQ(g.distribute_sums(), shared ? 1 : 3);
    g.canonicalise();
    const Node& n = g.node(g.outputs()[0]);
    ASSERT_EQ(n.op, Op::kAdd);
    // a (x + y), b w (1 + c) and 3; or a (x + y), b w, b w c and 3.
    EXPECT_EQ(n.args.size(), shared ? 4u : 3u);
    const std::vector<Value> val = evaluate(g, at);
    EXPECT_NEAR(val[g.outputs()[0]].v, expected, 1e-14);
    if (shared) {
      EXPECT_NEAR(val[g.outputs()[1]].v, std::sin((y + 2) * w * c), 1e-15);
    }
  }
}

TEST_F(Functions, JacobianAtTheKinksIsTheStatedOne) {
  // x = y, w = 0, x y = 1, x = 0, y = w, x = w, -c w = x y: the arguments of nabs, nsign,
  // nramp and nstep are exactly zero (the products are exact in binary).
  const std::vector<std::vector<double>> points{
      {0.5, 0.5, 0.0, 0.3},  {2.0, 0.5, 0.0, -0.7}, {0.0, 0.25, 0.25, 0.9}, {0.0, 0.5, 0.0, 0.0},
      {0.75, -0.5, 0.75, 2.0}, {0.5, 0.5, -0.5, 0.5}, {-1.0, 1.0, 0.0, 1.5}};
  Checked st;
  const std::string failures = compare(pb_, points, st);
  EXPECT_TRUE(failures.empty()) << failures;
}

TEST_F(Functions, KinksGiveTheStatedDerivativeExactly) {
  // d/dx at x = 0 of |x| is sign(0) = 0 and of max(x, 0) is step(0) = 0, in both modes;
  // d/dx of sign and step is 0 everywhere.
  using namespace bikegen;
  ExprGraph g(pb_.resolve);
  const int x = pb_.resolve(x_).id;
  for (const ex& e : {ex(nabs(x_)), ex(nramp(x_)), ex(nsign(x_)), ex(nstep(x_))}) {
    const int root = g.add_expression(e);
    const int fwd = g.derivative(root, x);
    const int rev = g.gradient(root, {x})[0];
    for (int d : {fwd, rev}) {
      const auto v = evaluate(g, {{1, 0.0}, {2, 0.0}, {3, 0.0}, {4, 0.0}});
      EXPECT_EQ(v[d].v, 0.0) << e;
      EXPECT_EQ(v[d].err, 0.0) << e;
    }
  }
  EXPECT_EQ(g.node(g.derivative(g.add_expression(nsign(x_)), x)).op, Op::kNumber);
  EXPECT_EQ(g.node(g.derivative(g.add_expression(nstep(x_)), x)).op, Op::kNumber);
}

TEST_F(Functions, DerivativesAreMemoisedAndShared) {
  // Forming a Jacobian again creates no node: the fused kernel and the Jacobian's own
  // kernel share it.
  ExprGraph g(pb_.resolve);
  std::vector<int> f, vars;
  for (const auto& e : pb_.f) f.push_back(g.add_expression(e));
  for (const auto& v : pb_.vars) vars.push_back(pb_.resolve(v).id);
  for (auto mode : {ExprGraph::JacobianMode::kForward, ExprGraph::JacobianMode::kReverse}) {
    // (Vertex elimination keeps no memo: the generator forms each Jacobian once that way.)
    const auto first = g.jacobian(f, vars, mode);
    const std::size_t size = g.nodes().size();
    const auto again = g.jacobian(f, vars, mode);
    EXPECT_EQ(first, again);
    EXPECT_EQ(g.nodes().size(), size);
  }
}

// ---- Zero equivalence at generic points ------------------------------------------------------

TEST_F(Functions, IdentitiesBecomeExactZerosAndNothingElseDoes) {
  using namespace bikegen;
  ExprGraph g(pb_.resolve);
  // Identically zero, though no constructor sees it: an expansion, sin^2 + cos^2 = 1, and
  // a rotation identity of the kind the tyre's contact point gives (q q* = |q|^2).
  const ex zero1 = x_ * (y_ + w_) - x_ * y_ - x_ * w_;
  const ex zero2 = GiNaC::pow(GiNaC::sin(x_ * y_), 2) + GiNaC::pow(GiNaC::cos(x_ * y_), 2) - 1;
  const ex zero3 = (x_ * x_ + y_ * y_) * (w_ * w_ + c_ * c_) - GiNaC::pow(x_ * w_ - y_ * c_, 2) -
                   GiNaC::pow(x_ * c_ + y_ * w_, 2);
  // Not zero, though close to an identity: 1e-6 of its terms remains.
  const ex near = x_ * (y_ + w_) - x_ * y_ - x_ * w_ * (1 - GiNaC::numeric(1, 1000000));
  // Independent of the value of nsign(x - y) (its coefficient is zero3), so that nsign
  // goes; the nstep(w) term stays.
  const ex branch = nsign(x_ - y_) * zero3 + nstep(w_ - c_) * x_ * y_;
  std::vector<int> roots;
  for (const ex& e : {zero1, zero2, zero3, near, branch}) roots.push_back(g.add_expression(e));
  for (int i = 0; i < 3; ++i) EXPECT_NE(g.node(roots[i]).op, Op::kNumber) << i;  // not already 0
  int zeroed = 0, substituted = 0;
  const auto out = g.simplify_identities(roots, &zeroed, &substituted);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(g.node(out[i]).op, Op::kNumber) << i;
    EXPECT_EQ(g.node(out[i]).value, 0.0) << i;
  }
  EXPECT_EQ(out[3], roots[3]);
  EXPECT_EQ(out[4], g.add_expression(nstep(w_ - c_) * x_ * y_));
  EXPECT_EQ(zeroed, 3);
  EXPECT_EQ(substituted, 1);
}

// ---- The models' own expressions ---------------------------------------------------------------

constexpr int kKindStride = 1 << 20;

Problem model_problem(const bikegen::ModelDefinition& def, const std::vector<ex>& f, const std::string& what) {
  Problem pb;
  pb.f = f;
  for (std::size_t i = 0; i < f.size(); ++i) pb.names.push_back(what + "[" + std::to_string(i) + "]");
  const auto& reg = *def.symbols;
  for (auto kind : {bikegen::SymbolKind::kCoordinate, bikegen::SymbolKind::kSpeed, bikegen::SymbolKind::kState})
    for (const auto& s : reg.of(kind)) pb.vars.push_back(s.symbol);
  pb.all_symbols = pb.vars;
  for (auto kind : {bikegen::SymbolKind::kInput, bikegen::SymbolKind::kParameter})
    for (const auto& s : reg.of(kind)) pb.all_symbols.push_back(s.symbol);
  pb.all_symbols.push_back(reg.time());
  const auto registry = def.symbols;
  pb.resolve = [registry](const ex& s) -> ResolvedSymbol {
    if (s.is_equal(registry->time())) return {kKindStride * 100};
    const bikegen::SymbolInfo* info = registry->find(s);
    if (!info) throw std::logic_error("unknown symbol " + GiNaC::ex_to<GiNaC::symbol>(s).get_name());
    return {static_cast<int>(info->kind) * kKindStride + info->index};
  };
  return pb;
}

// Defaults of every symbol (states at their defaults: at rest, upright, the tyres just
// touching: the kinks of the slip and of the contact force), then random moves of them.
std::vector<std::vector<double>> model_points(const bikegen::ModelDefinition& def, int random_points,
                                              unsigned seed) {
  const auto& reg = *def.symbols;
  std::vector<double> base;
  for (auto kind : {bikegen::SymbolKind::kCoordinate, bikegen::SymbolKind::kSpeed, bikegen::SymbolKind::kState,
                    bikegen::SymbolKind::kInput, bikegen::SymbolKind::kParameter})
    for (const auto& s : reg.of(kind)) base.push_back(s.default_value);
  base.push_back(0.0);  // t
  std::vector<std::vector<double>> points{base};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-0.3, 0.3);
  const std::size_t nstates = reg.of(bikegen::SymbolKind::kCoordinate).size() +
                              reg.of(bikegen::SymbolKind::kSpeed).size() + reg.of(bikegen::SymbolKind::kState).size();
  for (int k = 0; k < random_points; ++k) {
    std::vector<double> p = base;
    for (std::size_t i = 0; i < nstates; ++i) p[i] += d(rng);
    for (std::size_t i = nstates; i + 1 < p.size(); ++i) p[i] *= 1 + 0.2 * d(rng);
    points.push_back(p);
  }
  return points;
}

const bikegen::ModelDefinition& model(const std::string& name) {
  static std::map<std::string, bikegen::ModelDefinition> made;
  auto it = made.find(name);
  if (it != made.end()) return it->second;
  bikegen::register_nonsmooth_functions();
  for (const auto& e : bikegen::models::catalogue())
    if (e.name == name) return made.emplace(name, e.make()).first->second;
  throw std::logic_error("no model " + name);
}

void check_model(const std::string& name, bool forcing, int random_points) {
  const auto& def = model(name);
  std::vector<std::pair<std::string, std::vector<ex>>> parts;
  if (forcing) parts.push_back({"forcing", def.forcing});
  if (!def.state_rates.empty()) parts.push_back({"state rates", def.state_rates});
  for (const auto& [what, f] : parts) {
    Checked st;
    const std::string failures = compare(model_problem(def, f, what), model_points(def, random_points, 17), st);
    EXPECT_TRUE(failures.empty()) << name << " " << what << ":\n" << failures;
    EXPECT_GT(st.nonzero, 0);
    std::printf("%s %s: %ld entries, %ld non-zero, worst |graph - GiNaC| / bound %.3g\n", name.c_str(),
                what.c_str(), st.entries, st.nonzero, st.worst);
  }
}

TEST(ModelExpressions, WheelVcxForcing) { check_model("wheel_vcx", true, 6); }
TEST(ModelExpressions, WheelRelaxForcingAndRelaxation) { check_model("wheel_relax", true, 6); }
// Two random points (and the generic ones): GiNaC takes ~25 s a point on the Magic Formula.
TEST(ModelExpressions, WheelTorusMfForcingAndRelaxation) { check_model("wheel_torus_mf", true, 2); }
// The tyred bicycle's relaxed slips (four rows, every state as a column) at rest and at
// random states; its forcing is checked through the kernels in test_ginac_agreement.
TEST(ModelExpressions, BicycleRelaxRelaxation) { check_model("bicycle_relax", false, 3); }
// The motorcycle's, on the torus (the toroidal geometry's propagation speed in the slip rates).
TEST(ModelExpressions, MotorcycleRelaxation) { check_model("motorcycle", false, 3); }

}  // namespace
}  // namespace bikedyn::test
