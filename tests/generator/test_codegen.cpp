// Unit tests of the generator's pieces: number printing, the non-smooth functions, the
// determinism of CSE, the operation counts that go into every MANIFEST, the Jacobians
// formed on the graph, and the emitted files (banner, written only when changed).
#include "codegen/c_printer.hpp"
#include "codegen/emitter.hpp"
#include "codegen/expr_graph.hpp"
#include "codegen/kernel.hpp"
#include "core/model.hpp"
#include "core/nonsmooth.hpp"
#include "models/models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include <unistd.h>

namespace bikedyn::test {
namespace {

using bikegen::codegen::ExprGraph;
using bikegen::codegen::format_double;
using bikegen::codegen::OpCount;
using bikegen::codegen::OutputArray;
using bikegen::codegen::PrintedKernel;
using bikegen::codegen::ResolvedSymbol;
using GiNaC::ex;

// ---- format_double -------------------------------------------------------------------------

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// Reads back bit for bit, and is a double literal in C (a '.' or an exponent, so that
// 2 is not the int 2).
void expect_round_trip(double v) {
  const std::string s = format_double(v);
  char* end = nullptr;
  const double back = std::strtod(s.c_str(), &end);
  EXPECT_EQ(*end, '\0') << s;
  EXPECT_EQ(bits(back), bits(v)) << s << " reads back as " << back;
  EXPECT_NE(s.find_first_of(".eE"), std::string::npos) << s << " is not a double literal";
}

TEST(FormatDouble, RoundTripsSpecialValues) {
  const double lim_max = std::numeric_limits<double>::max(), lim_min = std::numeric_limits<double>::min();
  const double denorm = std::numeric_limits<double>::denorm_min();
  for (double v : {0.0, -0.0, 1.0, -1.0, 2.0, 0.1, 0.2, 0.3, 1.0 / 3.0, M_PI, 1e22, 1e23, 9007199254740993.0,
                   123456789012345678.0, 0.0603, 0.12, 224.84520000000003, 1e-300, 5e-324, lim_max, -lim_max,
                   lim_min, denorm, std::nextafter(1.0, 2.0), std::nextafter(1.0, 0.0)})
    expect_round_trip(v);
  EXPECT_EQ(format_double(1.0), "1.0");
  EXPECT_EQ(format_double(0.1), "0.1");  // shortest, not 0.10000000000000001
  EXPECT_EQ(format_double(-2.0), "-2.0");
}

TEST(FormatDouble, RoundTripsRandomBitPatterns) {
  std::mt19937_64 rng(1);
  int tested = 0;
  while (tested < 200000) {
    const std::uint64_t b = rng();
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v)) continue;
    ++tested;
    const std::string s = format_double(v);
    const double back = std::strtod(s.c_str(), nullptr);
    ASSERT_EQ(bits(back), b) << s;
    ASSERT_NE(s.find_first_of(".eE"), std::string::npos) << s;
  }
}

TEST(FormatDouble, RefusesNonFiniteNumbers) {
  EXPECT_THROW(format_double(std::numeric_limits<double>::infinity()), std::domain_error);
  EXPECT_THROW(format_double(std::nan("")), std::domain_error);
}

// ---- Non-smooth functions ----------------------------------------------------------------

class NonsmoothTest : public ::testing::Test {
 protected:
  void SetUp() override { bikegen::register_nonsmooth_functions(); }
  GiNaC::realsymbol x{"x"};
};

double value_at(const ex& e, const GiNaC::realsymbol& s, double v) {
  const ex r = e.subs(s == GiNaC::numeric(v)).evalf();
  EXPECT_TRUE(GiNaC::is_a<GiNaC::numeric>(r)) << r;
  return GiNaC::ex_to<GiNaC::numeric>(r).to_double();
}

TEST_F(NonsmoothTest, DerivativeOfAbsAtZeroIsZeroNotNaN) {
  const ex d = bikegen::nabs(x).diff(x);
  EXPECT_EQ(value_at(d, x, 0.0), 0.0);
  EXPECT_EQ(value_at(d, x, 2.5), 1.0);
  EXPECT_EQ(value_at(d, x, -2.5), -1.0);
  // Exact arithmetic, too: the derivative at the exact 0 is the exact 0.
  EXPECT_TRUE(d.subs(x == 0).is_zero());
  EXPECT_TRUE(bikegen::nabs(x).diff(x, 2).is_zero());
}

TEST_F(NonsmoothTest, ValuesAndOtherDerivativesAsStated) {
  EXPECT_EQ(value_at(bikegen::nabs(x), x, -3.0), 3.0);
  EXPECT_EQ(value_at(bikegen::nsign(x), x, 0.0), 0.0);
  EXPECT_EQ(value_at(bikegen::nsign(x), x, -0.1), -1.0);
  EXPECT_EQ(value_at(bikegen::nramp(x), x, -1.0), 0.0);
  EXPECT_EQ(value_at(bikegen::nramp(x), x, 1.5), 1.5);
  EXPECT_EQ(value_at(bikegen::nstep(x), x, 0.0), 0.0);
  EXPECT_EQ(value_at(bikegen::nstep(x), x, 1e-300), 1.0);
  // d max(x, 0)/dx = step(x), 0 at the kink; sign and step have derivative 0.
  EXPECT_EQ(value_at(bikegen::nramp(x).diff(x), x, 0.0), 0.0);
  EXPECT_EQ(value_at(bikegen::nramp(x).diff(x), x, 0.5), 1.0);
  EXPECT_TRUE(bikegen::nsign(x).diff(x).is_zero());
  EXPECT_TRUE(bikegen::nstep(x).diff(x).is_zero());
  // The slip of a wheel at rest: d/dv of v / (|v| + eps) at v = 0 is finite, 1/eps.
  const ex kappa = x / (bikegen::nabs(x) + GiNaC::numeric(1, 100));
  EXPECT_DOUBLE_EQ(value_at(kappa.diff(x), x, 0.0), 100.0);
}

// ---- Expression graph, CSE and printing ------------------------------------------------------

// Prints the outputs through a graph whose symbols resolve by name: ids from `ids`,
// values baked from `baked`.
PrintedKernel print(const std::vector<ex>& outputs, const std::map<std::string, int>& ids,
                    const std::map<std::string, double>& baked = {}) {
  ExprGraph g([&](const ex& s) -> ResolvedSymbol {
    const std::string name = GiNaC::ex_to<GiNaC::symbol>(s).get_name();
    auto b = baked.find(name);
    if (b != baked.end()) return {0, true, b->second};
    return {ids.at(name)};
  });
  for (const auto& e : outputs) g.add_output(e);
  g.optimise();
  std::map<int, std::string> names;
  for (const auto& [n, id] : ids) names[id] = n;
  return bikegen::codegen::print_c(g, {OutputArray{"y", 0, static_cast<int>(outputs.size())}},
                                   [&](int id) { return names.at(id); });
}

std::string code_of(const PrintedKernel& k) {
  std::string s = k.temporaries_code;
  for (const auto& a : k.assignments) s += a;
  return s;
}

std::string ginac_text(const std::vector<ex>& v) {
  std::ostringstream o;
  for (const auto& e : v) o << e << "\n";
  return o.str();
}

// The same small system built twice in one process, with the symbols created in opposite
// orders (GiNaC orders the operands of sums and products by hashes of the symbols' serial
// numbers, so its own term order differs, as it does between processes) and with the
// operands written in different orders. Two of the "parameters" are baked into numbers,
// which makes terms like 0.0603 w - 0.12 w whose magnitudes tie: the case that made the
// baked kernels irreproducible before like terms were collected.
std::vector<ex> small_system(const std::map<std::string, GiNaC::realsymbol>& s, bool reversed) {
  const ex x = s.at("x"), y = s.at("y"), z = s.at("z"), w = s.at("w"), a = s.at("a"), b = s.at("b");
  if (!reversed)
    return {(x + y) * z + GiNaC::sin(x + y) + a * w - b * w,
            pow(x + y, 2) * w - z * (x - y) + bikegen::nabs(z - w),
            x * y * z * w + x * y * (a - b) + 1 / (x * y + z),
            a * w * z - b * w * z + GiNaC::sqrt(x * x + y * y)};
  return {-b * w + w * a + GiNaC::sin(y + x) + z * (y + x),
          bikegen::nabs(-w + z) + (y - x) * z + w * pow(y + x, 2),
          1 / (z + y * x) + (a - b) * y * x + w * z * y * x,
          GiNaC::sqrt(y * y + x * x) + z * w * a - z * w * b};
}

TEST(Cse, OutputIsIdenticalForOperandsInAnyOrder) {
  const std::map<std::string, int> ids{{"x", 1}, {"y", 2}, {"z", 3}, {"w", 4}};
  const std::map<std::string, double> baked{{"a", 0.0603}, {"b", 0.12}};
  const char* names[] = {"x", "y", "z", "w", "a", "b"};
  std::map<std::string, GiNaC::realsymbol> forward, backward;
  for (const char* n : names) forward.emplace(n, GiNaC::realsymbol(n));
  for (int i = 5; i >= 0; --i) backward.emplace(names[i], GiNaC::realsymbol(names[i]));
  const auto e1 = small_system(forward, false), e2 = small_system(backward, true);
  const auto e3 = small_system(backward, false), e4 = small_system(forward, true);
  // The inputs really are ordered differently (else this test would prove nothing).
  EXPECT_NE(ginac_text(e1), ginac_text(e2));

  const std::string reference = code_of(print(e1, ids, baked));
  for (const auto* other : {&e2, &e3, &e4}) EXPECT_EQ(code_of(print(*other, ids, baked)), reference);
  // The unbaked system likewise (a and b as symbols).
  auto ids_ab = ids;
  ids_ab["a"] = 5;
  ids_ab["b"] = 6;
  const std::string unbaked = code_of(print(e1, ids_ab));
  EXPECT_EQ(code_of(print(e2, ids_ab)), unbaked);
  // Shared subexpressions are shared: x + y (or x*y) appears in several outputs and is
  // computed once.
  EXPECT_GT(print(e1, ids, baked).temporaries, 0);
}

// ---- Operation counts ----------------------------------------------------------------------

// Counts the operations in printed C text: binary + and - (add), unary minus not part of
// a number literal (neg), *, / , calls (an identifier followed by '('), and branches (the
// "x > 0.0 ?" that opens both sign and step).
OpCount count_text(const std::string& code) {
  OpCount c;
  enum class Prev { kStart, kOperand, kOperator };
  std::size_t i = 0;
  Prev prev = Prev::kStart;
  while (i < code.size()) {
    const char ch = code[i];
    if (std::isspace(static_cast<unsigned char>(ch))) {
      ++i;
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(ch)) || ch == '_') {
      std::size_t j = i;
      while (j < code.size() && (std::isalnum(static_cast<unsigned char>(code[j])) || code[j] == '_')) ++j;
      const std::string word = code.substr(i, j - i);
      std::size_t k = j;
      while (k < code.size() && code[k] == ' ') ++k;
      if (k < code.size() && code[k] == '(') ++c.call;
      prev = (word == "const" || word == "double") ? Prev::kOperator : Prev::kOperand;
      i = j;
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(ch)) || ch == '.') {
      std::size_t j = i;
      while (j < code.size() && (std::isdigit(static_cast<unsigned char>(code[j])) || code[j] == '.' ||
                                 code[j] == 'e' || code[j] == 'E' ||
                                 ((code[j] == '-' || code[j] == '+') && (code[j - 1] == 'e' || code[j - 1] == 'E'))))
        ++j;
      prev = Prev::kOperand;
      i = j;
      continue;
    }
    switch (ch) {
      case '+': ++c.add; prev = Prev::kOperator; break;
      case '-':
        if (prev == Prev::kOperand) ++c.add;
        else if (!(i + 1 < code.size() && (std::isdigit(static_cast<unsigned char>(code[i + 1])) || code[i + 1] == '.')))
          ++c.neg;  // a negative literal costs nothing
        prev = Prev::kOperator;
        break;
      case '*': ++c.mul; prev = Prev::kOperator; break;
      case '/': ++c.div; prev = Prev::kOperator; break;
      case '>':
        if (code.compare(i, 7, "> 0.0 ?") == 0) ++c.branch;
        prev = Prev::kOperator;
        break;
      case ')': case ']': prev = Prev::kOperand; break;
      default: prev = Prev::kOperator; break;  // ( [ = , ; ? : <
    }
    ++i;
  }
  return c;
}

void expect_counts(const OpCount& got, const OpCount& want, const std::string& what) {
  EXPECT_EQ(got.add, want.add) << what;
  EXPECT_EQ(got.mul, want.mul) << what;
  EXPECT_EQ(got.div, want.div) << what;
  EXPECT_EQ(got.neg, want.neg) << what;
  EXPECT_EQ(got.call, want.call) << what;
  EXPECT_EQ(got.branch, want.branch) << what;
}

TEST(OpCounts, TinyExampleCountsWhatItPrints) {
  GiNaC::realsymbol x("x"), y("y"), z("z");
  // y0 = x y + z, y1 = sin(x y): one shared product, one sum, one call.
  const PrintedKernel k = print({x * y + z, GiNaC::sin(x * y)}, {{"x", 1}, {"y", 2}, {"z", 3}});
  EXPECT_EQ(k.ops.mul, 1);
  EXPECT_EQ(k.ops.add, 1);
  EXPECT_EQ(k.ops.call, 1);
  EXPECT_EQ(k.ops.total(), 3);
  EXPECT_EQ(k.temporaries, 1);
  expect_counts(count_text(code_of(k)), k.ops, code_of(k));
}

TEST(OpCounts, SmallExamplesCountWhatTheyPrint) {
  bikegen::register_nonsmooth_functions();
  GiNaC::realsymbol x("x"), y("y"), z("z");
  const std::map<std::string, int> ids{{"x", 1}, {"y", 2}, {"z", 3}};
  const std::vector<std::vector<ex>> cases{
      {x - y, -x, -x - y, -(x * y), -2 * x + 3 * y},
      {1 / x, x / (y * z), pow(x, -2), pow(x, 3), pow(x, 7), pow(x + y, 2) / z},
      {GiNaC::sqrt(x * x + y * y), GiNaC::atan(-y / (bikegen::nabs(x) + 0.01)), GiNaC::cos(x) * GiNaC::sin(x)},
      {bikegen::nsign(x - y), bikegen::nstep(-z) * bikegen::nramp(2 * x - y), bikegen::nabs(x) * bikegen::nsign(x)},
  };
  for (const auto& c : cases) {
    const PrintedKernel k = print(c, ids);
    expect_counts(count_text(code_of(k)), k.ops, code_of(k));
  }
}

bikegen::ModelDefinition model_named(const std::string& name) {
  bikegen::register_nonsmooth_functions();
  for (const auto& e : bikegen::models::catalogue())
    if (e.name == name) return e.make();
  throw std::logic_error("no model " + name);
}

// The counts in every MANIFEST: for each kernel of the wheel models, as the generator
// makes them (Jacobians on the graph, all kernels from one graph), the printed code
// contains exactly the operations counted.
TEST(OpCounts, WheelKernelsCountWhatTheyPrint) {
  for (const char* model : {"wheel_vcx", "wheel_relax"}) {
    const bikegen::ModelDefinition def = model_named(model);
    const auto specs = bikegen::standard_kernels(def, bikegen::JacobianForm::kGraph);
    using Baked = const std::map<std::string, double>*;
    for (Baked baked : {Baked{nullptr}, Baked{&def.baked_parameters}}) {
      const auto kernels = bikegen::codegen::generate_kernels(specs, *def.symbols, baked);
      // One kernel per spec, then the parameter-terms kernel.
      ASSERT_EQ(kernels.size(), specs.size() + 1);
      EXPECT_TRUE(kernels.back().spec.parameter_terms);
      for (const auto& k : kernels)
        expect_counts(count_text(code_of(k.code)), k.code.ops,
                      std::string(model) + " " + k.spec.name + (baked ? " (baked)" : ""));
    }
  }
}

// ---- Jacobians on the graph ---------------------------------------------------------------

// The generator forms its Jacobians on the graph; standard_kernels' default form is
// GiNaC's diff of every entry (what test_ginac_agreement evaluates). Both describe the same
// arrays, and a kernel printed from either computes the same values (checked here on the
// printed code's size only; the values are test_graph_derivatives' and the agreement
// test's business).
TEST(GraphJacobians, StandardKernelsDescribeTheSameArraysInBothForms) {
  const bikegen::ModelDefinition def = model_named("wheel_relax");
  const auto ginac = bikegen::standard_kernels(def);
  const auto graph = bikegen::standard_kernels(def, bikegen::JacobianForm::kGraph);
  ASSERT_EQ(ginac.size(), graph.size());
  int graph_jacobians = 0;
  for (std::size_t k = 0; k < ginac.size(); ++k) {
    EXPECT_EQ(ginac[k].name, graph[k].name);
    ASSERT_EQ(ginac[k].arrays.size(), graph[k].arrays.size()) << ginac[k].name;
    for (std::size_t a = 0; a < ginac[k].arrays.size(); ++a) {
      const auto& x = ginac[k].arrays[a];
      const auto& y = graph[k].arrays[a];
      EXPECT_EQ(x.name, y.name);
      EXPECT_EQ(x.rows, y.rows);
      EXPECT_EQ(x.cols, y.cols);
      EXPECT_FALSE(x.graph_jacobian()) << ginac[k].name << " " << x.name;
      EXPECT_EQ(static_cast<int>(x.entries.size()), x.rows * x.cols);
      if (y.graph_jacobian()) {
        ++graph_jacobians;
        EXPECT_TRUE(y.entries.empty());
        EXPECT_EQ(static_cast<int>(y.jacobian_of.size()), y.rows);
        EXPECT_EQ(static_cast<int>(y.jacobian_wrt.size()), y.cols);
      }
    }
  }
  EXPECT_GE(graph_jacobians, 8);  // the standard Jacobian kernels and those in step_jacobians
}

// A Jacobian requested by several kernels is formed once (and, for a kernel that is that
// Jacobian alone, run through CSE once): a second kernel of df/d(q,u,z) under another name
// prints exactly the code of the first.
TEST(GraphJacobians, AKernelOfOneJacobianIsThatJacobiansCode) {
  const bikegen::ModelDefinition def = model_named("wheel_relax");
  auto specs = bikegen::standard_kernels(def, bikegen::JacobianForm::kGraph);
  const auto own = std::find_if(specs.begin(), specs.end(), [](const auto& s) { return s.name == "forcing_jac_q_u_z"; });
  ASSERT_NE(own, specs.end());
  bikegen::codegen::KernelSpec copy = *own;
  copy.name = "forcing_jac_again";
  specs.push_back(copy);
  const auto kernels = bikegen::codegen::generate_kernels(specs, *def.symbols);
  const auto& a = kernels[static_cast<std::size_t>(own - specs.begin())];
  const auto& b = kernels[specs.size() - 1];  // (the parameter-terms kernel comes after it)
  EXPECT_EQ(b.spec.name, "forcing_jac_again");
  EXPECT_EQ(code_of(a.code), code_of(b.code));
  EXPECT_GT(a.code.ops.total(), 100);
}

// A Jacobian's array stores its structural non-zeros only (issue 9, point 2): no entry
// that GiNaC's diff of the same expression makes non-zero at a point is left out (it would
// stay the caller's zero), and no entry GiNaC finds identically zero is stored. Other
// arrays store every entry. At the model's defaults (at rest, the tyres touching) and at
// random states around them.
TEST(GraphJacobians, JacobianArraysStoreExactlyTheirStructuralNonZeros) {
  const bikegen::ModelDefinition def = model_named("wheel_relax");
  const auto specs = bikegen::standard_kernels(def, bikegen::JacobianForm::kGraph);
  const auto kernels = bikegen::codegen::generate_kernels(specs, *def.symbols);
  const auto& reg = *def.symbols;
  std::vector<GiNaC::exmap> points(4);
  std::mt19937 rng(91);
  std::uniform_real_distribution<double> d(-0.3, 0.3);
  for (std::size_t k = 0; k < points.size(); ++k)
    for (auto kind : {bikegen::SymbolKind::kCoordinate, bikegen::SymbolKind::kSpeed, bikegen::SymbolKind::kState,
                      bikegen::SymbolKind::kInput, bikegen::SymbolKind::kParameter}) {
      const bool state = kind != bikegen::SymbolKind::kInput && kind != bikegen::SymbolKind::kParameter;
      for (const auto& sym : reg.of(kind))
        points[k][sym.symbol] = k == 0 ? sym.default_value
                                       : (state ? sym.default_value + d(rng) : sym.default_value * (1 + 0.2 * d(rng)));
    }
  // Values as the exact rationals of their doubles, evaluated with 50 digits: an entry that
  // cancels to zero only after expansion (a rotation identity) leaves ~1e-50, not the
  // ~1e-17 of a double evaluation, far below any true derivative.
  for (auto& pt : points) {
    pt[reg.time()] = 0.0;
    for (auto& [sym, value] : pt) {
      int e = 0;
      const double m = std::frexp(GiNaC::ex_to<GiNaC::numeric>(value).to_double(), &e);
      value = GiNaC::numeric(static_cast<long>(std::ldexp(m, 53))) * GiNaC::pow(GiNaC::numeric(2), e - 53);
    }
  }
  const long saved_digits = GiNaC::Digits;
  GiNaC::Digits = 50;
  int sparse_arrays = 0;
  long entries = 0, stores = 0;
  for (const auto& gk : kernels) {
    ASSERT_EQ(gk.code.stored.size(), gk.spec.arrays.size()) << gk.spec.name;
    for (std::size_t a = 0; a < gk.spec.arrays.size(); ++a) {
      bikegen::codegen::KernelArray arr = gk.spec.arrays[a];
      const std::vector<int>& stored = gk.code.stored[a];
      const int size = arr.rows * arr.cols;
      EXPECT_TRUE(std::is_sorted(stored.begin(), stored.end())) << gk.spec.name << " " << arr.name;
      if (!arr.graph_jacobian()) {
        EXPECT_EQ(static_cast<int>(stored.size()), size) << gk.spec.name << " " << arr.name;
        continue;
      }
      ++sparse_arrays;
      bikegen::codegen::form_jacobian_with_ginac(arr);
      const std::set<int> is_stored(stored.begin(), stored.end());
      entries += size;
      stores += static_cast<long>(stored.size());
      for (int e = 0; e < size; ++e) {
        const GiNaC::ex& x = arr.entries[static_cast<std::size_t>(e)];
        auto name = [](const std::vector<std::string>& names, int i) {
          return i < static_cast<int>(names.size()) ? names[static_cast<std::size_t>(i)] : std::to_string(i);
        };
        const std::string where = gk.spec.name + " " + arr.name + "[" + name(arr.row_names, e % arr.rows) + ", " +
                                  name(arr.col_names, e / arr.rows) + "]";
        if (x.is_zero()) {
          EXPECT_FALSE(is_stored.count(e)) << where << " is identically zero, yet stored";
          continue;
        }
        for (const auto& pt : points) {
          const GiNaC::ex v = x.subs(pt, GiNaC::subs_options::no_pattern).evalf();
          if (!GiNaC::is_a<GiNaC::numeric>(v)) {
            ADD_FAILURE() << where << " does not evaluate to a number: " << v;
            break;
          }
          if (std::fabs(GiNaC::ex_to<GiNaC::numeric>(v).to_double()) > 1e-30) {
            EXPECT_TRUE(is_stored.count(e)) << where << " is non-zero at a point (" << v << "), yet not stored";
            break;
          }
        }
      }
    }
  }
  GiNaC::Digits = saved_digits;
  EXPECT_GE(sparse_arrays, 8);
  EXPECT_LT(stores, entries);  // the wheel's Jacobians have structural zeros
  std::printf("wheel_relax Jacobians: %ld stores for %ld entries\n", stores, entries);
}

// ---- Emitted files --------------------------------------------------------------------------

namespace fs = std::filesystem;

// Templates of the emitter's file names, each printing its banner and a little of its data,
// so that the test does not depend on the real templates' layout.
fs::path write_templates(const fs::path& dir) {
  fs::create_directories(dir);
  const std::map<std::string, std::string> templates{
      {"kernel.cpp.mustache", "/* {{banner}} */\n{{#arrays}}{{{assignments}}}{{/arrays}}"},
      {"model.h.mustache", "/* {{banner}} */\n{{#kernels}}{{name}} {{ops}}\n{{/kernels}}"},
      {"model.hpp.mustache", "// {{banner}}\n"},
      {"tables.cpp.mustache", "/* {{banner}} */\n{{#tables}}{{kind}}\n{{/tables}}"},
      {"model.cmake.mustache", "# {{banner}}\n{{#sources}}{{.}}\n{{/sources}}"},
      {"MANIFEST.mustache", "# {{banner}}\n{{{kernel_table}}}"},
      {"stepper.h.mustache", "/* {{banner}} */\n{{PREFIX}}_NX\n"},
      {"stepper.c.mustache", "/* {{banner}} */\n{{nreduced}}\n{{{stepper_assemble}}}"},
      {"fmu/modelDescription2.xml.mustache", "<!-- {{xml_banner}} -->\n{{guid}}\n{{#variables}}{{name}}\n{{/variables}}"},
      {"fmu/modelDescription3.xml.mustache", "<!-- {{xml_banner}} -->\n{{token}}\n"},
      {"fmu/buildDescription.xml.mustache", "<!-- {{xml_banner}} -->\n"},
      {"fmu/fmu_model.h.mustache", "/* {{banner}} */\n{{vr_end}}\n"},
  };
  for (const auto& [name, text] : templates) {
    fs::create_directories((dir / name).parent_path());
    std::ofstream out(dir / name, std::ios::binary);
    out << text;
  }
  return dir;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Emitter, WritesAFileOnlyWhenItsBytesChangeAndNamesTemplateAndDigest) {
  const bikegen::ModelDefinition def = model_named("wheel_vax");
  auto specs = bikegen::standard_kernels(def, bikegen::JacobianForm::kGraph);
  const fs::path root = fs::temp_directory_path() / ("bikegen_emit_test_" + std::to_string(::getpid()));
  fs::remove_all(root);
  bikegen::codegen::EmitOptions opt{write_templates(root / "templates"), root / "out"};
  const auto kernels = bikegen::codegen::generate_kernels(specs, *def.symbols);
  const auto first = bikegen::codegen::emit_model(def, def.name, kernels, kernels, {}, "runtime vector p", opt);
  EXPECT_EQ(first.written, static_cast<int>(first.files.size()));
  const fs::path dir = root / "out" / def.name;

  // The banner names the model file, the template and a digest; kernels carry their own.
  const std::string forcing = read_text(dir / (def.name + "_forcing.cpp"));
  EXPECT_NE(forcing.find("from " + def.source_file), std::string::npos) << forcing.substr(0, 300);
  EXPECT_NE(forcing.find("through templates/kernel.cpp.mustache"), std::string::npos) << forcing.substr(0, 300);
  EXPECT_NE(forcing.find("kernel forcing, digest "), std::string::npos) << forcing.substr(0, 300);
  const std::string header = read_text(dir / (def.name + ".h"));
  EXPECT_NE(header.find("definition digest "), std::string::npos) << header.substr(0, 300);
  EXPECT_NE(header.find("through templates/model.h.mustache"), std::string::npos) << header.substr(0, 300);

  // Unchanged: nothing is written. Every file is given an old modification time first, so
  // that a write, however soon, shows.
  const auto old_time = fs::last_write_time(dir / first.files.front()) - std::chrono::hours(1);
  for (const auto& f : first.files) fs::last_write_time(dir / f, old_time);
  auto rewritten = [&](const bikegen::codegen::EmittedModel& e) {
    std::set<std::string> w;
    for (const auto& f : e.files)
      if (fs::last_write_time(dir / f) != old_time) w.insert(f);
    return w;
  };
  const auto again = bikegen::codegen::emit_model(def, def.name, kernels, kernels, {}, "runtime vector p", opt);
  EXPECT_EQ(again.written, 0);
  EXPECT_TRUE(rewritten(again).empty());

  // One kernel changed: that kernel's file is written, and the files of the whole model
  // (they list every kernel, and their banners carry the definition's digest; the stepper
  // too, which is built on the step kernels); the other kernels' files keep their bytes and
  // are not touched, so they are not compiled again.
  auto changed = kernels;
  auto forcing_kernel = std::find_if(changed.begin(), changed.end(), [](const auto& k) { return k.spec.name == "forcing"; });
  ASSERT_NE(forcing_kernel, changed.end());
  forcing_kernel->code.assignments[0] += "  /* changed */\n";
  forcing_kernel->digest ^= 1;
  const auto third = bikegen::codegen::emit_model(def, def.name, changed, changed, {}, "runtime vector p", opt);
  const std::set<std::string> expected{def.name + "_forcing.cpp", def.name + ".h",
                                       def.name + ".hpp",         def.name + "_tables.cpp",
                                       "model.cmake",             "MANIFEST",
                                       def.name + "_stepper.h",   def.name + "_stepper.c"};
  EXPECT_EQ(rewritten(third), expected);
  EXPECT_EQ(third.written, static_cast<int>(expected.size()));
  EXPECT_NE(read_text(dir / (def.name + "_forcing.cpp")), forcing);
  fs::remove_all(root);
}

}  // namespace
}  // namespace bikedyn::test
